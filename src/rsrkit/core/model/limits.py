"""Joint limits of a closed-loop model, and the revolutes that wrap modulo 2 pi.

The full-turn rule, in one place: a passive revolute whose range spans at least
2 pi - [`FULL_TURN_TOLERANCE`][rsrkit.limits.FULL_TURN_TOLERANCE] ([`spans_full_turn`][])
is solved modulo 2 pi. Its range is no limit (no limits check looks at it, so a valid pose
is never refused for its representative); it only chooses the representative
([`wrap`][]): a value within [lower, upper] is kept, one below is brought up into
[lower, lower + 2 pi), one above down into [upper - 2 pi, upper). So a returned angle lies
within [lower - gap, upper + gap], gap = 2 pi - span (0 for a span of 2 pi or more, at
most the tolerance for a CAD-rounded +-3.14159). The native engine applies the same rule
(fk_engine.hpp's wrap)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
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
    "full_turns",
    "joint_limits",
    "limit_violation",
    "reduced",
    "spans_full_turn",
    "within_limits",
    "worst_limit",
    "wrap",
    "wrap_velocity",
]


@dataclass(frozen=True)
class JointLimits:
    """The one-dof joints whose URDF gives a finite range that limits the pose (every
    one but the full turns, whose range only chooses a representative).

    Attributes:
        q: their q indices (int array).
        lower, upper: their ranges [rad or m].
    """

    q: np.ndarray
    lower: np.ndarray
    upper: np.ndarray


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


def joint_limits(model: pin.Model, turns: FullTurns | None = None) -> JointLimits:
    """The finite ranges of ``model``'s one-dof joints, but those of ``turns``."""
    idx, lo, hi = [], [], []
    skip = set() if turns is None else {int(i) for i in turns.q}
    for joint in model.joints[1:]:
        if joint.nq == 1 and joint.idx_q not in skip:
            a = model.lowerPositionLimit[joint.idx_q]
            b = model.upperPositionLimit[joint.idx_q]
            if a < b and math.isfinite(a) and math.isfinite(b):
                idx.append(joint.idx_q)
                lo.append(a)
                hi.append(b)
    return JointLimits(np.array(idx, dtype=int), np.array(lo), np.array(hi))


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


def within_limits(cl: ClosedLoopModel, q: np.ndarray, slack: float = LIMIT_TOLERANCE) -> bool:
    """Every one-dof joint within its URDF range (up to ``slack``) at q."""
    limits = cl.joint_limits
    values = q[limits.q]
    return bool((values >= limits.lower - slack).all() and (values <= limits.upper + slack).all())


def limit_violation(cl: ClosedLoopModel, q: np.ndarray) -> str:
    """The joint furthest outside its limits at q, as text ('' when none is)."""
    worst = worst_limit(cl, q)
    if worst is None:
        return ""
    joint, value, lo, hi = worst
    excess = max(lo - value, value - hi)
    return (
        f"joint {joint} = {value:.6g} is outside its limits [{lo:.6g}, {hi:.6g}] by "
        f"{excess:.3g} (tolerance {LIMIT_TOLERANCE:g})"
    )


def worst_limit(cl: ClosedLoopModel, q: np.ndarray) -> tuple[str, float, float, float] | None:
    """(joint, value, lower, upper) of the one-dof joint furthest outside its limits at
    q beyond [`rsrkit.limits.LIMIT_TOLERANCE`][] [rad or m], or None when every joint
    is within."""
    limits = cl.joint_limits
    idx, lo, hi = limits.q, limits.lower, limits.upper
    if idx.size == 0:
        return None
    values = q[idx]
    excess = np.maximum(lo - values, values - hi)
    k = int(np.argmax(excess))
    if not excess[k] > LIMIT_TOLERANCE:
        return None
    model = cl.model
    joint = next(
        n
        for j, n in zip(model.joints[1:], list(model.names)[1:], strict=True)
        if j.idx_q == idx[k] and j.nq == 1
    )
    return joint, float(values[k]), float(lo[k]), float(hi[k])
