"""``rsrkit explore``: drive a mechanism from the browser (motor sliders, live solve)."""

from __future__ import annotations

import argparse
import signal
import sys

from .options import add_host_argument, add_mechanism_arguments, add_model_arguments, mechanism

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


def _stop(signum: int, _frame) -> None:
    raise SystemExit(128 + signum)


def run(args: argparse.Namespace) -> int:
    from ..viz.explorer import ExplorerServer  # meshcat and tornado on use: faster CLI start

    mech = mechanism(args)
    server = ExplorerServer(mech, host=args.host, port=args.port)
    # SIGTERM and SIGHUP end the server like Ctrl-C does: the port is released on the way.
    previous = {s: signal.signal(s, _stop) for s in (signal.SIGTERM, signal.SIGHUP)}
    try:
        print(f"{mech.name}: {server.url}", flush=True)
        print("serving; press Ctrl-C to stop", file=sys.stderr, flush=True)
        server.serve()
    finally:
        server.stop()
        for s, handler in previous.items():
            signal.signal(s, handler)
    return 0
