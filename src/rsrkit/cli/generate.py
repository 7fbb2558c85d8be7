"""``rsrkit generate``: write the model folders (robot.urdf + robot.yaml)."""

from __future__ import annotations

import argparse

from ..core.io.folder import write_models
from ..rsr.generator import generate
from ..rsr.parameters import StackDesign
from ..rsr.registry import MODELS
from .options import add_dimension_arguments, layer_parameters

NAME = "generate"
HELP = "write rsr_single, rsr_double and rsr_double_uncoupled as URDF + YAML folders"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", default="urdf", metavar="DIR", help="output folder (default urdf)")
    add_dimension_arguments(parser)


def run(args: argparse.Namespace) -> int:
    params = layer_parameters(args)
    designs = [StackDesign(params, d.layers, d.coupled) for d in MODELS.values()]
    for folder in write_models([generate(d) for d in designs], args.out):
        print(folder)
    return 0
