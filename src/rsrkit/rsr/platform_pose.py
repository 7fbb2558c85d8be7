"""Platform poses along a path, in the paper's terms: height, tilt and tilt azimuth.

The paper describes a platform's orientation as a rotation by the tilt theta about
the horizontal axis (-sin delta, cos delta, 0); its normal is then
z1 = (sin theta cos delta, sin theta sin delta, cos theta), which gives theta and
delta back from any rotation (delta is undefined, reported 0, when theta = 0).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..errors import ParameterError
from .stack import Stack

__all__ = [
    "PoseSeries",
    "platform_pose_series",
    "tilt_azimuth",
]


def tilt_azimuth(pose: pin.SE3) -> tuple[float, float]:
    """(theta, delta) [rad] of a pose: angle of its z axis from the vertical, and the
    azimuth toward which it leans."""
    normal = pose.rotation[:, 2]
    tilt = math.acos(max(-1.0, min(1.0, float(normal[2]))))
    horizontal = math.hypot(normal[0], normal[1])
    azimuth = math.atan2(normal[1], normal[0]) if horizontal > 1e-12 else 0.0
    return tilt, azimuth


@dataclass(frozen=True)
class PoseSeries:
    """One platform's pose along a path (world frame).

    Attributes:
        platform: the platform link's name.
        position: platform centre O_n, shape (samples, 3) [m].
        tilt: theta, angle of the platform normal from the vertical (samples,) [rad].
        azimuth: delta, direction of the lean (samples,) [rad].
    """

    platform: str
    position: np.ndarray
    tilt: np.ndarray
    azimuth: np.ndarray

    @property
    def height(self) -> np.ndarray:
        """z of the platform centre (samples,) [m]."""
        return self.position[:, 2]


def platform_pose_series(mech: Stack, configurations: Sequence[np.ndarray]) -> list[PoseSeries]:
    """Pose series of every platform, bottom to top, over ``configurations``."""
    if not isinstance(mech, Stack):
        raise ParameterError(f"{mech.name} has no 3-RSR platforms to follow")
    poses = [mech.platform_poses(q) for q in configurations]
    out = []
    for n, layer in enumerate(mech.layers):
        angles = np.array([tilt_azimuth(p[n]) for p in poses]).reshape(-1, 2)
        position = np.array([p[n].translation for p in poses]).reshape(-1, 3)
        out.append(PoseSeries(layer.platform, position, angles[:, 0], angles[:, 1]))
    return out
