"""The Python API's advice in an error message, said as it applies on the command line.

The solvers' refusals end with advice in the API's words (``pass mode='any'``,
``respect_limits=False``, ``check_singularity=False``). On the command line only some of
it has an option: ``--ignore-limits`` lifts the URDF limits of a ``--model``; the mode,
the start and the singularity check are the command line's own choices, open in Python
only. :func:`for_command_line` rewrites each piece once, here, so that a message never
advises an option the command does not have.
"""

from __future__ import annotations

import argparse
import re

__all__ = ["for_command_line"]

#: (API advice, what the command line says instead) for the parts no option offers.
_PYTHON_ONLY: tuple[tuple[re.Pattern[str], str], ...] = (
    (
        re.compile(r"pass mode='any' to accept the (\S+) one"),
        r"the command line asks for that mode; in Python, forward_kinematics(..., mode='any') "
        r"accepts the \1 one",
    ),
    (
        re.compile(
            r"pass mode='any' to accept any closed configuration, or a q0 on the branch wanted"
        ),
        "the command line follows the motors from home; in Python, forward_kinematics(..., "
        "mode='any') accepts any closed configuration, or a q0 on the branch wanted starts there",
    ),
    (
        re.compile(r"check_singularity=False returns it anyway"),
        "in Python, forward_kinematics(..., check_singularity=False) returns it anyway",
    ),
)
_LIMITS = re.compile(r"(?:load with )?respect_limits=False to lift the URDF limits")


def for_command_line(message: str, args: argparse.Namespace) -> str:
    """``message`` with the API's advice said for the command of ``args``: the option that
    does it where the command has one, else that it is open in Python."""
    for pattern, said in _PYTHON_ONLY:
        message = pattern.sub(said, message)
    if hasattr(args, "ignore_limits") and getattr(args, "model", None) is not None:
        limits = "add --ignore-limits to lift the URDF limits"
    else:
        limits = "in Python, rsrkit.load(..., respect_limits=False) lifts the URDF limits"
    return _LIMITS.sub(limits, message)
