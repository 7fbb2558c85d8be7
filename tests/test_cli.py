"""The command line: generate, demo, and one-line errors."""

from __future__ import annotations

import subprocess
import sys

from rsrkit.cli import main

from .conftest import ROOT


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "rsrkit", *args], capture_output=True, text=True, timeout=300
    )


def test_generate_reproduces_the_committed_folders(tmp_path):
    assert main(["generate", "--out", str(tmp_path)]) == 0
    for name in ("rsr_single", "rsr_double", "rsr_double_uncoupled"):
        for f in ("robot.urdf", "robot.yaml"):
            assert (tmp_path / name / f).read_bytes() == (ROOT / "urdf" / name / f).read_bytes()


def test_generate_with_custom_dimensions(tmp_path):
    assert (
        main(["generate", "--out", str(tmp_path), "--base-radius", "0.05", "--link-length", "0.03"])
        == 0
    )
    text = (tmp_path / "rsr_single" / "robot.yaml").read_text()
    assert "base_radius: 0.05" in text and "link_length: 0.03" in text


def test_bad_dimension_is_one_line_on_stderr(tmp_path):
    result = run("generate", "--out", str(tmp_path), "--base-radius", "-1", "--link-length", "0.03")
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "base_radius" in lines[0]


def test_demo_reports_the_three_models(tmp_path):
    result = run("demo", "--out", str(tmp_path))
    assert result.returncode == 0, result.stderr
    for name in ("rsr_single", "rsr_double", "rsr_double_uncoupled"):
        assert name in result.stdout
    assert "nv 12, loop rows 9" in result.stdout
    assert "nv 24, loop rows 18" in result.stdout
