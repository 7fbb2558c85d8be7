"""Experiment design: the planned poses are reachable, regular and more informative than
random ones.

Claims: every planned pose closes (rsrkit's forward kinematics, and the independent
per-leg reference of tests/rsr_calibration_reference.py at the same motors gives the same
platform pose), lies within the motor limits and away from forward singularities; the
plan's O1 observability index beats that of as many random reachable poses (seeded); O1
is the formula of Borm and Menq on a hand-made Jacobian; the CLI writes the plan as a CSV
whose header names the motors, and refuses bad input in one line.
"""

from __future__ import annotations

import numpy as np
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.calibration.measurements import read_measurements
from rsrkit.core.calibration.plan import MIN_RCOND, calibration_plan, observability
from rsrkit.rsr.calibration import leg_parameters

from .conftest import DATA
from .rsr_calibration_reference import TrueStack
from .rsr_collisions import collides, collision_geometry


def test_observability_is_the_geometric_mean_of_the_singular_values():
    J = np.diag([4.0, 1.0, 0.25])
    J = np.vstack([J, np.zeros((1, 3))])
    assert observability(J) == pytest.approx(1.0 / 2.0, rel=1e-12)  # (4*1*0.25)^(1/3)/sqrt(4)
    assert observability(np.zeros((4, 3))) == 0.0
    assert observability(np.ones((2, 3))) == 0.0  # fewer rows than parameters


def test_the_plan_beats_random_poses_and_every_pose_closes():
    mech = rsrkit.build(rsrkit.PAPER, layers=1)
    params = leg_parameters(mech.design)
    plan = calibration_plan(mech, 8, params, full_pose=True, seed=3, candidates=40)
    assert plan.motors.shape == (8, 3)
    assert plan.parameters == params.names and plan.undetermined == 0
    assert plan.index > 1.2 * plan.random_index > 0.0
    lo, hi = np.zeros(3), np.full(3, np.pi)
    reference = TrueStack.nominal(rsrkit.PAPER.base_radius, rsrkit.PAPER.link_length, 1)
    for row, rcond in zip(plan.motors, plan.rcond, strict=True):
        assert np.all((row >= lo) & (row <= hi))
        sol = mech.forward_kinematics(row)
        assert sol.converged and sol.rcond >= MIN_RCOND and rcond == pytest.approx(sol.rcond)
        R, p = reference.platform_poses(row)[-1]
        top = sol.frames["l1_platform"]
        assert np.abs(top.translation - p).max() < 1e-10
        assert np.abs(top.rotation - R).max() < 1e-9
    again = calibration_plan(mech, 8, params, full_pose=True, seed=3, candidates=40)
    assert np.array_equal(again.motors, plan.motors)  # seeded


def test_a_spread_keeps_the_poses_near_home():
    mech = rsrkit.build(rsrkit.PAPER, layers=2)
    plan = calibration_plan(mech, 5, seed=2, candidates=30, spread=0.1)
    assert np.abs(plan.motors - rsrkit.PAPER.home_input).max() <= 0.1
    assert plan.parameters == ("l1_input_1.offset", "l1_input_2.offset", "l1_input_3.offset")


def test_cli_writes_the_plan_as_csv(tmp_path, capsys):
    out = tmp_path / "plan.csv"
    argv = ["calibrate-plan", "--mechanism", "single", "--poses", "4", "--candidates", "30"]
    assert main([*argv, "--out", str(out)]) == 0
    lines = out.read_text().splitlines()
    assert lines[0] == "l1_input_1,l1_input_2,l1_input_3"
    rows = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    assert rows.shape == (4, 3)
    assert "observability O1: plan" in capsys.readouterr().out
    # the lab appends the measured x, y, z: the file is then calibrate's input
    mech = rsrkit.build(rsrkit.PAPER, layers=1)
    measured = tmp_path / "measured.csv"
    rows_out = [lines[0] + ",x,y,z"]
    for line, row in zip(lines[1:], rows, strict=True):
        p = mech.forward_kinematics(row).frames["l1_platform"].translation
        rows_out.append(line + "," + ",".join(repr(float(v)) for v in p))
    measured.write_text("\n".join(rows_out) + "\n")
    data = read_measurements(measured, mech)
    assert np.array_equal(data.readings, rows) and data.frame == "l1_platform"


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ([], "--poses K is required"),
        (["--poses", "0"], "--poses 0 is outside [1, 10000]"),
        (["--poses", "3", "--parameters", "legs"], "3 poses give 9 measured coordinates for 18"),
        (["--poses", "3", "--spread", "7"], "--spread 7 rad or m is outside (0, 6.28319]"),
        (["--poses", "3", "--parameters", "offsets"], "parameters 'offsets': not a parameter set"),
        (["--poses", "3", "--out", "plan.txt"], "give a file name ending in .csv"),
    ],
)
def test_cli_refuses_bad_input_in_one_line(extra, message, capsys):
    assert main(["calibrate-plan", "--mechanism", "single", *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err


def test_the_plan_csv_has_the_same_bytes_when_the_motors_move_by_an_ulp(tmp_path, capsys):
    """The CSV holds the canonical form of --json (12 significant digits), not repr: a plan
    computed one ulp away (another CPU's last bits) writes the same bytes, the numbers
    --json prints, and calibrate still reads them."""
    import dataclasses
    import json
    from unittest import mock

    import rsrkit.cli.calibrate_plan as plan_cli

    model = str(DATA / "robots" / "5bar_linkage_iso3d")
    argv = ["calibrate-plan", "--model", model, "--poses", "4", "--candidates", "200"]
    real = plan_cli.calibration_plan
    written = []
    for direction in (-np.inf, np.inf):

        def moved(*args, direction=direction, **kwargs):
            plan = real(*args, **kwargs)
            motors = np.nextafter(plan.motors, direction)
            return dataclasses.replace(plan, motors=motors)

        out = tmp_path / f"plan{len(written)}.csv"
        with mock.patch.object(plan_cli, "calibration_plan", moved):
            assert main([*argv, "--out", str(out)]) == 0
        written.append(out.read_bytes())
    assert written[0] == written[1]
    capsys.readouterr()
    assert main([*argv, "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    lines = written[0].decode().splitlines()
    assert lines[0] == ",".join(printed["motors"])
    assert [line.split(",") for line in lines[1:]] == [
        [json.dumps(v) for v in row] for row in printed["poses"]
    ]
    mech = rsrkit.load(model)
    rows = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    measured = tmp_path / "measured.csv"
    text = [lines[0] + ",x,y,z"]
    for line, row in zip(lines[1:], rows, strict=True):
        p = mech.forward_kinematics(row).frames[printed["frame"]].translation
        text.append(line + "," + ",".join(repr(float(v)) for v in p))
    measured.write_text("\n".join(text) + "\n")
    assert np.array_equal(read_measurements(measured, mech).readings, rows)


@pytest.mark.parametrize(
    "name, layers, parameters", [("rsr_single", 1, "design"), ("rsr_double", 2, "motors")]
)
def test_planned_poses_are_free_of_collisions_by_coal(name, layers, parameters):
    """Every planned pose of a 3-RSR stack is one the built mechanism can take: coal finds
    no collision of its URDF collision geometry there (the reference of rsrkit's
    primitive test). Seeds 0 to 2 proposed colliding poses (7 of 12 on rsr_single) before
    the plan used the family's workspace test."""
    mech = rsrkit.load(name)
    geometry = collision_geometry(mech, rsrkit.PAPER)
    checked = 0
    for seed in range(3):
        plan = calibration_plan(mech, 12, parameters, seed=seed)
        assert plan.workspace_checked
        for motors in plan.motors:
            assert not collides(mech, geometry, mech.forward_kinematics(motors).q), motors
            checked += 1
    assert checked == 36


def test_a_plan_without_a_workspace_test_says_its_poses_are_not_checked(capsys):
    five_bar = str(DATA / "robots" / "5bar_linkage_iso3d")
    plan = calibration_plan(rsrkit.load(five_bar), 4)
    assert not plan.workspace_checked and plan.as_dict()["workspace_checked"] is False
    assert main(["calibrate-plan", "--model", five_bar, "--poses", "4"]) == 0
    assert "not checked for collisions" in capsys.readouterr().out


def test_a_frame_no_parameter_moves_is_one_line_not_a_traceback(tmp_path, capsys):
    """Menagerie's 2F-85: its default frame, a spring link, does not move with the motor's
    offset at any pose (its freedom is idle): nothing to plan, said in one line (it was a
    ValueError from a reshape of a rank-0 basis)."""
    model = DATA / "robots_mjcf" / "menagerie_robotiq_2f85" / "2f85.xml"
    out = tmp_path / "plan.csv"
    assert main(["calibrate-plan", "--model", str(model), "--poses", "6", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "does not move with any" in err
    assert not out.exists()
