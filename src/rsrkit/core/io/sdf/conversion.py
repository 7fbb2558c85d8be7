"""SDF model to URDF tree plus loops: the conversion, step by step.

[`read_sdf`][] reads one ``<model>`` ([`reader`][]), grows its spanning tree
([`tree`][]), writes the tree as URDF ([`emit`][]), turns each loop joint into a loop
closure and reads the gearbox couplings and transmissions ([`couplings`][]).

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

Reference pose
--------------
SDF places every link at its ``<pose>`` and defines joint angles from there, so the SDF's
reference pose is all joint values zero, where every loop closes by construction (a loop
joint's two sides are both computed from the child's pose and the joint pose).
``reference_q`` is therefore all zeros. A model fixed to ``world`` gets a URDF root link
``world`` and is placed by its model ``<pose>``; otherwise the URDF root is the root link
and the model pose is not used.

Physically impossible values are refused (ModelFormatError naming the element), by the
rules of [`rsrkit.core.io.urdf_values`][]: a negative mass, an inertia tensor that is not
positive semi-definite, a lower limit above the upper one.
"""

from __future__ import annotations

import json
import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ...._atomic import OutputError, write_text
from ...._canonical import canonical_urdf
from ....errors import ModelFormatError
from ..formats import SIDECAR_FILE, URDF_FILE
from ..resources import ResourceRoots
from ..urdf_values import inertia_problem, largest_moment
from .couplings import gearbox_couplings, plugin_motors, silent_actuators, transmission_motors
from .emit import Emitter, UrdfTree, xml_text
from .frames import Placements
from .meshes import MeshPaths, mesh_roots
from .notes import ConversionNotes
from .reader import SdfReader, describe, read_model
from .rigid import I4, relative
from .tree import SpanningTree, resolve_ends, spanning_tree

__all__ = [
    "LOOP_FRAME_PREFIX",
    "SIDECAR_FILE",
    "URDF_FILE",
    "SdfConversion",
    "read_sdf",
    "with_motors",
    "write_model_folder",
]

#: Loop frames are URDF links named ``closedloop_<joint>_A`` / ``_B``.
LOOP_FRAME_PREFIX = "closedloop_"


@dataclass(frozen=True)
class SdfConversion:
    """An SDF model as a URDF tree plus the loops that the tree leaves open.

    Attributes:
        urdf_xml: the URDF text (links with inertials, visuals, collisions; the loop frames
            as fixed-joint links), every computed number as its exact double; the files
            hold [`written_urdf_xml`][].
        loops: ``(frame_a, frame_b, type)`` per loop joint, type ``'3d'`` or ``'6d'``;
            frame_a is on the loop joint's side.
        motors: actuated joints, from ``<transmission>`` elements and Gazebo's
            joint-actuating plugins (``JointPositionController``, ``JointController``,
            ``ApplyJointForce``, ``JointTrajectoryController``) if the SDF has any, else
            empty (see [`with_motors`][], ``rsrkit convert --motors``, and
            [`rsrkit.core.io.known_robots`][] for the motors of robots whose files name none).
        reference_q: joint name -> value [rad or m] of the SDF's reference pose, for every
            one-dof URDF joint (all zeros: SDF defines joint zero at the link poses; a
            ``continuous`` joint's value is its angle, stored by Pinocchio as cos, sin).
        notes: what was approximated, left out or assumed, one sentence each.
        couplings: ``(gearbox_joint, input_joint, output_joint, factor)`` per SDF gearbox
            whose two angles are carried by tree joints: ``q[output] = factor * q[input]``
            (recorded, not applied: the converted URDF and the loaded mechanism leave both
            joints free, as the notes say).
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
        """The robot.urdf text of the written folder: ``urdf_xml`` with every number
        in the canonical form of ``rsrkit._canonical`` (the same bytes on every CPU;
        each number within half a grid step of the computed one: 5e-12 of its group's
        scale for a length, 5e-13 rad for an angle)."""
        root = ET.fromstring(self.urdf_xml)
        canonical_urdf(root)
        return xml_text(root)

    def sidecar_yaml(self) -> str:
        """The robot.yaml text: closed_loop, type, name_mot (flow lists; JSON is YAML)."""
        return (
            "closed_loop: " + json.dumps([[a, b] for a, b, _ in self.loops]) + "\n"
            "type: " + json.dumps([t for _, _, t in self.loops]) + "\n"
            "name_mot: " + json.dumps(list(self.motors)) + "\n"
        )


def read_sdf(
    path: str | os.PathLike,
    model_name: str | None = None,
    *,
    tree_joints: Sequence[str] = (),
    package_dirs: Sequence[str | os.PathLike] = (),
    trust: bool = False,
) -> SdfConversion:
    """Convert one SDF model to a URDF tree plus loops (module docstrings for the rules).

    Args:
        path: the .sdf file.
        model_name: which ``<model>`` (top level or in a ``<world>``); needed when there are
            several.
        tree_joints: joints that must be the tree parent of their child (Pinocchio's
            ``parentGuidance``); by default the first parent joint met breadth-first.
        package_dirs: further folders meshes may come from.
        trust: accept mesh files anywhere ([`rsrkit.core.io.sdf.meshes`][]).

    Raises:
        ModelFormatError: malformed or unsupported SDF; the message names the element and
            what would be valid.
    """
    path = Path(path)
    resources = mesh_roots(path, package_dirs, trust)
    rd, m = read_model(path, model_name)
    m = resolve_ends(rd, m)
    spanning = spanning_tree(rd, m, tuple(tree_joints), path.name)
    P = Placements(rd, m, {n: j.child_frame for n, j in m.joints.items()})
    X = {n: P(n, describe(e)) for n, e in m.links.items()}
    X["world"] = P("world", describe(m.elem))
    XJ = {n: P(n, describe(j.elem)) for n, j in m.joints.items()}
    notes = ConversionNotes()
    emitter = Emitter(rd, m, notes, MeshPaths(path, resources, notes.unresolved))
    urdf, loops, copies = _emit(emitter, spanning, P, X, XJ)
    if rd.leading:
        notes.notes.append(
            "numbers followed by a mark are read as SDFormat reads them (the leading "
            f"number, the mark ignored): {'; '.join(rd.leading)}"
        )
    _check_inertias(rd, emitter.inertias)
    couplings = gearbox_couplings(rd, m, [*spanning.tree, *spanning.loops], XJ, P, notes.notes)
    motors = transmission_motors(rd, m, urdf.dof_joints)
    motors += tuple(j for j in plugin_motors(rd, m, urdf.dof_joints) if j not in motors)
    silent = silent_actuators(m)
    if silent:
        notes.notes.append(
            f"actuating plugins {list(silent)} name no joint (no <joint_name>): the file "
            "does not say which joints they drive (rsrkit convert --motors names them)"
        )
    return SdfConversion(
        urdf_xml=xml_text(urdf.robot),
        loops=tuple(loops),
        motors=motors,
        reference_q={n: 0.0 for n in urdf.dof_joints},
        notes=notes.sentences(m, copies),
        couplings=couplings,
        loop_joints=tuple(j.name for j in spanning.loops),
        source=str(path),
        resources=resources,
    )


def _emit(
    emitter: Emitter,
    spanning: SpanningTree,
    P: Placements,
    X: dict[str, np.ndarray],
    XJ: dict[str, np.ndarray],
) -> tuple[UrdfTree, list[tuple[str, str, str]], dict[str, int]]:
    """(URDF tree, loops, link -> number of copies): every link, the tree joints
    breadth-first, then each loop joint as a loop (module docstring, "Loop joints").

    Args:
        X, XJ: link and joint name -> its frame in the model frame at the reference pose.
    """
    m = emitter.model
    root, tree, loop_joints = spanning.root, spanning.tree, spanning.loops
    taken = set(m.links) | set(m.joints) | set(m.frames) | {"world"}
    urdf = UrdfTree(m.name, taken)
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
        emitter.emit_link(urdf, name, X[name], P, share=1 + copies[name], geometry=True)

    # tree joints, breadth-first
    for link in spanning.floating:
        base = "world" if root == "world" else root
        jn = urdf.fresh(f"{link}__floating")
        urdf.joint(jn, "floating", base, link, relative(X[base], X[link]))
        emitter.notes.notes.append(
            f"link {link!r} has no parent joint: it hangs from {base!r} by the floating "
            f"joint {jn!r} (7 coordinates, not in reference_q)"
        )
    for j in tree:
        emitter.emit_joint(urdf, j, j.parent, X[j.parent], XJ[j.name], j.child, X[j.child], P)

    # loops
    loops: list[tuple[str, str, str]] = []
    for j in loop_joints:
        a = urdf.fresh(f"{LOOP_FRAME_PREFIX}{j.name}_A")
        b = urdf.fresh(f"{LOOP_FRAME_PREFIX}{j.name}_B")
        if j.type == "ball":
            emitter.frame_link(urdf, a, j.parent, relative(X[j.parent], XJ[j.name]))
            emitter.frame_link(urdf, b, j.child, relative(X[j.child], XJ[j.name]))
            loops.append((a, b, "3d"))
            continue
        if j.type == "fixed":
            emitter.frame_link(urdf, a, j.parent, relative(X[j.parent], X[j.child]))
            emitter.frame_link(urdf, b, j.child, I4)
            loops.append((a, b, "6d"))
            continue
        copy = urdf.fresh(f"{j.child}_{j.name}")
        emitter.emit_link(
            urdf,
            copy,
            X[j.child],
            P,
            share=1 + copies[j.child],
            geometry=False,
            inertia_of=j.child,
        )
        emitter.emit_joint(urdf, j, j.parent, X[j.parent], XJ[j.name], copy, X[j.child], P)
        emitter.frame_link(urdf, a, copy, I4)
        emitter.frame_link(urdf, b, j.child, I4)
        loops.append((a, b, "6d"))

    return urdf, loops, copies


def _check_inertias(rd: SdfReader, inertias: list[tuple[str, float, np.ndarray]]) -> None:
    """Refuse the first physically impossible inertia (the rule of
    [`inertia_problem`][], up to the model's scale)."""
    scale = max((largest_moment(I) for _, _, I in inertias), default=0.0)
    for where, mass, I in inertias:
        problem = inertia_problem(mass, I, scale)
        if problem:
            raise rd.error(where, problem)


def with_motors(conv: SdfConversion, motors: Sequence[str]) -> SdfConversion:
    """The same conversion with ``motors`` as its actuated joints (checked to be one-dof
    joints of the URDF), e.g. ``with_motors(read_sdf(cassie), KNOWN_MOTORS["cassie"])``."""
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
    ``os.replace``, so a reader never sees a half-written file. Returns the folder.
    """
    out = Path(folder)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot create {out}: {exc.strerror}") from None
    for name, text in ((URDF_FILE, conv.written_urdf_xml()), (SIDECAR_FILE, conv.sidecar_yaml())):
        write_text(out / name, text)
    return out
