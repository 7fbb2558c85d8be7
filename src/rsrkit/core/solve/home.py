"""The home configuration: a closed, regular configuration inside the joint limits, found
from a list of starts.

Every candidate start is closed by the loop solver ([`LoopSolver.solve`][], every joint
free, or the motors held for a home given by its motor values), pulled back inside the
limits when it closes outside them, and accepted only when it is

- closed to the model's tolerance (relative to its size),
- inside the joint limits (when they are respected), and
- regular: forward kinematics' own rule ([`regular`][]: the reciprocal condition of
  the passive block at its generic rank not below ``singular_rcond``), and
- reproducible: the model with its joint placements moved by one ulp (another CPU's
  round-off) closes the same start within [`REPRODUCIBLE`][] of it. A free closure that
  round-off moves (a chaotic path, a drift along the free motion: the home would differ
  by CPU) is closed again with the motors held at the start's values, and the start is
  rejected when that one moves too.

The starts, in order: the sidecar's home (when it gives one, else the neutral
configuration), the middle of the ranges, the neutral configuration, each clipped into
the limits, then a seeded multi-start (configurations spread over the ranges, then small
offsets from the first start). When no start is regular the first closed one inside the
limits is kept and [`HomeChoice`][] says it is singular (forward kinematics refuses
there; ``--home`` starts elsewhere). The choice is recorded on the mechanism
(``Mechanism.home_choice``); [`home_at_motors`][] and [`home_named`][] find another home
for a loaded model (``Mechanism.rehome``).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace

import numpy as np
import pinocchio as pin

from ...errors import ConvergenceError, ParameterError
from ...limits import LIMIT_TOLERANCE
from ..loops import Actuation, JointCoupling, LoopClosure
from ..model.closed_loop import ClosedLoopModel, closed_loop_model
from ..model.configuration import velocity_units
from ..model.limits import spans_full_turn
from ..model.motors import motor_map
from .closure import ClosureResult, ClosureTolerance, HeldJoints, LoopSolver
from .conditioning import RANK_TOL, analyse_passive, passive_rank
from .forward import SINGULAR_RCOND
from .structure import held as held_motors
from .structure import passive, weighted_jacobian

__all__ = [
    "CAD_FLOOR",
    "HOME_RETRIES",
    "LIMIT_MARGIN",
    "NEAR_RETRIES",
    "REPRODUCIBLE",
    "HomeChoice",
    "HomeProblem",
    "find_home",
    "home_at_motors",
    "home_named",
    "home_problem",
    "home_starts",
    "regular",
    "rehomed",
]

#: Seeded starts spread over the joint ranges, tried after the named ones.
HOME_RETRIES = 4
#: Seeded starts near the first one, tried last.
NEAR_RETRIES = 2
#: Largest offset [rad, or sizes for prismatic joints] of the near starts.
_NEAR = 0.3
#: The largest residual floor, relative to the mechanism's size, taken as CAD rounding
#: (6-8 significant digits in a published model): a model whose loops close from no
#: start but all to a floor at most this is loaded above it (rsrkit.core.io.loader),
#: and a refusal suggests a tolerance only below it.
CAD_FLOOR = 1e-6
#: A searched home is moved out of this fraction of each joint's range along its limits,
#: as far as the loops allow.
LIMIT_MARGIN = 0.05
#: Free-joint offsets [rad] of the closed samples that fix the generic rank at a candidate.
_PROBE = 0.05
#: How far [rad, or sizes] a start's closure may move when the model's joint placements
#: move by one ulp (another CPU's round-off): a closure that moves more (a chaotic path,
#: a drift along the free motion) is not taken as a home.
REPRODUCIBLE = 1e-5
# (the distance itself is round-off's chaos: a note that printed it would differ by CPU)
_UNREPRODUCIBLE = f"not reproducible (one ulp of the geometry moves it over {REPRODUCIBLE:g})"


@dataclass(frozen=True)
class HomeChoice:
    """Which start gave the home configuration, and why the earlier ones did not.

    Attributes:
        start: the start taken (``home`` of robot.yaml, ``neutral``, ``clipped neutral``,
            ``mid-range``, ``spread start 2``, ``near start 1``, ``motors``, or a
            configuration's name).
        rcond: reciprocal condition of the passive block there (FK's measure).
        regular: whether ``rcond`` is at least the model's ``singular_rcond``.
        rejected: (start, why) of each earlier start that was not taken.
        default: whether the start is the one a model is expected to use (its own home
            or neutral, or the one asked for), regular and not moved off the limits.
        asked: what was asked for, when not the model's own home (e.g. the motor values
            held: ``at motors (0.1, 0.2) [rad or m]``); '' otherwise.
        moved: the joints the home was moved off their limits, and how far [rad or m]
            (the start closed outside them and was pulled back onto them); '' otherwise.
        loosened: why the closure tolerance is not the one asked for (a CAD-rounded
            model's loops close from no start at the default one); '' otherwise.
    """

    start: str
    rcond: float
    regular: bool
    rejected: tuple[tuple[str, str], ...] = ()
    default: bool = True
    asked: str = ""
    moved: str = ""
    loosened: str = ""

    def line(self, name: str) -> str:
        """One line saying which start was taken and why (for a command's stderr)."""
        why = "; ".join(f"{start}: {reason}" for start, reason in self.rejected)
        state = (
            f"regular, reciprocal condition {self.rcond:.3g}"
            if self.regular
            else f"singular, reciprocal condition {self.rcond:.2e}: forward kinematics "
            "refuses here, give another with --home"
        )
        tail = f"; moved off the limits it closed on: {self.moved}" if self.moved else ""
        tail += f"; not taken: {why}" if why else ""
        tail += f"; {self.loosened}" if self.loosened else ""
        asked = f" {self.asked}," if self.asked else ""
        start = self.start if self.start.endswith("start") else f"{self.start} start"
        return f"{name}: home{asked} closed from the {start}, inside the limits, {state}{tail}"


@dataclass(frozen=True)
class HomeProblem:
    """What the search needs of a model (the pieces a loader has before the Mechanism).

    Attributes:
        model: the kinematic tree.
        closures, couplings, actuation: the loops, couplings and motors.
        scale: the mechanism's size [m].
        tolerance: closure tolerance relative to ``scale``.
        respect_limits: whether the home must lie inside the joint limits.
        singular_rcond: FK's singularity threshold for this model.
    """

    model: pin.Model
    closures: tuple[LoopClosure, ...]
    couplings: tuple[JointCoupling, ...]
    actuation: Actuation
    scale: float
    tolerance: float
    respect_limits: bool = True
    singular_rcond: float = SINGULAR_RCOND


def regular(cl: ClosedLoopModel, q: np.ndarray, rank: int | None = None) -> tuple[bool, float]:
    """(regular, rcond) at the closed configuration q: forward kinematics' singularity
    rule (rcond of the passive block with unit columns at its generic rank, against
    ``cl.singular_rcond``). ``rank``: a generic rank known better than the model's own
    estimate (which samples near ``cl.q0`` and can miss it at a singular ``q0``)."""
    structure = passive(cl)
    if rank is not None and rank > structure.rank:
        structure = replace(structure, rank=rank, blocks=())
    rcond = analyse_passive(structure, weighted_jacobian(cl, q), cl.nv).rcond
    return bool(rcond >= cl.singular_rcond), float(rcond)


def home_starts(
    model: pin.Model, first: np.ndarray, first_name: str
) -> Iterator[tuple[str, np.ndarray]]:
    """(name, q) of the starts in order: ``first``, the mid-range one (``first`` with each
    limited joint at the middle of its range), the neutral configuration (when ``first``
    is not it), each clipped into the limits, then the seeded multi-start:
    [`HOME_RETRIES`][] configurations spread over the ranges and [`NEAR_RETRIES`][] near
    ``first``. Starts equal to an earlier one are skipped. The first two and the spread
    starts are those of the loader before the search checked regularity, in its order,
    so that a model's home stays where it was whenever that one is regular."""
    neutral = pin.neutral(model)
    named = [(first_name, first)]
    if not np.array_equal(first, neutral):
        named.append(("neutral", neutral))
    clipped = [(f"clipped {n}", _clip_to_limits(model, q)[0]) for n, q in named]
    seen: list[np.ndarray] = []
    for name, q in [named[0], ("mid-range", _mid_range(model, first)), *named[1:], *clipped]:
        if not any(np.array_equal(q, s) for s in seen):
            seen.append(q)
            yield name, q
    spread = np.random.default_rng(0)
    for k in range(HOME_RETRIES):
        yield f"spread start {k + 1}", _random_configuration(model, spread)
    near = np.random.default_rng(1)
    for k in range(NEAR_RETRIES):
        yield f"near start {k + 1}", _near(model, first, near)


def find_home(
    problem: HomeProblem,
    starts: Sequence[tuple[str, np.ndarray]] | Iterator[tuple[str, np.ndarray]],
    where: str,
    *,
    held: HeldJoints | None = None,
) -> tuple[np.ndarray, HomeChoice]:
    """The first start that closes inside the limits to a regular configuration, and the
    [`HomeChoice`][] saying so (``held``: joints kept at their values, e.g. the motors of
    a home given by motor values). When none is regular, the first closed one inside the
    limits (its choice says singular); ConvergenceError when none closes inside them."""
    held = HeldJoints.none() if held is None else held
    model = problem.model
    solver = LoopSolver(model, problem.closures, problem.couplings)
    tol = ClosureTolerance.relative(problem.tolerance, problem.scale)
    rejected: list[tuple[str, str]] = []
    failed: list[ClosureResult] = []
    singular: tuple[np.ndarray, HomeChoice] | None = None
    outside = ""
    tried = 0
    first_name = ""
    twin: tuple[pin.Model, LoopSolver] | None = None
    unreproducible = 0  # starts that closed, but not reproducibly

    def close(name: str, start, hold: HeldJoints) -> tuple[ClosureResult, str] | None:
        """``start`` closed with ``hold`` (and whether it was pulled back inside the
        limits), or None, recorded as failed, when it does not close inside them."""
        nonlocal outside
        result, off = _close_inside(solver, model, start, hold, tol, problem.respect_limits)
        if _closed_inside(problem, result):
            return result, off
        outside = outside or off
        failed.append(result)
        rejected.append((name, _why_not(solver, result, off, problem)))
        return None

    for name, start in starts:
        tried += 1
        first_name = first_name or name
        hold = held
        if (closed := close(name, start, hold)) is None:
            continue
        result, off = closed
        twin = twin or _twin(problem)
        apart = _apart(problem, twin, start, hold, tol, result.q)
        if apart > REPRODUCIBLE and not held.idx_q.size and problem.actuation.motors:
            # a free closure that round-off moves: forward kinematics from the start
            rejected.append((name, f"{_UNREPRODUCIBLE}; motors held there"))
            name, hold = f"{name}, motors held", _motors_held(problem, start)
            if (closed := close(name, start, hold)) is None:
                continue
            result, off = closed
            apart = _apart(problem, twin, start, hold, tol, result.q)
        if apart > REPRODUCIBLE:
            rejected.append((name, _UNREPRODUCIBLE))
            unreproducible += 1
            continue
        ok, rcond = _regular_at(problem, solver, result.q)
        if ok:
            q, moved = result.q, ""
            if off:  # pulled back onto the limits it closed outside of: moved off them
                q, rcond, moved = _off_limits(problem, solver, q, hold, tol, rcond)
            default = not rejected and not moved
            return q, HomeChoice(name, rcond, True, tuple(rejected), default, moved=moved)
        if singular is None:
            singular = (result.q, HomeChoice(name, rcond, False, tuple(rejected), False))
        rejected.append((name, f"singular (reciprocal condition {rcond:.2e})"))
    if singular is not None:
        return singular
    if unreproducible:
        advice = (
            "the motor values asked may be near a singularity: ask others"
            if held.idx_q.size
            else "give a home (--home, or rsrkit: home: in robot.yaml)"
        )
        raise ConvergenceError(
            f"{where}: the loops close from {unreproducible} of the {tried} starts tried "
            f"(the {first_name} configuration first), but none reproducibly: one ulp of the "
            "geometry, another CPU's round-off, moves each closure by more than "
            f"{REPRODUCIBLE:g} (rad or sizes), so the home would differ by machine; {advice}",
            0.0,
            0,
        )
    best = min(failed, key=lambda r: r.residual)  # the first of the smallest
    if outside:
        raise ConvergenceError(
            f"{where}: the loops close from the {first_name} configuration and {tried - 1} "
            f"other starts only outside the joint limits ({outside}); give a home inside "
            "them (--home, or rsrkit: home: in robot.yaml), or load with respect_limits=False",
            0.0,
            best.iterations,
        )
    if held.idx_q.size:
        raise ConvergenceError(
            f"{where}: with the motors at the values asked the loops do not close from the "
            f"{first_name} configuration (nor from {tried - 1} other starts): "
            f"{_worst_loop(solver, best.q, problem.closures)}; the motor values may be out "
            "of the mechanism's reach",
            best.residual,
            best.iterations,
        )
    rounding = best.residual <= CAD_FLOOR * problem.scale  # else the geometry is open
    advice = (
        "; CAD-rounded models may need 1e-6"
        if rounding
        else f"; a gap of {best.residual / problem.scale:.2g} of the size is no rounding: "
        "the loop's frames do not meet"
    )
    raise ConvergenceError(
        f"{where}: the loops do not close from the {first_name} configuration (nor from "
        f"{tried - 1} other starts): {_worst_loop(solver, best.q, problem.closures)} "
        f"after {best.iterations} iterations, above the tolerance {tol.length:.3g} m / "
        f"{tol.angle:.3g} rad (load(..., tolerance=...) relative to the size "
        f"{problem.scale:.3g} m{advice})",
        best.residual,
        best.iterations,
    )


def _twin(problem: HomeProblem) -> tuple[pin.Model, LoopSolver]:
    """The model with every joint placement's translation one ulp larger, and its solver:
    the round-off of another CPU, to tell a reproducible closure from one it moves."""
    model = pin.Model(problem.model)
    for j in range(1, model.njoints):
        M = model.jointPlacements[j]
        model.jointPlacements[j] = pin.SE3(M.rotation, np.nextafter(M.translation, np.inf))
    return model, LoopSolver(model, problem.closures, problem.couplings)


def _apart(problem: HomeProblem, twin, start, held: HeldJoints, tol, q: np.ndarray) -> float:
    """How far [rad, or sizes] the twin model closes ``start`` from ``q`` (inf when it
    does not close inside the limits)."""
    model = problem.model
    again, _ = _close_inside(twin[1], twin[0], start, held, tol, problem.respect_limits)
    if not _closed_inside(problem, again):
        return np.inf
    units = velocity_units(model, problem.scale)
    return float(np.abs(pin.difference(model, q, again.q) / units).max(initial=0.0))


def _closed_inside(problem: HomeProblem, result: ClosureResult) -> bool:
    """Whether ``result`` closed the loops inside the joint limits (where respected)."""
    return result.converged and not (
        problem.respect_limits and _outside_limits(problem.model, result.q)
    )


def _motors_held(problem: HomeProblem, start: np.ndarray) -> HeldJoints:
    """The motors held at their values in ``start``."""
    motors = motor_map(problem.model, problem.actuation, problem.scale, problem.respect_limits)
    return HeldJoints(motors.q, motors.v, np.asarray(start, dtype=float)[motors.q])


def _close_inside(
    solver: LoopSolver, model: pin.Model, start, held: HeldJoints, tol, respect: bool
) -> tuple[ClosureResult, str]:
    """The start closed (200 iterations), then, when it closed outside the limits, pulled
    back in (the offenders clipped, every other round held at their limits first); and
    the first limit it closed outside of ('' when none)."""
    result = solver.solve(start, held, tol, max_iter=200)
    outside = _outside_limits(model, result.q) if respect and result.converged else ""
    for attempt in range(6):
        if not (respect and result.converged and _outside_limits(model, result.q)):
            break
        clipped, at_limits = _clip_to_limits(model, result.q)
        if attempt % 2:
            both = _merge_held(held, at_limits)
            clipped = solver.solve(clipped, both, tol, 200).q
        result = solver.solve(clipped, held, tol, 200)
    return result, outside


def _limit_deficit(model: pin.Model, q: np.ndarray, held: HeldJoints) -> np.ndarray:
    """Per velocity coordinate, how far each free limited joint of q lies inside the band
    of [`LIMIT_MARGIN`][] of its range along its limits (the move that takes it out)."""
    out = np.zeros(model.nv)
    for _, iq, iv, lo, hi in _limited_joints(model):
        band = LIMIT_MARGIN * (hi - lo)
        out[iv] = max(lo + band - q[iq], 0.0) + min(hi - band - q[iq], 0.0)
    out[held.idx_v] = 0.0
    return out


def _off_limits(
    problem: HomeProblem,
    solver: LoopSolver,
    q: np.ndarray,
    held: HeldJoints,
    tol: ClosureTolerance,
    rcond: float,
) -> tuple[np.ndarray, float, str]:
    """q moved along the closed set (the held joints kept) out of the band of
    [`LIMIT_MARGIN`][] of each joint's range along its limits, as far as the loops
    allow: a home on a limit leaves forward kinematics one way out only. Each step is
    the least-squares move in the null space of the loop Jacobian, closed again; a step
    that does not close inside the limits, regular and further from them is not taken.
    Returns the home, its rcond (``rcond``, q's, when q is returned unmoved) and the
    joints moved, with how far ('' when none)."""
    model = problem.model
    free = np.setdiff1d(np.arange(model.nv), held.idx_v)
    best, best_rcond = q, rcond
    before = _limit_deficit(model, q, held)
    for _ in range(4):
        want = _limit_deficit(model, best, held)
        if not want.any():
            break
        _, s, Vt = np.linalg.svd(solver.constraint_jacobian(best)[:, free])
        rank = int(np.count_nonzero(s > RANK_TOL * s[0])) if s.size and s[0] > 0.0 else 0
        null = Vt[rank:].T
        step = np.zeros(model.nv)
        step[free] = null @ (null.T @ want[free])
        moved = solver.solve(pin.integrate(model, best, step), held, tol, 200)
        if not moved.converged or _outside_limits(model, moved.q):
            break
        if not np.abs(_limit_deficit(model, moved.q, held)).sum() < np.abs(want).sum():
            break
        ok, rcond = _regular_at(problem, solver, moved.q)
        if not ok:
            break
        best, best_rcond = moved.q, rcond
    if best is q:  # (rcond may hold a rejected step's; best_rcond is q's)
        return q, best_rcond, ""
    shifts = [
        f"{name} by {abs(best[iq] - q[iq]):.3g}"
        for name, iq, iv, _, _ in _limited_joints(model)
        if before[iv] and best[iq] != q[iq]
    ]
    return best, best_rcond, ", ".join(shifts)


def _merge_held(held: HeldJoints, more: HeldJoints) -> HeldJoints:
    keep = ~np.isin(more.idx_q, held.idx_q)
    return HeldJoints(
        np.concatenate([held.idx_q, more.idx_q[keep]]).astype(int),
        np.concatenate([held.idx_v, more.idx_v[keep]]).astype(int),
        np.concatenate([held.values, more.values[keep]]),
    )


def _why_not(solver: LoopSolver, result: ClosureResult, outside: str, problem) -> str:
    if result.converged:
        return f"closes outside the limits ({_outside_limits(problem.model, result.q)})"
    if outside:
        return f"closes only outside the limits ({outside})"
    return f"does not close ({_worst_loop(solver, result.q, problem.closures)})"


def _regular_at(problem: HomeProblem, solver: LoopSolver, q: np.ndarray) -> tuple[bool, float]:
    """FK's rule at the candidate q, the generic rank also measured at closed samples
    around q with every joint free (a singular q is a measure-zero point of the closed
    set: the samples beside it show the rank it lacks). A model with nothing to move is
    left to the Mechanism, which refuses it by name."""
    if problem.model.nv == 0:
        return True, 1.0
    cl = _candidate_model(problem, solver, q)
    structure = passive(cl)
    if structure.rank == min(structure.rows, structure.passive_v.size):
        return regular(cl, q)  # full rank: no sample can show more
    tol = ClosureTolerance.relative(1e-10, problem.scale)
    rng = np.random.default_rng(20261224)
    passive_v = structure.passive_v
    rank = 0
    for _ in range(2):
        step = rng.uniform(-_PROBE, _PROBE, cl.nv) * cl.velocity_units
        sample = cl.solver.solve(pin.integrate(cl.model, q, step), HeldJoints.none(), tol, 50)
        if sample.converged:
            rank = max(rank, passive_rank(weighted_jacobian(cl, sample.q), passive_v))
    return regular(cl, q, rank)


def _candidate_model(problem: HomeProblem, solver: LoopSolver, q: np.ndarray) -> ClosedLoopModel:
    """A closed-loop model with home q over the search's workspace, for the regularity
    test."""
    return closed_loop_model(
        name="home candidate",
        model=problem.model,
        closures=problem.closures,
        couplings=problem.couplings,
        actuation=problem.actuation,
        q0=q,
        scale=problem.scale,
        solver=solver,
        tolerance=problem.tolerance,
        respect_limits=problem.respect_limits,
        singular_rcond=problem.singular_rcond,
        end_effectors=(),
    )


def _limited_joints(model: pin.Model):
    """(name, idx_q, idx_v, lower, upper) of every one-dof joint with a finite range that
    limits the pose (a revolute's full turn does not: core.model.limits)."""
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if joint.nq == 1:
            lo = model.lowerPositionLimit[joint.idx_q]
            hi = model.upperPositionLimit[joint.idx_q]
            turn = not joint.shortname().startswith("JointModelP") and spans_full_turn(lo, hi)
            if lo < hi and np.isfinite(lo) and np.isfinite(hi) and not turn:
                yield model.names[j], joint.idx_q, joint.idx_v, lo, hi


def _mid_range(model: pin.Model, q: np.ndarray) -> np.ndarray:
    out = q.copy()
    for _, iq, _, lo, hi in _limited_joints(model):
        out[iq] = 0.5 * (lo + hi)
    return out


def _near(model: pin.Model, q: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """q moved by a seeded offset of up to _NEAR in every velocity coordinate."""
    return pin.integrate(model, q, rng.uniform(-_NEAR, _NEAR, model.nv))


def _random_configuration(model: pin.Model, rng: np.random.Generator) -> np.ndarray:
    """Seeded random configuration: one-dof joints within their limits (or +-pi), ball
    and free-flyer rotations uniform, translations at neutral."""
    q = pin.neutral(model)
    for j in range(1, model.njoints):
        joint = model.joints[j]
        i, kind = joint.idx_q, joint.shortname()
        if joint.nq == 1:
            lo = model.lowerPositionLimit[i]
            hi = model.upperPositionLimit[i]
            finite = lo < hi and np.isfinite(lo) and np.isfinite(hi)
            q[i] = rng.uniform(lo, hi) if finite else rng.uniform(-np.pi, np.pi)
        elif joint.nq == 2:  # continuous: cos, sin
            a = rng.uniform(-np.pi, np.pi)
            q[i : i + 2] = (np.cos(a), np.sin(a))
        elif "Spherical" in kind and joint.nq == 4:
            quat = rng.normal(size=4)
            q[i : i + 4] = quat / np.linalg.norm(quat)
        elif "FreeFlyer" in kind:
            quat = rng.normal(size=4)
            q[i + 3 : i + 7] = quat / np.linalg.norm(quat)
    return q


def _worst_loop(solver: LoopSolver, q: np.ndarray, closures) -> str:
    if not closures:
        return f"coupling error {solver.max_error(q):.3g}"
    e = solver.loop_residual(q)
    gaps, start = [], 0
    for c in closures:
        gaps.append(float(np.linalg.norm(e[start : start + 3])))
        start += c.rows
    k = int(np.argmax(gaps))
    return f"largest loop gap {gaps[k]:.3g} m at {closures[k].name}"


def _outside_limits(model: pin.Model, q: np.ndarray) -> str:
    for name, iq, _, lo, hi in _limited_joints(model):
        if q[iq] < lo - LIMIT_TOLERANCE or q[iq] > hi + LIMIT_TOLERANCE:
            return f"joint {name} = {q[iq]:.6g} outside [{lo:.6g}, {hi:.6g}]"
    return ""


def _clip_to_limits(model: pin.Model, q: np.ndarray) -> tuple[np.ndarray, HeldJoints]:
    """q with every one-dof joint clipped into its limits, and those clipped as held."""
    out = q.copy()
    iq, iv = [], []
    for _, i, v, lo, hi in _limited_joints(model):
        value = min(max(q[i], lo), hi)
        if value != q[i]:
            iq.append(i)
            iv.append(v)
        out[i] = value
    held = HeldJoints(np.array(iq, dtype=int), np.array(iv, dtype=int), out[iq])
    return out, held


# -- a new home for a loaded model ---------------------------------------------------------


def home_problem(cl: ClosedLoopModel) -> HomeProblem:
    """The home search's view of a loaded model."""
    return HomeProblem(
        cl.model,
        cl.closures,
        cl.couplings,
        cl.actuation,
        cl.scale,
        cl.tolerance,
        cl.respect_limits,
        cl.singular_rcond,
    )


def home_at_motors(cl: ClosedLoopModel, motors: np.ndarray) -> tuple[np.ndarray, HomeChoice]:
    """A closed configuration inside the limits with the motors at ``motors`` [rad or m,
    ``name_mot`` order], from the current home and then the other starts of
    [`home_starts`][]; its choice names the motors (singular when it is, as asked)."""
    shown = ", ".join(f"{v:.6g}" for v in np.atleast_1d(np.asarray(motors, dtype=float)))
    starts = home_starts(cl.model, np.array(cl.q0), "current home")
    q, choice = find_home(home_problem(cl), starts, cl.name, held=held_motors(cl, motors))
    return q, replace(choice, asked=f"at motors ({shown}) [rad or m]", default=True)


def home_named(cl: ClosedLoopModel, name: str) -> tuple[np.ndarray, HomeChoice]:
    """The named configuration closed (``neutral``, or one of ``model.referenceConfigurations``:
    the loader's and the model's own), every joint free; ParameterError for another name."""
    known = {"neutral": pin.neutral(cl.model)}
    for entry in cl.model.referenceConfigurations:  # a StdMap: entries with key(), data()
        known[str(entry.key())] = np.array(entry.data(), dtype=float)
    if name not in known:
        raise ParameterError(
            f"--home {name!r} is not a configuration of {cl.name}: {', '.join(sorted(known))} "
            "(or give motor values)"
        )
    q, choice = find_home(home_problem(cl), [(f"{name!r} configuration", known[name])], cl.name)
    return q, replace(choice, default=True)


def rehomed(cl: ClosedLoopModel, q: np.ndarray) -> ClosedLoopModel:
    """The same model with home ``q`` (what was derived at the old home is derived again)."""
    home = np.array(q, dtype=float)
    home.setflags(write=False)
    cl.model.referenceConfigurations["home"] = home.copy()
    return replace(cl, q0=home)
