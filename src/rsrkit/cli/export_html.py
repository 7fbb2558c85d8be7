"""``rsrkit export-html``: write one self-contained, offline HTML page of a mechanism."""

from __future__ import annotations

import argparse

from ..rsr.sweep import closed_configuration, sweep_inputs
from .options import (
    add_host_argument,
    add_input_arguments,
    add_mechanism_arguments,
    add_screw_arguments,
    mechanism,
    motor_inputs,
    screw_axes,
)

NAME = "export-html"
HELP = "write a self-contained HTML page (no server needed) showing the mechanism"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", required=True, metavar="FILE.html", help="page to write")
    add_mechanism_arguments(parser)
    add_input_arguments(parser)
    parser.add_argument(
        "--animate", action="store_true", help="animate the built-in sweep around the inputs"
    )
    add_screw_arguments(parser)
    add_host_argument(parser)


def run(args: argparse.Namespace) -> int:
    from ..viz.html_export import export_html  # meshcat is imported on use: faster CLI start

    mech = mechanism(args)
    beta = motor_inputs(args, mech)
    q = mech.q0 if beta is None else closed_configuration(mech, beta)
    screws = screw_axes(args, mech, q)
    if args.animate:
        frames = sweep_inputs(mech, centre=beta)
        # The axes move with the mechanism: computed at every frame of the sweep.
        per_frame = [screw_axes(args, mech, f) for f in frames] if screws else None
        path = export_html(
            mech, args.out, configurations=frames, host=args.host, frame_screws=per_frame
        )
    else:
        path = export_html(mech, args.out, q, screws=screws, host=args.host)
    print(path)
    return 0
