"""``rsrkit workspace``: sweep the inputs, classify, report the reachable workspace."""

from __future__ import annotations

import argparse
import json

from ..errors import ParameterError
from ..reports import format_reports
from ..rsr.workspace import BAND_WIDTH, METHODS, workspace_of
from .options import add_mechanism_arguments, mechanism, mechanism_label

NAME = "workspace"
HELP = "reachable workspace of a coupled stack: heights, tilts, volume"

#: Keys of the --json object.
JSON_KEYS = (
    "mechanism",
    "layers",
    "method",
    "samples",
    "counts",
    "reachable_fraction",
    "height_range",
    "max_tilt",
    "max_tilt_by_height",
    "max_parasitic",
    "volume",
    "volume_error",
    "hull_volume",
    "elapsed",
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser, choices=("single", "double"))
    parser.add_argument(
        "--samples", type=int, default=100_000, metavar="N", help="input samples (default 1e5)"
    )
    parser.add_argument("--method", choices=METHODS, default="random", help="random or grid")
    parser.add_argument("--seed", type=int, default=0, help="random seed")
    parser.add_argument(
        "--band", type=float, default=BAND_WIDTH, metavar="M", help="height band width [m]"
    )
    parser.add_argument(
        "--volume-points",
        type=int,
        default=20_000,
        metavar="N",
        help="Monte Carlo points of the volume (0: skip)",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON object (SI units)")
    parser.add_argument("--plot", metavar="FILE.png", help="write tilt/parasitic per height band")


def run(args: argparse.Namespace) -> int:
    mech = mechanism(args)
    if args.samples < 1:
        raise ParameterError(f"--samples must be >= 1, got {args.samples}")
    if args.volume_points < 0:
        raise ParameterError(f"--volume-points must be >= 0, got {args.volume_points}")
    report = workspace_of(
        mech,
        args.samples,
        method=args.method,
        seed=args.seed,
        band_width=args.band,
        volume_points=args.volume_points,
    )
    if args.plot:
        from ..viz.motion_plots import plot_workspace

        plot_workspace([report], args.plot)
    if args.json:
        out = report.to_json()
        out["mechanism"] = mechanism_label(args)
        print(json.dumps({key: out[key] for key in JSON_KEYS}))
        return 0
    print(format_reports([report]))
    print(f"  classified: {report.counts}; {report.elapsed:.2f} s")
    if args.plot:
        print(f"  plot written to {args.plot}")
    return 0
