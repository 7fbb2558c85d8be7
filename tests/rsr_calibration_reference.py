"""An independent forward kinematics of a 3-RSR stack whose every leg has its own
dimensions: the truth the calibration tests measure (shares no code with rsrkit).

Geometry (docs/mechanisms.md, in numpy only): leg i of layer n has its input revolute
at radius ``base_radius`` and azimuth 2 pi (i - 1) / 3 + ``base_angle`` of the layer's
base frame (the platform below, above layer 1), its y axis the tangent; the lower link
reaches the knee at (-``lower_link``, 0, 0) of that revolute's frame turned by the input
angle plus ``zero``; the platform-side revolute sits at radius ``platform_radius`` and the
nominal azimuth of the platform frame, and the upper link reaches the same knee at
(-``upper_link``, 0, 0) of its frame turned by the passive angle gamma. In a coupled
stack layer n + 1's input angle is -gamma of layer n's same leg (plus its ``zero``).
Each layer's platform pose and passive angles solve the nine knee equations by
scipy's least squares from the mirror image of the base in the knees' plane.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation


class Unclosed(Exception):
    """The legs cannot close at these inputs (out of the truth's workspace)."""


DIMENSIONS = ("base_radius", "base_angle", "lower_link", "upper_link", "zero", "platform_radius")


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


@dataclass
class Leg:
    base_radius: float
    base_angle: float
    lower_link: float
    upper_link: float
    zero: float
    platform_radius: float


@dataclass
class TrueStack:
    """legs[n][i]: the dimensions of leg i + 1 of layer n + 1; ``coupled`` as rsrkit's."""

    legs: list[list[Leg]]
    coupled: bool = True
    solves: list = field(default_factory=list)

    @classmethod
    def nominal(cls, R: float, l: float, layers: int) -> TrueStack:
        return cls([[Leg(R, 0.0, l, l, 0.0, R) for _ in range(3)] for _ in range(layers)])

    def perturbed(self, deviations: dict[str, float]) -> TrueStack:
        """A copy with ``l<n>_leg<i>_<dimension>`` increased by the given values."""
        legs = [[Leg(**vars(leg)) for leg in layer] for layer in self.legs]
        for name, value in deviations.items():
            layer, leg, dim = name.split("_", 2)
            target = legs[int(layer[1:]) - 1][int(leg[3:]) - 1]
            setattr(target, dim, getattr(target, dim) + value)
        return TrueStack(legs, self.coupled)

    def platform_poses(self, motors: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        """World (rotation, position) of every platform at the motor angles [rad]."""
        motors = np.asarray(motors, dtype=float)
        R, p = np.eye(3), np.zeros(3)
        out = []
        gammas = None
        for n, legs in enumerate(self.legs):
            if n == 0 or not self.coupled:
                betas = motors[3 * n : 3 * n + 3]
            else:
                betas = -gammas
            betas = betas + np.array([leg.zero for leg in legs])
            R, p, gammas = _layer(legs, betas, R, p)
            out.append((R, p))
        return out


def _knees(legs: list[Leg], betas: np.ndarray, R0: np.ndarray, p0: np.ndarray) -> np.ndarray:
    out = []
    for i, (leg, beta) in enumerate(zip(legs, betas, strict=True)):
        frame = R0 @ _rz(2.0 * math.pi * i / 3.0 + leg.base_angle)
        anchor = p0 + frame @ np.array([leg.base_radius, 0.0, 0.0])
        out.append(anchor + frame @ _ry(beta) @ np.array([-leg.lower_link, 0.0, 0.0]))
    return np.array(out)


def _upper(legs: list[Leg], R: np.ndarray, p: np.ndarray, gammas: np.ndarray) -> np.ndarray:
    out = []
    for i, (leg, gamma) in enumerate(zip(legs, gammas, strict=True)):
        frame = R @ _rz(2.0 * math.pi * i / 3.0)
        anchor = p + frame @ np.array([leg.platform_radius, 0.0, 0.0])
        out.append(anchor + frame @ _ry(gamma) @ np.array([-leg.upper_link, 0.0, 0.0]))
    return np.array(out)


def _mirror_guess(legs, knees, R0, p0):
    """The platform as the mirror image of the base in the knees' plane (Kabsch)."""
    c = knees.mean(axis=0)
    n = np.cross(knees[1] - knees[0], knees[2] - knees[0])
    n /= np.linalg.norm(n)
    local, world = [], []
    for i, leg in enumerate(legs):
        u = _rz(2.0 * math.pi * i / 3.0)[:, 0]
        b = p0 + R0 @ (leg.base_radius * u)
        world.append(b - 2.0 * np.dot(b - c, n) * n)
        local.append(leg.platform_radius * u)
    local, world = np.array(local), np.array(world)
    lc, wc = local.mean(axis=0), world.mean(axis=0)
    U, _, Vt = np.linalg.svd((world - wc).T @ (local - lc))
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    Rg = U @ D @ Vt
    pg = wc - Rg @ lc
    gammas = []
    for i, leg in enumerate(legs):
        frame = Rg @ _rz(2.0 * math.pi * i / 3.0)
        d = frame.T @ (knees[i] - pg) - np.array([leg.platform_radius, 0.0, 0.0])
        gammas.append(math.atan2(d[2], -d[0]))
    return Rg, pg, np.array(gammas)


def _layer(legs, betas, R0, p0):
    knees = _knees(legs, betas, R0, p0)
    Rg, pg, gg = _mirror_guess(legs, knees, R0, p0)

    def residual(x):
        R = Rotation.from_rotvec(x[3:6]).as_matrix() @ Rg
        return (_upper(legs, R, x[:3], x[6:]) - knees).ravel()

    x0 = np.concatenate([pg, np.zeros(3), gg])
    sol = least_squares(residual, x0, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)
    gap = float(np.abs(residual(sol.x)).max())
    if gap > 1e-12:
        raise Unclosed(f"reference layer did not close: gap {gap:.3g} m")
    R = Rotation.from_rotvec(sol.x[3:6]).as_matrix() @ Rg
    return R, sol.x[:3], sol.x[6:]
