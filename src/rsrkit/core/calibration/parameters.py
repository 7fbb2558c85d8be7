"""Calibration parameters as directions in the placements of a model's joints (stub of
calcore's module: the types only, with the signatures calcore announced)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Parameter", "ParameterSet", "PlacementDirection"]


@dataclass(frozen=True)
class PlacementDirection:
    """One joint placement's first-order change per unit of a parameter.

    Attributes:
        joint: the URDF joint whose origin moves.
        twist: (6,) twist (linear, angular) [m or rad per unit of the parameter].
        frame: ``parent``: placement <- exp6(a twist) placement; ``local``: placement <-
            placement exp6(a twist).
    """

    joint: str
    twist: np.ndarray
    frame: str = "parent"


@dataclass(frozen=True)
class Parameter:
    """A named calibration parameter: a value of ``unit`` moving ``directions``."""

    name: str
    unit: str
    directions: tuple[PlacementDirection, ...]


@dataclass(frozen=True)
class ParameterSet:
    """The parameters one calibration identifies."""

    parameters: tuple[Parameter, ...]
