"""cassie_v2's torques with its idle freedoms free are well determined, and returned.

Example-robot-data's cassie_v2 closes its planar pitch-rod loops with ball joints: one row
of each leg's loops is redundant, zero in exact geometry but, with the file's 5-digit axes,
round-off of 2e-10 of the largest row in the left leg at home. Inverse dynamics scaled that
row to unit size and let the minimum-norm solve put a loop force along it, which does no
work but brought the row's round-off motor part into the torques: 2.7e-4 N m on the left
foot (0.0546 instead of 0.0792 N m, against torques up to 1.8 N m), so the re-check against
virtual work refused with "too close to a singularity to trust" at a reciprocal condition of
8.4e-4. The references here are independent of rsrkit's solves: scipy's minimum-norm
least-squares solution of [S^T J^T -M N] x = tau_tree from Pinocchio's rnea, crba and the
loops' Jacobian (N a null-space basis of the passive block), and the virtual-work torques
T^T (tau_tree + M N alpha) with T a null-space basis of J normalised to S T = I.
"""

from __future__ import annotations

import json

import numpy as np
import pinocchio as pin
import pytest
import scipy.linalg as sl

import rsrkit
from rsrkit.cli import main
from rsrkit.core.dynamics.inverse_dynamics import closed_loop_motion, inverse_dynamics


@pytest.fixture(scope="module")
def cassie_v2() -> rsrkit.Mechanism:
    return rsrkit.load("cassie_v2")


def _at_rest(mech: rsrkit.Mechanism, motors: np.ndarray):
    zero = np.zeros(len(mech.actuation.motors))
    return closed_loop_motion(mech, motors, zero, zero)


def _references(mech: rsrkit.Mechanism, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(equations of motion, virtual work) torques at rest at q with idle freedoms free."""
    cl = mech.closed_loop
    model = cl.model
    data = model.createData()
    nv, motor_v = model.nv, cl.motors.v
    passive_v = np.setdiff1d(np.arange(nv), motor_v)
    S = np.eye(nv)[motor_v]
    J = cl.solver.constraint_jacobian(q)
    tree = np.array(pin.rnea(model, data, q, np.zeros(nv), np.zeros(nv)))
    M = np.array(pin.crba(model, data, q))
    M = np.triu(M) + np.triu(M, 1).T
    # null spaces at the generic ranks: 10 of the 12 loop rows are independent, the
    # other two are round-off (few 1e-9 of the largest within 0.2 rad of home)
    N = np.zeros((nv, 2))  # the idle freedoms: one rod spin per leg
    N[passive_v] = sl.svd(J[:, passive_v])[2][-2:].T
    x = sl.lstsq(np.hstack([S.T, J.T, -M @ N]), tree)[0]
    alpha = x[-2:]
    Z = sl.svd(J)[2][-(motor_v.size + 2) :].T
    T = Z @ np.linalg.pinv(S @ Z)
    assert np.abs(S @ T - np.eye(motor_v.size)).max() < 1e-12
    return x[: motor_v.size], T.T @ (tree + M @ N @ alpha)


@pytest.mark.parametrize("step", [0.0, 0.1])
def test_torques_with_idle_freedoms_free_match_both_references(cassie_v2, step):
    """At home and with every motor 0.1 rad from it, the torques are those of the
    equations of motion and of virtual work to 1e-9 of their size (the references agree
    with each other to 1e-11), not refused as near a singularity."""
    home = cassie_v2.motor_values(cassie_v2.q0)
    state = _at_rest(cassie_v2, home + step)
    motion, work = _references(cassie_v2, state.q)
    size = float(np.abs(motion).max())
    assert np.abs(motion - work).max() < 1e-11 * size
    forces = inverse_dynamics(cassie_v2, state.q, state.v, state.a, idle="free")
    assert forces.balanced and forces.torque_unique
    assert forces.indeterminate == 2  # the redundant row of each leg's loops
    assert np.abs(forces.torque - motion).max() < 1e-9 * size
    assert np.abs(forces.torque - work).max() < 1e-9 * size


def test_command_line_gives_the_torques_at_home(cassie_v2, capsys):
    """``rsrkit torques --model cassie_v2 --idle free`` answers, with the reference's
    torques (the left foot's 0.0792 N m, not 0.0546)."""
    assert main(["torques", "--model", "cassie_v2", "--idle", "free", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    (pose,) = out["poses"]
    state = _at_rest(cassie_v2, cassie_v2.motor_values(cassie_v2.q0))
    motion, _ = _references(cassie_v2, state.q)
    assert np.abs(np.array(pose["torque"]) - motion).max() < 1e-9 * float(np.abs(motion).max())
