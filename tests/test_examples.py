"""The example scripts run as a newcomer would run them, and print what they claim."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _run(name: str, *args: str, cwd: Path) -> str:
    run = subprocess.run(
        [sys.executable, str(EXAMPLES / name), *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    assert "Traceback" not in run.stderr
    return run.stdout


def test_every_example_is_tested():
    tested = {"load_and_solve.py", "any_robot.py", "dof_report.py", "view.py", "trajectory.py"}
    assert {p.name for p in EXAMPLES.glob("*.py")} == tested


def test_load_and_solve(tmp_path):
    out = _run("load_and_solve.py", cwd=tmp_path)
    assert "mode designed" in out and "IK inputs [40. 45. 50.] deg" in out


def test_any_robot(tmp_path):
    out = _run("any_robot.py", cwd=tmp_path)
    assert "12 motors" in out and "IK reached it to" in out and "mobility 12" in out


def test_dof_report(tmp_path):
    out = _run("dof_report.py", cwd=tmp_path)
    assert out.count("mobility") >= 3 and "2R1T" in out


@pytest.mark.parametrize("name", ["page.html"])
def test_view_writes_an_offline_page(tmp_path, name):
    out = _run("view.py", name, cwd=tmp_path)
    page = tmp_path / name
    assert page.is_file() and page.stat().st_size > 100_000 and str(name) in out


def test_trajectory(tmp_path):
    out = _run("trajectory.py", cwd=tmp_path)
    assert "1000 steps" in out and "mm" in out
