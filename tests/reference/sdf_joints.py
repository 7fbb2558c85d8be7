"""Independent reference for Gazebo SDF models with loops (no rsrkit code).

Reads an SDF file's links and joints as SDFormat 1.4-1.6 defines them, without cutting
anything: a link ``<pose>`` is in the model frame, a joint ``<pose>`` in its child link's
frame, an axis ``<xyz>`` in the joint frame, or in the model frame where
``use_parent_model_frame`` is true, which SDFormat's conversion from 1.4 sets on every
axis of a 1.4 file (its axes are in the model frame); the model's poses are its assembled
reference configuration (the parent side of every joint
is where the child's joint frame is there). Two checks follow from that alone:

- :func:`joint_errors`: given world poses of every link (from any model of the robot),
  how far each SDF joint is from what its type allows (revolute: a rotation about its axis
  at its point; prismatic: a translation along its axis; revolute2: rotations about axis1
  fixed in the parent and axis2 fixed in the child; ball: the point kept), and each
  one-dof joint's displacement;
- :func:`mobility`: every link a free rigid body (6 twist coordinates each, the root
  fixed), every joint the rows of relative twist it forbids; mobility = 6 x moving links -
  rank. This counts idle freedoms (a rod's spin) as freedoms.

Handles revolute, prismatic, revolute2, ball and fixed joints; anything else raises
:class:`~tests.reference.closure.UnsupportedFeature`.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from .closure import UnsupportedFeature

__all__ = ["SdfJointRef", "SdfRef", "joint_errors", "mobility", "read_sdf_ref"]

_ROWS = {"revolute": 5, "prismatic": 5, "revolute2": 4, "ball": 3, "fixed": 6}


@dataclass
class SdfJointRef:
    name: str
    kind: str
    parent: str
    child: str
    #: joint frame in the child link's frame
    in_child: pin.SE3
    #: joint frame in the parent link's frame (from the reference poses)
    in_parent: pin.SE3
    #: unit axes in the joint frame (revolute2: two)
    axes: list[np.ndarray]


@dataclass
class SdfRef:
    root: str
    #: reference pose of each link in the model frame
    links: dict[str, pin.SE3]
    joints: list[SdfJointRef]


def _numbers(elem: ET.Element | None, count: int) -> np.ndarray:
    if elem is None or not (elem.text or "").strip():
        return np.zeros(count)
    values = np.array([float(t) for t in elem.text.split()])
    if values.shape != (count,):
        raise UnsupportedFeature(f"<{elem.tag}> holds {values.size} numbers, expected {count}")
    return values


def _pose(owner: ET.Element) -> pin.SE3:
    elem = owner.find("pose")
    if elem is not None and (elem.get("relative_to") or elem.get("frame")):
        raise UnsupportedFeature("poses relative to named frames")
    v = _numbers(elem, 6)
    return pin.SE3(pin.rpy.rpyToMatrix(*v[3:]), v[:3])


def _axis(elem: ET.Element | None, joint_in_model: pin.SE3, version: str) -> np.ndarray:
    """The unit axis of ``elem`` in the joint frame (``joint_in_model``: that frame in
    the model's)."""
    if elem is None:
        raise UnsupportedFeature("a joint without its <axis>")
    u = _numbers(elem.find("xyz"), 3)
    u = u / np.linalg.norm(u)
    flag = (elem.findtext("use_parent_model_frame") or "").strip().lower() in ("1", "true")
    if version == "1.4" or flag:
        return joint_in_model.rotation.T @ u
    return u


def read_sdf_ref(path: str | Path, root: str | None = None) -> SdfRef:
    """The one ``<model>`` of the SDF file ``path`` (``root``: the fixed link, by default
    the first one)."""
    sdf = ET.parse(path).getroot()
    version = sdf.get("version")
    if version not in ("1.4", "1.5", "1.6"):
        raise UnsupportedFeature(f"SDF version {version}")
    (model,) = sdf.findall("model")
    links = {e.get("name").strip(): _pose(e) for e in model.findall("link")}
    joints = []
    for e in model.findall("joint"):
        kind = e.get("type").strip()
        if kind not in _ROWS:
            raise UnsupportedFeature(f"joint type {kind!r}")
        parent, child = e.findtext("parent").strip(), e.findtext("child").strip()
        in_child = _pose(e)
        in_parent = links[parent].actInv(links[child].act(in_child))
        axes = []
        joint_in_model = links[child].act(in_child)
        if kind in ("revolute", "prismatic", "revolute2"):
            axes.append(_axis(e.find("axis"), joint_in_model, version))
        if kind == "revolute2":
            axes.append(_axis(e.find("axis2"), joint_in_model, version))
        joints.append(
            SdfJointRef(e.get("name").strip(), kind, parent, child, in_child, in_parent, axes)
        )
    return SdfRef(root or next(iter(links)), links, joints)


def joint_errors(ref: SdfRef, poses: dict[str, pin.SE3]) -> dict[str, tuple[float, float]]:
    """joint -> (violation of what its type allows [m and rad, the larger], displacement
    of a one-dof joint [rad or m; 0 for the others]) with the links at world ``poses``.
    The displacement is measured from the reference pose."""
    out = {}
    for j in ref.joints:
        D = poses[j.parent].act(j.in_parent).actInv(poses[j.child].act(j.in_child))
        t, w = D.translation, pin.log3(D.rotation)
        if j.kind == "revolute":
            u = j.axes[0]
            err = max(np.linalg.norm(t), np.linalg.norm(w - (w @ u) * u))
            disp = float(w @ u)
        elif j.kind == "prismatic":
            u = j.axes[0]
            err = max(np.linalg.norm(w), np.linalg.norm(t - (t @ u) * u))
            disp = float(t @ u)
        elif j.kind == "revolute2":
            u1, u2 = j.axes
            err = max(np.linalg.norm(t), abs(u1 @ (D.rotation @ u2) - u1 @ u2))
            disp = 0.0
        elif j.kind == "ball":
            err, disp = float(np.linalg.norm(t)), 0.0
        else:
            err, disp = max(np.linalg.norm(t), np.linalg.norm(w)), 0.0
        out[j.name] = (float(err), disp)
    return out


def _skew(v: np.ndarray) -> np.ndarray:
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def mobility(
    ref: SdfRef, poses: dict[str, pin.SE3] | None = None, rtol: float = 1e-9
) -> tuple[int, np.ndarray]:
    """(mobility, singular values of the joint rows) with the links at world ``poses``
    (default: the SDF's reference pose). Unknowns: (v, w) of every moving link, v the
    velocity of its frame's origin, both in the world frame."""
    poses = poses or ref.links
    moving = [n for n in ref.links if n != ref.root]
    col = {n: 6 * k for k, n in enumerate(moving)}
    rows = []
    for j in ref.joints:
        Jw = poses[j.child].act(j.in_child)
        p = Jw.translation
        # relative twist (velocity of the point p, angular velocity) of child w.r.t. parent
        block = np.zeros((6, 6 * len(moving)))
        for link, sign in ((j.child, 1.0), (j.parent, -1.0)):
            if link in col:
                x = poses[link].translation
                c = col[link]
                block[:3, c : c + 3] = sign * np.eye(3)
                block[:3, c + 3 : c + 6] = -sign * _skew(p - x)
                block[3:, c + 3 : c + 6] = sign * np.eye(3)
        if j.kind == "fixed":
            allowed = np.zeros((6, 0))
        elif j.kind == "ball":
            allowed = np.vstack([np.zeros((3, 3)), np.eye(3)])
        elif j.kind == "revolute":
            allowed = np.concatenate([np.zeros(3), Jw.rotation @ j.axes[0]])[:, None]
        elif j.kind == "prismatic":
            allowed = np.concatenate([Jw.rotation @ j.axes[0], np.zeros(3)])[:, None]
        else:  # revolute2: axis1 fixed in the parent, axis2 in the child
            u1 = poses[j.parent].act(j.in_parent).rotation @ j.axes[0]
            u2 = Jw.rotation @ j.axes[1]
            allowed = np.vstack([np.zeros((3, 2)), np.column_stack([u1, u2])])
        # rows that annihilate the allowed relative twists
        basis = np.linalg.svd(allowed.T)[2][allowed.shape[1] :] if allowed.size else np.eye(6)
        rows.append(basis @ block)
    A = np.vstack(rows)
    s = np.linalg.svd(A, compute_uv=False)
    rank = int(np.sum(s > rtol * s[0]))
    return 6 * len(moving) - rank, s
