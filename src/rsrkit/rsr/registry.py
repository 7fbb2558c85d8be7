"""Loading by name or folder, shaped like ``example_robot_data.load(name)``, and the
family registry.

``load`` reads a registered model (the committed folders under ``urdf/``) or any model
folder. A folder whose sidecar carries a design record (``rsrkit.design``) loads as the
facade of the family the record names (its ``family`` key; a record without one is the
3-RSR family's, as rsrkit has always written it): a 3-RSR design as a
[`Stack`][] (``load_stack`` when the caller needs one). Every other
folder loads as a generic [`Mechanism`][].

A family plugs in with one entry of [`FAMILIES`][] (or [`register_family`][]): how
to read its record, and the facade class that builds its plug-ins
([`Family`][core.model.family.Family]) from the design.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypedDict, Unpack

from ..core.io.example_robots import load_example_robot, load_sdf
from ..core.io.formats import EXAMPLE, MJCF, SDF, model_source
from ..core.io.loader import load_text, read_folder
from ..core.io.mjcf import load_mjcf
from ..core.io.sidecar import LoopSidecar
from ..core.mechanism import DEFAULT_TOLERANCE, Mechanism
from ..errors import ModelFormatError, ParameterError
from .parameters import PAPER, LayerParameters, StackDesign
from .stack import Stack

__all__ = [
    "FAMILIES",
    "MODELS",
    "FamilyEntry",
    "LoadOptions",
    "build",
    "design_of",
    "list_models",
    "load",
    "load_stack",
    "models_dir",
    "register_family",
    "registered_folders",
]

#: The single-file formats (``model_source`` kind -> reader): each takes the file and the
#: same load options.
_FILE_READERS: dict[str, Callable[..., Mechanism]] = {SDF: load_sdf, MJCF: load_mjcf}

#: Model name -> design, for the committed folders under ``urdf/``.
MODELS: dict[str, StackDesign] = {
    "rsr_single": StackDesign(PAPER, layers=1),
    "rsr_double": StackDesign(PAPER, layers=2, coupled=True),
    "rsr_double_uncoupled": StackDesign(PAPER, layers=2, coupled=False),
}


def models_dir() -> Path:
    """Folder holding the committed model folders (``urdf/`` of the source tree, or the
    copy packaged inside the installed wheel)."""
    here = Path(__file__).resolve().parent.parent
    packaged = here / "models"
    if packaged.is_dir():
        return packaged
    return here.parents[1] / "urdf"


def registered_folders() -> dict[str, Path]:
    """Model name -> its committed folder, for [`rsrkit.core.io.formats.model_source`][]."""
    return {name: models_dir() / name for name in MODELS}


def list_models() -> list[str]:
    """Names accepted by [`load`][]."""
    return sorted(MODELS)


def _stack_design(record: Mapping, where: str) -> StackDesign:
    """The 3-RSR design of a ``rsrkit.design`` record."""
    try:
        params = LayerParameters.from_dict(dict(record["parameters"]))
        return StackDesign(params, layers=int(record["layers"]), coupled=bool(record["coupled"]))
    except (KeyError, TypeError, ValueError, ParameterError) as exc:
        raise ModelFormatError(f"{where}: invalid rsrkit.design record: {exc}") from None


@dataclass(frozen=True)
class FamilyEntry:
    """How one mechanism family loads from a folder.

    Attributes:
        read: (the sidecar's ``rsrkit.design`` record, where) -> the family's design;
            raises ModelFormatError for a record it cannot read.
        factory: the family's facade (a Mechanism subclass, or a callable with its
            keyword arguments and ``design``), which hands the core its plug-ins.
    """

    read: Callable[[Mapping, str], Any]
    factory: Callable[..., Mechanism]


#: The family registry: the ``family`` of a sidecar's design record -> its entry.
FAMILIES: dict[str, FamilyEntry] = {
    "rsr": FamilyEntry(_stack_design, Stack),
}
#: The family of a design record without a ``family`` key.
DEFAULT_FAMILY = "rsr"


def register_family(name: str, entry: FamilyEntry) -> None:
    """Register a family under ``name`` (the ``family`` of its design records)."""
    if not isinstance(name, str) or not name:
        raise ParameterError(f"a family name must be a non-empty string, got {name!r}")
    FAMILIES[name] = entry


def _family_of(sidecar: LoopSidecar, where: str) -> tuple[str, FamilyEntry, Any] | None:
    """(name, entry, design) of the family a sidecar's design record names, or None for a
    sidecar without one."""
    record = sidecar.design
    if record is None:
        return None
    if not isinstance(record, Mapping):
        raise ModelFormatError(f"{where}: invalid rsrkit.design record: not a mapping")
    name = record.get("family", DEFAULT_FAMILY)
    entry = FAMILIES.get(name) if isinstance(name, str) else None
    if entry is None:
        raise ModelFormatError(
            f"{where}: rsrkit.design names the family {name!r}, which is not registered "
            f"(registered: {', '.join(sorted(FAMILIES))})"
        )
    return name, entry, entry.read(record, where)


def design_of(sidecar: LoopSidecar, where: str) -> StackDesign | None:
    """The 3-RSR design recorded in a sidecar's ``rsrkit.design``, or None (no record, or
    another family's)."""
    found = _family_of(sidecar, where)
    if found is None or found[0] != DEFAULT_FAMILY:
        return None
    return found[2]


def load(
    name_or_folder: str | Path,
    *,
    tolerance: float = DEFAULT_TOLERANCE,
    respect_limits: bool = True,
    mimic: bool = True,
    trust: bool = False,
    package_dirs: Sequence[str | Path] = (),
) -> Mechanism:
    """Load a registered model by name, a model folder (robot.urdf + robot.yaml), an SDF
    file with loop joints, a MuJoCo MJCF ``.xml`` file (equality loops, joint couplings,
    actuators: [`rsrkit.core.io.mjcf`][]), or a closed-loop robot of example-robot-data by
    name.

    Args:
        name_or_folder: a name of [`list_models`][] or [`list_example_robots`][], a
            model folder, an ``.sdf`` or an MJCF ``.xml`` file.
        tolerance: closure tolerance relative to the mechanism's size (CAD-rounded models
            whose loops close only to ~1e-7 of their size need ~1e-6).
        respect_limits: solutions must keep every joint within its URDF limits.
        mimic: honour URDF ``<mimic>`` tags as couplings (Gepetto's loader ignores them).
        trust: read the model's meshes and textures from anywhere; by default only
            files inside the folder, ``package_dirs`` and example-robot-data's robots are
            read ([`rsrkit.core.io.resources`][]).
        package_dirs: further folders the model's meshes may come from.
    """
    source = model_source(name_or_folder, registered_folders())
    reader = _FILE_READERS.get(source.kind)
    if reader is not None:
        return reader(
            source.local_path(),
            tolerance=tolerance,
            respect_limits=respect_limits,
            trust=trust,
            package_dirs=package_dirs,
        )
    if source.kind == EXAMPLE:  # the robot's own needs unless the caller asked otherwise
        return load_example_robot(
            source.name,
            tolerance=None if tolerance == DEFAULT_TOLERANCE else tolerance,
            respect_limits=None if respect_limits else False,
            trust=trust,
        )
    text, sidecar, folder = read_folder(source.local_path())
    return _load(
        text, sidecar, folder.name, folder, tolerance, respect_limits, mimic, trust, package_dirs
    )


class LoadOptions(TypedDict, total=False):
    """The keyword arguments of [`load`][] (and [`load_stack`][])."""

    tolerance: float
    respect_limits: bool
    mimic: bool
    trust: bool
    package_dirs: Sequence[str | Path]


def load_stack(name_or_folder: str | Path, **options: Unpack[LoadOptions]) -> Stack:
    """[`load`][] of a 3-RSR stack: a name of [`list_models`][] or a folder whose
    sidecar records a 3-RSR design (ParameterError for any other model)."""
    return _stack(load(name_or_folder, **options))


def _stack(mech: Mechanism) -> Stack:
    if not isinstance(mech, Stack):
        raise ParameterError(
            f"{mech.name!r} is not a 3-RSR stack (its robot.yaml has no 3-RSR rsrkit.design record)"
        )
    return mech


def _load(
    text,
    sidecar,
    name,
    folder,
    tolerance,
    respect_limits,
    mimic=True,
    trust=False,
    package_dirs=(),
) -> Mechanism:
    where = str(folder / "robot.yaml") if folder is not None else "<robot.yaml>"
    family = _family_of(sidecar, where)
    options = {
        "name": name,
        "package_dir": folder,
        "source": folder,
        "tolerance": tolerance,
        "respect_limits": respect_limits,
        "mimic": mimic,
        "trust": trust,
        "package_dirs": package_dirs,
    }
    if family is None:
        return load_text(text, sidecar, **options)
    name, entry, design = family
    try:
        return load_text(text, sidecar, factory=entry.factory, extra={"design": design}, **options)
    except (KeyError, RuntimeError, IndexError) as exc:  # the design's names or motors
        raise ModelFormatError(
            f"{where}: its rsrkit.design record ({getattr(design, 'name', name)}) does not "
            f"match the model ({str(exc).strip(chr(39))}); remove the rsrkit key to load the "
            "folder as a generic robot"
        ) from None


def build(params: LayerParameters, layers: int = 1, coupled: bool = True) -> Stack:
    """Generate and load a stack of ``layers`` layers in memory (no files written)."""
    from .generator import generate  # imported on use: yourdfpy, trimesh and scipy (~0.7 s)

    design = StackDesign(params, layers=layers, coupled=coupled)
    generated = generate(design)
    return _stack(
        _load(generated.urdf_xml, generated.sidecar, generated.name, None, DEFAULT_TOLERANCE, True)
    )
