"""Arguments shared by several subcommands: which mechanism, which dimensions, units."""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

import numpy as np

from ..core.mechanism import Mechanism
from ..errors import ParameterError
from ..rsr.parameters import PRESETS, LayerParameters, StackDesign, preset
from ..rsr.registry import MODELS, build, load

#: --mechanism value -> (layers, coupled).
MECHANISMS = {"single": (1, True), "double": (2, True), "double-uncoupled": (2, False)}


def add_dimension_arguments(parser: argparse.ArgumentParser) -> None:
    """--preset NAME | --base-radius M --link-length M."""
    group = parser.add_argument_group("dimensions (default: the paper preset)")
    group.add_argument("--preset", choices=sorted(PRESETS), help="named parameter set")
    group.add_argument("--base-radius", type=float, metavar="M", help="base radius R [m]")
    group.add_argument("--link-length", type=float, metavar="M", help="each link's length l [m]")


def add_mechanism_arguments(
    parser: argparse.ArgumentParser, choices: Sequence[str] = tuple(MECHANISMS)
) -> None:
    """--mechanism {single,double,double-uncoupled} | --layers N [--uncoupled], and dimensions."""
    group = parser.add_mutually_exclusive_group()
    group.add_argument(
        "--mechanism", choices=list(choices), help="which mechanism (default single)"
    )
    group.add_argument("--layers", type=int, metavar="N", help="a stack of N >= 1 layers")
    parser.add_argument(
        "--uncoupled", action="store_true", help="with --layers: every layer has its own inputs"
    )
    add_dimension_arguments(parser)


def layer_parameters(args: argparse.Namespace) -> LayerParameters:
    """The LayerParameters the dimension arguments ask for."""
    base = preset(args.preset) if args.preset else preset("paper")
    if args.base_radius is None and args.link_length is None:
        return base
    if args.preset:
        raise ParameterError("give either --preset or --base-radius/--link-length, not both")
    if args.base_radius is None or args.link_length is None:
        raise ParameterError("--base-radius and --link-length go together (both in metres)")
    changes: dict[str, float] = {
        "base_radius": args.base_radius,
        "platform_radius": args.base_radius,
        "link_length": args.link_length,
    }
    # Keep the home pose valid when the link is longer than the radius.
    R, l = args.base_radius, args.link_length
    if math.isfinite(l) and 0.0 < R < l:
        crossing = math.acos(R / l)
        changes["home_input"] = max(base.home_input, 0.5 * (crossing + math.pi / 2))
    return base.with_(**changes)


def stack_design(args: argparse.Namespace) -> StackDesign:
    """The StackDesign of --mechanism / --layers / --uncoupled and the dimensions."""
    if getattr(args, "layers", None) is not None:
        layers, coupled = args.layers, not args.uncoupled
    else:
        if getattr(args, "uncoupled", False):
            raise ParameterError(
                "--uncoupled goes with --layers N (or use --mechanism double-uncoupled)"
            )
        layers, coupled = MECHANISMS[getattr(args, "mechanism", None) or "single"]
    return StackDesign(layer_parameters(args), layers=layers, coupled=coupled)


def mechanism(args: argparse.Namespace) -> Mechanism:
    """Load (registered paper models) or build (other dimensions, N layers) the mechanism."""
    design = stack_design(args)
    for name, registered in MODELS.items():
        if registered == design:
            return load(name)
    return build(design.layer, layers=design.layers, coupled=design.coupled)


def mechanism_or_model(args: argparse.Namespace) -> Mechanism:
    """``--model FOLDER`` (any robot, or a registered name) when given, else
    :func:`mechanism`; --model does not combine with the 3-RSR options."""
    if getattr(args, "model", None) is None:
        return mechanism(args)
    given = [
        f"--{name.replace('_', '-')}"
        for name in ("mechanism", "layers", "preset", "base_radius", "link_length")
        if getattr(args, name, None) is not None
    ] + (["--uncoupled"] if getattr(args, "uncoupled", False) else [])
    if given:
        raise ParameterError(f"--model FOLDER cannot be combined with {', '.join(given)}")
    return load(args.model)


def add_host_argument(parser: argparse.ArgumentParser) -> None:
    """--host ADDRESS: where a server listens (default 127.0.0.1, this machine only)."""
    parser.add_argument(
        "--host",
        default="127.0.0.1",
        metavar="ADDRESS",
        help="address the server listens on (default 127.0.0.1: this machine only; "
        "0.0.0.0 exposes it to the network)",
    )


def angles(values: Sequence[float] | None, degrees: bool) -> list[float] | None:
    """Angles from the command line in radians (converted when --deg is given)."""
    if values is None:
        return None
    return [math.radians(v) if degrees else float(v) for v in values]


def mechanism_label(args: argparse.Namespace) -> str:
    """The mechanism as the command line names it (for JSON output)."""
    design = stack_design(args)
    if getattr(args, "layers", None) is None:
        return getattr(args, "mechanism", None) or "single"
    return f"stack-{design.layers}" + ("" if design.coupled or design.layers == 1 else "-uncoupled")


def platforms_json(names, poses) -> list[dict]:
    """[{"name", "position" [m], "rotation" (3 x 3)}] bottom to top."""
    return [
        {
            "name": name,
            "position": [float(v) for v in pose.translation],
            "rotation": [[float(v) for v in row] for row in pose.rotation],
        }
        for name, pose in zip(names, poses, strict=True)
    ]


def format_platforms(names, poses) -> str:
    """Human-readable platform poses: position in mm, tilt in degrees."""
    import pinocchio as pin

    lines = []
    for name, pose in zip(names, poses, strict=True):
        r = pin.log3(pose.rotation)
        p = pose.translation * 1e3
        lines.append(
            f"  {name}: position ({p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}) mm, rotation vector "
            f"({math.degrees(r[0]):.4f}, {math.degrees(r[1]):.4f}, {math.degrees(r[2]):.4f}) deg"
        )
    return "\n".join(lines)


def add_input_arguments(parser: argparse.ArgumentParser) -> None:
    """--beta B1 B2 B3 [--beta2 B1 B2 B3] [--deg]: the motor inputs."""
    group = parser.add_argument_group("inputs (default: the home inputs)")
    group.add_argument(
        "--beta", type=float, nargs=3, metavar="B", help="inputs of the bottom layer's legs 1-3"
    )
    group.add_argument(
        "--beta2", type=float, nargs=3, metavar="B", help="upper layer's inputs (uncoupled double)"
    )
    group.add_argument("--deg", action="store_true", help="--beta/--beta2 are in degrees")


def motor_inputs(args: argparse.Namespace, mech: Mechanism) -> np.ndarray | None:
    """The motor vector [rad] of --beta/--beta2, or None when --beta is not given."""
    beta = angles(args.beta, args.deg)
    beta2 = angles(args.beta2, args.deg)
    if beta is None:
        if beta2 is not None:
            raise ParameterError("--beta2 goes with --beta (the bottom layer's inputs)")
        return None
    return mech.inputs(beta, beta2)


def add_screw_arguments(parser: argparse.ArgumentParser) -> None:
    """--screws (the DOF analysis) and --screws-file FILE (axes listed in YAML/JSON)."""
    parser.add_argument(
        "--screws",
        action="store_true",
        help="draw the DOF analysis: the top platform's free-motion axes and each leg's "
        "constraint-wrench line",
    )
    parser.add_argument(
        "--screws-file",
        metavar="FILE",
        help="draw the screw axes listed in a YAML/JSON file (point, direction, kind, pitch)",
    )


def screw_axes(args: argparse.Namespace, mech: Mechanism, q: np.ndarray) -> list:
    """The axes --screws / --screws-file ask for, at the closed configuration q."""
    from ..core.analysis.screw_axes import read_screw_axes
    from ..rsr.dof_axes import analysis_axes

    axes = list(read_screw_axes(args.screws_file)) if args.screws_file else []
    if args.screws:
        axes += analysis_axes(mech, q)
    return axes
