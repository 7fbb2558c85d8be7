"""Composite joints as chains of one-dof joints.

Pinocchio's MJCF parser makes one ``JointModelComposite`` of the joints of a body with
several (``Composite_<first joint>``); rsrkit's motors and couplings are joints of the
tree, so a coupling or an actuator on one of those joints could not be expressed.
[`split_composites`][] rebuilds such a model with each part a joint of its own, named as
the file names it, the parts chained through massless links: the same configuration
vector (the parts keep their order in q and v), the same frames and geometry, the body's
inertia on the last part. The URDF writer writes composites by the same chain
([`composite_chain`][]).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pinocchio as pin

from .replace import Q_ARRAYS, V_ARRAYS

__all__ = ["Step", "composite_chain", "split_composites"]

#: One joint of a chain: its name, its one-dof joint model and its placement in the
#: previous joint's frame.
Step = tuple[str, pin.JointModel, pin.SE3]


def composite_chain(
    model: pin.Model, j: int, part_names: Mapping[str, Sequence[str]]
) -> list[Step]:
    """The joints joint ``j`` of ``model`` is: itself, or a composite's parts in order,
    named by ``part_names[name]`` when it names them all, else ``<name>_<k>``."""
    joint, name = model.joints[j], model.names[j]
    if joint.shortname() != "JointModelComposite":
        return [(name, joint, model.jointPlacements[j])]
    parts = joint.extract()
    count = len(parts.joints)
    given = list(part_names.get(name, ()))
    names = given if len(given) == count else [f"{name}_{k}" for k in range(count)]
    steps = [(names[k], parts.joints[k], parts.jointPlacements[k]) for k in range(count)]
    steps[0] = (names[0], parts.joints[0], model.jointPlacements[j] * steps[0][2])
    return steps


def split_composites(
    model: pin.Model,
    geometries: Sequence[pin.GeometryModel],
    part_names: Mapping[str, Sequence[str]],
) -> tuple[pin.Model, list[int]]:
    """``model`` with every composite joint replaced by the chain of its parts
    ([`composite_chain`][]), and the id in the new model of each old joint (a
    composite's: its last part). ``geometries`` are re-attached in place. ``model`` itself
    is returned, with the identity map, when it has no composite joint."""
    if not any(j.shortname() == "JointModelComposite" for j in model.joints):
        return model, list(range(model.njoints))
    out = pin.Model()
    out.name, out.gravity = model.name, model.gravity
    joint_of = [0] * model.njoints
    parts_of: dict[int, list[int]] = {}
    for j in range(1, model.njoints):
        parent = joint_of[model.parents[j]]
        ids = []
        for name, part, placement in composite_chain(model, j, part_names):
            parent = out.addJoint(parent, part, placement, name)
            ids.append(parent)
        parts_of[j] = ids
        joint_of[j] = ids[-1]
        out.inertias[ids[-1]] = model.inertias[j]  # the parts before it are massless
    _copy_joint_vectors(model, out)
    for entry in model.referenceConfigurations:  # a std::map: entries with key(), data()
        out.referenceConfigurations[entry.key()] = np.array(entry.data())
    frame_of = _copy_frames(model, out, joint_of, parts_of)
    for geometry in geometries:
        for obj in geometry.geometryObjects:
            obj.parentJoint = joint_of[obj.parentJoint]
            obj.parentFrame = frame_of[obj.parentFrame]
    return out, joint_of


def _copy_joint_vectors(model: pin.Model, out: pin.Model) -> None:
    """``model``'s per-coordinate arrays ([`Q_ARRAYS`][rsrkit.core.io.replace.Q_ARRAYS],
    [`V_ARRAYS`][rsrkit.core.io.replace.V_ARRAYS]) onto ``out``, whose coordinates are the
    same in the same order."""
    for attr in (*Q_ARRAYS, *V_ARRAYS):
        setattr(out, attr, np.asarray(getattr(model, attr)).copy())


def _copy_frames(
    model: pin.Model, out: pin.Model, joint_of: list[int], parts_of: dict[int, list[int]]
) -> list[int]:
    """``model``'s frames onto ``out`` in order (a composite's joint frame becomes one
    joint frame per part), and the id in ``out`` of each old frame."""
    frame_of = [0] * model.nframes
    for i in range(1, model.nframes):
        frame = model.frames[i]
        j = frame.parentJoint
        if frame.type == pin.FrameType.JOINT and len(parts_of.get(j, ())) > 1:
            previous = frame_of[frame.parentFrame]
            for part in parts_of[j]:
                previous = out.addJointFrame(part, previous)
            frame_of[i] = previous
            continue
        copied = pin.Frame(
            frame.name,
            joint_of[j],
            frame_of[frame.parentFrame],
            frame.placement,
            frame.type,
            frame.inertia,
        )
        frame_of[i] = out.addFrame(copied, False)  # inertias are the joints' already
    return frame_of
