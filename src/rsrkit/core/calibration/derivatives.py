"""The identification Jacobian: derivatives of the measured frame with respect to joint
placement parameters, through the closed loops, from Pinocchio's joint Jacobians.

A parameter moves joint j's placement along a twist; every body of j's subtree moves with
the world twist ``Ad(oMi[parent(j)] prefix) twist``
([`PlacementStep`][rsrkit.core.calibration.parameters.PlacementStep]); a fixed joint's
(a frame's) twist moves only the frames and joints that hang from it, such as one side
of a loop or the measured frame: the direct derivatives of the measured frame and of
both sides of each loop. The passive joints
follow by the implicit function theorem with the motors held,
``dq_passive/dp = -pinv(dc/dq_passive) dc/dp``, so the identification Jacobian is
``dy/dp + dy/dq dq/dp``. No finite differences.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from ...errors import ConvergenceError, RsrkitError
from ..frames import frame_id
from ..loops import coupling_matrix
from ..model.closed_loop import ClosedLoopModel, ModelLike, closed_loop_of
from ..model.configuration import check_frames
from ..solve import structure
from ..solve.forward import ForwardSolution, forward_kinematics
from ..solve.options import FKOptions
from .parameters import ParameterSet, PlacementStep, placement_steps, placements, with_tree

__all__ = [
    "Closed",
    "Layout",
    "close_poses",
    "identification_jacobian",
    "layout",
    "pose_jacobian",
    "unclosed_error",
]


def _world_twists(data: pin.Data, where: Layout) -> np.ndarray:
    """(6, steps) world twists (linear at the world origin, angular) of the placement
    steps: Ad(oMi[base]) of each step's twist in its base joint's frame."""
    world = np.empty((6, len(where.steps)))
    for base, columns, local in where.bases:
        world[:, columns] = data.oMi[base].action @ local
    return world


def _at_point(twists: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Rows 0..2 of world twists (6, k) as velocities of ``point``: v + w x p (3, k)."""
    px, py, pz = point
    skew = np.array([[0.0, -pz, py], [pz, 0.0, -px], [-py, px, 0.0]])
    return twists[:3] - skew @ twists[3:]


@dataclass(frozen=True)
class Layout:
    """The pieces of one model the pose Jacobians need ([`layout`][]).

    Attributes:
        frame_id, frame_joint: the measured frame and its parent joint.
        passive_v: v indices of the passive joints.
        steps: one placement step per direction.
        moves: frame id -> (steps, P) 0/1 matrix: which steps move that frame, and the
            parameter each belongs to (for the loop frames and the measured frame).
        bases: per base joint of the steps: (its id, the steps' columns, (6, k) their
            twists in its frame, Ad(prefix) twist).
        loops: per loop, moves[frame_b] - moves[frame_a] (what moves one side against
            the other).
        coupling_rows: (couplings, nv) d(coupling residuals)/dv.
        passive_rank: generic rank of the passive block (loop and coupling rows).
    """

    frame_id: int
    frame_joint: int
    passive_v: np.ndarray
    steps: tuple[PlacementStep, ...]
    moves: dict[int, np.ndarray]
    bases: tuple[tuple[int, np.ndarray, np.ndarray], ...] = ()
    loops: tuple[np.ndarray, ...] = ()
    coupling_rows: np.ndarray | None = None
    passive_rank: int = 0


def layout(cl: ClosedLoopModel, parameters: ParameterSet, values, frame: str) -> Layout:
    model = cl.model
    steps = placement_steps(model, parameters, values).steps
    fid = frame_id(model, frame)
    motor_v = set(int(v) for v in cl.motors.v)
    passive_v = np.array([v for v in range(cl.nv) if v not in motor_v], dtype=int)
    frame_joint = model.frames[fid].parentJoint
    anchors = {fid} | {frame_id(model, n) for c in cl.closures for n in (c.frame_a, c.frame_b)}
    moves = {}
    for anchor in anchors:
        matrix = np.zeros((len(steps), len(parameters)))
        for k, step in enumerate(steps):
            if step.moves(model, anchor):
                matrix[k, step.parameter] = 1.0
        moves[anchor] = matrix
    bases = []
    for base in sorted({s.base for s in steps}):
        columns = np.array([k for k, s in enumerate(steps) if s.base == base], dtype=int)
        local = np.array([steps[k].prefix.action @ steps[k].twist for k in columns]).T
        bases.append((base, columns, local.reshape(6, -1)))
    loops = tuple(
        moves[frame_id(model, c.frame_b)] - moves[frame_id(model, c.frame_a)] for c in cl.closures
    )
    rows = coupling_matrix(cl.nv, cl.couplings)
    rank = structure.passive(cl).rank
    return Layout(fid, frame_joint, passive_v, tuple(steps), moves, tuple(bases), loops, rows, rank)


def pose_jacobian(
    cl: ClosedLoopModel, data: pin.Data, q: np.ndarray, where: Layout, pose: bool
) -> tuple[np.ndarray, pin.SE3]:
    """(3 or 6, P) identification Jacobian of one closed pose (origin rows, then world
    angular rows), and the frame's placement."""
    model = cl.model
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacement(model, data, where.frame_id)
    world = _world_twists(data, where)
    world_t = pin.ReferenceFrame.WORLD
    rows_q, rows_p = [], []
    inv = 1.0 / cl.scale
    for c, moved in zip(cl.closures, where.loops, strict=True):
        point = (data.oMi[c.joint_b] * c.placement_b).translation
        dq = pin.getJointJacobian(model, data, c.joint_b, world_t)
        dq -= pin.getJointJacobian(model, data, c.joint_a, world_t)
        dp = world @ moved
        rows_q.append(_at_point(dq, point) * inv)
        rows_p.append(_at_point(dp, point) * inv)
        if c.type == "6d":
            rows_q.append(dq[3:])
            rows_p.append(dp[3:])
    if cl.couplings:
        assert where.coupling_rows is not None
        rows_q.append(where.coupling_rows)
        rows_p.append(np.zeros((len(cl.couplings), where.moves[where.frame_id].shape[1])))
    placement = data.oMf[where.frame_id]
    yq6 = pin.getFrameJacobian(model, data, where.frame_id, pin.ReferenceFrame.WORLD)
    yp6 = world @ where.moves[where.frame_id]
    point = placement.translation
    yq = _at_point(yq6, point)
    yp = _at_point(yp6, point)
    if pose:
        yq = np.vstack([yq, yq6[3:]])
        yp = np.vstack([yp, yp6[3:]])
    if rows_q:
        cq = np.vstack(rows_q)[:, where.passive_v]
        cp = np.vstack(rows_p)
        dq_dp = -_solve_passive(cq, cp, where.passive_rank)
        total = yp + yq[:, where.passive_v] @ dq_dp
    else:
        total = yp
    return total, placement


def _solve_passive(cq: np.ndarray, cp: np.ndarray, rank: int) -> np.ndarray:
    """cq^+ cp: an LU solve when the passive block is square and of full generic rank
    ``rank`` (forward kinematics has checked it regular), else the least-squares,
    least-norm solution on its ``rank`` largest singular values (redundant loop rows, idle
    freedoms). A square block of lower rank does not make ``np.linalg.solve`` raise: its
    round-off (singular values of 1e-17, a gripper's planar loops closed by points) gave
    columns of 1e32 and wrong identifiability."""
    if cq.shape[0] == cq.shape[1] == rank:
        try:
            return np.linalg.solve(cq, cp)
        except np.linalg.LinAlgError:
            pass
    U, s, Vt = np.linalg.svd(cq, full_matrices=False)
    k = min(rank, s.size)
    if k == 0 or not s[0] > 0.0:
        return np.zeros((cq.shape[1], cp.shape[1]))
    return Vt[:k].T @ ((U[:, :k].T @ cp) / s[:k, None])


# -- forward kinematics of the data ------------------------------------------------------
class Closed(NamedTuple):
    """The poses of one model at the measured readings ([`close_poses`][])."""

    solutions: list[ForwardSolution | None]  # None where the model does not close
    failures: list[tuple[int, str]]  # (row, why) of the poses that did not close


def close_poses(
    cl: ClosedLoopModel,
    readings: np.ndarray,
    frame: str,
    starts: Sequence[ForwardSolution | None] | None = None,
    *,
    stop: bool = False,
) -> Closed:
    """Closed solutions at every reading: pose i from ``starts[i]`` (the same pose of a
    nearby model), else chained pose to pose from home; ``stop``: return at the first pose
    that does not close."""
    out: list[ForwardSolution | None] = []
    failures: list[tuple[int, str]] = []
    previous: object = cl.q0
    for i, motors in enumerate(readings):
        start = starts[i] if starts is not None else previous
        try:
            sol = forward_kinematics(cl, motors, FKOptions(q0=start, frames=(frame,)))
        except RsrkitError as exc:
            failures.append((i, str(exc)))
            out.append(None)
            if stop:
                break
            continue
        out.append(sol)
        previous = sol
    return Closed(out, failures)


def unclosed_error(
    cl: ClosedLoopModel, failures: list[tuple[int, str]], lines: Sequence[int] = ()
) -> ConvergenceError:
    """The error of a nominal model that does not close at some measured readings,
    naming the rows (``readings[i]``: row i) and, given ``lines`` (Measurements.lines),
    the file line of each."""
    rows = ", ".join(f"{i} (line {lines[i]})" if lines else str(i) for i, _ in failures[:10])
    more = f" and {len(failures) - 10} more" if len(failures) > 10 else ""
    return ConvergenceError(
        f"calibration of {cl.name}: the nominal model does not close at the motor readings "
        f"of row {rows}{more} ({failures[0][1]}); leave those rows out, or check that they "
        "are the model's motors in its units",
        float("nan"),
        0,
    )


def identification_jacobian(
    model: ModelLike,
    parameters: ParameterSet,
    readings: object,
    frame: str,
    *,
    pose: bool = False,
    values: object = None,
) -> np.ndarray:
    """(3n or 6n, P) derivative of the measured coordinates of every pose with respect to
    the parameters (at ``values``, default 0): per pose the frame's origin [m, world], and
    with ``pose`` its world angular displacement [rad] (the derivative of
    ``log3(R R0^T)`` at R = R0)."""
    cl = closed_loop_of(model)
    frame = check_frames(cl, [frame])[0]
    vals = np.zeros(len(parameters)) if values is None else np.asarray(values, dtype=float)
    current = cl if not np.any(vals) else with_tree(cl, placements(cl.model, parameters, vals))
    where = layout(cl, parameters, vals, frame)
    rows = np.atleast_2d(np.asarray(readings, dtype=float))
    closed = close_poses(current, rows, frame)
    if closed.failures:
        raise unclosed_error(current, closed.failures)
    data = current.model.createData()
    sols = [s for s in closed.solutions if s is not None]
    return np.vstack([pose_jacobian(current, data, s.q, where, pose)[0] for s in sols])
