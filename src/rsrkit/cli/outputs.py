"""What each command writes and reads, and the one rule of the command line's outputs:
an output can be written (checked before any work) and never replaces the command's own
inputs.

:data:`OUTPUTS` lists every option that names a file or folder a command writes and
:data:`INPUTS` every option that names something it reads; :func:`check_outputs` (called
by :func:`rsrkit.cli.main` before the command runs) applies :func:`refuse_inputs` and
:func:`rsrkit._atomic.check_target` to each given output. A test walks the parser and
fails when a path option is in neither table, so a new one cannot be forgotten.
"""

from __future__ import annotations

import argparse
import os
import stat
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, replace
from pathlib import Path

from .._atomic import OutputError, check_target, path_problem
from .._validate import brief
from ..errors import ParameterError

__all__ = [
    "FIGURE",
    "INPUTS",
    "OUTPUTS",
    "PAGE",
    "Output",
    "check_inputs",
    "check_outputs",
    "check_paths",
    "input_paths",
    "refuse_inputs",
]

#: Figure files: the extension names the format.
FIGURE = (".png", ".svg", ".pdf")
#: Pages.
PAGE = (".html", ".htm")


@dataclass(frozen=True)
class Output:
    """What an output option names.

    Attributes:
        kind: ``file`` (one file, replaced atomically), ``folder`` (a folder replaced
            whole) or ``into`` (a folder files are written into, created if needed).
        suffixes: the file name endings accepted (empty: any).
    """

    kind: str
    suffixes: tuple[str, ...] = ()


#: Every option that names what a command writes: (command, dest) -> Output.
OUTPUTS: dict[tuple[str, str], Output] = {
    ("demo", "out"): Output("into"),
    ("generate", "out"): Output("into"),
    ("export-html", "out"): Output("file", PAGE),
    ("plot", "out"): Output("file", FIGURE),
    ("export-mjcf", "out"): Output("file"),
    ("trajectory", "plot"): Output("file", FIGURE),
    ("trajectory", "html"): Output("file", PAGE),
    ("workspace", "plot"): Output("file", FIGURE),
    ("design", "plot"): Output("file", FIGURE),
    ("design", "export"): Output("folder"),
    ("convert", "out"): Output("folder"),
    ("calibrate", "out"): Output("folder"),
    ("calibrate-plan", "out"): Output("file", (".csv",)),
}

#: Every option that names what a command reads: dest -> ``model`` (a model name, folder
#: or .sdf file: its robot.urdf and robot.yaml, and its folder's tree), ``file`` or
#: ``tree`` (a folder whose files may be read).
INPUTS: dict[str, str] = {
    "model": "model",
    "source": "model",
    "csv": "file",
    "measurements": "file",
    "screws_file": "file",
    "pose_file": "file",
    "resource_root": "tree",
}


@dataclass(frozen=True)
class _Input:
    path: Path
    what: str  # for the message: "the model's robot.urdf", "--csv"
    tree: bool  # a folder whose files are read
    role: str = "an input of this command"  # why it must not be replaced


def _model_inputs(value: str, flag: str) -> Iterator[_Input]:
    """A model argument's files: a registered name's folder, a folder, or a file (the
    choice of :func:`rsrkit.core.io.formats.find_model_source`)."""
    from ..core.io.formats import SIDECAR_FILE, URDF_FILE, find_model_source
    from ..rsr.registry import registered_folders

    source = find_model_source(value, registered_folders())
    path = source.path if source is not None and source.path is not None else Path(value)
    try:
        is_dir, is_file = path.is_dir(), path.is_file()
    except (OSError, ValueError):
        return
    if is_dir:
        yield _Input(path, f"the folder of {flag} {value}", True)
        for name in (URDF_FILE, SIDECAR_FILE):
            yield _Input(path / name, f"the {name} of {flag} {value}", False)
    elif is_file:
        yield _Input(path, f"{flag} {value}", False)


def _registered_inputs() -> Iterator[_Input]:
    """The shipped model folders a 3-RSR --mechanism / --layers may load."""
    from ..rsr.registry import MODELS

    for name in MODELS:
        yield from _model_inputs(name, "the registered model")


def _given_inputs(args: argparse.Namespace) -> Iterator[tuple[str, str, object]]:
    """(flag, kind, value) of every input option given to the command of ``args``."""
    for dest, kind in INPUTS.items():
        values = getattr(args, dest, None)
        if values is None:
            continue
        flag = "IN" if dest == "source" else f"--{dest.replace('_', '-')}"
        for value in values if isinstance(values, list) else [values]:
            yield flag, kind, value


def input_paths(args: argparse.Namespace) -> list[_Input]:
    """What the command of ``args`` reads (see :data:`INPUTS`)."""
    found: list[_Input] = []
    for flag, kind, value in _given_inputs(args):
        if not isinstance(value, str) or not value:
            continue
        if kind == "model":
            found += _model_inputs(value, flag)
        else:
            found.append(_Input(Path(value), f"{flag} {value}", kind == "tree"))
    if hasattr(args, "mechanism") and getattr(args, "model", None) is None:
        found += _registered_inputs()
    return found


def _same(a: Path, b: Path) -> bool:
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
        return a.resolve() == b.resolve()
    except (OSError, ValueError, RuntimeError):
        return False


def _within(inner: Path, outer: Path) -> bool:
    """Whether ``inner`` is ``outer`` or inside it (links resolved)."""
    try:
        inner, outer = inner.resolve(), outer.resolve()
    except (OSError, RuntimeError):
        return False
    return inner == outer or outer in inner.parents


def refuse_inputs(flag: str, path: Path, output: Output, inputs: Iterable[_Input]) -> None:
    """The rule: an output never replaces what the command reads. A file output is none
    of the files read, nor an existing file of a folder read (a model's mesh); a folder
    replaced whole neither holds nor lies inside a folder or file read. ParameterError
    naming the flag, the value and the input otherwise."""
    for source in inputs:
        what = source.what
        if output.kind == "folder":
            hit = _within(source.path, path) or (source.tree and _within(path, source.path))
        elif source.tree:  # a file over a file of the folder (written into: new files only)
            hit = output.kind == "file" and path.exists() and _within(path, source.path)
            what = f"a file of {what}"
        else:
            hit = _same(path, source.path)
        if hit:
            raise ParameterError(
                f"{flag} {brief(str(path))} would write over {what}, {source.role}: "
                "give another output"
            )


def check_paths(args: argparse.Namespace) -> None:
    """:func:`check_inputs` then :func:`check_outputs`: every path option, before any work."""
    check_inputs(args)
    check_outputs(args)


def check_inputs(args: argparse.Namespace) -> None:
    """Every input option names something that can be read: a valid name; for a file
    option an existing regular file (not a folder, a device such as /dev/full, a pipe);
    for a folder option an existing folder. Model names are left to the loader."""
    for flag, kind, value in _given_inputs(args):
        text = str(value)
        problem = path_problem(text)
        if problem:
            raise ParameterError(f"{flag} {brief(text)}: cannot read it: {problem}")
        if kind == "model":
            continue
        try:
            mode = os.stat(text).st_mode
        except OSError as exc:
            raise ParameterError(f"{flag} {brief(text)}: cannot read it: {exc.strerror}") from None
        if kind == "file" and not stat.S_ISREG(mode):
            what = "a folder" if stat.S_ISDIR(mode) else "a device, pipe or socket"
            raise ParameterError(f"{flag} {brief(text)} is {what}; give a file")
        if kind == "tree" and not stat.S_ISDIR(mode):
            raise ParameterError(f"{flag} {brief(text)} is not a folder")


def check_outputs(args: argparse.Namespace) -> None:
    """Check every output option given to the command of ``args``, before it runs: a name
    that can be written (suffix, length, folder, permissions), that is no input."""
    command = getattr(args, "command", None)
    inputs: list[_Input] | None = None
    for (name, dest), output in OUTPUTS.items():
        value = getattr(args, dest, None) if name == command else None
        if value is None:
            continue
        flag = "OUT" if (name, dest) == ("convert", "out") else f"--{dest.replace('_', '-')}"
        text = str(value)
        if output.suffixes and not text.lower().endswith(output.suffixes):
            if text.endswith(("/", os.sep)) or os.path.isdir(text):
                raise ParameterError(
                    f"{flag} {brief(text)} is a folder; give a file name ending in "
                    f"{' or '.join(output.suffixes)}"
                )
            raise ParameterError(
                f"{flag} {brief(text)}: give a file name ending in {' or '.join(output.suffixes)}"
            )
        try:
            path = check_target(text, folder=output.kind != "file")
        except OutputError as exc:
            raise ParameterError(f"{flag} {brief(text)}: cannot write it: {exc}") from None
        if inputs is None:
            inputs = input_paths(args)
        # A folder replaced whole never replaces a shipped model, input or not (design
        # --export urdf/rsr_single replaced it silently).
        shipped = (
            [replace(i, role="shipped with rsrkit") for i in _registered_inputs()]
            if output.kind == "folder"
            else []
        )
        refuse_inputs(flag, path, output, [*inputs, *shipped])
