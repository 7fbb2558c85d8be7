"""``rsrkit dof``: the JSON schema, the numbers it carries, and one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from rsrkit.cli import main

from .conftest import EXTERNAL_DIR

KEYS = {
    "nv",
    "constraint_rows",
    "constraint_rank",
    "rank_tolerance",
    "redundant_constraints",
    "couplings",
    "mobility",
    "platform_dof",
    "motion_type",
    "free_motions",
    "actuation_ok",
    "grubler",
    "sigma_min",
    "singular",
    "platform",
    "end_effectors",
    "mobility_within_tolerance",
    "warnings",
}


def dof_json(capsys, *args: str) -> dict:
    assert main(["dof", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_json_schema_of_the_single_layer_at_home(capsys):
    d = dof_json(capsys)
    assert set(d) == KEYS
    assert (d["nv"], d["constraint_rows"], d["constraint_rank"]) == (12, 9, 9)
    assert (d["mobility"], d["platform_dof"], d["motion_type"]) == (3, 3, "2R1T")
    assert d["redundant_constraints"] == 0 and d["couplings"] == 0 and d["actuation_ok"] is True
    assert [m["kind"] for m in d["free_motions"]] == ["rotation", "rotation", "translation"]
    for m in d["free_motions"]:
        assert set(m) == {"kind", "axis", "point", "pitch"} and len(m["axis"]) == 3
    assert d["free_motions"][2]["point"] is None and d["free_motions"][2]["pitch"] is None
    assert d["free_motions"][0]["pitch"] == 0.0
    assert d["grubler"]["count"] == 3 and d["grubler"]["reason"] == ""
    assert set(d["sigma_min"]) == {"constraint", "forward", "inverse"}
    assert d["singular"] == []


def test_double_and_uncoupled_double_with_inputs_in_degrees(capsys):
    d = dof_json(capsys, "--mechanism", "double", "--beta", "40", "50", "45", "--deg")
    assert (d["mobility"], d["platform_dof"], d["couplings"], d["constraint_rows"]) == (3, 3, 3, 21)
    d = dof_json(capsys, "--mechanism", "double-uncoupled", "--beta", "40", "50", "45", "--deg")
    assert (d["mobility"], d["platform_dof"], d["motion_type"]) == (6, 5, "3R2T")
    d = dof_json(
        capsys,
        "--mechanism",
        "double-uncoupled",
        "--beta",
        "0.7",
        "0.8",
        "0.9",
        "--beta2",
        "0.8",
        "0.8",
        "0.8",
    )
    assert (d["mobility"], d["platform_dof"]) == (6, 5)


def test_knee_crossing_is_reported_singular(capsys):
    d = dof_json(
        capsys,
        "--preset",
        "paper_eq9",
        "--beta",
        "55.03945386647892",
        "55.03945386647892",
        "55.03945386647892",
        "--deg",
    )
    assert d["mobility"] == 4 and d["redundant_constraints"] == 1
    assert set(d["singular"]) >= {"constraint", "forward"}


def test_external_five_bar_redundant_rows(capsys):
    d = dof_json(capsys, "--model", str(EXTERNAL_DIR / "5bar_linkage"))
    assert (d["constraint_rows"], d["constraint_rank"], d["redundant_constraints"]) == (6, 3, 3)
    assert (d["mobility"], d["platform_dof"]) == (3, 2)
    assert d["grubler"]["count"] == 0 and d["grubler"]["order_count"] == 3
    assert "depend on the others" in d["grubler"]["reason"]


def test_text_output(capsys):
    assert main(["dof", "--mechanism", "single"]) == 0
    out = capsys.readouterr().out
    assert "mobility 3, platform DOF 3 (2R1T)" in out and "Grübler" in out


@pytest.mark.parametrize(
    "args, words",
    [
        (["--beta", "1", "2"], "3 motors"),
        (
            ["--beta", "1", "1", "1", "--beta2", "1", "1", "1"],
            "--beta2 is for the uncoupled double",
        ),
        (["--mechanism", "double-uncoupled", "--beta2", "1", "1", "1"], "--beta2 goes with --beta"),
        (["--beta", "0.7", "0.7", "4"], "outside its limits"),
        (
            ["--model", str(EXTERNAL_DIR / "5bar_linkage"), "--preset", "paper"],
            "cannot be combined",
        ),
        (["--model", "/no/such/folder"], "unknown model"),
        (["--platform", "hand"], "no frame 'hand'"),
        (["--base-radius", "0.05"], "go together"),
    ],
)
def test_bad_input_is_one_line_on_stderr_with_exit_code_2(capsys, args, words):
    assert main(["dof", *args]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and words in lines[0]


def test_error_from_the_installed_entry_point_has_no_traceback():
    result = subprocess.run(
        [sys.executable, "-m", "rsrkit", "dof", "--beta", "1", "2"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
