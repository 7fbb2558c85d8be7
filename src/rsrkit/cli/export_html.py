"""``rsrkit export-html``: write one self-contained, offline HTML page of a mechanism."""

from __future__ import annotations

import argparse
import sys

from ._robot import mechanism
from .configurations import screw_axes, shown_configurations
from .options import (
    add_host_argument,
    add_input_arguments,
    add_mechanism_arguments,
    add_model_arguments,
    add_motor_arguments,
    add_screw_arguments,
)

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "export-html"
HELP = "write a self-contained HTML page (no server needed) showing the mechanism"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", required=True, metavar="FILE.html", help="page to write")
    add_mechanism_arguments(parser)
    add_model_arguments(parser)
    add_input_arguments(parser)
    add_motor_arguments(parser, deg=False)  # --deg comes with the 3-RSR inputs
    parser.add_argument(
        "--animate",
        action="store_true",
        help="animate the built-in sweep around the inputs (--model: every motor swings "
        "around its home value)",
    )
    add_screw_arguments(parser)
    add_host_argument(parser)


def run(args: argparse.Namespace) -> int:
    from .._compat.meshcat import check_viewer_host
    from .._hosts import exposure_warning
    from ..viz.html_export import export_html  # meshcat is imported on use: faster CLI start

    host = check_viewer_host(args.host)  # the page's meshcat server: a bad host fails first
    warning = exposure_warning(host)
    if warning:
        print(f"rsrkit export-html: {warning}", file=sys.stderr, flush=True)
    mech = mechanism(args)
    q, frames = shown_configurations(args, mech)
    screws = screw_axes(args, mech, q)
    if frames is not None:
        # The axes move with the mechanism: computed at every frame of the animation.
        per_frame = [screw_axes(args, mech, f) for f in frames] if screws else None
        path = export_html(mech, args.out, configurations=frames, host=host, frame_screws=per_frame)
    else:
        path = export_html(mech, args.out, q, screws=screws, host=host)
    print(path)
    return 0
