"""Closed-loop forward and inverse kinematics through Pinocchio's proximal solver.

Forward kinematics holds the motors at the given inputs and closes the loops with
:class:`rsrkit.closure.LoopSolver` (Pinocchio's ``ConstraintCholeskyDecomposition``).
For 3-RSR stacks it returns the designed (mirror) assembly mode by default: when the
solve from the start configuration lands in another mode (which happens near the
forward singularities at large tilts, where two modes come close), it is redone by
continuation along the straight input path from the start, each step predicted along
the closed-loop tangent and corrected by the closure solve, halving steps that change
the mode.

Inverse kinematics finds the motor inputs that put the top platform at height z and
horizontal rotation-vector components (rx, ry): damped least squares on the closed-loop
Jacobian d(z, rx, ry)/d(beta), with the loops closed again after every step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import eigenpy
import numpy as np
import pinocchio as pin

from ...errors import ConvergenceError, ParameterError, SingularityError, UnreachableError
from ...rsr import modes as assembly
from ..mechanism import Mechanism
from .closure import HeldJoints

#: Default closure tolerance [m].
FK_TOLERANCE = 1e-12
#: Below this reciprocal condition number of the passive block (unit columns), FK
#: reports a singularity (for the knee crossing of paper_eq9: within ~1e-5 rad of it).
SINGULAR_RCOND = 1e-6
#: Below this conditioning FK tightens its closure tolerance in proportion (the pose
#: error grows like residual / rcond), but not below the floating-point floor [m].
POLISH_RCOND = 1e-2
CLOSURE_FLOOR = 1e-15
#: Largest input change [rad] of one continuation step (halved on a mode change).
CONTINUATION_STEP = 0.2
#: Tolerance on the inverse-kinematics task (z [m], rx, ry [rad]), and the loop
#: tolerance [m] of the closures inside it (tighter than FK's default so that the task
#: error is not limited by the closure error).
IK_TOLERANCE = 1e-12
IK_CLOSURE_TOLERANCE = 1e-15
#: A task error this small that stops decreasing is the numerical floor: accepted.
IK_FLOOR = 1e-11
#: Damping (squared) of the least-squares step, and the largest input change per step [rad].
IK_DAMPING = 1e-12
IK_STEP_LIMIT = 0.2
BRANCHES = ("inward", "outward")


@dataclass(frozen=True)
class ForwardSolution:
    """Closed configuration for given motor inputs.

    Attributes:
        q: full configuration (nq).
        beta: motor values [rad], in ``mech.actuation.motors`` order.
        platforms: world pose of every platform, bottom to top (empty for robots that
            are not 3-RSR stacks).
        residual: largest loop or coupling error [m].
        iterations: closure iterations spent (continuation steps included).
        converged: residual <= tolerance.
        mode: ``designed``, ``other`` or ``unclassified`` (see rsrkit.assembly).
        within_limits: every one-dof joint is within its URDF limits.
        rcond: reciprocal condition number of the passive constraint block with unit
            columns (1 = well conditioned, 0 = forward singularity).
        tangent: dq/d(motors) at q, shape (nv, motors): the closed-loop Jacobian of
            the whole configuration (a warm start from this solution uses it).
        last_step, last_correction: predictor state of a warm-started solve: the input
            change from the warm start [rad], and the tangent-space correction (nv) the
            solve added to the first-order prediction; the next warm start extrapolates
            it (None for a cold solve).
    """

    q: np.ndarray
    beta: np.ndarray
    platforms: tuple[pin.SE3, ...]
    residual: float
    iterations: int
    converged: bool
    mode: str
    within_limits: bool
    rcond: float
    tangent: np.ndarray
    last_step: np.ndarray | None = None
    last_correction: np.ndarray | None = None

    @property
    def top(self) -> pin.SE3:
        """Pose of the top platform in the world frame."""
        if not self.platforms:
            raise ParameterError("this mechanism has no platform (not a 3-RSR stack)")
        return self.platforms[-1]


@dataclass(frozen=True)
class InverseSolution:
    """Motor inputs reaching a top-platform target, with the closed configuration.

    Attributes:
        beta: motor values [rad].
        forward: the closed configuration at ``beta`` (pose, residual, mode).
        target: the requested (z [m], rx [rad], ry [rad]).
        task_error: largest |reached - target| over (z, rx, ry) [m or rad].
        iterations: Newton steps on the inputs.
        branch: ``inward`` (every knee of the bottom layer on the root of its leg
            equation nearer the axis), ``outward`` (the other root), or ``mixed``.
    """

    beta: np.ndarray
    forward: ForwardSolution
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


def motor_vector(mech: Mechanism, beta, beta2=None) -> np.ndarray:
    """The motor values [rad] from ``beta`` (and ``beta2`` for an uncoupled double)."""
    n = mech.motor_q.size
    try:
        b = np.asarray(beta, dtype=float).reshape(-1)
        if beta2 is not None:
            b = np.concatenate([b, np.asarray(beta2, dtype=float).reshape(-1)])
    except (TypeError, ValueError):
        raise ParameterError(f"inputs must be numbers in rad, got {beta!r}") from None
    if b.size != n:
        hint = " (give beta2 for the upper layer)" if beta2 is None and 2 * b.size == n else ""
        raise ParameterError(
            f"{mech.name} has {n} motors ({', '.join(mech.actuation.motors)}); got {b.size} "
            f"input value(s){hint}"
        )
    lo, hi, limited = mech.motor_limits
    bad = ~np.isfinite(b) | (limited & ((b < lo) | (b > hi)))
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        if not np.isfinite(b[k]):
            raise ParameterError(f"inputs must be finite angles in rad, got {b.tolist()}")
        raise ParameterError(
            f"input {mech.actuation.motors[k]} = {b[k]!r} rad is outside its limits "
            f"[{lo[k]:.6g}, {hi[k]:.6g}] rad"
        )
    return b


def _held(mech: Mechanism, motors: np.ndarray) -> HeldJoints:
    return HeldJoints(mech.motor_q, mech.motor_v, motors)


def _unit_columns(J: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    norms = np.linalg.norm(J, axis=0)
    scale = np.where(norms > 0.0, norms, 1.0)
    return J / scale, scale


def passive_sigma_ratio(mech: Mechanism, jacobian: np.ndarray) -> float:
    """sigma_min / sigma_max of the passive columns of a constraint Jacobian (loop +
    coupling rows, columns scaled to unit norm): 0 when the motors no longer determine
    the passive joints (a forward, type-II singularity)."""
    Jp, _ = _unit_columns(jacobian[:, mech.passive_v])
    rows, cols = Jp.shape
    if rows < cols or cols == 0:
        return 0.0
    s = np.linalg.svd(Jp, compute_uv=False)
    return float(s[cols - 1] / s[0]) if s[0] > 0.0 else 0.0


def passive_analysis(mech: Mechanism, jacobian: np.ndarray) -> tuple[float, np.ndarray]:
    """Conditioning of the passive block and the closed-loop tangent at a closed q.

    From J_passive dq_passive + J_motor dq_motor = 0 (loop and coupling rows):
    dq_passive = -J_passive^-1 J_motor dq_motor (least squares when the loops have
    redundant rows). The square case uses Eigen's LU through eigenpy (Pinocchio's own
    binding layer), whose solve and condition estimate cost a few microseconds where
    numpy's take tens.

    Returns:
        rcond: reciprocal 1-norm condition number of the passive block with unit
            columns (1 = perfectly conditioned, 0 = forward singularity); for a
            non-square block, sigma_min / sigma_max.
        tangent: dq/d(motors), shape (nv, motors).
    """
    motor_v, passive = mech.motor_v, mech.passive_v
    Jp = jacobian[:, passive]
    Jm = jacobian[:, motor_v]
    T = mech.tangent_template.copy()
    rows, cols = Jp.shape
    if rows == cols and cols:
        scale = np.sqrt(np.einsum("ij,ij->j", Jp, Jp))
        scale[scale == 0.0] = 1.0
        lu = eigenpy.PartialPivLU(Jp / scale)
        rcond = float(lu.rcond())
        if not rcond > 0.0:  # exactly singular (or NaN)
            return 0.0, T
        T[passive, :] = -lu.solve(Jm) / scale[:, None]
        return rcond, T
    rcond = passive_sigma_ratio(mech, jacobian)
    T[passive, :] = -np.linalg.lstsq(Jp, Jm, rcond=None)[0]
    return rcond, T


def closed_loop_tangent(mech: Mechanism, jacobian: np.ndarray) -> np.ndarray:
    """dq/d(motors) at a closed configuration from its constraint Jacobian, (nv, motors)."""
    return passive_analysis(mech, jacobian)[1]


def _check_regular(mech: Mechanism, motors: np.ndarray, rcond: float, jacobian) -> None:
    """SingularityError naming the legs when rcond is below SINGULAR_RCOND."""
    if rcond >= SINGULAR_RCOND:
        return
    legs = _singular_loops(mech, jacobian)
    raise SingularityError(
        f"{mech.name} is singular at beta = {np.round(motors, 6).tolist()} rad: the motors "
        f"no longer determine the passive joints (reciprocal condition {rcond:.2e} < "
        f"{SINGULAR_RCOND:g}); legs (loops) involved: {list(legs)}",
        rcond,
        legs,
    )


def _singular_loops(mech: Mechanism, jacobian: np.ndarray) -> tuple[int, ...]:
    """Loops (1-based; 3-RSR: the leg numbers) that carry the lost rank."""
    Jp, _ = _unit_columns(jacobian[:, mech.passive_v])
    U, _, _ = np.linalg.svd(Jp, full_matrices=True)
    weights = U[:, min(Jp.shape) - 1]
    per_loop, start = [], 0
    for c in mech.closures:
        per_loop.append(float(np.linalg.norm(weights[start : start + c.rows])))
        start += c.rows
    if not per_loop:
        return ()
    top = max(per_loop)
    return tuple(k + 1 for k, w in enumerate(per_loop) if w >= 0.3 * top)


def forward_kinematics(
    mech: Mechanism,
    beta,
    beta2=None,
    q0: np.ndarray | ForwardSolution | None = None,
    *,
    tol: float = FK_TOLERANCE,
    max_iter: int = 30,
    raise_on_failure: bool = True,
    check_singularity: bool = True,
    warm_predictor: bool = True,
) -> ForwardSolution:
    """Close the loops with the motors at ``beta`` [rad].

    Args:
        mech: the mechanism.
        beta: motor inputs [rad] (3 for coupled stacks, 3 N for uncoupled, one per
            ``name_mot`` joint for other robots).
        beta2: the upper layer's inputs of an uncoupled double (instead of giving all
            six in ``beta``).
        q0: warm start: a nearby closed configuration (array) or the ForwardSolution
            of a nearby input (then its tangent is reused); default: home.
        tol: largest accepted loop error [m].
        max_iter: iteration budget of one closure solve.
        raise_on_failure: raise ConvergenceError instead of returning converged=False.
        check_singularity: raise SingularityError when the result is (nearly) singular.
        warm_predictor: start from the start configuration (q0, or home) moved along
            its closed-loop tangent dq/dbeta by the input change: a first-order predictor.
    """
    motors = motor_vector(mech, beta, beta2)
    previous = q0 if isinstance(q0, ForwardSolution) else None
    if q0 is None:
        start = mech.q_home
    else:
        start = previous.q if previous else mech.check_configuration(q0, "q0")
    guess, step, predicted = start, motors - start[mech.motor_q], None
    if warm_predictor:
        # First-order prediction along the closed-loop tangent at the start ...
        if previous is not None:
            tangent = previous.tangent
        elif q0 is None:
            tangent = mech.home_tangent
        else:
            tangent = closed_loop_tangent(mech, mech.solver.constraint_jacobian(start))
        predicted = tangent @ step
        # ... plus, along a trajectory, the second-order term the last step needed,
        # rescaled to this step (it grows with the square of the input change).
        guess = pin.integrate(mech.model, start, predicted + _curvature(previous, step))
    result = mech.solver.solve(guess, _held(mech, motors), tol=tol, max_iter=max_iter)
    iterations = result.iterations
    mode = assembly.assembly_mode(mech, result.q)
    within = mech.within_limits(result.q)
    if not _acceptable(mech, result, mode, within) and _acceptable_start(mech, start):
        # The direct solve left the start's branch (the designed mode of a 3-RSR stack;
        # the joint limits of other robots): follow the input path instead.
        result, spent = _continuation(mech, start, motors, tol, max_iter)
        iterations += spent
        mode = assembly.assembly_mode(mech, result.q)
        within = mech.within_limits(result.q)
    if not result.converged and raise_on_failure:
        raise ConvergenceError(
            f"forward kinematics of {mech.name} at beta = {np.round(motors, 6).tolist()} rad did "
            f"not converge: loop residual {result.residual:.3g} m after {iterations} iterations "
            "(the inputs may be outside the workspace or at a singularity)",
            result.residual,
            iterations,
        )
    rcond, tangent = passive_analysis(mech, result.jacobian)
    if result.converged and 0.0 < rcond < POLISH_RCOND:
        # Ill-conditioned: the pose error is about residual / rcond, so tighten the
        # closure in proportion (one or two more quadratic steps), down to the floor.
        tighter = max(tol * rcond / POLISH_RCOND, CLOSURE_FLOOR)
        polished = result
        if result.residual > tighter:
            polished = mech.solver.solve(result.q, _held(mech, motors), tol=tighter, max_iter=3)
        if polished.residual < result.residual:
            iterations += polished.iterations
            result = polished
            rcond, tangent = passive_analysis(mech, result.jacobian)
    if check_singularity and result.converged:
        _check_regular(mech, motors, rcond, result.jacobian)
    correction = None
    if predicted is not None and result.converged and previous is not None:
        correction = pin.difference(mech.model, start, result.q) - predicted
    return ForwardSolution(
        q=result.q,
        beta=motors,
        platforms=tuple(mech._platform_poses(result.q)),
        residual=result.residual,
        iterations=iterations,
        converged=result.converged,
        mode=mode,
        within_limits=within,
        rcond=rcond,
        tangent=tangent,
        last_step=step if correction is not None else None,
        last_correction=correction,
    )


def _curvature(previous: ForwardSolution | None, step: np.ndarray) -> np.ndarray | float:
    """Second-order predictor term: the previous step's correction scaled by
    (|step| / |previous step|)^2 when the two steps point the same way, else 0."""
    if previous is None or previous.last_correction is None:
        return 0.0
    last = previous.last_step
    n_last, n_step = float(np.linalg.norm(last)), float(np.linalg.norm(step))
    if n_last == 0.0 or n_step == 0.0 or float(last @ step) < 0.9 * n_last * n_step:
        return 0.0
    ratio = n_step / n_last
    return previous.last_correction * (ratio * ratio) if ratio < 2.0 else 0.0


def _acceptable(mech: Mechanism, result, mode: str | None = None, within=None) -> bool:
    """A converged solve in the designed mode (3-RSR stacks), or within every one-dof
    joint's URDF limits (other robots, whose modes rsrkit cannot name)."""
    if not result.converged:
        return False
    if assembly.classifiable(mech):
        mode = assembly.assembly_mode(mech, result.q) if mode is None else mode
        return mode == assembly.DESIGNED
    return mech.within_limits(result.q) if within is None else within


def _acceptable_start(mech: Mechanism, q: np.ndarray) -> bool:
    if assembly.classifiable(mech):
        return assembly.assembly_mode(mech, q) == assembly.DESIGNED
    return mech.within_limits(q)


def _continuation(mech, start, motors, tol, max_iter, max_halvings: int = 6):
    """Follow the straight input path from ``start`` to ``motors``: predict each step
    along the closed-loop tangent, correct it by the closure solve, and halve a step
    that fails or is not acceptable (leaves the designed mode or the joint limits)."""
    held0 = start[mech.motor_q]
    current = mech.solver.solve(start, _held(mech, held0), tol=1e-9, max_iter=max_iter)
    spent = current.iterations
    s, q, J = 0.0, current.q, current.jacobian
    span = float(np.max(np.abs(motors - held0))) if motors.size else 0.0
    h = 1.0 if span == 0.0 else min(1.0, CONTINUATION_STEP / span)
    halvings = 0
    while True:
        s_next = min(1.0, s + h)
        last = s_next >= 1.0
        target = held0 + (motors - held0) * s_next
        guess = pin.integrate(
            mech.model, q, closed_loop_tangent(mech, J) @ (target - q[mech.motor_q])
        )
        result = mech.solver.solve(
            guess, _held(mech, target), tol=tol if last else 1e-9, max_iter=max_iter
        )
        spent += result.iterations
        ok = _acceptable(mech, result)
        if not ok:
            halvings += 1
            if halvings > max_halvings:
                return result, spent
            h *= 0.5
            continue
        if last:
            return result, spent
        s, q, J = s_next, result.q, result.jacobian


def top_task(mech: Mechanism, q: np.ndarray) -> np.ndarray:
    """(z [m], rx, ry [rad]) of the top platform at q: its height and the horizontal
    components of its rotation vector log3(R) (world frame)."""
    top = mech.platform_poses(q)[-1]
    r = pin.log3(top.rotation)
    return np.array([top.translation[2], r[0], r[1]])


def top_task_jacobian(mech: Mechanism, q: np.ndarray) -> np.ndarray:
    """d(z, rx, ry)/dq (3 x nv) of the top platform at q (tree Jacobian: the loops are
    not enforced; multiply by a closed-loop tangent for d/dbeta)."""
    model, data = mech.model, mech.solver.data
    frame = mech.layers[-1].platform_frame
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    J_world = pin.getFrameJacobian(model, data, frame, pin.LOCAL_WORLD_ALIGNED)
    J_local = pin.getFrameJacobian(model, data, frame, pin.LOCAL)
    R = data.oMf[frame].rotation
    drot = pin.Jlog3(R) @ J_local[3:6, :]
    return np.vstack([J_world[2:3, :], drot[0:2, :]])


def leg_branches(mech: Mechanism, q: np.ndarray) -> tuple[str, ...]:
    """``inward`` / ``outward`` for each leg of the bottom layer at a closed designed-mode q
    (the knee plane's normal is the direction of the bottom platform's centre, O1 = 2 d n)."""
    from ...rsr.closed_form import knee_branches

    position = mech.platform_poses(q)[0].translation
    normal = position / np.linalg.norm(position)
    return knee_branches(q[mech.layer_input_q[0]], normal, mech.design.layer)


def _branch_name(branches: tuple[str, ...]) -> str:
    return branches[0] if len(set(branches)) == 1 else "mixed"


def inverse_kinematics(
    mech: Mechanism,
    height: float,
    rx: float,
    ry: float,
    branch: str = "inward",
    *,
    beta0=None,
    q0: np.ndarray | ForwardSolution | None = None,
    tol: float = IK_TOLERANCE,
    max_iter: int = 50,
) -> InverseSolution:
    """Motor inputs [rad] that put the top platform at (height [m], rx, ry [rad]).

    Args:
        mech: a coupled 3-RSR stack (single, double, N-layer).
        height: z of the top platform frame in the world frame [m].
        rx, ry: horizontal components of the top platform's rotation vector [rad]; the
            vertical component is zero for this family.
        branch: ``inward`` (knees inside the base revolutes) or ``outward``; selects the
            starting inputs of the Newton iteration.
        beta0: explicit starting inputs instead of the branch's (then the answer's branch
            is whatever the iteration reaches from there, reported in ``branch``).
        q0: warm start for the first closure solve (a nearby closed configuration or
            ForwardSolution, e.g. the previous sample of a trajectory).
        tol: accepted task error [m, rad].
        max_iter: Newton steps on the inputs.
    """
    _check_ik_mechanism(mech)
    try:
        target = np.array([height, rx, ry], dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(
            f"height, rx, ry must be numbers [m, rad, rad], got {height!r}, {rx!r}, {ry!r}"
        ) from None
    if target.shape != (3,) or not np.all(np.isfinite(target)):
        raise ParameterError(f"target (height, rx, ry) must be finite, got {target.tolist()}")
    if not isinstance(branch, str) or branch not in BRANCHES:
        raise ParameterError(f"branch {branch!r} is not one of {', '.join(BRANCHES)}")
    _check_reach(mech, target, branch)
    home = mech.design.layer.home_input
    if beta0 is None:
        start_input = home if branch == "inward" else np.pi - home
        beta = np.full(len(mech.actuation.motors), start_input)
    else:
        beta = motor_vector(mech, beta0)
    start = forward_kinematics(mech, beta, q0=q0, tol=IK_CLOSURE_TOLERANCE, check_singularity=False)
    wanted = branch if beta0 is None else None
    attempt = _ik_newton(mech, start, target, tol, max_iter)
    if not attempt.reached or (wanted and _branch_name(leg_branches(mech, attempt.fk.q)) != wanted):
        # Newton from the start slid away (strongly curved task map near singularities):
        # follow the straight task path from the start's (z, rx, ry) to the target.
        attempt = _ik_continuation(mech, start, target, tol, max_iter, wanted)
    if not attempt.reached:
        _raise_unreachable(mech, target, branch, attempt.error, attempt.iterations)
    fk = attempt.fk
    if fk.rcond < SINGULAR_RCOND:  # the Newton steps did not check: the answer must be regular
        _check_regular(mech, fk.beta, fk.rcond, mech.solver.constraint_jacobian(fk.q))
    return InverseSolution(
        beta=fk.beta,
        forward=fk,
        target=(float(target[0]), float(target[1]), float(target[2])),
        task_error=float(np.abs(attempt.error).max()),
        iterations=attempt.iterations,
        branch=_branch_name(leg_branches(mech, fk.q)),
    )


@dataclass(frozen=True)
class _IKAttempt:
    fk: ForwardSolution
    error: np.ndarray
    iterations: int
    reached: bool


def _ik_newton(
    mech: Mechanism, start: ForwardSolution, target: np.ndarray, tol: float, max_iter: int
) -> _IKAttempt:
    """Newton on the inputs with a backtracking line search on the task error (height
    measured in link lengths, so that metres and radians weigh alike)."""
    weight = np.array([1.0 / mech.design.layer.link_length, 1.0, 1.0])
    lo, hi = mech.motor_limits[0], mech.motor_limits[1]
    fk = start
    error = top_task(mech, fk.q) - target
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
        A = top_task_jacobian(mech, fk.q) @ fk.tangent
        step = -np.linalg.solve(A.T @ A + IK_DAMPING * np.eye(A.shape[1]), A.T @ error)
        step *= min(1.0, IK_STEP_LIMIT / max(float(np.abs(step).max()), 1e-300))
        alpha = 1.0
        while True:
            trial = forward_kinematics(
                mech,
                np.clip(fk.beta + alpha * step, lo, hi),
                q0=fk,
                tol=IK_CLOSURE_TOLERANCE,
                check_singularity=False,
                raise_on_failure=False,
            )
            if trial.converged:
                trial_error = top_task(mech, trial.q) - target
                trial_merit = float(np.sum((weight * trial_error) ** 2))
                if trial_merit < merit or size <= 1e3 * IK_FLOOR:
                    break
            alpha *= 0.5
            if alpha < 1.0 / 64.0:
                return _IKAttempt(fk, error, it, False)
        fk, error, merit = trial, trial_error, trial_merit
    return _IKAttempt(fk, error, it, True)


def _ik_continuation(
    mech: Mechanism,
    start: ForwardSolution,
    target: np.ndarray,
    tol: float,
    max_iter: int,
    branch: str | None,
    max_halvings: int = 8,
) -> _IKAttempt:
    """Newton along the straight task path from the start's task to the target, in
    steps of at most IK_STEP_LIMIT in rx, ry and as many link lengths in z, halving a
    step that fails or changes branch."""
    origin = top_task(mech, start.q)
    span = np.abs(target - origin) / np.array([mech.design.layer.link_length, 1.0, 1.0])
    h = min(1.0, IK_STEP_LIMIT / max(float(span.max()), 1e-300))
    s, fk, spent, halvings = 0.0, start, 0, 0
    while True:
        s_next = min(1.0, s + h)
        last = s_next >= 1.0
        goal = origin + (target - origin) * s_next
        attempt = _ik_newton(mech, fk, goal, tol if last else 1e-9, max_iter)
        spent += attempt.iterations
        same = branch is None or _branch_name(leg_branches(mech, attempt.fk.q)) == branch
        if not (attempt.reached and same):
            halvings += 1
            if halvings > max_halvings:
                return _IKAttempt(attempt.fk, attempt.error, spent, False)
            h *= 0.5
            continue
        if last:
            return _IKAttempt(attempt.fk, attempt.error, spent, True)
        s, fk = s_next, attempt.fk


def _check_ik_mechanism(mech: Mechanism) -> None:
    if not mech.layers or mech.design is None:
        raise ParameterError(
            f"inverse kinematics needs a 3-RSR stack (its top platform is the target); "
            f"{mech.name} is not one"
        )
    if not mech.design.coupled and mech.design.layers > 1:
        raise ParameterError(
            f"{mech.name} is uncoupled: its {len(mech.actuation.motors)} inputs are not fixed "
            "by a top-platform target; solve each layer, or use the coupled stack"
        )


def _check_reach(mech: Mechanism, target: np.ndarray, branch: str) -> None:
    """Fail fast on targets the legs cannot reach: the closed form's leg-by-leg test (does
    the knee plane of the target meet each lower link's circle?) and whether the inputs
    it needs are within the motors' limits. Only a diagnosis: the numerical IK does not
    start from the closed-form answer."""
    if not mech.design.layer.equal_radii:
        return
    from ...rsr import closed_form

    try:
        exact = closed_form.inverse_kinematics(
            target[0],
            target[1],
            target[2],
            mech.design.layer,
            layers=mech.design.layers,
            branch=branch,
        ).beta[0]
    except UnreachableError as exc:
        raise UnreachableError(f"{mech.name}: {exc}", exc.shortfall, exc.legs) from None
    lo, hi, limited = (a[:3] for a in mech.motor_limits)
    wrapped = lo + np.mod(exact - lo, 2.0 * np.pi)
    outside = limited & (wrapped > hi)
    if outside.any():
        legs = tuple(int(i) + 1 for i in np.flatnonzero(outside))
        beyond = np.minimum(wrapped - hi, lo + 2.0 * np.pi - wrapped)
        excess = float(beyond[outside].max())
        detail = ", ".join(f"leg {i}: beta = {math.degrees(wrapped[i - 1]):.4f} deg" for i in legs)
        raise UnreachableError(
            f"{mech.name} reaches z = {target[0]:.6g} m, rx = {target[1]:.6g} rad, ry = "
            f"{target[2]:.6g} rad on the {branch} branch only with inputs outside their limits "
            f"[{lo[0]:.6g}, {hi[0]:.6g}] rad ({detail}; {excess:.3g} rad beyond); try the "
            "other branch",
            excess,
            legs,
        )


def _raise_unreachable(mech, target, branch, error, iterations):
    """The Newton iteration failed on a target that passed the reach test (_check_reach):
    report the remaining task error (a singularity on the way is the usual cause)."""
    raise UnreachableError(
        f"{mech.name} did not reach z = {target[0]:.6g} m, rx = {target[1]:.6g} rad, ry = "
        f"{target[2]:.6g} rad on the {branch} branch: task error "
        f"{float(np.abs(error).max()):.3g} after {iterations} steps (a singularity between the "
        "start and the target? try beta0 closer to the answer)",
        float(np.abs(error).max()),
    )


def inverse_kinematics_pose(
    mech: Mechanism, target: pin.SE3, branch: str = "inward", *, tol: float = 1e-9
) -> InverseSolution:
    """Inputs reaching a full top-platform pose, or UnreachableError saying by how much.

    The 3-RSR's top platform moves in a 3-dimensional family: its x, y and the vertical
    rotation-vector component follow from (z, rx, ry). The target's z and (rx, ry) are
    solved for; if the reached pose differs from ``target`` by more than ``tol`` (m or
    rad), the error says how far the target is from the reachable family.
    """
    r = pin.log3(target.rotation)
    ik = inverse_kinematics(
        mech, float(target.translation[2]), float(r[0]), float(r[1]), branch=branch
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
