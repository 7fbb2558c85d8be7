"""How each Pinocchio joint is written in MJCF, and how q and MuJoCo's qpos map onto each other.

The exporter writes every body in a reference configuration ``q_ref`` (the mechanism's
closed home), so MuJoCo's ``qpos0`` is that configuration:

- one-dof revolute / prismatic joints (``JointModelR*``, ``*Unaligned``, ``P*``) become a
  ``hinge`` / ``slide`` with ``ref`` = their value in ``q_ref``: qpos is the Pinocchio value;
- continuous joints (``JointModelRUB*``, nq = 2 storing cos, sin) become an unlimited
  ``hinge``; qpos is the angle atan2(sin, cos);
- a free-flyer whose parent is the world (a URDF whose root link is ``world``) becomes a
  ``<freejoint>``: qpos is the body's world pose (position, quaternion w x y z);
- a free-flyer below another body (the root link included) becomes three ``slide`` joints
  ``<name>_x/_y/_z`` along the axes of the body as written, then a ``ball`` ``<name>_ball``
  (MuJoCo accepts free joints only in children of the world body): with M0 the joint's
  motion in ``q_ref`` and M(q) = (R, t), the slides hold R0^T (t - t0) and the ball the
  rotation R0^T R;
- a spherical joint becomes a ``ball`` (rotation R0^T R).

Other joint types (planar, translation, helical, universal, composite, mimic) have no
single MJCF counterpart and are refused by name.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..errors import ModelFormatError, ParameterError

__all__ = [
    "FLOATING_BALL",
    "FLOATING_SLIDES",
    "JointMap",
    "configuration_from_values",
    "joint_maps",
    "qpos_values",
]

#: Suffixes of the joints that float a body below another body: three slides, then a ball.
FLOATING_SLIDES = ("_x", "_y", "_z")
FLOATING_BALL = "_ball"

#: Kinds of MJCF joints a Pinocchio joint becomes.
KINDS = ("hinge", "slide", "continuous", "free", "floating", "ball")


@dataclass(frozen=True)
class JointMap:
    """One Pinocchio joint and the MJCF joint(s) written for it.

    Attributes:
        joint: Pinocchio joint id.
        name: Pinocchio joint name.
        kind: ``hinge``, ``slide``, ``continuous``, ``free``, ``floating`` or ``ball``.
        mjcf_names: the MJCF joints, in the order they are written.
        idx_q, nq: where the joint sits in q.
        axis: hinge / slide axis in the body frame (one-dof kinds), else None.
        home: the joint's motion in the reference configuration (M0), for free, floating and
            ball joints; the identity otherwise.
        placement: the joint placement in its parent's frame (Pinocchio's jointPlacements).
    """

    joint: int
    name: str
    kind: str
    mjcf_names: tuple[str, ...]
    idx_q: int
    nq: int
    axis: np.ndarray | None
    home: pin.SE3
    placement: pin.SE3


def joint_maps(
    model: pin.Model, q_ref: np.ndarray, free_at_root: bool = False
) -> tuple[JointMap, ...]:
    """The MJCF joints of every Pinocchio joint (module docstring), for bodies written at
    ``q_ref``; ModelFormatError names a joint without an MJCF counterpart.

    ``free_at_root``: the world itself is the root body, so a free-flyer whose parent is
    the world can be a ``<freejoint>``; otherwise (the root link is a body welded to the
    world, as a fixed-base URDF's is) it floats on that body through slides and a ball."""
    data = model.createData()
    pin.forwardKinematics(model, data, q_ref)
    out = []
    for j in range(1, model.njoints):
        joint, name = model.joints[j], model.names[j]
        S = np.asarray(data.joints[j].S).reshape(6, -1)  # (linear; angular), one column per dof
        kind = _kind(joint, S, name)
        axis = None
        if kind in ("hinge", "continuous"):
            axis = _unit(S[3:, 0])
        elif kind == "slide":
            axis = _unit(S[:3, 0])
        if kind == "free" and (model.parents[j] != 0 or not free_at_root):
            kind = "floating"
        if kind == "floating":
            names = (*(name + s for s in FLOATING_SLIDES), name + FLOATING_BALL)
        else:
            names = (name,)
        home = pin.SE3.Identity()
        if kind in ("free", "floating", "ball"):
            home = model.jointPlacements[j].actInv(data.liMi[j])
        out.append(
            JointMap(
                j, name, kind, names, joint.idx_q, joint.nq, axis, home, model.jointPlacements[j]
            )
        )
    return tuple(out)


def _kind(joint, S: np.ndarray, name: str) -> str:
    short = joint.shortname()
    if joint.nv == 1 and joint.nq in (1, 2):
        linear = float(np.linalg.norm(S[:3, 0]))
        angular = float(np.linalg.norm(S[3:, 0]))
        if joint.nq == 2 and linear == 0.0 and angular > 0.0:
            return "continuous"
        if joint.nq == 1 and linear == 0.0 and angular > 0.0:
            return "hinge"
        if joint.nq == 1 and angular == 0.0 and linear > 0.0:
            return "slide"
    if short == "JointModelFreeFlyer":
        return "free"
    if short == "JointModelSpherical":
        return "ball"
    raise ModelFormatError(
        f"joint {name!r} is a {short}, which has no MJCF counterpart; the MJCF export takes "
        "revolute, continuous, prismatic, floating (free-flyer) and spherical joints"
    )


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _quat_wxyz(rotation: np.ndarray) -> np.ndarray:
    x, y, z, w = pin.Quaternion(rotation).normalized().coeffs()
    return np.array([w, x, y, z])


def _rotation_wxyz(values: np.ndarray) -> np.ndarray:
    w, x, y, z = values
    return pin.Quaternion(w, x, y, z).normalized().toRotationMatrix()


def qpos_values(jm: JointMap, q: np.ndarray) -> list[tuple[str, np.ndarray]]:
    """(MJCF joint name, its qpos values) for the joint's part of q."""
    values = np.asarray(q[jm.idx_q : jm.idx_q + jm.nq], dtype=float)
    if jm.kind in ("hinge", "slide"):
        return [(jm.name, values.copy())]
    if jm.kind == "continuous":
        return [(jm.name, np.array([math.atan2(values[1], values[0])]))]
    if jm.kind == "ball":
        R = pin.Quaternion(*values[[3, 0, 1, 2]]).normalized().toRotationMatrix()
        return [(jm.name, _quat_wxyz(jm.home.rotation.T @ R))]
    motion = pin.XYZQUATToSE3(values)
    if jm.kind == "free":
        world = jm.placement * motion
        return [(jm.name, np.concatenate([world.translation, _quat_wxyz(world.rotation)]))]
    relative = jm.home.actInv(motion)
    slides = [(n, relative.translation[k : k + 1].copy()) for k, n in enumerate(jm.mjcf_names[:3])]
    return [*slides, (jm.mjcf_names[3], _quat_wxyz(relative.rotation))]


def configuration_from_values(
    maps: tuple[JointMap, ...], neutral: np.ndarray, values: Mapping[str, np.ndarray]
) -> np.ndarray:
    """The Pinocchio configuration of MJCF joint values (name -> qpos values)."""
    q = np.array(neutral, dtype=float, copy=True)

    def get(name: str, size: int) -> np.ndarray:
        if name not in values:
            raise ParameterError(f"the MuJoCo model has no joint {name!r}")
        out = np.asarray(values[name], dtype=float).reshape(-1)
        if out.size != size:
            raise ParameterError(f"MuJoCo joint {name!r} has {out.size} values, expected {size}")
        return out

    for jm in maps:
        segment = slice(jm.idx_q, jm.idx_q + jm.nq)
        if jm.kind in ("hinge", "slide"):
            q[segment] = get(jm.name, 1)
        elif jm.kind == "continuous":
            angle = get(jm.name, 1)[0]
            q[segment] = [math.cos(angle), math.sin(angle)]
        elif jm.kind == "ball":
            R = jm.home.rotation @ _rotation_wxyz(get(jm.name, 4))
            x, y, z, w = pin.Quaternion(R).normalized().coeffs()
            q[segment] = [x, y, z, w]
        elif jm.kind == "free":
            pose = get(jm.name, 7)
            world = pin.SE3(_rotation_wxyz(pose[3:]), pose[:3])
            q[segment] = pin.SE3ToXYZQUAT(jm.placement.actInv(world))
        else:
            t = np.array([get(n, 1)[0] for n in jm.mjcf_names[:3]])
            relative = pin.SE3(_rotation_wxyz(get(jm.mjcf_names[3], 4)), t)
            q[segment] = pin.SE3ToXYZQUAT(jm.home * relative)
    return q
