"""Inverse kinematics of a closed-loop mechanism: motor values that bring frames to targets.

Damped Gauss-Newton on the motors over the closed-loop map: each step solves the
frames' task error through J_task dq/dmotors (the FK tangent), then closes the loops at
the new motor values by [`forward_kinematics`][], warm
started, so that every iterate (and the answer) is a forward-kinematics solution in the
requested assembly mode, within the joint limits. A motor at a limit that the step
would push out of its range is held there and the step solved for the others (an active
set: a step clipped to the limits afterwards is no descent direction, and stalls). A
backtracking line search keeps the task error decreasing; when the iteration stalls far
from the target, continuation along the straight task path (positions interpolated,
rotations along the geodesic) from the start is tried.

One local solve can end in a least-squares minimum that is not the target (a full pose
of a three-motor mechanism has several), so the search is multi-start and
deterministic: the given start (``q0``, or home), the family's closed-form starts
(the family's ``ik_seeds``, [`Family`][model.family.Family]) and then seeded spread motor
settings, each ranked by its task error (ties at the target: the nearest to the start
in motor space first). Without ``q0``, home is ranked with the closed-form starts; with
it, ``q0`` goes first. The work is capped (at most [`MAX_STARTS`][] starts of at most
``max_iter`` Newton steps each, continuation included), and a target position farther
from the world origin than any closed configuration can put its frame
([`frame_reach`][]) is refused at once. Every answer is
solved once more by forward kinematics (loops, limits, mode, regularity) and checked
against the target; a target that cannot be met raises
[`UnreachableError`][] saying how far the closest reached pose is and why the search
ended there, as it observed it: the start's ``max_iter`` steps ran out while the error
was still decreasing (a larger ``max_iter`` is advised), or the search stalled there (no
step decreased the error, or the squared error did not halve in STALL_STEPS steps),
naming the motors the limits hold at that pose, if any, and where the budget cut other
starts (still descending) or the continuation short (only then is a larger ``max_iter``
advised for a stall).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..._validate import brief, finite_array, finite_vector, integer, listed
from ...errors import ParameterError, RsrkitError, SingularityError, UnreachableError
from ..frames import frame_id
from ..model.configuration import (
    check_configuration,
    check_frames,
    check_solution,
    frame_placements,
    joint_of_velocity,
)
from ..model.limits import within_limits, wrap
from ..model.motors import motor_values
from . import native
from .closure import ClosureTolerance
from .forward import ANY, ForwardSolution, forward_kinematics
from .options import FKOptions
from .reach import frame_reach
from .structure import held, idle_basis, passive, step_solver

if TYPE_CHECKING:
    from ..model.closed_loop import ClosedLoopModel

__all__ = [
    "MAX_ITER_LIMIT",
    "MAX_STARTS",
    "ROTATION_TOLERANCE",
    "FrameTarget",
    "InverseSolution",
    "inverse_kinematics",
]

#: Damping (squared, relative to the largest squared singular value) and largest motor
#: change per step [rad, or sizes for prismatic motors].
DAMPING = 1e-12
STEP_LIMIT = 0.2
#: A motor this close to a bound it respects [rad, or sizes] is at it: a step that would
#: push it out holds it there.
BOUND_SLACK = 1e-12
#: Continuation: largest task change per step [sizes for positions, rad for rotations].
PATH_STEP = 0.2
MAX_HALVINGS = 8
#: Multi-start: starts tried at most (the given one included), spread motor settings
#: ranked (seeded: the same ones on every call), and the task error (relative) below
#: which candidates count as at the target, the nearest to the start first.
MAX_STARTS = 8
SPREAD_SAMPLES = 16
SPREAD_SEED = 20261223
AT_TARGET = 1e-6
#: Largest ``max_iter`` (Newton steps per start): the work of one call is bounded.
MAX_ITER_LIMIT = 1000
#: A start whose squared task error has not halved in STALL_STEPS Newton steps has
#: stalled (in a least-squares minimum, or crawling along the workspace's boundary): the
#: next start is tried instead.
STALL_STEPS = 15
#: Corrector iterations of a line-search trial's FK (more: it needed continuation), and
#: of the careful search's test of a trial.
TRIAL_ITERATIONS = 30
TEST_ITERATIONS = 10
#: Slack of the reach test, relative to the mechanism's size.
REACH_SLACK = 1e-9
#: Largest entry of |R^T R - I| of a target rotation [-].
ROTATION_TOLERANCE = 1e-9


@dataclass(frozen=True)
class FrameTarget:
    """Where one frame should be: a position [m, world], a rotation (3 x 3, world), or both.

    Any array-likes are taken and stored as float arrays; anything else is a
    ParameterError naming the field.

    Attributes:
        frame: frame name.
        position: (3,) target of the frame's origin [m], or None.
        rotation: (3, 3) target orientation, or None: a rotation matrix (orthonormal within
            [`ROTATION_TOLERANCE`][], det +1).
    """

    frame: str
    position: np.ndarray | None = None
    rotation: np.ndarray | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.frame, str):
            raise ParameterError(f"FrameTarget frame must be a frame name, got {brief(self.frame)}")
        if self.position is not None:
            position = finite_vector(self.position, f"target position of {self.frame}", 3, "m")
            object.__setattr__(self, "position", position)
        if self.rotation is not None:
            rotation = _rotation(self.rotation, f"target rotation of {self.frame}")
            object.__setattr__(self, "rotation", rotation)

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


def _rotation(value: object, name: str) -> np.ndarray:
    """``value`` as a (3, 3) rotation matrix: finite, orthonormal within
    ROTATION_TOLERANCE, det +1; ParameterError otherwise."""
    R = finite_array(value, name, (3, 3))
    error = float(np.abs(R.T @ R - np.eye(3)).max())
    det = float(np.linalg.det(R))
    if error > ROTATION_TOLERANCE or det <= 0.0:
        raise ParameterError(
            f"{name} must be a rotation matrix (|R^T R - I| <= {ROTATION_TOLERANCE:g}, det +1), "
            f"got {brief(R)} (|R^T R - I| = {error:.3g}, det {det:.6g})"
        )
    return R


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


def _targets(cl: ClosedLoopModel, targets: object) -> tuple[FrameTarget, ...]:
    if not isinstance(targets, Mapping) or not targets:
        raise ParameterError(
            "targets must map frame names to pin.SE3 (full pose) or (x, y, z) positions, got "
            f"{brief(targets)}"
        )
    out = []
    for frame, value in targets.items():
        check_frames(cl, [frame])
        target = FrameTarget.of(frame, value)
        if target.frame != frame:
            raise ParameterError(f"the target given for {frame} is a FrameTarget of {target.frame}")
        if target.rows == 0:
            raise ParameterError(f"target of {frame} gives neither a position nor a rotation")
        out.append(target)
    return tuple(out)


def _check_reach(cl: ClosedLoopModel, goal: Sequence[FrameTarget]) -> None:
    """UnreachableError, at once, for a target position farther from the world origin
    than any closed configuration puts its frame."""
    frames = [t.frame for t in goal if t.position is not None]
    if not frames:
        return
    bound = frame_reach(cl, frames)
    for t in goal:
        if t.position is None:
            continue
        biggest = float(np.max(np.abs(t.position)))  # |p| without overflow for 1e308
        distance = biggest * float(np.linalg.norm(t.position / biggest)) if biggest else 0.0
        if distance > bound[t.frame] + REACH_SLACK * cl.scale:
            raise UnreachableError(
                f"{cl.name} cannot bring {t.frame} to {brief(t.position.tolist())}: that is "
                f"{distance:.6g} m from the world origin, and no closed configuration puts "
                f"{t.frame} farther than {bound[t.frame]:.6g} m from it (the link lengths on "
                "its shortest path from the base)",
                distance - bound[t.frame],
            )


def _errors(cl: ClosedLoopModel, goal: Sequence[FrameTarget], *, jacobian: bool):
    """(error, Jacobian d error/dv or None, position error [m], rotation error [rad]) at
    the configuration ``cl.data`` holds (placements, and joint Jacobians when asked),
    with position rows divided by the mechanism's size."""
    model, data = cl.model, cl.data
    rows, jac = [], []
    worst_p = worst_r = 0.0
    for t in goal:
        fid = frame_id(model, t.frame)
        pose = data.oMf[fid]
        J = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED) if jacobian else None
        if t.position is not None:
            e = pose.translation - t.position
            worst_p = max(worst_p, float(np.linalg.norm(e)))
            rows.append(e / cl.scale)
            if J is not None:
                jac.append(J[0:3] / cl.scale)
        if t.rotation is not None:
            R_err = pose.rotation @ t.rotation.T
            e = pin.log3(R_err)
            worst_r = max(worst_r, float(np.linalg.norm(e)))
            rows.append(e)
            if J is not None:
                jac.append(pin.Jlog3(R_err) @ R_err.T @ J[3:6])
    return np.concatenate(rows), (np.vstack(jac) if jacobian else None), worst_p, worst_r


def _task(cl: ClosedLoopModel, q: np.ndarray, goal: Sequence[FrameTarget]):
    """(error, Jacobian d error/dv, position error [m], rotation error [rad]) at q."""
    pin.computeJointJacobians(cl.model, cl.data, q)
    pin.updateFramePlacements(cl.model, cl.data)
    return _errors(cl, goal, jacobian=True)


def _task_error(cl: ClosedLoopModel, q: np.ndarray, goal: Sequence[FrameTarget]):
    """(position error [m], rotation error [rad]) at q."""
    pin.framesForwardKinematics(cl.model, cl.data, q)
    _, _, p_err, r_err = _errors(cl, goal, jacobian=False)
    return p_err, r_err


def inverse_kinematics(
    cl: ClosedLoopModel,
    targets: Mapping[str, object],
    *,
    q0: np.ndarray | ForwardSolution | None = None,
    mode: str | None = None,
    tol: float = 1e-10,
    max_iter: int = 100,
) -> InverseSolution:
    """Motor values that bring each frame to its target.

    Args:
        cl: the mechanism.
        targets: ``{frame: pin.SE3}`` (full pose), ``{frame: (x, y, z)}`` (position [m,
            world]) or ``{frame: FrameTarget}``; several frames at once for legged robots.
        q0: start (a closed configuration or ForwardSolution), tried first; default home,
            ranked with the family's closed-form starts.
        mode: assembly mode of the answer (default the mechanism's designed mode). The
            search starts at home's motors (or ``q0``'s) closed in that mode: a mode home
            is not in needs a ``q0`` in it (AssemblyModeError otherwise).
        tol: task tolerance, relative to the mechanism's size for positions, in rad for
            rotations.
        max_iter: Newton steps per start (continuation included), 1 to
            [`MAX_ITER_LIMIT`][]; at most [`MAX_STARTS`][] starts are tried.

    Raises:
        UnreachableError: the target position is beyond the frame's reach (at once), or
            the closest pose found from every start is further than ``tol``; the message
            and ``shortfall`` say by how much, and the message why the search ended there
            (its ``max_iter`` steps spent while still descending, or a stall, with the
            motors the limits hold there named).
        SingularityError: the target is met only at a singular configuration.
    """
    goal = _targets(cl, targets)
    if not (isinstance(tol, (int, float)) and 0 < tol < 1):
        raise ParameterError(f"tol must be a number in (0, 1), got {brief(tol)}")
    max_iter = integer(max_iter, "max_iter", low=1, high=MAX_ITER_LIMIT)
    _check_reach(cl, goal)
    start = forward_kinematics(
        cl,
        motor_values(cl, cl.q0) if q0 is None else _motors_of(cl, q0),
        FKOptions(q0=q0, mode=mode, check_singularity=False),
    )
    search = _Search(cl, goal, tol, max_iter, mode)
    for candidate in _starts(search, start, given=q0 is not None):
        answer = search.run(candidate)
        if answer is not None:
            return answer
        if search.starts >= MAX_STARTS:
            break
    raise search.refusal()


def _ik_seeds(cl: ClosedLoopModel, goal: Sequence[FrameTarget]) -> list[np.ndarray]:
    """The family's IK seeds for ``goal`` (none without a family)."""
    seeds = cl.family.ik_seeds
    return [] if seeds is None else seeds(goal)


def _motors_of(cl: ClosedLoopModel, q0: object) -> np.ndarray:
    if isinstance(q0, ForwardSolution):
        check_solution(cl, q0)
        return q0.motors
    return motor_values(cl, check_configuration(cl, q0, "q0"))


#: Why a start's Newton search ended short of the target (``_Attempt.stop``): its budget
#: of steps was spent; no step along the solved direction decreased the error; the
#: squared error did not halve in STALL_STEPS steps; the solved step was not finite.
BUDGET, NO_DESCENT, SLOW, NOT_FINITE = "budget", "no descent", "slow", "not finite"
#: Why the continuation of the first start ended without the target for want of steps
#: (``_Budget.path``): they ran out on the way, or too few were left to try it.
PATH_CUT, PATH_TOO_LONG = "cut", "too long"


@dataclass(frozen=True)
class _Attempt:
    """Where one start's Newton search ended: the pose, its task error, whether it is at
    the target, and otherwise why it stopped (BUDGET, NO_DESCENT, SLOW or NOT_FINITE) and
    its last steps' progress (the factor by which the squared error fell over the last
    ``progress[1]`` accepted steps, at most STALL_STEPS)."""

    fk: ForwardSolution
    position_error: float
    rotation_error: float
    reached: bool
    stop: str = ""
    progress: tuple[float, int] = (1.0, 0)
    #: why a pose at the target failed its re-check (``_Search._checked``)
    rejected: str = ""

    @property
    def descending(self) -> bool:
        """Whether the search was still descending when it stopped: its last steps cut
        the squared error at least at the rate the stall test asks for (by half in
        STALL_STEPS steps)."""
        factor, steps = self.progress
        return steps > 0 and factor <= 0.5 ** (steps / STALL_STEPS)


class _Budget:
    """Newton steps left to one start (its continuation included), and whether line-search
    trials are tested by one corrector solve before their forward kinematics (once a
    trial needed more than a corrector's work, or failed: the search is near a boundary
    of the workspace, where an FK's continuation makes every trial costly), and whether
    the budget cut the continuation short (PATH_CUT) or left too few steps to try it
    (PATH_TOO_LONG), and how far along the path it had come (a fraction of it)."""

    __slots__ = ("along", "careful", "left", "path")

    def __init__(self):
        self.left = 0
        self.careful = False
        self.path = ""
        self.along = 0.0


class _Search:
    """The multi-start: runs starts, keeps the closest pose, re-checks answers."""

    def __init__(self, cl: ClosedLoopModel, goal, tol: float, max_iter: int, mode):
        self.cl, self.goal, self.tol, self.max_iter, self.mode = cl, goal, tol, max_iter, mode
        self.starts = 0
        self.steps = 0
        self.tried: list[np.ndarray] = []
        self.best: _Attempt | None = None
        #: starts other than the closest pose's whose budget ran out while they were
        #: still descending (a larger max_iter may take them closer)
        self.cut = 0
        #: why the last pose found at the target failed its re-check (``_checked``)
        self.rejected = ""
        #: whether the budget cut the continuation (of the first start) short, and how
        #: far along its path
        self.path = ""
        self.along = 0.0
        self.singular: SingularityError | None = None
        self.budget = _Budget()

    def misfit(self, p_err: float, r_err: float) -> float:
        """Task error relative to the mechanism's size (positions) and in rad."""
        return max(p_err / self.cl.scale, r_err)

    def seen(self, motors: np.ndarray) -> bool:
        """Whether a start with (nearly) these motors was run already."""
        units = self.cl.motors.units
        return any(float(np.max(np.abs(motors - m) / units)) < 1e-9 for m in self.tried)

    def run(self, start: ForwardSolution) -> InverseSolution | None:
        """Newton (then continuation) from ``start``; the checked answer, or None."""
        cl, goal, tol, mode = self.cl, self.goal, self.tol, self.mode
        self.starts += 1
        self.tried.append(start.motors)
        budget = self.budget
        budget.left, budget.path = self.max_iter, ""
        attempt = _newton(cl, start, goal, tol, budget, mode)
        if not attempt.reached and budget.left and self.starts == 1:
            attempt = _continuation(cl, start, goal, tol, budget, mode, attempt)
            self.path, self.along = budget.path, budget.along
        self.steps += self.max_iter - budget.left
        if attempt.reached:
            answer = self._checked(attempt)
            if answer is not None:
                return answer
            attempt = replace(attempt, rejected=self.rejected)
        if self.best is None or self.misfit(
            attempt.position_error, attempt.rotation_error
        ) < self.misfit(self.best.position_error, self.best.rotation_error):
            self.best, attempt = attempt, self.best
        if attempt is not None and attempt.stop == BUDGET and attempt.descending:
            self.cut += 1
        return None

    def _checked(self, attempt: _Attempt) -> InverseSolution | None:
        """The answer solved once more by forward kinematics (loops, limits, mode, and
        regularity) and measured against the target; None when a check fails."""
        cl = self.cl
        try:
            fk = forward_kinematics(cl, attempt.fk.motors, FKOptions(q0=attempt.fk, mode=self.mode))
        except SingularityError as exc:
            self.singular = self.singular or exc
            return None
        except RsrkitError as exc:
            self.rejected = str(exc)
            return None
        p_err, r_err = _task_error(cl, fk.q, self.goal)
        if p_err > self.tol * cl.scale or r_err > self.tol:
            self.rejected = f"solved again, it is {p_err:.3g} m and {r_err:.3g} rad from the target"
            return None
        return InverseSolution(fk.motors, fk, self.goal, p_err, r_err, self.steps)

    def refusal(self) -> RsrkitError:
        """The error to raise when no start gave an answer."""
        if self.singular is not None:
            return SingularityError(
                f"{self.cl.name} meets the target only at a singular configuration: "
                f"{self.singular}",
                self.singular.measure,
                self.singular.legs,
            )
        best = self.best
        if best is None:  # _starts yields the first start unconditionally: it always runs
            return RsrkitError(
                f"inverse kinematics of {self.cl.name} ran no start; this is a bug, please "
                "report it"
            )
        closest = (
            f"{self.cl.name} cannot bring {', '.join(t.frame for t in self.goal)} to the "
            f"target: the closest pose found from {self.starts} starts is "
            f"{best.position_error:.3g} m and {best.rotation_error:.3g} rad away after "
            f"{self.steps} steps"
        )
        return UnreachableError(
            f"{closest} {self._cause(best)}",
            self.misfit(best.position_error, best.rotation_error),
        )

    def _cause(self, best: _Attempt) -> str:
        """Why the search ended at the closest pose, as it observed it there: the pose met
        the target but failed its re-check; its start's budget ran out while the error was
        still decreasing; or the search stalled there, with motors held at their limits
        (those a step from there holds) or none. A stall says too where the budget cut
        other starts (still descending) or the continuation short."""
        if best.reached:
            return (
                "(the search met the target there, but that pose failed its re-check by "
                f"forward kinematics: {best.rejected})"
            )
        larger = self.max_iter < MAX_ITER_LIMIT
        factor, steps = best.progress
        fell = (
            f"the squared error fell to {factor:.3g} times its value over the last {steps} "
            f"step{'' if steps == 1 else 's'}"
        )
        if best.stop == BUDGET and best.descending:
            advice = (
                f"a larger max_iter (at most {MAX_ITER_LIMIT}) may take it closer or to the target"
                if larger
                else "max_iter is at its largest; a q0 nearer the target may reach it"
            )
            return (
                f"(its start used all of its max_iter={self.max_iter} Newton steps while the "
                f"error was still decreasing: {fell}; {advice})"
            )
        how = {
            BUDGET: f"its start's max_iter={self.max_iter} steps ran out while it crawled: {fell}",
            NO_DESCENT: "no step from there decreases the error",
            SLOW: f"{fell}, not to half of it",
            NOT_FINITE: "the step solved there is not finite",
        }[best.stop]
        held = _held_motors(self.cl, self.goal, best.fk)
        if held:  # what stops the search there: the limits of these motors
            one = len(held) == 1
            cause = (
                f"need {listed(held)} beyond the limit{'' if one else 's'} the closest pose "
                f"holds {'it' if one else 'them'} at"
            )
        else:
            cause = "need more freedoms than the motors give"
            frames, idle = _idle_turners(self.cl, self.goal, best.fk)
            if idle:  # the targeted rotation turns with a freedom the motors do not fix
                one = len(idle) == 1
                cause += (
                    f": the rotation of {listed(frames)} turns with {listed(idle)}, "
                    f"{'a freedom' if one else 'freedoms'} the motors do not fix (forward "
                    f"kinematics keeps {'it' if one else 'them'} near the warm start's "
                    "value, as closely as each solve does), so a position target of "
                    f"{'that frame' if len(frames) == 1 else 'those frames'} avoids "
                    f"{'it' if one else 'them'}"
                )
        cut = []
        if self.cut:
            one = self.cut == 1
            cut.append(
                f"{self.cut} other start{' was' if one else 's were'} still descending when "
                f"{'its' if one else 'their'} max_iter={self.max_iter} steps ran out"
            )
        if self.path:
            cut.append(
                "the continuation from the first start along the straight path to the "
                + (
                    f"target ran out of its max_iter={self.max_iter} steps "
                    f"{self.along:.2g} of the way along, still advancing"
                    if self.path == PATH_CUT
                    else f"target needs more steps than its max_iter={self.max_iter} left it, "
                    "and was not tried"
                )
            )
        others = ""
        if cut:
            others = "; " + ", and ".join(cut)
            if larger:
                # a start cut short may end closer; a continuation counts only at the target
                gain = "get closer or reach the target" if self.cut else "reach the target"
                others += f" (a larger max_iter, at most {MAX_ITER_LIMIT}, may {gain})"
        return (
            f"(the search stalled there: {how}; the target may be outside the workspace, "
            f"or {cause}{others})"
        )


def _starts(search: _Search, start: ForwardSolution, *, given: bool):
    """The starts of the multi-start, in order (see the module's docstring)."""
    cl = search.cl
    lo, hi = (cl.motors.bound_lower, cl.motors.bound_upper)
    seeds = [np.clip(np.asarray(m, dtype=float), lo, hi) for m in _ik_seeds(cl, search.goal)]
    family = _ranked(search, start, [_closed(search, m, start) for m in seeds])
    if given:
        yield start
        yield from (c for c in family if not search.seen(c.motors))
    else:
        yield from (
            c for c in _ranked(search, start, [start, *family]) if not search.seen(c.motors)
        )
    spread = [_closed(search, m, start) for m in _spread(cl, start)]
    yield from (c for c in _ranked(search, start, spread) if not search.seen(c.motors))


def _closed(search: _Search, motors: np.ndarray, start: ForwardSolution) -> ForwardSolution | None:
    """FK of a candidate start (None when it does not close): cold when the family's
    classifier and closed-form prediction give the requested mode, else continued from
    the given start (which keeps a robot without a classifier on the start's branch). A
    candidate is only a start: the native engine's refusal is taken as it is."""
    cl = search.cl
    cold = cl.family.designed_mode is not None and search.mode in (None, cl.family.designed_mode)
    q0 = None if cold else start
    if native.engine_of(cl) is not None:
        trial = FKOptions(
            q0=q0, mode=search.mode, max_iter=TRIAL_ITERATIONS, check_singularity=False
        )
        return native.solve(cl, motors, trial, refusals=False)
    try:
        return forward_kinematics(
            cl, motors, FKOptions(q0=q0, mode=search.mode, check_singularity=False)
        )
    except RsrkitError:
        return None


def _ranked(search: _Search, start: ForwardSolution, candidates) -> list[ForwardSolution]:
    """Closed candidates by task error; those at the target by motor distance to start."""
    units = search.cl.motors.units
    keyed: list[tuple[tuple[float, float], int, ForwardSolution]] = []
    for fk in candidates:
        if fk is None:
            continue
        misfit = search.misfit(*_task_error(search.cl, fk.q, search.goal))
        distance = float(np.max(np.abs(fk.motors - start.motors) / units))
        keyed.append(((misfit if misfit > AT_TARGET else 0.0, distance), len(keyed), fk))
    return [fk for _, _, fk in sorted(keyed)]


def _spread(cl: ClosedLoopModel, start: ForwardSolution) -> np.ndarray:
    """(SPREAD_SAMPLES, motors) seeded motor settings: points drawn uniformly within the
    motor limits (within half a turn, or one size, of the start where a motor has none),
    taken 1/8, 1/4, 1/2 and all of the way from the start (robots that assemble only
    near home get near starts too)."""
    lo, hi = (cl.motors.bound_lower, cl.motors.bound_upper)
    rng = np.random.default_rng(SPREAD_SEED)
    u = rng.uniform(0.0, 1.0, (SPREAD_SAMPLES, lo.size))
    bounded = np.isfinite(lo) & np.isfinite(hi)
    half = np.where(cl.motors.units == 1.0, np.pi, cl.motors.units)
    low = np.where(bounded, lo, start.motors - half)
    high = np.where(bounded, hi, start.motors + half)
    fraction = np.array([0.125, 0.25, 0.5, 1.0])[np.arange(SPREAD_SAMPLES) % 4, None]
    return np.clip(start.motors + fraction * (low + u * (high - low) - start.motors), lo, hi)


def _merit(e: np.ndarray) -> float:
    return float(e @ e)


def _newton(cl, start: ForwardSolution, goal, tol: float, budget: _Budget, mode) -> _Attempt:
    lo, hi = (cl.motors.bound_lower, cl.motors.bound_upper)
    fk = start
    e, A, p_err, r_err = _task(cl, fk.q, goal)
    merit = _merit(e)
    history = [merit]

    def stopped(why: str) -> _Attempt:
        return _Attempt(fk, p_err, r_err, False, why, _progress(history))

    while True:
        if p_err <= tol * cl.scale and r_err <= tol:
            return _Attempt(fk, p_err, r_err, True)
        if budget.left <= 0:
            return stopped(BUDGET)
        budget.left -= 1
        G = A @ fk.tangent  # d task / d motors
        step, _ = _step(G, e, fk.motors, cl)
        biggest = float(np.max(np.abs(step) / cl.motors.units)) if step.size else 0.0
        if not np.isfinite(biggest):
            return stopped(NOT_FINITE)
        if biggest > STEP_LIMIT:
            step *= STEP_LIMIT / biggest
        alpha, accepted = 1.0, None
        while alpha >= 1.0 / 64.0:
            trial = _trial(cl, np.clip(fk.motors + alpha * step, lo, hi), fk, mode, budget)
            if trial is not None:
                e_t, A_t, p_t, r_t = _task(cl, trial.q, goal)
                if _merit(e_t) < merit:
                    accepted = (trial, e_t, A_t, p_t, r_t)
                    break
            alpha *= 0.5
        if accepted is None:
            # No decrease: a least-squares minimum (unreachable target) or a stall.
            return stopped(NO_DESCENT)
        fk, e, A, p_err, r_err = accepted
        merit = _merit(e)
        history.append(merit)
        if len(history) > STALL_STEPS and merit > 0.5 * history[-1 - STALL_STEPS]:
            return stopped(SLOW)


def _progress(history: list[float]) -> tuple[float, int]:
    """(the factor by which the squared task error fell over the last accepted steps, how
    many: at most STALL_STEPS) from the squared errors after each step, start first."""
    steps = min(STALL_STEPS, len(history) - 1)
    if steps == 0 or history[-1 - steps] == 0.0:
        return 1.0, 0
    return history[-1] / history[-1 - steps], steps


def _step(G: np.ndarray, e: np.ndarray, motors: np.ndarray, cl) -> tuple[np.ndarray, np.ndarray]:
    """(the damped least-squares motor step for the task error ``e``, Jacobian ``G``, from
    ``motors``; the motors the limits hold in it).

    Where that step would push a motor at a bound it respects out of its range, the step
    is the bounded least-squares one instead (scipy's BVLS, of the same damped problem
    with the motors kept within their bounds): clipping the step afterwards gives no
    descent direction, as the other motors do not make up for the one the clip stops, and
    the line search then finds no decrease, or one that crawls along the bound (Talos'
    arms start at home with two joints and the gripper at a limit). The bounded step is
    the least-squares step of the motors it leaves free, and holds exactly the motors
    whose limits stop the descent (their gradient points out of the range): a start that
    cannot descend any more is at a stationary point of the least squares within the
    limits, and the refusal names the motors held there."""
    s0 = float(np.linalg.norm(G, 2)) if G.size else 0.0
    damping = DAMPING * max(s0 * s0, 1e-30)
    step = -np.linalg.solve(G.T @ G + damping * np.eye(G.shape[1]), G.T @ e)
    slack = BOUND_SLACK * cl.motors.units
    low = np.minimum(cl.motors.bound_lower - motors, 0.0)
    high = np.maximum(cl.motors.bound_upper - motors, 0.0)
    at_lower, at_upper = low >= -slack, high <= slack
    held = np.zeros(step.size, dtype=bool)
    size = float(np.linalg.norm(e))
    if size == 0.0 or not ((at_lower & (step < 0.0)) | (at_upper & (step > 0.0))).any():
        return step, held
    from scipy.optimize import lsq_linear

    # in units of the error and of G's norm: BVLS' optimality test is absolute
    s = max(s0, 1e-300)
    bounded = lsq_linear(
        np.vstack([G / s, np.sqrt(damping) / s * np.eye(step.size)]),
        np.concatenate([-e / (s * size), np.zeros(step.size)]),
        bounds=(low / size, high / size),
        method="bvls",
    )
    held = (bounded.active_mask != 0) & (at_lower | at_upper)
    return np.clip(bounded.x * size, low, high), held


def _held_motors(cl, goal, fk: ForwardSolution) -> list[str]:
    """The motors that a step from ``fk`` towards ``goal`` holds at a limit, named."""
    e, A, _, _ = _task(cl, fk.q, goal)
    _, held = _step(A @ fk.tangent, e, fk.motors, cl)
    return [name for name, h in zip(cl.motors.names, held, strict=True) if h]


#: An idle motion turns a frame when the frame turns by more than this [rad] per unit of
#: the motion (an orthonormal direction of joint velocities, rad or m).
_IDLE_TURN = 1e-6


def _idle_turners(cl, goal, fk: ForwardSolution) -> tuple[list[str], list[str]]:
    """(frames, joints): the frames whose rotation ``goal`` targets that the idle motions
    at ``fk`` turn (the passive block's null space beyond its generic rank: motions the
    motors do not fix, which forward kinematics keeps near their warm-start value), and the
    passive joints of those motions, named."""
    frames = [t.frame for t in goal if t.rotation is not None]
    if not passive(cl).idle or not frames:
        return [], []
    model, data = cl.model, cl.data
    motions = idle_basis(cl, cl.solver.constraint_jacobian(fk.q))  # (nv, idle)
    pin.computeJointJacobians(model, data, fk.q)
    pin.updateFramePlacements(model, data)
    turned: list[str] = []
    names: list[str] = []
    for frame in frames:
        J = pin.getFrameJacobian(model, data, frame_id(model, frame), pin.LOCAL_WORLD_ALIGNED)
        turns = J[3:6] @ motions
        for k in np.flatnonzero(np.linalg.norm(turns, axis=0) > _IDLE_TURN):
            if frame not in turned:
                turned.append(frame)
            weights = np.abs(motions[:, k])
            for i in np.flatnonzero(weights > 0.1 * weights.max()):
                name = joint_of_velocity(model, int(i))
                if name not in names:
                    names.append(name)
    return turned, names


def _trial(
    cl, motors: np.ndarray, fk: ForwardSolution, mode, budget: _Budget
) -> ForwardSolution | None:
    """FK of a line-search trial warm-started from ``fk``, or None when it fails. A failure
    only shortens the step, so the native engine's refusal is taken as it is (the Python
    path would run the whole continuation again), and a careful search first tests that
    one corrector solve closes the loops (``_closes_nearby``); every answer is
    re-solved in full."""
    if budget.careful and not _closes_nearby(cl, motors, fk, mode):
        return None
    options = FKOptions(q0=fk, mode=mode, max_iter=TRIAL_ITERATIONS, check_singularity=False)
    if native.engine_of(cl) is not None:
        trial = native.solve(cl, motors, options, refusals=False)
    else:
        try:
            trial = forward_kinematics(cl, motors, options)
        except RsrkitError:
            trial = None
    if trial is None or trial.iterations > TRIAL_ITERATIONS:
        budget.careful = True
    return trial


def _closes_nearby(cl, motors: np.ndarray, fk: ForwardSolution, mode) -> bool:
    """Whether one corrector solve from the prediction along ``fk``'s tangent closes the
    loops at ``motors`` in the requested mode and within the limits (what an FK does
    before it falls back on continuation)."""
    guess = pin.integrate(cl.model, fk.q, fk.tangent @ (motors - fk.motors))
    closed = cl.solver.solve_reduced(
        guess,
        held(cl, motors),
        passive(cl).passive_v,
        step_solver(cl),
        ClosureTolerance.relative(cl.tolerance, cl.scale),
        TEST_ITERATIONS,
    )
    if not closed.converged:
        return False
    q = wrap(cl, closed.q)
    requested = cl.family.designed_mode if mode is None else mode
    if requested not in (None, ANY) and cl.family.assembly_mode(q) != requested:
        return False
    return not cl.respect_limits or within_limits(cl, q)


def _continuation(cl, start, goal, tol, budget: _Budget, mode, failed: _Attempt) -> _Attempt:
    """Newton along the straight task path from the start's frame poses to the targets,
    halving a step that fails; at most the budget's steps (a path longer than that, in
    steps of PATH_STEP, is not tried)."""
    here = frame_placements(cl, start.q, [t.frame for t in goal])
    origins = [here[t.frame] for t in goal]
    span = 0.0
    for t, pose in zip(goal, origins, strict=True):
        if t.position is not None:
            span = max(span, float(np.linalg.norm(t.position - pose.translation)) / cl.scale)
        if t.rotation is not None:
            span = max(span, float(np.linalg.norm(pin.log3(pose.rotation.T @ t.rotation))))
    if span <= PATH_STEP:
        return failed
    if span / PATH_STEP > budget.left:
        budget.path = PATH_TOO_LONG
        return failed
    h = PATH_STEP / span
    s, fk, halvings, advancing = 0.0, start, 0, True
    while budget.left > 0:
        s_next = min(1.0, s + h)
        last = s_next >= 1.0
        step_goal = tuple(
            _interpolate(t, pose, s_next) for t, pose in zip(goal, origins, strict=True)
        )
        budget.left -= 1  # every path step counts, even one met at once
        attempt = _newton(cl, fk, step_goal, tol if last else 1e-6, budget, mode)
        if attempt.stop != BUDGET or attempt.progress[1]:  # not one met with no step left
            advancing = attempt.reached or (attempt.stop == BUDGET and attempt.descending)
        if not attempt.reached:
            halvings += 1
            if halvings > MAX_HALVINGS:
                break
            h *= 0.5
            continue
        if last:
            return attempt
        s, fk = s_next, attempt.fk
    if budget.left <= 0 and advancing:  # cut short, not stuck
        budget.path, budget.along = PATH_CUT, s
    return failed


def _interpolate(target: FrameTarget, pose: pin.SE3, s: float) -> FrameTarget:
    position = rotation = None
    if target.position is not None:
        position = pose.translation + s * (target.position - pose.translation)
    if target.rotation is not None:
        rotation = pose.rotation @ pin.exp3(s * pin.log3(pose.rotation.T @ target.rotation))
    return FrameTarget(target.frame, position, rotation)
