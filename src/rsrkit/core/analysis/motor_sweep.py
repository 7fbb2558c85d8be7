"""A closed motion of any mechanism: every motor swings around its home value, and the
loops are closed along the way.

Motor k follows ``home_k + a_k sin(s + 2 pi k / m)``, s in [0, 2 pi] (m motors), so the
path is closed (an animation loops without a jump) and all motors move at once. The
amplitude a_k is ``fraction`` of the room between home and the nearer limit (limited
motors) or ``default`` (0.2 rad, or 0.1 of the mechanism's size for prismatic motors).
Forward kinematics is warm-started from the previous sample.
"""

from __future__ import annotations

import math

import numpy as np

from ..._validate import integer
from ...errors import ConvergenceError, RsrkitError
from ...limits import MAX_PLOT_FRAMES
from ..model.closed_loop import ModelLike, closed_loop_of
from ..model.motors import motor_values, motor_vector
from ..solve.forward import ForwardSolution, forward_kinematics
from ..solve.options import FKOptions

__all__ = ["SWEEP_FRACTION", "follow", "followed_sweep", "motor_sweep"]

#: Share of the room between home and the nearer motor limit that the sweep uses.
SWEEP_FRACTION = 0.3
_UNLIMITED_ANGLE = 0.2  # [rad]
_UNLIMITED_LENGTH = 0.1  # [share of the mechanism's size]


def motor_sweep(
    mechanism: ModelLike,
    frames: int = 121,
    fraction: float = SWEEP_FRACTION,
    centre: np.ndarray | None = None,
    scale: float = 1.0,
) -> np.ndarray:
    """(frames, motors) motor values [rad or m] of the closed sweep (module docstring),
    every amplitude multiplied by ``scale``."""
    cl = closed_loop_of(mechanism)
    frames = integer(frames, "frames", low=2, high=MAX_PLOT_FRAMES)
    home = motor_values(cl, cl.q0) if centre is None else motor_vector(cl, centre)
    lo, hi, limited = cl.motors.lower, cl.motors.upper, cl.motors.limited
    room = np.where(limited, np.minimum(home - lo, hi - home), np.inf)
    angle = np.asarray(cl.motors.units) == 1.0
    default = np.where(angle, _UNLIMITED_ANGLE, _UNLIMITED_LENGTH * cl.scale)
    amplitude = scale * np.where(np.isfinite(room), fraction * np.maximum(room, 0.0), default)
    m = home.size
    s = np.linspace(0.0, 2.0 * math.pi, frames)[:, None]
    phase = 2.0 * math.pi * np.arange(m)[None, :] / max(m, 1)
    return home[None, :] + amplitude[None, :] * np.sin(s + phase)


def follow(
    mechanism: ModelLike,
    motors: np.ndarray,
    frames: tuple[str, ...] | None = None,
) -> list[ForwardSolution]:
    """Forward kinematics along a motor path, each solve warm-started from the last.

    ``motors``: (samples, motors) values [rad, or m for prismatic motors], in the order
    of the mechanism's motors; ``frames``: the frames whose world placements each
    solution carries (default: the mechanism's end effectors).

    Raises:
        ConvergenceError: naming the sample where the path could not be followed.
    """
    cl = closed_loop_of(mechanism)
    out: list[ForwardSolution] = []
    previous = None
    for k, values in enumerate(np.asarray(motors, dtype=float)):
        options = FKOptions(q0=previous or cl.q0, frames=frames)
        try:
            sol = forward_kinematics(cl, values, options, cl.family.solution)
        except RsrkitError as exc:
            raise ConvergenceError(
                f"{cl.name}: the motion stops at sample {k + 1} of {len(motors)}: {exc}",
                math.inf,
                k,
            ) from None
        out.append(sol)
        previous = sol
    return out


def followed_sweep(
    mechanism: ModelLike,
    frames: int = 121,
    centre: np.ndarray | None = None,
    names: tuple[str, ...] | None = None,
    attempts: int = 4,
) -> tuple[np.ndarray, list[ForwardSolution], float]:
    """[`motor_sweep`][] closed by [`follow`][], its amplitude halved (up to
    ``attempts`` times) when the path leaves what forward kinematics can reach (the joint
    limits, the designed mode): (motors, solutions, amplitude scale used, 1 = full).

    Raises:
        ConvergenceError: even the smallest sweep could not be followed.
    """
    cl = closed_loop_of(mechanism)
    scale = 1.0
    for attempt in range(attempts + 1):
        motors = motor_sweep(cl, frames, centre=centre, scale=scale)
        try:
            return motors, follow(cl, motors, names), scale
        except ConvergenceError:
            if attempt == attempts:
                raise
            scale *= 0.5
    raise AssertionError("unreachable")
