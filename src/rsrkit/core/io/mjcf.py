"""MuJoCo MJCF files (``.xml``) read as Mechanisms, by Pinocchio's own MJCF parser.

``pin.buildModelAndConstraintsFromMJCF`` builds the kinematic tree and the loop
constraints of the file's ``<equality>``: a ``connect`` is a point anchor (a 3d loop), a
``weld`` a frame anchor (a 6d loop). Two of its misreadings are mended here, each in one
named function: a joint ``pos`` given by a ``<default>`` class
([`_write_default_joint_pos`][]) and a connect's anchor read in body1's joint frame
instead of body1's frame ([`_connect_anchors`][]).

Each anchor's two placements become two frames of the model (``mjcf_connect<k>_a`` /
``_b``, ``mjcf_weld<k>_a`` / ``_b``, k counting each kind from 0 in Pinocchio's order), so
that the loops are named like every other loop of rsrkit. A joint's frame whose name is
also a body's is renamed ``<name>_joint`` (frame names are then unique; joint names are
unchanged).

What Pinocchio leaves out is read here from the XML (an equality of another kind, or an
inactive one, is refused: Pinocchio would drop the first and enforce the second):

- ``<equality><joint joint1 joint2 polycoef>``: ``joint1 = c0 + c1 joint2`` becomes a
  [`JointCoupling`][] (follower joint1, leader joint2). A polynomial with a nonzero
  quadratic or higher term or a joint equality without ``joint2`` (a joint fixed to a
  value) is refused, naming it. MuJoCo's polynomial is written about the joints'
  reference positions (``joint1 - ref1 = c0 + c1 (joint2 - ref2)``) and Pinocchio's
  coordinates are MuJoCo's ``qpos`` (checked against MuJoCo), so the coupling's offset
  is ``c0 + ref1 - c1 ref2`` (``ref`` in the compiler's angle unit, degrees by default);
  a ``ref`` set by a ``<default>`` class is not resolved here and is refused;
- ``<actuator>``: the joints the ``motor``, ``position``, ``velocity``, ``general`` (any
  actuator element with ``joint=``) drive are the motors, in the file's order (a driven
  ``joint1`` of a joint equality leads it: ``joint2 = (joint1 - c0) / c1``); an actuator
  on a tendon, site or body is refused (rsrkit's motors are joints).

Joint limits are MuJoCo's ([`_mujoco_limits`][]), and a limited ``ball``'s range, a cone
on its rotation angle that Pinocchio drops, is kept in the model's limits and checked
with the other joint limits ([`rsrkit.core.model.limits`][]).

The home search starts where MuJoCo places the model: its ``home`` keyframe, else its
qpos0 (every hinge and slide at its ``ref``) ([`_mujoco_home`][]), not at Pinocchio's
neutral configuration.

A body with several joints, which Pinocchio's parser makes one composite joint, is split
into a chain of one-dof joints named as the file names them ([`rsrkit.core.io.composite`][]):
they can then be motors and couplings, as MuJoCo's actuators and equalities make them.

Every mend finds its joint by its place in the tree, not by its name
([`rsrkit.core.io.mjcf_tree`][]): a joint without a ``name`` (Pinocchio's parser names it
``<body>Joint_<k>``) is mended like a named one, and a file whose joints Pinocchio's
model cannot be matched with is refused, naming the joint.

An ``<include>`` is read as MuJoCo reads it, as the text of its file
([`_inline_includes`][]): its actuators, equalities and assets are the model's, and
messages about them name the included file and its line. Files the model names
(``<include>``, meshes, textures, height fields, in included files too) are located by
the resources rule ([`rsrkit.core.io.resources`][]: inside the file's folder and
``package_dirs``, anywhere with ``trust``) before Pinocchio reads any of them, and the
meshes are held to the size limit of a model folder's.
"""

from __future__ import annotations

import contextlib
import copy as copy_module
import math
import os
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from lxml import etree

from ...errors import ModelFormatError
from ...limits import MAX_MODEL_MESH_BYTES, MAX_NV, MAX_URDF_BYTES
from ..loops import JointCoupling, LoopClosure, make_loop_closures
from ..mechanism import DEFAULT_TOLERANCE, Mechanism
from ..model.limits import set_ball_cone
from .composite import split_composites
from .loader import assemble, motor_actuation
from .mjcf_tree import (
    XML_BASE,
    MjcfJoint,
    class_values,
    composite_names,
    element_source,
    match_joints,
    mjcf_joints,
    with_classes,
)
from .resources import ResourceRoots
from .sidecar import JointValue
from .xml_input import read_xml_file

__all__ = ["composite_parts", "load_mjcf"]

#: Elements whose ``file`` attribute names a file, and the compiler folder it is relative to.
_FILE_ELEMENTS = {
    "mesh": "meshdir",
    "skin": "meshdir",
    "hfield": "assetdir",
    "texture": "texturedir",
}
#: The ``<compiler>`` attributes that name the files' folders.
_COMPILER_PATHS = ("meshdir", "texturedir", "assetdir")


def load_mjcf(
    path: str | os.PathLike,
    *,
    name: str | None = None,
    tolerance: float = DEFAULT_TOLERANCE,
    respect_limits: bool = True,
    trust: bool = False,
    package_dirs: Sequence[str | os.PathLike] = (),
) -> Mechanism:
    """Load an MJCF file with its equality loops, joint couplings and actuators.

    Args:
        path: the ``.xml`` file.
        name: the mechanism's name (default: the ``<mujoco model=...>`` name, else the
            file's stem).
        tolerance, respect_limits, trust, package_dirs: as ``rsrkit.load``.
    """
    path = Path(path)
    where = str(path)
    root = read_xml_file(path, MAX_URDF_BYTES, "MJCF file")
    if root.tag != "mujoco":
        raise ModelFormatError(
            f"{where}: the root element is <{root.tag}>, not <mujoco>; not an MJCF file"
        )
    roots = ResourceRoots.of_model(path.parent, package_dirs, trust=trust)
    # MuJoCo reads an <include> as the text of its file: every reader below (equalities,
    # couplings, actuators, files) must see the included elements, as MuJoCo does
    included = _inline_includes(root, roots, path.parent, where)
    _check_equalities(root, where)
    _check_numbers(root, where)
    _check_geoms(root, where)
    _check_files(root, roots, path.parent, where)
    # the file's joints in MuJoCo's order, each named as Pinocchio's parser names it: every
    # mend below finds its joint by its place in the tree, named or not
    joints = mjcf_joints(root, where, WORLD_BODY if _misread_worldbody(root) else "")
    # Pinocchio names the meshes' files relative to the path it is given: an absolute one,
    # so that they are found whatever the working folder is later
    with _readable_by_pinocchio(root, path, included) as readable:
        try:
            model, points, frames = pin.buildModelAndConstraintsFromMJCF(readable)
        except (RuntimeError, ValueError) as exc:
            raise ModelFormatError(f"{where}: Pinocchio cannot build the model: {exc}") from None
        if model.nv > MAX_NV:
            raise ModelFormatError(
                f"{where}: {model.nv} velocity coordinates, above the limit of {MAX_NV} "
                "(rsrkit.limits.MAX_NV)"
            )
        geometry = []
        for kind in (pin.GeometryType.VISUAL, pin.GeometryType.COLLISION):
            try:
                geometry.append(pin.buildGeomFromMJCF(model, readable, kind))
            except (RuntimeError, ValueError, OSError) as exc:
                raise ModelFormatError(f"{where}: cannot load the {kind} geometry: {exc}") from None
    # the files Pinocchio did read, by the rule every command applies (resources.py)
    roots.check_geometry(*geometry, where=where)
    model, joint_of = split_composites(model, geometry, composite_names(joints))
    matched = match_joints(joints, model, where)
    _mujoco_limits(root, model, matched, where)
    _mujoco_dof_dynamics(root, model, matched)
    _rename_joint_frames(model)
    points = _connect_anchors(root, model, points, joint_of, where)
    closures = _closures(model, points, frames, joint_of, where)
    written = _couplings(model, root, matched, where)
    motors, notes = _motors(root, where, written)
    couplings = _driven_leaders(written, motors, where)
    actuation = motor_actuation(model, motors, where)
    return assemble(
        model,
        (geometry[0], geometry[1]),
        closures,
        couplings,
        actuation,
        name=name or root.get("model") or path.stem,
        where=where,
        home=_mujoco_home(root, model, matched, where),
        source=path.parent,
        tolerance=tolerance,
        respect_limits=respect_limits,
        resources=roots,
        notes=notes,
    )


def composite_parts(path: str | os.PathLike) -> dict[str, list[str]]:
    """The joints of each body with several, by the name Pinocchio's parser gives the one
    composite joint it makes of them (``Composite_<first joint>``), in the file's order:
    each joint by its name, or the one Pinocchio's parser gives a joint without a name
    (``<body>Joint_<k>``, [`mjcf_joints`][rsrkit.core.io.mjcf_tree.mjcf_joints])."""
    where = str(path)
    root = read_xml_file(Path(path), MAX_URDF_BYTES, "MJCF file")
    return composite_names(mjcf_joints(root, where, WORLD_BODY if _misread_worldbody(root) else ""))


#: A body's pose attributes, and the value of each that leaves the body where its parent is.
_IDENTITY_POSE = {
    "pos": (0.0, 0.0, 0.0),
    "quat": (1.0, 0.0, 0.0, 0.0),
    "euler": (0.0, 0.0, 0.0),
    "xyaxes": (1.0, 0.0, 0.0, 0.0, 1.0, 0.0),
    "zaxis": (0.0, 0.0, 1.0),
}


#: The body that holds every top-level body of a ``<worldbody>`` in the copy Pinocchio reads.
WORLD_BODY = "rsrkit_worldbody"


def _misread_worldbody(root: etree._Element) -> bool:
    """Whether Pinocchio 4.1's MJCF parser would misplace the ``<worldbody>``: it reads
    only the first top-level body (a second one and its subtree are lost), and when that
    body has no joint it drops the body's pose (every frame would be off by it)."""
    bodies = [b for w in root.iterfind("worldbody") for b in w.iterfind("body")]
    if len(bodies) > 1:
        return True
    if not bodies or bodies[0].find("joint") is not None or bodies[0].find("freejoint") is not None:
        return False
    body = bodies[0]
    if body.get("axisangle") is not None:
        return True
    for key, identity in _IDENTITY_POSE.items():
        text = body.get(key)
        if text is None:
            continue
        try:
            values = tuple(float(v) for v in text.split())
        except ValueError:
            return True  # MuJoCo's own parser gives the real error; Pinocchio reads a copy
        if values != identity:
            return True
    return False


@contextlib.contextmanager
def _readable_by_pinocchio(root: etree._Element, path: Path, included: bool) -> Iterator[str]:
    """The MJCF file to hand Pinocchio: ``path`` itself, or a copy in a temporary folder
    with what Pinocchio 4.1's parser would misread written out (its limitations, worked
    around here only):

    - ``<include>``d files (``included``), which it reads only in part (an included
      ``<equality>``, or the asset of an included mesh, is not found), are inlined;

    - when it would misplace the ``<worldbody>`` ([`_misread_worldbody`][]), every
      top-level body sits in one jointless body at the origin ([`WORLD_BODY`][]):
      Pinocchio then drops only that identity pose and reads every original body with
      its pose;
    - a joint's ``pos`` that a ``<default>`` class sets, which Pinocchio ignores (the
      joint would turn about its body's origin: Menagerie's Robotiq 2F-85 followers,
      5.6 mm off at 0.3 rad), is written on the joint ([`_write_default_joint_pos`][]).

    ``root`` has its includes inlined ([`_inline_includes`][]); the copy names the
    compiler's asset folders by absolute paths, so that it finds what the original
    finds, and leaves out the marks of the included elements' files."""
    classes, misread = bool(_default_joint_pos(root)), _misread_worldbody(root)
    folder = path.resolve().parent
    copy = copy_module.deepcopy(root) if classes or misread or included else root
    changed = bool(classes and _write_default_joint_pos(copy)) or included
    if misread:
        _hold_worldbody(copy)
    if not (changed or misread):
        yield str(path.resolve())
        return
    compilers = list(copy.iterfind("compiler")) or [etree.SubElement(copy, "compiler")]
    asset = next((c.get("assetdir") for c in reversed(compilers) if c.get("assetdir")), "")
    for key in ("meshdir", "texturedir"):
        given = next((c.get(key) for c in reversed(compilers) if c.get(key)), None)
        for c in compilers:
            c.set(key, str(folder / (given if given is not None else asset)))
    for element in copy.iter():
        element.attrib.pop(XML_BASE, None)
    with tempfile.TemporaryDirectory(prefix="rsrkit-mjcf-") as tmp:
        target = Path(tmp) / path.name
        target.write_bytes(etree.tostring(copy))
        yield str(target)


def _hold_worldbody(root: etree._Element) -> None:
    """Every top-level body of each ``<worldbody>`` moved into one [`WORLD_BODY`][]."""
    for world in root.iterfind("worldbody"):
        bodies = list(world.iterfind("body"))
        if not bodies:
            continue
        holder = etree.Element("body", name=WORLD_BODY)
        bodies[0].addprevious(holder)
        for body in bodies:
            holder.append(body)


def _default_joint_pos(root: etree._Element) -> dict[str, str | None]:
    """The joint ``pos`` each ``<default>`` class of ``root`` gives, by class name (empty
    when none gives one)."""
    given = class_values(root, "pos")
    return given if any(given.values()) else {}


def _refs(
    root: etree._Element, joints: Sequence[tuple[MjcfJoint, int]], where: str
) -> dict[str, float]:
    """MuJoCo's qpos0 of every hinge and slide with a ``ref`` (its own or its class's), by
    joint name in the model (``joints``: [`match_joints`][rsrkit.core.io.mjcf_tree.match_joints])
    [rad or m]: a hinge's ``ref`` is in the compiler's angle unit."""
    degrees, given = _degrees(root), class_values(root, "ref")
    out = {}
    for joint, _ in joints:
        text = joint.value("ref", given)
        if text is None or joint.kind not in ("hinge", "slide"):
            continue
        try:
            value = float(text)
        except ValueError:
            raise ModelFormatError(
                f"{where}: joint {joint.name!r} has ref={text!r}, not a number"
            ) from None
        out[joint.name] = math.radians(value) if degrees and joint.kind == "hinge" else value
    return out


def _inline_includes(root: etree._Element, roots: ResourceRoots, folder: Path, where: str) -> bool:
    """Every ``<include>`` of ``root`` replaced by the children of the file it names, as
    MuJoCo reads it (a textual insertion, the path relative to the main file's
    ``folder``), nested ones too: each file located by the resources rule before it is
    read, at most [`MAX_INCLUDE_DEPTH`][] deep and [`MAX_URDF_BYTES`][] in all. Each
    inserted element carries its file in ``xml:base``, so that messages name it. Returns
    whether there was any."""
    total, depth = 0, 0
    while includes := list(root.iter("include")):
        for include in includes:
            line = f"{element_source(include, where)}: <include file={include.get('file')!r}>"
            if depth == MAX_INCLUDE_DEPTH:
                raise ModelFormatError(
                    f"{line}: includes nest deeper than {MAX_INCLUDE_DEPTH} files"
                )
            found = roots.locate(include.get("file") or "", line, base=folder)
            total += found.stat().st_size
            if total > MAX_URDF_BYTES:
                raise ModelFormatError(
                    f"{line}: the included files hold more than {MAX_URDF_BYTES} bytes "
                    "(rsrkit.limits.MAX_URDF_BYTES)"
                )
            child = read_xml_file(found, MAX_URDF_BYTES, "MJCF file")
            parent = include.getparent()
            at = parent.index(include)
            parent.remove(include)
            for k, element in enumerate(list(child)):  # moved out of child: a copy of its list
                if isinstance(element.tag, str):  # not a comment
                    element.set(XML_BASE, str(found))
                parent.insert(at + k, element)
        depth += 1
    return depth > 0


def _write_default_joint_pos(root: etree._Element) -> bool:
    """Write on every ``<joint>`` of the bodies without a ``pos`` of its own the one its
    ``<default>`` class gives, by MuJoCo's rule ([`with_classes`][]; a nested class
    inherits its parent's value); whether any was written."""
    given = _default_joint_pos(root)
    changed = False
    for joint, cls in with_classes(root):
        pos = given.get(cls)
        if joint.get("pos") is None and pos is not None:
            joint.set("pos", pos)
            changed = True
    return changed


#: The ``<geom>`` types Pinocchio 4.1's MJCF parser builds (it stops at ``hfield`` and
#: ``sdf`` with "geomType does not exist", naming neither the geom nor its type).
_GEOM_TYPES = ("plane", "sphere", "capsule", "ellipsoid", "cylinder", "box", "mesh")


def _check_geoms(root: etree._Element, where: str) -> None:
    """Refuse, naming it, a geom whose type (its own or its class's; ``sphere`` by
    default) Pinocchio's parser cannot build."""
    given = class_values(root, "type", "geom")
    for geom, cls in with_classes(root, "geom"):
        kind = geom.get("type", given.get(cls)) or "sphere"
        if kind not in _GEOM_TYPES:
            raise ModelFormatError(
                f"{element_source(geom, where)}: <geom type={kind!r}> cannot be read: Pinocchio's "
                f"MJCF parser builds {', '.join(_GEOM_TYPES)} geoms"
            )


#: Each joint of the file with its joint in the model, in MuJoCo's order
#: ([`match_joints`][rsrkit.core.io.mjcf_tree.match_joints]).
_Matched = Sequence[tuple[MjcfJoint, int]]


def _mujoco_home(
    root: etree._Element, model: pin.Model, joints: _Matched, where: str
) -> dict[str, JointValue]:
    """Where the home search starts, as MuJoCo places the model: the ``home`` keyframe's
    qpos (a file exported by rsrkit has one), else MuJoCo's qpos0 ([`_refs`][]), by
    joint name (``joints``, every joint of the file, named or not, each with its joint in
    ``model``): a ball's quaternion, which MuJoCo writes w x y z, in Pinocchio's order; a
    free joint's, which MuJoCo writes in the world, relative to the body's placement, as
    Pinocchio's are. Pinocchio's neutral configuration puts
    every joint at 0 instead, which for a file written at a closed pose with ``ref`` is
    another configuration, and the search could close in another assembly mode (rsrkit's
    own double-layer export did; a ball's keyframe rotation, ignored, let the search
    close a welded ball and hinge halfway between them)."""
    key = next((k for k in root.iterfind("keyframe/key") if k.get("name") == "home"), None)
    if key is None or key.get("qpos") is None:
        return dict(_refs(root, joints, where))
    try:
        qpos = [float(v) for v in key.get("qpos", "").split()]
    except ValueError:
        qpos = []
    coordinates = sum(joint.nq for joint, _ in joints)
    if len(qpos) != coordinates:
        raise ModelFormatError(
            f"{element_source(key, where)}: <key name='home'> has {len(qpos)} qpos values; "
            f"the model's joints have {coordinates} coordinates"
        )
    values: dict[str, JointValue] = {}
    at = 0
    for joint, j in joints:
        if joint.nq == 1:
            values[joint.name] = qpos[at]
        elif joint.kind in ("ball", "free"):
            pos = qpos[at : at + 3] if joint.kind == "free" else [0.0, 0.0, 0.0]
            w, x, y, z = qpos[at + joint.nq - 4 : at + joint.nq]
            norm = math.sqrt(w * w + x * x + y * y + z * z)  # MuJoCo normalises it too
            if norm > 0.0:
                rotation = pin.Quaternion(w / norm, x / norm, y / norm, z / norm)
                pose = pin.SE3(rotation.toRotationMatrix(), np.asarray(pos, dtype=float))
                if joint.kind == "free":  # MuJoCo's in the world, Pinocchio's from the body
                    pose = model.jointPlacements[j].actInv(pose)
                xyz_quat = pin.SE3ToXYZQUAT(pose)
                values[joint.name] = tuple(float(v) for v in xyz_quat[-joint.nq :])
        at += joint.nq
    return values


def _degrees(root: etree._Element) -> bool:
    """Whether the file's angles are in degrees (the last ``<compiler angle>``; MuJoCo's
    default is degree)."""
    angles = [c.get("angle") for c in root.iterfind("compiler") if c.get("angle")]
    return (angles[-1] if angles else "degree") != "radian"


def _mujoco_limits(root: etree._Element, model: pin.Model, joints: _Matched, where: str) -> None:
    """Give every hinge and slide joint of ``model`` (``joints``: each with its element,
    named or not) the limits MuJoCo gives it. Pinocchio 4.1's parser misreads three
    cases, worked around here only: a slide's ``range`` under ``angle="degree"`` is
    converted as if it were an angle (0.2 m became 0.0035 m), ``limited="false"`` keeps
    the range as limits, and a joint with a ``ref`` has its limits shifted by -ref (its q
    is MuJoCo's qpos, which the range bounds: Menagerie Cassie's knees were 0.785 rad
    off). MuJoCo's rule: ``limited`` true, or ``auto`` (the default) with a ``range``
    given, bounds the joint by the range (a hinge's in the compiler's angle unit);
    otherwise it is unbounded.

    A bounded ``ball`` joint's range ``"0 theta"`` is a cone, which Pinocchio 4.1 drops
    (its quaternion keeps the limits +-1.01 whatever the range): MuJoCo limits the angle
    of the ball's rotation to theta (in the compiler's angle unit), and so does rsrkit,
    through the model's limits ([`set_ball_cone`][rsrkit.core.model.limits.set_ball_cone],
    checked where every joint limit is: [`rsrkit.core.model.limits`][]). A first number
    other than 0 is refused (MuJoCo refuses it), as is a negative theta (no rotation
    would be within); a theta of pi or more limits nothing."""
    degrees = _degrees(root)
    ranges, limited = class_values(root, "range"), class_values(root, "limited")
    lower, upper = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    cones: list[tuple[int, float]] = []
    for joint, j in joints:
        if joint.kind not in ("hinge", "slide", "ball"):
            continue
        q = model.joints[j].idx_q
        flag = (joint.value("limited", limited) or "auto").strip().lower()
        text = joint.value("range", ranges)
        bounded = flag == "true" or (flag == "auto" and text is not None)
        if flag == "true" and text is None and joint.kind == "ball":
            cones.append((j, 0.0))  # MuJoCo's range defaults to 0 0: a ball held still
            continue
        if flag == "true" and text is None:  # MuJoCo's range then defaults to 0 0
            raise ModelFormatError(
                f"{where}: joint {joint.name!r} is limited but has no range (MuJoCo refuses "
                "it: range[0] should be smaller than range[1]); give its range"
            )
        try:
            values = [float(v) for v in text.split()] if bounded and text is not None else []
        except ValueError:
            raise ModelFormatError(
                f"{where}: joint {joint.name!r}: range {text!r} is not two numbers"
            ) from None
        if joint.kind == "ball":
            if len(values) == 2:
                cones.append((j, _ball_cone(joint.name, values, degrees, where)))
            continue
        if len(values) == 2:
            scale = math.pi / 180.0 if degrees and joint.kind == "hinge" else 1.0
            lower[q], upper[q] = values[0] * scale, values[1] * scale
        else:
            lower[q], upper[q] = -math.inf, math.inf
    model.lowerPositionLimit, model.upperPositionLimit = lower, upper
    for j, angle in cones:
        if angle < math.pi:  # a cone of pi or more holds every rotation
            set_ball_cone(model, j, angle)


def _ball_cone(name: str, values: Sequence[float], degrees: bool, where: str) -> float:
    """The cone angle [rad] of a bounded ball joint's ``range`` (``values``, two numbers),
    as MuJoCo reads it: ``"0 theta"``, theta in the compiler's angle unit."""
    if values[0] != 0.0:
        raise ModelFormatError(
            f"{where}: ball joint {name!r} has range {values[0]:g} {values[1]:g}; a ball's "
            "range is '0 theta' (MuJoCo refuses another first number)"
        )
    angle = math.radians(values[1]) if degrees else values[1]
    if angle < 0.0:
        raise ModelFormatError(
            f"{where}: ball joint {name!r} has range 0 {values[1]:g}: a negative cone angle, "
            "outside which every rotation lies"
        )
    return angle


def _mujoco_dof_dynamics(root: etree._Element, model: pin.Model, joints: _Matched) -> None:
    """Give every ball and free joint of ``model`` (``joints``: each with its element,
    named or not) the viscous damping and dry friction MuJoCo gives its three or six
    degrees of freedom. Pinocchio 4.1's parser reads their ``armature`` but leaves
    ``damping`` and ``frictionloss`` at 0 (Menagerie Cassie's two balls lost their
    damping="0.01"), worked around here only; the joint's own value, else its class's, as
    MuJoCo resolves it (_check_numbers made each one number; a ``<freejoint>`` has
    neither)."""
    damping, friction = model.damping.copy(), model.friction.copy()
    for values, attribute in ((damping, "damping"), (friction, "frictionloss")):
        given = class_values(root, attribute)
        for joint, j in joints:
            if (
                joint.kind in ("ball", "free")
                and (text := joint.value(attribute, given)) is not None
            ):
                v = model.joints[j].idx_v
                values[v : v + model.joints[j].nv] = float(text)
    model.damping, model.friction = damping, friction


#: The numeric attributes of the elements Pinocchio's parser reads, and how many numbers
#: each holds (a range: MuJoCo's sizes take 1 to 3). MuJoCo refuses any other count or a
#: word; Pinocchio 4.1 reads it without a word (a joint ``pos="a b c"`` loads).
_NUMBERS: dict[str, dict[str, tuple[int, int]]] = {
    "body": {
        "pos": (3, 3),
        "quat": (4, 4),
        "euler": (3, 3),
        "axisangle": (4, 4),
        "xyaxes": (6, 6),
        "zaxis": (3, 3),
    },
    "joint": {
        "pos": (3, 3),
        "axis": (3, 3),
        "range": (2, 2),
        "ref": (1, 1),
        "springref": (1, 1),
        "damping": (1, 1),
        "armature": (1, 1),
        "frictionloss": (1, 1),
        "stiffness": (1, 1),
    },
    "inertial": {
        "pos": (3, 3),
        "quat": (4, 4),
        "mass": (1, 1),
        "diaginertia": (3, 3),
        "fullinertia": (6, 6),
    },
    "site": {"pos": (3, 3), "quat": (4, 4), "euler": (3, 3)},
    "geom": {
        "pos": (3, 3),
        "quat": (4, 4),
        "euler": (3, 3),
        "size": (1, 3),
        "mass": (1, 1),
        "fromto": (6, 6),
    },
    "connect": {"anchor": (3, 3)},
    "weld": {"anchor": (3, 3), "relpose": (7, 7)},
}


def _check_numbers(root: etree._Element, where: str) -> None:
    """Refuse, naming the element and the value, a numeric attribute (``_NUMBERS``, in
    the bodies and in the ``<default>`` classes) that is not its count of finite numbers."""
    for tag, attributes in _NUMBERS.items():
        for element in root.iter(tag):
            for attr, (low, high) in attributes.items():
                text = element.get(attr)
                if text is None:
                    continue
                try:
                    values = [float(v) for v in text.split()]
                except ValueError:
                    values = []
                if not (low <= len(values) <= high and all(map(math.isfinite, values))):
                    count = f"{low}" if low == high else f"{low} to {high}"
                    raise ModelFormatError(
                        f"{element_source(element, where)}: <{tag} {attr}={text!r}> must hold "
                        f"{count} finite numbers"
                    )


#: The ``<equality>`` elements read: loops (by Pinocchio) and couplings (here).
_EQUALITIES = ("connect", "weld", "joint")


def _check_equalities(root: etree._Element, where: str) -> None:
    """Refuse what Pinocchio's parser would drop or misread: an equality of another kind
    (tendon, flex, distance) would be lost, an inactive one would still be a loop."""
    for section in root.iterfind("equality"):
        for element in section:
            line = f"{element_source(element, where)}: <equality><{element.tag}>"
            if element.tag not in _EQUALITIES:
                raise ModelFormatError(
                    f"{line} is not read; rsrkit reads {', '.join(_EQUALITIES)} equalities"
                )
            if element.get("active", "true").strip().lower() == "false":
                raise ModelFormatError(
                    f"{line} is inactive (active=false), but would be read as a constraint; "
                    "remove it or make it active"
                )


#: How deep ``<include>`` files may nest.
MAX_INCLUDE_DEPTH = 8


def _check_files(root: etree._Element, roots: ResourceRoots, folder: Path, where: str) -> int:
    """Every file the MJCF names (its includes inlined) lies where the resources rule
    allows (Pinocchio reads them itself, so they are checked first), and its meshes add
    up to at most [`MAX_MODEL_MESH_BYTES`][rsrkit.limits.MAX_MODEL_MESH_BYTES]; returns
    their bytes. Paths are relative to the main file's folder and the compiler's
    ``meshdir`` / ``texturedir`` / ``assetdir``, a file's own folders dropped under
    ``strippath="true"``, as MuJoCo and Pinocchio resolve them. Several ``<compiler>``
    elements that set these differently are refused: Pinocchio 4.1 reads the first one,
    MuJoCo merges them, so the two would read different files."""
    dirs: dict[str, str] = {}
    for compiler in root.iterfind("compiler"):
        for key in (*_COMPILER_PATHS, "strippath"):
            value = compiler.get(key)
            if value is not None and dirs.setdefault(key, value) != value:
                raise ModelFormatError(
                    f"{element_source(compiler, where)}: <compiler {key}={value!r}> after "
                    f"{key}={dirs[key]!r}: Pinocchio reads the first <compiler>, MuJoCo the "
                    f"last setting, so they would read different files; give {key} once"
                )
    strip = dirs.get("strippath", "false").strip().lower() == "true"
    total = 0
    for element in root.iter(*_FILE_ELEMENTS):
        file = element.get("file")
        if file is None:
            continue
        if strip:  # MuJoCo's and Pinocchio's strippath: the file's name only
            file = file.replace("\\", "/").rsplit("/", 1)[-1]
        key = _FILE_ELEMENTS[element.tag]
        sub = dirs.get(key, dirs.get("assetdir", ""))
        line = f"{element_source(element, where)}: <{element.tag} file={file!r}>"
        found = roots.locate(file, line, base=folder / sub)
        if element.tag == "mesh":
            total += found.stat().st_size
        if total > MAX_MODEL_MESH_BYTES:
            raise ModelFormatError(
                f"{line}: the model's meshes hold more than {MAX_MODEL_MESH_BYTES} bytes "
                "(rsrkit.limits.MAX_MODEL_MESH_BYTES)"
            )
    return total


class _Anchor(NamedTuple):
    """The two ends of an equality: joint ids (of the parser's model) and placements."""

    joint1_id: int
    joint1_placement: pin.SE3
    joint2_id: int
    joint2_placement: pin.SE3


def _connect_anchors(
    root: etree._Element, model: pin.Model, points, joint_of: Sequence[int], where: str
) -> list[_Anchor]:
    """The ``<connect body1 anchor>`` equalities where MuJoCo puts them. Pinocchio 4.1
    places the anchor in body1's joint frame, where MuJoCo places it in body1's own
    frame: they differ when the joint has a ``pos`` or body1 has no joint of its own (a
    body welded to its parent, offset and turned). Here the first end is body1's frame
    times the anchor, and the second is moved with it by the relative placement of the
    two joints at which Pinocchio closed the loop (its reference configuration). Each of
    Pinocchio's anchors is matched to its element by the two joints and the anchor it
    read (Pinocchio does not keep the file's order); a site-form connect is Pinocchio's.
    Worked around here only."""
    connects = [c for eq in root.iterfind("equality") for c in eq.iterfind("connect")]
    if len(connects) != len(points):
        raise ModelFormatError(
            f"{where}: {len(connects)} <connect> equalities in the file, {len(points)} read "
            "by Pinocchio's MJCF parser"
        )
    by_ends: dict[tuple[int, int], list[tuple[np.ndarray, pin.SE3]]] = {}
    for element in connects:
        bodies = (element.get("body1"), element.get("body2"))
        if None in bodies:
            continue  # a site-form connect: Pinocchio's anchors
        frames = [model.frames[model.getFrameId(b, pin.FrameType.BODY)] for b in bodies]
        anchor = np.array([float(v) for v in element.get("anchor", "0 0 0").split()])  # checked
        key = (frames[0].parentJoint, frames[1].parentJoint)
        by_ends.setdefault(key, []).append((anchor, frames[0].placement))
    out = []
    for point in points:
        first, second = point.joint1_placement, point.joint2_placement
        key = (joint_of[point.joint1_id], joint_of[point.joint2_id])
        match = [
            body
            for anchor, body in by_ends.get(key, ())
            if np.allclose(anchor, first.translation, rtol=0.0, atol=1e-12)
        ]
        if len(match) == 1:
            corrected = match[0] * pin.SE3(np.eye(3), first.translation)
            second = second * first.inverse() * corrected
            first = corrected
        elif key in by_ends:
            raise ModelFormatError(
                f"{where}: {len(match)} <connect> elements match the equality Pinocchio read "
                f"between joints {model.names[key[0]]!r} and {model.names[key[1]]!r}"
            )
        out.append(_Anchor(point.joint1_id, first, point.joint2_id, second))
    return out


def _closures(
    model: pin.Model, points, frames, joint_of: Sequence[int], where: str
) -> tuple[LoopClosure, ...]:
    """The anchors as named frames of ``model`` (added to it) and their LoopClosures
    (``joint_of``: the joint of ``model`` of each joint id the anchors name)."""
    pairs, types = [], []
    for kind, anchors, loop in (("connect", points, "3d"), ("weld", frames, "6d")):
        for k, anchor in enumerate(anchors):
            names = (f"mjcf_{kind}{k}_a", f"mjcf_{kind}{k}_b")
            ends = (
                (joint_of[anchor.joint1_id], anchor.joint1_placement),
                (joint_of[anchor.joint2_id], anchor.joint2_placement),
            )
            for frame, (joint, placement) in zip(names, ends, strict=True):
                parent = _joint_frame(model, joint)
                model.addFrame(
                    pin.Frame(frame, joint, parent, placement.copy(), pin.FrameType.OP_FRAME)
                )
            pairs.append(names)
            types.append(loop)
    return make_loop_closures(model, pairs, types, where)


def _rename_joint_frames(model: pin.Model) -> None:
    """MJCF bodies and joints often share names (Menagerie's Cassie: body and joint
    ``left-knee``), and Pinocchio gives both a frame: the joint's frame is renamed
    ``<name>_joint`` so that every frame name is one frame (joints keep their names)."""
    counts: dict[str, int] = {}
    for frame in model.frames:
        counts[frame.name] = counts.get(frame.name, 0) + 1
    for i, frame in enumerate(model.frames):
        if frame.type == pin.FrameType.JOINT and counts[frame.name] > 1:
            frame.name = f"{frame.name}_joint"
            model.frames[i] = frame


def _joint_frame(model: pin.Model, joint: int) -> int:
    """The id of the frame of joint ``joint`` (the universe's: 0)."""
    for i, frame in enumerate(model.frames):
        if joint and frame.type == pin.FrameType.JOINT and frame.parentJoint == joint:
            return i
    return 0


def _joint_of(model: pin.Model, name: str, line: str):
    if not model.existJointName(name):
        raise ModelFormatError(f"{line}: {name!r} is not a joint of the model")
    joint = model.joints[model.getJointId(name)]
    if joint.nq != 1 or joint.nv != 1:
        raise ModelFormatError(
            f"{line}: joint {name!r} is a {joint.shortname()} joint; a coupling needs a hinge "
            "or slide joint"
        )
    return joint


def _couplings(
    model: pin.Model, root: etree._Element, joints: _Matched, where: str
) -> tuple[JointCoupling, ...]:
    refs = _refs(root, joints, where)
    default_ref = [j for d in root.iter("default") for j in d.iterfind("joint") if j.get("ref")]
    out = []
    for element in root.iterfind("equality/joint"):
        line = f"{element_source(element, where)}: <equality><joint>"
        follower, leader = element.get("joint1"), element.get("joint2")
        if follower is None:
            raise ModelFormatError(f"{line} has no joint1")
        if leader is None:
            raise ModelFormatError(
                f"{line} fixes {follower!r} to a value (no joint2); rsrkit couples two joints"
            )
        text = element.get("polycoef", "0 1 0 0 0")
        try:
            coef = [float(c) for c in text.split()]
        except ValueError:
            raise ModelFormatError(f"{line}: polycoef {text!r} is not a list of numbers") from None
        if len(coef) > 5 or any(c != 0.0 for c in coef[2:]):
            raise ModelFormatError(
                f"{line}: polycoef {text!r} is not linear; rsrkit couples joints by "
                "joint1 = c0 + c1 joint2 (polycoef 'c0 c1 0 0 0')"
            )
        if default_ref:
            raise ModelFormatError(
                f"{line}: a <default> class sets a joint ref "
                f"({element_source(default_ref[0], where)}), which the coupling's offset would "
                "need; "
                "write ref on the joints themselves"
            )
        coef += [0.0, 1.0][len(coef) :]
        ref1, ref2 = (refs.get(name, 0.0) for name in (follower, leader))
        f, lead = _joint_of(model, follower, line), _joint_of(model, leader, line)
        out.append(
            JointCoupling(
                follower=follower,
                leader=leader,
                multiplier=coef[1],
                offset=coef[0] + ref1 - coef[1] * ref2,
                follower_q=f.idx_q,
                follower_v=f.idx_v,
                leader_q=lead.idx_q,
                leader_v=lead.idx_v,
            )
        )
    return tuple(out)


def _driven_leaders(
    couplings: tuple[JointCoupling, ...], motors: Sequence[str], where: str
) -> tuple[JointCoupling, ...]:
    """The couplings with every driven joint as the leader: MuJoCo lets an actuator drive
    ``joint1`` of a joint equality (a gripper's second finger follows the driven one,
    whichever side of the equality it is written on); rsrkit's motors lead their
    couplings, so ``joint1 = c0 + c1 joint2`` is read as ``joint2 = (joint1 - c0) / c1``
    there, the same constraint. Refused: both joints driven, a zero ``c1``, or a joint
    that would then follow two others."""
    driven = set(motors)
    out = []
    for c in couplings:
        if c.follower not in driven:
            out.append(c)
            continue
        pair = f"<equality><joint joint1={c.follower!r} joint2={c.leader!r}>"
        if c.leader in driven:
            raise ModelFormatError(
                f"{where}: {pair} couples two joints that actuators both drive; a joint "
                "cannot be driven and coupled"
            )
        if c.multiplier == 0.0:
            raise ModelFormatError(
                f"{where}: {pair} fixes the driven joint {c.follower!r} (polycoef c1 = 0)"
            )
        out.append(
            JointCoupling(
                follower=c.leader,
                leader=c.follower,
                multiplier=1.0 / c.multiplier,
                offset=-c.offset / c.multiplier,
                follower_q=c.leader_q,
                follower_v=c.leader_v,
                leader_q=c.follower_q,
                leader_v=c.follower_v,
            )
        )
    followers = [c.follower for c in out]
    twice = sorted({f for f in followers if followers.count(f) > 1})
    if twice:
        raise ModelFormatError(
            f"{where}: joint equalities make {twice[0]!r} follow two joints (once the driven "
            "joints lead their couplings); rsrkit couples a joint to one leader"
        )
    return tuple(out)


def _motors(
    root: etree._Element, where: str, couplings: Sequence[JointCoupling] = ()
) -> tuple[list[str], tuple[str, ...]]:
    """The joints of the ``<actuator>`` elements, in the file's order (each once), and the
    note naming those left out. An actuator on a fixed tendon drives the one joint of the
    tendon that the others follow ([`_tendon_joint`][]); one that MuJoCo drives through a
    spatial tendon, a site or a body moves no joint of its own: rsrkit's motors are
    joints, so it is left out, and the robot loads with its joint motors (its kinematics,
    loops and couplings are the file's; those freedoms are passive)."""
    motors: list[str] = []
    left_out: list[str] = []
    for section in root.iterfind("actuator"):
        for element in section:
            joint = element.get("joint") or element.get("jointinparent")
            if joint is None and element.get("tendon"):
                name = element.get("tendon")
                if any(t.get("name") == name for t in root.iterfind("tendon/spatial")):
                    left_out.append(f"<{element.tag}> on spatial tendon {name!r}")
                    continue
                joint = _tendon_joint(root, element, couplings, where)
            if joint is None:
                target = next(
                    (f"{k} {element.get(k)!r}" for k in ("site", "body") if element.get(k)),
                    None,
                )
                if target is None:
                    raise ModelFormatError(
                        f"{element_source(element, where)}: <actuator><{element.tag}> "
                        "drives nothing (no joint, tendon, site or body)"
                    )
                left_out.append(f"<{element.tag}> on {target}")
                continue
            if joint not in motors:
                motors.append(joint)
    if not left_out:
        return motors, ()
    shown = ", ".join(left_out[:4]) + (
        f" and {len(left_out) - 4} more" if len(left_out) > 4 else ""
    )
    note = (
        f"{where}: {len(left_out)} actuator(s) drive no joint ({shown}): rsrkit's motors are "
        f"joints, so they are left out; the motors are the {len(motors)} joint actuator(s)"
    )
    return motors, (note,)


def _tendon_joint(
    root: etree._Element, actuator: etree._Element, couplings: Sequence[JointCoupling], where: str
) -> str:
    """The joint an actuator on a ``<fixed>`` tendon drives: the tendon's one joint that
    every other joint of it follows by joint equalities, directly (a gripper's ``split``
    tendon over two coupled fingers) or through a chain of them (Stretch 3's telescopic
    arm: l0 = l1, l1 = l2, l2 = l3). Its length is then an affine function of that
    joint's value, and the motor is the joint (its value [rad or m], not the tendon's
    length). Anything else (a spatial tendon, joints the equalities leave independent)
    is refused."""
    name = actuator.get("tendon")
    line = f"{element_source(actuator, where)}: <actuator><{actuator.tag}> drives tendon {name!r}"
    fixed = next((t for t in root.iterfind("tendon/fixed") if t.get("name") == name), None)
    if fixed is None:
        raise ModelFormatError(f"{line}, which is not a tendon of the file")
    joints = [j.get("joint") for j in fixed.iterfind("joint")]
    follows = {c.follower: c.leader for c in couplings} | {c.leader: c.follower for c in couplings}
    led = [j for j in joints if all(k == j or follows.get(k) == j for k in joints)]
    if len(led) > 1:  # two joints coupled both ways round: the one the file writes as joint2
        followers = {c.follower for c in couplings}
        led = [j for j in led if j not in followers]
    if len(led) != 1:
        led = _chain_leader(joints, couplings)
    if len(led) != 1:
        raise ModelFormatError(
            f"{line}, whose joints {joints} are not all coupled to one of them by joint "
            "equalities; rsrkit's motors are joints"
        )
    return str(led[0])


def _chain_leader(joints: Sequence[str], couplings: Sequence[JointCoupling]) -> list[str]:
    """[the joint of ``joints`` that each of them follows through a chain of couplings
    (follower -> leader, to a joint that follows none)], or [] when they do not all lead
    back to one of them."""
    leader = {c.follower: c.leader for c in couplings}
    roots = set()
    for joint in joints:
        seen = {joint}
        while joint in leader:
            joint = leader[joint]
            if joint in seen:  # couplings in a cycle: no joint leads
                return []
            seen.add(joint)
        roots.add(joint)
    return list(roots) if len(roots) == 1 and roots <= set(joints) else []
