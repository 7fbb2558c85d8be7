"""Paths of motor inputs, and the closed configurations along them.

The built-in sweep moves every layer's three inputs around a centre (the home input
by default) as

    beta_i(s) = centre_i + tilt cos(s - a_i) + heave sin(2 s),   s in [0, 2 pi],

with a_i the leg azimuths: the first term tilts the platform about an axis that turns
once around the vertical, the second raises and lowers it twice. The path is closed
(first and last samples coincide), so an animation of it loops without a jump. An
uncoupled stack's upper layers get the same inputs as the bottom one.

:func:`close_at_inputs` is the one place that closes the loops for given inputs;
:func:`closed_configurations` follows a path with it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from .closure import ClosureResult
from .errors import ConvergenceError, ParameterError
from .layout import LEG_AZIMUTHS
from .mechanism import Mechanism

#: Built-in sweep: input amplitudes of the tilt circle and of the heave [rad].
SWEEP_TILT = math.radians(6.0)
SWEEP_HEAVE = math.radians(8.0)
SWEEP_FRAMES = 121
#: Closure tolerance along a path [m].
PATH_TOLERANCE = 1e-12
#: Largest input change [rad] between two warm-started solves when approaching the
#: first sample of a path from the start configuration.
APPROACH_STEP = 0.1


def home_inputs(mech: Mechanism) -> np.ndarray:
    """Motor values [rad] of the home configuration, in ``mech.actuation.motors`` order."""
    return np.array(mech.q_home[list(mech.actuation.idx_q)], dtype=float)


def motor_inputs(
    mech: Mechanism, beta: Sequence[float], beta2: Sequence[float] | None = None
) -> np.ndarray:
    """The motor vector [rad] from the bottom layer's ``beta`` (and ``beta2`` for the
    upper layer of an uncoupled double); a coupled stack takes three values."""
    values = [float(b) for b in beta] + ([float(b) for b in beta2] if beta2 is not None else [])
    n = len(mech.actuation.motors)
    if len(values) != n:
        hint = " (give beta2 for the upper layer)" if beta2 is None and 2 * len(values) == n else ""
        raise ParameterError(
            f"{mech.name} has {n} motors ({', '.join(mech.actuation.motors)}); got "
            f"{len(values)} input value(s){hint}"
        )
    if not all(math.isfinite(v) for v in values):
        raise ParameterError(f"inputs must be finite angles in rad, got {values}")
    return np.array(values)


def sweep_input_values(
    mech: Mechanism,
    frames: int = SWEEP_FRAMES,
    tilt: float = SWEEP_TILT,
    heave: float = SWEEP_HEAVE,
    centre: np.ndarray | None = None,
) -> np.ndarray:
    """Motor inputs [rad] along the built-in sweep, shape (frames, motors).

    Args:
        mech: a 3-RSR stack.
        frames: number of samples (>= 2); the first and last coincide.
        tilt: amplitude of the tilt circle [rad of input].
        heave: amplitude of the heave [rad of input].
        centre: inputs the sweep moves around (default: the home inputs).
    """
    if not mech.layers:
        raise ParameterError(f"the built-in sweep needs a 3-RSR stack; {mech.name} is not one")
    if isinstance(frames, bool) or not isinstance(frames, int) or frames < 2:
        raise ParameterError(f"frames must be an integer >= 2, got {frames!r}")
    for name, value in (("tilt", tilt), ("heave", heave)):
        if not math.isfinite(value):
            raise ParameterError(f"{name} amplitude must be a finite angle in rad, got {value!r}")
    centre = home_inputs(mech) if centre is None else np.asarray(centre, dtype=float)
    n = len(mech.actuation.motors)
    if centre.shape != (n,):
        raise ParameterError(f"centre must hold {n} inputs, got shape {centre.shape}")
    s = np.linspace(0.0, 2.0 * math.pi, frames)[:, None]
    azimuth = np.tile(np.array(LEG_AZIMUTHS), n // 3)[None, :]
    return centre[None, :] + tilt * np.cos(s - azimuth) + heave * np.sin(2.0 * s)


def close_at_inputs(mech: Mechanism, beta: np.ndarray, q_start: np.ndarray) -> ClosureResult:
    """Close the loops with the motors held at ``beta`` [rad], starting from ``q_start``.

    Newton from a nearby closed configuration stays in its assembly mode, so paths and
    grids are followed in small steps, each warm-started from the previous one.
    """
    held = list(
        zip(mech.actuation.idx_q, mech.actuation.idx_v, np.asarray(beta, dtype=float), strict=True)
    )
    return mech.solver.solve(q_start, held=held, tol=PATH_TOLERANCE)


def closed_configurations(
    mech: Mechanism, inputs: np.ndarray, q0: np.ndarray | None = None
) -> list[np.ndarray]:
    """Close the loops at each row of ``inputs``, warm-starting from the previous one.

    Args:
        mech: the mechanism.
        inputs: motor values [rad], shape (samples, motors).
        q0: configuration to start from (default ``mech.q_home``).

    Returns:
        One closed configuration (nq) per row.

    Raises:
        ConvergenceError: a sample could not be closed (singular or unreachable).
    """
    inputs = np.atleast_2d(np.asarray(inputs, dtype=float))
    n = len(mech.actuation.motors)
    if inputs.shape[1] != n:
        raise ParameterError(f"inputs must have {n} columns (motors), got shape {inputs.shape}")
    if not np.all(np.isfinite(inputs)):
        raise ParameterError("inputs must be finite angles in rad (found nan or inf)")
    q = np.array(mech.q_home if q0 is None else q0, dtype=float)
    start = q[list(mech.actuation.idx_q)]
    # Walk from the start configuration's inputs to the first sample in small steps,
    # so that the warm start stays in the start's assembly mode.
    steps = math.ceil(float(np.max(np.abs(inputs[0] - start))) / APPROACH_STEP)
    for beta in np.linspace(start, inputs[0], steps + 1)[1:-1] if steps > 1 else []:
        q = close_at_inputs(mech, beta, q).q
    out = []
    for k, beta in enumerate(inputs):
        result = close_at_inputs(mech, beta, q)
        if not result.converged:
            raise ConvergenceError(
                f"could not close the loops at sample {k} (inputs "
                f"{np.round(np.degrees(beta), 3).tolist()} deg): residual {result.residual:.3g} m "
                f"after {result.iterations} iterations; the path crosses a singularity or "
                "leaves the workspace",
                result.residual,
                result.iterations,
            )
        q = result.q
        out.append(q)
    return out


def sweep_inputs(
    mech: Mechanism,
    frames: int = SWEEP_FRAMES,
    tilt: float = SWEEP_TILT,
    heave: float = SWEEP_HEAVE,
    centre: np.ndarray | None = None,
) -> list[np.ndarray]:
    """Closed configurations along the built-in sweep (see :func:`sweep_input_values`)."""
    inputs = sweep_input_values(mech, frames, tilt, heave, centre)
    return closed_configurations(mech, inputs)


def closed_configuration(mech: Mechanism, beta: np.ndarray) -> np.ndarray:
    """The closed configuration (nq) with the motors at ``beta`` [rad], reached from the
    home configuration along a straight input path (so in the home assembly mode)."""
    return closed_configurations(mech, np.asarray(beta, dtype=float)[None, :])[0]
