"""Motor values typed on the command line, in SI and checked against the mechanism: their
count, their limits and their units (degrees with ``--deg`` for angular motors, metres for
prismatic ones), with messages in the units the user typed."""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

import numpy as np

from ..core.loops import angular_motors
from ..core.mechanism import Mechanism
from ..errors import ParameterError
from ..limits import LIMIT_TOLERANCE
from ..rsr.stack import Stack
from .advice import DEGREES_HINT
from .options import angles, check_number

__all__ = [
    "check_motor_limits",
    "motor_inputs",
    "motor_kinds",
    "motor_text",
    "motor_values",
    "typed_motors",
]


def motor_kinds(mech: Mechanism) -> np.ndarray:
    """(motors,) True for angular motors (revolute, continuous), False for prismatic."""
    return angular_motors(mech.model, mech.actuation)


def motor_text(mech: Mechanism, motors: Sequence[float] | np.ndarray) -> str:
    """Motor values [rad or m] as the text output shows them: each named, angles in
    degrees, translations in millimetres (the units of the poses printed beside them)."""
    angle = motor_kinds(mech)
    return ", ".join(
        f"{name} {math.degrees(v):.4f} deg" if a else f"{name} {v * 1e3:.4f} mm"
        for name, v, a in zip(mech.actuation.motors, motors, angle, strict=True)
    )


def _units(mech: Mechanism, degrees: bool) -> tuple[np.ndarray, np.ndarray]:
    """(unit names, SI per typed unit) of each motor."""
    angle = motor_kinds(mech)
    unit = np.where(angle, "deg" if degrees else "rad", "m")
    scale = np.where(angle & degrees, math.pi / 180.0, 1.0)
    return unit, scale


def check_motor_limits(mech: Mechanism, values: Sequence[float], degrees: bool, flag: str) -> None:
    """Refuse motor values [SI] outside the motors' limits, in the units the user typed
    (nothing is checked when the count does not match: the solver names that)."""
    names = mech.actuation.motors
    if len(values) != len(names):
        return
    unit, scale = _units(mech, degrees)
    si = np.asarray(values, dtype=float)
    typed = si / scale
    for k, v in enumerate(typed):
        check_number(float(v), f"{flag} value {k + 1} ({names[k]})", str(unit[k]))
    if not mech.respect_limits:  # loaded with the limits lifted (--ignore-limits)
        return
    lo, hi, limited = mech.motor_limits
    slack = LIMIT_TOLERANCE  # the solver's own: what the CLI lets through, it accepts
    outside = limited & ((si < lo - slack) | (si > hi + slack))
    if outside.any():
        k = int(np.flatnonzero(outside)[0])  # the first motor outside
        s = scale[k]
        raise ParameterError(
            f"{flag}: {names[k]} = {typed[k]:g} {unit[k]} is outside its limits "
            f"[{lo[k] / s:.6g}, {hi[k] / s:.6g}] {unit[k]}{_degrees_hint(mech, si, degrees)}"
        )


def _degrees_hint(mech: Mechanism, si: np.ndarray, degrees: bool) -> str:
    """ "; read as degrees every value is within its limits (= ... rad): add --deg" when
    reading the angular values as degrees puts every motor within its limits (and only
    then)."""
    if degrees:
        return ""
    angular = motor_kinds(mech)
    as_degrees = np.where(angular, np.radians(si), si)
    lo, hi, limited = mech.motor_limits
    slack = LIMIT_TOLERANCE  # the solver's own: what the CLI lets through, it accepts
    outside = limited & ((as_degrees < lo - slack) | (as_degrees > hi + slack))
    if not angular.any() or outside.any():
        return ""
    unit = "rad" if angular.all() else "rad or m"
    return DEGREES_HINT.format(f"= {' '.join(f'{v:.6g}' for v in as_degrees)} {unit}")


def motor_values(args: argparse.Namespace, mech: Mechanism) -> np.ndarray | None:
    """The motor vector [SI] of --motors (None when not given), checked against the number
    of motors and their limits with messages in the units typed."""
    values = getattr(args, "motors", None)
    if values is None:
        return None
    return typed_motors(mech, values, bool(getattr(args, "deg", False)), "--motors")


def typed_motors(mech: Mechanism, values: Sequence[float], degrees: bool, flag: str) -> np.ndarray:
    """The motor vector [SI] of values typed after ``flag`` in ``name_mot`` order (degrees
    for the angular motors with --deg, prismatic ones in m), checked against the number of
    motors and their limits with messages in the units typed."""
    names = mech.actuation.motors
    if len(values) != len(names):
        raise ParameterError(
            f"{flag}: {mech.name} has {len(names)} motors ({', '.join(names)}), got "
            f"{len(values)} value(s)"
        )
    _, scale = _units(mech, degrees)
    si = np.array(values, dtype=float) * scale
    check_motor_limits(mech, si, degrees, flag)
    return si


def motor_inputs(args: argparse.Namespace, mech: Stack) -> np.ndarray | None:
    """The motor vector [rad] of --beta/--beta2, or None when --beta is not given."""
    beta = angles(args.beta, args.deg)
    beta2 = angles(args.beta2, args.deg)
    if beta is None:
        if beta2 is not None:
            raise ParameterError("--beta2 goes with --beta (the bottom layer's inputs)")
        return None
    check_motor_limits(mech, beta + (beta2 or []), args.deg, "--beta")
    return mech.inputs(beta, beta2)
