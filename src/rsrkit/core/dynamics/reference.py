"""Motor references from samples: a C2 cubic spline through timed motor values, and the
motor values of a frame path solved by inverse kinematics along it.

The spline (scipy's not-a-knot ``CubicSpline``) passes through every sample and has
continuous velocity and acceleration, which the computed-torque controller of
:func:`rsrkit.core.dynamics.simulation.track` feeds forward. Outside [start, stop] it
holds the end values (zero velocity and acceleration), so the discrete feedforward's
one step beyond the end reads a defined value.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ...errors import ParameterError, RsrkitError, UnreachableError

if TYPE_CHECKING:
    from ..mechanism import Mechanism

__all__ = ["SplineReference", "frame_path_motors", "spline_reference"]


@dataclass(frozen=True, eq=False)
class SplineReference:
    """Motor values over time through samples (a :class:`MotorReference`).

    Attributes:
        time: (n,) sample times [s], strictly increasing.
        values: (n, motors) motor values there [rad or m].
        start, stop: first and last sample time [s].
    """

    time: np.ndarray
    values: np.ndarray
    start: float
    stop: float
    _spline: object

    def evaluate(self, times: np.ndarray, derivative: int = 0) -> np.ndarray:
        """(len(times), motors) values or their ``derivative``-th time derivative."""
        t = np.atleast_1d(np.asarray(times, dtype=float))
        inside = np.clip(t, self.start, self.stop)
        out = self._spline(inside, derivative)
        if derivative:
            out[(t < self.start) | (t > self.stop)] = 0.0
        return out


def spline_reference(time: Sequence[float], values: np.ndarray) -> SplineReference:
    """The C2 spline through motor samples (module docstring)."""
    from scipy.interpolate import CubicSpline

    t = np.asarray(time, dtype=float)
    v = np.asarray(values, dtype=float).reshape(t.size, -1)
    if t.size < 2 or np.any(np.diff(t) <= 0.0) or not np.all(np.isfinite(v)):
        raise ParameterError("a motor reference needs >= 2 finite samples at increasing times")
    spline = CubicSpline(t, v, axis=0, bc_type="not-a-knot" if t.size > 3 else "natural")
    return SplineReference(t, v, float(t[0]), float(t[-1]), spline)


def _target(row: np.ndarray) -> np.ndarray | pin.SE3:
    if row.size == 3:
        return row.copy()
    return pin.SE3(pin.exp3(row[3:]), row[:3].copy())


def frame_path_motors(
    mech: Mechanism,
    frame: str,
    time: np.ndarray,
    targets: np.ndarray,
    *,
    progress=None,
) -> np.ndarray:
    """Motor values [rad or m] that bring ``frame`` to each target (x, y, z [m], and
    optionally a rotation vector rx, ry, rz [rad]), by IK warm-started from the previous
    row (the first from home).

    Raises:
        UnreachableError: naming the first row (and time) the IK cannot reach.
    """
    (frame,) = mech.check_frames([frame])
    rows = np.asarray(targets, dtype=float)
    out = np.empty((rows.shape[0], len(mech.actuation.motors)))
    previous = mech.q0
    iterator = progress(range(rows.shape[0])) if progress is not None else range(rows.shape[0])
    for k in iterator:
        try:
            sol = mech.inverse_kinematics({frame: _target(rows[k])}, q0=previous)
        except RsrkitError as exc:
            raise UnreachableError(
                f"{mech.name}: the frame path leaves the reach of {frame} at row {k + 1} "
                f"(t = {time[k]:g} s, target {np.round(rows[k], 6).tolist()}): {exc}",
                getattr(exc, "shortfall", math.inf),
            ) from None
        out[k] = sol.motors
        previous = sol.forward
    return out
