"""The Python API's advice in an error message, said as it applies on the command line.

The solvers' refusals end with advice in the API's words (``pass mode='any'``,
``respect_limits=False``, ``check_singularity=False`` of forward kinematics and of inverse
dynamics, ``a q0 ...``, inverse kinematics' ``a larger max_iter``). On the command line
some of it has an option: ``--mode any`` accepts any assembly mode (every command that
takes a robot has it), ``--ignore-limits`` lifts the URDF limits of a ``--model``; the
start (``q0``), the singularity check and the solvers' step budgets (``max_iter``) are open
in Python only. The command line's own
hint "add --deg" is said only where the command has a --deg that applies (``rsrkit ik``'s
is for the 3-RSR tilt, refused with ``--model``); elsewhere the values are said in
radians, as such a command takes them. :func:`for_command_line` rewrites each piece once, here,
so that a message never advises an option or a parameter the command does not have.
"""

from __future__ import annotations

import argparse
import re

__all__ = ["DEGREES_HINT", "for_command_line"]

#: The end of a motor-limits refusal (:mod:`rsrkit.cli.motors`) whose values, read as
#: degrees, are all within the limits; ``{0}`` is "= the values in SI". Said without
#: --deg on a command that has none ([`for_command_line`][]).
DEGREES_HINT = "; read as degrees every value is within its limits ({0}): add --deg"

#: (API advice, what a command with --mode says, what one without it says).
_MODE_ADVICE: tuple[tuple[re.Pattern[str], str, str], ...] = (
    (
        re.compile(r"pass mode='any' to accept the (\S+) one"),
        r"the command line asks for that mode; --mode any accepts the \1 one",
        r"the command line asks for that mode; in Python, forward_kinematics(..., mode='any') "
        r"accepts the \1 one",
    ),
    (
        re.compile(
            r"pass mode='any' to accept any closed configuration, or a q0 on the branch wanted"
        ),
        "the command line follows the motors from home; --mode any accepts any closed "
        "configuration (in Python, a q0 on the branch wanted starts there)",
        "the command line follows the motors from home; in Python, forward_kinematics(..., "
        "mode='any') accepts any closed configuration, or a q0 on the branch wanted starts there",
    ),
)
#: (API advice, what the command line says instead) for the parts no option offers.
_PYTHON_ONLY: tuple[tuple[re.Pattern[str], str], ...] = (
    (
        re.compile(r"check_singularity=False returns it anyway"),
        "in Python, forward_kinematics(..., check_singularity=False) returns it anyway",
    ),
    (  # inverse dynamics' ill-conditioned loop forces (inverse_dynamics.UNCHECKED)
        re.compile(r"check_singularity=False returns them unchecked"),
        "in Python, inverse_dynamics(..., check_singularity=False) returns them unchecked",
    ),
    (
        re.compile(r"\(a q0 in the (\S+) mode gives one\)"),
        r"(in Python, a q0 in the \1 mode gives one)",
    ),
    (  # inverse kinematics' budget (rsrkit ik runs the API's default max_iter)
        re.compile(r"a larger max_iter(?: \(|, )at most (\d+)(?:\)|,) may"),
        r"in Python, a larger inverse_kinematics(..., max_iter=...), at most \1, may",
    ),
    (
        re.compile(r"max_iter is at its largest; a q0 nearer the target may reach it"),
        "max_iter is at its largest; in Python, a q0 nearer the target may reach it",
    ),
)
_LIMITS = re.compile(r"(?:load with )?respect_limits=False to lift the URDF limits")
#: The motor hint of :mod:`rsrkit.cli.motors`, its SI values captured.
_DEGREES = re.compile(re.escape(DEGREES_HINT).replace(re.escape("{0}"), r"= ([^()]*)"))


def _has_deg(args: argparse.Namespace) -> bool:
    """Whether the command's --deg applies to the values refused (the motor values)."""
    if not hasattr(args, "deg"):
        return False
    return not (getattr(args, "model", None) is not None and getattr(args, "_deg_3rsr", False))


def _no_deg(args: argparse.Namespace) -> str:
    """The command has no --deg, or none with --model, said so."""
    name = getattr(args, "command", None)
    command = f"rsrkit {name}" if name else "this command"
    if hasattr(args, "deg"):
        return f"{command} takes no --deg with --model"
    return f"{command} has no --deg"


def for_command_line(message: str, args: argparse.Namespace) -> str:
    """``message`` with the API's advice said for the command of ``args``: the option that
    does it where the command has one, else that it is open in Python."""
    has_mode = hasattr(args, "mode")
    for pattern, with_mode, without in _MODE_ADVICE:
        message = pattern.sub(with_mode if has_mode else without, message)
    for pattern, said in _PYTHON_ONLY:
        message = pattern.sub(said, message)
    if hasattr(args, "ignore_limits") and getattr(args, "model", None) is not None:
        limits = "add --ignore-limits to lift the URDF limits"
    else:
        limits = "in Python, rsrkit.load(..., respect_limits=False) lifts the URDF limits"
    message = _LIMITS.sub(limits, message)
    if not _has_deg(args):
        message = _DEGREES.sub(
            lambda m: (
                "; read as degrees every value is within its limits: give them in "
                f"radians ({m.group(1)}); {_no_deg(args)}"
            ),
            message,
        )
    return message
