"""Which loop forces inverse dynamics returns where they are not unique but the torques
are (planar loops closed in 6d): those of least |lambda / w|, each loop force counted as
its moment at the mechanism's size (force [N] times ``scale`` [m]), a 6d loop's moments
[N m] and the coupling torques as they are (the module docstring's weighting of the
unknowns, which with unique torques is this norm).

The reference is scipy's: the minimum-norm least-squares solution of
[S^T, J^T diag(w)] u = tau_tree with u = (tau, lambda / w), built from Pinocchio's rnea and
the loops' Jacobian, the weights w written out here (1/scale on a loop's force rows, its
first three, 1 on a 6d loop's moment rows and on coupling rows); idle accelerations, with
``idle="free"``, are unique and solved first. Where the motors themselves are redundant
(pybullet_minitaur, whose legs are planar only to 9e-5 rad) the torques are the least of
every balancing solution, then the loop forces the least with them, checked against
scipy's null space of the full system.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import scipy.linalg as sl

import rsrkit
from rsrkit.core.dynamics.inverse_dynamics import Payload, closed_loop_motion, inverse_dynamics

from .conftest import ROOT

ROBOTS = ROOT / "tests" / "data" / "robots"


def _weights(mech: rsrkit.Mechanism) -> np.ndarray:
    """The stated weighting, from the loops' types and the mechanism's size alone."""
    w = []
    for c in mech.closed_loop.closures:
        w += [1.0 / mech.scale] * 3 + [1.0] * (3 if c.type == "6d" else 0)
    return np.array(w + [1.0] * len(mech.couplings))


def _idle(mech: rsrkit.Mechanism, J: np.ndarray, w: np.ndarray) -> np.ndarray:
    """(nv, idle) orthonormal passive motions the loops leave free (at rank 1e-8)."""
    cl = mech.closed_loop
    passive = np.setdiff1d(np.arange(cl.nv), cl.motors.v)
    _, s, Vt = sl.svd((J * w[:, None])[:, passive])
    rank = int(np.count_nonzero(s > 1e-8 * s[0]))
    N = np.zeros((cl.nv, passive.size - rank))
    N[passive] = Vt[rank:].T
    return N


def _reference(mech: rsrkit.Mechanism, state, idle: str, payload: Payload | None = None):
    """scipy's least |(tau, lambda / w)| balancing the motion: (tau, lambda, its norm).
    The idle accelerations alpha are not part of it: N^T M N alpha = -N^T tau_tree (S N
    = 0 and J N = 0) gives them first, whatever the forces."""
    cl = mech.closed_loop
    model = pin.Model(cl.model)
    if payload is not None:  # a point mass on the frame's joint
        frame = model.frames[model.getFrameId(payload.frame)]
        lever = frame.placement.act(np.asarray(payload.offset))
        point = pin.Inertia(payload.mass, lever, np.zeros((3, 3)))
        model.inertias[frame.parentJoint] = model.inertias[frame.parentJoint] + point
    data = model.createData()
    nv, motor_v = cl.nv, cl.motors.v
    J = cl.solver.constraint_jacobian(state.q)
    w = _weights(mech)
    b = pin.rnea(model, data, state.q, state.v, state.a) + np.asarray(model.damping) * state.v
    if idle == "free":
        N = _idle(mech, J, w)
        M = pin.crba(model, data, state.q)
        MN = (np.triu(M) + np.triu(M, 1).T) @ N
        b = b + MN @ np.linalg.solve(N.T @ MN, -(N.T @ b))
    S = np.zeros((motor_v.size, nv))
    S[np.arange(motor_v.size), motor_v] = 1.0
    A = np.hstack([S.T, J.T * w])
    u = sl.lstsq(A, b, cond=1e-12)[0]
    assert np.abs(A @ u - b).max() < 1e-10 * np.abs(b).max()  # the motion is balanced
    return u[: motor_v.size], u[motor_v.size :] * w, float(np.linalg.norm(u))


def _motion(mech: rsrkit.Mechanism, seed: int):
    """At home, at rest (seed < 0) or moving with random motor velocities and
    accelerations."""
    n = len(mech.actuation.motors)
    home = mech.motor_values(mech.q0)
    if seed < 0:
        return closed_loop_motion(mech, home, np.zeros(n), np.zeros(n))
    rng = np.random.default_rng(seed)
    return closed_loop_motion(mech, home, rng.normal(0, 2, n), rng.normal(0, 20, n))


@pytest.mark.parametrize("name", ["5bar_linkage", "robot_delta"])
def test_redundant_loop_rows_get_the_least_weighted_norm(name):
    """Planar loops closed in 6d (5bar_linkage: 3 redundant rows; robot_delta: 9),
    moving, their idle pins free: the torques are unique and the loop forces are scipy's
    of least |lambda / w|, to 1e-9."""
    mech = rsrkit.load(str(ROBOTS / name))
    state = _motion(mech, 3)
    forces = inverse_dynamics(mech, state.q, state.v, state.a, idle="free")
    assert forces.torque_unique and forces.indeterminate > 0 and forces.balanced
    tau, lam, least = _reference(mech, state, "free")
    w = _weights(mech)
    ours = np.concatenate([*forces.loop_forces, forces.coupling_forces])
    norm = float(np.linalg.norm(np.concatenate([forces.torque, ours / w])))
    assert norm == pytest.approx(least, rel=1e-9)
    np.testing.assert_allclose(forces.torque, tau, rtol=0, atol=1e-9 * least)
    np.testing.assert_allclose(ours / w, lam / w, rtol=0, atol=1e-9 * least)


def test_the_report_gives_a_6d_loops_moment_in_n_m():
    """``rsrkit torques``' text: the largest loop force [N] (a loop's first three rows)
    and, for 6d loops, the largest moment [N m] (their last three), each at its loop."""
    from rsrkit.reports import torques_report

    mech = rsrkit.load(str(ROBOTS / "battobot_6d"))
    state = _motion(mech, 5)
    forces = inverse_dynamics(mech, state.q, state.v, state.a, idle="free")
    six = [k for k, c in enumerate(mech.closures) if c.type == "6d"]
    assert six
    moments = {k: float(np.linalg.norm(forces.loop_forces[k][3:6])) for k in six}
    k = max(moments, key=moments.__getitem__)
    text = torques_report(mech, [mech.motor_values(state.q)], [forces], moving=True)
    assert f"largest moment {moments[k]:.4e} N m at {mech.closures[k].name}" in text


#: Loads on pybullet_minitaur at home: none, and a point mass on a lower leg, off its plane.
LOADS = [None, Payload("lower_leg_front_leftL_link", 2.0, (0.05, 0.03, -0.02))]


@pytest.mark.parametrize("payload", LOADS)
def test_redundant_motors_get_the_least_torques_then_the_least_loop_forces(payload):
    """pybullet_minitaur at home: its legs are planar only to 9e-5 rad, so each leg's
    out-of-plane loop row also loads its two motors, whose torques are then not unique.
    rsrkit returns the least |tau| of every balancing solution, then the least
    |lambda / w| with that tau: scipy's, from the full system's null space, to 1e-9 (the
    least |(tau, lambda / w)| together put 32.1 and 31.6 N m on the loaded leg's motors,
    and the column-weighted norm 0.60 and 0.026, where 0.2868 and -0.2868 balance it)."""
    mech = rsrkit.load(str(ROBOTS / "pybullet_minitaur"))
    state = _motion(mech, -1)
    loads = () if payload is None else (payload,)
    forces = inverse_dynamics(mech, state.q, state.v, state.a, payloads=loads)
    assert not forces.torque_unique and forces.indeterminate == 4 and forces.balanced
    cl = mech.closed_loop
    model = pin.Model(cl.model)
    if payload is not None:  # a point mass on the frame's joint
        frame = model.frames[model.getFrameId(payload.frame)]
        lever = frame.placement.act(np.asarray(payload.offset))
        model.inertias[frame.parentJoint] += pin.Inertia(payload.mass, lever, np.zeros((3, 3)))
    data = model.createData()
    b = pin.rnea(model, data, state.q, state.v, state.a)
    J = cl.solver.constraint_jacobian(state.q)
    w = _weights(mech)
    nm = cl.motors.v.size
    S = np.zeros((nm, cl.nv))
    S[np.arange(nm), cl.motors.v] = 1.0
    A = np.hstack([S.T, J.T * w])
    u0 = sl.lstsq(A, b, cond=1e-12)[0]
    N = sl.null_space(A, rcond=1e-12)
    tau = u0[:nm] + N[:nm] @ sl.lstsq(N[:nm], -u0[:nm], cond=1e-12)[0]
    scaled = sl.lstsq(J.T * w, b - S.T @ tau, cond=1e-12)[0]  # lambda / w
    size = float(np.abs(b).max())
    np.testing.assert_allclose(forces.torque, tau, rtol=0, atol=1e-9 * size)
    ours = np.concatenate([*forces.loop_forces, forces.coupling_forces])
    np.testing.assert_allclose(ours / w, scaled, rtol=0, atol=1e-9 * max(1.0, np.abs(scaled).max()))
