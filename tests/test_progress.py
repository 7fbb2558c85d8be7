"""Long commands show a tqdm bar on a terminal, and none in a pipe or with ``--json``.

Each command runs in this process (``rsrkit.cli.main``) at a tiny size, with stderr a fake
terminal (``isatty()`` True), a plain stream (a pipe or a file) or a terminal with
``--json``: the bar's label must be on the terminal only. The rule is in one place
(rsrkit._progress, decided per command by rsrkit.cli.progress).
"""

from __future__ import annotations

import io
import os
import sys
import time

import numpy as np
import pytest

import rsrkit
from rsrkit import _progress
from rsrkit.cli import main

from .robot_corpus import GEPETTO


class _Terminal(io.StringIO):
    """A stderr that says it is a terminal."""

    def isatty(self) -> bool:
        return True


class _Pipe(io.StringIO):
    def isatty(self) -> bool:
        return False


def _stderr(monkeypatch, argv: list[str], stream: io.StringIO) -> str:
    """What ``rsrkit ARGV`` writes on ``stream`` as stderr, its bars drawn at once (the
    tiny runs here end before :data:`rsrkit._progress.DELAY`)."""
    monkeypatch.setattr(sys, "stderr", stream)
    monkeypatch.setattr(_progress, "DELAY", 0.0)
    code = main(argv)
    monkeypatch.undo()
    assert code == 0, stream.getvalue()[-2000:]
    return stream.getvalue()


def _poses(tmp_path) -> str:
    mech = rsrkit.load("rsr_single")
    home = mech.motor_values(mech.q0)
    rows = [home + d for d in (0.0, 0.01, 0.02)]
    path = tmp_path / "poses.csv"
    lines = [",".join(mech.actuation.motors), *(",".join(map(repr, map(float, r))) for r in rows)]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def _motor_csv(tmp_path) -> str:
    mech = rsrkit.load("rsr_single")
    t = np.linspace(0.0, 0.05, 6)
    motors = mech.motor_values(mech.q0) + np.outer(np.sin(40.0 * t), [0.05, -0.03, 0.02])
    path = tmp_path / "motors.csv"
    rows = [",".join(repr(float(v)) for v in (tk, *m)) for tk, m in zip(t, motors, strict=True)]
    path.write_text(",".join(["time", *mech.actuation.motors]) + "\n" + "\n".join(rows) + "\n")
    return str(path)


#: (id, argv builder, the bar's label, whether the command has --json)
COMMANDS = [
    (
        "design",
        lambda tmp: ["design", "--budget", "2", "--samples", "20", "--serial"],
        "design evaluations",
        True,
    ),
    ("workspace", lambda tmp: ["workspace", "--samples", "1000"], "workspace sweep", True),
    (
        "workspace-model",
        lambda tmp: ["workspace", "--model", str(GEPETTO / "5bar_linkage"), "--samples", "5"],
        "5bar_linkage workspace",
        True,
    ),
    (
        "trajectory",
        lambda tmp: ["trajectory", "--start", "0", "--stop", "0.02"],
        "simulating rsr_single",
        True,
    ),
    (
        "trajectory-csv",
        lambda tmp: ["trajectory", "--model", "rsr_single", "--csv", _motor_csv(tmp)],
        "simulating rsr_single",
        True,
    ),
    (
        "torques",
        lambda tmp: ["torques", "--mechanism", "single", "--pose-file", _poses(tmp)],
        "torques",
        True,
    ),
]


@pytest.mark.parametrize(
    ("argv", "label", "has_json"),
    [c[1:] for c in COMMANDS],
    ids=[c[0] for c in COMMANDS],
)
def test_a_bar_on_a_terminal_none_in_a_pipe_or_with_json(
    argv, label, has_json, monkeypatch, tmp_path, capsys
):
    words = argv(tmp_path)
    shown = _stderr(monkeypatch, words, _Terminal())
    assert f"{label}: " in shown, shown[-500:]
    assert f"{label}:" not in _stderr(monkeypatch, words, _Pipe())
    if has_json:
        assert f"{label}:" not in _stderr(monkeypatch, [*words, "--json"], _Terminal())
    capsys.readouterr()


def test_the_rule_outside_a_command_and_its_override(monkeypatch):
    monkeypatch.setattr(sys, "stderr", _Terminal())
    assert _progress.shown(None, long=True) and not _progress.shown(None, long=False)
    assert not _progress.shown(False, long=True) and _progress.shown(True, long=False)
    with _progress.decided(False):
        assert not _progress.shown(None, long=True) and _progress.shown(True)
    with _progress.decided(True):
        assert _progress.shown(None, long=False)
    monkeypatch.setattr(sys, "stderr", _Pipe())
    assert not _progress.shown(None, long=True)
    assert _progress.bar([1, 2], desc="x", unit="u") == [1, 2]  # the iterable itself


def test_quick_work_leaves_no_bar_and_slow_work_draws_one(monkeypatch):
    """Left to the rule, a bar draws only once the work has lasted DELAY: the quick
    sweeps inside ``rsrkit demo`` leave no line behind; a longer one draws."""
    monkeypatch.setattr(_progress, "DELAY", 0.2)
    stream = _Terminal()
    monkeypatch.setattr(sys, "stderr", stream)
    with _progress.decided(True):
        for _ in _progress.bar(range(3), desc="quick", unit="u"):
            pass
        for _ in _progress.bar(range(3), desc="slow", unit="u"):
            time.sleep(0.15)
    assert "quick" not in stream.getvalue() and "slow: " in stream.getvalue()


def _read_all(fd: int, until: str, timeout: float = 10.0) -> str:
    """What the pseudo-terminal's other end has received, read until ``until`` shows or
    nothing more comes (a loaded machine delivers the last writes late)."""
    import select

    text, deadline = "", time.monotonic() + timeout
    while until not in text and time.monotonic() < deadline:
        ready, _, _ = select.select([fd], [], [], 0.5)
        if not ready:
            if text:
                break
            continue
        text += os.read(fd, 65536).decode()
    return text


def test_a_terminal_without_a_size_still_gets_a_bar(monkeypatch):
    """A fresh pseudo-terminal reports 0 x 0 (as under `script`, where the issue's run
    showed no bar): tqdm alone draws nothing there; the bar gets 80 x 24."""
    master, slave = os.openpty()
    try:
        assert tuple(os.get_terminal_size(slave)) == (0, 0)
        with os.fdopen(slave, "w", buffering=1, closefd=False) as stream:
            monkeypatch.setattr(sys, "stderr", stream)
            for _ in _progress.bar(range(3), progress=True, desc="sized", unit="u"):
                pass
            stream.flush()
            monkeypatch.undo()
        drawn = _read_all(master, until="sized: 100%")
    finally:
        os.close(slave)
        os.close(master)
    assert "sized: 100%" in drawn, repr(drawn)
