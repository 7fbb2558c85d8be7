"""The ``rsrkit`` command line: one module per subcommand.

Each subcommand module defines ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``. Errors are reported as one line on stderr with a non-zero exit
code (2 for bad input), never as a traceback: rsrkit's own errors, and also the ones a
hostile value can still provoke deeper down (an overflow, a recursion limit, memory),
which are named as internal limits. Every output option is checked before the command
runs (``rsrkit.cli.outputs``: writable, never one of the command's inputs). A closed
output pipe (``rsrkit demo | head -1``) ends
the command quietly. Usage errors are one line too, pointing at the subcommand's ``--help``.

From Python, ``main(["dof", "--mechanism", "double", "--json"])`` runs a command in this
process and returns its exit code, as the ``rsrkit`` command would exit.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
from collections.abc import Sequence
from importlib import import_module

import numpy as np

from .. import __version__
from ..core.solve.native import held_notice
from ..errors import RsrkitError
from ..limits import MAX_ERROR_CHARS
from .advice import for_command_line
from .options import Parser, check_dimensions
from .outputs import check_paths
from .progress import for_command

__all__ = ["SUBCOMMANDS", "build_parser", "main"]

#: Subcommand modules, in the order ``rsrkit --help`` lists them.
SUBCOMMANDS = (
    "demo",
    "generate",
    "fk",
    "ik",
    "dof",
    "trajectory",
    "workspace",
    "design",
    "view",
    "explore",
    "export_html",
    "plot",
    "export_mjcf",
    "torques",
    "convert",
    "calibrate",
    "calibrate_plan",
)


#: ``np.float64(0.5)`` -> ``0.5`` in messages.
_NUMPY_SCALAR = re.compile(r"np\.(?:float|int|uint|bool_?)\d*\(([^()]*)\)")


class _Version(argparse.Action):
    """``--version``: one unwrapped line (argparse's own action wraps it at 80 columns)."""

    def __call__(self, parser, namespace, values, option_string=None):
        from .. import compiled_status

        print(f"rsrkit {__version__}; {compiled_status()}")
        parser.exit()


def build_parser() -> argparse.ArgumentParser:
    """The ``rsrkit`` argument parser, one subparser per module of ``SUBCOMMANDS``."""
    parser = Parser(
        prog="rsrkit",
        description="Closed-loop mechanisms on Pinocchio (the 3-RSR stacks of the paper, and "
        "any robot.urdf + robot.yaml folder): models, kinematics, DOF analysis, motion.",
    )
    parser.add_argument(
        "--version", action=_Version, nargs=0, help="the version and the forward-kinematics path"
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in SUBCOMMANDS:
        module = import_module(f"{__name__}.{name}")
        p = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(_run=module.run, _parser=p)
    return parser


def _one_line(text: str) -> str:
    """The message on one line, numpy scalars shown as numbers, capped in length."""
    line = _NUMPY_SCALAR.sub(r"\1", " ".join(str(text).split()))
    if len(line) > MAX_ERROR_CHARS:
        line = line[: MAX_ERROR_CHARS - 3] + "..."
    return line


def _report(command: str, message: str) -> int:
    try:
        print(f"rsrkit {command}: error: {_one_line(message)}", file=sys.stderr, flush=True)
    except (BrokenPipeError, OSError):
        pass
    return 2


def _quiet_pipe() -> int:
    """stdout's reader went away: point stdout at /dev/null so that the interpreter's
    final flush does not raise again, and exit like a killed pipe writer."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
    return 141


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line ``argv`` (default ``sys.argv[1:]``) in this process.

    Returns:
        The exit code: 0 on success, 2 for bad input (one line on stderr, never a
        traceback), 130 on Ctrl-C, 141 when stdout's reader went away. A usage error
        and ``--help`` leave through argparse's ``SystemExit`` (code 2, and 0).
    """
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:  # reported by the subcommand, with its own usage
        args._parser.error(f"unrecognized arguments: {' '.join(extra)}")
    command = args.command
    try:
        check_paths(args)  # before any work: readable inputs; outputs writable, not inputs
        check_dimensions(args)  # --base-radius / --link-length, named as typed
        # the notice of an install without the engine waits for success: an error stays
        # one line
        with for_command(args), held_notice() as notices:  # progress bars on a terminal
            code = int(args._run(args) or 0)
        sys.stdout.flush()  # a closed pipe shows here, not at the interpreter's exit
        for line in notices:
            print(line, file=sys.stderr)
        return code
    except RsrkitError as exc:
        return _report(command, for_command_line(str(exc), args))
    except BrokenPipeError:
        return _quiet_pipe()
    except KeyboardInterrupt:
        return 130
    except OverflowError as exc:
        return _report(command, f"a value is too large to compute with ({exc})")
    except MemoryError:
        return _report(command, "out of memory: use smaller values (see rsrkit.limits)")
    except RecursionError:
        return _report(command, "input nested too deeply to process")
    except (np.linalg.LinAlgError, FloatingPointError) as exc:
        return _report(command, f"numerical failure ({exc}); the values given are degenerate")


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
