"""An idle freedom stays where the solve started, and a target that needs it says so.

ICube's pantograph (tests/data/robots/icube_pantograph, Apache-2.0) carries its tool on
``panto_a3``, a revolute whose axis goes through the loop's anchor: the loops never see
it, so the motors do not fix it (an idle freedom, held at its warm-start value). The
Newton step's exact Jacobian of the point loop (frame B's origin seen from frame A) gave
that pin a column in proportion to the open gap, and the minimum-norm step moved it: 6e-5
rad in one cold solve, 2e-5 between two warm starts at the same motors. The tool's
rotation turns with it, so full poses made by forward kinematics were met by inverse
kinematics on none of 20 seeded samples (6.5e-8 m and 1.7e-8 rad short). In the step,
a joint that moves neither anchor point now has a zero column (closure.py's
_current_step_jacobian, the engine's too), the pin stays put (to the closure's
tolerance), and those poses are met. A pose turned about the
pin cannot be: its refusal names the pin and what avoids it. The references are the
start's value of the pin, the loop residual and the frame's placement, from plain
Pinocchio.
"""

from __future__ import annotations

import contextlib

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.solve import native

from .conftest import DATA

TOOL, PIN = "panto_tool0", "panto_a3"


@pytest.fixture(scope="module")
def pantograph():
    return rsrkit.load(DATA / "robots" / "icube_pantograph")


def _motors(mech, n: int) -> list[np.ndarray]:
    rng = np.random.default_rng(0)
    lo, hi = mech.motor_bounds
    home = mech.motor_values(mech.q0)
    return [np.clip(home + rng.uniform(-0.3, 0.3, home.size), lo, hi) for _ in range(n)]


def _pin_q(mech) -> int:
    return mech.model.joints[mech.model.getJointId(PIN)].idx_q


@pytest.mark.parametrize("engine", ["native", "python"])
def test_forward_kinematics_keeps_the_idle_pin_where_it_started(pantograph, engine):
    mech, k = pantograph, _pin_q(pantograph)
    held = native.python_only() if engine == "python" else contextlib.nullcontext()
    with held:
        for motors in _motors(mech, 5):
            cold = mech.forward_kinematics(motors)
            other = mech.forward_kinematics(motors + 0.05)
            warm = mech.forward_kinematics(motors, q0=other)
            for sol, start in ((cold, mech.q0), (other, mech.q0), (warm, other.q)):
                # to the closure's tolerance: the tangent of a continuation's steps, from
                # the exact Jacobian at configurations closed to 1e-11, turns it by 1e-12
                moved = sol.q[k] - start[k]
                assert abs(moved) <= 1e-10, f"{engine}: the pin moved by {moved}"
                assert np.abs(mech.solver.loop_residual(sol.q)).max() <= 1e-10 * mech.scale


def test_full_poses_are_met_and_one_turned_about_the_pin_is_refused_by_name(pantograph):
    mech, k = pantograph, _pin_q(pantograph)
    model, data = mech.model, mech.model.createData()
    tool = model.getFrameId(TOOL)
    for motors in _motors(mech, 4):
        sol = mech.forward_kinematics(motors)
        pose = sol.frames[TOOL]
        met = mech.inverse_kinematics({TOOL: pose})
        assert pin.log6(pose.actInv(met.frames[TOOL])).vector.__abs__().max() <= 1e-9
        # turned about the pin (its axis in the tool's frame, from Pinocchio's Jacobian)
        J = pin.computeFrameJacobian(model, data, sol.q, tool, pin.LOCAL)
        axis = J[3:6, model.joints[model.getJointId(PIN)].idx_v]
        assert abs(np.linalg.norm(axis) - 1.0) < 1e-12
        turned = pin.SE3(pose.rotation @ pin.exp3(0.2 * axis), pose.translation)
        with pytest.raises(rsrkit.UnreachableError) as refused:
            mech.inverse_kinematics({TOOL: turned})
        message = str(refused.value)
        assert f"the rotation of {TOOL} turns with {PIN}" in message, message
        assert "a position target of that frame avoids it" in message
        # the target is that of the same loops with the pin turned (Pinocchio)
        q = sol.q.copy()
        q[k] += 0.2
        pin.framesForwardKinematics(model, data, q)
        assert np.abs(mech.solver.loop_residual(q)).max() <= 1e-10 * mech.scale
        assert pin.log6(turned.actInv(data.oMf[tool])).vector.__abs__().max() < 1e-12


def test_no_idle_words_where_the_frame_does_not_turn_with_them(pantograph):
    """The elbow link (``panto_a2``'s frame) does not turn with the pin: an unreachable
    pose of it is refused without those words."""
    mech = pantograph
    far = pin.SE3(pin.exp3(np.array([0.0, 0.0, 2.5])), np.array([5.0, 5.0, 5.0]))
    with pytest.raises(rsrkit.RsrkitError) as refused:
        mech.inverse_kinematics({"panto_a2": far})
    assert "a freedom the motors do not fix" not in str(refused.value)
