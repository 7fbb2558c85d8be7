"""``rsrkit convert``: write an SDF or MJCF model (or an example-robot-data robot) as URDF +
loops."""

from __future__ import annotations

import argparse

from ..core.io.convert import convert
from ..rsr.registry import load

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "convert"
HELP = (
    "write an .sdf file with loop joints, an MJCF .xml file, an example-robot-data robot "
    "(cassie, ...) or a model folder as a model folder: robot.urdf + robot.yaml"
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "source", metavar="IN", help=".sdf or MJCF .xml file, example robot name or folder"
    )
    parser.add_argument("out", metavar="OUT", help="model folder to write")
    parser.add_argument(
        "--force",
        action="store_true",
        help="replace the model folder OUT even when it holds files the new one will not",
    )
    parser.add_argument(
        "--motors",
        metavar="J1,J2,...",
        help="the actuated joints to write (name_mot), replacing what IN says (an SDF's "
        "transmissions and Gazebo joint-controller plugins, a sidecar's name_mot)",
    )


def run(args: argparse.Namespace) -> int:
    motors = None
    if args.motors is not None:
        motors = [m.strip() for m in args.motors.split(",") if m.strip()]
    # rsrkit.load: a folder written with other motors must load as its family too
    print(convert(args.source, args.out, force=args.force, motors=motors, loader=load))
    return 0
