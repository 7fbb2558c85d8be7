"""The command line's options shared by several subcommands: their definitions (which
mechanism: a 3-RSR design or any model folder; dimensions, motors, frames, units), the
parser, and the checks of their values.

Values are parsed loosely by argparse (numbers as numbers, ``1e3`` as a count) and checked
here, so that a bad value gives one line naming the flag and the valid range, in the units
the user typed (degrees with ``--deg``). Only argparse lives here: what the options build is
:mod:`rsrkit.cli._robot` (the mechanism), :mod:`rsrkit.cli.motors` (motor values checked
against it), :mod:`rsrkit.cli.configurations` (what a view shows) and
:mod:`rsrkit.cli.poses` (poses as JSON and text).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import re
from collections.abc import Sequence

from ..core.io.files import csv_number
from ..errors import ParameterError, RsrkitError
from ..limits import MAX_LAYERS
from ..rsr.parameters import PRESETS

__all__ = [
    "MAX_DIMENSION",
    "MECHANISMS",
    "ROBOT_FLAGS",
    "Parser",
    "add_dimension_arguments",
    "add_frame_arguments",
    "add_host_argument",
    "add_input_arguments",
    "add_mechanism_arguments",
    "add_model_arguments",
    "add_motor_arguments",
    "add_screw_arguments",
    "angles",
    "check_count",
    "check_dimensions",
    "check_number",
    "count",
    "degrees_noted",
    "number",
    "uses_model",
]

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


def number(text: str) -> float:
    """An argparse ``type``: a number as a person types one (``-1.5``, ``2e-3``; ``nan``
    and ``inf`` are left to each flag's range check), not ``0.00_1`` or ``0x10``, which
    Python's ``float`` and ``int`` would take (``core.io.files.csv_number``'s rule)."""
    try:
        return csv_number(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None


def count(text: str) -> int:
    """An argparse ``type``: a whole number, also written ``1e5``; checked later."""
    try:
        value = csv_number(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if not math.isfinite(value) or value != int(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number")
    stripped = text.strip()
    return int(stripped) if stripped.lstrip("+-").isdigit() else int(value)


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
    high_open: bool = False,
    why: str = "",
) -> float:
    """A finite number within its range, or one ParameterError naming the flag, the range
    and the unit (``why``: what the range comes from, said after it)."""
    where = f" {unit}" if unit else ""
    because = f" ({why})" if why else ""
    left = "(" if low_open or low is None else "["
    right = ")" if high_open or high is None else "]"
    lo = "-inf" if low is None else f"{low:g}"
    hi = "inf" if high is None else f"{high:g}"
    valid = f"{left}{lo}, {hi}{right}{where}"
    if not math.isfinite(value):
        if low is None and high is None:
            unit_shown = f" [{unit}]" if unit else ""
            raise ParameterError(f"{flag} must be a finite number{unit_shown}, got {value!r}")
        raise ParameterError(f"{flag} must be a finite number in {valid}{because}, got {value!r}")
    if (low is not None and (value <= low if low_open else value < low)) or (
        high is not None and (value >= high if high_open else value > high)
    ):
        raise ParameterError(f"{flag} {value:g}{where} is outside {valid}{because}")
    return value


#: Largest --base-radius / --link-length [m].
MAX_DIMENSION = 10.0
#: --mechanism value -> (layers, coupled).
MECHANISMS = {"single": (1, True), "double": (2, True), "double-uncoupled": (2, False)}


def add_dimension_arguments(parser: argparse.ArgumentParser) -> None:
    """--preset NAME | --base-radius M --link-length M (checked by [`check_dimensions`][]
    before the command runs)."""
    parser.set_defaults(_dimensions=True)
    group = parser.add_argument_group("dimensions (default: the paper preset)")
    group.add_argument("--preset", choices=sorted(PRESETS), help="named parameter set")
    group.add_argument("--base-radius", type=number, metavar="M", help="base radius R [m]")
    group.add_argument("--link-length", type=number, metavar="M", help="each link's length l [m]")


def _shortest_link() -> float:
    """The shortest --link-length [m] the paper preset's link and knee radii allow
    (exclusive): the links are cylinders of radius link_radius, the knees spheres of
    radius knee_radius (:class:`rsrkit.rsr.parameters.LayerParameters`)."""
    paper = PRESETS["paper"]
    return max(2.0 * paper.link_radius, paper.knee_radius)


def check_dimensions(args: argparse.Namespace) -> None:
    """--base-radius and --link-length in range, refused as one ParameterError naming the
    flag (the 3-RSR layer's own checks name its parameters, such as link_radius and
    home_input, which the command line does not have): each finite, positive and at most
    [`MAX_DIMENSION`][]; the link longer than its fixed radii allow; and the base radius
    large enough that the home pose is not singular."""
    if not getattr(args, "_dimensions", False):
        return
    R, l = getattr(args, "base_radius", None), getattr(args, "link_length", None)
    for flag, value in (("--base-radius", R), ("--link-length", l)):
        if value is not None and value > MAX_DIMENSION:  # inf too
            raise ParameterError(
                f"{flag} {value:g} m is above {MAX_DIMENSION:g} m (dimensions are in metres)"
            )
    if R is not None:
        check_number(R, "--base-radius", "m", low=0.0, low_open=True, high=MAX_DIMENSION)
    if l is not None:
        shortest = _shortest_link()
        paper = PRESETS["paper"]
        check_number(
            l,
            "--link-length",
            "m",
            low=shortest,
            low_open=True,
            high=MAX_DIMENSION,
            why=f"the links are {paper.link_radius * 1e3:g} mm in radius and the knees "
            f"{paper.knee_radius * 1e3:g} mm",
        )
    if R is None or l is None or getattr(args, "preset", None):
        return  # the command says what is missing or too much
    from ._robot import layer_parameters

    def valid(radius: float) -> bool:
        try:
            layer_parameters(argparse.Namespace(preset=None, base_radius=radius, link_length=l))
        except ParameterError:
            return False
        return True

    if valid(R) or not valid(l):  # the rest is the layer's own message
        return
    lo, hi = R, l  # invalid, valid: the smallest base radius with a regular home pose
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if valid(mid) else (mid, hi)
    step = 10.0 ** (math.floor(math.log10(hi)) - 2)  # three digits, rounded up
    least = math.ceil(hi / step) * step
    raise ParameterError(
        f"--base-radius {R:g} m is too small for --link-length {l:g} m: the home pose "
        f"would put the three knees on the axis (singular); give at least {least:.3g} m"
    )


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


def add_input_arguments(parser: argparse.ArgumentParser) -> None:
    """--beta B1 B2 B3 [--beta2 B1 B2 B3] [--deg]: the motor inputs."""
    group = parser.add_argument_group("inputs (default: the home inputs)")
    group.add_argument(
        "--beta", type=number, nargs=3, metavar="B", help="inputs of the bottom layer's legs 1-3"
    )
    group.add_argument(
        "--beta2", type=number, nargs=3, metavar="B", help="upper layer's inputs (uncoupled double)"
    )
    group.add_argument("--deg", action="store_true", help="--beta/--beta2 are in degrees")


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


# -- any model folder --------------------------------------------------------------------------


#: The robot options every robot-taking command has ([`add_model_arguments`][]), as
#: argparse dests: the test of the command line checks each command against this list.
ROBOT_FLAGS = (
    "model",
    "mode",
    "tolerance",
    "home",
    "platform",
    "no_mimic",
    "ignore_limits",
    "trust_resources",
)


def add_model_arguments(parser: argparse.ArgumentParser) -> None:
    """The robot options of every command: --model FOLDER [--trust-resources]
    [--tolerance REL] [--no-mimic] [--ignore-limits] (how a model is loaded) and
    [--home V.../NAME] [--platform FRAME] [--mode NAME] (settings of any robot, the
    3-RSR stacks included)."""
    group = parser.add_argument_group("any closed-loop robot")
    group.add_argument(
        "--model",
        metavar="FOLDER",
        help="a model folder (robot.urdf + robot.yaml), an .sdf or MJCF .xml file, or a "
        "registered or example-robot-data name; replaces --mechanism/--layers and the "
        "dimensions",
    )
    group.add_argument(
        "--trust-resources",
        action="store_true",
        help="with --model: read the model's meshes and textures from outside its folder "
        "(trusted models only: their bytes end up in pages)",
    )
    group.add_argument(
        "--tolerance",
        type=number,
        metavar="REL",
        help="with --model: loop-closure tolerance relative to the model's size (default "
        "1e-11; CAD-rounded models may need 1e-6)",
    )
    group.add_argument(
        "--no-mimic",
        action="store_true",
        help="with --model: ignore every URDF <mimic> tag, as Gepetto's loader does (a tag "
        "on a joint that robot.yaml lists as a motor is ignored anyway)",
    )
    group.add_argument(
        "--ignore-limits",
        action="store_true",
        help="with --model: load with respect_limits=False (for models that close only "
        "outside their URDF limits, such as example-robot-data's Cassie)",
    )
    group.add_argument(
        "--home",
        nargs="+",
        metavar="V|NAME",
        help="the home configuration to start from: motor values in name_mot order [rad or "
        "m; deg with the command's --deg], or a named configuration (neutral, or one of the "
        "model's own); default: found by the home search (docs/usage.md)",
    )
    group.add_argument(
        "--platform",
        metavar="FRAME",
        help="the frame taken as the platform / end effector (default: the model's rule)",
    )
    group.add_argument(
        "--mode",
        metavar="NAME",
        help="the assembly mode forward kinematics returns: one of the mechanism's modes, "
        "or 'any' (default: the designed mode, or the home's branch)",
    )


def uses_model(args: argparse.Namespace) -> bool:
    """Whether --model was given."""
    return getattr(args, "model", None) is not None


def add_motor_arguments(parser: argparse.ArgumentParser, *, deg: bool = True) -> None:
    """--motors V ... [--deg]: motor values in name_mot order."""
    parser.add_argument(
        "--motors",
        type=number,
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
