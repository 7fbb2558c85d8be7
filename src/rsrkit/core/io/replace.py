"""Joint replacements of the extended-URDF sidecar (``joint_name`` / ``joint_type``).

URDF has no ball or universal joint, so Gepetto's format names URDF joints to replace
(``docs/extended_urdf.md``):

- ``SPHERICAL``: a ball joint (``pin.JointModelSpherical``) at the old joint's placement,
  same name; the old ``<axis>`` plays no role.
- ``UJOINT_AB`` (A, B in X, Y, Z, distinct): a revolute about the old joint frame's A
  axis, then one about B, named by their axis letters as Gepetto's loader names them
  ([`ujoint_names`][]: ``free_knee`` as ``UJOINT_YZ`` becomes ``free_knee_Y`` and
  ``free_knee_Z``); the body, its frames and its geometry hang on the second. The old
  name disappears, as in Gepetto's loader.
- ``FIXED``: the joint is locked at its neutral value (``pin.buildReducedModel``).

Where Gepetto's loader is lenient, rsrkit refuses: an entry naming no joint (a typo
would silently leave a joint unreplaced and the loops over-constrained) or an unknown
type raises ModelFormatError naming it; FIXED locks by name, so it is right whatever
replacement comes earlier in the tree.
"""

from __future__ import annotations

import difflib
from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from ...errors import ModelFormatError

__all__ = ["JOINT_TYPES", "Q_ARRAYS", "V_ARRAYS", "replace_joints", "ujoint_names"]

_AXES = {"X": pin.JointModelRX, "Y": pin.JointModelRY, "Z": pin.JointModelRZ}
#: Replacement types understood (UJOINT_ with two distinct axes).
JOINT_TYPES = (
    "SPHERICAL",
    "FIXED",
    *tuple(f"UJOINT_{a}{b}" for a in "XYZ" for b in "XYZ" if a != b),
)
#: The per-configuration (length nq) and per-velocity (nv) arrays of a Pinocchio 4.1 model
#: (limits, margins, friction, damping, armature, rotor data; some names alias others).
Q_ARRAYS = ("lowerPositionLimit", "upperPositionLimit", "positionLimitMargin")
V_ARRAYS = (
    "effortLimit",
    "velocityLimit",
    "lowerEffortLimit",
    "upperEffortLimit",
    "lowerVelocityLimit",
    "upperVelocityLimit",
    "lowerDryFrictionLimit",
    "upperDryFrictionLimit",
    "friction",
    "damping",
    "armature",
    "rotorInertia",
    "rotorGearRatio",
)


def replace_joints(
    model: pin.Model,
    geometry: Sequence[pin.GeometryModel],
    names: Sequence[str],
    types: Sequence[str],
    where: str,
) -> tuple[pin.Model, list[pin.GeometryModel]]:
    """The model (and geometry models) with the named joints replaced.

    Args:
        model: the URDF tree as Pinocchio parsed it.
        geometry: its geometry models (visual, collision), rebuilt alongside.
        names, types: the sidecar's ``joint_name`` and ``joint_type`` lists.
        where: file name for error messages.
    """
    if not names:
        return model, list(geometry)
    wanted: dict[str, str] = {}
    for name, kind in zip(names, types, strict=True):
        if not model.existJointName(name):
            near = difflib.get_close_matches(name, list(model.names)[1:], n=3, cutoff=0.6)
            hint = f"; did you mean {', '.join(repr(n) for n in near)}?" if near else ""
            raise ModelFormatError(
                f"{where}: joint_name entry {name!r} is not a joint of the URDF{hint} (a "
                "replacement that matches nothing would leave the joint as it is)"
            )
        if kind not in JOINT_TYPES:
            raise ModelFormatError(
                f"{where}: joint_type {kind!r} for {name!r} is not one of {', '.join(JOINT_TYPES)}"
            )
        joint = model.joints[model.getJointId(name)]
        if kind != "FIXED" and joint.nq != 1:
            raise ModelFormatError(
                f"{where}: {name!r} is a {joint.shortname()} joint; only one-dof joints can "
                f"become {kind}"
            )
        wanted[name] = kind
    swapped = {n: k for n, k in wanted.items() if k != "FIXED"}
    if swapped:
        model, geometry = _rebuild(model, geometry, swapped)
    fixed = [n for n, k in wanted.items() if k == "FIXED"]
    if fixed:
        ids = pin.StdVec_Index()
        for n in fixed:
            ids.append(model.getJointId(n))
        geoms = pin.StdVec_GeometryModel()
        for g in geometry:
            geoms.append(g)
        model, reduced = pin.buildReducedModel(model, geoms, ids, pin.neutral(model))
        geometry = list(reduced)
    return model, list(geometry)


def ujoint_names(name: str, kind: str) -> tuple[str, str]:
    """The names of the two revolutes that replace URDF joint ``name`` as ``kind``
    (``UJOINT_AB``): ``<name>_A`` then ``<name>_B``, A and B its axis letters."""
    return f"{name}_{kind[-2]}", f"{name}_{kind[-1]}"


def _rebuild(model: pin.Model, geometry, swapped: dict[str, str]):
    new = pin.Model()
    new.name = model.name
    new.gravity = model.gravity
    body_joint = {0: 0}  # old joint id -> new joint id carrying its body
    first_joint: dict[int, int] = {}  # old UJOINT id -> the new id of its first revolute
    for j in range(1, model.njoints):
        name = model.names[j]
        parent = body_joint[model.parents[j]]
        placement = model.jointPlacements[j]
        kind = swapped.get(name)
        if kind is None:
            jid = new.addJoint(parent, model.joints[j], placement, name)
            _copy_limits(model, j, new, jid)
        elif kind == "SPHERICAL":
            jid = new.addJoint(parent, pin.JointModelSpherical(), placement, name)
        else:  # UJOINT_AB
            first_name, second_name = ujoint_names(name, kind)
            first = new.addJoint(parent, _AXES[kind[-2]](), placement, first_name)
            first_joint[j] = first
            jid = new.addJoint(first, _AXES[kind[-1]](), pin.SE3.Identity(), second_name)
            new.appendBodyToJoint(first, pin.Inertia.Zero(), pin.SE3.Identity())
            for limit in ("lowerPositionLimit", "upperPositionLimit"):
                values = getattr(new, limit)
                values[new.joints[first].idx_q] = -np.inf if limit.startswith("lower") else np.inf
                values[new.joints[jid].idx_q] = -np.inf if limit.startswith("lower") else np.inf
                setattr(new, limit, values)
        new.appendBodyToJoint(jid, model.inertias[j], pin.SE3.Identity())
        body_joint[j] = jid
    frame_map = {0: 0}
    for f in range(1, model.nframes):
        frame = model.frames[f]
        parent_frame = frame_map.get(frame.parentFrame, 0)
        if frame.type == pin.FrameType.JOINT and frame.parentJoint in first_joint:
            # the old joint's frame becomes the two revolutes'; children go on the second
            first_name, second_name = ujoint_names(
                frame.name, swapped[model.names[frame.parentJoint]]
            )
            a = new.addFrame(
                pin.Frame(
                    first_name,
                    first_joint[frame.parentJoint],
                    parent_frame,
                    pin.SE3.Identity(),
                    pin.FrameType.JOINT,
                ),
                False,
            )
            frame_map[f] = new.addFrame(
                pin.Frame(
                    second_name,
                    body_joint[frame.parentJoint],
                    a,
                    pin.SE3.Identity(),
                    pin.FrameType.JOINT,
                ),
                False,
            )
            continue
        frame_map[f] = new.addFrame(
            pin.Frame(
                frame.name,
                body_joint[frame.parentJoint],
                parent_frame,
                frame.placement,
                frame.type,
                frame.inertia,
            ),
            False,
        )
    rebuilt = []
    for g in geometry:
        out = pin.GeometryModel()
        for obj in g.geometryObjects:
            copy = obj.copy() if hasattr(obj, "copy") else pin.GeometryObject(obj)
            copy.parentJoint = body_joint[obj.parentJoint]
            copy.parentFrame = frame_map.get(obj.parentFrame, 0)
            out.addGeometryObject(copy)
        rebuilt.append(out)
    return new, rebuilt


def _copy_limits(old: pin.Model, j: int, new: pin.Model, jid: int) -> None:
    a, b = old.joints[j], new.joints[jid]
    for attr in Q_ARRAYS:
        if hasattr(old, attr):
            values = getattr(new, attr)
            values[b.idx_q : b.idx_q + b.nq] = getattr(old, attr)[a.idx_q : a.idx_q + a.nq]
            setattr(new, attr, values)
    for attr in V_ARRAYS:
        if hasattr(old, attr):
            values = getattr(new, attr)
            values[b.idx_v : b.idx_v + b.nv] = getattr(old, attr)[a.idx_v : a.idx_v + a.nv]
            setattr(new, attr, values)
