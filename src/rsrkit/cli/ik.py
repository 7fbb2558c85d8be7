"""``rsrkit ik``: inverse kinematics of the top platform (height and tilt)."""

from __future__ import annotations

import argparse
import json
import math

from .options import (
    add_mechanism_arguments,
    format_platforms,
    mechanism,
    mechanism_label,
    platforms_json,
)

NAME = "ik"
HELP = "inverse kinematics: inputs for a top-platform height and tilt"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser, choices=("single", "double"))
    parser.add_argument(
        "--height",
        type=float,
        required=True,
        metavar="Z",
        help="height of the top platform centre [m]",
    )
    parser.add_argument("--rx", type=float, default=0.0, help="rotation vector x [rad or deg]")
    parser.add_argument("--ry", type=float, default=0.0, help="rotation vector y [rad or deg]")
    parser.add_argument("--deg", action="store_true", help="--rx/--ry are in degrees")
    parser.add_argument(
        "--branch",
        choices=("inward", "outward"),
        default="inward",
        help="knees inward (default) or outward",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def run(args: argparse.Namespace) -> int:
    mech = mechanism(args)
    rx, ry = (math.radians(v) if args.deg else v for v in (args.rx, args.ry))
    ik = mech.height_tilt_ik(args.height, rx, ry, branch=args.branch)
    if args.json:
        print(
            json.dumps(
                {
                    "mechanism": mechanism_label(args),
                    "beta": [float(b) for b in ik.beta],
                    "platforms": platforms_json(mech.platform_names, ik.platforms),
                    "residual": ik.residual,
                }
            )
        )
        return 0
    degrees = ", ".join(f"{math.degrees(b):.6f}" for b in ik.beta)
    print(f"{mech.name}: beta = ({degrees}) deg [{ik.branch} branch]")
    print(format_platforms(mech.platform_names, ik.platforms))
    print(f"  loop residual {ik.residual:.2e} m, task error {ik.task_error:.2e}")
    return 0
