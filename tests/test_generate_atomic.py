"""``rsrkit generate`` never loses or mixes models (issue 10, item 11).

A subprocess runs the generator with a hook that kills it (SIGKILL) at one step of the
folder protocol; afterwards the folder holds exactly the old set or exactly the new one,
each model loadable, and the next run cleans what the killed one left.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.io.folder import write_models
from rsrkit.rsr.generator import generate
from rsrkit.rsr.registry import MODELS

from .conftest import ROOT

NAMES = ("rsr_double", "rsr_double_uncoupled", "rsr_single")
#: The steps of rsrkit._atomic.atomic_folder, in order: a kill before the exchange leaves
#: the old set, after it the new one (the two nearest the exchange are tested).
STEPS = ("locked", "filled", "flushed", "exchanged", "swapped")

KILLER = textwrap.dedent(
    """
    import os, signal, sys
    import rsrkit._atomic as atomic
    from rsrkit.cli import main

    step = sys.argv[1]

    def kill(name):
        if name == step:
            os.kill(os.getpid(), signal.SIGKILL)

    atomic._step = kill
    sys.exit(main(sys.argv[2:]))
    """
)


def _snapshot(out: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(out)): p.read_bytes()
        for p in sorted(out.rglob("*"))
        if p.is_file() and not p.name.startswith(".")
    }


def _set(out: Path, radius: float) -> dict[str, bytes]:
    """The exact files of the three models at base radius ``radius`` (others: paper)."""
    params = rsrkit.PAPER.with_(base_radius=radius, platform_radius=radius)
    folder = out.parent / f"reference-{radius}"
    if not folder.exists():
        designs = [rsrkit.StackDesign(params, d.layers, d.coupled) for d in MODELS.values()]
        write_models([generate(d) for d in designs], folder)
    return _snapshot(folder)


@pytest.mark.parametrize("step", ["flushed", "exchanged"])  # the last before, first after
def test_a_kill_at_any_step_leaves_the_old_set_or_the_new_one(tmp_path, step):
    out = tmp_path / "models"
    assert main(["generate", "--out", str(out)]) == 0
    old, new = _snapshot(out), _set(tmp_path, 0.05)
    assert old != new
    script = tmp_path / "killer.py"
    script.write_text(KILLER)
    argv = ["generate", "--out", str(out), "--base-radius", "0.05", "--link-length", "0.03924"]
    argv.append("--force")
    result = subprocess.run(
        [sys.executable, str(script), step, *argv], capture_output=True, timeout=300
    )
    assert result.returncode == -signal.SIGKILL, result.stderr
    after = _snapshot(out)
    assert after in (old, new), "a mixed or incomplete set"
    # where the kill fell decides which set it is
    assert after == (old if STEPS.index(step) < STEPS.index("exchanged") else new)
    for name in NAMES:
        rsrkit.load(out / name)  # each model complete and loadable
    # the next run removes what the killed one left beside the folder
    assert main(["generate", "--out", str(out), "--force"]) == 0
    assert _snapshot(out) == old
    assert not [p.name for p in tmp_path.iterdir() if p.name.startswith(".models.")]


def test_a_kill_between_the_two_renames_is_undone_by_the_next_run(tmp_path, monkeypatch):
    """Where the file system cannot exchange two folders, the target is renamed away
    before the new one comes in; a kill between the two renames leaves the old folder
    under .<name>.old-*, which the next run puts back."""
    import rsrkit._atomic as atomic

    out = tmp_path / "models"
    assert main(["generate", "--out", str(out)]) == 0
    old = _snapshot(out)
    monkeypatch.setattr(atomic, "_exchange", lambda a, b: False)

    class Killed(BaseException):
        pass

    def die(name):
        if name == "moved-old":
            raise Killed

    monkeypatch.setattr(atomic, "_step", die)
    with pytest.raises(Killed):
        main(["generate", "--out", str(out), "--base-radius", "0.05", "--link-length", "0.04",
              "--force"])  # fmt: skip
    # the process "died" here: no models folder, the old one beside it
    assert not out.exists()
    assert [p.name.startswith(".models.old-") for p in tmp_path.iterdir()].count(True) == 1
    monkeypatch.setattr(atomic, "_step", lambda name: None)
    assert main(["generate", "--out", str(out)]) == 0  # the old set, back: no --force needed
    assert _snapshot(out) == old
    assert not [p.name for p in tmp_path.iterdir() if p.name.startswith(".models.")]


def test_two_runs_at_once_do_not_interleave(tmp_path):
    """The second run waits on the lock: each run writes a whole set, the last one wins."""
    out = tmp_path / "models"
    assert main(["generate", "--out", str(out)]) == 0
    script = tmp_path / "slow.py"
    script.write_text(
        textwrap.dedent(
            """
            import sys, time
            import rsrkit._atomic as atomic
            from rsrkit.cli import main

            def slow(name):
                if name == "filled":
                    print("filled", flush=True)
                    time.sleep(3)

            atomic._step = slow
            sys.exit(main(sys.argv[1:]))
            """
        )
    )
    a = ["generate", "--out", str(out), "--base-radius", "0.05", "--link-length", "0.03924"]
    first = subprocess.Popen(
        [sys.executable, str(script), *a, "--force"], stdout=subprocess.PIPE, text=True
    )
    assert first.stdout.readline().strip() == "filled"  # the first holds the lock now
    second = subprocess.run(
        [sys.executable, "-m", "rsrkit", "generate", "--out", str(out), "--force"],
        capture_output=True,
        timeout=300,
    )
    assert first.wait(timeout=300) == 0 and second.returncode == 0
    assert _snapshot(out) == _set(tmp_path, rsrkit.PAPER.base_radius)


def test_custom_designs_never_silently_replace_other_models(tmp_path, capsys):
    out = tmp_path / "models"
    assert main(["generate", "--out", str(out)]) == 0
    before = _snapshot(out)
    custom = ["generate", "--out", str(out), "--base-radius", "0.06", "--link-length", "0.05"]
    assert main(custom) == 2
    err = capsys.readouterr().err
    assert "holds a different design" in err and "--force" in err and "--out" in err
    assert _snapshot(out) == before
    assert main([*custom, "--force"]) == 0
    assert _snapshot(out) != before
    # the shipped models are named as such
    shipped = ["generate", "--out", str(ROOT / "urdf"), "--base-radius", "0.06"]
    assert main([*shipped, "--link-length", "0.05"]) == 2
    assert "the models rsrkit.load ships" in capsys.readouterr().err


def test_generate_layers_writes_one_stack_and_keeps_the_others(tmp_path, capsys):
    out = tmp_path / "models"
    assert main(["generate", "--out", str(out)]) == 0
    assert main(["generate", "--out", str(out), "--layers", "3"]) == 0
    assert sorted(p.name for p in out.iterdir()) == sorted([*NAMES, "rsr_stack3"])
    stack = rsrkit.load(out / "rsr_stack3")
    reference = rsrkit.build(rsrkit.PAPER, layers=3)
    assert stack.design == reference.design and stack.nq == reference.nq
    # a folder that holds other things is not a model set: refused, untouched
    (out / "notes.txt").write_text("mine")
    assert main(["generate", "--out", str(out)]) == 2
    assert "not model folders" in capsys.readouterr().err
    assert (out / "notes.txt").read_text() == "mine"
    (out / "notes.txt").unlink()
    # so is a file of the user's in a model folder that would be rewritten (it was lost)
    (out / "rsr_single" / "notes.txt").write_text("mine too")
    before = _snapshot(out)
    assert main(["generate", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "rsr_single/notes.txt" in err and len(err.strip().splitlines()) == 1
    assert _snapshot(out) == before
    # a model folder not rewritten keeps what it holds
    assert main(["generate", "--out", str(out), "--layers", "3"]) == 0
    assert (out / "rsr_single" / "notes.txt").read_text() == "mine too"


def test_generated_folders_keep_normal_permissions(tmp_path):
    out = tmp_path / "models"
    assert main(["generate", "--out", str(out)]) == 0
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o777 & ~umask


def test_generate_keeps_a_repositorys_dot_entries(tmp_path):
    """Models kept under git: the output folder's .git and .gitignore survive a rewrite
    (they were dropped: the listing skipped dot entries, so the new folder lacked them)."""
    out = tmp_path / "models"
    assert main(["generate", "--out", str(out)]) == 0
    (out / ".gitignore").write_text("*.html\n")
    (out / ".git" / "objects").mkdir(parents=True)
    (out / ".git" / "HEAD").write_text("ref: refs/heads/main\n")
    (out / ".git" / "link").symlink_to("HEAD")
    assert main(["generate", "--out", str(out), "--layers", "3"]) == 0
    assert (out / ".gitignore").read_text() == "*.html\n"
    assert (out / ".git" / "HEAD").read_text() == "ref: refs/heads/main\n"
    assert (out / ".git" / "objects").is_dir() and (out / ".git" / "link").is_symlink()
    assert sorted(p.name for p in out.iterdir() if not p.name.startswith(".")) == sorted(
        [*NAMES, "rsr_stack3"]
    )
