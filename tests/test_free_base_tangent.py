"""A free base moves both anchors of every loop: its columns of the loop Jacobian are zero
up to round-off (1e-15), and they must stay so in the closed-loop tangent dq/d(motors),
instead of being scaled up to unit columns (a tangent of 1e14 m per radian, which sent
every FK continuation of a floating robot off its path). Checked on Menagerie's Cassie
against MuJoCo's own equality residuals."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import rsrkit
from rsrkit.core.solve.conditioning import closed_loop_tangent

from .reference.closure import load_mjcf_reference, mjcf_residual

mujoco = pytest.importorskip("mujoco")

CASSIE = Path(__file__).parent / "data" / "robots_mjcf" / "menagerie_agility_cassie" / "cassie.xml"


def _qpos(ref, mech: rsrkit.Mechanism, q: np.ndarray) -> np.ndarray:
    """MuJoCo's qpos of Pinocchio's q, joint by joint (quaternions x y z w -> w x y z)."""
    qpos = ref.model.qpos0.copy()
    model = mech.model
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if model.names[j].endswith("_free"):
            adr = ref.model.jnt_qposadr[0]  # Pinocchio's name for the body's free joint
        else:
            adr = ref.model.jnt_qposadr[
                mujoco.mj_name2id(ref.model, mujoco.mjtObj.mjOBJ_JOINT, model.names[j])
            ]
        value = q[joint.idx_q : joint.idx_q + joint.nq]
        if joint.nq in (4, 7):  # spherical or free: the quaternion last
            value = np.concatenate([value[:-4], value[-1:], value[-4:-1]])
        qpos[adr : adr + joint.nq] = value
    return qpos


def test_the_free_base_stays_out_of_the_closed_loop_tangent():
    mech = rsrkit.load(CASSIE)
    assert mech.model.joints[1].shortname() == "JointModelFreeFlyer"  # the premise
    jacobian = mech.closed_loop.solver.constraint_jacobian(mech.q0)
    base = np.abs(jacobian[:, :6]).max()
    assert base < 1e-12 * np.abs(jacobian).max()  # zero columns, up to round-off
    tangent = closed_loop_tangent(mech, jacobian)
    assert np.abs(jacobian @ tangent).max() < 1e-12  # the loops stay closed to first order
    assert np.abs(tangent[:6]).max() < 1e-9  # the motors do not move the free base
    assert np.abs(tangent).max() < 10.0


@pytest.mark.parametrize("offset", [2e-3, -5e-3, 2e-2])
def test_fk_of_a_floating_robot_follows_its_motors_off_home(offset):
    """FK from the home to every motor moved by ``offset`` [rad]: the answer holds MuJoCo's
    equalities on the source file, with the motors where they were asked to be."""
    mech = rsrkit.load(CASSIE)
    ref = load_mjcf_reference(CASSIE)
    motors = mech.motor_values(mech.q0) + offset
    sol = mech.forward_kinematics(motors)
    assert np.abs(mjcf_residual(ref, _qpos(ref, mech, sol.q))).max() < 1e-9
    assert np.abs(mech.motor_values(sol.q) - motors).max() < 1e-12


def test_the_native_engine_returns_the_same_tangent():
    """The compiled engine scales the passive columns by the same rule: its solution's
    tangent is the Python reference's (it held a 1.2e9 entry for a rod's spin, a column
    of 1e-17, scaled to unit norm)."""
    from rsrkit.core.solve import native

    mech = rsrkit.load(CASSIE)
    if native.engine_of(mech) is None:
        pytest.skip(f"no native engine: {native.native_status()}")
    sol = mech.forward_kinematics(mech.motor_values(mech.q0) + 0.01)
    jacobian = mech.closed_loop.solver.constraint_jacobian(sol.q)
    reference = closed_loop_tangent(mech, jacobian)
    assert np.abs(sol.tangent - reference).max() < 1e-12
