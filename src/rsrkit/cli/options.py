"""Arguments shared by several subcommands: which mechanism (a 3-RSR design or any model
folder), which dimensions, motors, frames, units, and the checks of their values.

Values are parsed loosely by argparse (numbers as numbers, ``1e3`` as a count) and checked
here, so that a bad value gives one line naming the flag and the valid range, in the units
the user typed (degrees with ``--deg``).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import re
import sys
from collections.abc import Sequence

import numpy as np

from ..core.mechanism import Mechanism
from ..errors import ParameterError, RsrkitError
from ..limits import LIMIT_TOLERANCE, MAX_LAYERS
from ..rsr.parameters import PRESETS, LayerParameters, StackDesign, preset
from ..rsr.registry import MODELS, build, load
from ..rsr.stack import Stack

#: What argparse takes for a negative number rather than an option: -1, -.5, -1e-05, -inf.
_NEGATIVE = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-inf$|^-infinity$", re.I)


class Parser(argparse.ArgumentParser):
    """argparse that reads ``--rx -1e-05`` as a value (argparse's own matcher misses the
    exponent form and says "expected one argument") and reports a usage error on one line."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE
        self._has_negative_number_optionals = []

    def error(self, message: str):
        """A usage error as one line naming the value, pointing at ``--help`` (argparse's
        own prints the whole usage first)."""
        line = " ".join(str(message).split())
        self.exit(2, f"{self.prog}: error: {line} (see {self.prog} --help)\n")


def count(text: str) -> int:
    """An argparse ``type``: a whole number, also written ``1e5``; checked later."""
    try:
        return int(text)
    except ValueError:
        pass
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if not math.isfinite(value) or value != int(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number")
    return int(value)


def check_count(value: int, flag: str, low: int, high: int | None = None) -> int:
    """``value`` within [low, high], or one ParameterError naming the flag."""
    if value < low or (high is not None and value > high):
        hi = "" if high is None else f", {high}"
        shown = str(value) if len(str(value)) <= 30 else f"{float(value):.3g}"
        what = f"[{low}{hi}]" if high is not None else f">= {low}"
        raise ParameterError(f"{flag} {shown} is outside {what}")
    return value


def check_number(
    value: float,
    flag: str,
    unit: str,
    *,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
) -> float:
    """A finite number within its range, or one ParameterError naming the flag and unit."""
    where = f" {unit}" if unit else ""
    if not math.isfinite(value):
        raise ParameterError(f"{flag} must be a finite number{where}, got {value!r}")
    if (low is not None and (value <= low if low_open else value < low)) or (
        high is not None and value > high
    ):
        left = "(" if low_open else "["
        lo = "-inf" if low is None else f"{low:g}"
        hi = "inf" if high is None else f"{high:g}"
        raise ParameterError(f"{flag} {value:g}{where} is outside {left}{lo}, {hi}]")
    return value


#: Largest --base-radius / --link-length [m].
MAX_DIMENSION = 10.0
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
    group.add_argument(
        "--layers", type=count, metavar="N", help=f"a stack of N layers, 1..{MAX_LAYERS}"
    )
    parser.add_argument(
        "--uncoupled", action="store_true", help="with --layers: every layer has its own inputs"
    )
    add_dimension_arguments(parser)


def layer_parameters(args: argparse.Namespace) -> LayerParameters:
    """The LayerParameters the dimension arguments ask for."""
    base = preset(args.preset) if args.preset else preset("paper")
    if args.base_radius is None and args.link_length is None:
        return base
    for flag, value in (("--base-radius", args.base_radius), ("--link-length", args.link_length)):
        if value is not None and value > MAX_DIMENSION:
            raise ParameterError(
                f"{flag} {value:g} m is above {MAX_DIMENSION:g} m (dimensions are in metres)"
            )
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
        layers = check_count(args.layers, "--layers", 1, MAX_LAYERS)
        coupled = not args.uncoupled
    else:
        if getattr(args, "uncoupled", False):
            raise ParameterError(
                "--uncoupled goes with --layers N (or use --mechanism double-uncoupled)"
            )
        layers, coupled = MECHANISMS[getattr(args, "mechanism", None) or "single"]
    return StackDesign(layer_parameters(args), layers=layers, coupled=coupled)


def mechanism(args: argparse.Namespace) -> Mechanism:
    """The model folder of --model, or the 3-RSR design of the mechanism arguments: loaded
    (registered paper models) or built (other dimensions, N layers)."""
    if getattr(args, "model", None) is not None:
        return load_model(args)
    if getattr(args, "tolerance", None) is not None:
        raise ParameterError(
            "--tolerance goes with --model FOLDER (the 3-RSR models close exactly)"
        )
    design = stack_design(args)
    for name, registered in MODELS.items():
        if registered == design:
            return load(name)
    return build(design.layer, layers=design.layers, coupled=design.coupled)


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
    """The mechanism as the command line names it (for JSON output): the --mechanism
    choice, or the model name the text output prints (rsr_stack3, ...)."""
    design = stack_design(args)
    if getattr(args, "layers", None) is None:
        return getattr(args, "mechanism", None) or "single"
    return design.name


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
    check_motor_limits(mech, beta + (beta2 or []), args.deg, "--beta")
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
    from ..core.io.screw_file import read_screw_axes
    from ..rsr.dof_axes import analysis_axes

    axes = list(read_screw_axes(args.screws_file)) if args.screws_file else []
    if args.screws:
        axes += analysis_axes(mech, q)
    return axes


# -- any model folder --------------------------------------------------------------------------
_DESIGN_FLAGS = ("mechanism", "layers", "preset", "base_radius", "link_length")


def add_model_arguments(parser: argparse.ArgumentParser) -> None:
    """--model FOLDER [--trust-resources] [--tolerance REL]."""
    group = parser.add_argument_group("any closed-loop robot")
    group.add_argument(
        "--model",
        metavar="FOLDER",
        help="a model folder (robot.urdf + robot.yaml) or a registered name; replaces "
        "--mechanism/--layers and the dimensions",
    )
    group.add_argument(
        "--trust-resources",
        action="store_true",
        help="read the model's meshes and textures from outside its folder (trusted models "
        "only: their bytes end up in pages)",
    )
    group.add_argument(
        "--tolerance",
        type=float,
        metavar="REL",
        help="loop-closure tolerance relative to the model's size (default 1e-11; "
        "CAD-rounded models may need 1e-6)",
    )


def uses_model(args: argparse.Namespace) -> bool:
    """Whether --model was given."""
    return getattr(args, "model", None) is not None


def load_model(args: argparse.Namespace) -> Mechanism:
    """The mechanism of --model, refusing 3-RSR design flags given with it."""
    given = [
        f"--{name.replace('_', '-')}"
        for name in _DESIGN_FLAGS
        if getattr(args, name, None) is not None
    ] + (["--uncoupled"] if getattr(args, "uncoupled", False) else [])
    if given:
        raise ParameterError(f"--model FOLDER cannot be combined with {', '.join(given)}")
    options = {"trust": bool(getattr(args, "trust_resources", False))}
    tolerance = getattr(args, "tolerance", None)
    if tolerance is not None:
        options["tolerance"] = check_number(
            tolerance, "--tolerance", "", low=0.0, high=1e-2, low_open=True
        )
    return load(args.model, **options)


def add_motor_arguments(parser: argparse.ArgumentParser, *, deg: bool = True) -> None:
    """--motors V ... [--deg]: motor values in name_mot order."""
    parser.add_argument(
        "--motors",
        type=float,
        nargs="+",
        metavar="V",
        help="motor values in the model's name_mot order [rad or m; deg with --deg for "
        "revolute motors] (default: the home pose)",
    )
    if deg:
        parser.add_argument(
            "--deg", action="store_true", help="angles are in degrees (prismatic motors stay in m)"
        )


def add_frame_arguments(parser: argparse.ArgumentParser, *, many: bool = True) -> None:
    """--frame NAME ... (frames to report; default the model's end effectors)."""
    parser.add_argument(
        "--frame",
        nargs="+" if many else None,
        metavar="NAME",
        help="frame(s) of the model to report (default: its end effectors)"
        if many
        else "the frame to report",
    )


def motor_kinds(mech: Mechanism) -> np.ndarray:
    """(motors,) True for angular motors (revolute, continuous), False for prismatic."""
    out = []
    for name in mech.actuation.motors:
        kind = mech.model.joints[mech.model.getJointId(name)].shortname()
        out.append(not ("Prismatic" in kind or kind.startswith("JointModelP")))
    return np.array(out, dtype=bool)


def _units(mech: Mechanism, degrees: bool) -> tuple[np.ndarray, np.ndarray]:
    """(unit names, SI per typed unit) of each motor."""
    angle = motor_kinds(mech)
    unit = np.where(angle, "deg" if degrees else "rad", "m")
    scale = np.where(angle & degrees, math.pi / 180.0, 1.0)
    return unit, scale


def check_motor_limits(mech: Mechanism, values: Sequence[float], degrees: bool, flag: str) -> None:
    """Refuse motor values [SI] outside the motors' limits, in the units the user typed
    (nothing is checked when the count does not match: the solver names that)."""
    names = mech.actuation.motors
    if len(values) != len(names):
        return
    unit, scale = _units(mech, degrees)
    si = np.asarray(values, dtype=float)
    typed = si / scale
    for k, v in enumerate(typed):
        check_number(float(v), f"{flag} value {k + 1} ({names[k]})", str(unit[k]))
    if not mech.respect_limits:  # loaded with the limits lifted (--ignore-limits)
        return
    lo, hi, limited = mech.motor_limits
    slack = LIMIT_TOLERANCE  # the solver's own: what the CLI lets through, it accepts
    outside = limited & ((si < lo - slack) | (si > hi + slack))
    for k in np.flatnonzero(outside):
        s = scale[k]
        raise ParameterError(
            f"{flag}: {names[k]} = {typed[k]:g} {unit[k]} is outside its limits "
            f"[{lo[k] / s:.6g}, {hi[k] / s:.6g}] {unit[k]}{_degrees_hint(mech, si, degrees)}"
        )


def _degrees_hint(mech: Mechanism, si: np.ndarray, degrees: bool) -> str:
    """ "; in degrees they would be in range: add --deg" when reading the angular values
    as degrees puts every motor within its limits (and only then)."""
    if degrees:
        return ""
    angular = motor_kinds(mech)
    as_degrees = np.where(angular, np.radians(si), si)
    lo, hi, limited = mech.motor_limits
    slack = LIMIT_TOLERANCE  # the solver's own: what the CLI lets through, it accepts
    outside = limited & ((as_degrees < lo - slack) | (as_degrees > hi + slack))
    if not angular.any() or outside.any():
        return ""
    return "; read as degrees every value is within its limits: add --deg"


def motor_values(args: argparse.Namespace, mech: Mechanism) -> np.ndarray | None:
    """The motor vector [SI] of --motors (None when not given), checked against the number
    of motors and their limits with messages in the units typed."""
    values = getattr(args, "motors", None)
    if values is None:
        return None
    return typed_motors(mech, values, bool(getattr(args, "deg", False)), "--motors")


def typed_motors(mech: Mechanism, values: Sequence[float], degrees: bool, flag: str) -> np.ndarray:
    """The motor vector [SI] of values typed after ``flag`` in ``name_mot`` order (degrees
    for the angular motors with --deg, prismatic ones in m), checked against the number of
    motors and their limits with messages in the units typed."""
    names = mech.actuation.motors
    if len(values) != len(names):
        raise ParameterError(
            f"{flag}: {mech.name} has {len(names)} motors ({', '.join(names)}), got "
            f"{len(values)} value(s)"
        )
    _, scale = _units(mech, degrees)
    si = np.array(values, dtype=float) * scale
    check_motor_limits(mech, si, degrees, flag)
    return si


def frames_json(frames) -> dict:
    """{name: {"position": [3] m, "rotation": 3 x 3}} of a dict of pin.SE3."""
    return {
        name: {
            "position": [float(v) for v in pose.translation],
            "rotation": [[float(v) for v in row] for row in pose.rotation],
        }
        for name, pose in frames.items()
    }


def format_frames(frames) -> str:
    """Human-readable frame placements: position in mm, rotation vector in degrees."""
    return format_platforms(list(frames), list(frames.values()))


def model_label(args: argparse.Namespace, mech: Mechanism) -> str:
    """The --model argument as given (a folder path or a registered name)."""
    return str(args.model) if uses_model(args) else mech.name


def is_stack(mech: Mechanism) -> bool:
    """Whether ``mech`` is a 3-RSR stack (the --mechanism forms apply)."""
    return isinstance(mech, Stack)


def shown_configurations(args: argparse.Namespace, mech: Mechanism):
    """(q shown, animation frames or None) of --beta/--motors and --animate, for a 3-RSR
    design (its built-in sweep) or any model (--model: the motor sweep of
    :mod:`rsrkit.core.analysis.motor_sweep`)."""
    if not uses_model(args):
        from ..rsr.sweep import closed_configuration, sweep_inputs

        if getattr(args, "motors", None) is not None:
            raise ParameterError("--motors goes with --model FOLDER; 3-RSR inputs: --beta")
        beta = motor_inputs(args, mech)
        q = mech.q0 if beta is None else closed_configuration(mech, beta)
        frames = sweep_inputs(mech, centre=beta) if args.animate else None
        return q, frames
    from ..core.analysis.motor_sweep import followed_sweep

    if args.beta is not None or args.beta2 is not None:
        raise ParameterError("with --model give the motor values with --motors (name_mot order)")
    if getattr(args, "screws", False) and not is_stack(mech):
        raise ParameterError("--screws draws the 3-RSR analysis; for --model use --screws-file")
    motors = motor_values(args, mech)
    q = mech.q0 if motors is None else mech.forward_kinematics(motors, q0=mech.q0).q
    frames = None
    if args.animate:
        _, solutions, scale = followed_sweep(mech, centre=motors)
        frames = [sol.q for sol in solutions]
        if scale < 1.0:
            print(
                f"{mech.name}: the motor sweep was scaled by {scale:g} to stay where forward "
                "kinematics answers (joint limits, assembly mode)",
                file=sys.stderr,
            )
    return q, frames


@contextlib.contextmanager
def degrees_noted(args: argparse.Namespace, flag: str, typed: Sequence[float] | None):
    """Errors raised inside name the values as the user typed them (degrees with --deg):
    the solvers speak radians."""
    try:
        yield
    except RsrkitError as exc:
        if not getattr(args, "deg", False) or not typed:
            raise
        shown = " ".join(f"{v:g}" for v in typed)
        rad = ", ".join(f"{math.radians(v):.6g}" for v in typed)
        raise RsrkitError(f"{exc} ({flag} {shown} deg = [{rad}] rad)") from None
