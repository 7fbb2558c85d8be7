"""What a new user types in the first minutes (issue 20): ``dof --beta`` on any model
folder, angles typed in degrees without ``--deg``, outputs that cannot be written, and
outputs that would replace the command's own inputs."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.analysis.mobility import mobility

DATA = Path(__file__).resolve().parent / "data"
FIVE_BAR = DATA / "robots" / "5bar_linkage"


def _one_error(capsys, argv: list[str]) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


@pytest.mark.parametrize(
    "model, motors",
    [
        ("rsr_single", [0.9, 1.0, 1.1]),  # a generated model folder (urdf/rsr_single)
        (str(FIVE_BAR), [0.1, 0.2]),  # a corpus model: not a 3-RSR stack
    ],
)
def test_dof_at_typed_motors_is_the_analysis_at_their_closed_configuration(capsys, model, motors):
    assert main(["dof", "--model", model, "--beta", *map(str, motors), "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    mech = rsrkit.load(model)
    q = mech.forward_kinematics(np.array(motors), check_singularity=False).q
    assert np.allclose(mech.motor_values(q), motors, atol=1e-9)
    want = mobility(mech, q).as_dict()
    assert got["mobility"] == want["mobility"] and got["platform_dof"] == want["platform_dof"]
    for key, value in want["sigma_min"].items():
        assert got["sigma_min"][key] == pytest.approx(value, rel=1e-9)
    home = mobility(mech, mech.q0).as_dict()["sigma_min"]["constraint"]
    assert abs(got["sigma_min"]["constraint"] - home) > 1e-6  # not the home analysis


def test_dof_with_degrees_on_a_model_folder_converts_the_angles(capsys):
    argv = ["dof", "--model", "rsr_single", "--beta", "50", "55", "60", "--deg", "--json"]
    assert main(argv) == 0
    got = json.loads(capsys.readouterr().out)
    mech = rsrkit.load("rsr_single")
    q = mech.forward_kinematics(np.radians([50, 55, 60]), check_singularity=False).q
    want = mobility(mech, q).as_dict()["sigma_min"]["constraint"]
    assert got["sigma_min"]["constraint"] == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize("command", [["fk"], ["dof"], ["plot", "pose", "--out", "x.png"]])
def test_degrees_typed_without_deg_get_the_hint(capsys, command):
    line = _one_error(capsys, [*command, "--beta", "40", "45", "50"])
    assert "40 rad is outside its limits" in line and "add --deg" in line


def test_no_degree_hint_when_degrees_would_not_fit_either(capsys):
    # 500 deg is out of [0, 180] deg too: the hint would be wrong advice
    line = _one_error(capsys, ["fk", "--beta", "40", "45", "500"])
    assert "outside its limits" in line and "--deg" not in line
    # with --deg the values are degrees already: no hint either
    line = _one_error(capsys, ["fk", "--beta", "400", "45", "50", "--deg"])
    assert "400 deg is outside" in line and "add --deg" not in line
