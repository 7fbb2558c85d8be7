"""The mesh files an MJCF export needs: which, under which names, from where, copied how.

Only the files that the loaded model's visual (and, with contacts, collision) geometry
references are considered, never a folder listing. Which files may be read (or referenced
for MuJoCo to read) is the loader's rule, on the roots the model was loaded with
([`rsrkit.core.io.resources.ResourceRoots.check`][]: its folder, its package roots,
example-robot-data's installed robots, or anywhere for a trusted model), plus any roots
the caller adds. MuJoCo reads STL, OBJ and MSH meshes; geometry in other formats is left
out of the MJCF with a note (the inertias are written explicitly, so no mass is lost).
"""

from __future__ import annotations

import hashlib
import os
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from .._atomic import OutputError, write_bytes
from ..core.io.resources import ResourceRoots
from ..errors import ModelFormatError, ParameterError

__all__ = [
    "MESH_FORMATS",
    "MESH_MODES",
    "VERSION_NAME",
    "MeshAsset",
    "MeshPlan",
    "copy_meshes",
    "mesh_version",
    "plan_meshes",
]

#: Mesh file extensions MuJoCo reads.
MESH_FORMATS = (".stl", ".obj", ".msh")
#: ``copy``: files copied into a folder beside the XML; ``reference``: absolute paths to the
#: files the model loaded; ``none``: no mesh geometry (primitives only).
MESH_MODES = ("copy", "reference", "none")
#: The name of one export's mesh set inside the mesh folder (``<stem>_meshes/v<16 hex>/``):
#: ``v`` and the first 16 hex digits of a SHA-256 of the files' names and bytes
#: ([`mesh_version`][]), so that an XML names the exact set it was written with.
VERSION_NAME = re.compile(r"v[0-9a-f]{16}")


@dataclass(frozen=True)
class MeshAsset:
    """One ``<mesh>`` asset.

    Attributes:
        name: asset name in the MJCF.
        source: the file the model references (resolved).
        file: what the MJCF's ``file`` attribute says (a name inside the mesh folder for
            ``copy``, the absolute source path for ``reference``).
        scale: mesh scale (x, y, z).
    """

    name: str
    source: Path
    file: str
    scale: tuple[float, float, float]


@dataclass(frozen=True)
class MeshPlan:
    """The assets of an export and what was left out.

    Attributes:
        assets: one per distinct (file, scale).
        by_key: (source, scale) -> asset name.
        skipped: mesh paths left out (unsupported format, or meshes ``none``), sorted.
    """

    assets: tuple[MeshAsset, ...]
    by_key: dict[tuple[str, tuple[float, float, float]], str]
    skipped: tuple[str, ...]

    def asset_for(self, path: str, scale: Sequence[float]) -> str | None:
        """The asset name of a mesh geometry, or None when it was left out."""
        return self.by_key.get((_key_path(path), _scale(scale)))


def _key_path(path: str) -> str:
    return str(Path(path).resolve())


def _scale(scale: Sequence[float]) -> tuple[float, float, float]:
    s = tuple(float(v) for v in scale)
    return (s[0], s[1], s[2])


def plan_meshes(
    meshes: Iterable[tuple[str, Sequence[float]]],
    mode: str,
    roots: ResourceRoots,
) -> MeshPlan:
    """Assets for the (mesh path, scale) pairs the geometry references.

    Args:
        meshes: each mesh geometry's file path (as Pinocchio resolved it) and scale.
        mode: one of [`MESH_MODES`][].
        roots: where the model's files may come from (``rsrkit.core.io.resources``).

    Raises:
        ModelFormatError: a referenced mesh is missing, not a file, or refused by the rule.
    """
    if mode not in MESH_MODES:
        raise ParameterError(f"meshes must be one of {', '.join(MESH_MODES)}, got {mode!r}")
    assets: list[MeshAsset] = []
    by_key: dict[tuple[str, tuple[float, float, float]], str] = {}
    files: dict[str, str] = {}  # resolved source -> file name inside the mesh folder
    skipped: set[str] = set()
    for path, scale in meshes:
        if mode == "none" or Path(path).suffix.lower() not in MESH_FORMATS:
            skipped.add(path)
            continue
        source = Path(path).resolve()
        key = (str(source), _scale(scale))
        if key in by_key:
            continue
        source = roots.check(source, path, "MJCF export: mesh")
        if mode == "copy":
            file = files.get(str(source))
            if file is None:
                file = _unique(source.name, set(files.values()))
                files[str(source)] = file
        else:
            file = str(source)
        name = _unique(f"mesh_{source.stem}", {a.name for a in assets})
        assets.append(MeshAsset(name, source, file, key[1]))
        by_key[key] = name
    return MeshPlan(tuple(assets), by_key, tuple(sorted(skipped)))


def _unique(name: str, taken: set[str]) -> str:
    if name not in taken:
        return name
    stem, dot, ext = name.rpartition(".")
    if not dot:
        stem, ext = name, ""
    k = 2
    while True:
        candidate = f"{stem}_{k}.{ext}" if dot else f"{stem}_{k}"
        if candidate not in taken:
            return candidate
        k += 1


def copy_meshes(plan: MeshPlan, folder: str | os.PathLike) -> list[Path]:
    """Copy the planned files into ``folder`` (created), each written atomically."""
    out = Path(folder)
    written: list[Path] = []
    done: set[str] = set()
    if not plan.assets:
        return written
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot write the meshes into {out}: {exc.strerror}") from None
    for asset in plan.assets:
        if asset.file in done:
            continue
        try:
            data = asset.source.read_bytes()
        except OSError as exc:
            raise ModelFormatError(f"cannot read mesh {asset.source}: {exc.strerror}") from None
        written.append(write_bytes(out / asset.file, data))
        done.add(asset.file)
    return written


def mesh_version(assets: Iterable[MeshAsset]) -> str:
    """The name of the folder that holds the copied files of ``assets`` (those whose
    ``file`` is a name, not an absolute path): ``v`` + 16 hex digits of the SHA-256 of
    their names and bytes. The same files give the same name (the same XML bytes on
    every machine); different files a different one, so that a new export's meshes never
    land in the folder an existing XML reads."""
    digest = hashlib.sha256()
    files: dict[str, Path] = {}
    for asset in assets:
        if not Path(asset.file).is_absolute():
            files.setdefault(asset.file, asset.source)
    for file in sorted(files):
        try:
            data = files[file].read_bytes()
        except OSError as exc:
            raise ModelFormatError(f"cannot read mesh {files[file]}: {exc.strerror}") from None
        name = file.encode("utf-8", "surrogateescape")
        digest.update(len(name).to_bytes(8, "little") + name)
        digest.update(len(data).to_bytes(8, "little"))
        digest.update(hashlib.sha256(data).digest())
    return "v" + digest.hexdigest()[:16]
