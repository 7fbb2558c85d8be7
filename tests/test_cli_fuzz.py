"""Every subcommand x every option x hostile values (issue 20): exit 2 with one line on
stderr naming the value, or success; never a traceback, never a hang.

The options are discovered from the argparse parser itself, so a new option is fuzzed
without touching this file. Each case runs ``rsrkit.cli.main`` in-process under a time
guard; the base command line of each subcommand asks for little work (few frames,
samples, a short window), so an accepted value costs little. The servers (``explore``,
``view``) and the design search are replaced by stand-ins that record that the command
went on to serve or search: reaching them with a hostile value is a failure (a value that
should have been refused first), except for values that are valid there.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import signal
from pathlib import Path

import pytest

import rsrkit.cli as cli

#: Hostile values by the kind of option (paths are made concrete per case, see _concrete).
NUMBERS = ["nan", "inf", "-inf", "1e308", "-0", "", "-5"]
COUNTS = ["1e20", "99999999999999999999", "-5", "-0", "nan", "", "1.5"]
PATHS = ["/proc/x", "/dev/full", "/nonexistent/dir/f", "{file}", "{folder}", "a" * 300, ""]
WORDS = ["", "a" * 300, "nan", "-5"]
CHOICES = ["", "nope"]
#: Values no option takes (a non-finite number, a huge count, a device, /proc): a success
#: with one of them, or reaching the work (a server, the search, drawing), means it was
#: ignored or not refused.
NEVER_VALID = {
    "nan",
    "inf",
    "-inf",
    "1e308",
    "1e20",
    "99999999999999999999",
    "/dev/full",
    "/proc/x",
}
#: Metavars of options that name a file or a folder.
PATH_METAVARS = {"FILE", "DIR", "FOLDER", "PATH", "CSV", "IN", "OUT", "ADDR"}
#: Longest time a case may take [s] (the cheap base commands take well under a second).
CASE_SECONDS = 20.0

#: Arguments that keep each subcommand's work small when a value is accepted.
BASE = {
    "demo": [],
    "generate": [],
    "fk": ["--beta", "1", "1", "1"],
    "ik": ["--height", "0.06"],
    "dof": [],
    "trajectory": ["--stop", "0.05", "--knot-step", "0.01"],
    "workspace": ["--samples", "30", "--volume-points", "0"],
    "design": ["--serial", "--budget", "2", "--samples", "20"],
    "view": [],
    "explore": [],
    "export-html": ["--out", "{tmp}/page.html"],
    "plot": ["pose", "--out", "{tmp}/p.png", "--frames", "3"],
    "export-mjcf": ["--out", "{tmp}/m.xml"],
    "torques": [],
    "convert": ["{models}/rsr_single", "{tmp}/converted"],
    "calibrate": [
        "--model",
        str(Path(__file__).parent / "data" / "robots" / "5bar_linkage_iso3d"),
        "--measurements",
        str(Path(__file__).parent / "data" / "calibration" / "five_bar.csv"),
    ],
    "calibrate-plan": ["--poses", "1", "--candidates", "4"],
}

#: Known open cases, each with its reason: (command, option, value) -> reason (none now:
#: an entry here is an xfail(strict=True), so a fixed case fails until it is removed).
KNOWN_OPEN: dict[tuple[str, str, str], str] = {}


def _subcommands() -> dict[str, argparse.ArgumentParser]:
    (sub,) = [a for a in cli.build_parser()._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(sub.choices)


def _options(parser: argparse.ArgumentParser) -> list[argparse.Action]:
    return [
        a
        for a in parser._actions
        if a.option_strings
        and a.nargs != 0
        and not isinstance(a, (argparse._HelpAction, argparse._VersionAction))
    ]


def _positionals(parser: argparse.ArgumentParser) -> list[argparse.Action]:
    return [a for a in parser._actions if not a.option_strings]


def _cases() -> list[tuple[str, str, str]]:
    out = []
    for command, parser in _subcommands().items():
        assert command in BASE, f"new subcommand {command}: give it a cheap base command line"
        for action in _options(parser) + _positionals(parser):
            name = action.option_strings[0] if action.option_strings else action.dest
            for value in _hostile(action):
                out.append((command, name, value))
    return out


def _hostile(action: argparse.Action) -> list[str]:
    """The hostile values of an option, by what it takes."""
    from rsrkit.cli.options import count

    if action.choices:
        return CHOICES
    if action.type is count or action.type is int:
        return COUNTS
    if action.type is float:
        return NUMBERS
    if str(action.metavar or "").split(".")[0].split("[")[0] in PATH_METAVARS:
        return PATHS
    return WORDS + NUMBERS[:3]


class _WentOn(Exception):
    """The command reached a server or the design search."""


def _stand_ins(monkeypatch) -> None:
    """Servers, the design search and the demo's report replaced by _WentOn; the parser
    and the registered models built once (they cost 30 and 55 ms a case otherwise)."""
    import functools

    import rsrkit.cli as cli
    import rsrkit.cli._robot as robot
    import rsrkit.cli.demo as demo
    import rsrkit.cli.design as design
    import rsrkit.cli.plot as plot
    import rsrkit.viz.explorer.server as explorer_server
    import rsrkit.viz.html_export as html_export
    import rsrkit.viz.viewer as viewer
    from rsrkit.rsr.registry import MODELS, load

    def went_on(*_args, **_kwargs):
        raise _WentOn

    @functools.cache
    def registered(name, **kwargs):
        return load(name, **kwargs)

    def cached_load(name, **kwargs):
        if isinstance(name, str) and name in MODELS:
            return registered(name, **kwargs)
        return load(name, **kwargs)

    monkeypatch.setattr(cli, "build_parser", functools.cache(cli.build_parser))
    monkeypatch.setattr(robot, "load", cached_load)
    monkeypatch.setattr(demo, "run_demo", went_on)
    # drawing and page building come after every check: their cost is not what is tested
    for name in ("plot_pose", "plot_singular_values", "plot_workspace", "error_figure"):
        monkeypatch.setattr(plot, name, went_on)
    monkeypatch.setattr(html_export, "export_html", went_on)

    # the explorer checks its port, then binds: the stand-in takes the place of the bind
    monkeypatch.setattr(explorer_server.tornado.netutil, "bind_sockets", went_on)
    monkeypatch.setattr(viewer, "show", went_on)
    monkeypatch.setattr(design, "search", went_on)
    monkeypatch.setattr(design, "dask_client", went_on)


def _argv(command: str, name: str, value: str, tmp: Path) -> list[str]:
    parser = _subcommands()[command]
    from rsrkit import models_dir

    base = [a.format(tmp=tmp, models=models_dir()) for a in BASE[command]]
    action = next(
        a for a in _options(parser) + _positionals(parser) if name in (*a.option_strings, a.dest)
    )
    if not action.option_strings:  # a positional: replace it in the base line
        index = _positionals(parser).index(action)
        base[index] = value
        return [command, *base]
    # the option replaces its base value, if any
    if name in base:
        at = base.index(name)
        end = at + 1
        while end < len(base) and not base[end].startswith("--"):
            end += 1
        base = base[:at] + base[end:]
    count = action.nargs if isinstance(action.nargs, int) else 3 if action.nargs == "+" else 1
    return [command, *base, name, *([value] * count)]


def _run(argv: list[str]) -> tuple[int, str, bool]:
    """(exit code, stderr, went on to serve/search) of ``rsrkit argv`` under a time guard."""
    err, out = io.StringIO(), io.StringIO()

    def expired(*_):
        raise TimeoutError(f"rsrkit {' '.join(argv)[:200]} took more than {CASE_SECONDS} s")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.setitimer(signal.ITIMER_REAL, CASE_SECONDS)
    went_on = False
    try:
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
            try:
                code = cli.main(argv)
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else 2
            except _WentOn:
                code, went_on = 0, True
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    return code, err.getvalue(), went_on


def _concrete(value: str, tmp: Path) -> str:
    a_file = tmp / "a_file.txt"
    a_file.write_text("not a folder, not a model\n")
    folder = tmp / "a_folder"
    folder.mkdir(exist_ok=True)
    return value.format(file=a_file, folder=folder)


@pytest.fixture(scope="module")
def guarded(tmp_path_factory):
    """(tmp folder, monkeypatch) with the servers and the search replaced, once."""
    monkeypatch = pytest.MonkeyPatch()
    _stand_ins(monkeypatch)
    tmp = tmp_path_factory.mktemp("fuzz")
    monkeypatch.chdir(tmp)  # default outputs (generate's urdf/, demo's rsrkit-out/) land here
    yield tmp
    monkeypatch.undo()


def _check(command: str, name: str, value: str, tmp: Path) -> None:
    case = tmp / f"{command}{name}".replace("-", "_").replace("/", "_")
    case.mkdir(exist_ok=True)
    concrete = _concrete(value, case)
    if value == "/nonexistent/dir/f" and _is_output(command, name):
        concrete = str(case / "nonexistent" / "dir" / "f")  # a folder to create: valid
    argv = _argv(command, name, concrete, case)
    code, err, _went_on = _run(argv)
    assert "Traceback" not in err, err
    if code == 0:
        assert value not in NEVER_VALID, (
            f"rsrkit {' '.join(argv)[:300]}: {value[:40]!r} was accepted (a success, or the "
            "command went on to serve, search or draw)"
        )
        return
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1, f"rsrkit {' '.join(argv)[:300]}: exit {code}: {err}"
    words = _names(name, concrete) + _metavars(command, name)
    named = any(word in lines[0] for word in words)
    assert named, (
        f"rsrkit {' '.join(argv)[:300]}: the line names neither {name} nor the value: {err}"
    )


def _names(name: str, value: str) -> list[str]:
    """What a line may name: the option, or the value as typed or as a number."""
    words = [name.lstrip("-"), name.upper()]
    if value:
        words.append(value[:40])
    with contextlib.suppress(ValueError, OverflowError):
        words += [f"{float(value):g}", f"{abs(float(value)):g}"]
    return words


def _metavars(command: str, name: str) -> list[str]:
    """A positional's metavar (convert's IN, OUT): how its messages name it."""
    parser = _subcommands()[command]
    return [str(a.metavar) for a in _positionals(parser) if a.dest == name and a.metavar]


def _is_output(command: str, name: str) -> bool:
    from rsrkit.cli.outputs import OUTPUTS

    return (command, name.lstrip("-").replace("-", "_")) in OUTPUTS


def _params():
    for command, name, value in _cases():
        reason = KNOWN_OPEN.get((command, name, value))
        marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
        yield pytest.param(command, name, value, marks=marks, id=f"{command} {name} {value[:20]!r}")


@pytest.mark.parametrize("command, name, value", list(_params()))
def test_hostile_value(guarded, command, name, value):
    _check(command, name, value, guarded)


@pytest.mark.parametrize("command", sorted(BASE))
def test_each_base_command_line_succeeds(guarded, command):
    """The cases differ from a valid command line by the hostile value alone."""
    case = guarded / f"base_{command}"
    case.mkdir()
    argv = [command, *(a.format(tmp=case, models=_models()) for a in BASE[command])]
    code, err, _ = _run(argv)
    assert code == 0, err


def _models() -> Path:
    from rsrkit import models_dir

    return models_dir()
