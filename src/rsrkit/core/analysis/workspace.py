"""The reachable workspace of one frame of any closed-loop mechanism, by sampling.

Motor values are drawn uniformly within the limits of the motors that can move the frame
(motors without limits: home +- pi rad, or +- the mechanism's size for prismatic
motors); the others (another leg's: no loop joins them to the frame's chain) stay at
home, so that a failure of a part the frame does not hang on never counts against its
reach. The samples are put in a space-filling
order (a Morton / Z-order curve over the motor box), and solved by numerical forward
kinematics, each solve warm-started from the previous sample (from home again after a
failure). The frame's origins of the samples that close (in the designed assembly mode
where the mechanism has one, within the joint limits) form the reachable cloud: what
the loops allow, collisions between the links not checked (a family's own sweep may
check them). A sample that does not close counts under its error's class, with
`` on the path`` when the error's configuration is not at the sample's motors: the
straight motor path from the start (home after a failure) stopped there, and no closed
configuration was found at the sample itself (for Cassie: the continuation stopped where the
reciprocal condition of its knee-spring loops falls below the threshold, and a plain
Gauss-Newton from six starts closes none of the samples tested within the limits).

Its size is the convex hull of the cloud (scipy's Qhull) in the dimension the cloud
spans (a planar robot's cloud is measured as an area): an upper estimate of a
non-convex workspace, and a lower one of what more samples would find.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..._progress import bar
from ..._validate import integer
from ...errors import RsrkitError, SingularityError
from ...limits import MAX_WORKSPACE_SAMPLES
from ..model.closed_loop import ModelLike, closed_loop_of
from ..model.configuration import check_frames
from ..model.motors import motor_difference, motor_values
from ..solve.forward import forward_kinematics
from ..solve.options import FKOptions
from ..solve.structure import home_analysis
from .end_effector import choose_platform

__all__ = [
    "NEAR_SINGULAR_FACTOR",
    "ON_THE_PATH",
    "ReachableCloud",
    "morton_order",
    "motor_box",
    "motor_samples",
    "moving_motors",
    "reachable_cloud",
]

#: Relative spread below which a cloud direction counts as flat (planar robots).
_FLAT = 1e-9
_MORTON_BITS = 10
#: A home whose passive block's reciprocal condition is within this factor of the model's
#: singularity threshold sits near a singular position: the cloud then gets a note (the
#: fraction reached is the part of the box joined to home by regular motor paths).
NEAR_SINGULAR_FACTOR = 100.0
#: Suffix of a failure key whose error stopped on the motor path, not at the sample.
ON_THE_PATH = " on the path"


@dataclass(frozen=True, eq=False)
class ReachableCloud:
    """Where a frame of a mechanism goes as its motors range over their limits.

    Attributes:
        mechanism: the mechanism's name.
        frame: the frame whose origin is sampled.
        samples: motor samples tried.
        motors: (n, motors) the samples that closed [rad or m].
        points: (n, 3) the frame's origin at each of them [m, world].
        failures: reason -> number of samples that did not close: the error's class,
            with ``" on the path"`` when it stopped short of the sample's motors.
        dimension: the dimension the cloud spans (0..3).
        measure: convex-hull size of the cloud in that dimension [m^dimension]; None for
            fewer than dimension + 1 points.
        bounds: ((3,), (3,)) lowest and highest coordinates [m].
        elapsed: wall time [s].
        refused: (k, motors) the samples that did not close [rad or m], in sample order.
        seconds: outcome (``"reached"`` or a failure key) -> wall time its samples took [s].
        held: names of the motors held at home (they cannot move the frame).
        notes: what the numbers do not say by themselves, as sentences.
    """

    mechanism: str
    frame: str
    samples: int
    motors: np.ndarray
    points: np.ndarray
    failures: dict[str, int]
    dimension: int
    measure: float | None
    bounds: tuple[np.ndarray, np.ndarray]
    elapsed: float
    refused: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    seconds: dict[str, float] = field(default_factory=dict)
    held: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()

    @property
    def reached(self) -> int:
        return int(self.points.shape[0])

    def to_json(self) -> dict:
        """A JSON-ready dict (SI units)."""
        units = {0: "", 1: "m", 2: "m^2", 3: "m^3"}
        return {
            "mechanism": self.mechanism,
            "frame": self.frame,
            "samples": self.samples,
            "reached": self.reached,
            "reachable_fraction": self.reached / self.samples,
            "failures": dict(self.failures),
            "dimension": self.dimension,
            "measure": self.measure,
            "measure_unit": units[self.dimension],
            "bounds": [[float(v) for v in self.bounds[0]], [float(v) for v in self.bounds[1]]],
            "elapsed": self.elapsed,
            "seconds": dict(self.seconds),
            "held": list(self.held),
            "notes": list(self.notes),
        }


def motor_box(mechanism: ModelLike) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) of the sampled motor values [rad or m] (module docstring)."""
    cl = closed_loop_of(mechanism)
    lo, hi, limited = cl.motors.lower, cl.motors.upper, cl.motors.limited
    home = motor_values(cl, cl.q0)
    span = np.where(np.asarray(cl.motors.units) == 1.0, math.pi, cl.scale)
    return np.where(limited, lo, home - span), np.where(limited, hi, home + span)


def moving_motors(mechanism: ModelLike, frame: str) -> np.ndarray:
    """(motors,) bool: the motors that can move ``frame``: those joined to a joint of the
    frame's chain through the loops and couplings (a loop joins the joints that move one of
    its anchors but not the other, a coupling its two joints; the structure, not numbers)."""
    cl = closed_loop_of(mechanism)
    model = cl.model
    moves = model.sparsity_pattern_vector
    parent = list(range(cl.nv))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    def join(columns: np.ndarray) -> None:
        for j in columns[1:]:
            a, b = root(int(columns[0])), root(int(j))
            parent[max(a, b)] = min(a, b)

    for c in cl.closures:
        join(
            np.flatnonzero(np.asarray(moves[c.joint_a], bool) ^ np.asarray(moves[c.joint_b], bool))
        )
    for k in cl.couplings:
        join(np.array([k.follower_v, k.leader_v]))
    chain = np.flatnonzero(
        np.asarray(moves[model.frames[model.getFrameId(frame)].parentJoint], bool)
    )
    roots = {root(int(v)) for v in chain}
    return np.array([root(int(v)) in roots for v in cl.motors.v], dtype=bool)


def morton_order(unit: np.ndarray) -> np.ndarray:
    """Indices that put points of the unit box (n, d) along a Z-order curve."""
    n, d = unit.shape
    bits = max(1, min(_MORTON_BITS, 60 // max(d, 1)))
    cells = np.clip((unit * (1 << bits)).astype(np.int64), 0, (1 << bits) - 1)
    code = np.zeros(n, dtype=np.int64)
    for b in range(bits):
        for k in range(d):
            code |= ((cells[:, k] >> b) & 1) << (b * d + k)
    return np.argsort(code, kind="stable")


def _hull(points: np.ndarray) -> tuple[int, float | None]:
    """(dimension, hull measure) of a cloud (module docstring)."""
    if points.shape[0] == 0:
        return 0, None
    centred = points - points.mean(axis=0)
    _, sigma, vt = np.linalg.svd(centred, full_matrices=False)
    scale = max(float(sigma[0]), 1e-300) if sigma.size else 1.0
    dim = int(np.sum(sigma > _FLAT * scale)) if sigma.size and sigma[0] > 0 else 0
    if dim <= 1:
        length = float(np.ptp(centred @ vt[0])) if dim == 1 else None
        return dim, length
    if points.shape[0] <= dim:
        return dim, None
    from scipy.spatial import ConvexHull, QhullError

    try:
        return dim, float(ConvexHull(centred @ vt[:dim].T).volume)
    except QhullError:  # pragma: no cover - degenerate after all
        return dim, None


def motor_samples(mechanism: ModelLike, frame: str, samples: int, seed: int) -> np.ndarray:
    """(samples, motors) motor values of a sweep for ``frame``, in the order it solves
    them: the motors that move the frame ([`moving_motors`][]) uniform in their box
    ([`motor_box`][], seeded by ``seed``), in Morton order (neighbours in turn); the others
    held at home [rad, or m for prismatic motors]."""
    cl = closed_loop_of(mechanism)
    lo, hi = motor_box(cl)
    moving = moving_motors(cl, frame)
    unit = np.random.default_rng(seed).random((samples, int(moving.sum())))
    unit = unit[morton_order(unit)]
    values = np.tile(motor_values(cl, cl.q0), (samples, 1))
    values[:, moving] = lo[moving] + unit * (hi[moving] - lo[moving])
    return values


def reachable_cloud(
    mechanism: ModelLike,
    frame: str | None = None,
    samples: int = 2000,
    *,
    seed: int = 0,
    progress: bool | None = None,
) -> ReachableCloud:
    """Sample the motors and collect where ``frame`` goes (module docstring).

    Args:
        mechanism: any loaded mechanism (or its closed-loop model).
        frame: frame name (default: the mechanism's platform, by the rule of every
            analysis: [`choose_platform`][rsrkit.core.analysis.end_effector.choose_platform]).
        samples: motor samples, 1..MAX_WORKSPACE_SAMPLES.
        seed: random seed (>= 0).
        progress: tqdm bar; None shows one on a terminal for more than 500 samples.
    """
    cl = closed_loop_of(mechanism)
    samples = integer(samples, "samples", low=1, high=MAX_WORKSPACE_SAMPLES)
    seed = integer(seed, "seed", low=0, high=2**63 - 1)
    if frame is None:  # the platform of every analysis (end_effector.choose_platform)
        frame = choose_platform(cl).name
    (frame,) = check_frames(cl, [frame])
    tick = time.perf_counter()
    moving = moving_motors(cl, frame)
    values = motor_samples(cl, frame, samples, seed)
    reached, points, refused = [], [], []
    failures: dict[str, int] = {}  # error class name (" on the path") -> count
    seconds: dict[str, float] = {}
    stops: list[float] = []  # reciprocal conditions where motor paths stopped singular
    previous = None
    for motors in _progress(values, progress, f"{cl.name} workspace"):
        options = FKOptions(q0=previous or cl.q0, frames=[frame])
        start = time.perf_counter()
        try:
            sol = forward_kinematics(cl, motors, options, cl.family.solution)
        except RsrkitError as exc:
            key = _failure_key(cl, exc, motors)
            failures[key] = failures.get(key, 0) + 1
            seconds[key] = seconds.get(key, 0.0) + time.perf_counter() - start
            if isinstance(exc, SingularityError) and key.endswith(ON_THE_PATH):
                stops.append(float(exc.measure))
            refused.append(motors)
            previous = None
            continue
        seconds["reached"] = seconds.get("reached", 0.0) + time.perf_counter() - start
        previous = sol
        reached.append(sol.motors)
        points.append(sol.frames[frame].translation.copy())
    pts = np.array(points).reshape(-1, 3)
    dim, measure = _hull(pts)
    bounds = (pts.min(axis=0), pts.max(axis=0)) if pts.size else (np.zeros(3), np.zeros(3))
    return ReachableCloud(
        mechanism=cl.name,
        frame=frame,
        samples=samples,
        motors=np.array(reached).reshape(-1, values.shape[1]),
        points=pts,
        failures=failures,
        dimension=dim,
        measure=measure,
        bounds=bounds,
        elapsed=time.perf_counter() - tick,
        refused=np.array(refused).reshape(-1, values.shape[1]),
        seconds=seconds,
        held=tuple(n for n, m in zip(cl.motors.names, moving, strict=True) if not m),
        notes=_notes(cl, samples, failures, stops),
    )


def _failure_key(cl, exc: RsrkitError, motors: np.ndarray) -> str:
    """The failure key of a sample (module docstring): the error's class, `` on the
    path`` when the configuration it carries holds other motor values than the sample's
    (a continuation that stopped on the way)."""
    key = type(exc).__name__
    q = getattr(exc, "q", None)
    if q is None:
        return key
    off = np.abs(motor_difference(cl, motor_values(cl, np.asarray(q)) - motors)) / cl.motors.units
    return key + ON_THE_PATH if off.size and float(off.max()) > 1e-9 else key


def _notes(cl, samples: int, failures: dict[str, int], stops: list[float]) -> tuple[str, ...]:
    """Sentences for what the counts alone mislead about (a home near a singularity)."""
    threshold = float(cl.singular_rcond)
    rcond = float(home_analysis(cl).rcond)
    if not rcond < NEAR_SINGULAR_FACTOR * threshold:
        return ()
    stopped = failures.get(SingularityError.__name__ + ON_THE_PATH, 0)
    note = (
        f"{cl.name} sits near a singular position: its passive block's reciprocal "
        f"condition is {rcond:.2e} at home, {rcond / threshold:.3g} times its singularity "
        f"threshold {threshold:g}"
    )
    if stopped:
        note += (
            f"; {stopped} of the {samples} samples were not reached because the motor path "
            f"from the start stopped at a singularity (reciprocal condition {min(stops):.2e} to "
            f"{max(stops):.2e}) and no closed configuration was found at the sample: the "
            "fraction reached is the part of the motor box joined to home by regular "
            "straight motor paths, not the robot's workspace"
        )
    return (note,)


def _progress(values: np.ndarray, progress: bool | None, label: str):
    return bar(values, progress=progress, long=values.shape[0] > 500, desc=label, unit="sample")
