"""The full-turn rule (core.model.limits): a revolute whose range spans 2 pi up to
FULL_TURN_TOLERANCE is solved modulo 2 pi, its answers returned wrapped, never refused for
their representative. Checked on reachy_mini (21 expanded ball-joint revolutes of range
[-pi, pi]) with its limits rounded as a CAD export writes them (+-3.14159: 5.3e-6 short of
a full turn); every answer re-checked by plain Pinocchio on the rounded URDF."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.model.limits import spans_full_turn
from rsrkit.limits import FULL_TURN_TOLERANCE

from .conftest import ROOT

REACHY = ROOT / "tests" / "data" / "robots" / "reachy_mini"
PI_CAD = 3.14159  # pi as a CAD export writes it


@pytest.fixture(scope="module")
def cad_reachy(tmp_path_factory):
    folder = tmp_path_factory.mktemp("reachy_cad") / "reachy_cad"
    shutil.copytree(REACHY, folder)
    urdf = folder / "robot.urdf"
    text = urdf.read_text()
    assert text.count("3.141592653589793") == 46  # the 23 ranges this test rounds
    urdf.write_text(text.replace("3.141592653589793", str(PI_CAD)))
    return rsrkit.load(folder), folder / "robot.urdf"


def test_the_rule_counts_cad_rounded_and_refuses_short_ranges():
    assert spans_full_turn(-math.pi, math.pi)
    assert spans_full_turn(-PI_CAD, PI_CAD)  # 5.3e-6 short
    assert spans_full_turn(-3.1415, 3.1415)  # 1.9e-4 short
    assert not spans_full_turn(-3.14, 3.14)  # 3.2e-3 short: a real stop
    assert not spans_full_turn(-math.inf, math.inf)  # no range: continuous, not this rule
    assert not spans_full_turn(0.0, 2.0 * math.pi - 2 * FULL_TURN_TOLERANCE)


def _plain_check(model: pin.Model, urdf, q: np.ndarray, motors: np.ndarray, mech) -> None:
    """The answer re-checked with plain Pinocchio on the rounded URDF: the closing frames
    meet, the motors are at their request, every joint is within its range or (a full
    turn) within the rounding gap of it, and the placements are those of the same q
    with any full turn moved by 2 pi."""
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    for k in range(1, 6):
        a = data.oMf[model.getFrameId(f"closing_{k}_1")].translation
        b = data.oMf[model.getFrameId(f"closing_{k}_2")].translation
        assert np.linalg.norm(a - b) < 1e-9
    for name, value in zip(mech.actuation.motors, motors, strict=True):
        assert abs(q[model.joints[model.getJointId(name)].idx_q] - value) < 1e-10
    turned = q.copy()
    for j in range(1, model.njoints):
        i = model.joints[j].idx_q
        lo, hi = model.lowerPositionLimit[i], model.upperPositionLimit[i]
        slack = 1e-10
        if hi - lo > 6.0:  # a full turn: within the rounding gap of its range
            slack = max(0.0, 2 * math.pi - (hi - lo))
            turned[i] += 2 * math.pi * (1 if q[i] < 0 else -1)
        assert lo - slack <= q[i] <= hi + slack, model.names[j]
    other = model.createData()
    pin.framesForwardKinematics(model, other, turned)
    for f in range(model.nframes):
        assert np.allclose(data.oMf[f].homogeneous, other.oMf[f].homogeneous, atol=1e-12)


def test_seeded_fk_and_ik_sweep_returns_wrapped_answers(cad_reachy):
    mech, urdf = cad_reachy
    cl = mech.closed_loop
    assert cl.full_turns.q.size == 21  # the expanded ball joints count as full turns
    assert not set(cl.full_turns.q) & set(cl.joint_limits.q)  # their range is no limit
    model = pin.buildModelFromUrdf(str(urdf))
    home = mech.motor_values(mech.q0)
    rng = np.random.default_rng(7)
    lo, hi = cl.motors.lower, cl.motors.upper
    platform = mech.end_effectors[0]
    for k in range(12):  # forward_kinematics raises on a refusal: none may come
        motors = np.clip(home + rng.uniform(-0.4, 0.4, home.size), lo, hi)
        fk = mech.forward_kinematics(motors, q0=mech.q0, frames=[platform])
        assert fk.within_limits
        _plain_check(model, urdf, fk.q, motors, mech)
        if k % 4 == 0:  # IK from home to the pose FK found
            ik = mech.inverse_kinematics({platform: fk.frames[platform]}, q0=mech.q0)
            _plain_check(model, urdf, ik.q, ik.motors, mech)
            data = model.createData()
            pin.framesForwardKinematics(model, data, ik.q)
            reached = data.oMf[model.getFrameId(platform)]
            assert np.allclose(reached.homogeneous, fk.frames[platform].homogeneous, atol=1e-8)


def test_a_representative_outside_the_range_is_wrapped_not_refused(cad_reachy):
    """The issue's two values on a +-3.14159 ball-triple revolute: -8.4666 comes back as
    -8.4666 + 2 pi and 3.15285 as 3.15285 - 2 pi; a value in the 5.3e-6 rounding gap
    (3.1415910) comes back a turn lower, within the gap below the range; the limits
    check and plain Pinocchio agree that each is the same pose."""
    mech, urdf = cad_reachy
    cl = mech.closed_loop
    i = int(cl.full_turns.q[0])
    model = pin.buildModelFromUrdf(str(urdf))
    for value, expected in ((-8.4666, -8.4666 + 2 * math.pi), (3.15285, 3.15285 - 2 * math.pi)):
        q = mech.q0.copy()
        q[i] = value
        out = mech.wrap(q)
        assert out[i] == pytest.approx(expected, abs=1e-12)
        assert -PI_CAD <= out[i] <= PI_CAD and mech.within_limits(out)
        a, b = model.createData(), model.createData()
        pin.framesForwardKinematics(model, a, q)
        pin.framesForwardKinematics(model, b, out)
        for f in range(model.nframes):
            assert np.allclose(a.oMf[f].homogeneous, b.oMf[f].homogeneous, atol=1e-12)
    q = mech.q0.copy()
    q[i] = 3.1415910  # in the gap (PI_CAD, -PI_CAD + 2 pi): above the range, moved a turn
    gap = 2 * math.pi - 2 * PI_CAD
    assert mech.within_limits(q)
    assert mech.wrap(q)[i] == pytest.approx(q[i] - 2 * math.pi, abs=1e-12)
    assert -PI_CAD - gap <= mech.wrap(q)[i] < -PI_CAD  # within the gap of the range
    # a warm start a whole turn away gives the same answer, wrapped
    motors = mech.motor_values(mech.q0)
    start = mech.q0.copy()
    start[cl.full_turns.q] -= 2 * math.pi
    fk = mech.forward_kinematics(motors, q0=start)
    assert np.allclose(fk.q, mech.q0, atol=1e-9)


def test_whole_turns_on_a_joint_with_sdfs_huge_limits_keep_the_pose(tmp_path):
    """SDF writes +-1e16 for no limit (archirob_delta's distal revolutes, converted): 200
    whole turns added to one (a value beyond the magnitude bound, the same pose) are
    reduced into [-pi, pi), not into a window that starts at -1e16, where floats are 2
    apart and the angle was lost (the loop residual went from 5e-13 to 7e-8, and closed
    configurations were refused as open). The reference: plain Pinocchio's frame
    placements of the configuration as given."""
    from rsrkit.core.model.configuration import check_configuration

    from .robot_corpus import convert_sdf

    mech = rsrkit.load(convert_sdf("archirob_delta", tmp_path))
    iq = mech.model.joints[mech.model.getJointId("distal_link_3_joint__rx")].idx_q
    assert mech.model.lowerPositionLimit[iq] == -1e16  # the premise
    q = mech.q0.copy()
    q[iq] += 200 * 2 * math.pi
    reduced = check_configuration(mech.closed_loop, q)
    assert abs(reduced[iq] - mech.q0[iq]) < 1e-12
    placements = []
    for config in (q, reduced):
        data = mech.model.createData()
        pin.framesForwardKinematics(mech.model, data, config)
        placements.append(np.array([f.homogeneous for f in data.oMf]))
    assert np.abs(placements[0] - placements[1]).max() < 1e-12
    assert mech.loop_residual(q) < 1e-11
