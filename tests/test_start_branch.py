"""Robots without a mode classifier keep the start's branch (docs/solvers.md): answers
are reached from the start without crossing a singularity, whatever the motor step, and
a continuous motor's request is an angle modulo 2 pi.

References, independent of the solvers: the five-bar's elbow (the cross product of its
two distal links from plain Pinocchio placements, zero only where they align: the
singularity that separates its two assembly modes), chains of small warm steps, and
Pinocchio's own configuration difference.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit import ParameterError
from rsrkit.core.solve import native

ROBOTS = Path(__file__).resolve().parent / "data" / "robots"


@pytest.fixture(params=["native", "python"])
def path(request):
    if request.param == "python":
        with native.python_only():
            yield request.param
    else:
        if not native.available():
            pytest.skip(native.native_status())
        yield request.param


@pytest.fixture(scope="module")
def five_bar():
    return rsrkit.load(ROBOTS / "5bar_linkage")


def _elbow(mech, q: np.ndarray) -> float:
    """z of (knee - left end) x (knee - right end) in the five-bar's plane (y, z)."""
    model = mech.model
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    at = {
        n: data.oMi[model.getJointId(n)].translation[1:]
        for n in ("free1", "closedloop1_A", "free2")
    }
    a, b = at["closedloop1_A"] - at["free1"], at["closedloop1_A"] - at["free2"]
    return float(a[0] * b[1] - a[1] * b[0])


def _angle_gap(mech, q1: np.ndarray, q2: np.ndarray) -> float:
    """Largest coordinate of q2 - q1 (Pinocchio's difference), angles modulo 2 pi."""
    return float(np.max(np.abs(np.angle(np.exp(1j * pin.difference(mech.model, q1, q2))))))


def test_cold_answers_of_the_five_bar_keep_home_s_elbow(five_bar, path):
    """Seeded motors within 0.5 rad (sigma) of home: every answer has home's elbow, and the
    orientation it reports is home's (before, 18 of 297 came back on the other elbow: a
    direct solve over a long step, within the jump guard of its prediction)."""
    mech = five_bar
    assert mech.designed_mode is None and not mech.passive.square
    home, side = mech.motor_values(mech.q0), np.sign(_elbow(mech, mech.q0))
    rng = np.random.default_rng(20261224)
    answered = 0
    for _ in range(120):
        try:
            sol = mech.forward_kinematics(home + rng.normal(0.0, 0.5, home.size))
        except rsrkit.RsrkitError:
            continue
        answered += 1
        assert np.sign(_elbow(mech, sol.q)) == side, sol.motors
        assert sol.sign == 1
    assert answered >= 100, answered


def test_the_orientation_of_a_block_that_is_not_square_tells_the_elbows_apart(five_bar, path):
    """With mode='any' (no branch kept) the direct solve from home lands on the other
    elbow at these motors: its orientation is the opposite of home's; without it the
    answer is on home's elbow, where 200 small warm steps put the effector (the idle spin
    of the closing joints aside, which the solves leave where they find it)."""
    mech, motors = five_bar, np.array([-0.633534, 0.594638])
    other = mech.forward_kinematics(motors, mode="any")
    assert _elbow(mech, other.q) * _elbow(mech, mech.q0) < 0 and other.sign == -1
    sol = mech.forward_kinematics(motors)
    chained = None
    for x in np.linspace(0.0, 1.0, 201)[1:]:
        start = mech.motor_values(mech.q0)
        chained = mech.forward_kinematics(start + x * (motors - start), q0=chained)
    frame = mech.end_effectors[0]
    gap = pin.log6(sol.frames[frame].inverse() * chained.frames[frame]).vector
    assert np.abs(gap).max() < 1e-8 and sol.sign == 1
    assert np.abs(pin.log6(other.frames[frame].inverse() * sol.frames[frame]).vector).max() > 0.1


def test_whole_turns_of_a_continuous_motor_are_the_same_request(path):
    """Drake's strandbeest (a continuous crank): the crank at a + 2 pi k gives a's pose
    (before, the motor path walked k whole turns and was refused with a joint hundreds of
    radians outside its limits)."""
    mech = rsrkit.load(ROBOTS / "drake_strandbeest")
    assert mech.closed_loop.motors.continuous.all()
    a = mech.motor_values(mech.q0) + 0.3
    sol = mech.forward_kinematics(a)
    for k in (1, -1, 2):
        turned = mech.forward_kinematics(a + 2.0 * np.pi * k)
        assert _angle_gap(mech, sol.q, turned.q) < 1e-9, k


def test_a_solution_of_another_mechanism_is_no_warm_start(path):
    single, double = rsrkit.load("rsr_single"), rsrkit.load("rsr_double")
    foreign = single.forward_kinematics([0.1, 0.2, 0.3])
    home = double.motor_values(double.q0)
    match = rf"q0 is a solution of another mechanism .*rsr_double has nq = {double.nq}"
    with pytest.raises(ParameterError, match=match):
        double.forward_kinematics(home, q0=foreign)
    with pytest.raises(ParameterError, match=match):
        double.forward_kinematics_batch([home, home], q0=foreign)
    target = double.forward_kinematics(home).frames[double.end_effectors[0]]
    with pytest.raises(ParameterError, match=match):
        double.inverse_kinematics({double.end_effectors[0]: target.translation}, q0=foreign)


@pytest.fixture(scope="module")
def cassie_v2():
    return rsrkit.load("cassie_v2")


def _crank_rods(mech, q: np.ndarray) -> np.ndarray:
    names = [
        f"{s}-{j}" for s in ("left", "right") for j in ("tarsus-crank-joint", "crank-rod-joint")
    ]
    return q[[mech.model.joints[mech.model.getJointId(n)].idx_q for n in names]]


def _chain(mech, target: np.ndarray, steps: int = 40):
    home, sol = mech.motor_values(mech.q0), None
    for k in range(1, steps + 1):
        sol = mech.forward_kinematics(home + (target - home) * k / steps, q0=sol)
    return sol


def test_a_robot_without_an_orientation_keeps_home_s_foot_crank_branch(cassie_v2, path):
    """cassie_v2's passive block has no orientation to keep (its springs turn its spaces):
    a cold call keeps home's branch of each foot's crank and rod, as a chain of 40 warm
    steps does. Its 0.15 rad foot step from home had closed the right crank at -0.126 on
    the other branch, 0.26 from the chain's +0.131, and 2 of 17 seeded settings within
    0.2 rad of home were there."""
    home = cassie_v2.motor_values(cassie_v2.q0)
    feet = home.copy()
    feet[[4, 9]] += 0.15
    np.testing.assert_allclose(
        _crank_rods(cassie_v2, cassie_v2.forward_kinematics(feet).q),
        _crank_rods(cassie_v2, _chain(cassie_v2, feet).q),
        atol=1e-4,
    )
    rng, compared = np.random.default_rng(0), 0
    for _ in range(30):
        target = np.clip(home + rng.uniform(-0.2, 0.2, home.size), *cassie_v2.motor_bounds)
        try:
            chain = _chain(cassie_v2, target)
        except rsrkit.RsrkitError:  # the path passes a singularity: no reference there
            continue
        cold = cassie_v2.forward_kinematics(target)
        gap = np.max(np.abs(_crank_rods(cassie_v2, cold.q) - _crank_rods(cassie_v2, chain.q)))
        assert gap < 1e-4, (target, gap)
        compared += 1
    assert compared >= 15
