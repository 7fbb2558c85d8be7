"""``rsrkit plot``: write a PNG figure of a mechanism's kinematics."""

from __future__ import annotations

import argparse
import math

import numpy as np

from ..core.mechanism import Mechanism
from ..core.solve.conditioning import passive_singular_values
from ..demo_outputs import error_figure
from ..errors import ParameterError
from ..rsr.platform_pose import platform_pose_series
from ..rsr.sweep import SWEEP_FRAMES, closed_configurations, sweep_input_values
from ..rsr.workspace_slice import SLICE_SAMPLES, SLICE_SPAN, workspace_slice
from ..viz.plots import HEIGHT, WIDTH, plot_pose, plot_singular_values, plot_workspace, save_png
from .options import add_input_arguments, add_mechanism_arguments, mechanism, motor_inputs

NAME = "plot"
HELP = "plot the platform pose or the singular values along the sweep, or a workspace slice"

KINDS = {
    "pose": "inputs and platform height, tilt, centre along the built-in sweep",
    "singular": "singular values of the passive constraint block along the built-in sweep",
    "workspace": "top-platform height and tilt over a grid of inputs 1 and 2",
    "error": "top-platform position, Pinocchio solve vs the closed form, along the sweep",
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "kind", choices=list(KINDS), help="; ".join(f"{k}: {v}" for k, v in KINDS.items())
    )
    parser.add_argument("--out", required=True, metavar="FILE.png", help="PNG file to write")
    parser.add_argument("--width", type=int, default=WIDTH, metavar="PX", help="image width")
    parser.add_argument("--height", type=int, default=HEIGHT, metavar="PX", help="image height")
    add_mechanism_arguments(parser)
    add_input_arguments(parser)
    parser.add_argument(
        "--frames", type=int, default=SWEEP_FRAMES, metavar="N", help="samples along the sweep"
    )
    parser.add_argument(
        "--span",
        type=float,
        metavar="A",
        help=f"workspace: half-width of the grid [rad, or deg with --deg] "
        f"(default {math.degrees(SLICE_SPAN):g} deg)",
    )
    parser.add_argument(
        "--samples", type=int, default=SLICE_SAMPLES, metavar="N", help="workspace: grid size"
    )


def figure(kind: str, mech: Mechanism, args: argparse.Namespace):
    """The figure of ``kind`` for ``mech`` with the options in ``args``."""
    centre = motor_inputs(args, mech)
    size = {"width": args.width, "height": args.height}
    xlabel = "sweep phase s [rad]"
    if kind == "workspace":
        span = SLICE_SPAN if args.span is None else args.span
        span = math.radians(span) if args.deg and args.span is not None else span
        ws = workspace_slice(mech, span=span, samples=args.samples, centre=centre)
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
    print(save_png(figure(args.kind, mech, args), args.out))
    return 0
