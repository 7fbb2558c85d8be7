"""Rigid transforms of the SDF conversion: 4x4 homogeneous matrices (model frame unless
said otherwise) and the URDF/SDF roll-pitch-yaw convention R = Rz(yaw) Ry(pitch) Rx(roll)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

__all__ = ["I4", "inverse", "relative", "rpy_matrix", "transform"]


def rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    """Rz(y) Ry(p) Rx(r) [rad]."""
    cr, sr, cp, sp, cy, sy = (
        math.cos(r),
        math.sin(r),
        math.cos(p),
        math.sin(p),
        math.cos(y),
        math.sin(y),
    )
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def transform(R: np.ndarray, p: Sequence[float]) -> np.ndarray:
    """The 4x4 transform of rotation R and translation p [m]."""
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def inverse(T: np.ndarray) -> np.ndarray:
    """T^-1 of a rigid transform."""
    R, p = T[:3, :3], T[:3, 3]
    return transform(R.T, -R.T @ p)


def relative(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """B expressed in A: A^-1 B."""
    return inverse(A) @ B


#: The identity transform (copy it before changing it).
I4 = np.eye(4)
