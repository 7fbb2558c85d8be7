"""An independent reference for the 3-RSR pose: the mirror construction of DESIGN.md
section 1, written from the geometry alone (no rsrkit code).

Knees C_i = R u_i + l (-cos b_i u_i + sin b_i z); n = unit normal of the knee plane
(n_z > 0), d = n . C_1; the platform is the base mirrored in that plane:
O1 = 2 d n, Rot = (I - 2 n n^T) diag(1, 1, -1).
"""

from __future__ import annotations

import math

import numpy as np

AZIMUTHS = (0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0)


def layer_pose(radius: float, link: float, beta) -> np.ndarray:
    """4x4 pose of a layer's platform in its base frame, for inputs beta [rad]."""
    knees = []
    for a, b in zip(AZIMUTHS, beta, strict=True):
        u = np.array([math.cos(a), math.sin(a), 0.0])
        knees.append(radius * u + link * (-math.cos(b) * u + math.sin(b) * np.array([0, 0, 1.0])))
    c1, c2, c3 = knees
    n = np.cross(c2 - c1, c3 - c1)
    n /= np.linalg.norm(n)
    if n[2] < 0:
        n = -n
    d = float(n @ c1)
    pose = np.eye(4)
    pose[:3, :3] = (np.eye(3) - 2.0 * np.outer(n, n)) @ np.diag([1.0, 1.0, -1.0])
    pose[:3, 3] = 2.0 * d * n
    return pose


def stack_top_pose(radius: float, link: float, layer_inputs) -> np.ndarray:
    """4x4 pose of the top platform of a stack, each layer with its own inputs."""
    pose = np.eye(4)
    for beta in layer_inputs:
        pose = pose @ layer_pose(radius, link, beta)
    return pose
