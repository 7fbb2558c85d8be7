"""rsrkit: single- and double-layer 3-RSR parallel mechanisms as checkable Pinocchio models.

Pipeline: parameters -> URDF generation -> files (``urdf/``) -> loading -> closure
solving -> analysis -> viewing. Units are SI and radians throughout.
"""

from .core.mechanism import Mechanism
from .errors import (
    ConvergenceError,
    ModelFormatError,
    ParameterError,
    RsrkitError,
    SingularityError,
    UnknownNameError,
    UnreachableError,
)
from .rsr.parameters import PAPER, PAPER_EQ9, PRESETS, LayerParameters, StackDesign, preset
from .rsr.registry import build, list_models, load, models_dir

__version__ = "0.1.0"

__all__ = [
    "PAPER",
    "PAPER_EQ9",
    "PRESETS",
    "ConvergenceError",
    "LayerParameters",
    "Mechanism",
    "ModelFormatError",
    "ParameterError",
    "RsrkitError",
    "SingularityError",
    "StackDesign",
    "UnknownNameError",
    "UnreachableError",
    "build",
    "list_models",
    "load",
    "models_dir",
    "preset",
]
