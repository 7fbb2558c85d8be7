"""``rsrkit trajectory``: the paper's trajectory, theory vs constrained-dynamics simulation."""

from __future__ import annotations

import argparse
import json

from ..core.dynamics.simulation import SimulationSettings
from ..errors import ParameterError
from ..reports import trajectory_summary
from ..rsr.experiment import run_experiment
from ..rsr.trajectory import DEFAULT_BLEND, DEFAULT_KNOT_STEP, TILT_AFTER, TrajectoryReading
from .options import add_mechanism_arguments, mechanism, mechanism_label

NAME = "trajectory"
HELP = "the paper's trajectory (eqs. 41-43): theory vs simulated top-platform path"

#: Keys of the --json object.
JSON_KEYS = (
    "mechanism",
    "reading",
    "max_position_error",
    "max_tilt_error",
    "max_loop_drift",
    "max_loop_residual",
    "max_reference_error",
    "max_torque",
    "saturated_steps",
    "duration",
    "steps",
    "dt",
    "wall_time",
    "real_time_factor",
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser, choices=("single", "double"))
    parser.add_argument(
        "--reading",
        choices=("smoothed", "literal"),
        default="smoothed",
        help="smoothed (C2 blends, default) or literal (the jumps kept)",
    )
    parser.add_argument(
        "--blend", type=float, default=DEFAULT_BLEND, metavar="S", help="blend width [s]"
    )
    parser.add_argument(
        "--tilt-after",
        choices=TILT_AFTER,
        default="hold",
        help="after 10 s the tilt is held (default) or back to 0 (the printed 0, a jump)",
    )
    parser.add_argument(
        "--branch", choices=("inward", "outward"), default="inward", help="IK branch"
    )
    parser.add_argument("--dt", type=float, default=1e-3, metavar="S", help="time step [s]")
    parser.add_argument(
        "--stabilization",
        choices=("both", "baumgarte", "projection", "none"),
        default="both",
        help="loop drift handling (default both)",
    )
    parser.add_argument(
        "--feedforward",
        choices=("discrete", "continuous"),
        default="discrete",
        help="reference derivatives of the controller (default discrete)",
    )
    parser.add_argument("--start", type=float, default=0.0, metavar="S", help="window start [s]")
    parser.add_argument("--stop", type=float, metavar="S", help="window end [s] (default 15)")
    parser.add_argument(
        "--knot-step", type=float, default=DEFAULT_KNOT_STEP, metavar="S", help="IK knots [s]"
    )
    parser.add_argument("--json", action="store_true", help="print a JSON object (SI units)")
    parser.add_argument("--plot", metavar="FILE.png", help="write theory vs simulation plots")
    parser.add_argument("--html", metavar="FILE.html", help="write a meshcat animation page")


def run(args: argparse.Namespace) -> int:
    mech = mechanism(args)
    if mech.design.layers > 1 and not mech.design.coupled:
        raise ParameterError("the trajectory needs a coupled stack (drop --uncoupled)")
    layers = mech.design.layers
    options = {"layers": layers, "tilt_after": args.tilt_after}
    if args.reading == "literal":
        reading = TrajectoryReading.literal(**options)
    else:
        reading = TrajectoryReading.smoothed(blend=args.blend, **options)
    settings = SimulationSettings(
        dt=args.dt, stabilization=args.stabilization, feedforward=args.feedforward
    )
    result = run_experiment(
        mech,
        reading,
        settings,
        branch=args.branch,
        start=args.start,
        stop=args.stop,
        knot_step=args.knot_step,
    )
    if args.plot:
        from ..viz.motion_plots import plot_trajectory

        plot_trajectory(result, args.plot)
    if args.html:
        from ..viz.html_export import export_trajectory_html

        export_trajectory_html(mech, result.time, result.q, args.html)
    if args.json:
        out = result.to_json()
        out["mechanism"] = mechanism_label(args)
        print(json.dumps({key: out[key] for key in JSON_KEYS}))
        return 0
    print(trajectory_summary(result=result))
    for label, name in ((args.plot, "plot"), (args.html, "animation")):
        if label:
            print(f"  {name} written to {label}")
    return 0
