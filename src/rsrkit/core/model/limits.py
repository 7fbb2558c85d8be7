"""Joint limits of a closed-loop model, and the revolutes that wrap modulo 2 pi.

The full-turn rule, in one place: a passive revolute whose range spans at least
2 pi - [`FULL_TURN_TOLERANCE`][rsrkit.limits.FULL_TURN_TOLERANCE] ([`spans_full_turn`][])
is solved modulo 2 pi. Its range is no limit (no limits check looks at it, so a valid pose
is never refused for its representative); it only chooses the representative
([`wrap`][]): a value within [lower, upper] is kept, one below is brought up into
[lower, lower + 2 pi), one above down into [upper - 2 pi, upper). So a returned angle lies
within [lower - gap, upper + gap], gap = 2 pi - span (0 for a span of 2 pi or more, at
most the tolerance for a CAD-rounded +-3.14159). The native engine applies the same rule
(fk_engine.hpp's wrap).

A ball joint (Pinocchio's spherical joint) may carry a cone: the largest rotation angle of
its quaternion (MuJoCo's ``range="0 theta"`` of a limited ``ball``), held in the model's
position limits by the one convention of [`set_ball_cone`][] and read back by
[`ball_cone`][]. Its row in [`JointLimits`][] is the quaternion's w coordinate
[cos(theta / 2), 1]; the Python checks ([`within_limits`][], [`worst_limit`][]) compare the
ball's angle 2 atan2(|(x, y, z)|, |w|) (MuJoCo's) with theta, up to the slack [rad]. The
native engine checks that row as a box (w >= cos(theta / 2) - slack): the same test for a
quaternion with w >= 0, stricter for one with w < 0 (the same rotation as -q), which it
then counts as outside and, where limits are respected, hands back to the Python path."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ...limits import FULL_TURN_TOLERANCE, LIMIT_TOLERANCE
from ..loops import Actuation, JointCoupling

if TYPE_CHECKING:
    from .closed_loop import ClosedLoopModel

__all__ = [
    "FullTurns",
    "JointLimits",
    "ball_angle",
    "ball_cone",
    "full_turns",
    "joint_limits",
    "limit_violation",
    "reduced",
    "set_ball_cone",
    "spans_full_turn",
    "within_limits",
    "worst_limit",
    "wrap",
    "wrap_velocity",
]


@dataclass(frozen=True)
class JointLimits:
    """The one-dof joints whose URDF gives a finite range that limits the pose (every
    one but the full turns, whose range only chooses a representative), and the ball
    joints with a cone ([`ball_cone`][]).

    Attributes:
        q: their q indices (int array): a ball's is its quaternion's w coordinate.
        lower, upper: their ranges [rad or m]; a ball's: [cos(theta / 2), 1].
        cone_rows: the rows of q that are balls' cones (int array).
        cone_angle: each one's largest rotation angle theta [rad].
    """

    q: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    cone_rows: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    cone_angle: np.ndarray = field(default_factory=lambda: np.zeros(0))


@dataclass(frozen=True)
class FullTurns:
    """Passive revolutes whose range spans a full turn ([`spans_full_turn`][]: their
    angle only matters modulo 2 pi; motors and coupled joints keep their values: their
    rows are linear in q).

    Attributes:
        q, v: their q and v indices (int arrays).
        lower: the lower end of each range [rad].
    """

    q: np.ndarray
    v: np.ndarray
    lower: np.ndarray


def spans_full_turn(lower: float, upper: float) -> bool:
    """True when a revolute's range [lower, upper] [rad] spans a full turn, up to
    [`FULL_TURN_TOLERANCE`][rsrkit.limits.FULL_TURN_TOLERANCE]: the one test of the
    full-turn rule."""
    return (
        math.isfinite(lower)
        and math.isfinite(upper)
        and upper - lower >= 2.0 * math.pi - FULL_TURN_TOLERANCE
    )


def _spherical(joint) -> bool:
    return joint.nq == 4 and joint.nv == 3 and "Spherical" in joint.shortname()


def set_ball_cone(model: pin.Model, joint_id: int, angle: float) -> None:
    """Hold in ``model``'s position limits that ball joint ``joint_id`` rotates by at most
    ``angle`` [rad, 0 <= angle < pi]: its quaternion's (x, y, z, w) limits become the box
    of the quaternions with w >= 0 within the cone, [-s, s]^3 x [c, 1] (s = sin(angle / 2),
    c = cos(angle / 2)), which [`ball_cone`][] reads back. Pinocchio itself does not use a
    spherical joint's limits (its random configurations ignore them)."""
    joint = model.joints[joint_id]
    if not _spherical(joint):
        raise ValueError(f"joint {model.names[joint_id]!r} is a {joint.shortname()}, not a ball")
    if not 0.0 <= angle < math.pi:
        raise ValueError(f"a ball's cone angle must lie in [0, pi), got {angle!r}")
    s, c = math.sin(0.5 * angle), math.cos(0.5 * angle)
    lower, upper = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    i = joint.idx_q
    lower[i : i + 4] = (-s, -s, -s, c)
    upper[i : i + 4] = (s, s, s, 1.0)
    model.lowerPositionLimit, model.upperPositionLimit = lower, upper


def ball_cone(model: pin.Model, joint) -> float | None:
    """The cone angle [rad] of ball joint ``joint`` (a joint model of ``model``) that
    [`set_ball_cone`][] wrote in its limits, or None (not a ball, or Pinocchio's own
    limits: no cone)."""
    if not _spherical(joint):
        return None
    i = joint.idx_q
    lo = model.lowerPositionLimit[i : i + 4]
    hi = model.upperPositionLimit[i : i + 4]
    s, c = float(hi[0]), float(lo[3])
    if not (0.0 <= s < 1.0 and 0.0 < c <= 1.0 and hi[3] == 1.0):
        return None
    if not (hi[1] == hi[2] == s and lo[0] == lo[1] == lo[2] == -s):
        return None
    return 2.0 * math.atan2(s, c)


def ball_angle(q: np.ndarray, w_index: int) -> float:
    """The rotation angle [rad, in [0, pi]] of the ball whose quaternion's w coordinate is
    ``q[w_index]`` (Pinocchio's order x, y, z, w): 2 atan2(|(x, y, z)|, |w|), MuJoCo's
    angle of a ball (q and -q are the same rotation)."""
    xyz = q[w_index - 3 : w_index]
    return 2.0 * math.atan2(math.sqrt(float(xyz @ xyz)), abs(float(q[w_index])))


def joint_limits(model: pin.Model, turns: FullTurns | None = None) -> JointLimits:
    """The finite ranges of ``model``'s one-dof joints, but those of ``turns``, and the
    cones of its ball joints ([`ball_cone`][])."""
    idx, lo, hi, rows, angles = [], [], [], [], []
    skip = set() if turns is None else {int(i) for i in turns.q}
    for joint in model.joints[1:]:
        if joint.nq == 1 and joint.idx_q not in skip:
            a = model.lowerPositionLimit[joint.idx_q]
            b = model.upperPositionLimit[joint.idx_q]
            if a < b and math.isfinite(a) and math.isfinite(b):
                idx.append(joint.idx_q)
                lo.append(a)
                hi.append(b)
        elif (angle := ball_cone(model, joint)) is not None:
            rows.append(len(idx))
            angles.append(angle)
            idx.append(joint.idx_q + 3)
            lo.append(math.cos(0.5 * angle))
            hi.append(1.0)
    return JointLimits(
        np.array(idx, dtype=int),
        np.array(lo),
        np.array(hi),
        np.array(rows, dtype=int),
        np.array(angles),
    )


def full_turns(
    model: pin.Model, actuation: Actuation, couplings: Sequence[JointCoupling]
) -> FullTurns:
    """The passive full-turn revolutes of ``model``."""
    iq, iv, lo = [], [], []
    kept = set(actuation.idx_q)
    for c in couplings:
        kept |= {c.follower_q, c.leader_q}
    for joint in model.joints[1:]:
        kind = joint.shortname()
        if joint.nq != 1 or "Prismatic" in kind or kind.startswith("JointModelP"):
            continue
        if joint.idx_q in kept:
            continue
        a = model.lowerPositionLimit[joint.idx_q]
        b = model.upperPositionLimit[joint.idx_q]
        if spans_full_turn(a, b):
            iq.append(joint.idx_q)
            iv.append(joint.idx_v)
            lo.append(a)
    return FullTurns(np.array(iq, dtype=int), np.array(iv, dtype=int), np.array(lo))


def reduced(angles: np.ndarray, lower: np.ndarray) -> np.ndarray:
    """Angles [rad] brought into [lower, lower + 2 pi) modulo 2 pi, exactly: through their
    sine and cosine (whose argument reduction is exact), not by subtracting a float 2 pi
    times the number of turns, which is off by about 2e-16 rad per turn."""
    angle = np.arctan2(np.sin(angles), np.cos(angles))
    return lower + np.mod(angle - lower, 2.0 * math.pi)


def wrap_velocity(cl: ClosedLoopModel, dv: np.ndarray) -> np.ndarray:
    """A tangent-space difference with full-turn revolutes' entries in (-pi, pi]."""
    iv = cl.full_turns.v
    if iv.size == 0:
        return dv
    out = np.array(dv, dtype=float)
    out[iv] = np.angle(np.exp(1j * out[iv]))
    return out


def wrap(cl: ClosedLoopModel, q: np.ndarray) -> np.ndarray:
    """q with every full-turn revolute that left its range [lower, upper] brought back
    by whole turns (the same pose: its angle only matters modulo 2 pi): one below into
    [lower, lower + 2 pi), one above into [upper - 2 pi, upper). Values inside their range
    are left untouched; a range short of 2 pi by a CAD rounding leaves the value within
    that gap of its range (the module's rule)."""
    turns = cl.full_turns
    idx, lo = turns.q, turns.lower
    if idx.size == 0:
        return q
    values = q[idx]
    hi = cl.model.upperPositionLimit[idx]
    below, above = values < lo, values > hi
    if not (below.any() or above.any()):
        return q
    out = np.array(q, dtype=float)
    out[idx[below]] = reduced(values[below], lo[below])
    top = reduced(values[above], hi[above] - 2.0 * math.pi)
    out[idx[above]] = np.where(top >= hi[above], top - 2.0 * math.pi, top)
    return out


def _excess(limits: JointLimits, q: np.ndarray) -> np.ndarray:
    """How far each row of ``limits`` lies outside its range at q [rad or m] (<= 0 within;
    NaN for a NaN value): a ball's cone row, by how far its angle exceeds the cone's."""
    values = q[limits.q]
    excess = np.maximum(limits.lower - values, values - limits.upper)
    for row, angle in zip(limits.cone_rows, limits.cone_angle, strict=True):
        excess[row] = ball_angle(q, int(limits.q[row])) - angle
    return excess


def within_limits(cl: ClosedLoopModel, q: np.ndarray, slack: float = LIMIT_TOLERANCE) -> bool:
    """Every one-dof joint within its URDF range, and every ball with a cone within it
    (its angle at most the cone's), up to ``slack`` [rad or m], at q."""
    limits = cl.joint_limits
    if limits.cone_rows.size == 0:
        values = q[limits.q]
        return bool(
            (values >= limits.lower - slack).all() and (values <= limits.upper + slack).all()
        )
    return bool((_excess(limits, q) <= slack).all())


def limit_violation(cl: ClosedLoopModel, q: np.ndarray) -> str:
    """The joint furthest outside its limits at q, as text ('' when none is)."""
    worst = _worst(cl, q)
    if worst is None:
        return ""
    (joint, value, lo, hi), cone = worst
    if cone:
        return (
            f"ball joint {joint} is rotated by {value:.6g} rad, outside its cone of "
            f"{hi:.6g} rad by {value - hi:.3g} (tolerance {LIMIT_TOLERANCE:g})"
        )
    excess = max(lo - value, value - hi)
    return (
        f"joint {joint} = {value:.6g} is outside its limits [{lo:.6g}, {hi:.6g}] by "
        f"{excess:.3g} (tolerance {LIMIT_TOLERANCE:g})"
    )


def worst_limit(cl: ClosedLoopModel, q: np.ndarray) -> tuple[str, float, float, float] | None:
    """(joint, value, lower, upper) of the joint furthest outside its limits at q beyond
    [`rsrkit.limits.LIMIT_TOLERANCE`][] [rad or m], or None when every joint is within:
    for a ball outside its cone, (joint, its angle, 0, the cone's angle) [rad]."""
    worst = _worst(cl, q)
    return None if worst is None else worst[0]


def _worst(
    cl: ClosedLoopModel, q: np.ndarray
) -> tuple[tuple[str, float, float, float], bool] | None:
    """[`worst_limit`][]'s answer and whether it is a ball's cone."""
    limits = cl.joint_limits
    idx = limits.q
    if idx.size == 0:
        return None
    excess = _excess(limits, q)
    k = int(np.argmax(excess))
    if not excess[k] > LIMIT_TOLERANCE:
        return None
    model = cl.model
    cone = limits.cone_rows.size > 0 and k in limits.cone_rows
    width, start = (4, idx[k] - 3) if cone else (1, idx[k])
    joint = next(
        n
        for j, n in zip(model.joints[1:], list(model.names)[1:], strict=True)
        if j.idx_q == start and j.nq == width
    )
    if cone:
        angle = float(limits.cone_angle[int(np.flatnonzero(limits.cone_rows == k)[0])])
        return (joint, ball_angle(q, int(idx[k])), 0.0, angle), True
    return (joint, float(q[idx[k]]), float(limits.lower[k]), float(limits.upper[k])), False
