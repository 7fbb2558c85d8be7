"""The home search (rsrkit.core.solve.home): a robot whose neutral configuration is closed
but singular gets a closed, regular home inside its limits, says which start gave it, and
`dof` / `fk` then work on it; `--home` starts elsewhere (motor values or a name).

Every home is checked by a computation that shares no code with rsrkit: plain Pinocchio
frame placements for the loop gap, and numpy's SVD of the loop's Jacobian (Pinocchio's
frame Jacobians) for the rank and the conditioning.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main

from .documents import block_of
from .singular_five_bar import five_bar_urdf, write_five_bar

#: Knee (passive) and motor joints of the five-bar, and its loop's frames.
KNEES = ("knee_l", "knee_r")
MOTORS = ("mot_l", "mot_r")
TIPS = ("end_l", "end_r")


@pytest.fixture(scope="module")
def five_bar(tmp_path_factory) -> Path:
    return write_five_bar(tmp_path_factory.mktemp("home") / "five_bar_flat")


@pytest.fixture(scope="module")
def reference():
    """Plain Pinocchio: the tree of the same URDF text, with no rsrkit code."""
    model = pin.buildModelFromXML(five_bar_urdf())
    return model, model.createData()


def _gap_and_jacobian(reference, q):
    """(loop gap [m], d(gap)/dv (3, nv)) at q: tip positions and their Jacobians in the
    world-aligned frame, by Pinocchio alone."""
    model, data = reference
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    a, b = (model.getFrameId(f) for f in TIPS)
    gap = data.oMf[a].translation - data.oMf[b].translation
    frame = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    J = (
        pin.getFrameJacobian(model, data, a, frame)[:3]
        - pin.getFrameJacobian(model, data, b, frame)[:3]
    )
    return float(np.linalg.norm(gap)), J


def _columns(reference, names):
    model, _ = reference
    return [model.joints[model.getJointId(n)].idx_v for n in names]


def _rank(matrix: np.ndarray) -> int:
    s = np.linalg.svd(matrix, compute_uv=False)
    return int(np.count_nonzero(s > 1e-8 * s[0]))


def test_the_neutral_configuration_is_closed_and_singular(reference):
    """The premise, computed independently: at zero the loop is closed and the knees'
    columns are parallel (rank 1 of 2), so forward kinematics is singular there."""
    gap, J = _gap_and_jacobian(reference, np.zeros(4))
    assert gap < 1e-15
    assert _rank(J[:, _columns(reference, KNEES)]) == 1
    assert 4 - _rank(J) == 3  # the singular mobility `dof` used to report


def test_the_home_search_leaves_the_singular_neutral(five_bar, reference):
    mech = rsrkit.load(five_bar)
    choice = mech.home_choice
    assert choice.start != "neutral" and choice.regular and not choice.default
    assert choice.rejected[0][0] == "neutral" and "singular" in choice.rejected[0][1]
    q = mech.q0
    assert np.all(np.abs(q) <= 2.5)  # every joint's limits
    gap, J = _gap_and_jacobian(reference, q)
    assert gap <= 1e-11 * mech.scale
    knees = J[:, _columns(reference, KNEES)]
    s = np.linalg.svd(knees / np.linalg.norm(knees, axis=0), compute_uv=False)
    assert s[-1] / s[0] > mech.singular_rcond  # regular by an SVD of our own
    assert math.isclose(choice.rcond, s[-1] / s[0], rel_tol=0.5)  # LU estimate vs SVD
    assert 4 - _rank(J) == 2
    line = choice.line(mech.name)
    assert "\n" not in line and "neutral: singular" in line


def test_dof_and_fk_work_at_the_found_home(five_bar, reference, capsys):
    assert main(["dof", "--model", str(five_bar), "--json"]) == 0
    out, err = capsys.readouterr()
    report = json.loads(out)
    assert report["mobility"] == 2 and report["constraint_rank"] == 2
    assert "home" in err and "neutral: singular" in err and err.count("\n") == 1
    assert main(["fk", "--model", str(five_bar), "--json", "--platform", "end_l"]) == 0
    fk = json.loads(capsys.readouterr().out)
    q = np.array(fk["q"])
    gap, _ = _gap_and_jacobian(reference, q)
    assert fk["converged"] and gap < 1e-10
    model, data = reference
    pin.framesForwardKinematics(model, data, q)
    tip = data.oMf[model.getFrameId("end_l")].translation
    np.testing.assert_allclose(fk["frames"]["end_l"]["position"], tip, atol=1e-12)


def test_home_by_motor_values_in_degrees(five_bar, reference, capsys):
    code = main(["fk", "--model", str(five_bar), "--json", "--home", "50", "-40", "--deg"])
    assert code == 0
    fk = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(fk["motors"], np.radians([50.0, -40.0]), atol=1e-12)
    q = np.array(fk["q"])
    np.testing.assert_allclose(q[_columns(reference, MOTORS)], np.radians([50.0, -40.0]))
    gap, J = _gap_and_jacobian(reference, q)
    assert gap < 1e-10 and _rank(J[:, _columns(reference, KNEES)]) == 2


def test_home_by_name_reaches_the_singular_neutral(five_bar, capsys):
    """--home neutral is taken as asked (and said to be singular): dof reports the
    singular mobility there (3, the independent count above), fk refuses in one line."""
    assert main(["dof", "--model", str(five_bar), "--json", "--home", "neutral"]) == 0
    out, err = capsys.readouterr()
    assert json.loads(out)["mobility"] == 3
    assert "singular" in err and "--home" in err
    assert main(["fk", "--model", str(five_bar), "--home", "neutral"]) != 0
    err = capsys.readouterr().err
    assert "singular" in err and "Traceback" not in err


def test_home_by_a_configuration_named_in_robot_yaml(tmp_path, reference, capsys):
    """rsrkit.configurations in robot.yaml names starts; --home NAME closes the nearest
    (every joint free): both knees bent the same way, the tips meeting above the base.
    The ``rsrkit`` section is docs/usage.md's, as written."""
    folder = write_five_bar(tmp_path / "named")
    with (folder / "robot.yaml").open("a") as f:
        f.write(block_of("docs/usage.md", "yaml", "configurations:").text)
    assert main(["fk", "--model", str(folder), "--json", "--home", "up"]) == 0
    out, err = capsys.readouterr()
    q = np.array(json.loads(out)["q"])
    gap, J = _gap_and_jacobian(reference, q)
    assert gap < 1e-10 and _rank(J[:, _columns(reference, KNEES)]) == 2
    assert np.max(np.abs(q - [1.0, -1.6, -1.0, 1.6])) < 0.5  # closed beside its start
    assert "'up' configuration start" in err
    assert main(["dof", "--model", str(folder), "--home", "down"]) == 2
    assert "'down' is not a configuration of named: home, neutral, up" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("home", "words"),
    [
        (["nowhere"], "'nowhere' is not a configuration"),
        (["0.1", "x"], "motor values (numbers) or one configuration name"),
        (["0.1"], "has 2 motors"),
        (["10", "20", "--deg"], "out of the mechanism's reach"),  # the elbows 0.31 m apart
    ],
)
def test_a_bad_home_is_one_line(five_bar, capsys, home, words):
    assert main(["dof", "--model", str(five_bar), "--home", *home]) == 2
    err = capsys.readouterr().err
    assert words in err and err.count("\n") == 1


def test_motors_win_over_mimic_tags(tmp_path):
    """A URDF whose <mimic> tag couples a joint robot.yaml lists as a motor (as Gepetto's
    true_talos_2_legs does) loads by default: that tag is ignored, one note says so, the
    tag on a joint that is no motor stays a coupling; mimic=False drops both."""
    toe = (
        '<link name="toe"/><joint name="toe_l" type="revolute"><parent link="shin_l"/>'
        '<child link="toe"/><axis xyz="0 0 1"/><mimic joint="knee_l" multiplier="0.5"/>'
        '<limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>'
    )
    urdf = five_bar_urdf().replace(
        '<child link="thigh_r"/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>',
        '<child link="thigh_r"/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>'
        '<mimic joint="mot_l" multiplier="-1"/>',
    )
    assert urdf.count("<mimic") == 1  # the motor mot_r mimics mot_l
    folder = write_five_bar(tmp_path / "mimic_motor")
    (folder / "robot.urdf").write_text(urdf.replace("</robot>", toe + "</robot>"))
    mech = rsrkit.load(folder)
    assert [(c.follower, c.leader, c.multiplier) for c in mech.couplings] == [
        ("toe_l", "knee_l", 0.5)
    ]
    (note,) = mech.load_notes
    assert "mot_r (mimics mot_l)" in note and "the motors win" in note and "\n" not in note
    assert rsrkit.load(folder, mimic=False).couplings == ()
