"""Writing the URDF of an SDF conversion: links with inertials, visuals and collisions,
and the URDF joint(s) each SDF joint becomes, every number as its exact double.

- ``ball`` joints in the spanning tree become three revolute joints about the joint frame's
  x, y and z axes (``<joint>__rx``, ``__ry``, ``__rz``, with massless links between): exact
  except at the gimbal lock (``__ry`` at +-pi/2), far from Cassie's rods' range. (URDF has
  no ball joint; Pinocchio's SDF parser uses its spherical joint.) ``universal`` and
  ``revolute2`` joints become ``<joint>__axis1`` and ``<joint>__axis2``.
- Every URDF link keeps its SDF link frame. Where a joint frame is offset from its child
  link frame (SDF joint ``<pose>``), the joint moves a massless link ``<joint>__frame`` at
  the joint frame and the child hangs from it by a fixed joint (Pinocchio instead moves the
  body frame to the joint frame).
- A link without ``<inertial>`` gets SDF's default (mass 1, unit inertia); a link shared
  with copies (loop joints) gets its share of the mass and inertia.

Every number is written by [`num`][] (and [`vec`][]), its full ``repr``; the written
file rounds them ([`rsrkit.core.io.sdf.conversion.SdfConversion.written_urdf_xml`][]).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from ..urdf_elements import num, vec, write_inertial, write_origin
from .frames import Placements
from .joints import NO_LIMIT, Limit, joint_axis, joint_dynamics, joint_limits
from .meshes import MeshPaths
from .notes import ConversionNotes
from .reader import SdfJoint, SdfModel, SdfReader, describe
from .rigid import I4, relative

__all__ = ["Emitter", "UrdfTree", "xml_text"]

#: Below this a translation difference is taken as zero [m].
_TOL = 1e-12


def xml_text(root: ET.Element) -> str:
    """The text of an XML tree, indented, ending in a newline."""
    ET.indent(root)
    return ET.tostring(root, encoding="unicode") + "\n"


class UrdfTree:
    """The URDF being written: its ``<robot>`` element and the names it holds."""

    def __init__(self, name: str, taken: set[str]):
        self.robot = ET.Element("robot", name=name)
        self.link_names: set[str] = set()
        self.joint_names: set[str] = set()
        self.taken = taken  # SDF names, which generated names must avoid
        self.dof_joints: list[str] = []  # one-dof joints, in order

    def fresh(self, base: str) -> str:
        name, k = base, 1
        while name in self.taken or name in self.link_names or name in self.joint_names:
            name = f"{base}_{k}"
            k += 1
        self.taken.add(name)
        return name

    def link(self, name: str) -> ET.Element:
        self.link_names.add(name)
        return ET.SubElement(self.robot, "link", name=name)

    def joint(
        self,
        name: str,
        jtype: str,
        parent: str,
        child: str,
        origin: np.ndarray,
        axis: np.ndarray | None = None,
        limit: Limit | None = None,
        dynamics: tuple[float, float] | None = None,
    ) -> None:
        self.joint_names.add(name)
        j = ET.SubElement(self.robot, "joint", name=name, type=jtype)
        write_origin(j, origin)
        ET.SubElement(j, "parent", link=parent)
        ET.SubElement(j, "child", link=child)
        if axis is not None:
            ET.SubElement(j, "axis", xyz=vec(axis))
        if limit is not None:
            lo, hi, effort, velocity = limit
            attrs = {"effort": num(effort), "velocity": num(velocity)}
            if jtype != "continuous":
                attrs = {"lower": num(lo), "upper": num(hi), **attrs}
            ET.SubElement(j, "limit", attrs)
        if dynamics is not None and any(dynamics):
            ET.SubElement(j, "dynamics", damping=num(dynamics[0]), friction=num(dynamics[1]))
        if jtype in ("revolute", "prismatic", "continuous"):
            self.dof_joints.append(name)


class Emitter:
    """Writes the links and joints of one SDF model into a [`UrdfTree`][]; what it
    approximates or leaves out goes to ``notes``, the inertias it read to ``inertias``
    (checked once all are read)."""

    def __init__(self, rd: SdfReader, model: SdfModel, notes: ConversionNotes, meshes: MeshPaths):
        self.rd = rd
        self.model = model
        self.notes = notes
        self.meshes = meshes
        self.inertias: list[tuple[str, float, np.ndarray]] = []  # (where, mass, inertia)

    def frame_link(self, urdf: UrdfTree, name: str, parent: str, origin: np.ndarray) -> None:
        urdf.link(name)
        urdf.joint(urdf.fresh(f"{name}_joint"), "fixed", parent, name, origin)

    def emit_joint(
        self,
        urdf: UrdfTree,
        j: SdfJoint,
        parent: str,
        X_parent: np.ndarray,
        X_joint: np.ndarray,
        child: str,
        X_child: np.ndarray,
        P: Placements,
    ) -> None:
        """URDF joint(s) for SDF joint j from ``parent`` to ``child`` (child keeps its frame)."""
        if j.type == "fixed":
            urdf.joint(j.name, "fixed", parent, child, relative(X_parent, X_child))
            return
        # (URDF joint name, type, axis in the joint frame, limits or None, (damping, friction))
        steps: list[tuple[str, str, np.ndarray, Limit | None, tuple[float, float]]]
        if j.type == "ball":
            steps = [
                (f"{j.name}__r{c}", "revolute", np.eye(3)[k], None, (0.0, 0.0))
                for k, c in enumerate("xyz")
            ]
            self.notes.gimbals.append(j.name)
        elif j.type in ("universal", "revolute2"):
            steps = []
            for k, tag in enumerate(("axis", "axis2")):
                lim, given = joint_limits(self.rd, j, tag)
                steps.append(
                    (
                        f"{j.name}__axis{k + 1}",
                        "revolute",
                        joint_axis(self.rd, j, tag, X_joint, P),
                        lim,
                        joint_dynamics(self.rd, j, tag, self.notes.springs),
                    )
                )
        else:
            lim, given = joint_limits(self.rd, j, "axis")
            jtype = j.type
            if jtype == "continuous":
                lim = (-NO_LIMIT, NO_LIMIT, lim[2], lim[3])
            elif jtype == "revolute" and not given:
                self.notes.unlimited.append(j.name)
            steps = [
                (
                    j.name,
                    jtype,
                    joint_axis(self.rd, j, "axis", X_joint, P),
                    lim,
                    joint_dynamics(self.rd, j, "axis", self.notes.springs),
                )
            ]
            init = j.elem.find("axis/initial_position")
            if init is not None:
                self.notes.initial.append(f"{j.name}={(init.text or '').strip()}")
        offset = relative(X_child, X_joint)[:3, 3]
        direct = np.linalg.norm(offset) < _TOL or all(s[1] == "prismatic" for s in steps)
        prev, X_prev = parent, X_parent
        for k, (name, jtype, axis_j, step_lim, dyn) in enumerate(steps):
            last = k == len(steps) - 1
            if step_lim is None:
                step_lim = (-NO_LIMIT, NO_LIMIT, NO_LIMIT, NO_LIMIT)
            if last and direct:
                target, X_target = child, X_child
                axis = relative(X_child, X_joint)[:3, :3] @ axis_j
            else:
                target = urdf.fresh(f"{name}__link" if not last else f"{j.name}__frame")
                urdf.link(target)
                X_target, axis = X_joint, axis_j
            urdf.joint(name, jtype, prev, target, relative(X_prev, X_target), axis, step_lim, dyn)
            prev, X_prev = target, X_target
        if prev != child:
            urdf.joint(
                urdf.fresh(f"{j.name}__fixed"), "fixed", prev, child, relative(X_prev, X_child)
            )

    def emit_link(
        self,
        urdf: UrdfTree,
        name: str,
        X_link: np.ndarray,
        P: Placements,
        share: int,
        geometry: bool,
        inertia_of: str | None = None,
    ) -> None:
        src_name = inertia_of or name  # the key of model.links is the link's name
        src = self.model.links[src_name]
        out = urdf.link(name)
        where = describe(src)
        inertial = src.find("inertial")
        if inertial is None:
            mass, I = 1.0, np.eye(3)
            T_i = I4
            if geometry:
                self.notes.default_inertia.append(name)
        else:
            mass = self.rd.scalar(inertial, "mass", f"<inertial> of {where}", 1.0)
            if mass < 0:
                raise self.rd.error(f"<mass> of {where}", f"{mass} is negative; give a mass >= 0")
            box = inertial.find("inertia")
            vals = {}
            for key, default in (
                ("ixx", 1.0),
                ("iyy", 1.0),
                ("izz", 1.0),
                ("ixy", 0.0),
                ("ixz", 0.0),
                ("iyz", 0.0),
            ):
                vals[key] = (
                    default
                    if box is None
                    else self.rd.scalar(box, key, f"<inertia> of {where}", default)
                )
            I = np.array(
                [
                    [vals["ixx"], vals["ixy"], vals["ixz"]],
                    [vals["ixy"], vals["iyy"], vals["iyz"]],
                    [vals["ixz"], vals["iyz"], vals["izz"]],
                ]
            )
            T_i = P.in_link(inertial, f"<inertial> of {where}", src_name)
            if inertia_of is None:
                self.inertias.append((f"<inertial> of {where}", mass, I))
        write_inertial(out, T_i, mass / share, I / share)
        if not geometry:
            return
        for kind in ("visual", "collision"):
            for k, g in enumerate(src.findall(kind)):
                self.emit_geometry(out, kind, g, k, X_link, P, src_name)

    def emit_geometry(
        self,
        out: ET.Element,
        kind: str,
        g: ET.Element,
        k: int,
        X_link: np.ndarray,
        P: Placements,
        link: str,
    ) -> None:
        where = f"<{kind} name='{g.get('name', k)}'> of <link name='{link}'>"
        geom = g.find("geometry")
        if geom is None or len(geom) == 0:
            raise self.rd.error(where, "has no <geometry>; give mesh, box, cylinder or sphere")
        shape = geom[0]
        made = ET.Element("geometry")
        if shape.tag == "mesh":
            uri_e = shape.find("uri")
            uri = (uri_e.text or "").strip() if uri_e is not None else ""
            if not uri:
                raise self.rd.error(f"<mesh> of {where}", "has no <uri>; give the mesh file")
            attrs = {"filename": self.meshes(uri, where)}
            scale = shape.find("scale")
            if scale is not None:
                attrs["scale"] = vec(self.rd.floats(scale, f"<scale> of {where}", 3, "3 numbers"))
            if shape.find("submesh") is not None:
                self.notes.skipped.append(f"<submesh> of {where} (the whole mesh is used)")
            ET.SubElement(made, "mesh", attrs)
        elif shape.tag == "box":
            size = shape.find("size")
            if size is None:
                raise self.rd.error(f"<box> of {where}", "has no <size>; give 'x y z'")
            ET.SubElement(
                made,
                "box",
                size=vec(self.rd.floats(size, f"<size> of {where}", 3, "3 numbers 'x y z'")),
            )
        elif shape.tag == "cylinder":
            r = self.rd.scalar(shape, "radius", f"<cylinder> of {where}", None)
            h = self.rd.scalar(shape, "length", f"<cylinder> of {where}", None)
            if r is None or h is None:
                raise self.rd.error(f"<cylinder> of {where}", "needs <radius> and <length>")
            ET.SubElement(made, "cylinder", radius=num(r), length=num(h))
        elif shape.tag == "sphere":
            r = self.rd.scalar(shape, "radius", f"<sphere> of {where}", None)
            if r is None:
                raise self.rd.error(f"<sphere> of {where}", "needs <radius>")
            ET.SubElement(made, "sphere", radius=num(r))
        else:
            self.notes.skipped.append(f"<{shape.tag}> geometry of {where}")
            return
        el = ET.SubElement(out, kind, name=g.get("name") or f"{kind}_{k}")
        write_origin(el, P.in_link(g, where, link))
        el.append(made)
        if kind == "visual":
            mat = g.find("material")
            color = None
            for tag in ("diffuse", "ambient"):
                c = mat.find(tag) if mat is not None else None
                if c is not None:
                    v = self.rd.floats(c, f"<{tag}> of {where}", 4, "4 numbers 'r g b a'")
                    color = v
                    break
            if color is not None:
                m = ET.SubElement(el, "material", name=f"{el.get('name')}_material")
                ET.SubElement(m, "color", rgba=vec(color))
