"""The mechanism the command line names: a 3-RSR design built or loaded from the
mechanism and dimension options, or any model (``--model``: a folder, an .sdf file, a
registered or example robot's name, as :func:`rsrkit.core.io.formats.model_source` reads it).

Every robot-taking command has the same robot options
(:func:`rsrkit.cli.options.add_model_arguments`) and gets its mechanism from
[`mechanism`][]: the model loaded as ``--tolerance``, ``--no-mimic``, ``--ignore-limits``
and ``--trust-resources`` say (options of a model only, refused without one), then
``--home``, ``--platform`` and ``--mode`` applied to it (any robot); what the loader and
the home search decided is said on stderr, one line each. A model and the 3-RSR design
options are never combined.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import replace

from ..core.mechanism import Mechanism
from ..core.solve.forward import ANY
from ..core.solve.structure import changed
from ..errors import ParameterError, UnknownNameError
from ..limits import MAX_LAYERS
from ..rsr.parameters import LayerParameters, StackDesign, preset
from ..rsr.registry import MODELS, build, load, load_stack
from ..rsr.stack import Stack
from .motors import typed_motors
from .options import (
    MAX_DIMENSION,
    MECHANISMS,
    add_mechanism_arguments,
    add_model_arguments,
    check_count,
    uses_model,
)

__all__ = [
    "add_robot_arguments",
    "apply_settings",
    "as_stack",
    "is_stack",
    "layer_parameters",
    "load_model",
    "mechanism",
    "mechanism_label",
    "model_label",
    "robot",
    "stack",
    "stack_design",
]

#: The 3-RSR design options (argparse dests) that a model cannot be combined with.
_DESIGN_FLAGS = ("mechanism", "layers", "preset", "base_radius", "link_length")


def _refuse_design_flags(args: argparse.Namespace) -> None:
    """One ParameterError naming the 3-RSR design options given with --model."""
    given = [
        f"--{name.replace('_', '-')}"
        for name in _DESIGN_FLAGS
        if getattr(args, name, None) is not None
    ] + (["--uncoupled"] if getattr(args, "uncoupled", False) else [])
    if given:
        raise ParameterError(f"--model FOLDER cannot be combined with {', '.join(given)}")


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
    (registered paper models) or built (other dimensions, N layers); then --home,
    --platform and --mode applied, and what was decided said on stderr."""
    if getattr(args, "model", None) is None:
        return stack(args)
    return apply_settings(args, load_model(args))


def apply_settings(args: argparse.Namespace, mech: Mechanism) -> Mechanism:
    """``mech`` with --home, --platform and --mode applied (each when given), after the
    loader's notes and the home search's choice (when it left the model's own start) are
    printed on stderr, one line each."""
    for note in mech.load_notes:
        print(note, file=sys.stderr)
    home = getattr(args, "home", None)
    if home is not None:
        _set_home(args, mech, home)
    choice = mech.home_choice
    if choice is not None and (home is not None or not choice.default):
        print(choice.line(mech.name), file=sys.stderr)
    platform = getattr(args, "platform", None)
    if platform is not None:
        try:
            mech.end_effectors = (platform,)
        except UnknownNameError as exc:
            raise UnknownNameError(f"--platform {platform!r}: {exc}") from None
    mode = getattr(args, "mode", None)
    if mode is not None:
        _set_mode(mech, mode)
    return mech


def _set_home(args: argparse.Namespace, mech: Mechanism, values: list[str]) -> None:
    """--home V ... (motor values, --deg aware) or --home NAME (a named configuration)."""
    numbers = []
    for text in values:
        try:
            numbers.append(float(text))
        except ValueError:
            break
        if not math.isfinite(numbers[-1]):
            raise ParameterError(f"--home {text!r} is not a finite motor value [rad or m]")
    if len(numbers) == len(values):
        motors = typed_motors(mech, numbers, bool(getattr(args, "deg", False)), "--home")
        mech.rehome(motors=motors)
        return
    if len(values) != 1:
        raise ParameterError(
            f"--home takes motor values (numbers) or one configuration name, got "
            f"{' '.join(values)!r}"
        )
    mech.rehome(name=values[0])


def _set_mode(mech: Mechanism, mode: str) -> None:
    """Forward kinematics of ``mech`` returns the assembly mode ``mode`` (or any mode)."""
    valid = (*mech.assembly_modes, ANY)
    if mode not in valid:
        shown = ", ".join(valid)
        raise ParameterError(f"--mode {mode!r} is not an assembly mode of {mech.name}: {shown}")
    cl = mech.closed_loop
    if mode == cl.family.designed_mode:
        return
    # The family's predictor aims at its designed mode: another mode is solved without it.
    family = replace(
        cl.family, designed_mode=mode, predict=None, predict_many=None, native_predictor=None
    )
    mech.closed_loop = changed(cl, family=family)


def stack(args: argparse.Namespace) -> Stack:
    """The 3-RSR design of the mechanism arguments (no --model): loaded (registered paper
    models) or built (other dimensions, N layers), with --home, --platform and --mode
    applied."""
    design = _checked_design(args)
    for name, registered in MODELS.items():
        if registered == design:
            found = load_stack(name)
            break
    else:
        found = build(design.layer, layers=design.layers, coupled=design.coupled)
    apply_settings(args, found)
    return found


def _checked_design(args: argparse.Namespace) -> StackDesign:
    """The StackDesign asked for, refusing the options of a model (no --model given)."""
    if getattr(args, "tolerance", None) is not None:
        raise ParameterError(
            "--tolerance goes with --model FOLDER (the 3-RSR models close exactly)"
        )
    for flag in ("trust_resources", "no_mimic", "ignore_limits"):
        if getattr(args, flag, False):
            raise ParameterError(f"--{flag.replace('_', '-')} goes with --model FOLDER")
    return stack_design(args)


def as_stack(mech: Mechanism) -> Stack:
    """``mech`` as the 3-RSR :class:`Stack` that the 3-RSR options (--beta, the sweeps) need;
    ParameterError for any other model."""
    if not isinstance(mech, Stack):
        raise ParameterError(
            f"{mech.name!r} is not a 3-RSR stack (its robot.yaml has no rsrkit.design "
            "record); the 3-RSR options need one"
        )
    return mech


def load_model(args: argparse.Namespace) -> Mechanism:
    """The mechanism of --model as loaded (--tolerance, --no-mimic, --ignore-limits,
    --trust-resources), refusing 3-RSR design flags given with it; no setting applied."""
    _refuse_design_flags(args)
    options: dict = {
        "trust": bool(getattr(args, "trust_resources", False)),
        "respect_limits": not getattr(args, "ignore_limits", False),
        "mimic": not getattr(args, "no_mimic", False),
    }
    if getattr(args, "tolerance", None) is not None:  # checked by the core's one rule
        options["tolerance"] = args.tolerance
    return load(args.model, **options)


def mechanism_label(args: argparse.Namespace) -> str:
    """The mechanism as the command line names it (for JSON output): the --mechanism
    choice, or the model name the text output prints (rsr_stack3, ...)."""
    design = stack_design(args)
    if getattr(args, "layers", None) is None:
        return getattr(args, "mechanism", None) or "single"
    return design.name


def model_label(args: argparse.Namespace, mech: Mechanism) -> str:
    """The --model argument as given (a folder path or a registered name)."""
    return str(args.model) if uses_model(args) else mech.name


def is_stack(mech: Mechanism) -> bool:
    """Whether ``mech`` is a 3-RSR stack (the --mechanism forms apply)."""
    return isinstance(mech, Stack)


def add_robot_arguments(parser: argparse.ArgumentParser) -> None:
    """The 3-RSR stack arguments and the robot options of every command."""
    add_mechanism_arguments(parser)
    add_model_arguments(parser)


def robot(args: argparse.Namespace) -> Mechanism:
    """The mechanism the arguments name (a folder, or a registered or built stack), with
    its settings applied: [`mechanism`][]."""
    return mechanism(args)
