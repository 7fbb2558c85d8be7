"""Where things are in a 3-RSR stack: leg azimuths, anchor frames and names.

Conventions (docs/mechanisms.md): world frame O at the base centre, z up, x toward
A1. Leg i = 1, 2, 3 sits at azimuth a_i = 0, 120, 240 deg with radial unit u_i and
tangent t_i = z x u_i. The revolute of a leg at radius R has its frame at R u_i,
rotated by a_i about z, so the joint axis is the frame's y axis (t_i).

Names: layer n (1-based, bottom first) uses the prefix ``l<n>_``; loops are numbered
k = 3 (n - 1) + i. Names sort layer by layer, which urdfdom relies on for mimic joints.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..errors import ParameterError

__all__ = [
    "BASE_LINK",
    "LEGS_PER_LAYER",
    "LEG_AZIMUTHS",
    "LayerNames",
    "LegNames",
    "LevelPose",
    "anchor_placement",
    "layer_prefix",
    "level_pose",
    "motor_names",
    "radial",
    "stack_names",
    "tangent",
]


#: Azimuths a_i of the three legs [rad].
LEG_AZIMUTHS: tuple[float, float, float] = (0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0)
LEGS_PER_LAYER = 3
BASE_LINK = "base"

# (cos a_i, sin a_i), exact up to the correctly rounded sqrt: a libm cos/sin of 2 pi / 3
# differs between CPUs in its last bit, and the generated files must not.
_HALF_SQRT3 = math.sqrt(3.0) / 2.0
_AZIMUTH_COS_SIN = ((1.0, 0.0), (-0.5, _HALF_SQRT3), (-0.5, -_HALF_SQRT3))


def radial(leg: int) -> np.ndarray:
    """u_i, the unit radial vector of leg ``leg`` (0-based) in its layer's frame."""
    c, s = _AZIMUTH_COS_SIN[leg]
    return np.array([c, s, 0.0])


def tangent(leg: int) -> np.ndarray:
    """t_i = z x u_i, the revolute axis direction of leg ``leg`` (0-based)."""
    c, s = _AZIMUTH_COS_SIN[leg]
    return np.array([-s, c, 0.0])


def anchor_placement(leg: int, radius: float) -> pin.SE3:
    """Frame of a leg's revolute in its platform frame: at ``radius`` [m] along u_i, y axis
    = t_i."""
    u, t = radial(leg), tangent(leg)
    return pin.SE3(np.column_stack([u, t, (0.0, 0.0, 1.0)]), radius * u)


@dataclass(frozen=True)
class LegNames:
    """Names of the joints, links and loop frames of one leg."""

    layer: int
    leg: int
    loop: int
    input_joint: str
    lower_link: str
    passive_joint: str
    upper_link: str
    frame_a: str
    frame_b: str


@dataclass(frozen=True)
class LayerNames:
    """Names of one layer: its base (the link below), platform and legs."""

    layer: int
    base_link: str
    platform_link: str
    platform_joint: str
    legs: tuple[LegNames, LegNames, LegNames]


def layer_prefix(layer: int, layers: int) -> str:
    """``l<n>_``, zero-padded so that names sort in layer order for any stack height."""
    width = len(str(layers))
    return f"l{layer:0{width}d}_"


def motor_names(layers: int, coupled: bool) -> tuple[str, ...]:
    """The motors of a stack, in ``name_mot`` order: the bottom layer's three inputs, or,
    uncoupled, every layer's (the upper layers of a coupled stack follow their couplings)."""
    names = stack_names(layers)
    driven = names[:1] if coupled else names
    return tuple(leg.input_joint for layer in driven for leg in layer.legs)


def stack_names(layers: int) -> tuple[LayerNames, ...]:
    """The names of every layer of an ``layers``-high stack, bottom first."""
    out = []
    below = BASE_LINK
    for n in range(1, layers + 1):
        p = layer_prefix(n, layers)
        legs = []
        for i in range(LEGS_PER_LAYER):
            k = LEGS_PER_LAYER * (n - 1) + i + 1
            legs.append(
                LegNames(
                    layer=n,
                    leg=i + 1,
                    loop=k,
                    input_joint=f"{p}input_{i + 1}",
                    lower_link=f"{p}lower_{i + 1}",
                    passive_joint=f"{p}passive_{i + 1}",
                    upper_link=f"{p}upper_{i + 1}",
                    frame_a=f"closedloop{k}_A",
                    frame_b=f"closedloop{k}_B",
                )
            )
        first, second, third = legs
        out.append(
            LayerNames(
                layer=n,
                base_link=below,
                platform_link=f"{p}platform",
                platform_joint=f"{p}platform_joint",
                legs=(first, second, third),
            )
        )
        below = f"{p}platform"
    return tuple(out)


@dataclass(frozen=True)
class LevelPose:
    """The designed home pose of one layer: every input at ``home_input``, platform level.

    Attributes:
        height: height of the platform frame above the layer's base frame [m].
        passive_angle: angle of each platform-side revolute [rad] (-beta for equal radii).
        knee_radial: radial coordinate of the knees, R - l cos(beta) [m].
    """

    height: float
    passive_angle: float
    knee_radial: float


def level_pose(
    base_radius: float, platform_radius: float, link_length: float, beta: float
) -> LevelPose:
    """Solve one leg for a level platform with all inputs at ``beta`` [rad].

    The knee is at C = (R - l cos b) u + l sin b z; the platform revolute at
    B = R_p u + h z with |B - C| = l and the upper link going up (h > l sin b).
    """
    R, Rp, l = base_radius, platform_radius, link_length
    cx = R - l * math.cos(beta)
    cz = l * math.sin(beta)
    dx = Rp - cx
    disc = l * l - dx * dx
    if disc < 0.0:
        raise ParameterError(
            f"at beta={beta!r} rad the upper link (l = {l!r} m) cannot reach the platform "
            f"revolute {abs(dx):.6g} m away horizontally"
        )
    h = cz + math.sqrt(disc)
    # B -> C in the passive joint frame is l (-cos g, 0, sin g) (rotation g about y of -x).
    gamma = math.atan2(cz - h, dx)
    return LevelPose(height=h, passive_angle=gamma, knee_radial=cx)
