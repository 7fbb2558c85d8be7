"""Mesh paths of an SDF model: a ``<uri>`` to the file the URDF names, checked by the
loader's resource rule.

A mesh ``<uri>`` becomes an absolute file path in the URDF: a relative path is taken from
the SDF's folder; ``file://`` is stripped; ``model://NAME/rest`` is looked up as
``ROOT/NAME/rest`` for each ROOT in the colon-separated ``GZ_SIM_RESOURCE_PATH``,
``IGN_GAZEBO_RESOURCE_PATH``, ``GAZEBO_MODEL_PATH`` and ``SDF_PATH``, then in each folder
above the SDF (a folder named ``NAME`` gives ``folder/rest``, a folder holding ``NAME``
gives ``folder/NAME/rest``); Cassie's
``model://example-robot-data/robots/cassie_description/meshes/*.stl`` resolve that way to
the installed package. A ``model://`` URI found nowhere is refused, saying where it was
looked for (as Gazebo would not load the model either); ``package://`` and other URIs
are kept as written, with a note.
Every resolved path must then pass the loader's rule ([`rsrkit.core.io.resources`][]):
allowed roots are the SDF's folder, the resource paths above and ``package_dirs``, and
example-robot-data's robots folder; a path outside them (``../``, an absolute path, a
symlink out) is refused unless ``trust=True``.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from ....errors import ModelFormatError
from ..resources import ResourceRoots

__all__ = ["URI_ENV", "MeshPaths", "mesh_roots"]

#: Environment variables whose colon-separated folders ``model://`` URIs are looked up in.
URI_ENV = ("GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "GAZEBO_MODEL_PATH", "SDF_PATH")


def _env_roots() -> list[Path]:
    roots: list[Path] = []
    for var in URI_ENV:
        roots.extend(Path(p) for p in os.environ.get(var, "").split(os.pathsep) if p)
    return roots


def mesh_roots(
    path: Path, package_dirs: Sequence[str | os.PathLike] = (), trust: bool = False
) -> ResourceRoots:
    """The roots the meshes of the SDF file ``path`` may come from (module docstring)."""
    declared = [Path(p) for p in package_dirs]
    declared.extend(_env_roots())
    return ResourceRoots.of_model(path.resolve().parent, declared, trust=trust)


class MeshPaths:
    """Resolves the mesh URIs of one SDF file; the URIs left as written are collected in
    ``unresolved`` (one note each)."""

    def __init__(self, path: Path, resources: ResourceRoots, unresolved: list[str]):
        self.path = path
        self.source = path.name
        self.resources = resources
        self.unresolved = unresolved

    def __call__(self, uri: str, where: str) -> str:
        """The mesh file of ``uri``, found by the rules of the module docstring and checked
        by the resources rule; unresolved URIs are kept as written, with a note."""
        found = self._find(uri, where)
        if found is None:
            return uri
        return str(self.resources.check(found, uri, f"{self.source}: {where}"))

    def _find(self, uri: str, where: str) -> Path | None:
        base = self.path.resolve().parent
        if uri.startswith("file://"):
            return base / uri[len("file://") :]
        if uri.startswith("model://"):
            rest = uri[len("model://") :]
            name, _, tail = rest.partition("/")
            for root in _env_roots():
                cand = root / name / tail
                if cand.is_file():
                    return cand
            for folder in [base, *base.parents]:
                if folder.name == name and (folder / tail).is_file():
                    return folder / tail
                if (folder / name / tail).is_file():
                    return folder / name / tail
            raise ModelFormatError(
                f"{self.source}: {where}: {uri!r} was not found: put the folder that holds "
                f"{name!r} on GZ_SIM_RESOURCE_PATH or GAZEBO_MODEL_PATH, or beside the SDF"
            )
        if "://" in uri:
            self.unresolved.append(f"{uri} ({where})")
            return None
        path = base / uri
        if not path.is_file():
            self.unresolved.append(f"{uri} -> {path.resolve()}, not found ({where})")
            return None
        return path
