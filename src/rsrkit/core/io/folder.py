"""Write model folders to disk as ``<out>/<name>/robot.urdf`` + ``robot.yaml``.

The folder ``out`` is replaced whole (``rsrkit._atomic.atomic_folder``: staging,
lock, one atomic exchange), so a kill at any moment of ``rsrkit generate`` leaves the
old set of models or the new one, never a mix, and two runs at once do not interleave.
Model folders already in ``out`` that are not rewritten are kept; anything else in
``out``, or in a rewritten model folder besides its robot.urdf and robot.yaml, makes the
write refuse (``out`` is a folder of model folders, not a place to mix with other files:
the rewrite would lose them). A single model folder ([`write_model_folder`][]: design
exports, calibrated, converted models) is replaced by the same rule: refused when it
holds files the new one would not.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Protocol

from ..._atomic import OutputError, atomic_folder
from ..._validate import listed
from .loader import SIDECAR_FILE, URDF_FILE
from .sidecar import LoopSidecar

__all__ = [
    "FolderNotReplaceable",
    "ModelFiles",
    "check_replaceable",
    "is_model_folder",
    "model_folders",
    "write_model_folder",
    "write_models",
]


class FolderNotReplaceable(OutputError):
    """A folder to be replaced by a model holds files the model would not (they would be
    lost); a command that can be told to replace it anyway adds its flag to the advice."""


class ModelFiles(Protocol):
    """What a model folder is written from (e.g. a family generator's
    frozen dataclass: the members are read-only)."""

    @property
    def name(self) -> str: ...

    @property
    def urdf_xml(self) -> str: ...

    @property
    def sidecar(self) -> LoopSidecar: ...


def is_model_folder(folder: Path) -> bool:
    """Whether ``folder`` holds a model's two files, ``robot.urdf`` and ``robot.yaml``."""
    return (folder / URDF_FILE).is_file() and (folder / SIDECAR_FILE).is_file()


def model_folders(out: Path) -> tuple[list[str], list[str], list[str]]:
    """(model folders, dot entries, other entries) directly under ``out``."""
    models: list[str] = []
    hidden: list[str] = []
    others: list[str] = []
    if not out.is_dir():
        return models, hidden, others
    for entry in sorted(out.iterdir()):
        if entry.name.startswith("."):  # .git, .gitignore: kept as they are
            hidden.append(entry.name)
        elif is_model_folder(entry):
            models.append(entry.name)
        else:
            others.append(entry.name)
    return models, hidden, others


def write_models(
    models: Sequence[ModelFiles],
    out: str | Path,
    check: Callable[[Path], None] | None = None,
) -> list[Path]:
    """Write each model to ``out/<name>/``, replacing what was there (the other model
    folders and the dot entries, such as ``.git``, are kept); returns the folders.

    ``check(out)`` runs under the lock, after a killed run's leftovers are undone and
    before anything is replaced (it raises to refuse the write).

    Raises:
        OutputError: ``out`` holds files that are not model folders, or cannot be written.
    """
    out = Path(out)
    if out.is_symlink():
        raise OutputError(f"{out} is a symbolic link; give the real folder")
    names = [m.name for m in models]
    with atomic_folder(out) as staging:
        existing, hidden, others = model_folders(out)  # under the lock
        if check is not None:
            check(out)
        # and what a rewritten model folder holds besides its two files, which it would lose
        others += [
            f"{name}/{inner.name}"
            for name in existing
            if name in names
            for inner in sorted((out / name).iterdir())
            if inner.name not in (URDF_FILE, SIDECAR_FILE)
        ]
        if others:
            raise OutputError(
                f"{out} holds entries that are not model folders or their two files "
                f"({listed(others)}); generate replaces the whole folder: move them, or give a new "
                "or empty folder (--out DIR)"
            )
        for name in existing:
            if name not in names:
                shutil.copytree(out / name, staging / name)
        for name in hidden:  # a repository's .git and .gitignore survive the rewrite
            if (out / name).is_dir() and not (out / name).is_symlink():
                shutil.copytree(out / name, staging / name, symlinks=True)
            else:
                shutil.copy2(out / name, staging / name, follow_symlinks=False)
        for m in models:
            folder = staging / m.name
            folder.mkdir()
            (folder / URDF_FILE).write_text(m.urdf_xml, encoding="utf-8")
            (folder / SIDECAR_FILE).write_text(m.sidecar.to_yaml(), encoding="utf-8")
    return [out / name for name in names]


def write_model_folder(
    folder: str | Path,
    urdf_xml: str,
    sidecar_yaml: str,
    files: Sequence[tuple[Path, Path]] = (),
    *,
    overwrite: bool = False,
) -> Path:
    """Write one model folder (robot.urdf, robot.yaml and ``files``, pairs of (source,
    path inside the folder)), replacing ``folder`` whole; returns it. ``overwrite``: the
    caller was told to replace whatever it holds (``convert --force``).

    Raises:
        OutputError: ``folder`` holds files that the new one would not (the replacement
            would lose them) and ``overwrite`` is False, or it cannot be written.
    """
    from ..._atomic import write_text

    with atomic_folder(folder) as staging:
        if not overwrite:
            check_replaceable(folder, [rel for _, rel in files])
        write_text(staging / URDF_FILE, urdf_xml)
        write_text(staging / SIDECAR_FILE, sidecar_yaml)
        for source, rel in files:
            target = staging / rel
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(source, target)
    return Path(folder)


def check_replaceable(folder: str | Path, files: Sequence[Path] = ()) -> None:
    """Whether [`write_model_folder`][] may replace ``folder`` with a model and ``files``
    (paths inside it): FolderNotReplaceable naming the files it holds besides those (dot
    files included), which the replacement would lose. A folder that does not exist
    passes."""
    folder = Path(folder)
    kept = {URDF_FILE, SIDECAR_FILE, *(Path(f).as_posix() for f in files)}
    if not folder.is_dir():
        return
    lost = sorted(
        rel
        for path in folder.rglob("*")
        if not path.is_dir() or path.is_symlink()
        if (rel := path.relative_to(folder).as_posix()) not in kept
    )
    if lost:
        raise FolderNotReplaceable(
            f"{folder} holds files besides a model's ({listed(lost)}); writing the model replaces "
            "the whole folder and would lose them: move them, or give a new or empty folder"
        )
