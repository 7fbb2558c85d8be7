"""Write a robot back out as a model folder: ``robot.urdf`` + ``robot.yaml``.

From an SDF file (or one of example-robot-data's closed-loop robots), the converted URDF
tree and its loop sidecar; from a model folder, a checked copy of its two files and of
the mesh files they reference inside the folder. The output folder is replaced whole
(:func:`rsrkit._atomic.atomic_folder`), so a kill leaves the old folder or the new one.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..._atomic import OutputError
from ...errors import ModelFormatError
from .example_robots import EXAMPLE_ROBOTS, example_robot_data_dir, sidecar_of
from .folder import write_model_folder
from .loader import SIDECAR_FILE, read_folder
from .sdf import read_sdf, with_motors

__all__ = ["convert"]


def convert(source: str | os.PathLike, out: str | os.PathLike, *, force: bool = False) -> Path:
    """Write ``source`` (an ``.sdf`` file, an example-robot-data name, or a model folder) as
    the model folder ``out``; returns ``out``.

    Args:
        source: what to convert.
        out: the folder to write (replaced whole; an existing non-empty folder only with
            ``force``).
        force: replace an existing folder.
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise OutputError(f"{out} exists and is not a folder")
    if out.is_dir() and any(out.iterdir()) and not force:
        raise OutputError(f"{out} exists and is not empty; pass --force to replace it")
    key = str(source)
    path = Path(source)
    if key in EXAMPLE_ROBOTS:
        entry = EXAMPLE_ROBOTS[key]
        root = example_robot_data_dir()
        conv = with_motors(read_sdf(root / entry.path, package_dirs=[root]), entry.motors)
        return write_model_folder(out, conv.urdf_xml, sidecar_of(conv).to_yaml())
    if path.suffix.lower() == ".sdf" and path.is_file():
        conv = read_sdf(path)
        return write_model_folder(out, conv.urdf_xml, sidecar_of(conv).to_yaml())
    if path.is_dir():
        text, _, folder = read_folder(path)
        files = _referenced_files(text, folder)
        sidecar_text = (folder / SIDECAR_FILE).read_text(encoding="utf-8")
        return write_model_folder(out, text, sidecar_text, [(folder / f, f) for f in files])
    raise ModelFormatError(
        f"cannot convert {key!r}: not an .sdf file, a model folder or an example robot "
        f"({', '.join(sorted(EXAMPLE_ROBOTS))})"
    )


def _referenced_files(urdf_xml: str, folder: Path) -> list[Path]:
    """Mesh files the URDF names by a relative path inside ``folder``."""
    import xml.etree.ElementTree as ET

    out = []
    for mesh in ET.fromstring(urdf_xml).iter("mesh"):
        name = mesh.get("filename", "")
        if name.startswith("package://"):
            name = name[len("package://") :].lstrip("/")
        if not name or name.startswith(("/", "file:")) or "://" in name:
            continue
        candidate = (folder / name).resolve()
        if candidate.is_file() and folder.resolve() in candidate.parents:
            out.append(candidate.relative_to(folder.resolve()))
    return sorted(set(out))
