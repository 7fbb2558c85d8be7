"""``--model FOLDER`` beside the 3-RSR ``--mechanism`` / ``--layers`` arguments.

Shared by ``export-mjcf`` and ``torques``: either any model folder (robot.urdf +
robot.yaml) or a 3-RSR stack from the usual arguments, never both.
"""

from __future__ import annotations

import argparse

from ..core.mechanism import DEFAULT_TOLERANCE, Mechanism
from ..errors import ParameterError
from ..rsr.registry import load
from .options import add_mechanism_arguments, mechanism

__all__ = ["add_robot_arguments", "robot"]


def add_robot_arguments(parser: argparse.ArgumentParser) -> None:
    """--model FOLDER [--trust-resources] [--ignore-limits] [--tolerance REL] [--no-mimic],
    or the 3-RSR stack arguments."""
    add_mechanism_arguments(parser)
    group = parser.add_argument_group("any robot")
    group.add_argument("--model", metavar="FOLDER", help="any folder with robot.urdf + robot.yaml")
    group.add_argument(
        "--trust-resources",
        action="store_true",
        help="with --model: read the model's meshes and textures from outside its folder "
        "(trusted models only), as the other commands' --trust-resources",
    )
    group.add_argument(
        "--ignore-limits",
        action="store_true",
        help="with --model: load with respect_limits=False (for models that close only "
        "outside their URDF limits, such as example-robot-data's Cassie)",
    )
    group.add_argument(
        "--tolerance",
        type=float,
        default=None,
        metavar="REL",
        help=f"with --model: loop-closure tolerance relative to the robot's size (default "
        f"{DEFAULT_TOLERANCE:g}; CAD-rounded loops need more, robotiq_2f85 1e-9)",
    )
    group.add_argument(
        "--no-mimic",
        action="store_true",
        help="with --model: ignore the URDF's <mimic> tags, as Gepetto's loader does (for "
        "models that list mimicking joints as motors, such as true_talos_2_legs)",
    )


def robot(args: argparse.Namespace) -> Mechanism:
    """The mechanism the arguments name (a folder, or a registered or built stack)."""
    if args.model is None:
        for flag, given in (
            ("--trust-resources", args.trust_resources),
            ("--ignore-limits", args.ignore_limits),
            ("--tolerance", args.tolerance is not None),
            ("--no-mimic", args.no_mimic),
        ):
            if given:
                raise ParameterError(f"{flag} goes with --model FOLDER")
        return mechanism(args)
    given = [
        f"--{name.replace('_', '-')}"
        for name in ("mechanism", "layers", "preset", "base_radius", "link_length")
        if getattr(args, name, None) is not None
    ] + (["--uncoupled"] if args.uncoupled else [])
    if given:
        raise ParameterError(f"--model FOLDER cannot be combined with {', '.join(given)}")
    tolerance = DEFAULT_TOLERANCE if args.tolerance is None else args.tolerance
    return load(
        args.model,
        tolerance=tolerance,
        respect_limits=not args.ignore_limits,
        mimic=not args.no_mimic,
        trust=args.trust_resources,
    )
