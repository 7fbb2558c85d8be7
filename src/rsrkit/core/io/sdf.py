"""SDF (SDFormat 1.4-1.9 models) to URDF + loop sidecar, for closed-loop robots such as Cassie.

The pip build of Pinocchio has no SDF parser, so a closed-loop SDF robot (example-robot-data's
Cassie) cannot be loaded by pip users. :func:`read_sdf` turns one ``<model>`` into a URDF
kinematic tree plus the loops that the tree leaves open, in the "extended URDF" form of
Gepetto's example-parallel-robots: each loop is a pair of frames (URDF links hung on fixed
joints, which Pinocchio turns into frames) and a type, ``'3d'`` (the two frame origins
coincide: a ball joint) or ``'6d'`` (the two frames coincide: a weld). :func:`write_model_folder`
writes ``robot.urdf`` + ``robot.yaml`` from it, the URDF's numbers in the canonical form of
:mod:`rsrkit._canonical` (the same bytes on every CPU). The SDF is read by the one XML rule of
:mod:`rsrkit.core.io.xml_input` (no DOCTYPE, bounded size); the URDF is written with
``xml.etree``.

Spanning tree
-------------
The root is the link that the model's canonical link (``canonical_link``, else the first
``<link>``) hangs from, followed up through parent joints; a model with a joint to ``world``
is rooted at a URDF link ``world``. The tree is grown breadth-first from the root over the SDF
joints, each link's outgoing joints in file order. A joint whose child already has a parent is
a *loop joint*. Parentless links left over hang from the root by URDF ``floating`` joints.
``tree_joints`` (the ``parentGuidance`` of Pinocchio's parser) names joints that must be the
tree parent of their child; the other parent joints of that child are then the loop joints.

Loop joints
-----------
- ``ball``: a ``'3d'`` loop directly, frames ``closedloop_<joint>_A`` on the parent and
  ``closedloop_<joint>_B`` on the child, both at the joint frame. URDF has no ball joint and a
  ball constraint is exactly a point coincidence, so no joint and no extra body are needed.
- ``fixed``: a ``'6d'`` loop between the two links, frames at the child link frame.
- any other type (revolute, prismatic, continuous, universal, revolute2): the joint is kept as
  a real URDF joint from the parent to a new body ``<child>_<joint>``, a copy of the child's
  frame, and the copy is welded to the real child by a ``'6d'`` loop whose two frames sit at
  the child link frame. The child's inertia is shared equally between the child and its copies
  (total mass unchanged once welded; no body gets zero inertia).

Pinocchio's C++ SDF parser (``parsers/sdf/model.hxx``) does the same for non-ball joints: it
grows the tree depth-first from the root, lets the first parent joint in the file (or the one
in ``parentGuidance``) create the chain, adds every other parent joint as a real joint to a
duplicate ``<child>_<joint>`` of the child, divides the child's inertia by its number of
parents, and welds the duplicate to the child by a ``CONTACT_6D`` constraint placed at the
child link frame. It also does that for ball loop joints (a spherical joint plus a 6D weld,
the same constraint as our ``'3d'`` loop but with three more coordinates).

Differences from Pinocchio, on purpose
--------------------------------------
- ``gearbox`` joints (Cassie's ``*-joint``, between a motor rotor ``*-reference`` and the
  output link) are not loops: SDF defines them as the coupling ``theta_child = -ratio *
  theta_parent`` (both angles measured from ``gearbox_reference_body``), which no ``3d``/``6d``
  loop can express. Pinocchio parses them as plain revolute joints welded 6D to the output
  link: three coaxial revolutes in a loop, one useful constraint row out of six, the ratio
  lost. Here they are left out of the URDF and recorded in ``couplings`` as
  ``q[output] = factor * q[input]`` between the two tree joints that carry the angles; the
  rotors stay as free revolute joints (their inertia is real).
- ``ball`` joints in the spanning tree become three revolute joints about the joint frame's
  x, y and z axes (``<joint>__rx``, ``__ry``, ``__rz``, with massless links between): exact
  except at the gimbal lock (``__ry`` at +-pi/2), far from Cassie's rods' range. (URDF has
  no ball joint; Pinocchio's SDF parser uses its spherical joint.) ``universal`` and
  ``revolute2`` joints become ``<joint>__axis1`` and ``<joint>__axis2``.
- Every URDF link keeps its SDF link frame. Where a joint frame is offset from its child link
  frame (SDF joint ``<pose>``), the joint moves a massless link ``<joint>__frame`` at the joint
  frame and the child hangs from it by a fixed joint (Pinocchio instead moves the body frame
  to the joint frame).
- Breadth-first, not depth-first: on cassie.sdf this makes ``left-achilles-spring-joint``
  (rod to heel spring) the tree joint of the heel spring and ``left-tarsus-spring-joint`` the
  loop joint, where example-robot-data's guidance chooses the reverse; pass
  ``tree_joints=(...)`` to reproduce a given choice. The mechanism is the same.

Pose semantics
--------------
Link poses are relative to the model frame, joint poses to the child link frame, visual,
collision and inertial poses to their link (SDF 1.4-1.6, and the 1.7+ defaults); ``relative_to``
(1.7+) or a non-empty ``frame`` attribute (1.4-1.6) may name any link, joint, ``<frame>``,
``__model__`` or ``world``. ``<frame>`` elements (``attached_to``) are resolved; joint
``<parent>``/``<child>`` may name frames (1.8+). Axes are in the joint frame unless
``<use_parent_model_frame>`` is true (1.5/1.6) or ``expressed_in`` names another frame (1.7+);
SDF 1.4 axes are in the model frame (as the SDF 1.4 to 1.5 conversion assumes). ``<pose>`` may
carry ``degrees`` and ``rotation_format="quat_xyzw"`` (1.9).

A model fixed to ``world`` gets a URDF root link ``world`` and is placed by its model
``<pose>``; otherwise the URDF root is the root link and the model pose is not used.

Reference pose
--------------
SDF places every link at its ``<pose>`` and defines joint angles from there, so the SDF's
reference pose is all joint values zero, where every loop closes by construction (a loop
joint's two sides are both computed from the child's pose and the joint pose).
``reference_q`` is therefore all zeros; an ``<initial_position>`` is a simulator start state,
reported in ``notes`` and not used.

Mesh paths
----------
A mesh ``<uri>`` becomes an absolute file path in the URDF: a relative path is taken from the
SDF's folder; ``file://`` is stripped; ``model://NAME/rest`` is looked up as ``ROOT/NAME/rest``
for each ROOT in the colon-separated ``GZ_SIM_RESOURCE_PATH``, ``IGN_GAZEBO_RESOURCE_PATH``,
``GAZEBO_MODEL_PATH`` and ``SDF_PATH``, then in each folder above the SDF (a folder named
``NAME`` gives ``folder/rest``, a folder holding ``NAME`` gives ``folder/NAME/rest``); Cassie's
``model://example-robot-data/robots/cassie_description/meshes/*.stl`` resolve that way to the
installed package. ``package://`` and unresolved URIs are kept as written, with a note.
Every resolved path must then pass the loader's rule (:mod:`rsrkit.core.io.resources`):
allowed roots are the SDF's folder, the resource paths above and ``package_dirs``, and
example-robot-data's robots folder; a path outside them (``../``, an absolute path, a
symlink out) is refused unless ``trust=True``.

Not supported (ModelFormatError naming the element): ``screw`` joints and unknown types,
nested ``<model>`` and ``<include>`` in the model, joints whose parent or child is missing,
unparsable or non-finite numbers or poses, relative_to cycles, and what
:mod:`rsrkit.core.io.urdf_values` calls impossible: a negative mass, an inertia tensor that
is not positive semi-definite, a lower limit above the upper one. Plugins, sensors, springs
(``spring_stiffness``) and geometry other than mesh/box/cylinder/sphere are left out with a note.
"""

from __future__ import annotations

import json
import math
import os
import xml.etree.ElementTree as ET
from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..._atomic import OutputError, write_text
from ..._canonical import canonical_urdf
from ...errors import ModelFormatError
from ...limits import MAX_URDF_BYTES
from .resources import ResourceRoots
from .urdf_values import inertia_problem, largest_moment, limits_problem, read_number
from .xml_input import read_xml_file

__all__ = [
    "CASSIE_MOTORS",
    "LOOP_FRAME_PREFIX",
    "SdfConversion",
    "read_sdf",
    "with_motors",
    "write_model_folder",
]

#: The 10 actuated joints of Agility Robotics' Cassie, by their names in every
#: example-robot-data Cassie SDF: per leg, the output joints of the hip roll, hip yaw, hip
#: pitch, knee and foot (toe) motors. In cassie.sdf each is driven through a ``gearbox`` joint
#: by a rotor ``*-ip``; the knee and heel springs, the achilles rod and the foot crank /
#: plantar rod linkage are passive and close the loops.
CASSIE_MOTORS: tuple[str, ...] = tuple(
    f"{side}-{joint}-op"
    for side in ("left", "right")
    for joint in ("roll", "yaw", "pitch", "knee", "foot")
)

#: Loop frames are URDF links named ``closedloop_<joint>_A`` / ``_B``.
LOOP_FRAME_PREFIX = "closedloop_"

#: Files written by :func:`write_model_folder`.
URDF_FILE = "robot.urdf"
SIDECAR_FILE = "robot.yaml"

#: SDF's default limit when an axis gives none (SDF spec: lower -1e16, upper 1e16).
_NO_LIMIT = 1e16
#: Below this a translation or rotation difference is taken as zero [m or rad].
_TOL = 1e-12

_JOINT_TYPES = (
    "revolute",
    "prismatic",
    "continuous",
    "fixed",
    "ball",
    "universal",
    "revolute2",
    "gearbox",
)
_URI_ENV = ("GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "GAZEBO_MODEL_PATH", "SDF_PATH")


@dataclass(frozen=True)
class SdfConversion:
    """An SDF model as a URDF tree plus the loops that the tree leaves open.

    Attributes:
        urdf_xml: the URDF text (links with inertials, visuals, collisions; the loop frames
            as fixed-joint links), every computed number as its exact double; the files
            hold :meth:`written_urdf_xml`.
        loops: ``(frame_a, frame_b, type)`` per loop joint, type ``'3d'`` or ``'6d'``;
            frame_a is on the loop joint's side.
        motors: actuated joints, from ``<transmission>`` elements if the SDF has any, else
            empty (see :data:`CASSIE_MOTORS` and :func:`with_motors`).
        reference_q: joint name -> value [rad or m] of the SDF's reference pose, for every
            one-dof URDF joint (all zeros: SDF defines joint zero at the link poses; a
            ``continuous`` joint's value is its angle, stored by Pinocchio as cos, sin).
        notes: what was approximated, left out or assumed, one sentence each.
        couplings: ``(gearbox_joint, input_joint, output_joint, factor)`` per SDF gearbox
            whose two angles are carried by tree joints: ``q[output] = factor * q[input]``.
        loop_joints: the SDF joints that close the loops, in the order of ``loops``.
        source: the SDF file read.
        resources: the roots its mesh files were checked against (its folder, the
            package and Gazebo resource paths, example-robot-data), or None.
    """

    urdf_xml: str
    loops: tuple[tuple[str, str, str], ...]
    motors: tuple[str, ...]
    reference_q: dict[str, float]
    notes: tuple[str, ...]
    couplings: tuple[tuple[str, str, str, float], ...] = ()
    loop_joints: tuple[str, ...] = ()
    source: str = ""
    resources: ResourceRoots | None = None

    def written_urdf_xml(self) -> str:
        """The robot.urdf text of the written folder: :attr:`urdf_xml` with every number
        in the canonical form of :mod:`rsrkit._canonical` (the same bytes on every CPU;
        each number within half a grid step of the computed one: 5e-12 of its group's
        scale for a length, 5e-13 rad for an angle)."""
        root = ET.fromstring(self.urdf_xml)
        canonical_urdf(root)
        return _xml_text(root)

    def sidecar_yaml(self) -> str:
        """The robot.yaml text: closed_loop, type, name_mot (flow lists; JSON is YAML)."""
        return (
            "closed_loop: " + json.dumps([[a, b] for a, b, _ in self.loops]) + "\n"
            "type: " + json.dumps([t for _, _, t in self.loops]) + "\n"
            "name_mot: " + json.dumps(list(self.motors)) + "\n"
        )


# ---------------------------------------------------------------------------------------------
# small rigid-transform helpers (4x4 homogeneous matrices, model frame unless said otherwise)


def _rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = (
        math.cos(r),
        math.sin(r),
        math.cos(p),
        math.sin(p),
        math.cos(y),
        math.sin(y),
    )
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _wrap(a: float) -> float:
    return math.remainder(a, 2 * math.pi)


def _matrix_rpy(R: np.ndarray) -> tuple[float, float, float]:
    """URDF/SDF roll-pitch-yaw of R = Rz(yaw) Ry(pitch) Rx(roll), accurate near pitch +-pi/2.

    Near the gimbal lock roll and yaw are separately ill-conditioned (read from entries of
    size cos(pitch)) but R depends there mostly on roll - yaw (pitch > 0) or roll + yaw
    (pitch < 0), which the identities R01 - R12 = (1 + sin p) sin(r - y),
    R02 + R11 = (1 + sin p) cos(r - y) and -R12 - R01 = (1 - sin p) sin(r + y),
    R11 - R02 = (1 - sin p) cos(r + y) give to full precision; that combination is
    corrected. Of the two equivalent angle sets the one with the smaller |roll| + |yaw|
    is returned (``0 1.5708 0`` rather than ``pi 1.5707927 pi``).
    """
    cp = math.hypot(R[0, 0], R[1, 0])
    sp = -R[2, 0]
    pitch = math.atan2(sp, cp)
    roll = math.atan2(R[2, 1], R[2, 2])  # atan2(0, 0) = 0 at the exact lock
    yaw = math.atan2(R[1, 0], R[0, 0])
    if sp >= 0:
        d = math.atan2(R[0, 1] - R[1, 2], R[0, 2] + R[1, 1])
        corr = _wrap(d - (roll - yaw))
        roll, yaw = roll + corr / 2, yaw - corr / 2
    else:
        s = math.atan2(-R[1, 2] - R[0, 1], R[1, 1] - R[0, 2])
        corr = _wrap(s - (roll + yaw))
        roll, yaw = roll + corr / 2, yaw + corr / 2
    other = (_wrap(roll + math.pi), _wrap(math.pi - pitch), _wrap(yaw + math.pi))
    first = (_wrap(roll), pitch, _wrap(yaw))
    if abs(other[0]) + abs(other[2]) < abs(first[0]) + abs(first[2]) - 1e-12:
        return other
    return first


def _transform(R: np.ndarray, p: Sequence[float]) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def _inv(T: np.ndarray) -> np.ndarray:
    R, p = T[:3, :3], T[:3, 3]
    return _transform(R.T, -R.T @ p)


def _rel(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """B expressed in A: A^-1 B."""
    return _inv(A) @ B


_I4 = np.eye(4)


# ---------------------------------------------------------------------------------------------
# parsing helpers


def _num(x: float) -> str:
    """A number of the in-memory URDF: its full ``repr`` (no "-0.0"), the exact double
    computed, so that the conversion keeps its construction (loops closed to 1e-14 at
    the reference pose); the written file rounds it (:meth:`SdfConversion.written_urdf_xml`)."""
    return repr(float(x) + 0.0)


def _vec(values: Iterable[float]) -> str:
    return " ".join(_num(v) for v in values)


def _xml_text(root: ET.Element) -> str:
    ET.indent(root)
    return ET.tostring(root, encoding="unicode") + "\n"


def _desc(elem: ET.Element) -> str:
    name = elem.get("name")
    return f"<{elem.tag} name='{name}'>" if name is not None else f"<{elem.tag}>"


class _Reader:
    """Number/pose parsing with messages that name the file and the element."""

    def __init__(self, source: str, version: tuple[int, int]):
        self.source = source
        self.version = version

    def error(self, where: str, what: str) -> ModelFormatError:
        return ModelFormatError(f"{self.source}: {where}: {what}")

    def floats(self, elem: ET.Element, where: str, count: int, expect: str) -> list[float]:
        values = [read_number(t) for t in (elem.text or "").split()]
        if len(values) != count or None in values:
            raise self.error(
                where, f"{(elem.text or '').strip()!r} is not valid; expected {expect}"
            )
        return values

    def scalar(
        self, parent: ET.Element, tag: str, where: str, default: float | None
    ) -> float | None:
        elem = parent.find(tag)
        if elem is None:
            return default
        return self.floats(elem, f"<{tag}> of {where}", 1, "one finite number")[0]

    def pose(self, owner: ET.Element, where: str) -> tuple[np.ndarray, str | None]:
        """The owner's ``<pose>`` as (transform, relative_to or None for the default)."""
        elem = owner.find("pose")
        if elem is None:
            return _I4.copy(), None
        here = f"<pose> of {where}"
        rel = elem.get("relative_to")
        frame = elem.get("frame")
        if rel and frame:
            raise self.error(here, "has both relative_to and frame; give relative_to only")
        relative_to = rel or frame or None
        if not (elem.text or "").strip():
            return _I4.copy(), relative_to
        fmt = elem.get("rotation_format", "euler_rpy")
        if fmt == "euler_rpy":
            v = self.floats(elem, here, 6, "6 numbers 'x y z roll pitch yaw'")
            degrees = elem.get("degrees", "false").strip().lower()
            if degrees not in ("true", "false", "1", "0"):
                raise self.error(here, f"degrees={degrees!r}; valid: true, false")
            angles = [math.radians(a) for a in v[3:]] if degrees in ("true", "1") else v[3:]
            return _transform(_rpy_matrix(*angles), v[:3]), relative_to
        if fmt == "quat_xyzw":
            v = self.floats(elem, here, 7, "7 numbers 'x y z qx qy qz qw'")
            q = np.array(v[3:])
            n = np.linalg.norm(q)
            if n < 1e-9:
                raise self.error(here, "the quaternion is zero; give a unit quaternion qx qy qz qw")
            x, y, z, w = q / n
            R = np.array(
                [
                    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
                ]
            )
            return _transform(R, v[:3]), relative_to
        raise self.error(here, f"rotation_format={fmt!r}; valid: euler_rpy, quat_xyzw")

    def flag(self, parent: ET.Element, tag: str, where: str) -> bool | None:
        elem = parent.find(tag)
        if elem is None:
            return None
        text = (elem.text or "").strip().lower()
        if text in ("1", "true"):
            return True
        if text in ("0", "false"):
            return False
        raise self.error(
            f"<{tag}> of {where}", f"{text!r} is not a boolean; valid: true, false, 1, 0"
        )


def _parse_version(root: ET.Element, source: str) -> tuple[int, int]:
    text = root.get("version", "")
    try:
        major, minor = (int(x) for x in text.strip().split(".")[:2])
    except ValueError:
        raise ModelFormatError(
            f"{source}: <sdf version={text!r}> is not a version; expected e.g. version='1.6'"
        ) from None
    if (major, minor) < (1, 4) or major > 1:
        raise ModelFormatError(
            f"{source}: <sdf version='{text}'> is not supported; valid: 1.4 to 1.11"
        )
    return major, minor


# ---------------------------------------------------------------------------------------------
# the model: links, joints, frames and their placements at the reference pose


@dataclass
class _Joint:
    name: str
    type: str
    parent: str  # a link name or "world"
    child: str
    elem: ET.Element
    child_frame: str = ""  # the <child> as written (a link or, SDF 1.8+, a frame)


@dataclass
class _Model:
    name: str
    elem: ET.Element
    links: dict[str, ET.Element]  # file order
    joints: dict[str, _Joint]  # file order
    frames: dict[str, ET.Element]


class _Placements:
    """Model-frame placement of every named frame at the reference pose (SDF 1.7 graph)."""

    def __init__(self, rd: _Reader, model: _Model, joint_children: dict[str, str]):
        self.rd = rd
        self.defs: dict[str, tuple[np.ndarray, str, str]] = {}  # name -> (T, relative_to, where)
        self.cache: dict[str, np.ndarray] = {"__model__": _I4.copy()}
        model_pose, rel = rd.pose(model.elem, _desc(model.elem))
        if rel not in (None, "world"):
            raise rd.error(
                f"<pose> of {_desc(model.elem)}",
                f"relative_to={rel!r}; a top-level model pose is relative to world",
            )
        self.cache["world"] = _inv(model_pose)
        for name, elem in model.links.items():
            T, rel = rd.pose(elem, _desc(elem))
            self.defs[name] = (T, rel or "__model__", _desc(elem))
        for name, j in model.joints.items():
            T, rel = rd.pose(j.elem, _desc(j.elem))
            self.defs[name] = (T, rel or joint_children[name], _desc(j.elem))
        for name, elem in model.frames.items():
            T, rel = rd.pose(elem, _desc(elem))
            attached = elem.get("attached_to") or "__model__"
            self.defs[name] = (T, rel or attached, _desc(elem))

    def __call__(self, name: str, where: str) -> np.ndarray:
        if name in self.cache:
            return self.cache[name]
        chain: list[str] = []
        cur = name
        while cur not in self.cache:
            if cur not in self.defs:
                raise self.rd.error(
                    where,
                    f"frame {cur!r} does not exist; valid: a link, joint or <frame> name of "
                    "the model, __model__ or world",
                )
            if cur in chain:
                loop = " -> ".join([*chain[chain.index(cur) :], cur])
                raise self.rd.error(where, f"relative_to cycle {loop}; break it")
            chain.append(cur)
            cur = self.defs[cur][1]
        for n in reversed(chain):
            T, rel, _ = self.defs[n]
            self.cache[n] = self.cache[rel] @ T
        return self.cache[name]

    def in_link(self, owner: ET.Element, where: str, link: str) -> np.ndarray:
        """Placement in its link's frame of a link's visual, collision or inertial."""
        T, rel = self.rd.pose(owner, where)
        if rel in (None, link):
            return T
        return _rel(self(link, where), self(rel, f"<pose> of {where}") @ T)


def _select_model(root: ET.Element, model_name: str | None, source: str) -> ET.Element:
    candidates = list(root.findall("model"))
    for world in root.findall("world"):
        candidates.extend(world.findall("model"))
    names = [m.get("name", "") for m in candidates]
    if not candidates:
        worlds = root.findall("world")
        if worlds and any(w.find("include") is not None for w in worlds):
            raise ModelFormatError(
                f"{source}: the <world> only <include>s its models; read the model's own SDF "
                "file instead (this reader does not resolve <include>)"
            )
        raise ModelFormatError(f"{source}: no <model> in <sdf> or <world>; nothing to convert")
    if model_name is None:
        if len(candidates) > 1:
            raise ModelFormatError(
                f"{source}: {len(candidates)} models ({', '.join(names)}); pass model_name="
            )
        return candidates[0]
    for m, n in zip(candidates, names, strict=True):
        if n == model_name:
            return m
    raise ModelFormatError(f"{source}: no <model name={model_name!r}>; valid: {', '.join(names)}")


def _collect(rd: _Reader, elem: ET.Element) -> _Model:
    where_model = _desc(elem)
    for tag, instead in (
        ("model", "flatten the nested model's links and joints into this model"),
        ("include", "paste the included model's links and joints into this model"),
    ):
        sub = elem.find(tag)
        if sub is not None:
            raise rd.error(f"{_desc(sub)} in {where_model}", f"not supported; {instead}")
    links: dict[str, ET.Element] = {}
    joints: dict[str, _Joint] = {}
    frames: dict[str, ET.Element] = {}
    seen: dict[str, str] = {}

    def claim(name: str | None, sub: ET.Element) -> str:
        if not name:
            raise rd.error(f"<{sub.tag}> in {where_model}", "has no name attribute; give it a name")
        if name in ("world", "__model__") or (name.startswith("__") and name.endswith("__")):
            raise rd.error(_desc(sub), "this name is reserved by SDF; rename the element")
        if name in seen:
            raise rd.error(
                _desc(sub),
                f"the name {name!r} is already used by a {seen[name]}; "
                "names must be unique in a model",
            )
        seen[name] = f"<{sub.tag}>"
        return name

    for sub in elem:
        if sub.tag == "link":
            links[claim(sub.get("name"), sub)] = sub
        elif sub.tag == "frame":
            frames[claim(sub.get("name"), sub)] = sub
    for sub in elem.findall("joint"):
        name = claim(sub.get("name"), sub)
        jtype = (sub.get("type") or "").strip()
        if jtype not in _JOINT_TYPES:
            raise rd.error(
                _desc(sub),
                f"joint type {jtype!r} is not supported; valid: {', '.join(_JOINT_TYPES)}",
            )
        ends = []
        for tag in ("parent", "child"):
            e = sub.find(tag)
            if e is None or not (e.text or "").strip():
                raise rd.error(_desc(sub), f"has no <{tag}>; give the {tag} link's name")
            ends.append(e.text.strip())
        joints[name] = _Joint(name, jtype, ends[0], ends[1], sub, child_frame=ends[1])
    if not links:
        raise rd.error(where_model, "has no <link>; nothing to convert")
    return _Model(elem.get("name", "robot"), elem, links, joints, frames)


def _link_of(rd: _Reader, model: _Model, name: str, where: str, allow_world: bool) -> str:
    """The link that a joint end names: a link, or (SDF 1.8+) a frame attached to one."""
    seen = []
    cur = name
    while True:
        if cur == "world":
            if allow_world:
                return "world"
            raise rd.error(where, "the child cannot be world; swap parent and child")
        if cur in model.links:
            return cur
        if cur in seen:
            break
        seen.append(cur)
        if cur in model.frames:
            cur = model.frames[cur].get("attached_to") or "__model__"
        elif cur in model.joints:
            cur = model.joints[cur].child
        elif cur == "__model__":
            cur = _canonical(rd, model)
        else:
            break
    raise rd.error(
        where,
        f"{name!r} is not a link of {_desc(model.elem)}; valid: "
        + ", ".join(list(model.links)[:8])
        + (", ..." if len(model.links) > 8 else "")
        + (", world" if allow_world else ""),
    )


def _canonical(rd: _Reader, model: _Model) -> str:
    name = model.elem.get("canonical_link")
    if name:
        if name not in model.links:
            raise rd.error(_desc(model.elem), f"canonical_link={name!r} is not one of its links")
        return name
    return next(iter(model.links))


# ---------------------------------------------------------------------------------------------
# URDF assembly


class _Urdf:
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
        limit: tuple[float, float, float, float] | None = None,
        dynamics: tuple[float, float] | None = None,
    ) -> None:
        self.joint_names.add(name)
        j = ET.SubElement(self.robot, "joint", name=name, type=jtype)
        _origin(j, origin)
        ET.SubElement(j, "parent", link=parent)
        ET.SubElement(j, "child", link=child)
        if axis is not None:
            ET.SubElement(j, "axis", xyz=_vec(axis))
        if limit is not None:
            lo, hi, effort, velocity = limit
            attrs = {"effort": _num(effort), "velocity": _num(velocity)}
            if jtype != "continuous":
                attrs = {"lower": _num(lo), "upper": _num(hi), **attrs}
            ET.SubElement(j, "limit", **attrs)
        if dynamics is not None and any(dynamics):
            ET.SubElement(j, "dynamics", damping=_num(dynamics[0]), friction=_num(dynamics[1]))
        if jtype in ("revolute", "prismatic", "continuous"):
            self.dof_joints.append(name)


def _origin(parent: ET.Element, T: np.ndarray) -> None:
    ET.SubElement(parent, "origin", xyz=_vec(T[:3, 3]), rpy=_vec(_matrix_rpy(T[:3, :3])))


class _Converter:
    def __init__(
        self,
        path: Path,
        model_name: str | None,
        tree_joints: Sequence[str],
        package_dirs: Sequence[str | os.PathLike] = (),
        trust: bool = False,
    ):
        self.path = path
        self.source = path.name
        declared = [Path(p) for p in package_dirs]
        for var in _URI_ENV:
            declared.extend(Path(p) for p in os.environ.get(var, "").split(os.pathsep) if p)
        self.resources = ResourceRoots.of_model(path.resolve().parent, declared, trust=trust)
        root = read_xml_file(path, MAX_URDF_BYTES, "SDF file")
        if root.tag != "sdf":
            raise ModelFormatError(
                f"{self.source}: root element <{root.tag}>; an SDF file starts with "
                "<sdf version=...>"
            )
        self.rd = _Reader(self.source, _parse_version(root, self.source))
        self.model = _collect(self.rd, _select_model(root, model_name, self.source))
        self.notes: list[str] = []
        self.tree_joints = tuple(tree_joints)
        self.gimbals: list[str] = []
        self.unlimited: list[str] = []
        self.initial: list[str] = []
        self.springs: list[str] = []
        self.default_inertia: list[str] = []
        self.skipped: list[str] = []
        self.unresolved: list[str] = []
        self.inertias: list[tuple[str, float, np.ndarray]] = []  # (where, mass, inertia)

    # -- graph --------------------------------------------------------------------------------

    def resolve_ends(self) -> None:
        m, rd = self.model, self.rd
        for j in m.joints.values():
            where = f"<parent> of {_desc(j.elem)}"
            j.parent = _link_of(rd, m, j.parent, where, allow_world=True)
            j.child = _link_of(rd, m, j.child, f"<child> of {_desc(j.elem)}", allow_world=False)
            if j.parent == j.child:
                raise rd.error(_desc(j.elem), f"joins {j.child!r} to itself; give two links")

    def spanning_tree(self) -> tuple[str, list[_Joint], list[_Joint], list[str]]:
        """(root, tree joints in BFS order, loop joints in file order, floating links)."""
        m, rd = self.model, self.rd
        kinematic = [j for j in m.joints.values() if j.type != "gearbox"]
        parents_of: dict[str, list[_Joint]] = {n: [] for n in m.links}
        out_of: dict[str, list[_Joint]] = {n: [] for n in [*m.links, "world"]}
        for j in kinematic:
            parents_of[j.child].append(j)
            out_of[j.parent].append(j)
        preferred: dict[str, str] = {}
        for name in self.tree_joints:
            if name not in m.joints:
                raise ModelFormatError(
                    f"{self.source}: tree_joints names {name!r}, not a joint of {_desc(m.elem)}"
                )
            j = m.joints[name]
            if j.type == "gearbox":
                raise ModelFormatError(
                    f"{self.source}: tree_joints names gearbox joint {name!r}; gearboxes are "
                    "couplings, not tree joints; name a revolute, prismatic, ... joint"
                )
            if j.child in preferred:
                raise ModelFormatError(
                    f"{self.source}: tree_joints names {preferred[j.child]!r} and {name!r}, two "
                    f"parents of {j.child!r}; name one"
                )
            preferred[j.child] = name
        for link, js in parents_of.items():
            if not js and any(g.child == link for g in m.joints.values() if g.type == "gearbox"):
                g = next(g for g in m.joints.values() if g.type == "gearbox" and g.child == link)
                raise rd.error(
                    _desc(g.elem),
                    f"{link!r} is attached only through this gearbox; a gearbox couples two "
                    "joints, so also give the joint between gearbox_reference_body and "
                    f"{link!r} (as Cassie's '-op' joints)",
                )
        if any(j.parent == "world" for j in kinematic):
            root = "world"
        else:
            root, seen = _canonical(rd, m), set()
            while parents_of[root] and root not in seen:
                seen.add(root)
                up = parents_of[root][0].parent
                if up == "world":
                    break
                root = up
        visited = {root}
        tree: list[_Joint] = []
        floating: list[str] = []

        def grow(start: str) -> None:
            queue = deque([start])
            while queue:
                link = queue.popleft()
                for j in out_of[link]:
                    if j.child in visited:
                        continue
                    if preferred.get(j.child, j.name) != j.name:
                        continue
                    visited.add(j.child)
                    tree.append(j)
                    queue.append(j.child)

        grow(root)
        for link in m.links:
            if link not in visited and not parents_of[link]:
                visited.add(link)
                floating.append(link)
                grow(link)
        missing = [n for n in m.links if n not in visited]
        if missing:
            raise rd.error(
                _desc(m.elem),
                f"links {missing} cannot be reached from {root!r} along parent->child joints "
                "(a directed cycle, or tree_joints naming a joint whose parent is unreachable); "
                "give one of them a parent outside the cycle",
            )
        in_tree = {j.name for j in tree}
        loops = [j for j in kinematic if j.name not in in_tree]
        return root, tree, loops, floating

    # -- joint data ---------------------------------------------------------------------------

    def axis(self, j: _Joint, tag: str, X_joint: np.ndarray, P: _Placements) -> np.ndarray:
        """The unit axis in the joint frame."""
        where = _desc(j.elem)
        ax = j.elem.find(tag)
        if ax is None or ax.find("xyz") is None:
            raise self.rd.error(where, f"has no <{tag}><xyz>; a {j.type} joint needs its axis")
        xyz = ax.find("xyz")
        v = np.array(self.rd.floats(xyz, f"<{tag}><xyz> of {where}", 3, "3 numbers 'x y z'"))
        n = np.linalg.norm(v)
        if n < 1e-12:
            raise self.rd.error(f"<{tag}><xyz> of {where}", "is the zero vector; give a direction")
        v = v / n
        parent_model = self.rd.flag(ax, "use_parent_model_frame", f"<{tag}> of {where}")
        expressed = xyz.get("expressed_in")
        if parent_model and expressed:
            raise self.rd.error(
                f"<{tag}> of {where}", "has both use_parent_model_frame and expressed_in; keep one"
            )
        if expressed:
            R_frame = P(expressed, f"expressed_in of <{tag}><xyz> of {where}")[:3, :3]
        elif parent_model or (parent_model is None and self.rd.version < (1, 5)):
            R_frame = np.eye(3)
        else:
            return v
        return X_joint[:3, :3].T @ (R_frame @ v)

    def limits(self, j: _Joint, tag: str) -> tuple[tuple[float, float, float, float], bool]:
        """((lower, upper, effort, velocity), given) of an axis; SDF defaults where absent."""
        ax = j.elem.find(tag)
        lim = ax.find("limit") if ax is not None else None
        where = f"<{tag}><limit> of {_desc(j.elem)}"
        if lim is None:
            return (-_NO_LIMIT, _NO_LIMIT, _NO_LIMIT, _NO_LIMIT), False
        lo = self.rd.scalar(lim, "lower", where, -_NO_LIMIT)
        hi = self.rd.scalar(lim, "upper", where, _NO_LIMIT)
        effort = self.rd.scalar(lim, "effort", where, -1.0)
        velocity = self.rd.scalar(lim, "velocity", where, -1.0)
        problem = limits_problem(lo, hi)
        if problem:
            raise self.rd.error(where, problem)
        effort = _NO_LIMIT if effort < 0 else effort
        velocity = _NO_LIMIT if velocity < 0 else velocity
        return (lo, hi, effort, velocity), lo > -_NO_LIMIT or hi < _NO_LIMIT

    def dynamics(self, j: _Joint, tag: str) -> tuple[float, float]:
        ax = j.elem.find(tag)
        dyn = ax.find("dynamics") if ax is not None else None
        if dyn is None:
            return 0.0, 0.0
        where = f"<{tag}><dynamics> of {_desc(j.elem)}"
        damping = self.rd.scalar(dyn, "damping", where, 0.0)
        friction = self.rd.scalar(dyn, "friction", where, 0.0)
        stiffness = self.rd.scalar(dyn, "spring_stiffness", where, 0.0)
        if stiffness:
            self.springs.append(f"{j.name} ({stiffness:g})")
        return damping, friction

    # -- conversion ---------------------------------------------------------------------------

    def run(self) -> SdfConversion:
        m, rd = self.model, self.rd
        self.resolve_ends()
        root, tree, loop_joints, floating = self.spanning_tree()
        P = _Placements(rd, m, {n: j.child_frame for n, j in m.joints.items()})
        X = {n: P(n, _desc(e)) for n, e in m.links.items()}
        X["world"] = P("world", _desc(m.elem))
        XJ = {n: P(n, _desc(j.elem)) for n, j in m.joints.items()}
        taken = set(m.links) | set(m.joints) | set(m.frames) | {"world"}
        urdf = _Urdf(m.name, taken)
        self.urdf = urdf

        copies = {n: 0 for n in m.links}
        for j in loop_joints:
            if j.type not in ("ball", "fixed"):
                copies[j.child] += 1

        # links (file order; the root first)
        order = list(m.links)
        if root == "world":
            urdf.link("world")
        else:
            order = [root, *[n for n in order if n != root]]
        for name in order:
            self.emit_link(urdf, name, X[name], P, share=1 + copies[name], geometry=True)

        # tree joints, breadth-first
        for link in floating:
            base = "world" if root == "world" else root
            jn = urdf.fresh(f"{link}__floating")
            urdf.joint(jn, "floating", base, link, _rel(X[base], X[link]))
            self.notes.append(
                f"link {link!r} has no parent joint: it hangs from {base!r} by the floating "
                f"joint {jn!r} (7 coordinates, not in reference_q)"
            )
        for j in tree:
            self.emit_joint(urdf, j, j.parent, X[j.parent], XJ[j.name], j.child, X[j.child], P)

        # loops
        loops: list[tuple[str, str, str]] = []
        for j in loop_joints:
            a = urdf.fresh(f"{LOOP_FRAME_PREFIX}{j.name}_A")
            b = urdf.fresh(f"{LOOP_FRAME_PREFIX}{j.name}_B")
            if j.type == "ball":
                self.frame_link(urdf, a, j.parent, _rel(X[j.parent], XJ[j.name]))
                self.frame_link(urdf, b, j.child, _rel(X[j.child], XJ[j.name]))
                loops.append((a, b, "3d"))
                continue
            if j.type == "fixed":
                self.frame_link(urdf, a, j.parent, _rel(X[j.parent], X[j.child]))
                self.frame_link(urdf, b, j.child, _I4)
                loops.append((a, b, "6d"))
                continue
            copy = urdf.fresh(f"{j.child}_{j.name}")
            self.emit_link(
                urdf,
                copy,
                X[j.child],
                P,
                share=1 + copies[j.child],
                geometry=False,
                inertia_of=j.child,
            )
            self.emit_joint(urdf, j, j.parent, X[j.parent], XJ[j.name], copy, X[j.child], P)
            self.frame_link(urdf, a, copy, _I4)
            self.frame_link(urdf, b, j.child, _I4)
            loops.append((a, b, "6d"))

        self.check_inertias()
        couplings = self.gearboxes(tree, loop_joints, XJ, P)
        motors = self.transmissions(urdf)
        self.final_notes(m, copies)
        xml = _xml_text(urdf.robot)
        reference = {n: 0.0 for n in urdf.dof_joints}
        return SdfConversion(
            urdf_xml=xml,
            loops=tuple(loops),
            motors=motors,
            reference_q=reference,
            notes=tuple(self.notes),
            couplings=couplings,
            loop_joints=tuple(j.name for j in loop_joints),
            source=str(self.path),
            resources=self.resources,
        )

    def check_inertias(self) -> None:
        """Refuse the first physically impossible inertia (the rule of
        :func:`~rsrkit.core.io.urdf_values.inertia_problem`, up to the model's scale)."""
        scale = max((largest_moment(I) for _, _, I in self.inertias), default=0.0)
        for where, mass, I in self.inertias:
            problem = inertia_problem(mass, I, scale)
            if problem:
                raise self.rd.error(where, problem)

    def frame_link(self, urdf: _Urdf, name: str, parent: str, origin: np.ndarray) -> None:
        urdf.link(name)
        urdf.joint(urdf.fresh(f"{name}_joint"), "fixed", parent, name, origin)

    def emit_joint(
        self,
        urdf: _Urdf,
        j: _Joint,
        parent: str,
        X_parent: np.ndarray,
        X_joint: np.ndarray,
        child: str,
        X_child: np.ndarray,
        P: _Placements,
    ) -> None:
        """URDF joint(s) for SDF joint j from ``parent`` to ``child`` (child keeps its frame)."""
        if j.type == "fixed":
            urdf.joint(j.name, "fixed", parent, child, _rel(X_parent, X_child))
            return
        if j.type == "ball":
            steps = [
                (f"{j.name}__r{c}", "revolute", np.eye(3)[k], None, (0.0, 0.0))
                for k, c in enumerate("xyz")
            ]
            self.gimbals.append(j.name)
        elif j.type in ("universal", "revolute2"):
            steps = []
            for k, tag in enumerate(("axis", "axis2")):
                lim, given = self.limits(j, tag)
                steps.append(
                    (
                        f"{j.name}__axis{k + 1}",
                        "revolute",
                        self.axis(j, tag, X_joint, P),
                        lim,
                        self.dynamics(j, tag),
                    )
                )
        else:
            lim, given = self.limits(j, "axis")
            jtype = j.type
            if jtype == "continuous":
                lim = (-_NO_LIMIT, _NO_LIMIT, lim[2], lim[3])
            elif jtype == "revolute" and not given:
                self.unlimited.append(j.name)
            steps = [
                (j.name, jtype, self.axis(j, "axis", X_joint, P), lim, self.dynamics(j, "axis"))
            ]
            init = j.elem.find("axis/initial_position")
            if init is not None:
                self.initial.append(f"{j.name}={(init.text or '').strip()}")
        offset = _rel(X_child, X_joint)[:3, 3]
        direct = np.linalg.norm(offset) < _TOL or all(s[1] == "prismatic" for s in steps)
        prev, X_prev = parent, X_parent
        for k, (name, jtype, axis_j, lim, dyn) in enumerate(steps):
            last = k == len(steps) - 1
            if lim is None:
                lim = (-_NO_LIMIT, _NO_LIMIT, _NO_LIMIT, _NO_LIMIT)
            if last and direct:
                target, X_target = child, X_child
                axis = _rel(X_child, X_joint)[:3, :3] @ axis_j
            else:
                target = urdf.fresh(f"{name}__link" if not last else f"{j.name}__frame")
                urdf.link(target)
                X_target, axis = X_joint, axis_j
            urdf.joint(name, jtype, prev, target, _rel(X_prev, X_target), axis, lim, dyn)
            prev, X_prev = target, X_target
        if prev != child:
            urdf.joint(urdf.fresh(f"{j.name}__fixed"), "fixed", prev, child, _rel(X_prev, X_child))

    def emit_link(
        self,
        urdf: _Urdf,
        name: str,
        X_link: np.ndarray,
        P: _Placements,
        share: int,
        geometry: bool,
        inertia_of: str | None = None,
    ) -> None:
        src = self.model.links[inertia_of or name]
        out = urdf.link(name)
        where = _desc(src)
        inertial = src.find("inertial")
        if inertial is None:
            mass, I = 1.0, np.eye(3)
            T_i = _I4
            if geometry:
                self.default_inertia.append(name)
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
            T_i = P.in_link(inertial, f"<inertial> of {where}", src.get("name"))
            if inertia_of is None:
                self.inertias.append((f"<inertial> of {where}", mass, I))
        el = ET.SubElement(out, "inertial")
        _origin(el, T_i)
        ET.SubElement(el, "mass", value=_num(mass / share))
        I = I / share
        ET.SubElement(
            el,
            "inertia",
            ixx=_num(I[0, 0]),
            ixy=_num(I[0, 1]),
            ixz=_num(I[0, 2]),
            iyy=_num(I[1, 1]),
            iyz=_num(I[1, 2]),
            izz=_num(I[2, 2]),
        )
        if not geometry:
            return
        for kind in ("visual", "collision"):
            for k, g in enumerate(src.findall(kind)):
                self.emit_geometry(out, kind, g, k, X_link, P, src.get("name"))

    def emit_geometry(
        self,
        out: ET.Element,
        kind: str,
        g: ET.Element,
        k: int,
        X_link: np.ndarray,
        P: _Placements,
        link: str,
    ) -> None:
        where = f"<{kind} name='{g.get('name', k)}'> of <link name='{link}'>"
        geom = g.find("geometry")
        if geom is None or len(geom) == 0:
            raise self.rd.error(where, "has no <geometry>; give mesh, box, cylinder or sphere")
        shape = geom[0]
        made = ET.Element("geometry")
        if shape.tag == "mesh":
            uri = shape.find("uri")
            if uri is None or not (uri.text or "").strip():
                raise self.rd.error(f"<mesh> of {where}", "has no <uri>; give the mesh file")
            attrs = {"filename": self.resolve_uri(uri.text.strip(), where)}
            scale = shape.find("scale")
            if scale is not None:
                attrs["scale"] = _vec(self.rd.floats(scale, f"<scale> of {where}", 3, "3 numbers"))
            if shape.find("submesh") is not None:
                self.skipped.append(f"<submesh> of {where} (the whole mesh is used)")
            ET.SubElement(made, "mesh", **attrs)
        elif shape.tag == "box":
            size = shape.find("size")
            if size is None:
                raise self.rd.error(f"<box> of {where}", "has no <size>; give 'x y z'")
            ET.SubElement(
                made,
                "box",
                size=_vec(self.rd.floats(size, f"<size> of {where}", 3, "3 numbers 'x y z'")),
            )
        elif shape.tag == "cylinder":
            r = self.rd.scalar(shape, "radius", f"<cylinder> of {where}", None)
            h = self.rd.scalar(shape, "length", f"<cylinder> of {where}", None)
            if r is None or h is None:
                raise self.rd.error(f"<cylinder> of {where}", "needs <radius> and <length>")
            ET.SubElement(made, "cylinder", radius=_num(r), length=_num(h))
        elif shape.tag == "sphere":
            r = self.rd.scalar(shape, "radius", f"<sphere> of {where}", None)
            if r is None:
                raise self.rd.error(f"<sphere> of {where}", "needs <radius>")
            ET.SubElement(made, "sphere", radius=_num(r))
        else:
            self.skipped.append(f"<{shape.tag}> geometry of {where}")
            return
        el = ET.SubElement(out, kind, name=g.get("name") or f"{kind}_{k}")
        _origin(el, P.in_link(g, where, link))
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
                ET.SubElement(m, "color", rgba=_vec(color))

    def resolve_uri(self, uri: str, where: str) -> str:
        """The mesh file of ``uri``, found by the rules of the module docstring and checked
        by the resources rule; unresolved URIs are kept as written, with a note."""
        found = self._find_uri(uri, where)
        if found is None:
            return uri
        return str(self.resources.check(found, uri, f"{self.source}: {where}"))

    def _find_uri(self, uri: str, where: str) -> Path | None:
        base = self.path.resolve().parent
        if uri.startswith("file://"):
            return base / uri[len("file://") :]
        if uri.startswith("model://"):
            rest = uri[len("model://") :]
            name, _, tail = rest.partition("/")
            roots: list[Path] = []
            for var in _URI_ENV:
                roots.extend(Path(p) for p in os.environ.get(var, "").split(os.pathsep) if p)
            for root in roots:
                cand = root / name / tail
                if cand.is_file():
                    return cand
            for folder in [base, *base.parents]:
                if folder.name == name and (folder / tail).is_file():
                    return folder / tail
                if (folder / name / tail).is_file():
                    return folder / name / tail
            self.unresolved.append(f"{uri} ({where})")
            return None
        if "://" in uri:
            self.unresolved.append(f"{uri} ({where})")
            return None
        path = base / uri
        if not path.is_file():
            self.unresolved.append(f"{uri} -> {path.resolve()}, not found ({where})")
            return None
        return path

    def gearboxes(
        self, tree: list[_Joint], loops: list[_Joint], XJ: dict[str, np.ndarray], P: _Placements
    ) -> tuple[tuple[str, str, str, float], ...]:
        m = self.model
        joints_1dof = [j for j in [*tree, *loops] if j.type in ("revolute", "continuous")]
        out = []
        for g in (j for j in m.joints.values() if j.type == "gearbox"):
            where = _desc(g.elem)
            ref_e = g.elem.find("gearbox_reference_body")
            ref = (ref_e.text or "").strip() if ref_e is not None else ""
            ratio = self.rd.scalar(g.elem, "gearbox_ratio", where, 1.0)
            found = []
            for body, tag in ((g.parent, "axis"), (g.child, "axis2")):
                axis_model = XJ[g.name][:3, :3] @ self.axis(g, tag, XJ[g.name], P)
                hit = None
                for j in joints_1dof:
                    if {j.parent, j.child} != {ref, body}:
                        continue
                    a = XJ[j.name][:3, :3] @ self.axis(j, "axis", XJ[j.name], P)
                    c = float(a @ axis_model)
                    if abs(abs(c) - 1) < 1e-6:
                        sign = math.copysign(1.0, c) * (1.0 if j.parent == ref else -1.0)
                        hit = (j.name, sign)
                        break
                found.append(hit)
            if ref and all(found):
                (j_in, s_in), (j_out, s_out) = found
                factor = -ratio * s_in * s_out
                out.append((g.name, j_in, j_out, factor))
                self.notes.append(
                    f"gearbox {g.name!r} (ratio {ratio:g}, reference body {ref!r}) is a coupling, "
                    f"not a loop: left out of the URDF, kept as q[{j_out}] = {factor:g} * "
                    f"q[{j_in}] in couplings"
                )
            else:
                self.notes.append(
                    f"gearbox {g.name!r} left out of the URDF and not recorded: no revolute "
                    f"joint coaxial with it joins its reference body {ref!r} to "
                    f"{g.parent!r} and to {g.child!r}"
                )
        return tuple(out)

    def transmissions(self, urdf: _Urdf) -> tuple[str, ...]:
        motors = []
        for t in self.model.elem.iter("transmission"):
            for j in t.findall("joint"):
                name = j.get("name") or (j.text or "").strip()
                if name not in urdf.dof_joints:
                    raise self.rd.error(
                        _desc(t), f"drives {name!r}, not a one-dof joint of the converted model"
                    )
                if name not in motors:
                    motors.append(name)
        return tuple(motors)

    def final_notes(self, m: _Model, copies: dict[str, int]) -> None:
        n = self.notes
        if self.gimbals:
            n.append(
                f"ball joints in the tree {self.gimbals} are three revolute joints each "
                "(<joint>__rx, __ry, __rz about the joint frame's axes; gimbal lock at "
                "__ry = +-pi/2)"
            )
        shared = {k: v for k, v in copies.items() if v}
        if shared:
            n.append(
                "loop joints end on copies <child>_<joint> of their child, welded to it; the "
                f"child's inertia is shared between child and copies: {shared}"
            )
        if self.unlimited:
            n.append(
                f"revolute joints without <limit> keep SDF's default range +-1e16: {self.unlimited}"
            )
        if self.springs:
            n.append(f"joint springs have no URDF form and are left out: {', '.join(self.springs)}")
        if self.initial:
            n.append(
                "<initial_position> (a simulator start state) is not the reference pose and is "
                f"not used: {', '.join(self.initial)}"
            )
        if self.default_inertia:
            n.append(
                f"links without <inertial> get SDF's default (mass 1, unit inertia): "
                f"{self.default_inertia}"
            )
        if self.skipped:
            n.append(f"left out: {'; '.join(self.skipped)}")
        if self.unresolved:
            n.append(
                f"mesh URIs kept as written (not resolved to a file): {'; '.join(self.unresolved)}"
            )
        for tag in ("plugin", "sensor"):
            found = [e.get("name") or e.get("filename") or "?" for e in m.elem.iter(tag)]
            if found:
                n.append(f"<{tag}> elements ignored: {found}")
        static = m.elem.find("static")
        if static is not None and (static.text or "").strip().lower() in ("1", "true"):
            n.append("the model is <static> in SDF; its joints are converted as moving joints")


def read_sdf(
    path: str | os.PathLike,
    model_name: str | None = None,
    *,
    tree_joints: Sequence[str] = (),
    package_dirs: Sequence[str | os.PathLike] = (),
    trust: bool = False,
) -> SdfConversion:
    """Convert one SDF model to a URDF tree plus loops (module docstring for the rules).

    Args:
        path: the .sdf file.
        model_name: which ``<model>`` (top level or in a ``<world>``); needed when there are
            several.
        tree_joints: joints that must be the tree parent of their child (Pinocchio's
            ``parentGuidance``); by default the first parent joint met breadth-first.
        package_dirs: further folders meshes may come from.
        trust: accept mesh files anywhere (module docstring, "Mesh paths").

    Raises:
        ModelFormatError: malformed or unsupported SDF; the message names the element and
            what would be valid.
    """
    return _Converter(Path(path), model_name, tree_joints, package_dirs, trust).run()


def with_motors(conv: SdfConversion, motors: Sequence[str]) -> SdfConversion:
    """The same conversion with ``motors`` as its actuated joints (checked to be one-dof
    joints of the URDF), e.g. ``with_motors(read_sdf(cassie), CASSIE_MOTORS)``."""
    motors = tuple(motors)
    unknown = [m for m in motors if m not in conv.reference_q]
    if unknown:
        raise ModelFormatError(
            f"{conv.source or 'SDF conversion'}: motors {unknown} are not one-dof joints of the "
            f"converted URDF; valid: {', '.join(conv.reference_q)}"
        )
    if len(set(motors)) != len(motors):
        raise ModelFormatError(f"motors list a joint twice: {list(motors)}")
    return replace(conv, motors=motors)


def write_model_folder(conv: SdfConversion, folder: str | os.PathLike) -> Path:
    """Write ``folder/robot.urdf`` and ``folder/robot.yaml`` (closed_loop, type, name_mot).

    Each file is written to a temporary file in ``folder`` and moved into place with
    :func:`os.replace`, so a reader never sees a half-written file. Returns the folder.
    """
    out = Path(folder)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot create {out}: {exc.strerror}") from None
    for name, text in ((URDF_FILE, conv.written_urdf_xml()), (SIDECAR_FILE, conv.sidecar_yaml())):
        write_text(out / name, text)
    return out
