"""``--model FOLDER`` beside the 3-RSR ``--mechanism`` / ``--layers`` arguments.

Shared by ``export-mjcf`` and ``torques``: either any model folder (robot.urdf +
robot.yaml) or a 3-RSR stack from the usual arguments, never both.
"""

from __future__ import annotations

import argparse

from ..core.mechanism import Mechanism
from ..errors import ParameterError
from ..rsr.registry import load
from .options import add_mechanism_arguments, mechanism

__all__ = ["add_robot_arguments", "robot"]


def add_robot_arguments(parser: argparse.ArgumentParser) -> None:
    """--model FOLDER [--ignore-limits], or the 3-RSR stack arguments."""
    add_mechanism_arguments(parser)
    group = parser.add_argument_group("any robot")
    group.add_argument("--model", metavar="FOLDER", help="any folder with robot.urdf + robot.yaml")
    group.add_argument(
        "--ignore-limits",
        action="store_true",
        help="with --model: load with respect_limits=False (for models that close only "
        "outside their URDF limits, such as example-robot-data's Cassie)",
    )


def robot(args: argparse.Namespace) -> Mechanism:
    """The mechanism the arguments name (a folder, or a registered or built stack)."""
    if args.model is None:
        if args.ignore_limits:
            raise ParameterError("--ignore-limits goes with --model FOLDER")
        return mechanism(args)
    given = [
        f"--{name.replace('_', '-')}"
        for name in ("mechanism", "layers", "preset", "base_radius", "link_length")
        if getattr(args, name, None) is not None
    ] + (["--uncoupled"] if args.uncoupled else [])
    if given:
        raise ParameterError(f"--model FOLDER cannot be combined with {', '.join(given)}")
    return load(args.model, respect_limits=not args.ignore_limits)
