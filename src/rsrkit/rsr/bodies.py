"""The rigid bodies of a 3-RSR stack as geometric primitives, and their inertia.

Each body is a short list of primitives (cylinders and spheres) placed in the body
frame. The same list gives the visual and collision geometry of the URDF and, with
the material density, the body's inertia (summed with ``pin.Inertia``), so that mass,
centre of mass and rotational inertia always agree with what is drawn.

Body frames: a link's frame sits on its revolute axis (the frame's y axis) and the
link extends along -x to the knee at (-l, 0, 0). Platforms and the base are discs
centred on their frame's origin, normal z.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .parameters import LayerParameters

__all__ = [
    "HUB_LENGTH_FACTOR",
    "HUB_RADIUS_FACTOR",
    "Primitive",
    "body_inertia",
    "disc",
    "lower_link",
    "upper_link",
]


# Orientations taking a primitive's own axis (z for URDF cylinders) to a body axis.
_Z_TO_X = pin.utils.rotate("y", math.pi / 2)
_Z_TO_Y = pin.utils.rotate("x", -math.pi / 2)

#: Hub (revolute axis) proportions relative to the link radius.
HUB_RADIUS_FACTOR = 1.6
HUB_LENGTH_FACTOR = 4.0


@dataclass(frozen=True)
class Primitive:
    """A cylinder (axis z of ``placement``) or a sphere placed in a body frame.

    Attributes:
        shape: "cylinder" or "sphere".
        radius: [m].
        length: cylinder length [m] (0 for a sphere).
        placement: pose of the primitive in the body frame.
        role: what it depicts ("link", "hub", "knee", "disc"), used in geometry names.
    """

    shape: str
    radius: float
    length: float
    placement: pin.SE3
    role: str

    @property
    def volume(self) -> float:
        """[m^3]."""
        if self.shape == "sphere":
            return 4.0 / 3.0 * math.pi * self.radius**3
        return math.pi * self.radius**2 * self.length

    def inertia(self, density: float) -> pin.Inertia:
        """Spatial inertia [kg, m, kg m^2] of the solid primitive of ``density``
        [kg/m^3], expressed in the body frame."""
        mass = density * self.volume
        if self.shape == "sphere":
            local = pin.Inertia.FromSphere(mass, self.radius)
        else:
            local = pin.Inertia.FromCylinder(mass, self.radius, self.length)
        return self.placement.act(local)


def body_inertia(primitives: list[Primitive], density: float) -> pin.Inertia:
    """Sum of the primitives' inertias [kg, m, kg m^2] in the body frame."""
    total = pin.Inertia.Zero()
    for p in primitives:
        total = total + p.inertia(density)
    return total


def _hub(params: LayerParameters) -> Primitive:
    r = params.link_radius
    return Primitive(
        "cylinder",
        HUB_RADIUS_FACTOR * r,
        HUB_LENGTH_FACTOR * r,
        pin.SE3(_Z_TO_Y, np.zeros(3)),
        "hub",
    )


def _rod(params: LayerParameters) -> Primitive:
    l = params.link_length
    return Primitive(
        "cylinder",
        params.link_radius,
        l,
        pin.SE3(_Z_TO_X, np.array([-l / 2.0, 0.0, 0.0])),
        "link",
    )


def lower_link(params: LayerParameters) -> list[Primitive]:
    """Input-side link: hub on the base revolute, rod, knee sphere at (-l, 0, 0)."""
    knee = Primitive(
        "sphere",
        params.knee_radius,
        0.0,
        pin.SE3(np.eye(3), np.array([-params.link_length, 0.0, 0.0])),
        "knee",
    )
    return [_hub(params), _rod(params), knee]


def upper_link(params: LayerParameters) -> list[Primitive]:
    """Platform-side link: hub on the platform revolute and rod to the knee."""
    return [_hub(params), _rod(params)]


def disc(radius: float, params: LayerParameters) -> list[Primitive]:
    """A base or platform plate of ``radius`` [m] (thickness ``params.platform_thickness``),
    centred on the frame origin."""
    return [Primitive("cylinder", radius, params.platform_thickness, pin.SE3.Identity(), "disc")]
