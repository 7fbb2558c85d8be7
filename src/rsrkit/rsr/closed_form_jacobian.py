"""Analytic Jacobian of the closed form of a coupled 3-RSR stack, and the statics it gives.

One mirror layer ([`rsrkit.rsr.closed_form`][]): knees C_i(beta_i) = (R - l cos beta_i)
u_i + l sin beta_i z, normal N = C1C2 x C1C3, n = N / |N|, d = n . C1, platform O1 =
2 d n, Rot = (I - 2 n n^T) diag(1, 1, -1). Differentiating:

- dC_i / dbeta_i = l (sin beta_i u_i + cos beta_i z);
- dN / dbeta_1 = C1' x (C2 - C3), dN / dbeta_2 = C2' x (C3 - C1), dN / dbeta_3 =
  C3' x (C1 - C2); dn = (I - n n^T) dN / |N|;
- dd = dn . C1 + n . dC1; dO1 = 2 (dd n + d dn); dRot Rot^T = [omega]x with omega =
  2 n x dn (the mirror turns twice as fast as its plane).

A coupled stack's top is T1^N, so its spatial twist is sum_k Ad(T1^k) xi1 (xi1 the
spatial twist of T1). Everything is in the base frame (world), per unit input [rad].
The task coordinates are (z, rx, ry), the
height of the top centre and the horizontal components of its rotation vector r; dr =
J_l^-1(r) omega with J_l the left Jacobian of SO(3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..errors import ParameterError
from . import closed_form
from .layout import LEGS_PER_LAYER, radial
from .parameters import LayerParameters

__all__ = [
    "GRAVITY",
    "StackJacobian",
    "holding_torques",
    "rotation_vectors",
    "stack_jacobian",
    "task_jacobian",
]

#: Gravity [m/s^2]: Pinocchio's (``pin.Model.gravity981``), which every model rsrkit builds
#: carries, so that these torques are those of ``rsrkit torques`` (standard gravity,
#: 9.80665, made them 0.034 % smaller).
GRAVITY = -float(pin.Model.gravity981[2])

_U = np.array([radial(i) for i in range(LEGS_PER_LAYER)])  # (3, 3): u_i as rows


@dataclass(frozen=True, eq=False)
class StackJacobian:
    """The top platform's pose and its velocity per unit input, for N samples.

    Attributes:
        position: (N, 3) top platform centre [m].
        rotation: (N, 3, 3) top platform axes.
        linear: (N, 3, 3) d(top centre)/d(beta): column j per input j [m/rad].
        angular: (N, 3, 3) angular velocity of the top platform per unit input, world
            frame, column j per input j [rad/rad].
    """

    position: np.ndarray
    rotation: np.ndarray
    linear: np.ndarray
    angular: np.ndarray


def stack_jacobian(beta: np.ndarray, params: LayerParameters, layers: int = 1) -> StackJacobian:
    """Pose and Jacobian of the top platform of a coupled stack (module docstring).

    Args:
        beta: (N, 3) or (3,) inputs [rad] (every layer has them).
        params: layer dimensions (equal radii).
        layers: number of coupled layers >= 1.
    """
    layer = closed_form.layer_pose(beta, params)  # validates beta and params, raises if singular
    if isinstance(layers, bool) or not isinstance(layers, (int, np.integer)) or layers < 1:
        raise ParameterError(f"layers must be an integer >= 1, got {layers!r}")
    l = params.link_length
    n, knees, beta = layer.normal, layer.knees, layer.beta
    count = n.shape[0]
    area = np.sqrt(layer.m**2 + layer.k**2 + layer.p**2)  # |N|
    # layer_pose flipped N to n_z > 0: flip its derivative alike
    e12, e13 = knees[:, 1] - knees[:, 0], knees[:, 2] - knees[:, 0]
    sign = np.where(e12[:, 0] * e13[:, 1] - e12[:, 1] * e13[:, 0] < 0.0, -1.0, 1.0)
    dknee = l * (np.sin(beta)[:, :, None] * _U[None])
    dknee[:, :, 2] = l * np.cos(beta)
    c1, c2, c3 = knees[:, 0], knees[:, 1], knees[:, 2]
    dN = (
        np.stack(
            [
                np.cross(dknee[:, 0], c2 - c3),
                np.cross(dknee[:, 1], c3 - c1),
                np.cross(dknee[:, 2], c1 - c2),
            ],
            axis=2,
        )
        * sign[:, None, None]
    )  # (N, 3 components, 3 inputs)
    projector = np.eye(3) - n[:, :, None] * n[:, None, :]
    dn = projector @ dN / area[:, None, None]
    dd = np.einsum("ni,nij->nj", c1, dn)
    dd[:, 0] += np.einsum("ni,ni->n", n, dknee[:, 0])
    d = layer.d
    dpos = 2.0 * (n[:, :, None] * dd[:, None, :] + d[:, None, None] * dn)
    omega = 2.0 * _cross(n[:, :, None], dn)
    if layers == 1:
        return StackJacobian(layer.position, layer.rotation, dpos, omega)
    # top = T1^N: its spatial twist is sum_k Ad(T1^k) xi, xi = (omega, v) the spatial twist
    # of T1 (v = dO1 - omega x O1); the top centre moves at v_top + omega_top x p_top
    rot1, pos1 = layer.rotation, layer.position
    v1 = dpos - _cross(omega, pos1[:, :, None])
    rk, pk = np.broadcast_to(np.eye(3), (count, 3, 3)), np.zeros((count, 3))
    angular = np.zeros((count, 3, 3))
    spatial = np.zeros((count, 3, 3))
    for _ in range(layers):
        w = _mm(rk, omega)  # (count, 3, inputs)
        angular += w
        spatial += _mm(rk, v1) + _cross(pk[:, :, None], w)
        pk = pk + np.einsum("nij,nj->ni", rk, pos1)
        rk = _mm(rk, rot1)
    linear = spatial + _cross(angular, pk[:, :, None])
    return StackJacobian(pk, rk, linear, angular)


def task_jacobian(jac: StackJacobian) -> np.ndarray:
    """(N, 3, 3) d(z, rx, ry)/d(beta) [m/rad; rad/rad] of the top platform.

    (rx, ry) are the horizontal components of the rotation vector r of the top platform;
    dr = J_l^-1(r) omega, J_l^-1 = I - [r]x / 2 + (1/theta^2 - (1 + cos theta) / (2 theta
    sin theta)) [r]x^2, theta = |r|.
    """
    r = rotation_vectors(jac.rotation)
    theta = np.linalg.norm(r, axis=1)
    small = theta < 1e-6
    safe = np.where(small, 1.0, theta)
    coef = np.where(
        small, 1.0 / 12.0, 1.0 / safe**2 - (1.0 + np.cos(safe)) / (2.0 * safe * np.sin(safe))
    )
    skew = _skew(r)
    inverse_left = np.eye(3) - 0.5 * skew + coef[:, None, None] * (skew @ skew)
    rates = inverse_left @ jac.angular
    out = np.empty_like(rates)
    out[:, 0] = jac.linear[:, 2]
    out[:, 1:] = rates[:, :2]
    return out


def holding_torques(
    jac: StackJacobian, mass: float, offset: np.ndarray | None = None
) -> np.ndarray:
    """(N, 3) motor torques [N m] that hold a payload still against gravity.

    The payload (mass [kg], centre of mass at ``offset`` [m] in the top platform frame) is
    the only load (the links' own weight is left out). Virtual work: tau . dbeta = dU with
    U = mass g z_payload, i.e. tau = -(J_p^T f + J_w^T (r x f)), f = (0, 0, -mass g), r =
    Rot offset: the closed-chain statics tau = J^T w of the closed form's Jacobian.
    """
    offset = np.zeros(3) if offset is None else np.asarray(offset, dtype=float).reshape(3)
    force = np.array([0.0, 0.0, -mass * GRAVITY])
    lever = jac.rotation @ offset
    moment = np.cross(lever, force)
    return -(
        np.einsum("i,nij->nj", force, jac.linear) + np.einsum("ni,nij->nj", moment, jac.angular)
    )


def _mm(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Batched 3 x 3 products."""
    return np.matmul(a, b)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross products along axis 1 of (N, 3, k) arrays (broadcasting k)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def _skew(v: np.ndarray) -> np.ndarray:
    out = np.zeros((v.shape[0], 3, 3))
    out[:, 0, 1], out[:, 0, 2] = -v[:, 2], v[:, 1]
    out[:, 1, 0], out[:, 1, 2] = v[:, 2], -v[:, 0]
    out[:, 2, 0], out[:, 2, 1] = -v[:, 1], v[:, 0]
    return out


def rotation_vectors(rotation: np.ndarray) -> np.ndarray:
    """(N, 3) rotation vectors (log3) of (N, 3, 3) rotations with angles below pi [rad]."""
    axis = 0.5 * np.stack(
        [
            rotation[:, 2, 1] - rotation[:, 1, 2],
            rotation[:, 0, 2] - rotation[:, 2, 0],
            rotation[:, 1, 0] - rotation[:, 0, 1],
        ],
        axis=1,
    )
    sin = np.linalg.norm(axis, axis=1)
    cos = 0.5 * (np.trace(rotation, axis1=1, axis2=2) - 1.0)
    angle = np.arctan2(sin, cos)
    scale = np.where(sin > 1e-12, angle / np.where(sin > 1e-12, sin, 1.0), 1.0)
    return axis * scale[:, None]
