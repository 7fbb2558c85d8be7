"""Singularity measures of a closed-loop mechanism, and scans that locate singular sets.

Split the constraint Jacobian (loop rows and coupling rows, ``LoopSolver.
constraint_jacobian``) by columns into the motors and the passive joints,
J = [J_passive, J_motor], so that at a closed configuration J_passive dq_passive +
J_motor dq_motor = 0 and, as in Gepetto's toolbox-parallel-robots,
dq_passive / dq_motor = -pinv(J_passive) J_motor (``kinematics.closed_loop_tangent``).
With J_e the platform Jacobian (twist of the platform frame: velocity of its origin and
angular velocity, world axes, ``pin.LOCAL_WORLD_ALIGNED``), the forward velocity map is
F = J_e dq/dq_motor (6 x motors). Three measures follow, each the r-th singular value
sigma_r (r = the matrix's generic rank) and the condition number sigma_1 / sigma_r:

- ``constraint``: J itself. Its rank drops where the loop constraints become
  dependent (a constraint singularity: the mechanism gains a motion, e.g. the three
  constraint forces of three legs around a moving body become concurrent).
- ``forward`` (type II, Gosselin-Angeles): J_passive, restricted to the passive motions
  that move something (idle motions such as the spin of a rod between two spherical
  joints, which move neither the motors nor the platform, are removed first). Its rank
  drops where the motors, held still, no longer hold the platform: pinv(J_passive) and F
  blow up, the forward kinematics branches.
- ``inverse`` (type I): F. Its rank drops where some motor motion leaves the platform
  still (a leg fully stretched or folded): the inverse velocity map F^+ blows up.

The generic rank r of each matrix is the largest rank seen at the home configuration and
at a few closed configurations with slightly moved motors ([`generic_ranks`][]): the
rank is lower semicontinuous, so its maximum over nearby generic samples is its value
almost everywhere. Every rank here (the generic ranks and the idle motions removed from
``forward``) counts the singular values above [`rank_tolerance`][] times the largest: 1e-9
relative, or the model's closure tolerance when looser, as in
[`rsrkit.core.analysis.mobility.mobility`][]. The same samples give each matrix's scale
(its largest sigma_1). A measure is called singular when sigma_r / scale falls below the
model's own ``singular_rcond`` (the threshold of its forward kinematics, [`SINGULAR_RATIO`][]
= 1e-6 unless the model gives another: Cassie's knee springs, near-singular by design, keep
sigma_r / scale near 1e-7 at every pose and its model says 1e-8); the scale is fixed per
mechanism because sigma_1 itself may vanish at a singularity (with
every leg of a parallel mechanism stretched at once, F is zero). The values mix metres and
radians (twists at a point, joint velocities of revolutes and free-flyers): compare them
along a scan of one mechanism, not across mechanisms.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..._validate import finite_scalar
from ...errors import ParameterError
from ..model.closed_loop import ClosedLoopModel, ModelLike, closed_loop_of
from ..model.configuration import check_configuration
from ..model.motors import motor_values
from ..solve import structure
from ..solve.closure import ClosureTolerance
from ..solve.conditioning import closed_loop_tangent
from ..solve.forward import SINGULAR_RCOND, ForwardSolution, forward_kinematics
from ..solve.options import FKOptions
from .end_effector import choose_platform
from .screws import RANK_TOL

__all__ = [
    "CLOSED_TOLERANCE",
    "GENERIC_STEP",
    "KINDS",
    "MAX_RANK_TOL",
    "SINGULAR_RATIO",
    "GenericRanks",
    "GridScan",
    "JacobianMeasure",
    "PathScan",
    "ScanPoint",
    "SingularPoint",
    "SingularityMeasures",
    "check_closed_configuration",
    "closed_loop_jacobian",
    "forward_jacobian",
    "generic_ranks",
    "platform_jacobian",
    "rank_tolerance",
    "scan_inputs",
    "scan_path",
    "singularity_measures",
]


#: sigma_r / scale below this: singular, for a model with the default ``singular_rcond``
#: (a model's own threshold is its ``singular_rcond``).
SINGULAR_RATIO = SINGULAR_RCOND
#: Motor perturbation [rad or m] of the samples that fix the generic ranks.
GENERIC_STEP = 0.05
KINDS = ("constraint", "forward", "inverse")

#: Largest loop / coupling error [m, rad] of a configuration accepted as closed, unless the
#: model's own closure tolerance (relative to its size, as forward kinematics applies it)
#: accepts more: a CAD-rounded model loaded with ``tolerance=1e-6`` is analysed where its
#: forward kinematics closes it.
CLOSED_TOLERANCE = 1e-8

#: Largest relative singular-value tolerance a rank takes: beyond it well-conditioned
#: directions are counted as zero (tol = 0.5 gave the single layer a mobility of 9, not 3).
MAX_RANK_TOL = 1e-2


def rank_tolerance(mechanism: ModelLike, tol: float | None = None) -> float:
    """The relative singular-value tolerance (dimensionless) of the ranks of this module
    and of [`rsrkit.core.analysis.mobility`][]: ``tol`` (default 1e-9, ``RANK_TOL`` of
    [`rsrkit.core.analysis.screws`][]; in (0, [`MAX_RANK_TOL`][]], else a ParameterError),
    raised to the model's closure tolerance (``tolerance``, relative to its size) when that
    is looser.

    A configuration closed to the model's tolerance gives a Jacobian known to that
    relative size only: no rank is resolved below it. Menagerie's ToddlerBot (loaded at
    1e-6, its published digits leave the neck 3.6e-8 m open) keeps a constraint singular
    value of 5.7e-9 of the largest: counted, mobility 37 where MuJoCo's own Jacobian
    gives 38.
    """
    cl = closed_loop_of(mechanism)
    asked = RANK_TOL if tol is None else tol
    checked = finite_scalar(
        asked, "the rank tolerance tol", low=0.0, high=MAX_RANK_TOL, low_open=True
    )
    return max(checked, float(cl.tolerance))


@dataclass(frozen=True)
class JacobianMeasure:
    """Singular values of one Jacobian and its distance to rank deficiency.

    Attributes:
        kind: ``constraint``, ``forward`` or ``inverse`` (see the module doc).
        singular_values: all singular values, largest first.
        expected_rank: the generic rank r of this Jacobian for this mechanism.
        scale: the generic sigma_1 of this Jacobian for this mechanism.
        threshold: the ratio below which it is singular (the model's ``singular_rcond``).
    """

    kind: str
    singular_values: np.ndarray
    expected_rank: int
    scale: float
    threshold: float = SINGULAR_RATIO

    @property
    def sigma_min(self) -> float:
        """sigma_r, the r-th singular value (0 if the matrix has fewer)."""
        r = self.expected_rank
        if r == 0:
            return math.inf
        return float(self.singular_values[r - 1]) if self.singular_values.size >= r else 0.0

    @property
    def sigma_max(self) -> float:
        return float(self.singular_values[0]) if self.singular_values.size else 0.0

    @property
    def ratio(self) -> float:
        """sigma_r / scale (1 when r = 0): 0 at a singularity, of order 1 far from one."""
        if self.expected_rank == 0:
            return 1.0
        return self.sigma_min / self.scale if self.scale > 0.0 else 0.0

    @property
    def condition(self) -> float:
        """sigma_1 / sigma_r (inf at a singularity)."""
        return self.sigma_max / self.sigma_min if self.sigma_min > 0.0 else math.inf

    @property
    def singular(self) -> bool:
        """sigma_r / scale below the threshold."""
        return self.ratio < self.threshold


@dataclass(frozen=True)
class SingularityMeasures:
    """The three measures at one configuration."""

    constraint: JacobianMeasure
    forward: JacobianMeasure
    inverse: JacobianMeasure

    def __getitem__(self, kind: str) -> JacobianMeasure:
        if kind not in KINDS:
            raise ParameterError(f"singularity kind {kind!r} is not one of {', '.join(KINDS)}")
        return getattr(self, kind)

    @property
    def types(self) -> tuple[str, ...]:
        """The kinds that are singular here (empty when the configuration is regular)."""
        return tuple(k for k in KINDS if self[k].singular)

    @property
    def sigma_min(self) -> dict[str, float]:
        return {k: self[k].sigma_min for k in KINDS}


@dataclass(frozen=True)
class GenericRanks:
    """Generic ranks and scales (largest sigma_1) of the constraint, passive (non-idle)
    and forward-map Jacobians of one mechanism and platform, and the mechanism's
    singularity threshold (its ``singular_rcond``); ``tolerance``: the relative
    singular-value tolerance of the ranks ([`rank_tolerance`][])."""

    constraint: int
    forward: int
    inverse: int
    scales: tuple[float, float, float]
    threshold: float = SINGULAR_RATIO
    tolerance: float = RANK_TOL

    def measure(self, kind: str, singular_values: np.ndarray) -> JacobianMeasure:
        k = KINDS.index(kind)
        rank, scale = getattr(self, kind), self.scales[k]
        return JacobianMeasure(kind, singular_values, rank, scale, self.threshold)


def check_closed_configuration(mechanism: ModelLike, q: np.ndarray | None) -> np.ndarray:
    """q checked (``check_configuration``) and closed within [`CLOSED_TOLERANCE`][] or the
    model's own closure tolerance, else a ParameterError naming the gap: the analyses are
    of closed configurations only. None: the home configuration (a copy)."""
    cl = closed_loop_of(mechanism)
    if q is None:
        return cl.q0.copy()
    q = check_configuration(cl, q)
    solver = cl.solver
    e, c = solver.loop_residual(q), solver.coupling_residual(q)
    model = ClosureTolerance.relative(cl.tolerance, cl.scale)
    accepted = ClosureTolerance(
        max(CLOSED_TOLERANCE, model.length), max(CLOSED_TOLERANCE, model.angle), cl.scale
    )
    if not solver.is_closed(e, c, accepted):
        gap, angle = solver.errors(e, c)
        # within CAD rounding (1e-8..1e-5 of the size) a looser tolerance may be what is meant
        rounded = max(gap / cl.scale, angle) <= 1e-4
        raise ParameterError(
            f"q is not a closed configuration of {cl.name}: loop gap {gap:.3g} m (accepted "
            f"{accepted.length:.3g}), rotation/coupling error {angle:.3g} rad (accepted "
            f"{accepted.angle:.3g}); close it first (forward_kinematics(motors))"
            + (
                ", or load the model with a larger closure tolerance if its loops close only "
                "that well"
                if rounded
                else ""
            )
        )
    return q


# -- the Jacobians ---------------------------------------------------------------------
def platform_jacobian(
    mechanism: ModelLike,
    q: np.ndarray,
    frame_id: int,
    reference: pin.ReferenceFrame = pin.LOCAL_WORLD_ALIGNED,
) -> np.ndarray:
    """6 x nv Jacobian of the platform frame's twist ([v; w]) in the given reference, at
    any configuration q (nq) of the tree."""
    cl = closed_loop_of(mechanism)
    model = cl.model
    if not (isinstance(frame_id, (int, np.integer)) and 0 <= frame_id < model.nframes):
        raise ParameterError(
            f"frame id {frame_id!r} is not a frame of {cl.name} (0..{model.nframes - 1})"
        )
    data = model.createData()
    pin.computeJointJacobians(model, data, check_configuration(cl, q))
    pin.updateFramePlacements(model, data)
    # eigenpy hands a 6 x 1 matrix back as a (6,) array: a one-joint model's Jacobian
    # then broke every product with it (dof of a single hinge tracebacked)
    return np.asarray(pin.getFrameJacobian(model, data, frame_id, reference)).reshape(6, model.nv)


def closed_loop_jacobian(mechanism: ModelLike, q: np.ndarray) -> np.ndarray:
    """dq/dq_motor (nv x motors) at the closed configuration q: dq_passive =
    -pinv(J_passive) J_motor dq_motor."""
    cl = closed_loop_of(mechanism)
    return closed_loop_tangent(cl, cl.solver.constraint_jacobian(check_closed_configuration(cl, q)))


def forward_jacobian(
    mechanism: ModelLike, q: np.ndarray, platform: str | None = None
) -> np.ndarray:
    """F (6 x motors): the platform twist [v of its origin; w] (world axes) per motor rate."""
    cl = closed_loop_of(mechanism)
    choice = choose_platform(cl, platform)
    q = check_closed_configuration(cl, q)
    tangent = closed_loop_tangent(cl, cl.solver.constraint_jacobian(q))
    return platform_jacobian(cl, q, choice.frame_id) @ tangent


def _singular_values(a: np.ndarray) -> np.ndarray:
    if a.size == 0:
        return np.zeros(0)
    return np.linalg.svd(a, compute_uv=False)


def _non_idle_passive(cl: ClosedLoopModel, J: np.ndarray, Je: np.ndarray, tol: float) -> np.ndarray:
    """J_passive restricted to the complement of the idle passive motions (those that
    keep every loop closed and the platform still with the motors held)."""
    passive = structure.passive(cl).passive_v
    stacked = np.vstack([J[:, passive], Je[:, passive]])
    _, s, vt = np.linalg.svd(stacked, full_matrices=True)
    return J[:, passive] @ vt[: _rank(s, tol), :].T


def _raw(cl: ClosedLoopModel, q: np.ndarray, frame_id: int, tol: float) -> dict[str, np.ndarray]:
    J = cl.solver.constraint_jacobian(q)
    Je = platform_jacobian(cl, q, frame_id)
    F = Je @ closed_loop_tangent(cl, J)
    return {
        "constraint": _singular_values(J),
        "forward": _singular_values(_non_idle_passive(cl, J, Je, tol)),
        "inverse": _singular_values(F),
    }


def _rank(s: np.ndarray, tol: float) -> int:
    if s.size == 0:
        return 0
    return int(np.count_nonzero(s > tol * max(1.0, float(s[0]))))


_GENERIC: weakref.WeakKeyDictionary[ClosedLoopModel, dict[tuple[int, float], GenericRanks]] = (
    weakref.WeakKeyDictionary()
)


def _any_mode(cl: ClosedLoopModel, motors: np.ndarray, q0: np.ndarray) -> ForwardSolution:
    """The closed configuration nearest ``q0`` at ``motors``, in any mode, singular or not
    (``converged=False`` when there is none)."""
    options = FKOptions(q0=q0, mode="any", raise_on_failure=False, check_singularity=False)
    return forward_kinematics(cl, motors, options)


def generic_ranks(
    mechanism: ModelLike, platform: str | None = None, tol: float | None = None
) -> GenericRanks:
    """The generic ranks of the three Jacobians (max over home and 3 nearby samples), at
    the relative tolerance [`rank_tolerance`][] (mechanism, tol).

    Cached per model, platform frame and tolerance.
    """
    cl = closed_loop_of(mechanism)
    choice = choose_platform(cl, platform)
    tol = rank_tolerance(cl, tol)
    cache = _GENERIC.setdefault(cl, {})
    if (choice.frame_id, tol) in cache:
        return cache[choice.frame_id, tol]
    rng = np.random.default_rng(20260101)
    lo, hi = cl.motors.bound_lower, cl.motors.bound_upper
    home = motor_values(cl, cl.q0)
    samples = [cl.q0]
    for _ in range(3):
        step = rng.uniform(-GENERIC_STEP, GENERIC_STEP, home.size) * cl.motors.units
        fk = _any_mode(cl, np.clip(home + step, lo, hi), cl.q0)
        if fk.converged:
            samples.append(fk.q)
    best = {k: 0 for k in KINDS}
    scale = {k: 0.0 for k in KINDS}
    for q in samples:
        for k, s in _raw(cl, q, choice.frame_id, tol).items():
            best[k] = max(best[k], _rank(s, tol))
            scale[k] = max(scale[k], float(s[0]) if s.size else 0.0)
    scales = (scale["constraint"], scale["forward"], scale["inverse"])  # KINDS' order
    ranks = GenericRanks(**best, scales=scales, threshold=cl.singular_rcond, tolerance=tol)
    cache[choice.frame_id, tol] = ranks
    return ranks


def singularity_measures(
    mechanism: ModelLike,
    q: np.ndarray,
    platform: str | None = None,
    expected: GenericRanks | None = None,
    tol: float | None = None,
) -> SingularityMeasures:
    """The constraint, forward (type II) and inverse (type I) measures at closed q; their
    ranks at ``expected.tolerance``, by default [`rank_tolerance`][] (mechanism, tol)."""
    cl = closed_loop_of(mechanism)
    q = check_closed_configuration(cl, q)
    choice = choose_platform(cl, platform)
    expected = expected or generic_ranks(cl, platform, tol)
    raw = _raw(cl, q, choice.frame_id, expected.tolerance)
    return SingularityMeasures(**{k: expected.measure(k, raw[k]) for k in KINDS})


# -- scans -----------------------------------------------------------------------------
@dataclass(frozen=True)
class ScanPoint:
    """One closed configuration of a scan.

    Attributes:
        inputs: motor values [rad or m].
        q: the configuration reached.
        converged: the loops closed to tolerance (measures are NaN-free only then).
        measures: the singularity measures, None when the closure failed.
        determinant: det(J_passive) when J_passive is square, else None (its sign
            flips across a type II singularity).
    """

    inputs: np.ndarray
    q: np.ndarray
    converged: bool
    measures: SingularityMeasures | None
    determinant: float | None


@dataclass(frozen=True)
class SingularPoint:
    """A local minimum of a measure along a scan, below the threshold.

    Attributes:
        index: position in the scan (grid index tuple for grid scans).
        inputs: motor values there [rad or m].
        kind: ``constraint``, ``forward`` or ``inverse``.
        ratio: sigma_r / scale there.
    """

    index: int | tuple[int, ...]
    inputs: np.ndarray
    kind: str
    ratio: float


def _point(
    cl: ClosedLoopModel, motors: np.ndarray, q0: np.ndarray, frame_id: int, expected: GenericRanks
) -> ScanPoint:
    fk = _any_mode(cl, motors, q0)
    if not fk.converged:
        return ScanPoint(np.asarray(motors, float), fk.q, False, None, None)
    raw = _raw(cl, fk.q, frame_id, expected.tolerance)
    measures = SingularityMeasures(**{k: expected.measure(k, raw[k]) for k in KINDS})
    Jp = cl.solver.constraint_jacobian(fk.q)[:, structure.passive(cl).passive_v]
    det = float(np.linalg.det(Jp)) if Jp.shape[0] == Jp.shape[1] else None
    return ScanPoint(np.asarray(motors, float), fk.q, True, measures, det)


@dataclass(frozen=True)
class PathScan:
    """Measures along a path of motor inputs (closed by continuation)."""

    points: tuple[ScanPoint, ...]

    def ratios(self, kind: str) -> np.ndarray:
        """sigma_r / scale of ``kind`` at every point (NaN where the closure failed)."""
        return np.array([p.measures[kind].ratio if p.measures else np.nan for p in self.points])

    def determinants(self) -> np.ndarray:
        """det(J_passive) along the path (NaN where not square or not closed)."""
        return np.array([np.nan if p.determinant is None else p.determinant for p in self.points])

    def singular_points(self, threshold: float = 1e-2) -> tuple[SingularPoint, ...]:
        """Interior local minima of every measure with a ratio below ``threshold``, and
        every point that is singular outright (ratio below the model's
        ``singular_rcond``)."""
        out = []
        for kind in KINDS:
            r = self.ratios(kind)
            for i in range(r.size):
                measures = self.points[i].measures
                if measures is None or not np.isfinite(r[i]):
                    continue
                interior = 0 < i < r.size - 1
                minimum = interior and r[i] <= r[i - 1] and r[i] <= r[i + 1]
                if (minimum and r[i] < threshold) or measures[kind].singular:
                    out.append(SingularPoint(i, self.points[i].inputs, kind, float(r[i])))
        return tuple(sorted(out, key=lambda p: (p.index, p.kind)))


def scan_path(
    mechanism: ModelLike,
    path: np.ndarray,
    platform: str | None = None,
    q0: np.ndarray | None = None,
) -> PathScan:
    """Close the loops at every row of ``path`` (k x motors [rad or m]), each solve started
    from the previous configuration, and measure the three Jacobians there."""
    cl = closed_loop_of(mechanism)
    path = np.asarray(path, dtype=float)
    n = len(cl.actuation.motors)
    if path.ndim != 2 or path.shape[1] != n:
        raise ParameterError(
            f"a path for {cl.name} is a k x {n} array of motor values, got shape {path.shape}"
        )
    choice = choose_platform(cl, platform)
    expected = generic_ranks(cl, platform)
    q = cl.q0 if q0 is None else np.asarray(q0, dtype=float)
    points = []
    for motors in path:
        p = _point(cl, motors, q, choice.frame_id, expected)
        points.append(p)
        if p.converged:
            q = p.q
    return PathScan(tuple(points))


@dataclass(frozen=True)
class GridScan:
    """Measures over a grid of two motor inputs, the other motors held.

    Attributes:
        motors: the two motor positions (indices into ``actuation.motors``) varied.
        axes: the two value arrays [rad or m].
        points: grid points, row-major (``points[i][j]`` at ``axes[0][i]``, ``axes[1][j]``).
    """

    motors: tuple[int, int]
    axes: tuple[np.ndarray, np.ndarray]
    points: tuple[tuple[ScanPoint, ...], ...]

    def ratios(self, kind: str) -> np.ndarray:
        """sigma_r / scale of ``kind`` on the grid (NaN where the closure failed)."""
        return np.array(
            [[p.measures[kind].ratio if p.measures else np.nan for p in row] for row in self.points]
        )

    def determinants(self) -> np.ndarray:
        return np.array(
            [
                [np.nan if p.determinant is None else p.determinant for p in row]
                for row in self.points
            ]
        )

    def sign_changes(self) -> list[tuple[tuple[int, int], tuple[int, int]]]:
        """Neighbouring grid points between which det(J_passive) changes sign: a type II
        singular curve passes between them."""
        d = self.determinants()
        out = []
        for i in range(d.shape[0]):
            for j in range(d.shape[1]):
                for di, dj in ((1, 0), (0, 1)):
                    a, b = i + di, j + dj
                    if a < d.shape[0] and b < d.shape[1] and d[i, j] * d[a, b] < 0.0:
                        out.append(((i, j), (a, b)))
        return out


def scan_inputs(
    mechanism: ModelLike,
    motors: tuple[int, int],
    axes: tuple[Sequence[float], Sequence[float]],
    base: Sequence[float] | None = None,
    platform: str | None = None,
) -> GridScan:
    """Measures over the grid axes[0] x axes[1] of two motors (indices into the
    mechanism's motors; the axes' values in rad, or m for prismatic motors), the others
    at ``base`` (every motor's value, same units; default: their home values). Rows are
    swept back and forth so that each solve starts from a neighbour."""
    cl = closed_loop_of(mechanism)
    n = len(cl.actuation.motors)
    integral = all(isinstance(m, (int, np.integer)) and not isinstance(m, bool) for m in motors)
    if (
        len(motors) != 2
        or not integral
        or len(set(motors)) != 2
        or not all(0 <= m < n for m in motors)
    ):
        raise ParameterError(f"motors must be two distinct indices in 0..{n - 1}, got {motors!r}")
    a0 = np.asarray(axes[0], dtype=float)
    a1 = np.asarray(axes[1], dtype=float)
    values = motor_values(cl, cl.q0) if base is None else np.asarray(base, float).copy()
    if values.shape != (n,):
        raise ParameterError(f"base must hold {n} motor values, got {values.shape}")
    choice = choose_platform(cl, platform)
    expected = generic_ranks(cl, platform)
    q = cl.q0
    rows: list[tuple[ScanPoint, ...]] = []
    for i, x in enumerate(a0):
        row: dict[int, ScanPoint] = {}
        order = range(a1.size) if i % 2 == 0 else range(a1.size - 1, -1, -1)
        for j in order:
            m = values.copy()
            m[motors[0]], m[motors[1]] = x, a1[j]
            p = _point(cl, m, q, choice.frame_id, expected)
            row[j] = p
            if p.converged:
                q = p.q
        rows.append(tuple(row[j] for j in range(a1.size)))
    return GridScan((int(motors[0]), int(motors[1])), (a0, a1), tuple(rows))
