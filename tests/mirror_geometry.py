"""Closed-form geometry of one 3-RSR layer in the designed (mirror) mode, for the tests.

Independent of rsrkit (no rsrkit code), the URDF, the Jacobians and the solvers: knees
from the paper's eq. 9 (corrected, docs/errata.md), the knee plane, and the platform as the
mirror image of the base in that plane (docs/mechanisms.md): O1 = 2 d n,
Rot = (I - 2 n n^T) diag(1, 1, -1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

Z = np.array([0.0, 0.0, 1.0])
AZIMUTHS = (0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0)


def radial(leg: int) -> np.ndarray:
    """u_i, the radial unit vector of leg ``leg`` (0-based)."""
    return np.array([math.cos(AZIMUTHS[leg]), math.sin(AZIMUTHS[leg]), 0.0])


def tangent(leg: int) -> np.ndarray:
    """t_i = z x u_i, the revolute axis of leg ``leg`` (0-based)."""
    return np.cross(Z, radial(leg))


def knee(R: float, l: float, beta: float, leg: int) -> np.ndarray:
    """C_i = A_i + l (-cos b u_i + sin b z), in the layer's base frame [m]."""
    u = radial(leg)
    return R * u + l * (-np.cos(beta) * u + np.sin(beta) * Z)


@dataclass(frozen=True)
class KneePlane:
    """Unit normal n (n_z > 0) and offset d (n . x = d) of the plane through the knees."""

    normal: np.ndarray
    offset: float

    @property
    def tilt(self) -> float:
        """phi, the angle between n and z [rad]."""
        return float(np.arccos(np.clip(self.normal[2], -1.0, 1.0)))


def knee_plane(R: float, l: float, betas) -> KneePlane:
    c = [knee(R, l, b, i) for i, b in enumerate(betas)]
    n = np.cross(c[1] - c[0], c[2] - c[0])
    n = n / np.linalg.norm(n)
    if n[2] < 0:
        n = -n
    return KneePlane(n, float(n @ c[0]))


def mirror_platform(R: float, l: float, betas) -> pin.SE3:
    """Pose of the platform frame in the layer's base frame (mirror mode)."""
    k = knee_plane(R, l, betas)
    n = k.normal
    rot = (np.eye(3) - 2.0 * np.outer(n, n)) @ np.diag([1.0, 1.0, -1.0])
    return pin.SE3(rot, 2.0 * k.offset * n)


def layer_pose(R: float, l: float, betas) -> np.ndarray:
    """4x4 pose of a layer's platform in its base frame (mirror mode)."""
    return mirror_platform(R, l, betas).homogeneous


def stack_top_pose(R: float, l: float, layer_inputs) -> np.ndarray:
    """4x4 pose of the top platform of a stack, each layer with its own inputs."""
    pose = np.eye(4)
    for betas in layer_inputs:
        pose = pose @ layer_pose(R, l, betas)
    return pose


def base_revolute(R: float, leg: int) -> tuple[np.ndarray, np.ndarray]:
    """(point A_i, axis t_i) of a layer's input revolute, in its base frame."""
    return R * radial(leg), tangent(leg)


def platform_revolute(platform: pin.SE3, R: float, leg: int) -> tuple[np.ndarray, np.ndarray]:
    """(point B_i, axis Rot t_i) of a layer's platform revolute, in its base frame."""
    return platform.act(R * radial(leg)), platform.rotation @ tangent(leg)


def reflection_line(a: KneePlane, b: KneePlane) -> tuple[np.ndarray, np.ndarray]:
    """(point, direction) of the common line of two planes (not parallel)."""
    d = np.cross(a.normal, b.normal)
    d = d / np.linalg.norm(d)
    A = np.vstack([a.normal, b.normal, d])
    p = np.linalg.solve(A, np.array([a.offset, b.offset, 0.0]))
    return p, d
