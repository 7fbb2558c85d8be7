"""``rsrkit demo``: build and load the three mechanisms, and report on each."""

from __future__ import annotations

import argparse

from ..demo import run_demo

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "demo"
HELP = "build the single, double and uncoupled double 3-RSR, solve them and report"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--out", default="rsrkit-out", metavar="DIR", help="folder for the pages and plots"
    )


def run(args: argparse.Namespace) -> int:
    run_demo(args.out)
    return 0
