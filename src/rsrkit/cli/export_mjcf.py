"""``rsrkit export-mjcf``: write a mechanism as a MuJoCo MJCF file."""

from __future__ import annotations

import argparse

from ..interop.mjcf import MjcfSettings, write_mjcf
from .options import add_mechanism_arguments, stack_design

NAME = "export-mjcf"
HELP = "write a mechanism as MuJoCo MJCF (knees as connect constraints, position servos)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser)
    parser.add_argument("--out", required=True, metavar="FILE.xml", help="MJCF file to write")
    parser.add_argument(
        "--no-gravity",
        action="store_true",
        help="write zero gravity (the scene whose settled pose is purely kinematic)",
    )


def run(args: argparse.Namespace) -> int:
    design = stack_design(args)
    path = write_mjcf(design, args.out, MjcfSettings(gravity=not args.no_gravity))
    print(path)
    return 0
