"""Inverse kinematics of a closed-loop mechanism: motor values that bring frames to targets.

Damped Gauss-Newton on the motors over the closed-loop map: each step solves the
frames' task error through J_task dq/dmotors (the FK tangent), then closes the loops at
the new motor values by :func:`~rsrkit.core.solve.forward.forward_kinematics`, warm
started, so that every iterate (and the answer) is a forward-kinematics solution in the
requested assembly mode, within the joint limits. A backtracking line search keeps the
task error decreasing; when the iteration stalls far from the target, continuation
along the straight task path (positions interpolated, rotations along the geodesic)
from the start is tried. A target that cannot be met raises
:class:`~rsrkit.errors.UnreachableError` saying how far the closest reached pose is.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..._validate import brief, finite_vector
from ...errors import ParameterError, RsrkitError, UnreachableError
from .forward import ForwardSolution, forward_kinematics

if TYPE_CHECKING:
    from ..mechanism import Mechanism

__all__ = ["FrameTarget", "InverseSolution", "inverse_kinematics"]

#: Damping (squared, relative to the largest squared singular value) and largest motor
#: change per step [rad, or sizes for prismatic motors].
DAMPING = 1e-12
STEP_LIMIT = 0.2
#: Continuation: largest task change per step [sizes for positions, rad for rotations].
PATH_STEP = 0.2
MAX_HALVINGS = 8


@dataclass(frozen=True)
class FrameTarget:
    """Where one frame should be: a position [m, world], a rotation (3 x 3, world), or both.

    Attributes:
        frame: frame name.
        position: (3,) target of the frame's origin, or None.
        rotation: (3, 3) target orientation, or None.
    """

    frame: str
    position: np.ndarray | None = None
    rotation: np.ndarray | None = None

    @classmethod
    def of(cls, frame: str, value: object) -> FrameTarget:
        """From ``pin.SE3`` (full pose), a 3-vector (position) or a FrameTarget."""
        if isinstance(value, FrameTarget):
            return value
        if isinstance(value, pin.SE3):
            return cls(frame, value.translation.copy(), value.rotation.copy())
        return cls(frame, finite_vector(value, f"target position of {frame}", 3, "m"))

    @property
    def rows(self) -> int:
        return (3 if self.position is not None else 0) + (3 if self.rotation is not None else 0)


@dataclass(frozen=True)
class InverseSolution:
    """Motor values reaching frame targets, with the closed configuration.

    Attributes:
        motors: motor values [rad or m], ``name_mot`` order.
        forward: the forward-kinematics solution at ``motors`` (q, frames, mode, ...).
        targets: the targets, one per frame.
        position_error: largest distance between a frame and its target position [m].
        rotation_error: largest rotation angle between a frame and its target [rad].
        iterations: Newton steps on the motors.
    """

    motors: np.ndarray
    forward: ForwardSolution
    targets: tuple[FrameTarget, ...]
    position_error: float
    rotation_error: float
    iterations: int

    @property
    def q(self) -> np.ndarray:
        return self.forward.q

    @property
    def frames(self) -> dict[str, pin.SE3]:
        return self.forward.frames

    @property
    def residual(self) -> float:
        """Loop residual of the reached configuration [m]."""
        return self.forward.residual

    @property
    def converged(self) -> bool:
        return self.forward.converged


def _targets(mech: Mechanism, targets: object) -> tuple[FrameTarget, ...]:
    if not isinstance(targets, Mapping) or not targets:
        raise ParameterError(
            "targets must map frame names to pin.SE3 (full pose) or (x, y, z) positions, got "
            f"{brief(targets)}"
        )
    out = []
    for frame, value in targets.items():
        mech.check_frames([frame])
        target = FrameTarget.of(frame, value)
        if target.rotation is not None:
            R = np.asarray(target.rotation, dtype=float)
            if (
                R.shape != (3, 3)
                or not np.all(np.isfinite(R))
                or not np.allclose(R.T @ R, np.eye(3), atol=1e-9)
                or np.linalg.det(R) <= 0
            ):
                raise ParameterError(f"target rotation of {frame} is not a rotation matrix")
        if target.rows == 0:
            raise ParameterError(f"target of {frame} gives neither a position nor a rotation")
        out.append(target)
    return tuple(out)


def _task(mech: Mechanism, q: np.ndarray, targets: Sequence[FrameTarget]):
    """(error, Jacobian d error/dv, position error [m], rotation error [rad]) at q, with
    position rows divided by the mechanism's size."""
    model, data = mech.model, mech.data
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    rows, jac = [], []
    worst_p = worst_r = 0.0
    for t in targets:
        fid = model.getFrameId(t.frame)
        pose = data.oMf[fid]
        J = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
        if t.position is not None:
            e = pose.translation - t.position
            worst_p = max(worst_p, float(np.linalg.norm(e)))
            rows.append(e / mech.scale)
            jac.append(J[0:3] / mech.scale)
        if t.rotation is not None:
            R_err = pose.rotation @ t.rotation.T
            e = pin.log3(R_err)
            worst_r = max(worst_r, float(np.linalg.norm(e)))
            rows.append(e)
            jac.append(pin.Jlog3(R_err) @ R_err.T @ J[3:6])
    return np.concatenate(rows), np.vstack(jac), worst_p, worst_r


def inverse_kinematics(
    mech: Mechanism,
    targets: Mapping[str, object],
    *,
    q0: np.ndarray | ForwardSolution | None = None,
    mode: str | None = None,
    tol: float = 1e-10,
    max_iter: int = 100,
) -> InverseSolution:
    """Motor values that bring each frame to its target.

    Args:
        mech: the mechanism.
        targets: ``{frame: pin.SE3}`` (full pose), ``{frame: (x, y, z)}`` (position [m,
            world]) or ``{frame: FrameTarget}``; several frames at once for legged robots.
        q0: start (a closed configuration or ForwardSolution); default home.
        mode: assembly mode of the answer (default the mechanism's designed mode).
        tol: task tolerance, relative to the mechanism's size for positions, in rad for
            rotations.
        max_iter: Newton steps.

    Raises:
        UnreachableError: the closest pose reached is further than ``tol``; the message
            and ``shortfall`` say by how much.
    """
    goal = _targets(mech, targets)
    if not (isinstance(tol, (int, float)) and 0 < tol < 1):
        raise ParameterError(f"tol must be a number in (0, 1), got {brief(tol)}")
    start = forward_kinematics(
        mech,
        mech.motor_values(mech.q0) if q0 is None else _motors_of(mech, q0),
        q0=q0,
        mode=mode,
        check_singularity=False,
    )
    attempt = _newton(mech, start, goal, tol, max_iter, mode)
    if not attempt.reached:
        attempt = _continuation(mech, start, goal, tol, max_iter, mode, attempt)
    if not attempt.reached:
        raise UnreachableError(
            f"{mech.name} cannot bring {', '.join(t.frame for t in goal)} to the target: the "
            f"closest pose found is {attempt.position_error:.3g} m and "
            f"{attempt.rotation_error:.3g} rad away after {attempt.iterations} steps (the "
            "target may be outside the workspace, or need more freedoms than the motors "
            "give)",
            max(attempt.position_error / mech.scale, attempt.rotation_error),
        )
    fk = attempt.fk
    # The answer is a forward-kinematics solution; check it is a regular one.
    fk = forward_kinematics(mech, fk.motors, q0=fk, mode=mode)
    _, _, p_err, r_err = _task(mech, fk.q, goal)
    return InverseSolution(fk.motors, fk, goal, p_err, r_err, attempt.iterations)


def _motors_of(mech: Mechanism, q0: object) -> np.ndarray:
    if isinstance(q0, ForwardSolution):
        return q0.motors
    return mech.motor_values(mech.check_configuration(q0, "q0"))


@dataclass(frozen=True)
class _Attempt:
    fk: ForwardSolution
    position_error: float
    rotation_error: float
    iterations: int
    reached: bool


def _merit(e: np.ndarray) -> float:
    return float(e @ e)


def _newton(mech, start: ForwardSolution, goal, tol: float, max_iter: int, mode) -> _Attempt:
    lo, hi = mech.motor_bounds
    fk = start
    e, A, p_err, r_err = _task(mech, fk.q, goal)
    merit = _merit(e)
    it = 0
    while True:
        if p_err <= tol * mech.scale and r_err <= tol:
            return _Attempt(fk, p_err, r_err, it, True)
        if it >= max_iter:
            return _Attempt(fk, p_err, r_err, it, False)
        it += 1
        G = A @ fk.tangent  # d task / d motors
        s0 = float(np.linalg.norm(G, 2)) if G.size else 0.0
        damping = DAMPING * max(s0 * s0, 1e-30)
        step = -np.linalg.solve(G.T @ G + damping * np.eye(G.shape[1]), G.T @ e)
        biggest = float(np.max(np.abs(step) / mech.motor_units)) if step.size else 0.0
        if biggest > STEP_LIMIT:
            step *= STEP_LIMIT / biggest
        alpha, accepted = 1.0, None
        while alpha >= 1.0 / 64.0:
            motors = np.clip(fk.motors + alpha * step, lo, hi)
            try:
                trial = forward_kinematics(mech, motors, q0=fk, mode=mode, check_singularity=False)
            except RsrkitError:
                trial = None
            if trial is not None:
                e_t, A_t, p_t, r_t = _task(mech, trial.q, goal)
                if _merit(e_t) < merit:
                    accepted = (trial, e_t, A_t, p_t, r_t)
                    break
            alpha *= 0.5
        if accepted is None:
            # No decrease: a least-squares minimum (unreachable target) or a stall.
            return _Attempt(fk, p_err, r_err, it, p_err <= tol * mech.scale and r_err <= tol)
        fk, e, A, p_err, r_err = accepted
        merit = _merit(e)


def _continuation(mech, start, goal, tol, max_iter, mode, failed: _Attempt) -> _Attempt:
    """Newton along the straight task path from the start's frame poses to the targets,
    halving a step that fails."""
    here = mech.frame_placements(start.q, [t.frame for t in goal])
    origins = [here[t.frame] for t in goal]
    span = 0.0
    for t, pose in zip(goal, origins, strict=True):
        if t.position is not None:
            span = max(span, float(np.linalg.norm(t.position - pose.translation)) / mech.scale)
        if t.rotation is not None:
            span = max(span, float(np.linalg.norm(pin.log3(pose.rotation.T @ t.rotation))))
    if span <= PATH_STEP:
        return failed
    h = PATH_STEP / span
    s, fk, spent, halvings = 0.0, start, failed.iterations, 0
    best = failed
    while True:
        s_next = min(1.0, s + h)
        last = s_next >= 1.0
        step_goal = tuple(
            _interpolate(t, pose, s_next) for t, pose in zip(goal, origins, strict=True)
        )
        attempt = _newton(mech, fk, step_goal, tol if last else 1e-6, max_iter, mode)
        spent += attempt.iterations
        if not attempt.reached:
            halvings += 1
            if halvings > MAX_HALVINGS:
                return _Attempt(best.fk, best.position_error, best.rotation_error, spent, False)
            h *= 0.5
            continue
        if last:
            return _Attempt(attempt.fk, attempt.position_error, attempt.rotation_error, spent, True)
        s, fk = s_next, attempt.fk


def _interpolate(target: FrameTarget, pose: pin.SE3, s: float) -> FrameTarget:
    position = rotation = None
    if target.position is not None:
        position = pose.translation + s * (target.position - pose.translation)
    if target.rotation is not None:
        rotation = pose.rotation @ pin.exp3(s * pin.log3(pose.rotation.T @ target.rotation))
    return FrameTarget(target.frame, position, rotation)
