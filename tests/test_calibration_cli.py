"""``rsrkit calibrate`` on the command line: the report, the written folder, and one line
with exit code 2 for every bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

import rsrkit
from rsrkit.cli import main

from .reference.calibration import Perturbation, perturb_urdf, simulate, write_csv
from .robot_corpus import ROBOTS_DIR

FIVE_BAR = ROBOTS_DIR / "5bar_linkage_iso3d"


@pytest.fixture(scope="module")
def data_csv(tmp_path_factory):
    """12 poses of the five-bar with motor zeros off by 12 and -8 mrad (independent
    reference, 10 um noise)."""
    mech = rsrkit.load(FIVE_BAR)
    home = mech.motor_values(mech.q0)
    t = np.arange(12)[:, None] / 12
    readings = home + 0.3 * np.sin(2 * np.pi * np.array([1, 2]) * t + np.array([0.3, 1.1]))
    text = perturb_urdf(
        (FIVE_BAR / "robot.urdf").read_text(encoding="utf-8"),
        [Perturbation("mot1", offset=0.012), Perturbation("mot2", offset=-0.008)],
    )
    yaml = (FIVE_BAR / "robot.yaml").read_text(encoding="utf-8")
    sim = simulate(text, yaml, readings, "effector", mech.q0, 1e-5, 0)
    return write_csv(tmp_path_factory.mktemp("cli") / "data.csv", sim)


def test_calibrate_reports_the_offsets_and_writes_the_calibrated_folder(data_csv, tmp_path, capsys):
    out = tmp_path / "calibrated"
    args = ["calibrate", "--model", str(FIVE_BAR), "--measurements", str(data_csv)]
    assert main([*args, "--json", "--out", str(out)]) == 0
    report = json.loads(capsys.readouterr().out)
    found = {p["name"]: p for p in report["parameters"]}
    for name, truth in (("mot1.offset", 0.012), ("mot2.offset", -0.008)):
        assert abs(found[name]["value"] - truth) < 3 * found[name]["standard_error"]
    assert report["rms_after"] < 1.2e-5 < report["rms_before"]
    assert len(report["residuals_after"]) == 12 and report["unidentifiable"] == []
    assert (out / "robot.urdf").is_file() and rsrkit.load(out).name == "calibrated"
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "mot1.offset" in text and "residual RMS" in text


def _fails(args, capsys) -> str:
    assert main(args) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in captured.err, captured.err
    return lines[0]


def test_a_bad_row_is_one_line_naming_it(data_csv, tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    lines = data_csv.read_text(encoding="utf-8").splitlines()
    lines[4] = "0.1,nan,0,0,0"
    bad.write_text("\n".join(lines) + "\n", encoding="utf-8")
    line = _fails(["calibrate", "--model", str(FIVE_BAR), "--measurements", str(bad)], capsys)
    assert "line 5, column mot1: nan is not finite" in line


@pytest.mark.parametrize(
    ("cell", "said"),
    [
        # float() reads 0.1_2 as 0.12: refused with the file, the row and the column
        ("0.1_2", "line 5, column mot1: '0.1_2' is not a number"),
        # a stray CR: said in plain words, not as csv's "universal-newline mode"
        ("0.1\r", "line 5 holds a carriage return (CR) inside it"),
    ],
)
def test_a_cell_that_is_no_plain_number_is_refused(data_csv, tmp_path, cell, said, capsys):
    bad = tmp_path / "bad.csv"
    lines = data_csv.read_text(encoding="utf-8").splitlines()
    cells = lines[4].split(",")
    cells[1] = cell
    lines[4] = ",".join(cells)
    bad.write_bytes(("\n".join(lines) + "\n").encode())
    line = _fails(["calibrate", "--model", str(FIVE_BAR), "--measurements", str(bad)], capsys)
    assert str(bad) in line and said in line and "universal-newline" not in line


def test_cr_lf_measurements_are_read(data_csv, tmp_path, capsys):
    crlf = tmp_path / "crlf.csv"
    crlf.write_bytes(data_csv.read_bytes().replace(b"\r\n", b"\n").replace(b"\n", b"\r\n"))
    args = ["calibrate", "--model", str(FIVE_BAR), "--json", "--measurements"]
    assert main([*args, str(data_csv)]) == 0
    expected = json.loads(capsys.readouterr().out)
    assert main([*args, str(crlf)]) == 0
    assert json.loads(capsys.readouterr().out)["parameters"] == expected["parameters"]


@pytest.mark.parametrize(
    ("extra", "words"),
    [
        (
            ["--parameters", "links"],
            "parameters 'links': not a parameter set of 5bar_linkage_iso3d; valid: motors, joints",
        ),
        (["--parameters", "joints", "--joints", "elbow"], "--joints 'elbow' is not a joint"),
        (["--joints", "free2"], "--joints goes with the parameter set 'joints'"),
        (["--frame", "nowhere"], "nowhere"),
        (
            ["--parameters", "joints", "--joints", "freeortho"],
            "cannot tell these parameters apart: {freeortho.x, freeortho.y",
        ),
    ],
)
def test_bad_input_is_one_line_and_exit_2(data_csv, extra, words, capsys):
    args = ["calibrate", "--model", str(FIVE_BAR), "--measurements", str(data_csv), *extra]
    assert words in _fails(args, capsys)


def test_a_missing_measurement_file_is_one_line(tmp_path, capsys):
    args = ["calibrate", "--model", str(FIVE_BAR), "--measurements", str(tmp_path / "none.csv")]
    assert "none.csv" in _fails(args, capsys)


def test_no_measurements_is_one_line(capsys):
    assert "--measurements CSV" in _fails(["calibrate", "--model", str(FIVE_BAR)], capsys)
