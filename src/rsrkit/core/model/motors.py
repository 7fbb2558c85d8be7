"""The motor map of a closed-loop model and the checks of motor vectors.

Motor values are in ``name_mot`` order [rad, or m for prismatic motors]; a continuous
motor (unbounded revolute, two q entries cos, sin) is given as its angle.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..._validate import brief, real_array
from ...errors import LimitError, ParameterError
from ...limits import LIMIT_TOLERANCE, MAX_MAGNITUDE
from ..loops import Actuation

if TYPE_CHECKING:
    from .closed_loop import ClosedLoopModel

__all__ = [
    "MotorMap",
    "held_values",
    "motor_difference",
    "motor_map",
    "motor_values",
    "motor_vector",
]


@dataclass(frozen=True)
class MotorMap:
    """Where the motors sit in q and v, their units and their limits.

    Attributes:
        names: the motors (``name_mot``), in order.
        q: q indices of the motors' values (two per continuous motor: cos, sin).
        v: v indices of the motors.
        nq: q entries of each motor (1, or 2 for a continuous one).
        continuous: (motors,) True for continuous (unbounded, cos/sin) motors.
        units: (motors,) 1 for rotary motors, the model's scale for prismatic ones.
        lower, upper, limited: the URDF range of each motor, and which have one (joints
            without a range, read as [0, 0] or +-inf, and continuous joints have none).
        bound_lower, bound_upper: what motor values must respect: the URDF limits when
            the model respects limits, +-inf where a motor has none or limits are lifted.
    """

    names: tuple[str, ...]
    q: np.ndarray
    v: np.ndarray
    nq: tuple[int, ...]
    continuous: np.ndarray
    units: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    limited: np.ndarray
    bound_lower: np.ndarray
    bound_upper: np.ndarray


def motor_map(
    model: pin.Model, actuation: Actuation, scale: float, respect_limits: bool
) -> MotorMap:
    """The motor map of ``actuation`` in ``model`` (``scale`` [m]: the prismatic unit)."""
    nq = tuple(model.joints[model.getJointId(n)].nq for n in actuation.motors)
    q = np.array([i for i, n in zip(actuation.idx_q, nq, strict=True) for i in range(i, i + n)])
    units = []
    for name in actuation.motors:
        kind = model.joints[model.getJointId(name)].shortname()
        units.append(scale if "Prismatic" in kind or kind.startswith("JointModelP") else 1.0)
    lo, hi = [], []
    for n, iq in zip(nq, actuation.idx_q, strict=True):
        if n == 1:
            lo.append(model.lowerPositionLimit[iq])
            hi.append(model.upperPositionLimit[iq])
        else:
            lo.append(-np.inf)
            hi.append(np.inf)
    lower, upper = np.array(lo), np.array(hi)
    limited = (lower < upper) & np.isfinite(lower) & np.isfinite(upper)
    use = limited & respect_limits
    return MotorMap(
        names=tuple(actuation.motors),
        q=q.astype(int),
        v=np.asarray(actuation.idx_v, dtype=int),
        nq=nq,
        continuous=np.array([n == 2 for n in nq], dtype=bool),
        units=np.array(units),
        lower=lower,
        upper=upper,
        limited=limited,
        bound_lower=np.where(use, lower, -np.inf),
        bound_upper=np.where(use, upper, np.inf),
    )


def motor_values(cl: ClosedLoopModel, q: np.ndarray) -> np.ndarray:
    """Motor values [rad or m] at configuration q (angles for continuous motors)."""
    m = cl.motors
    if not m.continuous.any():
        return q[m.q]
    out, k = [], 0
    for n in m.nq:
        out.append(math.atan2(q[m.q[k + 1]], q[m.q[k]]) if n == 2 else q[m.q[k]])
        k += n
    return np.array(out)


def motor_difference(cl: ClosedLoopModel, difference: np.ndarray) -> np.ndarray:
    """Motor differences [rad or m], the continuous motors' wrapped into (-pi, pi]."""
    out = np.array(difference, dtype=float)
    continuous = cl.motors.continuous
    out[continuous] = np.angle(np.exp(1j * out[continuous]))
    return out


def held_values(cl: ClosedLoopModel, motors: np.ndarray) -> np.ndarray:
    """The q-level values the motors are held at (cos, sin for continuous ones)."""
    m = cl.motors
    if not m.continuous.any():
        return motors
    values = []
    for value, n in zip(motors, m.nq, strict=True):
        values += [math.cos(value), math.sin(value)] if n == 2 else [value]
    return np.array(values)


def motor_vector(cl: ClosedLoopModel, motors: object) -> np.ndarray:
    """``motors`` as a checked float array in ``name_mot`` order [rad or m], within the
    motor limits when the model respects them."""
    m = cl.motors
    names = m.names
    n = len(names)
    if isinstance(motors, (str, bytes, Mapping)):
        raise ParameterError(
            f"motors must be {n} numbers ({', '.join(names)}), got {brief(motors)}"
        )
    try:
        b = real_array(motors).reshape(-1)
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(
            f"motors must be {n} numbers ({', '.join(names)}) in rad or m, got {brief(motors)}"
        ) from None
    if b.size != n:
        raise ParameterError(
            f"{cl.name} has {n} motors ({', '.join(names)}); got {b.size} value(s)"
        )
    if not np.all(np.isfinite(b)):
        raise ParameterError(f"motor values must be finite, got {brief(b)}")
    bound = MAX_MAGNITUDE * m.units
    huge = np.abs(b) > bound
    if huge.any():
        k = int(np.flatnonzero(huge)[0])
        unit = "rad" if m.units[k] == 1.0 else "m"
        turn = " (give it modulo 2 pi)" if m.continuous[k] else ""
        raise ParameterError(
            f"motor {names[k]} = {float(b[k])!r} {unit} must lie within "
            f"+-{float(bound[k]):.6g} {unit}{turn}"
        )
    if not cl.respect_limits:  # solutions may leave the limits: so may the motors
        return b
    lo, hi, limited = m.lower, m.upper, m.limited
    slack = LIMIT_TOLERANCE * m.units
    bad = limited & ((b < lo - slack) | (b > hi + slack))
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        value = float(b[k])
        excess = max(lo[k] - value, value - hi[k])
        raise LimitError(
            f"motor {names[k]} = {value!r} is outside its limits [{lo[k]:.6g}, "
            f"{hi[k]:.6g}] by {excess:.3g} (tolerance {float(slack[k]):g}; load with "
            "respect_limits=False to lift the URDF limits)",
            names[k],
            k,
            value,
            float(lo[k]),
            float(hi[k]),
        )
    return np.clip(b, np.where(limited, lo, -np.inf), np.where(limited, hi, np.inf))
