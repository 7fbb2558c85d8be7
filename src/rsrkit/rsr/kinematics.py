"""Height/tilt inverse kinematics of a coupled 3-RSR stack, its task map, and the
closed-form starts it gives the generic frame IK ([`frame_ik_seeds`][]).

The task of the family is (z, rx, ry): the height of the top platform and the
horizontal components of its rotation vector (world frame); x, y and the vertical
rotation component follow from them. Equal radii: the closed form gives each leg's
input leg by leg ([`rsrkit.rsr.closed_form.inverse_kinematics`][]), and the answer
is then closed by the numerical forward kinematics in the designed mode and checked
against the target. Other designs (or an explicit ``beta0``): damped Newton on the
inputs over the closed-loop map, with task-path continuation when it slides away.
Either way the returned inputs passed forward kinematics in the designed mode, the
requested branch and within the task tolerance; anything else raises.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NoReturn

import numpy as np
import pinocchio as pin

from .._validate import brief
from ..core.frames import frame_id
from ..core.solve.forward import ForwardSolution
from ..core.solve.inverse import FrameTarget
from ..errors import ParameterError, RsrkitError, SingularityError, UnreachableError
from . import closed_form
from .family import MirrorStack
from .stack import Stack, StackSolution

__all__ = [
    "BRANCHES",
    "TaskSolution",
    "frame_ik_seeds",
    "height_tilt_ik",
    "leg_branches",
    "pose_ik",
    "top_task",
    "top_task_jacobian",
]

BRANCHES = closed_form.BRANCHES
#: Task tolerance [m for z, rad for rx, ry] and the closure tolerance (relative) of the
#: forward solves inside the IK (tighter, so that the task is not limited by closure).
IK_TOLERANCE = 1e-12
IK_CLOSURE_TOLERANCE = 1e-14
#: A task error this small (relative to the link length for z) that stops decreasing is
#: the floating-point floor: accepted.
IK_FLOOR = 1e-11
#: Damping (squared) of the least-squares step, and the largest input change per step [rad].
IK_DAMPING = 1e-12
IK_STEP_LIMIT = 0.2


@dataclass(frozen=True)
class TaskSolution:
    """Inputs reaching a top-platform (z, rx, ry), with the closed configuration.

    Attributes:
        beta: motor values [rad].
        forward: the closed configuration at ``beta`` (pose, residual, mode).
        target: the requested (z [m], rx [rad], ry [rad]).
        task_error: largest |reached - target| over (z, rx, ry) [m or rad].
        iterations: Newton steps on the inputs (0 for the closed-form path).
        branch: ``inward`` (every knee of the bottom layer on the root of its leg
            equation nearer the axis), ``outward`` (the other root), or ``mixed``.
    """

    beta: np.ndarray
    forward: StackSolution
    target: tuple[float, float, float]
    task_error: float
    iterations: int
    branch: str

    @property
    def q(self) -> np.ndarray:
        return self.forward.q

    @property
    def platforms(self) -> tuple[pin.SE3, ...]:
        return self.forward.platforms

    @property
    def residual(self) -> float:
        """Loop residual of the reached configuration [m]."""
        return self.forward.residual


def top_task(stack: Stack, q: np.ndarray) -> np.ndarray:
    """(z [m], rx, ry [rad]) of the top platform at q: its height and the horizontal
    components of its rotation vector log3(R) (world frame)."""
    name = stack.platform_names[-1]
    top = stack.frame_placements(q, (name,))[name]
    r = pin.log3(top.rotation)
    return np.array([top.translation[2], r[0], r[1]])


def top_task_jacobian(stack: Stack, q: np.ndarray) -> np.ndarray:
    """d(z, rx, ry)/dv (3 x nv) of the top platform at q (tree Jacobian: the loops are
    not enforced; multiply by a closed-loop tangent for d/dbeta)."""
    model, data = stack.model, stack.data
    frame = stack.layers[-1].platform_frame
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    J_world = pin.getFrameJacobian(model, data, frame, pin.LOCAL_WORLD_ALIGNED)
    J_local = pin.getFrameJacobian(model, data, frame, pin.LOCAL)
    R = data.oMf[frame].rotation
    drot = pin.Jlog3(R) @ J_local[3:6, :]
    return np.vstack([J_world[2:3, :], drot[0:2, :]])


def leg_branches(stack: Stack, q: np.ndarray) -> tuple[str, ...]:
    """``inward`` / ``outward`` for each leg of the bottom layer at a closed designed-mode q
    (the knee plane's normal is the direction of the bottom platform's centre, O1 = 2 d n)."""
    position = stack.platform_poses(q)[0].translation
    normal = position / np.linalg.norm(position)
    return closed_form.knee_branches(q[stack.layer_input_q[0]], normal, stack.design.layer)


def _branch_name(branches: tuple[str, ...]) -> str:
    return branches[0] if len(set(branches)) == 1 else "mixed"


def height_tilt_ik(
    stack: Stack,
    height: float,
    rx: float,
    ry: float,
    branch: str = "inward",
    *,
    beta0=None,
    q0: np.ndarray | ForwardSolution | None = None,
    tol: float = IK_TOLERANCE,
    max_iter: int = 50,
) -> TaskSolution:
    """Motor inputs [rad] that put the top platform at (height [m], rx, ry [rad]).

    Args:
        stack: a coupled 3-RSR stack (single, double, N-layer).
        height: z of the top platform frame in the world frame [m] (any sign).
        rx, ry: horizontal components of the top platform's rotation vector [rad]; the
            vertical component is zero for this family.
        branch: ``inward`` (knees inside the base revolutes) or ``outward``.
        beta0: explicit starting inputs of a Newton iteration (then the answer's branch
            is whatever the iteration reaches, reported in ``branch``).
        q0: warm start for the forward solves (a nearby closed configuration).
        tol: accepted task error [m, rad].
        max_iter: Newton steps on the inputs.
    """
    _check_ik_mechanism(stack)
    target = _target(height, rx, ry)
    if not isinstance(branch, str) or branch not in BRANCHES:
        raise ParameterError(f"branch {brief(branch)} is not one of {', '.join(BRANCHES)}")
    if not (isinstance(tol, (int, float)) and 0 < tol < 1):
        raise ParameterError(f"tol must be a number in (0, 1), got {brief(tol)}")
    wanted = branch if beta0 is None else None
    if stack.classifiable and beta0 is None:
        exact = _closed_form_inputs(stack, target, branch)
        answer = _verified(stack, exact, target, q0, tol, wanted, 0)
        if answer is not None:
            return answer
        # The closed form's inputs did not pass (ill-conditioned near a singularity):
        # refine them numerically from there.
        beta0 = exact
    if beta0 is None:
        home = stack.design.layer.home_input
        beta = np.full(len(stack.actuation.motors), home if branch == "inward" else math.pi - home)
    else:
        beta = stack.motor_vector(beta0)
    try:
        start = stack.forward_kinematics(
            beta, q0=q0, tol=IK_CLOSURE_TOLERANCE, check_singularity=False
        )
    except RsrkitError as exc:
        raise UnreachableError(
            f"{stack.name}: the IK's starting inputs {np.round(beta, 6).tolist()} rad do not "
            f"close ({exc}); give beta0 inside the workspace",
            math.inf,
        ) from None
    attempt = _ik_newton(stack, start, target, tol, max_iter)
    if not attempt.reached or (
        wanted and _branch_name(leg_branches(stack, attempt.fk.q)) != wanted
    ):
        attempt = _ik_continuation(stack, start, target, tol, max_iter, wanted)
    if not attempt.reached:
        _raise_unreachable(stack, target, branch, attempt)
    answer = _verified(stack, attempt.fk.beta, target, attempt.fk, tol, wanted, attempt.iterations)
    if answer is None:
        _raise_unreachable(stack, target, branch, attempt)
    return answer


def _target(height, rx, ry) -> np.ndarray:
    try:
        target = np.array([height, rx, ry], dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(
            f"height, rx, ry must be numbers [m, rad, rad], got {brief(height)}, {brief(rx)}, "
            f"{brief(ry)}"
        ) from None
    if target.shape != (3,) or not np.all(np.isfinite(target)):
        raise ParameterError(f"target (height, rx, ry) must be finite, got {target.tolist()}")
    return target


def _closed_form_inputs(stack: Stack, target: np.ndarray, branch: str) -> np.ndarray:
    """The closed form's inputs, wrapped into the motor limits (UnreachableError if a
    leg cannot reach, or needs an input outside its limits)."""
    try:
        exact = closed_form.inverse_kinematics(
            target[0],
            target[1],
            target[2],
            stack.design.layer,
            layers=stack.design.layers,
            branch=branch,
        ).beta[0]
    except UnreachableError as exc:
        raise UnreachableError(f"{stack.name}: {exc}", exc.shortfall, exc.legs) from None
    except SingularityError as exc:
        raise SingularityError(f"{stack.name}: {exc}", exc.measure, exc.legs) from None
    lo, hi, limited = (a[:3] for a in stack.motor_limits)
    limited = limited & stack.closed_loop.respect_limits  # limits lifted: none to keep
    wrapped = np.where(limited, lo + np.mod(exact - lo, 2.0 * np.pi), exact)
    outside = limited & (wrapped > hi + 1e-12)
    if outside.any():
        legs = tuple(int(i) + 1 for i in np.flatnonzero(outside))
        beyond = np.minimum(wrapped - hi, lo + 2.0 * np.pi - wrapped)
        excess = float(beyond[outside].max())
        detail = ", ".join(f"leg {i}: beta = {math.degrees(wrapped[i - 1]):.4f} deg" for i in legs)
        raise UnreachableError(
            f"{stack.name} reaches z = {target[0]:.6g} m, rx = {target[1]:.6g} rad, ry = "
            f"{target[2]:.6g} rad on the {branch} branch only with inputs outside their limits "
            f"[{lo[0]:.6g}, {hi[0]:.6g}] rad ({detail}; {excess:.3g} rad beyond); try the "
            "other branch",
            excess,
            legs,
        )
    return np.clip(wrapped, np.where(limited, lo, -np.inf), np.where(limited, hi, np.inf))


def _verified(stack, beta, target, q0, tol, wanted, iterations) -> TaskSolution | None:
    """FK of ``beta`` in the designed mode, checked against the target and the branch;
    None when a check fails (SingularityError propagates: the answer is singular)."""
    try:
        fk = stack.forward_kinematics(beta, q0=q0, tol=IK_CLOSURE_TOLERANCE)
    except SingularityError:
        raise
    except RsrkitError:
        return None
    error = float(np.abs(top_task(stack, fk.q) - target).max())
    floor = IK_FLOOR * max(1.0, stack.design.layer.link_length)
    if error > max(tol, floor):
        return None
    reached = _branch_name(leg_branches(stack, fk.q))
    if wanted and reached != wanted:
        return None
    return TaskSolution(
        beta=fk.beta,
        forward=fk,
        target=(float(target[0]), float(target[1]), float(target[2])),
        task_error=error,
        iterations=iterations,
        branch=reached,
    )


@dataclass(frozen=True)
class _IKAttempt:
    fk: StackSolution
    error: np.ndarray
    iterations: int
    reached: bool
    # where a continuation met its step's task with the legs off the branch asked: their
    # branches, and how far along the task path [0, 1] (the cause of the refusal)
    branches: tuple[str, ...] = ()
    progress: float = 0.0


def _ik_newton(stack, start: StackSolution, target, tol: float, max_iter: int) -> _IKAttempt:
    """Newton on the inputs with a backtracking line search on the task error (height
    measured in link lengths, so that metres and radians weigh alike)."""
    weight = np.array([1.0 / stack.design.layer.link_length, 1.0, 1.0])
    lo, hi = stack.motor_bounds
    fk = start
    error = top_task(stack, fk.q) - target
    merit = float(np.sum((weight * error) ** 2))
    it, stalled, best = 0, 0, np.inf
    while float(np.abs(error).max()) > tol:
        size = float(np.abs(error).max())
        stalled = stalled + 1 if size >= best else 0
        best = min(best, size)
        if stalled >= 2 and size <= IK_FLOOR:
            break  # at the floating-point floor of the closure and the pose
        if it >= max_iter:
            return _IKAttempt(fk, error, it, False)
        it += 1
        A = top_task_jacobian(stack, fk.q) @ fk.tangent
        step = -np.linalg.solve(A.T @ A + IK_DAMPING * np.eye(A.shape[1]), A.T @ error)
        step *= min(1.0, IK_STEP_LIMIT / max(float(np.abs(step).max()), 1e-300))
        alpha = 1.0
        while True:
            trial = stack.forward_kinematics(
                np.clip(fk.beta + alpha * step, lo, hi),
                q0=fk,
                tol=IK_CLOSURE_TOLERANCE,
                check_singularity=False,
                raise_on_failure=False,
            )
            if trial.converged:
                trial_error = top_task(stack, trial.q) - target
                trial_merit = float(np.sum((weight * trial_error) ** 2))
                if trial_merit < merit or size <= 1e3 * IK_FLOOR:
                    break
            alpha *= 0.5
            if alpha < 1.0 / 64.0:
                return _IKAttempt(fk, error, it, False)
        fk, error, merit = trial, trial_error, trial_merit
    return _IKAttempt(fk, error, it, True)


def _ik_continuation(
    stack, start, target, tol: float, max_iter: int, branch: str | None, max_halvings: int = 8
) -> _IKAttempt:
    """Newton along the straight task path from the start's task to the target, in
    steps of at most IK_STEP_LIMIT in rx, ry and as many link lengths in z, halving a
    step that fails or changes branch."""
    origin = top_task(stack, start.q)
    span = np.abs(target - origin) / np.array([stack.design.layer.link_length, 1.0, 1.0])
    h = min(1.0, IK_STEP_LIMIT / max(float(span.max()), 1e-300))
    s, fk, spent, halvings = 0.0, start, 0, 0
    while True:
        s_next = min(1.0, s + h)
        last = s_next >= 1.0
        goal = origin + (target - origin) * s_next
        attempt = _ik_newton(stack, fk, goal, tol if last else 1e-9, max_iter)
        spent += attempt.iterations
        legs = leg_branches(stack, attempt.fk.q)
        same = branch is None or _branch_name(legs) == branch
        if not (attempt.reached and same):
            halvings += 1
            if halvings > max_halvings:
                off = legs if attempt.reached else ()
                return _IKAttempt(attempt.fk, attempt.error, spent, False, off, s)
            h *= 0.5
            continue
        if last:
            return _IKAttempt(attempt.fk, attempt.error, spent, True)
        s, fk = s_next, attempt.fk


def _check_ik_mechanism(stack: object) -> None:
    if not isinstance(stack, Stack):
        raise ParameterError(
            f"height/tilt inverse kinematics needs a 3-RSR stack (its top platform is the "
            f"target); {getattr(stack, 'name', stack)!r} is not one: use "
            "mech.inverse_kinematics({frame: target}) for other robots"
        )
    if not stack.design.coupled and stack.design.layers > 1:
        raise ParameterError(
            f"{stack.name} is uncoupled: its {len(stack.actuation.motors)} inputs are not fixed "
            "by a top-platform target; solve each layer, or use the coupled stack"
        )


def _raise_unreachable(stack, target, branch, attempt: _IKAttempt) -> NoReturn:
    """The refusal of a target the IK did not reach on ``branch``: the task error left,
    or, where the continuation met its steps' task only with the legs on another branch,
    that cause and where along the path."""
    where = f"z = {target[0]:.6g} m, rx = {target[1]:.6g} rad, ry = {target[2]:.6g} rad"
    if attempt.branches:
        raise UnreachableError(
            f"{stack.name} did not reach {where} on the {branch} branch: the task path from "
            f"the start leaves that branch at {100.0 * attempt.progress:.3g} % (legs "
            f"{', '.join(attempt.branches)} there); try the other branch or another beta0",
            math.inf,
        )
    error = float(np.abs(attempt.error).max())
    raise UnreachableError(
        f"{stack.name} did not reach {where} on the {branch} branch: task error {error:.3g} "
        f"after {attempt.iterations} steps (a singularity between the start and the target? "
        "try beta0 closer to the answer)",
        error,
    )


def pose_ik(
    stack: Stack, target: pin.SE3, branch: str = "inward", *, tol: float = 1e-9
) -> TaskSolution:
    """Inputs reaching a full top-platform pose, or UnreachableError saying by how much.

    The 3-RSR's top platform moves in a 3-dimensional family: its x, y and the vertical
    rotation-vector component follow from (z, rx, ry). The target's z and (rx, ry) are
    solved for; if the reached pose differs from ``target`` by more than ``tol`` (m or
    rad), the error says how far the target is from the reachable family.
    """
    if not isinstance(target, pin.SE3):
        raise ParameterError(f"target must be a pin.SE3, got {brief(target)}")
    r = pin.log3(target.rotation)
    ik = height_tilt_ik(
        stack, float(target.translation[2]), float(r[0]), float(r[1]), branch=branch
    )
    reached = ik.forward.top
    position_off = float(np.linalg.norm(reached.translation - target.translation))
    rotation_off = float(np.linalg.norm(pin.log3(target.rotation.T @ reached.rotation)))
    if max(position_off, rotation_off) > tol:
        raise UnreachableError(
            f"the pose is not reachable exactly: with its height and tilt the top platform is "
            f"at {np.round(reached.translation, 9).tolist()} m, {position_off:.3g} m and "
            f"{rotation_off:.3g} rad away from the target (this mechanism fixes x, y and the "
            "vertical rotation component from z, rx, ry)",
            max(position_off, rotation_off),
        )
    return ik


#: Each leg on either root of its leg equation: all inward, all outward, then mixed.
_LEG_ROOTS = sorted(itertools.product((0, 1), repeat=3), key=lambda pick: (len(set(pick)), pick))


def frame_ik_seeds(stack: MirrorStack, targets: Sequence[FrameTarget]) -> list[np.ndarray]:
    """Inputs [rad] that put platforms at frame targets by the closed form: the starts
    the 3-RSR family gives [`rsrkit.core.solve.inverse.inverse_kinematics`][].

    For each target on the platform of layer k of a coupled stack with equal radii,
    platform k moves like the top of a k-layer stack: its (z, rx, ry) is read from the
    target (a full pose: [`project_to_family`][closed_form.project_to_family]; a position:
    the family's centre lies in the tilt's vertical plane at half the tilt from z), and
    the closed form gives each leg's two roots: 8 input sets (every combination, all
    inward first), wrapped into the motor limits. Starts only: the IK solves and checks
    from them, and a target the closed form cannot read gives none.
    """
    if not stack.classifiable or (stack.design.layers > 1 and not stack.design.coupled):
        return []
    layer_of = {layer.platform_frame: layer.layer for layer in stack.layers}
    seeds: list[np.ndarray] = []
    for target in targets:
        k = layer_of.get(frame_id(stack.model, target.frame))
        if k is not None:
            seeds += _leg_root_inputs(stack, _family_task(stack, target, k), k)
    return seeds


def _family_task(stack: MirrorStack, target: FrameTarget, k: int) -> tuple[float, float, float]:
    """(z [m], rx, ry [rad]) of the family member nearest a target of platform k."""
    if target.rotation is None:
        if target.position is None:  # an empty target (the IK refuses it): no seed
            return math.nan, 0.0, 0.0
        x, y, z = (float(v) for v in target.position)
        theta = 2.0 * math.atan2(math.hypot(x, y), z)
        if theta >= math.pi:  # the same rotation, turned the other way (a top below O)
            theta -= 2.0 * math.pi
        delta = math.atan2(y, x)
        return z, -theta * math.sin(delta), theta * math.cos(delta)
    position = target.position
    if position is None:  # a rotation only: at home's height
        position = stack.home_platforms[k - 1].translation
    try:
        read = closed_form.project_to_family(pin.SE3(target.rotation, position), layers=k)
    except RsrkitError:  # upside down
        return math.nan, 0.0, 0.0
    return float(read.height[0]), float(read.rx[0]), float(read.ry[0])


def _leg_root_inputs(
    stack: MirrorStack, task: tuple[float, float, float], k: int
) -> list[np.ndarray]:
    if not all(math.isfinite(v) for v in task):
        return []
    roots = []
    for branch in BRANCHES:
        try:
            roots.append(
                closed_form.inverse_kinematics(
                    *task, stack.design.layer, layers=k, branch=branch
                ).beta[0]
            )
        except RsrkitError:  # the knee plane misses a leg, or the tilt is too large
            return []
    lo, _, limited = (a[:3] for a in stack.motor_limits)
    out = []
    for pick in _LEG_ROOTS:
        beta = np.where(np.array(pick) == 0, roots[0], roots[1])
        out.append(np.where(limited, lo + np.mod(beta - lo, 2.0 * math.pi), beta))
    return out
