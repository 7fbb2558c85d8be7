"""Write a robot back out as a model folder: ``robot.urdf`` + ``robot.yaml``.

From an SDF file (or one of example-robot-data's closed-loop robots), the converted URDF
tree, its numbers in the canonical form of ``rsrkit._canonical`` (the same bytes on
every CPU) under a comment holding the conversion's notes (what the URDF could not say
as the SDF did), and its loop sidecar; from an MJCF file, the mechanism Pinocchio reads from
it, by the generic writer ([`rsrkit.core.io.urdf_writer`][]), the written folder loaded
again and checked to be the same mechanism before it is written; from a model folder, a
checked copy of its two files. The output folder is replaced whole
(``rsrkit._atomic.atomic_folder``), so a kill leaves the old folder or the new one.

Mesh files go with the model, so that the written folder loads on its own: every mesh
(and the textures a Collada mesh names) is resolved by the loader's rule
([`rsrkit.core.io.resources`][]: the source's folder, its package roots,
example-robot-data's robots) and copied into the folder, its reference rewritten to the
copy's relative path; meshes of example-robot-data's installed robots, a root every
loader trusts, stay where they are. A reference outside those roots, or one that names
no file (``package://../x.stl``, a missing file), is refused, naming it.

The work goes in four stages (read, checked, meshes, written); a long conversion shows
them as a progress bar by the rule of ``rsrkit._progress`` (on a terminal, quiet in a
pipe).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import coal
import yaml
from lxml import etree

from ..._atomic import OutputError, path_problem
from ..._progress import bar
from ..._validate import listed
from ...errors import ModelFormatError, RsrkitError
from ...limits import MAX_SIDECAR_BYTES
from ..mechanism import DEFAULT_TOLERANCE, Mechanism
from ..solve.forward import SINGULAR_RCOND
from .example_robots import (
    EXAMPLE_ROBOTS,
    EXAMPLE_TREES,
    example_robot_data_dir,
    read_example_tree,
    sidecar_of,
    tree_package_dirs,
)
from .files import read_bounded
from .folder import FolderNotReplaceable, is_model_folder, write_model_folder
from .formats import EXAMPLE, MJCF, SDF, SIDECAR_FILE, URDF_FILE, ModelSource, model_source
from .loader import load_folder, read_folder
from .mechanism_check import check_same_mechanism
from .mjcf import composite_parts, load_mjcf
from .resources import ResourceRoots, dae_textures, example_robot_data_robots
from .sdf import SdfConversion, read_sdf, with_motors
from .sidecar import LoopSidecar, parse_sidecar, safe_yaml
from .urdf import check_urdf, parse_xml, robot_of
from .urdf_writer import mechanism_folder_text, with_notes

__all__ = ["convert", "write_mechanism"]

#: Where meshes from outside the source's own folder are copied, inside the output.
MESH_FOLDER = "meshes"
#: The stages a progress bar counts, each named once it is done.
STAGES = ("read", "checked", "meshes", "written")

#: Marks a stage done (its name, from ``STAGES``).
_Stage = Callable[[str], None]


def convert(
    source: str | os.PathLike,
    out: str | os.PathLike,
    *,
    force: bool = False,
    motors: Sequence[str] | None = None,
    progress: bool | None = None,
    loader: Callable[[Path], object] | None = None,
) -> Path:
    """Write ``source`` (a model folder, an ``.sdf`` or MJCF ``.xml`` file or an
    example-robot-data name) as the model folder ``out``; returns ``out``.

    Args:
        source: what to convert ([`rsrkit.core.io.formats.model_source`][] decides which).
        out: the folder to write, replaced whole: new, empty or a model folder
            (``robot.urdf`` and ``robot.yaml``; any other non-empty folder is refused,
            ``force`` or not).
        force: replace a model folder even when it holds files the new one will not (by
            default refused: the replacement would lose them).
        motors: the actuated joints to write (``name_mot``), replacing what the source
            says (an SDF's transmissions and actuating plugins, a sidecar's ``name_mot``);
            each must be a one-dof joint of the written URDF.
        progress: a bar over the stages on stderr (None: the rule of ``rsrkit._progress``,
            a bar on a terminal once the work lasts half a second).
        loader: what must load a model folder written with other ``motors`` before ``out``
            is (default: the generic loader; ``rsrkit.load`` also holds a family's design
            record to the motors it is driven by).
    """
    for text, error in ((str(source), ModelFormatError), (str(out), OutputError)):
        problem = path_problem(text)  # before any probe: the OS would raise OSError
        if problem:
            what = "cannot convert" if error is ModelFormatError else "cannot write"
            raise error(f"{what} {text[:80]!r}{'...' if len(text) > 80 else ''}: {problem}")
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise OutputError(f"{out} exists and is not a folder")
    if out.is_dir() and any(out.iterdir()) and not is_model_folder(out):
        held = sorted(p.name for p in out.iterdir())
        raise OutputError(
            f"{out} is not a model folder (it holds {listed(held)}, no {URDF_FILE} and "
            f"{SIDECAR_FILE}); converting replaces the whole folder: give a new or empty one"
        )
    found = model_source(source)
    with _stages(progress, f"converting {Path(found.name).name}") as stage:
        try:
            written = _convert(found, out, stage, motors, loader or load_folder, force)
        except FolderNotReplaceable as exc:
            raise FolderNotReplaceable(f"{exc}; or pass --force to replace it whole") from None
        stage("written")
        return written


def _convert(
    found: ModelSource,
    out: Path,
    stage: _Stage,
    motors: Sequence[str] | None,
    loader: Callable[[Path], object],
    force: bool,
) -> Path:
    if found.kind == EXAMPLE and found.name in EXAMPLE_TREES:
        text, sidecar, path = read_example_tree(found.name)
        stage("read")
        roots = ResourceRoots.of_model(path.parent, tree_package_dirs())
        urdf_xml, files = _bundle(text, roots, str(path), stage)
        sidecar = _with_motors(sidecar, urdf_xml, motors, str(path))
        return write_model_folder(out, urdf_xml, sidecar.to_yaml(), files, overwrite=force)
    if found.kind == EXAMPLE:
        entry = EXAMPLE_ROBOTS[found.name]
        root = example_robot_data_dir()
        conv = read_sdf(root / entry.path, package_dirs=[root])
        conv = with_motors(conv, entry.motors if motors is None else motors)
        # the settings rsrkit.load gives the robot, where they are not the defaults
        tolerance = entry.tolerance if entry.tolerance != DEFAULT_TOLERANCE else None
        rcond = entry.singular_rcond if entry.singular_rcond != SINGULAR_RCOND else None
        limits = None if entry.respect_limits else False
        effectors = tuple(entry.end_effectors or ())
        return _write_sdf(conv, out, stage, tolerance, rcond, limits, effectors, overwrite=force)
    if found.kind == MJCF:
        return _write_mjcf(found.local_path(), out, stage, motors, force)
    if found.kind == SDF:
        conv = read_sdf(found.local_path())
        conv = conv if motors is None else with_motors(conv, motors)
        return _write_sdf(conv, out, stage, overwrite=force)
    text, _, folder = read_folder(found.local_path())
    stage("read")
    roots = ResourceRoots.of_model(folder)
    urdf_xml, files = _bundle(text, roots, f"{folder / URDF_FILE}", stage)
    sidecar_raw = read_bounded(folder / SIDECAR_FILE, MAX_SIDECAR_BYTES, "robot.yaml")
    sidecar_text = sidecar_raw.decode("utf-8")  # read_folder checked it is UTF-8
    if motors is not None:  # the file's other keys kept as they are
        where = str(folder / SIDECAR_FILE)
        _with_motors(parse_sidecar(sidecar_text, where), urdf_xml, motors, where)
        content = safe_yaml(sidecar_text, where)
        content["name_mot"] = list(motors)
        sidecar_text = yaml.safe_dump(content, sort_keys=False, default_flow_style=None)
        with tempfile.TemporaryDirectory(prefix="rsrkit-convert-") as tmp:
            # the folder with other motors must load (e.g. a family's design record
            # names the motors it is driven by)
            staged = write_model_folder(Path(tmp) / "a", urdf_xml, sidecar_text, files)
            _load_as(staged, out, loader)
    return write_model_folder(out, urdf_xml, sidecar_text, files, overwrite=force)


def _with_motors(
    sidecar: LoopSidecar, urdf_xml: str, motors: Sequence[str] | None, where: str
) -> LoopSidecar:
    """``sidecar`` with ``motors`` as its ``name_mot`` (None: unchanged), each checked to be a
    one-dof joint of the URDF text."""
    if motors is None:
        return sidecar
    dof = [
        j.get("name")
        for j in parse_xml(urdf_xml, where).findall("joint")
        if j.get("type") not in ("fixed", "floating", "planar")
    ]
    unknown = [m for m in motors if m not in dof]
    if unknown:
        raise ModelFormatError(
            f"{where}: motors {unknown} are not one-dof joints of the URDF; valid: {', '.join(dof)}"
        )
    if len(set(motors)) != len(motors):
        raise ModelFormatError(f"motors list a joint twice: {list(motors)}")
    return replace(sidecar, motors=tuple(motors))


@contextlib.contextmanager
def _stages(progress: bool | None, label: str) -> Iterator[_Stage]:
    """A function that marks a stage of ``STAGES`` done, on a bar when one shows."""
    shown = bar(total=len(STAGES), progress=progress, desc=label, unit="stage")

    def done(name: str) -> None:
        if shown is not None:
            shown.set_postfix_str(name, refresh=False)
            shown.update()

    try:
        yield done
    finally:
        if shown is not None:
            shown.close()


def _write_sdf(
    conv: SdfConversion,
    out: Path,
    stage: _Stage,
    tolerance: float | None = None,
    singular_rcond: float | None = None,
    respect_limits: bool | None = None,
    end_effectors: tuple[str, ...] = (),
    *,
    overwrite: bool = False,
) -> Path:
    """An SDF conversion as a model folder, its sidecar with ``tolerance``,
    ``singular_rcond``, ``respect_limits`` and ``end_effectors`` (an example robot's own,
    which the folder then loads with)."""
    stage("read")
    roots = conv.resources or ResourceRoots.of_model(Path(conv.source).parent)
    urdf_xml, files = _bundle(conv.written_urdf_xml(), roots, conv.source or "<sdf>", stage)
    urdf_xml = with_notes(urdf_xml, conv.notes)  # what the URDF could not say as the SDF did
    sidecar = replace(
        sidecar_of(conv),
        tolerance=tolerance,
        singular_rcond=singular_rcond,
        respect_limits=respect_limits,
        end_effectors=end_effectors,
    )
    return write_model_folder(out, urdf_xml, sidecar.to_yaml(), files, overwrite=overwrite)


def _write_mjcf(
    path: Path, out: Path, stage: _Stage, motors: Sequence[str] | None, overwrite: bool
) -> Path:
    """An MJCF file as a model folder: loaded ([`load_mjcf`][rsrkit.core.io.mjcf.load_mjcf])
    and written by [`write_mechanism`][] (a body's several joints named as in the file)."""
    source = load_mjcf(path)
    stage("read")
    parts = composite_parts(path)
    return write_mechanism(
        source, out, part_names=parts, motors=motors, stage=stage, overwrite=overwrite
    )


def write_mechanism(
    mech: Mechanism,
    out: str | os.PathLike,
    *,
    part_names: Mapping[str, Sequence[str]] | None = None,
    motors: Sequence[str] | None = None,
    stage: _Stage | None = None,
    overwrite: bool = False,
) -> Path:
    """Any loaded mechanism as the model folder ``out``: written by
    [`mechanism_folder_text`][rsrkit.core.io.urdf_writer.mechanism_folder_text], its meshes
    bundled, and the folder loaded again and checked to be the same mechanism
    ([`check_same_mechanism`][rsrkit.core.io.mechanism_check.check_same_mechanism]) before
    ``out`` is written (replaced whole); with ``motors``, the folder with them must load
    too (``overwrite``: replace whatever ``out`` holds, else refused when it holds files
    the folder would not: [`write_model_folder`][rsrkit.core.io.folder.write_model_folder]).
    Returns ``out``."""
    out = Path(out)
    stage = stage or (lambda name: None)
    where = str(mech.source or mech.name)
    written = mechanism_folder_text(mech, part_names=part_names, where=where)
    roots = mech.resources or ResourceRoots.of_model(
        Path(mech.source) if mech.source is not None else None
    )
    urdf_xml, files = _bundle(written.urdf_xml, roots, where, stage)
    urdf_xml = with_notes(urdf_xml, written.notes)  # the bundled tree lost the comment
    sidecar = _with_motors(written.sidecar, urdf_xml, motors, where)
    with tempfile.TemporaryDirectory(prefix="rsrkit-convert-") as tmp:
        staged = write_model_folder(Path(tmp) / "a", urdf_xml, written.sidecar.to_yaml(), files)
        check_same_mechanism(mech, _load_as(staged, out), written.q_slices, where)
        if motors is not None:
            final = write_model_folder(Path(tmp) / "b", urdf_xml, sidecar.to_yaml(), files)
            _load_as(final, out)
    return write_model_folder(out, urdf_xml, sidecar.to_yaml(), files, overwrite=overwrite)


def _load_as(staged: Path, out: Path, loader: Callable[[Path], object] = load_folder) -> Any:
    """The folder staged for ``out``, loaded (by ``loader``); its errors name ``out`` (the
    folder the user asked for, not the staging one) and say that nothing was written."""
    try:
        return loader(staged)
    except RsrkitError as exc:
        text = str(exc).replace(str(staged), str(out))
        raise ModelFormatError(f"{text}; nothing written") from None


def _check_meshes(meshes: list[Path], where: str) -> None:
    """Every mesh to be copied can be read (a file that is there but that no loader reads
    is refused now, naming it, not by every later command)."""
    loader = coal.MeshLoader()
    for source in meshes:
        try:
            loader.load(str(source))
        except (RuntimeError, ValueError, OSError) as exc:
            lines = [ln.strip() for ln in str(exc).splitlines()]
            skip = ("From file", "in function", "at line", "message:", "Hint:")
            reason = [ln for ln in lines if ln and not ln.startswith(skip)]
            raise ModelFormatError(
                f"{where}: the mesh {source} cannot be read ({'; '.join(reason) or exc})"
            ) from None


def _bundle(
    urdf_xml: str, roots: ResourceRoots, where: str, stage: _Stage
) -> tuple[str, list[tuple[Path, Path]]]:
    """(URDF text with its mesh references pointing at the copies, [(file, path inside the
    output)]): the URDF checked as loading checks it, every mesh and texture located by
    the resources rule; the text is returned unchanged when no reference moves."""
    tree = parse_xml(urdf_xml, where)
    check_urdf(robot_of(tree, where), where)
    stage("checked")
    shared = example_robot_data_robots()
    shared = shared.resolve() if shared is not None else None
    home = roots.folder.resolve() if roots.folder is not None else None
    copies: dict[Path, Path] = {}  # real source file -> path inside the output
    meshes: set[Path] = set()  # the copied files that are meshes (not textures)
    changed = False
    for element in tree.iter("mesh", "texture"):
        name = element.get("filename")
        if name is None:
            continue
        found = roots.locate(name, f"{where}: <{element.tag} filename={name!r}>")
        if shared is not None and found.is_relative_to(shared):
            # example-robot-data's own meshes stay where it installed them, named as a
            # package under its robots folder (a root every load resolves), not by the
            # absolute path: the bytes would hold this machine's install location
            ref = "package://" + found.relative_to(shared).as_posix()
            if name != ref:
                element.set("filename", ref)
                changed = True
            continue
        rel = _place(found, home, copies)
        if element.tag == "mesh":
            meshes.add(found)
        if found.suffix.lower() == ".dae":
            for texture in dae_textures(found, roots, f"{where}: {name!r}"):
                _place_beside(texture, found, rel, copies, where)
        if name != rel.as_posix():
            element.set("filename", rel.as_posix())
            changed = True
    _check_meshes(sorted(meshes), where)
    stage("meshes")
    text = urdf_xml
    if changed:
        etree.indent(tree, space="  ")
        text = etree.tostring(tree, encoding="unicode") + "\n"
    return text, sorted(((src, rel) for src, rel in copies.items()), key=lambda p: str(p[1]))


def _place(found: Path, home: Path | None, copies: dict[Path, Path]) -> Path:
    """Where ``found`` goes inside the output: its path relative to the source's folder
    when it lies there, else ``meshes/<name>`` (numbered when the name is taken)."""
    if found in copies:
        return copies[found]
    if home is not None and found.is_relative_to(home):
        rel = found.relative_to(home)
    else:
        rel = Path(MESH_FOLDER) / found.name
        taken = set(copies.values())
        k = 1
        while rel in taken:
            rel = Path(MESH_FOLDER) / f"{found.stem}_{k}{found.suffix}"
            k += 1
    copies[found] = rel
    return rel


def _place_beside(texture: Path, mesh: Path, mesh_rel: Path, copies, where: str) -> None:
    """Copy a Collada texture to the same place relative to the mesh's copy."""
    if not texture.is_relative_to(mesh.parent):
        raise ModelFormatError(
            f"{where}: the texture {texture} of {mesh.name} lies outside the mesh's folder; "
            "a copy of the mesh could not find it: move it beside the mesh"
        )
    copies.setdefault(texture, mesh_rel.parent / texture.relative_to(mesh.parent))
