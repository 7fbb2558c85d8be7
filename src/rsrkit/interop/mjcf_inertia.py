"""The inertias MuJoCo refuses, and what the MJCF export does with them.

MuJoCo refuses a moving body whose mass or inertia is not positive ("mass and inertia of
moving bodies must be larger than mjMINVAL", mjMINVAL = 1e-15) and a ``fullinertia``
whose eigenvalues are not ("inertia must have positive eigenvalues"). Published models
have such bodies where Pinocchio needs none: an SDF link without ``<inertial>`` (mass 0),
a PyBullet URDF's point masses (inertia 5e-26 kg m^2), an intermediate link whose mass sits
in its neighbours. The export writes their inertias as the model gives them and sets
MuJoCo's own compiler bounds, ``<compiler boundmass=... boundinertia=...>``: MuJoCo raises
every body's mass to at least ``boundmass`` and each principal moment to at least
``boundinertia`` ([`inertia_bounds`][]).

- A body needs the bounds ([`unusable`][]) when its mass or a principal moment is at most
  [`UNUSABLE`][] (1000 times mjMINVAL, so that MuJoCo's own test never sees a value near
  its threshold). The bounds are written only then: the export of every other model is
  unchanged (every body of the test corpus is above: its lightest moving body is
  1e-9 kg, its smallest principal moment 1.6e-11 kg m^2).
- The bounds are [`BOUND_FRACTION`][] of the robot's heaviest moving body and of its
  largest moment of inertia, each rounded down to a power of ten. Not a tiny absolute
  floor: MuJoCo's loops are soft constraints whose stiffness scales with the inertia the
  constraint moves, so a loop through a 1e-10 kg body opens under load (a four-bar whose
  coupler has no mass: 8 mm after 100 steps under gravity, 0.4 m after 1 s). With 1e-3 of
  the heaviest body, four robots whose loop link was emptied (drake_four_bar, digit_like,
  robot_delta, cassie_like) hold their loops to 1e-7 m after 100 and 2000 steps.
- The bounds apply to every body (MuJoCo's rule): the export notes every body they raise,
  the usable light ones included. A model with no moving body of usable inertia has nothing
  to scale the bounds from and is refused, naming a body.

Inertias that break the triangle inequality (A + B >= C of the principal moments, which
MuJoCo checks to a relative 1e-12) are balanced by MuJoCo's ``balanceinertia``, with a
note.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..errors import ModelFormatError

__all__ = [
    "BOUND_FRACTION",
    "UNUSABLE",
    "InertiaBounds",
    "inertia_bounds",
    "unusable",
    "violates_triangle",
]

#: A mass [kg] or principal moment [kg m^2] at or below this is not usable in MuJoCo.
UNUSABLE = 1e-12
#: The bounds, as a fraction of the heaviest moving body's mass and of the largest moment.
BOUND_FRACTION = 1e-3


def _moments(inertia: pin.Inertia) -> np.ndarray:
    """Principal moments about the centre of mass [kg m^2], ascending."""
    return np.linalg.eigvalsh(np.asarray(inertia.inertia))


def unusable(inertia: pin.Inertia) -> bool:
    """A moving body's inertia that MuJoCo refuses (or nearly): mass or a principal moment
    at most [`UNUSABLE`][] (NaN too)."""
    if not inertia.mass > UNUSABLE:
        return True
    return not bool(_moments(inertia)[0] > UNUSABLE)


@dataclass(frozen=True)
class InertiaBounds:
    """MuJoCo's compiler bounds for one export.

    Attributes:
        mass: ``boundmass`` [kg].
        inertia: ``boundinertia`` [kg m^2].
        raised: the bodies they raise, in body order.
    """

    mass: float
    inertia: float
    raised: tuple[str, ...]


def _power_below(value: float) -> float:
    """The power of ten at or below ``value`` (> 0), as an exact decimal's float."""
    return float(f"1e{math.floor(math.log10(value) + 1e-9)}")


def inertia_bounds(bodies: Mapping[str, pin.Inertia], where: str) -> InertiaBounds | None:
    """The bounds for the moving ``bodies`` (name -> Pinocchio inertia),
    None when every body is usable (module docstring).

    Raises:
        ModelFormatError: no moving body has a usable inertia (``where``: the robot)."""
    bad = [name for name, inertia in bodies.items() if unusable(inertia)]
    if not bad:
        return None
    good = [inertia for inertia in bodies.values() if not unusable(inertia)]
    if not good:
        raise ModelFormatError(
            f"no moving body of {where} has a usable mass and inertia (e.g. {bad[0]!r}): "
            "MuJoCo needs them to simulate it; give its links an <inertial>"
        )
    mass = _power_below(BOUND_FRACTION * max(i.mass for i in good))
    moment = _power_below(BOUND_FRACTION * max(float(_moments(i)[-1]) for i in good))
    raised = tuple(
        name
        for name, inertia in bodies.items()
        if not inertia.mass >= mass or not _moments(inertia)[0] >= moment
    )
    return InertiaBounds(mass, moment, raised)


def violates_triangle(inertia: pin.Inertia) -> bool:
    """Principal moments that break A + B >= C (MuJoCo's check, relative 1e-12)."""
    if inertia.mass <= 0.0:
        return False
    moments = np.sort(_moments(inertia))
    return bool(moments[0] + moments[1] < moments[2] * (1.0 - 1e-12))
