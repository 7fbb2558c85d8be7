"""What an SDF model says about its actuation: ``gearbox`` couplings, and the motors its
``<transmission>`` elements and Gazebo joint-actuating plugins name.

``gearbox`` joints (Cassie's ``*-joint``, between a motor rotor ``*-reference`` and the
output link) are not loops: SDF defines them as the coupling ``theta_child = -ratio *
theta_parent`` (both angles measured from ``gearbox_reference_body``), which no ``3d``/``6d``
loop can express. Pinocchio parses them as plain revolute joints welded 6D to the output
link: three coaxial revolutes in a loop, one useful constraint row out of six, the ratio
lost. Here they are left out of the URDF and recorded as ``q[output] = factor * q[input]``
between the two tree joints that carry the angles; the rotors stay as free revolute joints
(their inertia is real).

An actuating plugin without ``<joint_name>`` (a controller that drives the model's joints
in file order, as many as it is sent values) names no motor: [`silent_actuators`][] lists
it for a note, and the motors come from ``rsrkit convert --motors``.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence

import numpy as np

from .frames import Placements
from .joints import joint_axis
from .reader import SdfJoint, SdfModel, SdfReader, describe

__all__ = [
    "ACTUATING_PLUGINS",
    "Coupling",
    "gearbox_couplings",
    "plugin_motors",
    "silent_actuators",
    "transmission_motors",
]

#: Gazebo systems that drive the joints named by their ``<joint_name>`` children (Gazebo Sim
#: ``gz-sim-*-system`` / ``gz::sim::systems::*``, Ignition ``ignition-gazebo-*-system``),
#: as lower-case letters only; a plugin whose ``filename`` or ``name`` contains one of them
#: names motors. Others that list joints (the joint-state publisher) drive nothing.
ACTUATING_PLUGINS = (
    "jointpositioncontroller",
    "jointcontroller",
    "applyjointforce",
    "jointtrajectorycontroller",
)

#: (gearbox joint, input joint, output joint, factor): ``q[output] = factor * q[input]``.
Coupling = tuple[str, str, str, float]


def gearbox_couplings(
    rd: SdfReader,
    m: SdfModel,
    joints: Sequence[SdfJoint],
    XJ: dict[str, np.ndarray],
    P: Placements,
    notes: list[str],
) -> tuple[Coupling, ...]:
    """The coupling of each gearbox of ``m`` whose two angles are carried by revolute or
    continuous ``joints`` (tree and loop joints) coaxial with it; one note per gearbox.

    Args:
        XJ: joint name -> joint frame in the model frame at the reference pose.
    """
    joints_1dof = [j for j in joints if j.type in ("revolute", "continuous")]
    out = []
    for g in (j for j in m.joints.values() if j.type == "gearbox"):
        where = describe(g.elem)
        ref_e = g.elem.find("gearbox_reference_body")
        ref = (ref_e.text or "").strip() if ref_e is not None else ""
        ratio = rd.scalar(g.elem, "gearbox_ratio", where, 1.0)
        found: list[tuple[str, float] | None] = []  # (joint, sign) on each side, or None
        for body, tag in ((g.parent, "axis"), (g.child, "axis2")):
            axis_model = XJ[g.name][:3, :3] @ joint_axis(rd, g, tag, XJ[g.name], P)
            hit = None
            for j in joints_1dof:
                if {j.parent, j.child} != {ref, body}:
                    continue
                a = XJ[j.name][:3, :3] @ joint_axis(rd, j, "axis", XJ[j.name], P)
                c = float(a @ axis_model)
                if abs(abs(c) - 1) < 1e-6:
                    sign = math.copysign(1.0, c) * (1.0 if j.parent == ref else -1.0)
                    hit = (j.name, sign)
                    break
            found.append(hit)
        hits = [h for h in found if h is not None]
        if ref and len(hits) == 2:
            (j_in, s_in), (j_out, s_out) = hits
            factor = -ratio * s_in * s_out
            out.append((g.name, j_in, j_out, factor))
            notes.append(
                f"gearbox {g.name!r} (ratio {ratio:g}, reference body {ref!r}) is a coupling, "
                f"not a loop: left out of the URDF, and q[{j_out}] = {factor:g} * q[{j_in}] "
                "is recorded (SdfConversion.couplings) but not applied: both joints move "
                "freely of each other"
            )
        else:
            notes.append(
                f"gearbox {g.name!r} left out of the URDF and not recorded: no revolute "
                f"joint coaxial with it joins its reference body {ref!r} to "
                f"{g.parent!r} and to {g.child!r}"
            )
    return tuple(out)


def transmission_motors(rd: SdfReader, m: SdfModel, dof_joints: Sequence[str]) -> tuple[str, ...]:
    """The joints the model's ``<transmission>`` elements drive, in file order; each must
    be one of ``dof_joints`` (the one-dof joints of the converted URDF)."""
    motors = []
    for t in m.elem.iter("transmission"):
        for j in t.findall("joint"):
            name = j.get("name") or (j.text or "").strip()
            if name not in dof_joints:
                raise rd.error(
                    describe(t), f"drives {name!r}, not a one-dof joint of the converted model"
                )
            if name not in motors:
                motors.append(name)
    return tuple(motors)


def _actuating(plugin: ET.Element) -> bool:
    kind = "".join(
        c for c in f"{plugin.get('filename', '')} {plugin.get('name', '')}".lower() if c.isalpha()
    )
    return any(a in kind for a in ACTUATING_PLUGINS)


def silent_actuators(m: SdfModel) -> tuple[str, ...]:
    """The actuating plugins of ``m`` that name no joint (no ``<joint_name>``: e.g. a
    controller that drives the model's joints in file order, as many as it is sent
    values): the file does not say which joints are motors."""
    return tuple(
        p.get("name") or p.get("filename") or "?"
        for p in m.elem.iter("plugin")
        if _actuating(p) and p.find(".//joint_name") is None
    )


def plugin_motors(rd: SdfReader, m: SdfModel, dof_joints: Sequence[str]) -> tuple[str, ...]:
    """The joints that the model's actuating Gazebo plugins ([`ACTUATING_PLUGINS`][]) name
    in ``<joint_name>``, in file order; each must be one of ``dof_joints``. A name may carry
    the model's scope (``model::joint``)."""
    motors: list[str] = []
    for plugin in m.elem.iter("plugin"):
        if not _actuating(plugin):
            continue
        for j in plugin.iter("joint_name"):
            name = (j.text or "").strip()
            if name.startswith(f"{m.name}::"):
                name = name[len(m.name) + 2 :]
            if name not in dof_joints:
                raise rd.error(
                    describe(plugin), f"drives {name!r}, not a one-dof joint of the converted model"
                )
            if name not in motors:
                motors.append(name)
    return tuple(motors)
