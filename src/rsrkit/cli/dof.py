"""``rsrkit dof``: the degree-of-freedom analysis of a mechanism at a closed configuration."""

from __future__ import annotations

import argparse

from .._canonical import canonical_json
from ..core.analysis.mobility import mobility
from ..errors import ParameterError
from ..reports import dof_report
from ..rsr.stack import Stack
from ._robot import mechanism
from .motors import check_motor_limits, typed_motors
from .options import add_mechanism_arguments, add_model_arguments, angles, degrees_noted, number

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "dof"
HELP = (
    "mobility, platform DOF and motion type, free motions, Grübler count and singularity "
    "measures at a closed configuration"
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser)
    add_model_arguments(parser)
    parser.add_argument(
        "--beta",
        type=number,
        nargs="+",
        metavar="B",
        help="motor values: 3 per input layer of a 3-RSR, or every motor in name_mot order "
        "with --model [rad or m; deg with --deg for revolute motors]; default: home",
    )
    parser.add_argument(
        "--beta2",
        type=number,
        nargs=3,
        metavar="B",
        help="upper-layer inputs of the uncoupled double (default: the same as --beta)",
    )
    parser.add_argument("--deg", action="store_true", help="--beta/--beta2 are in degrees")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")


def run(args: argparse.Namespace) -> int:
    mech = mechanism(args)
    beta = angles(args.beta, args.deg)
    beta2 = angles(args.beta2, args.deg)
    uncoupled_double = isinstance(mech, Stack) and not mech.design.coupled and len(mech.layers) == 2
    if beta2 is not None and not uncoupled_double:
        raise ParameterError(
            f"--beta2 is for the uncoupled double only; {mech.name} has "
            f"{len(mech.actuation.motors)} motors: give them all with --beta"
        )
    if beta2 is not None and beta is None:
        raise ParameterError("--beta2 goes with --beta (the lower layer's inputs)")
    q = None
    if beta is not None:
        if not isinstance(mech, Stack):
            motors = typed_motors(mech, args.beta, args.deg, "--beta")
        else:
            if uncoupled_double and beta2 is None and len(beta) == 3:
                beta2 = beta
            check_motor_limits(mech, beta + (beta2 or []), args.deg, "--beta")
            motors = mech.inputs(beta, beta2)
        # A singular configuration is worth analysing: the report says it is singular.
        with degrees_noted(args, "--beta", args.beta + (args.beta2 or [])):
            q = mech.forward_kinematics(motors, check_singularity=False).q
    report = mobility(mech, q, platform=args.platform)
    if args.json:
        print(canonical_json(report.as_dict(), indent=2))
    else:
        print(dof_report(report))
    return 0
