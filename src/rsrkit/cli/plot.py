"""``rsrkit plot``: write a figure (PNG, SVG or PDF, by the extension) of a mechanism's
kinematics: a 3-RSR design, or any model folder (--model)."""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from ..core.analysis.motor_sweep import followed_sweep
from ..core.analysis.workspace import reachable_cloud
from ..core.mechanism import Mechanism
from ..core.solve.conditioning import passive_singular_values
from ..demo_outputs import error_figure
from ..errors import ParameterError
from ..limits import MAX_PLOT_FRAMES, MAX_SLICE_SAMPLES, MAX_WORKSPACE_SAMPLES
from ..rsr.platform_pose import platform_pose_series
from ..rsr.sweep import SWEEP_FRAMES, closed_configurations, sweep_input_values
from ..rsr.workspace_slice import SLICE_SAMPLES, SLICE_SPAN, workspace_slice
from ..viz.plots import (
    HEIGHT,
    WIDTH,
    plot_pose,
    plot_singular_values,
    plot_workspace,
    save_figure,
)
from ._robot import as_stack, mechanism
from .motors import motor_inputs, motor_kinds
from .options import (
    add_input_arguments,
    add_mechanism_arguments,
    add_model_arguments,
    check_count,
    check_number,
    count,
    number,
    uses_model,
)

__all__ = [
    "CLOUD_SAMPLES",
    "HELP",
    "KINDS",
    "MAX_PIXELS",
    "MIN_PIXELS",
    "NAME",
    "add_arguments",
    "figure",
    "run",
]

NAME = "plot"
HELP = "plot the platform pose or the singular values along the sweep, or a workspace"

KINDS = {
    "pose": "inputs and platform height, tilt, centre (--model: frame positions) along the "
    "built-in sweep",
    "singular": "singular values of the passive constraint block along the built-in sweep",
    "workspace": "top-platform height and tilt over a grid of inputs 1 and 2 (--model: the "
    "reachable cloud of a frame)",
    "error": "3-RSR: top-platform position, Pinocchio solve vs the closed form, along the sweep",
}
#: Default samples of the reachable cloud of --model workspace plots.
CLOUD_SAMPLES = 1000
#: Smallest and largest --width / --height [px] (a 10 000 px square PNG is ~400 MB in
#: memory while drawn).
MIN_PIXELS, MAX_PIXELS = 100, 10_000


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "kind", choices=list(KINDS), help="; ".join(f"{k}: {v}" for k, v in KINDS.items())
    )
    parser.add_argument(
        "--out",
        required=True,
        metavar="FILE",
        help="figure to write; the extension names the format (.png, .svg, .pdf)",
    )
    parser.add_argument(
        "--width",
        type=count,
        default=WIDTH,
        metavar="PX",
        help=f"image width ({MIN_PIXELS}..{MAX_PIXELS}, default {WIDTH})",
    )
    parser.add_argument(
        "--height",
        type=count,
        default=HEIGHT,
        metavar="PX",
        help=f"image height ({MIN_PIXELS}..{MAX_PIXELS}, default {HEIGHT})",
    )
    add_mechanism_arguments(parser)
    add_model_arguments(parser)
    add_input_arguments(parser)
    parser.add_argument(
        "--frame", nargs="+", metavar="NAME", help="--model: frames to plot (default end effectors)"
    )
    parser.add_argument(
        "--frames",
        type=count,
        default=SWEEP_FRAMES,
        metavar="N",
        help=f"samples along the sweep (2..{MAX_PLOT_FRAMES})",
    )
    parser.add_argument(
        "--span",
        type=number,
        metavar="A",
        help=f"workspace: half-width of the grid [rad, or deg with --deg], at most pi "
        f"(default {math.degrees(SLICE_SPAN):g} deg)",
    )
    parser.add_argument(
        "--samples",
        type=count,
        metavar="N",
        help=f"workspace: grid size per input (default {SLICE_SAMPLES}, at most "
        f"{MAX_SLICE_SAMPLES}); --model: motor samples (default {CLOUD_SAMPLES})",
    )
    parser.add_argument(
        "--seed", type=count, default=0, help="--model workspace: random seed (0..2^63-1)"
    )


def _model_figure(kind: str, mech: Mechanism, args: argparse.Namespace):
    """The figures of any mechanism (--model)."""
    from ..core.solve.conditioning import passive_singular_values as singular
    from ..viz.frame_plots import plot_cloud, plot_frames_along

    size = {"width": args.width, "height": args.height}
    if args.beta is not None or args.beta2 is not None or args.span is not None:
        raise ParameterError("--beta/--beta2/--span are 3-RSR options; not with --model")
    if kind == "error":
        raise ParameterError("plot error compares with the 3-RSR closed form: not for --model")
    if kind == "workspace":
        samples = CLOUD_SAMPLES if args.samples is None else args.samples
        check_count(samples, "--samples", 1, MAX_WORKSPACE_SAMPLES)
        check_count(args.seed, "--seed", 0, 2**63 - 1)
        frame = args.frame[0] if args.frame else None
        return plot_cloud(reachable_cloud(mech, frame, samples, seed=args.seed), **size)
    names = mech.check_frames(args.frame) if args.frame else mech.end_effectors
    motors, solutions, scale = followed_sweep(mech, frames=args.frames, names=names)
    if scale < 1.0:
        print(
            f"{mech.name}: the motor sweep was scaled by {scale:g} to stay where forward "
            "kinematics answers (joint limits, assembly mode)",
            file=sys.stderr,
        )
    s = np.linspace(0.0, 2.0 * math.pi, len(solutions))
    xlabel = "sweep phase s [rad]"
    if kind == "pose":
        positions = {n: np.array([sol.frames[n].translation for sol in solutions]) for n in names}
        return plot_frames_along(
            s,
            motors,
            positions,
            motor_names=mech.actuation.motors,
            angular=motor_kinds(mech),
            xlabel=xlabel,
            title=f"{mech.name}: frames along the motor sweep",
            **size,
        )
    sigma = np.array([singular(mech, sol.q) for sol in solutions])
    title = f"{mech.name}: passive constraint block along the motor sweep"
    return plot_singular_values(s, sigma, xlabel=xlabel, title=title, **size)


def figure(kind: str, mech: Mechanism, args: argparse.Namespace):
    """The figure of ``kind`` for ``mech`` with the options in ``args``."""
    check_count(args.frames, "--frames", 2, MAX_PLOT_FRAMES)
    check_count(args.width, "--width", MIN_PIXELS, MAX_PIXELS)
    check_count(args.height, "--height", MIN_PIXELS, MAX_PIXELS)
    check_count(args.seed, "--seed", 0, 2**63 - 1)
    if kind != "workspace":
        for flag, value in (("--samples", args.samples), ("--span", args.span)):
            if value is not None:
                raise ParameterError(f"{flag} applies to the workspace plot only")
    if uses_model(args):
        return _model_figure(kind, mech, args)
    mech = as_stack(mech)  # the 3-RSR design of the mechanism arguments
    if args.frame is not None:
        raise ParameterError("--frame goes with --model FOLDER")
    centre = motor_inputs(args, mech)
    size = {"width": args.width, "height": args.height}
    xlabel = "sweep phase s [rad]"
    if kind == "workspace":
        samples = SLICE_SAMPLES if args.samples is None else args.samples
        check_count(samples, "--samples", 2, MAX_SLICE_SAMPLES)
        span = SLICE_SPAN if args.span is None else args.span
        top = 180.0 if args.deg and args.span is not None else math.pi  # a motor's whole turn
        check_number(span, "--span", "deg" if args.deg else "rad", low=0.0, high=top, low_open=True)
        span = math.radians(span) if args.deg and args.span is not None else span
        ws = workspace_slice(mech, span=span, samples=samples, centre=centre)
        return plot_workspace(ws, title=f"{mech.name}: workspace slice (top platform)", **size)
    if args.span is not None:
        raise ParameterError("--span applies to the workspace plot only")
    inputs = sweep_input_values(mech, frames=args.frames, centre=centre)
    configurations = closed_configurations(mech, inputs)
    s = np.linspace(0.0, 2.0 * math.pi, len(configurations))
    if kind == "error":
        return error_figure(mech, inputs, configurations, s, xlabel)
    if kind == "pose":
        series = platform_pose_series(mech, configurations)
        title = f"{mech.name}: platform pose along the sweep"
        motors = mech.actuation.motors
        return plot_pose(s, inputs, series, motors=motors, xlabel=xlabel, title=title, **size)
    sigma = np.array([passive_singular_values(mech, q) for q in configurations])
    title = f"{mech.name}: passive constraint block along the sweep"
    return plot_singular_values(s, sigma, xlabel=xlabel, title=title, **size)


def run(args: argparse.Namespace) -> int:
    mech = mechanism(args)
    print(save_figure(figure(args.kind, mech, args), args.out))
    return 0
