"""The ``rsrkit`` command line: one module per subcommand.

Each subcommand module defines ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``. Errors are reported as one line on stderr with a non-zero exit
code (2 for bad input), never as a traceback.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from importlib import import_module

from ..errors import RsrkitError

#: Subcommand modules, in the order ``rsrkit --help`` lists them.
SUBCOMMANDS = (
    "demo",
    "generate",
    "fk",
    "ik",
    "dof",
    "trajectory",
    "workspace",
    "view",
    "export_html",
    "plot",
    "export_mjcf",
)


class _Version(argparse.Action):
    """``--version``: one unwrapped line (argparse's own action wraps it at 80 columns)."""

    def __call__(self, parser, namespace, values, option_string=None):
        from .. import __version__, native_status

        print(f"rsrkit {__version__}; {native_status()}")
        parser.exit()


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="rsrkit",
        description="3-RSR parallel mechanisms on Pinocchio: models, kinematics, DOF analysis.",
    )
    parser.add_argument(
        "--version", action=_Version, nargs=0, help="the version and the forward-kinematics path"
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in SUBCOMMANDS:
        module = import_module(f"{__name__}.{name}")
        p = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args._run(args) or 0)
    except RsrkitError as exc:
        print(f"rsrkit {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
