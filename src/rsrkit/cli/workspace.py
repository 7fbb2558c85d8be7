"""``rsrkit workspace``: sweep the inputs, classify, report the reachable workspace (a
coupled 3-RSR stack in closed form; any model folder by sampling its motors)."""

from __future__ import annotations

import argparse

from .._canonical import canonical_json
from ..errors import ParameterError
from ..limits import MAX_HEIGHT_BANDS, MAX_WORKSPACE_SAMPLES
from ..reports import format_reports
from ..rsr.parameters import highest_top
from ..rsr.workspace import BAND_WIDTH, METHODS, workspace_of
from ._robot import mechanism, mechanism_label, model_label, stack
from .options import (
    MAX_DIMENSION,
    add_mechanism_arguments,
    add_model_arguments,
    check_count,
    check_number,
    count,
    number,
    uses_model,
)

__all__ = [
    "HELP",
    "JSON_KEYS",
    "MODEL_JSON_KEYS",
    "MODEL_SAMPLES",
    "NAME",
    "VOLUME_POINTS",
    "add_arguments",
    "run",
]

NAME = "workspace"
HELP = (
    "reachable workspace: heights, tilts and volume of a coupled 3-RSR stack, or the "
    "reachable cloud of a frame of any model (--model)"
)
#: Default motor samples of --model.
MODEL_SAMPLES = 2000
#: Default Monte Carlo points of the 3-RSR volume.
VOLUME_POINTS = 20_000
#: Keys of the --model --json object.
MODEL_JSON_KEYS = (
    "model",
    "frame",
    "samples",
    "reached",
    "reachable_fraction",
    "failures",
    "dimension",
    "measure",
    "measure_unit",
    "bounds",
    "elapsed",
    "seconds",
    "held",
    "notes",
)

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
    add_model_arguments(parser)
    parser.add_argument(
        "--samples",
        type=count,
        metavar="N",
        help=f"input samples (default 1e5; --model: {MODEL_SAMPLES}; at most "
        f"{MAX_WORKSPACE_SAMPLES:.0e})",
    )
    parser.add_argument("--method", choices=METHODS, help="random (default) or grid (3-RSR)")
    parser.add_argument("--seed", type=count, default=0, help="random seed (>= 0)")
    parser.add_argument("--frame", metavar="NAME", help="--model: the frame whose reach is sampled")
    parser.add_argument(
        "--band",
        type=number,
        metavar="M",
        help=f"3-RSR: height band width [m], in (0, {MAX_DIMENSION:g}] (default {BAND_WIDTH:g})",
    )
    parser.add_argument(
        "--volume-points",
        type=count,
        metavar="N",
        help=f"3-RSR: Monte Carlo points of the volume, 0..{MAX_WORKSPACE_SAMPLES:.0e} (0: skip; "
        f"default {VOLUME_POINTS})",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON object (SI units)")
    parser.add_argument(
        "--plot",
        metavar="FILE",
        help="write a figure (.png, .svg, .pdf): tilt/parasitic per height band, or the "
        "reachable cloud (--model)",
    )


def _run_model(args: argparse.Namespace) -> int:
    from ..core.analysis.workspace import reachable_cloud

    given = [
        flag
        for flag, value in (
            ("--method", args.method),
            ("--band", args.band),
            ("--volume-points", args.volume_points),
        )
        if value is not None
    ]
    if given:
        raise ParameterError(
            f"{', '.join(given)}: for the 3-RSR closed-form sweep, not --model (a model's "
            "cloud takes --samples, --seed and --frame)"
        )
    samples = check_count(
        MODEL_SAMPLES if args.samples is None else args.samples,
        "--samples",
        1,
        MAX_WORKSPACE_SAMPLES,
    )
    mech = mechanism(args)
    cloud = reachable_cloud(mech, args.frame, samples, seed=args.seed)
    if cloud.reached == 0:
        raise ParameterError(
            f"{mech.name}: none of the {samples} motor samples closed ({cloud.failures}); "
            "check the motor limits or give more samples"
        )
    if args.plot:
        from ..viz.frame_plots import plot_cloud
        from ..viz.plots import save_figure

        save_figure(plot_cloud(cloud), args.plot)
    if args.json:
        out = cloud.to_json()
        out["model"] = model_label(args, mech)
        print(canonical_json({key: out[key] for key in MODEL_JSON_KEYS}))
        return 0
    units = {0: "", 1: "m", 2: "m^2", 3: "m^3"}[cloud.dimension]
    lo, hi = cloud.bounds
    print(
        f"{mech.name}: {cloud.frame} reached in {cloud.reached} of {cloud.samples} motor "
        f"samples ({100.0 * cloud.reached / cloud.samples:.1f} %; the loops closed, "
        "collisions not checked)"
    )
    print(
        "  bounds x [{:.2f}, {:.2f}] y [{:.2f}, {:.2f}] z [{:.2f}, {:.2f}] mm".format(
            *(1e3 * v for pair in zip(lo, hi, strict=True) for v in pair)
        )
    )
    size = "n/a" if cloud.measure is None else f"{cloud.measure:.4g} {units}"
    print(f"  the cloud spans {cloud.dimension} dimension(s); convex hull {size}")
    if cloud.held:
        print(f"  held at home (they cannot move {cloud.frame}): {', '.join(cloud.held)}")
    if cloud.failures:
        print(f"  not closed: {cloud.failures}")
    spent = ", ".join(
        f"{key} {seconds:.2f} s ({count}, {seconds / max(count, 1):.3g} s each)"
        for key, seconds in cloud.seconds.items()
        for count in [cloud.reached if key == "reached" else cloud.failures.get(key, 0)]
    )
    print(f"  {cloud.elapsed:.2f} s" + (f": {spent}" if spent else ""))
    for note in cloud.notes:
        print(f"  note: {note}")
    if args.plot:
        print(f"  plot written to {args.plot}")
    return 0


def run(args: argparse.Namespace) -> int:
    check_count(args.seed, "--seed", 0, 2**32 - 1)
    if args.volume_points is not None:
        check_count(args.volume_points, "--volume-points", 0, MAX_WORKSPACE_SAMPLES)
    if args.band is not None:
        check_number(args.band, "--band", "m", low=0.0, high=MAX_DIMENSION, low_open=True)
    if uses_model(args):
        return _run_model(args)
    if args.frame is not None:
        raise ParameterError("--frame goes with --model FOLDER")
    if args.uncoupled and args.layers != 1:
        raise ParameterError(
            "this workspace is a coupled stack's: drop --uncoupled (--mechanism single or "
            "double, or --layers N)"
        )
    band = BAND_WIDTH if args.band is None else args.band
    volume_points = VOLUME_POINTS if args.volume_points is None else args.volume_points
    samples = check_count(
        100_000 if args.samples is None else args.samples, "--samples", 1, MAX_WORKSPACE_SAMPLES
    )
    method = args.method or "random"
    if method == "grid":
        n = max(1, round(samples ** (1.0 / 3.0)))
        if n < 3:
            raise ParameterError(
                f"--method grid --samples {samples}: the grid is n^3 with n = round(samples^(1/3)) "
                f"= {n}; give at least 27 samples (3 per input)"
            )
    mech = stack(args)
    height = highest_top(mech.design.layers, mech.design.layer.link_length)  # heights' bound
    if height / band > MAX_HEIGHT_BANDS:
        raise ParameterError(
            f"--band {band:g} m would cut the heights (up to {height:.3g} m) into more than "
            f"{MAX_HEIGHT_BANDS} bands; give at least {height / MAX_HEIGHT_BANDS:.3g} m"
        )
    report = workspace_of(
        mech,
        samples,
        method=method,
        seed=args.seed,
        band_width=band,
        volume_points=volume_points,
    )
    if args.plot:
        from ..viz.motion_plots import plot_workspace

        plot_workspace([report], args.plot)
    if args.json:
        out = report.to_json()
        out["mechanism"] = mechanism_label(args)
        print(canonical_json({key: out[key] for key in JSON_KEYS}))
        return 0
    print(format_reports([report]))
    print(f"  classified: {report.counts}; {report.elapsed:.2f} s")
    if args.plot:
        print(f"  plot written to {args.plot}")
    return 0
