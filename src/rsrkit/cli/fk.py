"""``rsrkit fk``: forward kinematics through Pinocchio's closure solve."""

from __future__ import annotations

import argparse
import math

import numpy as np

from .._canonical import canonical_json
from ..errors import ParameterError
from ._robot import mechanism, mechanism_label, model_label, stack
from .motors import check_motor_limits, motor_text, motor_values
from .options import (
    add_frame_arguments,
    add_mechanism_arguments,
    add_model_arguments,
    angles,
    degrees_noted,
    number,
    uses_model,
)
from .poses import format_frames, format_platforms, frames_json, platforms_json

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "fk"
HELP = "forward kinematics: frame (platform) poses for given motor values"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser)
    add_model_arguments(parser)
    parser.add_argument(
        "--beta",
        nargs="+",
        type=number,
        metavar="B",
        help="3-RSR: input angles of the (lower) layer [rad, or deg with --deg]; 3N values "
        "for --layers N --uncoupled",
    )
    parser.add_argument(
        "--beta2", nargs=3, type=number, metavar="B", help="upper layer inputs (double-uncoupled)"
    )
    parser.add_argument(
        "--motors",
        type=number,
        nargs="+",
        metavar="V",
        help="--model: motor values in name_mot order [rad or m; deg with --deg] "
        "(default: the home pose)",
    )
    add_frame_arguments(parser)
    parser.add_argument("--deg", action="store_true", help="angles are given in degrees")
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def _run_model(args: argparse.Namespace) -> int:
    if args.beta is not None or args.beta2 is not None:
        raise ParameterError("with --model give the motor values with --motors (name_mot order)")
    mech = mechanism(args)
    motors = motor_values(args, mech)
    frames = mech.check_frames(args.frame) if args.frame else None
    if motors is None:
        motors = mech.motor_values(mech.q0)
    with degrees_noted(args, "--motors", args.motors):
        sol = mech.forward_kinematics(motors, q0=mech.q0, frames=frames)
    if args.json:
        print(
            canonical_json(
                {
                    "model": model_label(args, mech),
                    "motors": [float(v) for v in sol.motors],
                    "motor_names": list(mech.actuation.motors),
                    "q": [float(v) for v in sol.q],
                    "frames": frames_json(sol.frames),
                    "residual": float(sol.residual),
                    "iterations": int(sol.iterations),
                    "converged": bool(sol.converged),
                    "mode": sol.mode,
                }
            )
        )
        return 0
    print(f"{mech.name}: motors ({motor_text(mech, sol.motors)})")
    print(format_frames(sol.frames))
    print(
        f"  loop residual {sol.residual:.2e} m after {sol.iterations} iterations, "
        f"{sol.mode} assembly mode, conditioning {sol.rcond:.3g}"
    )
    return 0


def run(args: argparse.Namespace) -> int:
    if uses_model(args):
        return _run_model(args)
    if args.motors is not None or args.frame is not None:
        raise ParameterError("--motors and --frame go with --model FOLDER; 3-RSR inputs: --beta")
    beta = angles(args.beta, args.deg)
    if beta is None:
        raise ParameterError("give the inputs with --beta B1 B2 B3 (or a model with --model)")
    mech = stack(args)
    beta2 = angles(args.beta2, args.deg)
    uncoupled_double = mech.design.name == "rsr_double_uncoupled"
    if beta2 is not None and not uncoupled_double:
        raise ParameterError("--beta2 is only for --mechanism double-uncoupled")
    if uncoupled_double and beta2 is None and len(beta) == 3:
        raise ParameterError("double-uncoupled needs --beta2 B1 B2 B3 (the upper layer's inputs)")
    check_motor_limits(mech, beta + (beta2 or []), args.deg, "--beta")
    with degrees_noted(args, "--beta", args.beta + (args.beta2 or [])):
        sol = mech.forward_kinematics(beta, beta2)
    if args.json:
        print(
            canonical_json(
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
