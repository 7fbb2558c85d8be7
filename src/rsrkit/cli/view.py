"""``rsrkit view``: show a mechanism in the browser and serve until interrupted."""

from __future__ import annotations

import argparse
import signal
import sys
import time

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

NAME = "view"
HELP = "start a meshcat viewer (127.0.0.1 unless --host), print its URL and serve until Ctrl-C"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser)
    add_model_arguments(parser)
    add_input_arguments(parser)
    add_motor_arguments(parser, deg=False)  # --deg comes with the 3-RSR inputs
    parser.add_argument(
        "--animate",
        action="store_true",
        help="loop the built-in sweep around the inputs (--model: every motor swings around "
        "its home value)",
    )
    add_screw_arguments(parser)
    parser.add_argument(
        "--no-markers", action="store_true", help="bodies only: no frame triads, no knee markers"
    )
    add_host_argument(parser)


def _stop(signum: int, _frame) -> None:
    raise SystemExit(128 + signum)


def run(args: argparse.Namespace) -> int:
    from .._compat.meshcat import check_viewer_host
    from .._hosts import exposure_warning
    from ..viz.viewer import show  # meshcat is imported on use: the CLI starts faster

    host = check_viewer_host(args.host)  # before the model loads: a bad host fails at once
    mech = mechanism(args)
    q, frames = shown_configurations(args, mech)
    screws = screw_axes(args, mech, q)
    # Animated, the axes move with the mechanism: computed at every frame of the sweep.
    per_frame = [screw_axes(args, mech, f) for f in frames] if frames and screws else None
    markers = not args.no_markers
    # SIGTERM and SIGHUP (the terminal closed) end the process like Ctrl-C does, through
    # the finally block below; the server also exits by itself if this process is killed.
    previous = {s: signal.signal(s, _stop) for s in (signal.SIGTERM, signal.SIGHUP)}
    viewer = show(mech, q, screws=screws, triads=markers, knees=markers, host=host)
    try:
        warning = exposure_warning(host)
        if warning:
            print(f"rsrkit view: {warning}", file=sys.stderr, flush=True)
        if frames is not None:
            viewer.frame(frames)
            viewer.play(frames, screws=per_frame)
        print(f"{mech.name}: {viewer.url}", flush=True)
        print("serving; press Ctrl-C to stop", file=sys.stderr, flush=True)
        while True:
            time.sleep(3600.0)
    finally:
        viewer.close()
        for s, handler in previous.items():
            signal.signal(s, handler)
