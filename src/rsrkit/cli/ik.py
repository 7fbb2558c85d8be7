"""``rsrkit ik``: inverse kinematics of the top platform (height and tilt)."""

from __future__ import annotations

import argparse
import math

import numpy as np
import pinocchio as pin

from .._canonical import canonical_json
from ..errors import ParameterError
from ..rsr.stack import Stack
from ._robot import mechanism, mechanism_label
from .motors import motor_text
from .options import (
    add_mechanism_arguments,
    add_model_arguments,
    check_number,
    degrees_noted,
    number,
    uses_model,
)
from .poses import format_frames, format_platforms, frames_json, platforms_json

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "ik"
HELP = (
    "inverse kinematics: motor values for a frame target (--model), or for a top-platform "
    "height and tilt (3-RSR)"
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser, choices=("single", "double"))
    add_model_arguments(parser)
    parser.add_argument("--frame", metavar="NAME", help="--model: the frame to bring to the target")
    parser.add_argument(
        "--position",
        type=number,
        nargs=3,
        metavar=("X", "Y", "Z"),
        help="--model: target position of the frame [m, world]",
    )
    parser.add_argument(
        "--rotation",
        type=number,
        nargs=9,
        metavar="R",
        help="--model: target rotation, row-major R11 R12 .. R33 (world); default: position only",
    )
    parser.add_argument(
        "--height",
        type=number,
        metavar="Z",
        help="3-RSR: height of the top platform centre [m]",
    )
    parser.add_argument("--rx", type=number, default=0.0, help="rotation vector x [rad or deg]")
    parser.add_argument("--ry", type=number, default=0.0, help="rotation vector y [rad or deg]")
    parser.add_argument(
        "--deg", action="store_true", help="3-RSR: --rx/--ry (and --home) are in degrees"
    )
    parser.add_argument(
        "--branch",
        choices=("inward", "outward"),
        help="3-RSR: knees inward (default) or outward",
    )
    # --deg is refused with --model: the "add --deg" hint does not apply there
    parser.set_defaults(_deg_3rsr=True)
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def _target(args: argparse.Namespace):
    position = np.array([check_number(v, "--position", "m") for v in args.position], dtype=float)
    if args.rotation is None:
        return position
    for v in args.rotation:
        check_number(v, "--rotation", "")
    R = np.array(args.rotation, dtype=float).reshape(3, 3)
    error = float(np.abs(R.T @ R - np.eye(3)).max())
    if error > 1e-6 or np.linalg.det(R) < 0:
        raise ParameterError(
            f"--rotation is not a rotation matrix (|R^T R - I| = {error:.3g}, det "
            f"{np.linalg.det(R):.6g}); give 9 numbers row by row of a proper rotation"
        )
    U, _, Vt = np.linalg.svd(R)
    return pin.SE3(U @ Vt, position)


def _run_model(args: argparse.Namespace) -> int:
    if (
        args.height is not None
        or args.rx != 0.0
        or args.ry != 0.0
        or args.deg
        or args.branch is not None
    ):
        raise ParameterError(
            "--height/--rx/--ry/--deg/--branch are the 3-RSR form; with --model give "
            "--frame NAME --position X Y Z [--rotation ...]"
        )
    if args.frame is None or args.position is None:
        raise ParameterError("--model needs --frame NAME and --position X Y Z [m]")
    mech = mechanism(args)
    frame = mech.check_frames([args.frame])[0]
    sol = mech.inverse_kinematics({frame: _target(args)}, q0=mech.q0)
    # the frame asked for first, then the mechanism's end effectors (FK's frames)
    frames = {**mech.frame_placements(sol.q, [frame]), **sol.frames}
    if args.json:
        print(
            canonical_json(
                {
                    "motors": [float(v) for v in sol.motors],
                    "motor_names": list(mech.actuation.motors),
                    "q": [float(v) for v in sol.q],
                    "frames": frames_json(frames),
                    "residual": float(sol.residual),
                    "converged": bool(sol.forward.converged),
                }
            )
        )
        return 0
    print(f"{mech.name}: motors ({motor_text(mech, sol.motors)})")
    print(format_frames(frames))
    print(
        f"  loop residual {sol.residual:.2e} m, target error {sol.position_error:.2e} m, "
        f"{sol.rotation_error:.2e} rad"
    )
    return 0


def run(args: argparse.Namespace) -> int:
    if uses_model(args):
        return _run_model(args)
    if args.frame is not None or args.position is not None or args.rotation is not None:
        raise ParameterError("--frame/--position/--rotation go with --model FOLDER")
    if args.height is None:
        raise ParameterError(
            "give --height Z [m] (3-RSR), or --model FOLDER --frame NAME --position X Y Z"
        )
    if args.uncoupled and args.layers != 1:
        raise ParameterError(
            "a top-platform target fixes the inputs of a coupled stack only: drop --uncoupled "
            "(--mechanism single or double, or --layers N)"
        )
    check_number(args.height, "--height", "m")
    unit = "deg" if args.deg else "rad"
    rx, ry = (check_number(v, f"--{n}", unit) for n, v in (("rx", args.rx), ("ry", args.ry)))
    half_turn = 180.0 if args.deg else math.pi
    tilt = math.hypot(rx, ry)
    if not tilt < half_turn:
        raise ParameterError(
            f"--rx {rx:g} --ry {ry:g}: the tilt |(rx, ry)| = {tilt:.6g} {unit} must be below "
            f"{half_turn:.6g} {unit}"
            + (
                "; read as degrees it is below 180 deg: add --deg"
                if not args.deg and tilt < 180
                else ""
            )
        )
    mech = mechanism(args)
    if not isinstance(mech, Stack):  # pragma: no cover - the 3-RSR forms build stacks
        raise ParameterError("--height/--rx/--ry apply to 3-RSR stacks")
    typed = [rx, ry]
    rx, ry = (math.radians(v) if args.deg else v for v in (rx, ry))
    with degrees_noted(args, "--rx --ry", typed):
        ik = mech.height_tilt_ik(args.height, rx, ry, branch=args.branch or "inward")
    if args.json:
        print(
            canonical_json(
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
