"""Any loaded Mechanism written as a model folder's text: ``robot.urdf`` + ``robot.yaml``.

[`mechanism_folder_text`][] reads only what a Mechanism holds (its Pinocchio ``model``,
``visual_model`` / ``collision_model``, ``closures``, ``couplings``, ``actuation`` and
home ``q0``), so it writes a robot whatever format it was read from (an MJCF file, a model
built in code, a calibrated model);
[`check_same_mechanism`][rsrkit.core.io.mechanism_check.check_same_mechanism] then proves
the written folder is the same mechanism. The rules:

- **Links are joint frames.** One URDF link per Pinocchio joint, at the joint's frame:
  named after a BODY frame of that joint at the identity (the body coincides with the
  joint), else ``<joint>_link`` (the root: ``root_link``). Every other BODY or OP_FRAME
  frame (an MJCF body offset from its joint, a site, a loop frame) is a link on a fixed
  joint at its placement, so every frame name survives, as a BODY frame; each fixed
  joint is named after the source's FIXED_JOINT frame when there is one, else
  ``<frame>_fixed``; generated names never repeat a name of the source.
- **Joints.** RX/RY/RZ and unaligned revolutes are ``revolute``, PX/PY/PZ and unaligned
  prismatics ``prismatic``, a continuous joint (cos, sin) ``continuous``, a free flyer
  ``floating``, a planar joint ``planar``; a spherical joint is a placeholder revolute that
  the sidecar replaces (``joint_name`` / ``joint_type: SPHERICAL``, the same placement
  and the same q); a composite joint (Pinocchio's MJCF body with several joints) is a
  chain of its parts through massless links (``part_names`` names them, default
  ``<joint>_<k>``), the body on the last. Other joint types are refused, naming them.
- **Limits.** A range that is not finite (an MJCF hinge or slide without ``range``) is
  written as +-``NO_LIMIT`` = 1e16 (URDF has no infinity; a revolute's range then spans a
  full turn and is solved modulo 2 pi, a motor's is never reached); an effort or
  velocity limit that is not finite as 0 (URDF's "none": rsrkit's simulation and MJCF
  export read 0 as no limit).
- **Inertia**: ``model.inertias[j]`` (mass, centre of mass in the joint frame, inertia about
  it in the joint frame's axes) on the joint's link; couplings as ``<mimic>`` on the
  follower; motors as ``name_mot``; loops in ``closed_loop`` / ``type``; the home
  ``q0`` of every joint as the sidecar's home (its ``rsrkit`` key: a number for a one-dof
  joint, a continuous joint's angle, the coordinates of a spherical or free joint, its
  quaternion x y z w); joint damping
  and dry friction as ``<dynamics>`` (rotor inertia and armature have no URDF tag: left
  out).
- **Geometry**: boxes, spheres, cylinders and meshes (their files as the geometry names
  them, for the caller to bundle) on the joint's link at their placement; URDF has no
  capsule (Pinocchio's URDF parser refuses the element) nor ellipsoid: a capsule is
  written as the cylinder that holds it (its radius, length + 2 radius), other shapes
  are left out. A body named like a joint (MJCF allows it; its joint's frame was renamed
  ``<name>_joint`` by the MJCF reader) keeps its name, so the URDF has a link and a joint
  of one name, and Pinocchio two frames of it, which commands refuse as ambiguous; but
  where that joint is a ball, which the sidecar replaces, the link is ``<name>_link``:
  Gepetto's loader refuses a BODY frame of a replaced joint's name, and the ball's JOINT
  frame ``<name>`` is where the body was. Each such change is one line of ``notes`` and
  of a comment atop the URDF.

Numbers are in the canonical form of ``rsrkit._canonical``: lengths within 5e-12 of
their group's scale, angles within 5e-13 rad.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..._canonical import canonical_urdf
from ...errors import ModelFormatError
from ..mechanism import Mechanism
from ..model.limits import ball_cone
from .composite import Step, composite_chain
from .sidecar import JointValue, LoopSidecar
from .urdf_elements import num, vec, write_inertial, write_origin

__all__ = [
    "NO_LIMIT",
    "WrittenMechanism",
    "mechanism_folder_text",
    "with_notes",
]

#: The range written for a joint without one [rad or m] (URDF has no infinity).
NO_LIMIT = 1e16

_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}
_KEPT_FRAMES = (pin.FrameType.BODY, pin.FrameType.OP_FRAME)


@dataclass(frozen=True)
class WrittenMechanism:
    """A mechanism as a model folder's text.

    Attributes:
        urdf_xml: the robot.urdf text (mesh ``filename`` as the geometry names its file).
        sidecar: the robot.yaml contents.
        notes: what the URDF could not say and how it was written, one line each.
        q_slices: URDF joint name -> (q index in the source model, nq), every moving joint
            (a composite's parts cut from its q).
    """

    urdf_xml: str
    sidecar: LoopSidecar
    notes: tuple[str, ...]
    q_slices: dict[str, tuple[int, int]]


class _Names:
    """Fresh names that repeat no name of the source nor one already given."""

    def __init__(self, taken: set[str]):
        self.taken = set(taken)

    def fresh(self, base: str) -> str:
        name, k = base, 1
        while name in self.taken:
            name = f"{base}_{k}"
            k += 1
        self.taken.add(name)
        return name


def _one_dof(joint, where: str, name: str) -> tuple[str, tuple[float, ...]]:
    """(URDF type, axis) of a Pinocchio joint model that URDF says directly."""
    kind = joint.shortname()
    for prefix, urdf in (("JointModelR", "revolute"), ("JointModelP", "prismatic")):
        if kind in (f"{prefix}{a}" for a in "XYZ"):
            return urdf, _AXES[kind[-1]]
    if kind == "JointModelRevoluteUnaligned":
        return "revolute", tuple(joint.extract().axis)
    if kind == "JointModelPrismaticUnaligned":
        return "prismatic", tuple(joint.extract().axis)
    if kind in (f"JointModelRUB{a}" for a in "XYZ"):
        return "continuous", _AXES[kind[-1]]
    if kind == "JointModelRevoluteUnboundedUnaligned":
        return "continuous", tuple(joint.extract().axis)
    if kind == "JointModelFreeFlyer":
        return "floating", ()
    if kind == "JointModelPlanar":
        return "planar", ()
    if kind == "JointModelSpherical":
        return "spherical", ()
    raise ModelFormatError(
        f"{where}: joint {name!r} is a {kind} joint, which a URDF cannot hold (written: "
        "revolute, prismatic, continuous, floating, planar, spherical and composites of them)"
    )


def _home_value(kind: str, q: np.ndarray) -> JointValue:
    """A joint's home in robot.yaml (sidecar.JointValue): its one coordinate, a continuous
    joint's angle, or the joint's coordinates (a quaternion's x y z w)."""
    if q.size == 1:
        return float(q[0])
    if kind == "continuous":
        return math.atan2(float(q[1]), float(q[0]))
    return tuple(float(v) for v in q)


def _inertial(link: ET.Element, inertia: pin.Inertia) -> None:
    """The link's ``<inertial>``, none for a massless body without inertia (a frame)."""
    if inertia.mass == 0.0 and not np.any(inertia.inertia):
        return
    T = np.eye(4)
    T[:3, 3] = inertia.lever
    write_inertial(link, T, inertia.mass, np.asarray(inertia.inertia))


def _shape(obj: pin.GeometryObject, notes: list[str]) -> ET.Element | None:
    """The URDF ``<geometry>`` of a geometry object (None: left out, noted)."""
    geometry = obj.geometry
    kind = type(geometry).__name__
    made = ET.Element("geometry")
    if kind == "Box":
        ET.SubElement(made, "box", size=vec(2.0 * np.asarray(geometry.halfSide)))
    elif kind == "Sphere":
        ET.SubElement(made, "sphere", radius=num(geometry.radius))
    elif kind == "Cylinder":
        length = 2.0 * geometry.halfLength
        ET.SubElement(made, "cylinder", radius=num(geometry.radius), length=num(length))
    elif kind == "Capsule":
        length = 2.0 * geometry.halfLength + 2.0 * geometry.radius
        ET.SubElement(made, "cylinder", radius=num(geometry.radius), length=num(length))
        notes.append(
            f"capsule {obj.name} written as the cylinder that holds it (URDF has no capsule)"
        )
    elif kind.startswith(("BVHModel", "Convex")) and obj.meshPath:
        attrs = {"filename": obj.meshPath}
        scale = np.asarray(obj.meshScale)
        if not np.allclose(scale, 1.0, rtol=0.0, atol=0.0):
            attrs["scale"] = vec(scale)
        ET.SubElement(made, "mesh", attrs)
    else:
        notes.append(f"{kind.lower()} {obj.name} left out (URDF has no such shape)")
        return None
    return made


def _geometry(
    links: dict[int, ET.Element], geometry: pin.GeometryModel, tag: str, notes: list[str]
) -> None:
    for obj in geometry.geometryObjects:
        shape = _shape(obj, notes if tag == "visual" else [])
        if shape is None:
            continue
        element = ET.SubElement(links[obj.parentJoint], tag)
        write_origin(element, obj.placement.homogeneous)
        element.append(shape)
        if tag == "visual" and obj.overrideMaterial is False:
            color = np.asarray(obj.meshColor)
            material = ET.SubElement(element, "material", name=f"{obj.name}_material")
            ET.SubElement(material, "color", rgba=vec(np.clip(color, 0.0, 1.0)))


def _joint_frame(model: pin.Model, j: int) -> int:
    for i, frame in enumerate(model.frames):
        if frame.type == pin.FrameType.JOINT and frame.parentJoint == j:
            return i
    return 0


class _Writer:
    """The URDF tree of one mechanism, built part by part (module docstring)."""

    def __init__(self, mech: Mechanism, name: str, where: str):
        self.mech = mech
        self.model = mech.model
        self.frames = list(self.model.frames)
        self.where = where
        self.names = _Names({f.name for f in self.frames} | set(self.model.names))
        # the ball joints, which the sidecar replaces (Gepetto's loader asks that every
        # frame of a replaced joint's name be that joint's)
        self.balls = {
            self.model.names[j]
            for j in range(1, self.model.njoints)
            if self.model.joints[j].shortname() == "JointModelSpherical"
        }
        self.notes: list[str] = []
        self.robot = ET.Element("robot", name=name)
        self.links: dict[int, ET.Element] = {}  # joint id -> its link
        self.link_names: dict[int, str] = {}
        self.used: set[int] = set()  # frames written as joint links
        self.replaced: list[str] = []  # spherical joints (sidecar replacements)
        self.q_slices: dict[str, tuple[int, int]] = {}
        self.home: dict[str, JointValue] = {}
        self.followers = {c.follower: c for c in mech.couplings}

    def joint_links(self) -> None:
        """One link per joint, named after a BODY frame at the joint frame when one is."""
        model, frames = self.model, self.frames
        for j in range(model.njoints):
            jf = _joint_frame(model, j)
            body = next(
                (
                    i
                    for i, f in enumerate(frames)
                    if f.type == pin.FrameType.BODY
                    and f.parentJoint == j
                    and (f.parentFrame == jf or j == 0)
                    and f.placement.isIdentity(0.0)
                    and i not in self.used
                ),
                None,
            )
            if body is not None and frames[body].name in self.balls:
                # a body named like a ball joint (MJCF allows it): the link takes a fresh
                # name, or Gepetto's loader meets a BODY frame of the replaced joint's name
                # and refuses the folder. The ball's JOINT frame of that name sits where the
                # body's did (the link is its frame).
                self.used.add(body)
                name = frames[body].name
                self.link_names[j] = self.names.fresh(f"{name}_link")
                self.notes.append(
                    f"link {name} written as {self.link_names[j]}: the ball joint {name}, which "
                    f"the sidecar replaces, has its name (the frame {name} is the joint's, at "
                    "the same placement)"
                )
            elif body is not None:
                self.used.add(body)
                self.link_names[j] = frames[body].name
            else:
                base = "root_link" if j == 0 else f"{model.names[j]}_link"
                self.link_names[j] = self.names.fresh(base)
            self.links[j] = ET.SubElement(self.robot, "link", name=self.link_names[j])
            _inertial(self.links[j], model.inertias[j])

    def joints(self, part_names: Mapping[str, Sequence[str]]) -> None:
        model = self.model
        for j in range(1, model.njoints):
            steps = composite_chain(model, j, part_names)
            parent = self.link_names[model.parents[j]]
            iq, iv = model.joints[j].idx_q, model.joints[j].idx_v
            for k, step in enumerate(steps):
                last = k == len(steps) - 1
                child = self.link_names[j] if last else self.names.fresh(f"{step[0]}_link")
                if not last:
                    ET.SubElement(self.robot, "link", name=child)
                self.joint(step, parent, child, iq, iv)
                iq, iv = iq + step[1].nq, iv + step[1].nv
                parent = child

    def joint(self, step: Step, parent: str, child: str, iq: int, iv: int) -> None:
        """One URDF joint (q index ``iq``, v index ``iv`` in the source model)."""
        name, jmodel, placement = step
        model = self.model
        kind, axis = _one_dof(jmodel, self.where, name)
        self.q_slices[name] = (iq, jmodel.nq)
        self.home[name] = _home_value(kind, np.asarray(self.mech.q0)[iq : iq + jmodel.nq])
        element = ET.SubElement(
            self.robot, "joint", name=name, type="revolute" if kind == "spherical" else kind
        )
        write_origin(element, placement.homogeneous)
        ET.SubElement(element, "parent", link=parent)
        ET.SubElement(element, "child", link=child)
        if axis:
            ET.SubElement(element, "axis", xyz=vec(axis))
        if kind == "spherical":  # a placeholder the sidecar replaces
            self.replaced.append(name)
            cone = ball_cone(model, jmodel) if jmodel.idx_q == iq else None
            if cone is not None:  # neither URDF nor the sidecar has a ball's cone
                self.notes.append(
                    f"ball joint {name}'s cone of {cone:.6g} rad (the largest angle of its "
                    "rotation) left out: the written folder does not limit it"
                )
            pi = num(math.pi)
            ET.SubElement(element, "limit", lower=f"-{pi}", upper=pi, effort="0", velocity="0")
            return
        if kind not in ("revolute", "prismatic", "continuous"):
            return
        effort, velocity = model.effortLimit[iv], model.velocityLimit[iv]
        attrs = {
            "effort": num(effort if math.isfinite(effort) else 0.0),
            "velocity": num(velocity if math.isfinite(velocity) else 0.0),
        }
        if kind != "continuous":
            lo, hi = model.lowerPositionLimit[iq], model.upperPositionLimit[iq]
            if not (math.isfinite(lo) and math.isfinite(hi)):
                self.notes.append(f"joint {name} has no range: written as +-{NO_LIMIT:g}")
                lo, hi = max(lo, -NO_LIMIT), min(hi, NO_LIMIT)
            attrs = {"lower": num(lo), "upper": num(hi), **attrs}
        ET.SubElement(element, "limit", attrs)
        damping, friction = model.damping[iv], model.friction[iv]
        if damping or friction:
            ET.SubElement(element, "dynamics", damping=num(damping), friction=num(friction))
        coupling = self.followers.get(name)
        if coupling is not None:
            ET.SubElement(
                element,
                "mimic",
                joint=coupling.leader,
                multiplier=num(coupling.multiplier),
                offset=num(coupling.offset),
            )

    def frame_links(self) -> None:
        """Every BODY and OP_FRAME frame not written as a joint's link: a link on a fixed
        joint (named after the source's FIXED_JOINT frame above it when there is one)."""
        frames = self.frames
        fixed_taken: set[int] = set()
        for i, frame in enumerate(frames):
            if frame.type not in _KEPT_FRAMES or i in self.used:
                continue
            parent = frames[frame.parentFrame] if frame.parentFrame < len(frames) else None
            if (
                parent is not None
                and parent.type == pin.FrameType.FIXED_JOINT
                and frame.parentFrame not in fixed_taken
                and parent.name != "universe"
                and parent.parentJoint == frame.parentJoint
                and parent.placement.isApprox(frame.placement, 0.0)
            ):
                fixed_taken.add(frame.parentFrame)
                jname = parent.name
            else:
                jname = self.names.fresh(f"{frame.name}_fixed")
            ET.SubElement(self.robot, "link", name=frame.name)
            element = ET.SubElement(self.robot, "joint", name=jname, type="fixed")
            write_origin(element, frame.placement.homogeneous)
            ET.SubElement(element, "parent", link=self.link_names[frame.parentJoint])
            ET.SubElement(element, "child", link=frame.name)


def mechanism_folder_text(
    mech: Mechanism,
    *,
    name: str | None = None,
    part_names: Mapping[str, Sequence[str]] | None = None,
    where: str = "<mechanism>",
) -> WrittenMechanism:
    """The robot.urdf text and robot.yaml contents of ``mech`` (module docstring).

    Args:
        mech: any loaded mechanism.
        name: the URDF robot's name (default: the mechanism's).
        part_names: composite joint name -> the names of its parts (default
            ``<joint>_<k>``), e.g. the MJCF joints of one body
            ([`composite_parts`][rsrkit.core.io.mjcf.composite_parts]).
        where: names the source in error messages.
    """
    w = _Writer(mech, name or mech.name, where)
    w.joint_links()
    w.joints(part_names or {})
    w.frame_links()
    _geometry(w.links, mech.visual_model, "visual", w.notes)
    _geometry(w.links, mech.collision_model, "collision", [])
    canonical_urdf(w.robot)
    ET.indent(w.robot, space="  ")
    text = with_notes(ET.tostring(w.robot, encoding="unicode") + "\n", w.notes)
    sidecar = LoopSidecar(
        closed_loop=tuple((c.frame_a, c.frame_b) for c in mech.closures),
        types=tuple(c.type for c in mech.closures),
        motors=tuple(mech.actuation.motors),
        home=w.home or None,
        joint_names=tuple(w.replaced),
        joint_types=("SPHERICAL",) * len(w.replaced),
    )
    return WrittenMechanism(text, sidecar, tuple(w.notes), w.q_slices)


def with_notes(urdf_xml: str, notes: Sequence[str]) -> str:
    """``urdf_xml`` with ``notes`` in a comment above it (unchanged when there are none or it
    has them)."""
    if not notes or urdf_xml.startswith("<!-- rsrkit:"):
        return urdf_xml
    lines = "".join(f"  {n.replace('--', '-')}\n" for n in notes)
    return f"<!-- rsrkit: what this URDF could not say as the source did:\n{lines}-->\n{urdf_xml}"
