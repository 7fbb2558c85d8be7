"""``rsrkit explore``: drive a mechanism from the browser (motor sliders, live solve)."""

from __future__ import annotations

import argparse
import sys

from ._robot import mechanism
from .options import add_host_argument, add_mechanism_arguments, add_model_arguments

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "explore"
HELP = (
    "serve an interactive explorer (motor and task sliders, live closed-loop solve, "
    "readouts) on 127.0.0.1 and print its URL; Ctrl-C stops it"
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser)
    add_model_arguments(parser)
    parser.add_argument(
        "--port",
        type=int,
        default=0,
        metavar="P",
        help="port to listen on, 0..65535 (default 0: any free)",
    )
    add_host_argument(parser)


def run(args: argparse.Namespace) -> int:
    from .._hosts import check_host, exposure_warning
    from ..viz.explorer import ExplorerServer  # meshcat and tornado on use: faster CLI start

    host = check_host(args.host)  # before the model loads: a bad host fails at once
    mech = mechanism(args)
    server = ExplorerServer(mech, host=host, port=args.port)
    try:
        warning = exposure_warning(host)
        if warning:
            print(f"rsrkit explore: {warning}", file=sys.stderr, flush=True)
        print(f"{mech.name}: {server.url}", flush=True)
        print("serving; press Ctrl-C to stop", file=sys.stderr, flush=True)
        # Ctrl-C (130), SIGTERM and SIGHUP (128 + signal) stop it, even during a solve.
        signum = server.serve()
    finally:
        server.stop()
    return 0 if signum is None else 128 + signum
