"""Every documented command line and Python block runs as written (issue 20).

The documents are README.md and docs/**/*.md. From their fenced code blocks this test
takes every line that starts with ``rsrkit `` (a trailing backslash continues it) and
every ``python`` block, and runs each from a fresh working directory in which the
repository's data folders (``tests/``, ``urdf/``, ``examples/``...) are symbolic links, so
that the paths a newcomer types from the repository root resolve, and every output file
lands in that directory (an output path leading into the repository fails the test).

- A command line runs in this process through ``rsrkit.cli.main`` (what the ``rsrkit``
  script calls) and must exit 0 and write the files its ``--out``/``--plot``/``--html``/
  ``--export`` options name. A ``text`` block right after a block of commands is the
  output of its last command: that command must print it (numbers to the last digit the
  document shows, give or take one unit of it, so another CPU's rounding passes).
- ``rsrkit explore`` and ``rsrkit view`` lines serve until stopped: each is started as
  written (the ``rsrkit`` script, on its default loopback address and port), must print
  its URL and answer an HTTP request there, then gets SIGINT (Ctrl-C) and must exit
  (130, or 0) with no traceback and leave no process behind (so its port is free).
- The Python blocks of one document run in order in one fresh interpreter (as a reader
  pastes them into one session), each block compiled under its document's name and line
  numbers, so a traceback points into the document; the interpreter must leave no
  process behind (``Mechanism.show`` starts a meshcat server).
- A data block (``yaml``, ``json``...) is used as written by the test ``USED_AS_WRITTEN``
  names (through ``documents.block_of``).

Not run, and only these: the blocks of ``EXCLUDED``, each with its reason (the
installs, which CI runs as written, and a server that is not rsrkit's); and benchmark and
example scripts (``python benchmarks/NAME.py ...``, in blocks or inline), which take
minutes and run outside the suite (``benchmarks/measured.py``): each is checked to name
an existing script and only options its argument parser defines. Inline ``rsrkit ...``
spans in the prose are synopses (``M``, ``F``, ``[...]``): they are checked to name
existing subcommands and options, not run. Every other block is checked to hold no
command line (a diagram, or an output), so nothing documented is skipped unseen.

Each line or block is one test, named ``FILE:LINE``, so a failure says where.
"""

from __future__ import annotations

import fcntl
import json
import os
import re
import select
import shlex
import shutil
import signal
import subprocess
import sys
import time
import urllib.parse
import urllib.request
import uuid
from dataclasses import dataclass
from pathlib import Path

import pytest

from rsrkit.cli import build_parser, main

from .documents import DOCUMENTS, ROOT, Block, blocks

#: (document, the block's first line) -> why it is not run here.
EXCLUDED = {
    ("README.md", 'python -m pip install -e ".[dev]" && rsrkit demo'): (
        "the install + test-suite commands; CI (.ci/run) runs them as written"
    ),
    ("README.md", 'python -m pip install -e ".[notebooks]"'): (
        "an install from the package index (the dev extra, which CI installs, holds the "
        "notebooks extra) and JupyterLab's server; test_notebooks.py runs the notebooks"
    ),
    ("docs/native.md", "python -m pip install -e . --no-build-isolation"): (
        "an install that rebuilds the native modules; CI's install builds the same ones"
    ),
}
#: (document, the block's first line) -> the test that uses that data block as written.
USED_AS_WRITTEN = {
    ("docs/usage.md", "rsrkit:"): "tests/test_home.py",
}
#: Folders of the repository a documented line may read, linked into the working folder.
LINKED = ("tests", "urdf", "examples", "notebooks", "benchmarks")
#: Options whose value is a file or folder the command writes.
OUTPUT_OPTIONS = ("--out", "--plot", "--html", "--export")
#: Commands that serve until stopped.
SERVERS = ("explore", "view")
SERVE_TIMEOUT = 90.0  # s until a server prints its URL (model loading included)
_COMMAND = re.compile(r"^\s*(?:\$\s+)?rsrkit(?:\s|$)")
_EMBEDDED = re.compile(r"(?:&&|\|\||;|\|)\s*rsrkit\s")
_INLINE = re.compile(r"`(rsrkit [^`]+)`")
#: A script of the repository run with ``python``: checked, not run.
_SCRIPT = re.compile(r"^\s*(?:\$\s+)?python3? ((?:benchmarks|examples)/[\w/]+\.py)\b(.*)$")
_INLINE_SCRIPT = re.compile(r"`(python3? (?:benchmarks|examples)/[^`]+)`")
#: A line a shell would run (what a block that is neither run nor excluded must not hold).
_SHELL = re.compile(
    r"^\s*(?:\$\s+)?(?:python3?|pip3?|jupyter|bash|sh|cd|git|conda|uv|mkdocs|pytest|export)\s"
)
_DATA = ("yaml", "yml", "json", "toml", "xml", "ini")
_NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+(?:\.\d+)?|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")


def _key(block: Block) -> tuple[str, str]:
    first = next((line.strip() for line in block.lines if line.strip()), "")
    return block.doc, first


@dataclass(frozen=True)
class Command:
    """One documented ``rsrkit`` command line (continuation lines joined), with the output
    the document shows for it (a ``text`` block right after its block), if any."""

    doc: str
    line: int
    text: str
    output: Block | None = None

    @property
    def argv(self) -> list[str]:
        words = shlex.split(self.text.replace("\\\n", " "), comments=True)
        if words[0] == "$":
            words = words[1:]
        return words[1:]  # after "rsrkit"

    @property
    def id(self) -> str:
        return f"{self.doc}:{self.line}"


def _runnable(block: Block) -> bool:
    return _key(block) not in EXCLUDED


def _joined(block: Block) -> list[tuple[int, str]]:
    """(line number, line) of a block, a trailing backslash joining the next line."""
    out, k = [], 0
    while k < len(block.lines):
        first, text = k, block.lines[k]
        while text.rstrip().endswith("\\") and k + 1 < len(block.lines):
            k += 1
            text = text.rstrip() + "\n" + block.lines[k]
        out.append((block.start + first, text))
        k += 1
    return out


def _output_after(found: list[Block], k: int) -> Block | None:
    """The ``text`` block right after block k (one blank line between), if any."""
    if k + 1 >= len(found) or found[k + 1].info != "text":
        return None
    closing = found[k].start + len(found[k].lines)  # the closing fence's line
    return found[k + 1] if found[k + 1].start - 1 - closing <= 2 else None


def commands(path: Path) -> list[Command]:
    """The ``rsrkit`` command lines of a document's (non-Python) code blocks."""
    out = []
    found = blocks(path)
    for k, block in enumerate(found):
        if block.is_python or not _runnable(block):
            continue
        mine = [
            Command(block.doc, line, text.strip())
            for line, text in _joined(block)
            if _COMMAND.match(text)
        ]
        if mine and (shown := _output_after(found, k)) is not None:
            last = mine[-1]
            mine[-1] = Command(last.doc, last.line, last.text, shown)
        out += mine
    return out


def python_blocks(path: Path) -> list[Block]:
    return [b for b in blocks(path) if b.is_python and _runnable(b)]


ALL_COMMANDS = [c for path in DOCUMENTS for c in commands(path)]
PYTHON_DOCS = [path for path in DOCUMENTS if python_blocks(path)]
ALL_BLOCKS = [b for path in PYTHON_DOCS for b in python_blocks(path)]


# -- the extraction cannot pass by finding nothing --------------------------------------------
def test_the_extractor_finds_the_documented_lines():
    readme = [c for c in ALL_COMMANDS if c.doc == "README.md"]
    assert len(readme) >= 3, readme
    assert len([b for b in ALL_BLOCKS if b.doc == "README.md"]) >= 1
    assert len(ALL_COMMANDS) >= 12 and len(ALL_BLOCKS) >= 4, (ALL_COMMANDS, ALL_BLOCKS)
    assert {c.argv[0] for c in ALL_COMMANDS} >= {"explore", "view", "export-mjcf", "dof"}
    # the excluded block is the one CI runs, and still what .ci/run expects
    first = blocks(ROOT / "README.md")[0]
    assert [line for line in first.lines if line.strip()] == [
        'python -m pip install -e ".[dev]" && rsrkit demo',
        "python -m pytest",
    ]


def test_no_documented_rsrkit_command_hides_inside_another_line():
    """A command chained after another (``cd x && rsrkit ...``) would not be run here:
    documents give each on its own line."""
    hidden = [
        f"{b.doc}:{b.start + k}: {line}"
        for path in DOCUMENTS
        for b in filter(_runnable, blocks(path))
        if not b.is_python
        for k, line in enumerate(b.lines)
        if _EMBEDDED.search(line) and not _COMMAND.match(line)
    ]
    assert not hidden, hidden


def test_every_block_is_run_checked_used_or_excluded():
    """No documented code goes unseen: a block is run (Python, ``rsrkit`` lines), is the
    output of the commands before it (compared), is a data block a named test uses as
    written, or is excluded for a stated reason; any other block holds no command line."""
    unseen, used, keys = [], {}, set()
    for path in DOCUMENTS:
        found = blocks(path)
        outputs = {id(b) for k in range(len(found)) if (b := _output_after(found, k))}
        for block in found:
            keys.add(_key(block))
            if block.is_python or not _runnable(block) or id(block) in outputs:
                continue
            if block.info.lower() in _DATA:
                test = USED_AS_WRITTEN.get(_key(block))
                if test is None:
                    unseen.append(f"{block.doc}:{block.start}: a {block.info} block no test uses")
                else:
                    used[_key(block)] = test
                continue
            for line, text in _joined(block):
                if _COMMAND.match(text) or _SCRIPT.match(text):
                    continue  # run, or checked below
                if _SHELL.match(text):
                    unseen.append(f"{block.doc}:{line}: {text.strip()!r}: not run, not excluded")
    assert not unseen, "\n".join(unseen)
    assert set(EXCLUDED) <= keys and set(USED_AS_WRITTEN) <= keys, "a stale exclusion"
    assert all(EXCLUDED.values())
    for (doc, _), test in used.items():  # the test reads the block from the document
        source = (ROOT / test).read_text(encoding="utf-8")
        assert doc in source and "block_of(" in source, f"{test} does not read {doc}'s block"


def _documented_scripts() -> list[tuple[str, str]]:
    """(where, the command) of every ``python benchmarks/...`` or ``examples/...`` line
    and inline span of the documents."""
    out = []
    for path in DOCUMENTS:
        for block in filter(_runnable, blocks(path)):
            if not block.is_python:
                lines = _joined(block)
                out += [(f"{block.doc}:{n}", s.strip()) for n, s in lines if _SCRIPT.match(s)]
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            out += [(f"{path.relative_to(ROOT)}:{number}", s) for s in _INLINE_SCRIPT.findall(line)]
    return out


def test_documented_scripts_exist_with_their_options():
    """Benchmark and example runs (minutes each, outside the suite) name a script of the
    repository and only options its argument parser defines."""
    found, wrong = _documented_scripts(), []
    for where, command in found:
        m = _SCRIPT.match(command)
        assert m, f"{where}: {command!r}"
        script = ROOT / m.group(1)
        if not script.is_file():
            wrong.append(f"{where}: no {m.group(1)}")
            continue
        source = script.read_text(encoding="utf-8")
        for option in re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", m.group(2)):
            if f'"{option}"' not in source:
                wrong.append(f"{where}: {m.group(1)} defines no {option}")
    assert len(found) >= 10, found
    assert not wrong, "\n".join(wrong)


def _same_output(printed: str, shown: Block) -> str:
    """ "" when ``printed`` is the document's ``shown`` output (each number within one unit
    of the last digit shown), else the first line that differs."""
    got = [line.rstrip() for line in printed.rstrip("\n").splitlines()]
    want = [line.rstrip() for line in shown.lines]
    while want and not want[-1]:
        want.pop()
    if len(got) != len(want):
        return f"{len(got)} lines printed, {len(want)} shown:\n" + "\n".join(got)
    for k, (a, b) in enumerate(zip(got, want, strict=True)):
        if _NUMBER.split(a) != _NUMBER.split(b) or len(_NUMBER.findall(a)) != len(
            _NUMBER.findall(b)
        ):
            return f"line {shown.start + k}: printed {a!r}, shown {b!r}"
        for x, y in zip(_NUMBER.findall(a), _NUMBER.findall(b), strict=True):
            _, dot, decimals = y.lower().partition("e")[0].partition(".")
            if not dot and "e" not in y.lower():  # a count: exactly
                if x != y:
                    return f"line {shown.start + k}: printed {x} where {y} is shown: {a!r}"
                continue
            unit = 10.0 ** (int(y.lower().partition("e")[2] or 0) - len(decimals))
            if abs(float(x) - float(y)) > unit * (1 + 1e-6):
                return f"line {shown.start + k}: printed {x} where {y} is shown: {a!r}"
    return ""


def _subcommands() -> dict[str, set[str]]:
    parser = build_parser()
    action = next(a for a in parser._actions if a.dest == "command")
    return {
        name: {s for a in sub._actions for s in a.option_strings}
        for name, sub in action.choices.items()
    }


def test_inline_synopses_name_existing_subcommands_and_options():
    """The prose's ``rsrkit COMMAND ...`` spans are synopses, not run: each names a real
    subcommand, and every ``--option`` it shows exists on it."""
    known = _subcommands()
    wrong, checked = [], 0
    for path in DOCUMENTS:
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            for span in _INLINE.findall(line):
                words = span.split()
                where = f"{path.relative_to(ROOT)}:{number}: `{span}`"
                checked += 1
                if words[1] in ("--version", "--help", "COMMAND"):
                    continue
                if words[1] not in known:
                    wrong.append(f"{where}: no subcommand {words[1]!r}")
                    continue
                options = set(re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", span))
                wrong += [f"{where}: {words[1]} has no {o}" for o in options - known[words[1]]]
    assert checked >= 20, checked
    assert not wrong, "\n".join(wrong)


# -- running them -------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    """A fresh folder where the repository's data folders are links: the repository root
    as a newcomer sees it, minus the files a command could overwrite."""
    folder = tmp_path_factory.mktemp("docs")
    for name in LINKED:
        if (ROOT / name).exists():
            (folder / name).symlink_to(ROOT / name, target_is_directory=True)
    return folder


def _outputs(command: Command, workdir: Path) -> list[Path]:
    argv, out = command.argv, []
    for k, word in enumerate(argv[:-1]):
        if word in OUTPUT_OPTIONS:
            target = workdir / argv[k + 1]
            assert target.resolve().is_relative_to(workdir.resolve()), (
                f"{command.id}: {word} {argv[k + 1]} writes into the repository"
            )
            out.append(target)
    return out


#: Environment variable marking the processes a run starts, and every one they start
#: in turn (a meshcat server runs in a session of its own: only the mark follows it).
_MARK = "RSRKIT_DOCUMENTED_LINE"


def _marked(mark: str) -> list[int]:
    """Processes whose environment carries ``_MARK=mark`` (Linux /proc; empty elsewhere)."""
    needle = f"{_MARK}={mark}".encode()
    found = []
    for environ in Path("/proc").glob("[0-9]*/environ"):
        try:
            if needle in environ.read_bytes().split(b"\0"):
                found.append(int(environ.parent.name))
        except (OSError, ValueError):  # gone, or not ours
            continue
    return found


def _no_process_left(mark: str, what: str) -> None:
    deadline = time.monotonic() + 15.0
    while (left := _marked(mark)) and time.monotonic() < deadline:
        time.sleep(0.1)
    for pid in left:  # ours: they carry the mark this test gave
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert not left, f"{what} left processes behind: {left}"


def _rsrkit() -> str:
    found = shutil.which("rsrkit") or str(Path(sys.executable).with_name("rsrkit"))
    if not Path(found).exists():
        pytest.fail("the rsrkit script is not installed: pip install -e '.[dev]'")
    return found


def _env(mark: str) -> dict[str, str]:
    return {**os.environ, "MPLBACKEND": "Agg", "PYTHONUNBUFFERED": "1", _MARK: mark}


def _answers(url: str) -> int:
    with urllib.request.urlopen(url, timeout=30) as reply:
        reply.read()
        return reply.status


def _serve_and_stop(command: Command, workdir: Path) -> None:
    mark = uuid.uuid4().hex
    proc = subprocess.Popen(
        [_rsrkit(), *command.argv],
        cwd=workdir,
        env=_env(mark),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    try:
        deadline, printed, url = time.monotonic() + SERVE_TIMEOUT, "", None
        while url is None and time.monotonic() < deadline and proc.poll() is None:
            ready, _, _ = select.select([proc.stdout], [], [], 0.5)
            if ready:
                printed += proc.stdout.readline()
                m = re.search(r"https?://\S+", printed)
                url = m.group(0) if m else None
        assert url, f"{command.id}: no URL printed (exit {proc.poll()}): {printed!r}"
        host = urllib.parse.urlsplit(url).hostname
        assert host == "127.0.0.1", f"{command.id}: serves on {host}, not loopback"
        assert _answers(url) == 200
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    # 130 is the shell's code for Ctrl-C (rsrkit.cli.main's); 0 would be as clean
    assert proc.returncode in (0, 130), f"{command.id}: exit {proc.returncode} after SIGINT: {err}"
    assert "Traceback" not in err, err
    # its port is free again: nothing of it is left to hold one (asking the URL would
    # not tell: another program may take the port the moment it is free)
    _no_process_left(mark, command.id)


@pytest.mark.parametrize("command", ALL_COMMANDS, ids=lambda c: c.id)
def test_a_documented_command_runs(command, workdir, monkeypatch, capsys):
    if command.argv[0] in SERVERS:
        _serve_and_stop(command, workdir)
        return
    outputs = _outputs(command, workdir)
    monkeypatch.chdir(workdir)
    code = main(command.argv)
    out, err = capsys.readouterr()
    assert code == 0, f"{command.id}: `{command.text}` exited {code}: {err[-2000:]}"
    missing = [str(p.relative_to(workdir)) for p in outputs if not p.exists()]
    assert not missing, f"{command.id}: did not write {missing}; printed {out[-1000:]}"
    if command.output is not None:
        differs = _same_output(out, command.output)
        assert not differs, f"{command.id}: not the output the document shows: {differs}"


#: Runs the blocks it reads as JSON on stdin in one namespace, one JSON line per block
#: into the file named by argv[1].
_RUNNER = r"""
import json, linecache, sys, traceback
blocks = json.load(sys.stdin)
namespace = {"__name__": "__main__"}
with open(sys.argv[1], "w") as report:
    for doc, start, source in blocks:
        text = "\n" * (start - 1) + source + "\n"
        linecache.cache[doc] = (len(text), None, text.splitlines(True), doc)  # for tracebacks
        try:
            exec(compile(text, doc, "exec"), namespace)
            result = ""
        except BaseException:
            result = traceback.format_exc()
        report.write(json.dumps(result) + "\n")
        report.flush()
"""


def _run_blocks(doc: str, workdir: Path, report: Path) -> None:
    """Run a document's Python blocks in one fresh interpreter in ``workdir``; write one
    JSON line per block to ``report`` ("" or the traceback)."""
    todo = python_blocks(ROOT / doc)
    partial = report.with_suffix(".partial")
    mark = uuid.uuid4().hex
    proc = subprocess.Popen(
        [sys.executable, "-c", _RUNNER, str(partial)],
        cwd=workdir,
        env=_env(mark),
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    try:
        source = [(b.doc, b.start, "\n".join(b.lines)) for b in todo]
        _, err = proc.communicate(json.dumps(source), timeout=600)
    finally:
        if proc.poll() is None:
            proc.kill()
            _, err = proc.communicate()
    results = partial.read_text().splitlines() if partial.exists() else []
    died = json.dumps(f"the interpreter died (exit {proc.returncode}): {err[-3000:]}")
    results += [died] * (len(todo) - len(results))
    partial.write_text("".join(line + "\n" for line in results))
    partial.replace(report)
    _no_process_left(mark, f"the Python blocks of {doc}")


@pytest.fixture(scope="module")
def python_sessions(workdir, tmp_path_factory):
    """Each document's Python blocks, run once per test run (by whichever pytest-xdist
    worker asks first; the others wait and read): per block, "" or its traceback."""
    base = tmp_path_factory.getbasetemp()
    shared = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base

    def run(doc: str) -> list[str]:
        name = doc.replace("/", "_")
        report = shared / f"documented-{name}.results"
        with open(shared / f"documented-{name}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if not report.exists():
                _run_blocks(doc, workdir, report)
        return [json.loads(line) for line in report.read_text().splitlines()]

    return run


@pytest.mark.parametrize("block", ALL_BLOCKS, ids=lambda b: f"{b.doc}:{b.start}")
def test_a_documented_python_block_runs(block, python_sessions):
    mine = python_blocks(ROOT / block.doc)
    results = python_sessions(block.doc)
    k = mine.index(block)
    earlier = [f"{b.doc}:{b.start}" for b, r in zip(mine[:k], results[:k], strict=True) if r]
    assert not results[k], (
        f"{block.doc}:{block.start} fails"
        + (f" (after earlier blocks failed: {earlier})" if earlier else "")
        + f":\n{results[k]}"
    )
