"""The explorer at Cassie's home: the near-singularity it flags is the model's own (each
knee-spring loop's slider is perpendicular, to 4e-5, to the line through its two pivots),
not an artefact of mixing metres and radians, and the page says so in its own words."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.viz.explorer.channel import SceneChannel, visualizer
from rsrkit.viz.explorer.session import NEAR_FACTOR, ExplorerSession

LEGS = ("left", "right")
#: Each knee-spring loop, as example-robot-data's SDF builds it: a revolute pivot on the
#: knee (knee-shin), a slider on the shin (shin-spring), a revolute pivot on the knee
#: (knee-spring), welded shut.
LOOP = ("knee-shin-joint", "shin-spring-joint", "knee-spring-joint")


@pytest.fixture(scope="module")
def cassie() -> rsrkit.Mechanism:
    return rsrkit.load("cassie")


def _loop_jacobian(mech: rsrkit.Mechanism, leg: str) -> tuple[np.ndarray, float, float]:
    """The loop's 6 x 3 Jacobian (plain Pinocchio joint Jacobians, twists about the second
    pivot), the loop's length [m] and the cosine between slider and pivot line."""
    model = mech.model
    data = model.createData()
    pin.computeJointJacobians(model, data, mech.q0)
    ids = [model.getJointId(f"{leg}-{name}") for name in LOOP]
    columns = [
        pin.getJointJacobian(model, data, j, pin.WORLD)[:, model.joints[j].idx_v] for j in ids
    ]
    about = pin.SE3(np.eye(3), data.oMi[ids[2]].translation).actionInverse
    jacobian = about @ np.column_stack(columns)
    line = data.oMi[ids[2]].translation - data.oMi[ids[0]].translation
    slider = columns[1][:3]
    cosine = abs(slider @ line) / np.linalg.norm(slider) / np.linalg.norm(line)
    return jacobian, float(np.linalg.norm(line)), float(cosine)


@pytest.mark.parametrize("leg", LEGS)
def test_the_knee_spring_loop_is_near_singular_in_any_units(cassie, leg):
    """The planar R-P-R loop loses rank when the slider is perpendicular to the pivots'
    line; at home it is, to 4e-5, and no choice of length unit (rotation rows times
    1/L .. L, L the loop's 35 mm) brings sigma_min / sigma_max above 2e-5."""
    jacobian, length, cosine = _loop_jacobian(cassie, leg)
    assert cosine < 1e-4
    assert 0.03 < length < 0.04
    for unit in (1.0 / length, 1.0, length):
        s = np.linalg.svd(np.diag([1, 1, 1, unit, unit, unit]) @ jacobian, compute_uv=False)
        assert s[-1] / s[0] < 2e-5, (unit, s)


def test_the_session_flags_it_at_home_in_the_page_s_words(cassie):
    session = ExplorerSession(cassie.copy(), visualizer(SceneChannel()))
    threshold = cassie.singular_rcond
    assert threshold == 1e-8
    # The readout follows the model's own threshold: near, not singular (the solver
    # accepted the pose, with the same rule).
    home = session.readout
    assert home.ok and threshold <= home.rcond < NEAR_FACTOR * threshold
    assert home.band == "near"
    analysis = session.analyse(home)
    assert analysis.at_home and analysis.band == "near" and analysis.singular == ()
    # Each foot moves with its leg's five motors.
    assert analysis.end_effectors == {"left-foot": (5, "3R2T"), "right-foot": (5, "3R2T")}
    assert analysis.platform in ("left-foot", "right-foot")
    assert analysis.flagged == ("constraint", "forward")
    for kind in analysis.flagged:
        assert threshold <= analysis.ratio[kind] < NEAR_FACTOR * threshold
    assert analysis.ratio["inverse"] > 1e-2
    # The near-singular motion is the knee-spring loops' (found by the SVD above).
    for leg in LEGS:
        assert {f"{leg}-knee-shin-joint", f"{leg}-knee-spring-joint"} <= set(analysis.moving)
    note = analysis.as_json()["note"]
    assert note.startswith("Near a singularity (constraint, forward)")
    assert "robot's home" in note and "1e-08" in note and "right-knee-spring-joint" in note
    assert "singular_rcond" not in note and "check_singularity" not in note


def test_a_regular_pose_has_no_note(double):
    session = ExplorerSession(double.copy(), visualizer(SceneChannel()))
    analysis = session.analyse(session.readout)
    assert analysis.band == "regular" and analysis.flagged == () and analysis.note == ""
    assert session.readout.band == "regular"
