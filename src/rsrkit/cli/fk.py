"""``rsrkit fk``: forward kinematics through Pinocchio's closure solve."""

from __future__ import annotations

import argparse
import json
import math

import numpy as np

from ..errors import ParameterError
from ..rsr.stack import Stack
from .options import (
    add_mechanism_arguments,
    angles,
    format_platforms,
    mechanism,
    mechanism_label,
    platforms_json,
)

NAME = "fk"
HELP = "forward kinematics: platform poses for given input angles"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser)
    parser.add_argument(
        "--beta",
        nargs="+",
        type=float,
        required=True,
        metavar="B",
        help="input angles of the (lower) layer [rad, or deg with --deg]; 3N values for "
        "--layers N --uncoupled",
    )
    parser.add_argument(
        "--beta2", nargs=3, type=float, metavar="B", help="upper layer inputs (double-uncoupled)"
    )
    parser.add_argument("--deg", action="store_true", help="angles are given in degrees")
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def run(args: argparse.Namespace) -> int:
    mech = mechanism(args)
    beta = angles(args.beta, args.deg)
    beta2 = angles(args.beta2, args.deg)
    uncoupled_double = isinstance(mech, Stack) and mech.design.name == "rsr_double_uncoupled"
    if beta2 is not None and not uncoupled_double:
        raise ParameterError("--beta2 is only for --mechanism double-uncoupled")
    if uncoupled_double and beta2 is None and len(beta) == 3:
        raise ParameterError("double-uncoupled needs --beta2 B1 B2 B3 (the upper layer's inputs)")
    sol = mech.forward_kinematics(beta, beta2)
    if args.json:
        print(
            json.dumps(
                {
                    "mechanism": mechanism_label(args),
                    "beta": [float(b) for b in sol.beta],
                    "platforms": platforms_json(mech.platform_names, sol.platforms),
                    "residual": sol.residual,
                    "iterations": sol.iterations,
                    "converged": sol.converged,
                    "mode": sol.mode,
                }
            )
        )
        return 0
    degrees = ", ".join(f"{math.degrees(b):.4f}" for b in sol.beta)
    print(f"{mech.name}: beta = ({degrees}) deg")
    print(format_platforms(mech.platform_names, sol.platforms))
    print(
        f"  loop residual {sol.residual:.2e} m after {sol.iterations} iterations, "
        f"{sol.mode} assembly mode, conditioning {sol.rcond:.3g}"
    )
    return 0 if np.isfinite(sol.residual) else 1
