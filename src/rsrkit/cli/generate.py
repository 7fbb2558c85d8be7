"""``rsrkit generate``: write model folders (robot.urdf + robot.yaml)."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..core.io.folder import write_models
from ..core.io.sidecar import read_sidecar
from ..errors import ParameterError, RsrkitError
from ..limits import MAX_LAYERS
from ..rsr.generator import generate
from ..rsr.parameters import StackDesign
from ..rsr.registry import MODELS, design_of, models_dir
from ._robot import layer_parameters
from .options import add_dimension_arguments, check_count, count

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "generate"
HELP = (
    "write rsr_single, rsr_double and rsr_double_uncoupled (or one N-layer stack) as "
    "URDF + YAML folders"
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", default="urdf", metavar="DIR", help="output folder (default urdf)")
    add_dimension_arguments(parser)
    parser.add_argument(
        "--layers",
        type=count,
        metavar="N",
        help=f"write one stack of N layers (1..{MAX_LAYERS}) instead of the three models",
    )
    parser.add_argument(
        "--uncoupled", action="store_true", help="with --layers: every layer has its own inputs"
    )
    parser.add_argument(
        "--force",
        action="store_true",
        help="replace model folders that hold a different design (never done silently)",
    )


def _designs(args: argparse.Namespace) -> list[StackDesign]:
    params = layer_parameters(args)
    if args.layers is None:
        if args.uncoupled:
            raise ParameterError("--uncoupled goes with --layers N")
        return [StackDesign(params, d.layers, d.coupled) for d in MODELS.values()]
    layers = check_count(args.layers, "--layers", 1, MAX_LAYERS)
    return [StackDesign(params, layers, not args.uncoupled)]


def _recorded(folder: Path) -> StackDesign | str | None:
    """The design recorded in ``folder/robot.yaml``; "foreign" when it is not a 3-RSR."""
    try:
        return design_of(read_sidecar(folder / "robot.yaml"), str(folder)) or "foreign"
    except RsrkitError:
        return "foreign"


def _refuse_overwrites(designs: list[StackDesign], out: Path) -> None:
    """Custom designs never replace different models unless --force says so."""
    for design in designs:
        folder = out / design.name
        if not (folder / "robot.yaml").is_file():
            continue
        recorded = _recorded(folder)
        if recorded == design:
            continue
        what = (
            "a robot that is not this 3-RSR design"
            if recorded == "foreign"
            else "a different design"
        )
        shipped = " (the models rsrkit.load ships)" if _same(out, models_dir()) else ""
        raise ParameterError(
            f"{folder}{shipped} holds {what}; writing {_describe(design)} would replace it: "
            "give a new folder (--out DIR) or pass --force"
        )


def _same(a: Path, b: Path) -> bool:
    try:
        return a.resolve() == b.resolve()
    except OSError:
        return False


def _describe(design: StackDesign) -> str:
    p = design.layer
    return (
        f"{design.name} (R = {p.base_radius * 1e3:g} mm, l = {p.link_length * 1e3:g} mm, "
        f"{design.layers} layer(s))"
    )


def run(args: argparse.Namespace) -> int:
    designs = _designs(args)
    out = Path(args.out)
    check = None
    if not args.force:
        _refuse_overwrites(designs, out)  # before touching anything,
        check = lambda folder: _refuse_overwrites(designs, folder)  # noqa: E731 - and locked
    for folder in write_models([generate(d) for d in designs], out, check):
        print(folder)
    return 0
