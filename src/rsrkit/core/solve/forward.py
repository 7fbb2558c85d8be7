"""Closed-loop forward kinematics: the motors held, the loops closed, the answer re-checked.

Every solution that returns has been checked once more from scratch: the loops and
couplings closed within the tolerance, the motors at the requested values, the
configuration in the requested assembly mode (a family's classifier) or, for robots
without one, on the start's branch, and within the joint limits when the mechanism
respects them. Anything else raises a named error
([`ConvergenceError`][], [`AssemblyModeError`][], [`SingularityError`][]) or,
with ``raise_on_failure=False``, returns ``converged=False`` with the reason.

How the answer is found (``docs/solvers.md``): a first-order prediction from the start
along its closed-loop tangent (or the family's closed-form prediction: for a cold start,
and for a warm one where the two agree), corrected by the reduced Newton solve; when
that lands outside the requested mode or fails, continuation along the straight motor
path from the start (then from home), halving steps that fail, change mode or come near
a singularity; after a warm start that fails, the family's closed-form prediction.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..._validate import brief
from ...errors import (
    AssemblyModeError,
    ConvergenceError,
    JointLimitError,
    ParameterError,
    SingularityError,
)
from ...limits import MAX_SOLVER_ITERATIONS
from ..model.configuration import (
    check_configuration,
    check_frames,
    check_solution,
    check_tolerance,
    frame_placements,
)
from ..model.limits import limit_violation, within_limits, worst_limit, wrap, wrap_velocity
from ..model.motors import motor_difference, motor_values, motor_vector
from . import native
from .closure import ClosureResult, ClosureTolerance
from .conditioning import analyse_passive
from .options import DEFAULT_OPTIONS, FKOptions
from .structure import (
    held,
    home_analysis,
    home_sign,
    passive,
    passive_sign,
    row_weights,
    step_solver,
)

if TYPE_CHECKING:
    from ..model.closed_loop import ClosedLoopModel

__all__ = [
    "ANY",
    "BEND_FLOOR",
    "BEND_RATIO",
    "CONTINUATION_STEP",
    "SINGULAR_RCOND",
    "ForwardSolution",
    "forward_kinematics",
    "python_forward_kinematics",
    "singular_loops",
]

#: ``mode=ANY`` accepts any closed configuration (still within limits when respected).
ANY = "any"
#: Below this reciprocal condition of the passive block, the motors no longer determine
#: the passive joints: a forward (type II) singularity (the default of
#: ``Mechanism.singular_rcond``).
SINGULAR_RCOND = 1e-6
#: Below this conditioning the closure is tightened in proportion (the pose error grows
#: like residual / rcond), down to the floating-point floor (relative).
POLISH_RCOND = 1e-2
CLOSURE_FLOOR = 1e-15
#: Largest motor change of one continuation step [rad, or mechanism sizes for prismatic
#: motors], halved on failure at most MAX_HALVINGS times in a row. For robots without a
#: mode classifier it is also the longest motor step over which a direct solve from the
#: start's tangent is trusted to stay on the start's branch: a longer one is followed by
#: continuation (a 0.6 rad step of the five-bar from home converged on the other elbow,
#: 0.1 rad from its prediction: well within JUMP_LIMIT).
CONTINUATION_STEP = 0.2
MAX_HALVINGS = 12
#: Closure tolerance (relative) of intermediate continuation steps.
PATH_TOLERANCE = 1e-9
#: Largest correction a solve may make to its prediction [rad, or mechanism sizes for
#: translations]: a corrector that moves further has jumped to some other branch of the
#: closure, so the answer is found by continuation instead (a guard for robots without
#: a mode classifier, where the answer could otherwise silently change assembly mode).
JUMP_LIMIT = 0.5
#: For a robot whose passive block has no orientation to keep (the start's sign is 0: no
#: classifier, and a block whose spaces turn, such as Cassie's springs), a solve whose
#: correction from its prediction is more than BEND_RATIO times its motor step is not
#: trusted to keep the start's branch: the closure bends too much over that step. Shorter
#: steps follow (the correction shrinks with the square of the step). cassie_v2's 0.15
#: rad foot step from home closed on the other branch of the foot crank, 0.13 from its
#: prediction; the 40-step chain it must equal takes 0.03 rad steps. Corrections up to
#: BEND_FLOOR always pass: a start closed only to its tolerance is corrected too, by more
#: near a singularity (1.2e-4 over a 1.5e-5 step of cassie_v2 at rcond 2e-7).
BEND_RATIO = 0.25
BEND_FLOOR = 0.01
#: A warm start's first-order prediction gives way to the family's closed form when the
#: two agree within this [rad, or mechanism sizes for translations]: the closed form is
#: then on the start's branch (two branches meet only at a singularity), and a warm call
#: it closes needs no Newton iteration. Along a trajectory they agree to ~3e-6.
PREDICTION_AGREEMENT = 1e-2


@dataclass(frozen=True)
class ForwardSolution:
    """Closed configuration for given motor values.

    Attributes:
        q: full configuration (nq).
        motors: motor values [rad or m], in ``name_mot`` order.
        frames: world placement of each requested frame (default: the mechanism's end
            effectors), in request order.
        residual: largest loop gap [m], 6d-loop rotation or coupling error [rad].
        iterations: Newton iterations spent (continuation included).
        converged: every check passed (always True unless ``raise_on_failure=False``).
        mode: assembly mode of q (``unclassified`` for robots without a classifier).
        within_limits: every one-dof joint within its URDF limits (with a small slack).
        rcond: reciprocal condition of the passive block (1 = well conditioned, 0 =
            forward singularity), at its generic rank.
        tangent: dq/d(motors) at q, (nv, motors): the closed-loop Jacobian of the whole
            configuration (a warm start from this solution uses it).
        idle: passive freedoms the motors do not fix (no Newton step moves along them;
            a whole solve may, docs/solvers.md).
        reason: why ``converged`` is False (empty otherwise).
        sign: orientation of the passive block (``structure.passive_sign``: the sign of
            its determinant, or of its projection on home's singular directions when it is
            not square; 0 when it has none, or the family classifies assembly modes):
            solves keep it on robots without a mode classifier.
        last_step, last_correction: predictor state of a warm-started solve (the motor
            change from the warm start, and the correction the solve added to the
            first-order prediction); None for a cold solve.
    """

    q: np.ndarray
    motors: np.ndarray
    frames: dict[str, pin.SE3]
    residual: float
    iterations: int
    converged: bool
    mode: str
    within_limits: bool
    rcond: float
    tangent: np.ndarray
    idle: int = 0
    reason: str = ""
    sign: int = 0
    last_step: np.ndarray | None = field(default=None, repr=False)
    last_correction: np.ndarray | None = field(default=None, repr=False)


@dataclass(frozen=True)
class _Judged:
    """A corrector result with its checks."""

    result: ClosureResult
    mode: str
    within: bool
    rcond: float
    tangent: np.ndarray
    sign: int
    problem: str  # "" when acceptable; else converge | mode | limits | branch | singular
    detail: str = ""
    at_target: bool = True  # False: a continuation step short of the requested motors

    @property
    def ok(self) -> bool:
        return not self.problem


def forward_kinematics(
    cl: ClosedLoopModel,
    motors: Sequence[float] | np.ndarray,
    options: FKOptions = DEFAULT_OPTIONS,
    result: tuple | None = None,
) -> ForwardSolution:
    """Close the loops with the motors at ``motors``: the native engine's happy path,
    else the Python solver ([`python_forward_kinematics`][]).

    Args:
        cl: the closed-loop model.
        motors: one value per ``name_mot`` joint [rad, or m for prismatic motors].
        options: the call's options ([`FKOptions`][]:
            warm start ``q0``, ``frames``, ``mode``, relative ``tol``, ``max_iter``,
            ``raise_on_failure``, ``check_singularity``, ``predict``).
        result: the class of the answer and its extra fields, (ForwardSolution subclass,
            ((field, frame ids), ...)), e.g. the family's ``cl.family.solution``; default
            a plain ForwardSolution.
    """
    fast = native.solve(cl, motors, options, result)
    if fast is not None:  # the compiled happy path (rsrkit.core.solve.native); else Python
        return fast
    return python_forward_kinematics(cl, motors, options, result)


def python_forward_kinematics(
    cl: ClosedLoopModel,
    motors: Sequence[float] | np.ndarray,
    options: FKOptions = DEFAULT_OPTIONS,
    result: tuple | None = None,
) -> ForwardSolution:
    """[`forward_kinematics`][] on the pure-Python path (the reference)."""
    solution = _solve(cl, motors, options)
    return solution if result is None or not result[1] else _as_result(cl, solution, result)


#: How a failed attempt of the engine ended (fk_engine.hpp's AttemptEnd), besides the
#: direct solve (0): a continuation that could not start at its origin, one that stalled.
_NO_START, _STALLED = 1, 2


def _engine_refusal(
    cl: ClosedLoopModel, motors: object, options: FKOptions, refusal: tuple, result: tuple | None
) -> ForwardSolution:
    """The native engine's refused call (``refusal``: its iterations, the continuations it
    started and its failed attempts, fk_module.cpp's ``refusal``) raised as the Python path
    raises it, or returned unconverged: the same arguments checked in the same order, the
    attempts' checks and iterates as the engine found them, worded by the same
    ``_failure``, without solving again (a refused sample of a workspace sweep spent most
    of its time there)."""
    target = motor_vector(cl, motors)
    with _singular_solves(cl, target):
        requested, relative, max_iter, names, start = _arguments(cl, options)
        iterations, paths, attempts = refusal
        failures = [_engine_attempt(cl, *attempt) for attempt in attempts]
        start_mode = cl.family.assembly_mode(start)
        check = bool(options.check_singularity)
        asked = _Asked(requested, check, max_iter, start_mode, paths, relative)
        solution = _failure(
            cl, target, failures, iterations, names, options.raise_on_failure, asked
        )
    return solution if result is None or not result[1] else _as_result(cl, solution, result)


def _engine_attempt(
    cl: ClosedLoopModel,
    q: np.ndarray,
    gap: float,
    angle: float,
    iterations: int,
    converged: bool,
    mode: str,
    within: bool,
    rcond: float,
    sign: int,
    status: int,
    guard: int,
    moved: float,
    span: float,
    end: int,
    from_home: bool,
    s: float,
    at_target: bool,
) -> _Judged:
    """One failed attempt of the engine as _judge and _continuation describe theirs: its
    checks as the engine made them (problem, mode, limits, rcond, orientation), the
    Jacobian and tangent at its iterate from Pinocchio (the error's singular loops, an
    unconverged answer's tangent)."""
    jacobian = cl.solver.constraint_jacobian(q)
    tangent = _analyse(cl, q, jacobian).tangent
    closure = ClosureResult(q, gap, angle, iterations, converged, jacobian)
    problem = native.PROBLEMS[status]
    if guard:
        detail = _branch_detail(guard, moved, span)
    else:
        detail = _problem_detail(cl, problem, q, closure.residual, iterations, mode, rcond)
    label = "home" if from_home else "the start"
    if end == _NO_START:
        detail = _no_start(label, detail)
    elif end == _STALLED:
        detail = _stalled(label, s, detail)
    return _Judged(closure, mode, within, rcond, tangent, sign, problem, detail, at_target)


def _as_result(cl: ClosedLoopModel, sol: ForwardSolution, result: tuple) -> ForwardSolution:
    """``sol`` as ``result``'s class, its extra fields filled with the placements of their
    frames (taken from ``sol.frames`` when it holds them)."""
    cls, fields = result
    out = object.__new__(cls)
    # The same fields plus the extra ones, without running the dataclass __init__ a
    # second time (this is the hot path of warm forward kinematics).
    out.__dict__.update(sol.__dict__)
    model = cl.model
    for name, ids in fields:
        names = [model.frames[i].name for i in ids]
        try:
            placements = tuple([sol.frames[n] for n in names])
        except KeyError:  # other frames were requested
            placements = tuple(frame_placements(cl, sol.q, names).values())
        out.__dict__[name] = placements
    return out


def _arguments(cl: ClosedLoopModel, options: FKOptions):
    """(requested mode, relative tolerance, max_iter, frame names, start configuration) of
    a call, each checked, in the order the Python path checks them (after the motors)."""
    requested = _requested_mode(cl, options.mode)
    relative = check_tolerance(cl, options.tol)
    max_iter = _positive_int(options.max_iter, "max_iter")
    frames, q0 = options.frames, options.q0
    names = cl.end_effectors if frames is None else check_frames(cl, frames)
    if q0 is None:
        start = cl.q0
    elif isinstance(q0, ForwardSolution):
        check_solution(cl, q0)
        start = q0.q
    else:
        start = check_configuration(cl, q0, "q0")
    return requested, relative, max_iter, names, start


def _solve(cl: ClosedLoopModel, motors: object, options: FKOptions) -> ForwardSolution:
    q0, raise_on_failure = options.q0, options.raise_on_failure
    check_singularity, predict = options.check_singularity, options.predict
    target = motor_vector(cl, motors)
    with _singular_solves(cl, target):
        requested, relative, max_iter, names, start = _arguments(cl, options)
        tolerance = ClosureTolerance.relative(relative, cl.scale)
        previous = q0 if isinstance(q0, ForwardSolution) else None
        if q0 is None:
            start_tangent, start_sign = home_analysis(cl).tangent, home_sign(cl)
        elif previous is not None:
            start_tangent, start_sign = previous.tangent, previous.sign
        else:
            judged_start = _analyse(cl, start)
            start_tangent, start_sign = judged_start.tangent, judged_start.sign
        step = motor_difference(cl, target - motor_values(cl, start))
        predicted = start_tangent @ step
        guess = pin.integrate(cl.model, start, predicted + _curvature(previous, step))
        closed_form = None  # the family's prediction, where it may start this solve
        if predict and (q0 is None or _closed_form_mode(cl, requested)):
            closed_form = _predict(cl, target)
        # a warm start keeps its first-order prediction unless the two agree (its branch)
        seeded = closed_form is not None and (q0 is None or _agrees(cl, guess, closed_form))
        if seeded:
            guess = closed_form
        # without a classifier, only a short step from the start's tangent keeps its branch
        trusted = seeded or requested is not None  # the family's closed form, or its modes
        distant = "" if trusted else _distant(cl, step)
        span = 0.0 if trusted else _span(cl, step)
        first = _correct(cl, guess, target, tolerance, max_iter)
        judged = _judge(cl, first, requested, start_sign, check_singularity, guess, distant, span)
        iterations = judged.result.iterations
        failures = [judged]
        origins: list[np.ndarray] = []
        # The family's closed form put a singular cold attempt on its mode's solution at these
        # motors: a continuation in the same mode can only stall before it, halving its
        # steps near the singularity (on 9 000 seeded rows of the single and double layers,
        # 807 such attempts, none rescued; 1.5 ms a row of the double layer), so none is
        # tried. The engine's rule too (fk_engine.hpp).
        settled = q0 is None and seeded and judged.problem == "singular"
        if not judged.ok and not settled:
            origins = [start] if _start_acceptable(cl, start, requested) else []
            # Home too, unless the start is home with home's orientation: the same path
            # again, which fails the same way (a workspace sweep restarts from home after
            # each refusal: Cassie's refused samples ran each continuation twice).
            at_home = np.array_equal(start, cl.q0) and start_sign == home_sign(cl)
            if q0 is not None and not at_home and _start_acceptable(cl, cl.q0, requested):
                origins.append(cl.q0)
            for origin in origins:
                sign = start_sign if origin is start else home_sign(cl)
                label = "home" if origin is cl.q0 or q0 is None or at_home else "the start"
                judged, spent = _continuation(
                    cl,
                    origin,
                    target,
                    tolerance,
                    max_iter,
                    requested,
                    sign,
                    check_singularity,
                    label,
                )
                iterations += spent
                if judged.ok:
                    break
                failures.append(judged)
        if not judged.ok and q0 is not None and closed_form is not None and not seeded:
            # A warm start that led nowhere (its paths crossed singularities): the family's
            # closed-form prediction (of its designed mode), as a cold call would start.
            result = _correct(cl, closed_form, target, tolerance, max_iter)
            judged = _judge(cl, result, requested, home_sign(cl), check_singularity, closed_form)
            iterations += result.iterations
            if not judged.ok:
                detail = f"the solve from the closed-form prediction: {judged.detail}"
                failures.append(replace(judged, detail=detail))
        if not judged.ok:
            start_mode = cl.family.assembly_mode(start)
            asked = _Asked(
                requested, check_singularity, max_iter, start_mode, len(origins), relative
            )
            return _failure(cl, target, failures, iterations, names, raise_on_failure, asked)
        judged, spent = _polish(cl, judged, target, tolerance, requested, start_sign)
        iterations += spent
        _recheck(cl, judged, target, tolerance, requested)
        if check_singularity:
            _check_regular(cl, target, judged)
        correction = None
        if previous is not None:
            correction = pin.difference(cl.model, start, judged.result.q) - predicted
        return ForwardSolution(
            q=judged.result.q,
            motors=target,
            frames=frame_placements(cl, judged.result.q, names, updated=True),
            residual=judged.result.residual,
            iterations=iterations,
            converged=True,
            mode=judged.mode,
            within_limits=judged.within,
            rcond=judged.rcond,
            tangent=judged.tangent,
            idle=passive(cl).idle,
            sign=judged.sign,
            last_step=step if correction is not None else None,
            last_correction=correction,
        )


@contextlib.contextmanager
def _singular_solves(cl: ClosedLoopModel, target: np.ndarray) -> Iterator[None]:
    """An SVD or LU of numpy that failed (``LinAlgError``) is a singular solve: raised as
    SingularityError naming the motors, never as numpy's error."""
    try:
        yield
    except np.linalg.LinAlgError as exc:
        raise SingularityError(
            f"forward kinematics of {cl.name} at motors {_fmt(target)}: a linear solve of the "
            f"constraint Jacobian failed ({exc}): it is singular (or not finite) on the way",
            0.0,
        ) from None


# -- pieces ------------------------------------------------------------------------------
def _predict(cl: ClosedLoopModel, motors: np.ndarray) -> np.ndarray | None:
    """The family's closed-form prediction at ``motors``, or None."""
    predict = cl.family.predict
    return None if predict is None else predict(motors)


def _closed_form_mode(cl: ClosedLoopModel, requested: str | None) -> bool:
    """Whether the family's closed form, a configuration of its designed mode, may start a
    warm-started solve in the ``requested`` mode."""
    return requested in (ANY, cl.family.designed_mode)


def _agrees(cl: ClosedLoopModel, first_order: np.ndarray, prediction: np.ndarray | None) -> bool:
    """Whether the family's closed-form ``prediction`` lies within PREDICTION_AGREEMENT of a
    warm start's ``first_order`` prediction (the start's branch), so that it can start the
    solve in its place (the engine's rule too: fk_engine.hpp)."""
    return (
        prediction is not None
        and bool(np.isfinite(prediction).all())
        and _jump(cl, first_order, prediction) <= PREDICTION_AGREEMENT
    )


def _positive_int(value: object, name: str) -> int:
    """An iteration budget: an integer in [1, MAX_SOLVER_ITERATIONS]."""
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, np.integer))
        or not 1 <= value <= MAX_SOLVER_ITERATIONS
    ):
        raise ParameterError(
            f"{name} must be an integer in [1, {MAX_SOLVER_ITERATIONS}], got {brief(value, 30)}"
        )
    return int(value)


def _requested_mode(cl: ClosedLoopModel, mode: str | None) -> str | None:
    """None: the start's branch (no classifier); else a mode name or ANY."""
    if mode is None:
        return cl.family.designed_mode
    valid = (ANY, *cl.family.assembly_modes)
    if not isinstance(mode, str) or mode not in valid:
        raise ParameterError(f"mode {mode!r} is not one of {', '.join(valid)}")
    return mode


def _correct(cl: ClosedLoopModel, guess, target, tol: ClosureTolerance, max_iter: int):
    result = cl.solver.solve_reduced(
        guess, held(cl, target), passive(cl).passive_v, step_solver(cl), tol, max_iter
    )
    return replace(result, q=wrap(cl, result.q))


def _analyse(cl: ClosedLoopModel, q: np.ndarray, jacobian: np.ndarray | None = None):
    """(rcond, tangent, sign) at q (jacobian: the constraint Jacobian there, if known)."""
    J = cl.solver.constraint_jacobian(q) if jacobian is None else jacobian
    weighted = J * row_weights(cl)[:, None]
    analysis = analyse_passive(passive(cl), weighted, cl.model.nv)
    sign = passive_sign(cl, weighted) if cl.family.designed_mode is None else 0
    return _Judged(
        ClosureResult(q, 0.0, 0.0, 0, True, J), "", True, analysis.rcond, analysis.tangent, sign, ""
    )


def _judge(
    cl: ClosedLoopModel,
    result: ClosureResult,
    requested: str | None,
    start_sign: int,
    check_singularity: bool,
    guess: np.ndarray | None = None,
    distant: str = "",
    span: float = 0.0,
) -> _Judged:
    """Checks of one corrector result, in the order a user cares about (``guess``: the
    prediction it started from, for the jump guard; ``distant``: why its branch cannot be
    trusted (a motor step too long, _distant), or ""; ``span``: the motor step it solved
    over, for the bend guard of robots without an orientation, or 0 for none)."""
    q = result.q
    base = _analyse(cl, q, result.jacobian)
    # the correction from the prediction, for the branch guards of the start's branch
    moved = _jump(cl, guess, q) if requested is None and guess is not None else 0.0
    mode = cl.family.assembly_mode(q)
    within = within_limits(cl, q)
    problem, guard = "", 0
    if not result.converged:
        problem = "converge"
    elif requested not in (None, ANY) and mode != requested:
        problem = "mode"
    elif cl.respect_limits and not within:
        problem = "limits"
    elif requested is None and start_sign and base.sign and base.sign != start_sign:
        guard = _ORIENTATION
    elif moved > JUMP_LIMIT:
        guard = _JUMP
    elif not start_sign and span > 0.0 and moved > max(BEND_RATIO * span, BEND_FLOOR):
        guard = _BEND
    elif requested is None and distant:
        guard = _DISTANT
    elif check_singularity and base.rcond < cl.singular_rcond:
        problem = "singular"
    detail = ""
    if guard:
        problem, detail = "branch", _branch_detail(guard, moved, span)
    elif problem:
        detail = _problem_detail(
            cl, problem, q, result.residual, result.iterations, mode, base.rcond
        )
    return _Judged(result, mode, within, base.rcond, base.tangent, base.sign, problem, detail)


#: The branch guards of _judge, in its order (the engine's Judged::branch codes): the
#: passive block changed orientation, the solve moved more than JUMP_LIMIT from its
#: prediction, it bent more than BEND_RATIO over its motor step, the motor step from the
#: start is too long to trust (_distant).
_ORIENTATION, _JUMP, _BEND, _DISTANT = 1, 2, 3, 4


def _branch_detail(guard: int, moved: float, span: float) -> str:
    """Why a solve is not trusted on the start's branch, for its ``guard`` (the solve
    moved ``moved`` from its prediction over a motor step of ``span``)."""
    if guard == _ORIENTATION:
        return "crossed a singularity (the passive block changed orientation)"
    if guard == _JUMP:
        return f"the solve moved {moved:.3g} away from its prediction"
    if guard == _BEND:
        return (
            f"the solve moved {moved:.3g} away from its prediction over a motor step of "
            f"{span:.3g}, with no orientation of the passive block to keep"
        )
    return _distant_detail(span)


def _problem_detail(
    cl: ClosedLoopModel,
    problem: str,
    q: np.ndarray,
    residual: float,
    iterations: int,
    mode: str,
    rcond: float,
) -> str:
    """What an attempt that ended at ``q`` ran into, in words, for the checks ``converge``
    (its residual [m or rad] after ``iterations``), ``mode`` (the assembly mode it
    reached), ``limits`` (the joint furthest outside its limits) and ``singular`` (its
    reciprocal condition ``rcond``): the wording of every refusal, native or not."""
    if problem == "converge":
        return f"loop residual {residual:.3g} after {iterations} iterations"
    if problem == "mode":
        return f"reached the {mode} assembly mode"
    if problem == "limits":
        return limit_violation(cl, q)
    if problem == "singular":
        return f"reciprocal condition {rcond:.2e} < {cl.singular_rcond:g}"
    raise ValueError(f"no detail for the problem {problem!r}")


def _span(cl: ClosedLoopModel, step: np.ndarray) -> float:
    """Largest motor change of ``step`` [rad, or sizes for prismatic motors]."""
    return float(np.max(np.abs(step) / cl.motors.units)) if step.size else 0.0


def _distant(cl: ClosedLoopModel, step: np.ndarray) -> str:
    """Why a direct solve over the motor ``step`` from a start (its tangent's prediction)
    cannot be trusted to keep the start's branch, or "" when the step is short enough
    (at most CONTINUATION_STEP): the branch check of robots without a classifier."""
    span = _span(cl, step)
    return "" if span <= CONTINUATION_STEP else _distant_detail(span)


def _distant_detail(span: float) -> str:
    return (
        f"a motor step of {span:.3g} from the start, longer than the {CONTINUATION_STEP:g} "
        "over which a direct solve is trusted to keep its branch"
    )


def _jump(cl: ClosedLoopModel, guess: np.ndarray, q: np.ndarray) -> float:
    """Largest coordinate of the correction from ``guess`` to ``q`` [rad, sizes]."""
    step = wrap_velocity(cl, pin.difference(cl.model, guess, q))
    return float(np.max(np.abs(step) / cl.velocity_units))


def _start_acceptable(cl: ClosedLoopModel, q: np.ndarray, requested: str | None) -> bool:
    if requested not in (None, ANY) and cl.family.assembly_mode(q) != requested:
        return False
    return not cl.respect_limits or within_limits(cl, q)


def _continuation(
    cl: ClosedLoopModel,
    origin: np.ndarray,
    target: np.ndarray,
    tol: ClosureTolerance,
    max_iter: int,
    requested: str | None,
    sign: int,
    check_singularity: bool,
    label: str = "the start",
) -> tuple[_Judged, int]:
    """Follow the straight motor path from ``origin`` (called ``label`` in messages) to
    ``target``: predict each step along the closed-loop tangent, correct it, and halve a
    step that fails, changes mode, leaves the limits or comes near a singularity. Only a
    result at ``target`` itself is ever returned as acceptable."""
    held0 = motor_values(cl, origin)
    path = motor_difference(cl, target - held0)  # continuous motors: the shorter way round
    path_tol = ClosureTolerance.relative(PATH_TOLERANCE, tol.scale)
    current = _judge(cl, _correct(cl, origin, held0, path_tol, max_iter), requested, sign, True)
    spent = current.result.iterations
    if not current.ok:
        return replace(current, detail=_no_start(label, current.detail), at_target=False), spent
    span = _span(cl, path)
    h = 1.0 if span == 0.0 else min(1.0, CONTINUATION_STEP / span)
    s, halvings = 0.0, 0
    while True:
        s_next = min(1.0, s + h)
        last = s_next >= 1.0
        goal = target if last else held0 + path * s_next
        q = current.result.q
        step = motor_difference(cl, goal - motor_values(cl, q))
        guess = pin.integrate(cl.model, q, current.tangent @ step)
        result = _correct(cl, guess, goal, tol if last else path_tol, max_iter)
        spent += result.iterations
        # Intermediate steps must stay regular even when the caller does not check.
        judged = _judge(
            cl, result, requested, sign, check_singularity or not last, guess, span=_span(cl, step)
        )
        if not judged.ok:
            halvings += 1
            if halvings > MAX_HALVINGS:
                detail = _stalled(label, s, judged.detail)
                return replace(judged, detail=detail, at_target=last), spent
            h *= 0.5
            continue
        halvings = max(0, halvings - 1)
        if last:
            return judged, spent
        s, current = s_next, judged
        h = min(2.0 * h, 1.0 if span == 0.0 else CONTINUATION_STEP / span)


def _no_start(label: str, detail: str) -> str:
    """A continuation from ``label`` that failed at its origin, with that ``detail``."""
    return f"continuation from {label} could not start there: {detail}"


def _stalled(label: str, s: float, detail: str) -> str:
    """A continuation from ``label`` that stalled at the fraction ``s`` of its path."""
    return f"continuation from {label} stalled at {100.0 * s:.4g} % of the motor path: {detail}"


def _polish(cl, judged: _Judged, target, tol: ClosureTolerance, requested, start_sign):
    """Ill-conditioned answers: tighten the closure in proportion (the pose error is about
    residual / rcond); keep the tighter answer only if it passes every check."""
    if not 0.0 < judged.rcond < POLISH_RCOND:
        return judged, 0
    tighter = tol.tightened(judged.rcond / POLISH_RCOND, CLOSURE_FLOOR)
    if judged.result.closed_under(tighter):
        return judged, 0
    polished = _correct(cl, judged.result.q, target, tighter, 3)
    if polished.residual >= judged.result.residual or not polished.closed_under(tol):
        return judged, polished.iterations
    again = _judge(cl, replace(polished, converged=True), requested, start_sign, False)
    return (again if again.ok else judged), polished.iterations


def _split(cl: ClosedLoopModel, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return cl.solver.loop_residual(q), cl.solver.coupling_residual(q)


def _recheck(cl, judged: _Judged, target, tol: ClosureTolerance, requested) -> None:
    """The answer once more from scratch; a failure here is a bug, never a result."""
    q = judged.result.q
    e, c = _split(cl, q)
    problems = []
    if not cl.solver.is_closed(e, c, tol):
        problems.append(f"loops not closed (residual {cl.solver.worst(e, c):.3g})")
    off = np.abs(motor_difference(cl, motor_values(cl, q) - target))
    if off.size and float(off.max()) > 1e-10 * float(np.max(cl.motors.units)):
        problems.append(f"motors off the request by {float(off.max()):.3g}")
    mode = cl.family.assembly_mode(q)
    if requested not in (None, ANY) and mode != requested:
        problems.append(f"in the {mode} mode, not {requested}")
    if cl.respect_limits and not within_limits(cl, q):
        problems.append(limit_violation(cl, q))
    if problems:
        raise ConvergenceError(
            f"forward kinematics of {cl.name} at motors {_fmt(target)} produced an answer "
            f"that fails its re-check ({'; '.join(problems)}); this is a bug, please report it",
            float(cl.solver.worst(e, c)),
            judged.result.iterations,
        )


#: Which failure names the cause when several attempts failed. At the requested motors:
#: the closed configuration that passed the most checks (in _judge's order, a singular one
#: passed every other), since its failure is what stands between them and an answer.
_PASSED = {"mode": 0, "limits": 1, "branch": 2, "singular": 3}
#: Else, the way the motor paths failed, most specific first.
_ORDER = {"mode": 0, "branch": 1, "limits": 2, "singular": 3, "converge": 4}


@dataclass(frozen=True)
class _Asked:
    """What the caller asked of a failed solve, for the advice of its error."""

    mode: str | None  # the requested mode (None: the start's branch)
    check_singularity: bool
    max_iter: int
    start_mode: str  # the assembly mode of the start
    paths: int  # motor paths followed (continuations)
    tol: float  # the closure tolerance, relative to the mechanism's size


def _failure(cl, target, failures, iterations, names, raise_on_failure, asked: _Asked):
    """Raise the named error of the real cause, or return it unconverged.

    The cause is a property of the requested motors when an attempt closed the loops
    there (its mode, a joint limit, the conditioning); only when none did is it the way a
    motor path failed. The advice is only what applies to the call as it was made."""
    requested = asked.mode
    closed = [j for j in failures if j.at_target and j.problem != "converge"]
    if closed:
        worst = max(closed, key=lambda j: _PASSED[_cause(cl, j, asked)])
    else:
        worst = min(failures, key=lambda j: _ORDER[j.problem])
    cause = _cause(cl, worst, asked)
    reasons = "; ".join(dict.fromkeys(_attempt(j) for j in failures))
    where = f"forward kinematics of {cl.name} at motors {_fmt(target)}"
    if not raise_on_failure:
        q = worst.result.q
        return ForwardSolution(
            q=q,
            motors=target,
            frames=frame_placements(cl, q, names),
            residual=worst.result.residual,
            iterations=iterations,
            converged=False,
            mode=worst.mode,
            within_limits=worst.within,
            rcond=worst.rcond,
            tangent=worst.tangent,
            idle=passive(cl).idle,
            reason=reasons,
            sign=worst.sign,
        )
    q = worst.result.q
    unclosed = (
        f"{where}: no closed configuration was found there, and continuation along the motor path"
    )
    if cause == "mode":
        if not worst.at_target:
            what = f"{unclosed} left the {requested} mode (for the {worst.mode} one)"
        elif asked.paths:
            what = (
                f"{where}: the loops close in the {worst.mode} assembly mode, not the requested "
                f"{requested}, and no singularity-free motor path from the start reaches it"
            )
        else:
            what = (
                f"{where}: the loops close in the {worst.mode} assembly mode, not the requested "
                f"{requested}, and the start is in the {asked.start_mode} mode, so no motor path "
                f"within the {requested} mode was followed (a q0 in the {requested} mode gives one)"
            )
        raise AssemblyModeError(
            f"{what} ({reasons}); pass mode='any' to accept the {worst.mode} one",
            _mode_name(requested),
            worst.mode,
            q,
        )
    if cause == "branch":
        what = (
            f"{where}: the loops close there only at configurations not confirmed on the "
            "start's branch, and no singularity-free motor path from the start stays on it"
            if worst.at_target
            else f"{unclosed} left the start's branch"
        )
        raise AssemblyModeError(
            f"{what} ({reasons}); pass mode='any' to accept any closed configuration, or a q0 "
            "on the branch wanted",
            "branch",
            worst.mode,
            q,
        )
    if cause == "limits":
        outside = worst_limit(cl, q)
        if outside is None:  # _judge found a joint outside its limits at this q
            raise ConvergenceError(
                f"{where}: the limit check failed at a configuration with every joint within "
                f"its limits; this is a bug, please report it ({reasons})",
                worst.result.residual,
                iterations,
            )
        joint, value, lower, upper = outside
        found = (
            "the loops close there only with a joint outside its limits"
            if worst.at_target
            else "no closed configuration within the joint limits was found"
        )
        if worst.rcond < cl.singular_rcond:  # its joints are known to about tol / rcond
            found += (
                f", at a near-singular configuration (reciprocal condition {worst.rcond:.2e} < "
                f"{cl.singular_rcond:g})"
            )
        raise JointLimitError(
            f"{where}: {found} ({reasons}); load with respect_limits=False to lift the URDF limits",
            _mode_name(requested),
            worst.mode,
            joint,
            value,
            lower,
            upper,
            q,
        )
    if cause == "singular":
        legs = singular_loops(cl, worst.result.jacobian)
        if worst.at_target:
            what = f"{where} is singular: the motors no longer determine the passive joints"
            if worst.problem == "limits":  # and its joints are known only to about tol / rcond
                what += (
                    f" (reciprocal condition {worst.rcond:.2e} < {cl.singular_rcond:g}), and the "
                    f"configuration found there misses a joint limit: {limit_violation(cl, q)}"
                )
            returned = asked.check_singularity and worst.problem == "singular"
            advice = "; check_singularity=False returns it anyway" if returned else ""
        else:
            what, advice = f"{unclosed} ran into a singularity", ""
        raise SingularityError(
            f"{what} ({reasons}); {cl.family.describe_loops(legs)}{advice}",
            worst.rcond,
            legs,
            q,
        )
    raise ConvergenceError(
        f"{where}: {_unconverged(cl, failures, reasons, asked)}", worst.result.residual, iterations
    )


#: A solve that stalls within this factor of the tolerance has closed the loops as far as
#: the model's numbers allow there (its floor), not failed to find them.
_FLOOR_FACTOR = 1e3


def _unconverged(cl: ClosedLoopModel, failures: list[_Judged], reasons: str, asked: _Asked) -> str:
    """Why no attempt closed the loops, with the advice that applies: the loops closed to
    just above the tolerance where every solve stopped making progress (the model's
    numerical floor there: a looser ``tol``), else the motors' reach, and ``max_iter``
    only when an attempt used all its iterations."""
    unclosed = [j for j in failures if j.problem == "converge"]
    spent = any(j.result.iterations >= asked.max_iter for j in unclosed)
    # at the requested motors, relative: gaps [m] over the size, angles [rad]
    best = min(
        (max(j.result.gap / cl.scale, j.result.angle) for j in unclosed if j.at_target),
        default=np.inf,
    )
    if not spent and best <= _FLOOR_FACTOR * asked.tol:
        looser = 10.0 ** np.ceil(np.log10(best * 1.01))
        return (
            f"the loops close here to a residual of {best:.3g} of the size, above the tolerance "
            f"{asked.tol:g}, and every solve stopped making progress there ({reasons}): the "
            f"model's numbers close it no further; tol={looser:g} accepts it"
        )
    advice = f", or need more than max_iter={asked.max_iter} iterations per solve" if spent else ""
    return (
        f"no closed configuration was found ({reasons}); the motors may be outside the "
        f"workspace{advice}"
    )


def _cause(cl: ClosedLoopModel, judged: _Judged, asked: _Asked) -> str:
    """The check that stands between an attempt and an answer ([`_cause_of`][])."""
    return _cause_of(cl, judged.problem, judged.rcond, asked.check_singularity)


def _cause_of(cl: ClosedLoopModel, problem: str, rcond: float, check_singularity: bool) -> str:
    """An attempt's ``problem``, except that a configuration outside a limit counts as
    singular when it is singular too (reciprocal condition ``rcond``) and the singularity
    check is on (it would fail that check within the limits as well, and there its passive
    joints are determined only to about the tolerance / rcond: a mechanism singular at
    its home motors may be found there 1e-9 rad past a limit)."""
    if problem == "limits" and check_singularity and rcond < cl.singular_rcond:
        return "singular"
    return problem


def _attempt(judged: _Judged) -> str:
    """One failed attempt as text: its problem and detail."""
    return f"{judged.problem}: {judged.detail}"


def _mode_name(requested: str | None) -> str:
    """The requested mode as AssemblyModeError.requested names it."""
    return "branch" if requested is None else requested


def _check_regular(cl: ClosedLoopModel, target: np.ndarray, judged: _Judged) -> None:
    if judged.rcond >= cl.singular_rcond:
        return
    legs = singular_loops(cl, judged.result.jacobian)
    raise SingularityError(
        f"{cl.name} is singular at motors {_fmt(target)}: the motors no longer determine "
        f"the passive joints (reciprocal condition {judged.rcond:.2e} < {cl.singular_rcond:g}); "
        f"{cl.family.describe_loops(legs)}; check_singularity=False returns it anyway",
        judged.rcond,
        legs,
        judged.result.q,
    )


def singular_loops(cl: ClosedLoopModel, jacobian: np.ndarray) -> tuple[int, ...]:
    """Loops (1-based; a family's describe_loops names them) that carry the lost rank: the
    rows of the left singular vectors of the passive block whose singular values fall
    below the singularity threshold (at least the last one within its generic rank)."""
    weighted = jacobian * row_weights(cl)[:, None]
    Jp = weighted[:, passive(cl).passive_v]
    norms = np.linalg.norm(Jp, axis=0)
    Jp = Jp / np.where(norms > 0.0, norms, 1.0)
    if Jp.size == 0 or not cl.closures:
        return ()
    U, s, _ = np.linalg.svd(Jp, full_matrices=True)
    rank = max(passive(cl).rank, 1)
    lost = [k for k in range(min(rank, s.size)) if s[k] < cl.singular_rcond * s[0]]
    lost = lost or [rank - 1]
    weights = np.linalg.norm(U[:, lost], axis=1)
    per_loop, start = [], 0
    for c in cl.closures:
        per_loop.append(float(np.linalg.norm(weights[start : start + c.rows])))
        start += c.rows
    top = max(per_loop)
    return tuple(k + 1 for k, w in enumerate(per_loop) if w >= 0.3 * top)


def _curvature(previous: ForwardSolution | None, step: np.ndarray) -> np.ndarray | float:
    """Second-order predictor term: the previous step's correction scaled by
    (|step| / |previous step|)^2 when the two steps point the same way, else 0."""
    if previous is None or previous.last_correction is None or previous.last_step is None:
        return 0.0
    last = previous.last_step
    n_last, n_step = float(np.linalg.norm(last)), float(np.linalg.norm(step))
    if n_last == 0.0 or n_step == 0.0 or float(last @ step) < 0.9 * n_last * n_step:
        return 0.0
    ratio = n_step / n_last
    return previous.last_correction * (ratio * ratio) if ratio < 2.0 else 0.0


def _fmt(values: np.ndarray) -> str:
    return (
        "["
        + ", ".join(f"{v:.6g}" for v in values[:24])
        + (", ..." if values.size > 24 else "")
        + "]"
    )
