"""The named models shipped with rsrkit, shaped like ``example_robot_data.load(name)``."""

from __future__ import annotations

from pathlib import Path

from ..core.io.loader import load_folder, load_text
from ..core.mechanism import Mechanism
from ..errors import UnknownNameError
from .generator import generate
from .parameters import PAPER, LayerParameters, StackDesign

#: Model name -> design, for the committed folders under ``urdf/``.
MODELS: dict[str, StackDesign] = {
    "rsr_single": StackDesign(PAPER, layers=1),
    "rsr_double": StackDesign(PAPER, layers=2, coupled=True),
    "rsr_double_uncoupled": StackDesign(PAPER, layers=2, coupled=False),
}


def models_dir() -> Path:
    """Folder holding the committed model folders (``urdf/`` of the source tree, or the
    copy packaged inside the installed wheel)."""
    here = Path(__file__).resolve().parent
    packaged = here / "models"
    if packaged.is_dir():
        return packaged
    return here.parents[2] / "urdf"


def list_models() -> list[str]:
    """Names accepted by :func:`load`."""
    return sorted(MODELS)


def load(name_or_folder: str | Path) -> Mechanism:
    """Load a registered model by name, or any folder holding robot.urdf + robot.yaml."""
    key = str(name_or_folder)
    if key in MODELS:
        return load_folder(models_dir() / key)
    try:
        is_folder = Path(name_or_folder).is_dir()
    except (TypeError, ValueError, OSError):  # not a path, or one the OS refuses
        is_folder = False
    if is_folder:
        return load_folder(Path(name_or_folder))
    raise UnknownNameError(
        f"unknown model {key!r}: not a registered name ({', '.join(list_models())}) and not a "
        "folder holding robot.urdf + robot.yaml"
    )


def build(params: LayerParameters, layers: int = 1, coupled: bool = True) -> Mechanism:
    """Generate and load a stack of ``layers`` layers in memory (no files written)."""
    design = StackDesign(params, layers=layers, coupled=coupled)
    generated = generate(design)
    return load_text(generated.urdf_xml, generated.sidecar, name=generated.name)
