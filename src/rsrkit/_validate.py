"""Checks of user input: finite numbers, shapes, ranges, names, with messages that name the value.

Every public function of rsrkit validates its arguments through these helpers so that a
bad value gives one :class:`~rsrkit.errors.ParameterError` naming the argument, what it
got and what would be valid, never a numpy or Pinocchio traceback.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Collection, Iterable, Sequence
from typing import SupportsIndex, cast

import numpy as np

from .errors import ParameterError

__all__ = [
    "MAX_MESSAGE",
    "boolean",
    "brief",
    "clip",
    "direction",
    "finite_array",
    "finite_scalar",
    "finite_vector",
    "integer",
    "interval",
    "listed",
    "one_of",
    "positive",
    "real_array",
    "rows",
]

#: Longest repr of a bad value quoted in an error message [characters].
MAX_MESSAGE = 200

#: Below this norm a direction counts as zero.
ZERO_NORM = 1e-12


def brief(value: object, limit: int = MAX_MESSAGE) -> str:
    """``repr(value)`` cut to ``limit`` characters (numpy arrays as plain lists)."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    try:
        text = repr(value)
    except Exception:  # a hostile __repr__ must not hide the real error
        text = f"<{type(value).__name__}>"
    return clip(text, limit)


def clip(text: str, limit: int = MAX_MESSAGE) -> str:
    """``text`` cut to ``limit`` characters, "..." marking the cut."""
    return text if len(text) <= limit else text[: limit - 3] + "..."


def listed(names: Sequence[str], most: int = 5) -> str:
    """At most ``most`` names, comma-separated, "..." marking the rest."""
    return ", ".join(names[:most]) + (", ..." if len(names) > most else "")


def _span(low: float | None, high: float | None, low_open: bool = False) -> str:
    """The valid range as words: " in [a, b]", " >= a", " > a", " <= b" or ""."""
    if low is not None and high is not None:
        return f" in {'(' if low_open else '['}{low:g}, {high:g}]"
    if low is not None:
        return f" {'>' if low_open else '>='} {low:g}"
    if high is not None:
        return f" <= {high:g}"
    return ""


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
        x = math.inf  # an int beyond the float range
    too_low = low is not None and (x <= low if low_open else x < low)
    too_high = high is not None and x > high
    if not math.isfinite(x) or too_low or too_high:
        wanted = (
            "a finite positive number"
            if low == 0.0 and low_open and high is None
            else "a finite number" + _span(low, high, low_open)
        )
        shown = brief(value, 30) if isinstance(value, (int, np.integer)) else repr(x)
        raise ParameterError(f"{name} must be {wanted}{where}, got {shown}")
    return x


def positive(value: object, name: str, unit: str = "", *, high: float | None = None) -> float:
    """``value`` as a finite float > 0 (and <= high when given)."""
    return finite_scalar(value, name, unit, low=0.0, high=high, low_open=True)


def integer(value: object, name: str, *, low: int | None = None, high: int | None = None) -> int:
    """``value`` as a Python int within [low, high] (bools and floats are refused)."""
    wanted = f"{name} must be an integer{_span(low, high)}"
    if isinstance(value, bool):
        raise ParameterError(f"{wanted}, got {value!r}")
    try:  # anything without __index__ raises TypeError here
        n = operator.index(cast(SupportsIndex, value))
    except TypeError:
        raise ParameterError(f"{wanted}, got {brief(value)}") from None
    if (low is not None and n < low) or (high is not None and n > high):
        raise ParameterError(f"{wanted}, got {brief(n, 30)}")
    return n


def boolean(value: object, name: str) -> bool:
    """``value`` as a bool (numpy's bool too); ParameterError for anything else."""
    if not isinstance(value, (bool, np.bool_)):
        raise ParameterError(f"{name} must be True or False, got {brief(value)}")
    return bool(value)


def one_of(value: object, name: str, choices: Collection[str]) -> str:
    """``value`` if it is one of the names ``choices``; ParameterError listing them."""
    if not isinstance(value, str) or value not in choices:
        raise ParameterError(f"{name} must be one of {', '.join(choices)}, got {brief(value)}")
    return value


def finite_array(
    value: object, name: str, shape: tuple[int | str, ...] | None = None, unit: str = ""
) -> np.ndarray:
    """``value`` as a float array of finite entries, of ``shape`` when given.

    An entry of ``shape`` that is a string (``"N"``, ``"k"``) is a free size, named so in
    the message.
    """
    where = f" [{unit}]" if unit else ""
    if shape is None:
        x = _floats(value, name, f"numbers{where}")
    else:
        wanted = "(" + ", ".join(str(s) for s in shape) + (",)" if len(shape) == 1 else ")")
        x = _floats(value, name, f"numbers of shape {wanted}{where}")
        fits = x.ndim == len(shape) and all(
            isinstance(want, str) or got == want for got, want in zip(x.shape, shape, strict=True)
        )
        if not fits:
            raise ParameterError(f"{name} must have shape {wanted}{where}, got shape {x.shape}")
    _require_finite(x, name, where)
    return x


def finite_vector(value: object, name: str, size: int | None = None, unit: str = "") -> np.ndarray:
    """``value`` as a 1-D float array of finite entries (of ``size`` entries when given)."""
    where = f" [{unit}]" if unit else ""
    x = _floats(value, name, f"a sequence of numbers{where}")
    if x.ndim == 0:
        x = x.reshape(1)
    if x.ndim != 1:
        raise ParameterError(f"{name} must be a flat sequence of numbers, got shape {x.shape}")
    if size is not None and x.size != size:
        raise ParameterError(f"{name} must have {size} entries{where}, got {x.size}")
    _require_finite(x, name, where)
    return x


def direction(value: object, name: str = "direction") -> np.ndarray:
    """``value`` as a unit 3-vector: finite, of norm above :data:`ZERO_NORM`."""
    d = finite_vector(value, name, 3)
    norm = float(np.linalg.norm(d))
    if not norm > ZERO_NORM:
        raise ParameterError(f"{name} must be a non-zero 3-vector, got {brief(value)}")
    return d / norm


def rows(value: object, name: str, width: int, unit: str = "") -> np.ndarray:
    """``value`` as an (N, width) float array of finite entries, N >= 1; a single row
    of shape (width,) becomes (1, width)."""
    where = f" [{unit}]" if unit else ""
    wanted = f"({width},) or (N, {width}){where}"
    x = _floats(value, name, f"numbers of shape {wanted}")
    if x.ndim == 1 and x.shape[0] == width:
        x = x[None, :]
    if x.ndim != 2 or x.shape[1] != width or x.shape[0] == 0:
        raise ParameterError(f"{name} must have shape {wanted}, got shape {x.shape}")
    _require_finite(x, name, where)
    return x


def interval(value: object, name: str, unit: str = "") -> tuple[float, float]:
    """``value`` as a pair (lower, upper) of finite floats with lower < upper."""
    where = f" [{unit}]" if unit else ""
    try:  # anything not iterable raises TypeError here
        lower, upper = (float(v) for v in cast(Iterable, value))
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(
            f"{name} must be a pair (lower, upper){where}, got {brief(value)}"
        ) from None
    if not (math.isfinite(lower) and math.isfinite(upper)) or lower >= upper:
        raise ParameterError(
            f"{name} must be finite with lower < upper{where}, got ({lower!r}, {upper!r})"
        )
    return lower, upper


def real_array(value: object) -> np.ndarray:
    """``np.asarray(value, dtype=float)``, with TypeError for complex values too: numpy
    casts a complex array or numpy complex scalar to its real part with only a
    ComplexWarning. Callers turn the TypeError into their ParameterError."""
    x = np.asarray(value)
    if x.dtype.kind == "c" or (
        x.dtype.kind == "O" and any(isinstance(v, (complex, np.complexfloating)) for v in x.flat)
    ):
        raise TypeError(f"complex values are not real numbers: {brief(value)}")
    return np.asarray(x, dtype=float)


def _floats(value: object, name: str, wanted: str) -> np.ndarray:
    """``value`` as a float array, or ParameterError "<name> must be <wanted>"."""
    if not isinstance(value, (str, bytes, dict)):
        try:
            return real_array(value)
        except (TypeError, ValueError, OverflowError):
            pass
    raise ParameterError(f"{name} must be {wanted}, got {brief(value)}")


def _require_finite(x: np.ndarray, name: str, where: str) -> None:
    if not np.all(np.isfinite(x)):
        bad = float(x[~np.isfinite(x)].ravel()[0])
        raise ParameterError(f"{name} must be finite{where}, got {bad!r} in {brief(x)}")
