"""Loop forces through a nearly singular passive block are refused, not returned.

Example-robot-data's Cassie loads with its own singularity threshold, 1e-8: its knee-spring
loops sit 5 digits from a singular position, so the passive block's reciprocal condition is
1.3e-7 at every pose, which forward kinematics accepts (its closure residual re-checks the
joints). Inverse dynamics there returned 1.3e7 N of loop force and torques that rest on a
direction the model's digits cannot tell from singular; it now raises SingularityError below
SINGULAR_RCOND (1e-6). The reference here is scipy's: the minimum-norm least-squares
solution of [S^T J^T -M N] x = tau_tree, built from Pinocchio's rnea, crba and the loops'
Jacobian.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import scipy.linalg as sl

import rsrkit
from rsrkit.cli import main
from rsrkit.core.dynamics.inverse_dynamics import closed_loop_motion, inverse_dynamics
from rsrkit.core.solve import structure
from rsrkit.core.solve.forward import SINGULAR_RCOND


@pytest.fixture(scope="module")
def cassie() -> rsrkit.Mechanism:
    return rsrkit.load("cassie")


@pytest.fixture(scope="module")
def home(cassie):
    zero = np.zeros(len(cassie.actuation.motors))
    return closed_loop_motion(cassie, cassie.motor_values(cassie.q0), zero, zero)


def _reference(mech: rsrkit.Mechanism, q: np.ndarray, drop: int = 0):
    """scipy's minimum-norm (tau, loop forces) of the motion at rest from q with idle
    freedoms free, and the reciprocal condition of the passive block (rows weighted, unit
    columns, at its numerical rank); ``drop`` > 0 first removes that many of the weakest
    directions of the weighted loop Jacobian (they become idle freedoms)."""
    cl = mech.closed_loop
    model = cl.model
    data = model.createData()
    nv, motor_v = model.nv, cl.motors.v
    passive_v = np.setdiff1d(np.arange(nv), motor_v)
    J = cl.solver.constraint_jacobian(q)
    w = structure.row_weights(cl)[:, None]
    U, s, Vt = sl.svd(J * w, full_matrices=False)
    Jp = (J * w)[:, passive_v]
    norms = np.linalg.norm(Jp, axis=0)
    sp = sl.svd(Jp / np.where(norms > 0.0, norms, 1.0), compute_uv=False)
    rank = int(np.count_nonzero(sp > 1e-8 * sp[0]))
    rcond = float(sp[rank - 1] / sp[0])
    if drop:
        rank -= drop
        s = np.where(np.arange(s.size) < rank, s, 0.0)
        J = (U * s) @ Vt / w
    _, _, Vp = sl.svd((J * w)[:, passive_v])
    N = np.zeros((nv, passive_v.size - rank))
    N[passive_v] = Vp[rank:].T
    M = pin.crba(model, data, q)
    M = np.triu(M) + np.triu(M, 1).T
    b = pin.rnea(model, data, q, np.zeros(nv), np.zeros(nv))
    S = np.zeros((motor_v.size, nv))
    S[np.arange(motor_v.size), motor_v] = 1.0
    A = np.hstack([S.T, J.T, -(M @ N)])
    x = sl.lstsq(A, b)[0]
    assert np.abs(A @ x - b).max() < 1e-8 * np.abs(b).max()  # the load is balanced
    return x[: motor_v.size], x[motor_v.size : motor_v.size + J.shape[0]], rcond


def test_cassie_loop_forces_below_the_default_threshold_are_refused(cassie, home):
    """scipy's solve at Cassie's home: the passive block's reciprocal condition lies between
    the model's 1e-8 and SINGULAR_RCOND, the loop forces pass 1000 times the robot's weight,
    and the torques are not determined by the model: the one direction below 1e-6 carries
    3.4 N m of the right knee's 4.8 (dropped, the knee needs 1.4 N m). Inverse dynamics
    refuses, naming that reciprocal condition and the threshold; check_singularity=False
    returns scipy's torques."""
    tau, forces, rcond = _reference(cassie, home.q)
    assert cassie.closed_loop.singular_rcond < rcond < SINGULAR_RCOND
    model = cassie.model
    weight = sum(i.mass for i in model.inertias) * np.linalg.norm(model.gravity.linear)
    assert np.abs(forces).max() > 1e3 * weight
    without, _, _ = _reference(cassie, home.q, drop=1)
    assert np.abs(without - tau).max() > 0.5 * np.abs(tau).max()
    with pytest.raises(rsrkit.SingularityError) as caught:
        inverse_dynamics(cassie, home.q, home.v, home.a, idle="free")
    exc = caught.value
    assert exc.measure == pytest.approx(rcond, rel=1e-6)
    message = str(exc)
    assert "\n" not in message and "ill-conditioned" in message
    assert f"reciprocal condition {rcond:.2e} < {SINGULAR_RCOND:g}" in message
    assert f"{cassie.closed_loop.singular_rcond:g}" in message
    assert "check_singularity=False" in message
    unchecked = inverse_dynamics(
        cassie, home.q, home.v, home.a, idle="free", check_singularity=False
    )
    np.testing.assert_allclose(unchecked.torque, tau, rtol=0, atol=1e-8 * np.abs(tau).max())
    assert unchecked.rcond == pytest.approx(rcond, rel=1e-6)


@pytest.mark.parametrize("extra", [(), ("--json",)])
def test_the_command_line_refuses_in_one_line_with_its_own_advice(capsys, extra):
    """``rsrkit torques --model cassie --idle free`` (text or --json): exit 2, one line on
    stderr naming the reciprocal condition and the threshold, the check said as Python's
    (the command has no option for it), nothing on stdout, no traceback."""
    assert main(["torques", "--model", "cassie", "--idle", "free", *extra]) == 2
    captured = capsys.readouterr()
    err = captured.err.strip().splitlines()
    assert captured.out == "" and len(err) == 1, captured
    line = err[0]
    assert line.startswith("rsrkit torques: error: the loop forces of cassie")
    assert "reciprocal condition 1.26e-07 < 1e-06" in line and "Traceback" not in line
    assert "in Python, inverse_dynamics(..., check_singularity=False) returns" in line


def test_the_idle_free_hint_is_given_only_where_idle_free_gives_torques(capsys):
    """Cassie at rest: gravity loads its free rotors (the motors cannot hold it, exit 2);
    --idle free is not advised there, since it is refused too."""
    assert main(["torques", "--model", "cassie"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cannot balance this load" in err[0]
    assert "--idle free" not in err[0]


def test_the_refusal_gives_the_largest_loop_force_in_n_and_moment_in_n_m(cassie, home):
    """Cassie's knee-spring and tarsus loops are 6d: each transmits a wrench, force [N]
    then moment [N m] (Pinocchio's frame anchor: its velocity error is a motion, linear
    first), its foot loops are 3d, a force [N]. The refusal states the largest loop force
    in N and the largest 6d loop's moment in N m, each naming its loop, as scipy's loop
    forces give them (split by the loops' row counts)."""
    cl = cassie.closed_loop
    _, forces, _ = _reference(cassie, home.q)
    assert {c.type for c in cl.closures} == {"3d", "6d"} and not cl.couplings
    loops, start = [], 0
    for c, cm in zip(cl.closures, cl.solver.constraint_models, strict=True):
        anchor = "FrameAnchor" if c.type == "6d" else "PointAnchor"
        assert cm.shortname() == f"{anchor}ConstraintModel"
        assert c.rows == cm.residualSize() == (6 if c.type == "6d" else 3)
        loops.append((c, forces[start : start + c.rows]))
        start += c.rows
    assert start == forces.size
    force, at_force = max((float(np.linalg.norm(f[:3])), c.name) for c, f in loops)
    moment, at_moment = max(
        (float(np.linalg.norm(f[3:])), c.name) for c, f in loops if c.type == "6d"
    )
    assert at_force != at_moment  # 3.1e6 N in a knee-spring loop, 3 N m in a tarsus loop
    with pytest.raises(rsrkit.SingularityError) as caught:
        inverse_dynamics(cassie, home.q, home.v, home.a, idle="free")
    message = str(caught.value)
    assert f"the largest loop force is {force:.2g} N, at {at_force}" in message
    assert f"the largest loop moment {moment:.2g} N m, at {at_moment}" in message
