"""``rsrkit calibrate-plan``: where to measure, so that a calibration determines its
parameters (reachable, regular motor settings chosen for observability)."""

from __future__ import annotations

import argparse
import io

from .._atomic import write_text
from .._canonical import canonical_json
from ..core.calibration.parameters import ParameterSet, motor_offsets
from ..core.calibration.plan import CalibrationPlan, calibration_plan
from ..core.mechanism import Mechanism
from ..errors import UnknownNameError
from ..rsr.calibration import CALIBRATION_SETS, calibration_parameters
from ..rsr.stack import Stack
from ._robot import add_robot_arguments, robot
from .options import check_count, count

NAME = "calibrate-plan"
HELP = (
    "propose K reachable, regular motor settings that maximise the identifiability of a "
    "calibration's parameters (O1 observability index), against K random ones"
)

#: Sets every robot has; a 3-RSR stack also has its family's (rsrkit.rsr.calibration).
GENERIC_SETS = ("offsets",)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_robot_arguments(parser)
    parser.add_argument("--poses", type=count, required=True, metavar="K", help="poses to plan")
    parser.add_argument(
        "--parameters",
        metavar="SET",
        default=None,
        help="parameter set: offsets (the motors' zero offsets, any robot; the default), or "
        f"a 3-RSR stack's {', '.join(CALIBRATION_SETS)}",
    )
    parser.add_argument("--frame", metavar="FRAME", help="measured frame (default: the platform)")
    parser.add_argument(
        "--full-pose", action="store_true", help="poses are measured (default: points x, y, z)"
    )
    parser.add_argument("--seed", type=count, default=0, help="random seed >= 0 (default 0)")
    parser.add_argument(
        "--candidates", type=count, metavar="N", help="random settings to choose from (10 K)"
    )
    parser.add_argument("--out", metavar="PLAN.csv", help="write the motor settings as CSV")
    parser.add_argument("--json", action="store_true", help="print the plan as JSON")


def parameter_set(mech: Mechanism, name: str | None) -> ParameterSet:
    """The set ``name`` of ``mech`` (see --parameters)."""
    if name is None or name == "offsets":
        return motor_offsets(mech)
    if isinstance(mech, Stack) and name in CALIBRATION_SETS:
        return calibration_parameters(mech.design, name)
    valid = GENERIC_SETS + (CALIBRATION_SETS if isinstance(mech, Stack) else ())
    raise UnknownNameError(f"--parameters {name!r}; valid sets for {mech.name}: {', '.join(valid)}")


def plan_csv(plan: CalibrationPlan) -> str:
    """The plan's motor settings, one row per pose, columns named as the motors [rad/m]."""
    out = io.StringIO()
    out.write(",".join(plan.motor_names) + "\n")
    for row in plan.motors:
        out.write(",".join(repr(float(v)) for v in row) + "\n")
    return out.getvalue()


def run(args: argparse.Namespace) -> int:
    mech = robot(args)
    poses = check_count(args.poses, "--poses", 1, 10_000)
    candidates = (
        None
        if args.candidates is None
        else check_count(args.candidates, "--candidates", 1, 100_000)
    )
    seed = check_count(args.seed, "--seed", 0, 2**64 - 1)
    params = parameter_set(mech, args.parameters)
    plan = calibration_plan(
        mech,
        poses,
        params,
        frame=args.frame,
        full_pose=args.full_pose,
        seed=seed,
        candidates=candidates,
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
    if args.out is None:
        print(plan_csv(plan), end="")
    return 0
