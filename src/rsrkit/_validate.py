"""Checks of user input: finite numbers, shapes, ranges, with messages that name the value.

Every public function of rsrkit validates its arguments through these helpers so that a
bad value gives one :class:`~rsrkit.errors.ParameterError` naming the argument, what it
got and what would be valid, never a numpy or Pinocchio traceback.
"""

from __future__ import annotations

import math
import operator

import numpy as np

from .errors import ParameterError

__all__ = [
    "MAX_MESSAGE",
    "brief",
    "finite_scalar",
    "finite_vector",
    "integer",
    "positive",
]

#: Longest repr of a bad value quoted in an error message [characters].
MAX_MESSAGE = 200


def brief(value: object, limit: int = MAX_MESSAGE) -> str:
    """``repr(value)`` cut to ``limit`` characters (numpy arrays as plain lists)."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    try:
        text = repr(value)
    except Exception:  # a hostile __repr__ must not hide the real error
        text = f"<{type(value).__name__}>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def finite_scalar(
    value: object,
    name: str,
    unit: str = "",
    *,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
) -> float:
    """``value`` as a finite float within [low, high] (``(low, high]`` with low_open)."""
    where = f" [{unit}]" if unit else ""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ParameterError(f"{name} must be a number{where}, got {brief(value)}")
    try:
        x = float(value)
    except (OverflowError, ValueError):
        raise ParameterError(f"{name} must be a finite number{where}, got {brief(value)}") from None
    if not math.isfinite(x):
        raise ParameterError(f"{name} must be a finite number{where}, got {x!r}")
    too_low = low is not None and (x <= low if low_open else x < low)
    too_high = high is not None and x > high
    if too_low or too_high:
        left = "(" if low_open else "["
        lo = "-inf" if low is None else f"{low:g}"
        hi = "inf" if high is None else f"{high:g}"
        raise ParameterError(f"{name} = {x!r}{where} is outside {left}{lo}, {hi}]")
    return x


def positive(value: object, name: str, unit: str = "", *, high: float | None = None) -> float:
    """``value`` as a finite float > 0 (and <= high when given)."""
    return finite_scalar(value, name, unit, low=0.0, high=high, low_open=True)


def integer(value: object, name: str, *, low: int | None = None, high: int | None = None) -> int:
    """``value`` as a Python int within [low, high] (bools and floats are refused)."""
    if isinstance(value, bool):
        raise ParameterError(f"{name} must be an integer, got {value!r}")
    try:
        n = operator.index(value)
    except TypeError:
        raise ParameterError(f"{name} must be an integer, got {brief(value)}") from None
    if (low is not None and n < low) or (high is not None and n > high):
        lo = "-inf" if low is None else str(low)
        hi = "inf" if high is None else str(high)
        raise ParameterError(f"{name} = {n} is outside [{lo}, {hi}]")
    return n


def finite_vector(value: object, name: str, size: int | None = None, unit: str = "") -> np.ndarray:
    """``value`` as a 1-D float array of finite entries (of ``size`` entries when given)."""
    where = f" [{unit}]" if unit else ""
    if isinstance(value, (str, bytes, dict)):
        raise ParameterError(f"{name} must be a sequence of numbers{where}, got {brief(value)}")
    try:
        x = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(
            f"{name} must be a sequence of numbers{where}, got {brief(value)}"
        ) from None
    if x.ndim == 0:
        x = x.reshape(1)
    if x.ndim != 1:
        raise ParameterError(f"{name} must be a flat sequence of numbers, got shape {x.shape}")
    if size is not None and x.size != size:
        raise ParameterError(f"{name} must have {size} entries{where}, got {x.size}")
    if not np.all(np.isfinite(x)):
        raise ParameterError(f"{name} must be finite{where}, got {brief(x)}")
    return x
