"""``rsrkit convert``: write an SDF model (or example-robot-data's Cassie) as URDF + loops."""

from __future__ import annotations

import argparse

from ..core.io.convert import convert

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "convert"
HELP = (
    "write an .sdf file with loop joints, an example-robot-data robot (cassie, ...) or a "
    "model folder as a model folder: robot.urdf + robot.yaml"
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("source", metavar="IN", help=".sdf file, example robot name or folder")
    parser.add_argument("out", metavar="OUT", help="model folder to write")
    parser.add_argument(
        "--force", action="store_true", help="replace OUT when it exists and is not empty"
    )


def run(args: argparse.Namespace) -> int:
    print(convert(args.source, args.out, force=args.force))
    return 0
