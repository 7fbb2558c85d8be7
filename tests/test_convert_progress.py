"""``rsrkit convert`` shows its four stages as a bar on a terminal, and none in a pipe (the
rule of rsrkit._progress, as tests/test_progress.py checks for the other long commands);
in Python, ``convert(progress=...)`` decides."""

from __future__ import annotations

import io
import sys
from pathlib import Path

import pytest

from rsrkit import _progress
from rsrkit.cli import main
from rsrkit.core.io.convert import STAGES, convert

SOURCE = Path(__file__).resolve().parent / "data" / "robots" / "drake_four_bar"
LABEL = "converting drake_four_bar: "


class _Stream(io.StringIO):
    """A stderr that is a terminal or not."""

    def __init__(self, terminal: bool):
        super().__init__()
        self.terminal = terminal

    def isatty(self) -> bool:
        return self.terminal


@pytest.fixture
def stderr(monkeypatch):
    """Install a fake stderr (bars drawn at once: the conversion ends before DELAY)."""
    monkeypatch.setattr(_progress, "DELAY", 0.0)

    def install(terminal: bool) -> _Stream:
        stream = _Stream(terminal)
        monkeypatch.setattr(sys, "stderr", stream)
        return stream

    return install


@pytest.mark.parametrize("terminal", [True, False], ids=["terminal", "pipe"])
def test_the_command_shows_its_stages_on_a_terminal_only(stderr, terminal, tmp_path, capsys):
    stream = stderr(terminal)
    assert main(["convert", str(SOURCE), str(tmp_path / "out")]) == 0
    shown = stream.getvalue()
    if terminal:
        assert LABEL in shown and f"{len(STAGES)}/{len(STAGES)}" in shown, shown
        assert "written" in shown
    else:
        assert shown == ""
    # stdout carries only the report: the folder written, which loads.
    assert capsys.readouterr().out.strip() == str(tmp_path / "out")
    assert (tmp_path / "out" / "robot.urdf").is_file()


def test_in_python_the_argument_decides(stderr, tmp_path):
    stream = stderr(True)
    convert(SOURCE, tmp_path / "quiet", progress=False)
    assert stream.getvalue() == ""
    stream = stderr(False)
    convert(SOURCE, tmp_path / "asked", progress=True)
    assert LABEL in stream.getvalue()
