"""``rsrkit calibrate-plan``: where to measure, so that a calibration determines its
parameters (reachable, regular motor settings chosen for observability)."""

from __future__ import annotations

import argparse
import io
import math

from .._atomic import write_text
from .._canonical import canonical_json, canonical_number, number_text
from ..core.calibration.parameters import parameter_set
from ..core.calibration.plan import CalibrationPlan, calibration_plan
from ..errors import ParameterError
from ._robot import add_robot_arguments, robot
from .options import check_count, check_number, count, number

__all__ = ["HELP", "MAX_SPREAD", "NAME", "add_arguments", "plan_csv", "run"]

NAME = "calibrate-plan"
HELP = (
    "propose K reachable, regular motor settings that maximise the identifiability of a "
    "calibration's parameters (O1 observability index), against K random ones"
)

#: Largest --spread [rad or m]: beyond a turn a revolute motor's range is all of it.
MAX_SPREAD = 2.0 * math.pi


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_robot_arguments(parser)
    # required, refused in run (after the output checks, as calibrate's --measurements)
    parser.add_argument("--poses", type=count, metavar="K", help="poses to plan (required)")
    parser.add_argument(
        "--parameters",
        metavar="SET",
        default="motors",
        help="parameter set, as calibrate's: motors (the motors' zero offsets, the default), "
        "joints (every joint placement, or --joints), a family's (a 3-RSR stack's design, "
        "legs), several joined by +",
    )
    parser.add_argument("--joints", nargs="+", metavar="JOINT", help="with --parameters joints")
    parser.add_argument("--frame", metavar="FRAME", help="measured frame (default: the platform)")
    parser.add_argument(
        "--full-pose", action="store_true", help="poses are measured (default: points x, y, z)"
    )
    parser.add_argument("--seed", type=count, default=0, help="random seed >= 0 (default 0)")
    parser.add_argument(
        "--candidates", type=count, metavar="N", help="random settings to choose from (10 K)"
    )
    parser.add_argument(
        "--spread",
        type=number,
        metavar="RAD",
        help="draw within this much of the home motors [rad or m] (default: the whole limits)",
    )
    parser.add_argument(
        "--out",
        metavar="PLAN.csv",
        help="write the motor settings as CSV: a column per motor [rad, or m for a prismatic "
        "motor], named as calibrate's --measurements reads them",
    )
    parser.add_argument("--json", action="store_true", help="print the plan as JSON")


def plan_csv(plan: CalibrationPlan) -> str:
    """The plan's motor settings, one row per pose, one column per motor [rad, or m for a
    prismatic motor].

    The header is the motors' names alone, exactly as ``rsrkit calibrate`` reads them
    (rsrkit.core.calibration.measurements: a column name with a unit would be refused);
    the units are the measurement format's. Every number is in the canonical form of
    --json (rsrkit._canonical: 12 significant digits of itself), so the file has the
    same bytes on every CPU and the same numbers as ``--json``'s ``motors``.
    """
    out = io.StringIO()
    out.write(",".join(plan.motor_names) + "\n")
    for row in plan.motors:
        out.write(",".join(number_text(canonical_number(v)) for v in row) + "\n")
    return out.getvalue()


def run(args: argparse.Namespace) -> int:
    if args.poses is None:
        raise ParameterError("--poses K is required: how many poses to plan")
    mech = robot(args)
    poses = check_count(args.poses, "--poses", 1, 10_000)
    candidates = (
        None
        if args.candidates is None
        else check_count(args.candidates, "--candidates", 1, 100_000)
    )
    seed = check_count(args.seed, "--seed", 0, 2**64 - 1)
    params = parameter_set(mech, args.parameters, args.joints)
    plan = calibration_plan(
        mech,
        poses,
        params,
        frame=args.frame,
        full_pose=args.full_pose,
        seed=seed,
        candidates=candidates,
        spread=None
        if args.spread is None
        else check_number(
            args.spread, "--spread", "rad or m", low=0.0, low_open=True, high=MAX_SPREAD
        ),
    )
    if args.out is not None:
        write_text(args.out, plan_csv(plan))
    if args.json:
        print(canonical_json(plan.as_dict(), indent=2))
        return 0
    print(
        f"{mech.name}: {poses} poses from {plan.candidates} reachable candidates, "
        f"{len(plan.parameters)} parameters ({plan.undetermined} undetermined by any pose)"
    )
    print(f"observability O1: plan {plan.index:.4g}, random poses {plan.random_index:.4g}")
    if plan.workspace_checked:
        print("poses inside the workspace by the family's test (no collisions, legs not crossed)")
    else:
        print("poses not checked for collisions (the model has no workspace test): check them")
    if args.out is None:
        print(plan_csv(plan), end="")
    return 0
