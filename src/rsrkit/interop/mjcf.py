"""MuJoCo (MJCF) export of any loaded closed-loop robot.

The MJCF is written from the loaded [`Mechanism`][] (its
Pinocchio tree, geometry, loops, couplings and motors), with ``xml.etree.ElementTree``:

- one MuJoCo body per Pinocchio joint, named after the joint's child link, with the joint's
  inertia (``model.inertias``: fixed links already merged in) and its geometry; the root link
  is a body without a joint (welded to the world). Every body is written in the closed home
  configuration, each joint carrying its home value as ``ref`` ([`mjcf_joints`][]), so
  MuJoCo's ``qpos0`` is the closed home and a joint's qpos means what Pinocchio's value means;
- Pinocchio frames that are not bodies (the loop frames, end effectors) become sites;
- each ``3d`` loop is ``<equality><connect body1 body2 anchor>`` (anchor: frame A in body1;
  MuJoCo places body2's point from ``qpos0``, where the loops are closed); each ``6d`` loop is
  ``<weld>`` with ``relpose`` = the pose of body2 in body1 when frames A and B coincide and
  ``anchor`` = body2's origin (MuJoCo 4.1's engine takes relpose's position as the body1
  point that meets body2's anchor, whatever the anchor, so only a zero anchor gives the
  documented meaning; for a weld any point will do);
- each coupling ``follower = m leader + offset`` is ``<equality><joint joint1=follower
  joint2=leader polycoef="a0 m 0 0 0">``: MuJoCo's polynomial acts on deviations from
  qpos0, y - y0 = a0 + a1 (x - x0), hence a0 = m x0 + offset - y0, which is 0 because the
  written follower value is m x0 + offset;
- each joint's ``damping`` is the robot's own viscous damping (``model.damping``) plus a
  numerical aid that makes the motion die out ([`mjcf_servos`][], [`MjcfSettings`][]);
- each motor is a ``<position>`` actuator (ctrl = target [rad or m]) with gains from the
  inertia it drives ([`mjcf_servos`][]), ``ctrlrange`` from its limits and ``forcerange``
  from the URDF effort;
- joint limits are written when the mechanism respects them (a robot loaded with
  ``respect_limits=False`` closes outside them, where MuJoCo would push it back);
- the visual geometry is written as MuJoCo Menagerie writes it (group 2, no contacts), the
  collision geometry (URDF ``<collision>``, Pinocchio's collision model) as collision
  geoms (group 3, ``contype = conaffinity = 1``), both with their meshes;
- meshes are copied into a folder beside the XML, or referenced ([`mjcf_meshes`][]): a
  copy goes into ``<stem>_meshes/v<hash>/``, a subfolder named after its files' bytes, so
  that a new export never changes the files an existing XML reads ([`write_export`][]);
- bodies whose inertia MuJoCo refuses (no mass, a point mass) get MuJoCo's
  ``boundmass``/``boundinertia``, with a note naming them ([`mjcf_inertia`][]).

[`write_mjcf`][] and [`write_export`][] write the file only once MuJoCo has compiled it,
stepped it from home and held its loops ([`check_export`][], [`mjcf_validation`][]).

The text is written with ElementTree, not with MuJoCo's ``MjSpec.to_xml``: MuJoCo 4.2's
writer keeps 6 significant digits (a body at x = 0.123456789012 m is written 0.123457,
2e-7 m off), far above the 1e-9 m to which MuJoCo's settled poses meet rsrkit's; MjSpec
compiles the finished text for the check.

Contacts are off by default (``<option><flag contact="disable"/>``; the collision geoms
are written all the same, for a scene that enables them): the links of a closed chain
touch at their joints by construction. The keyframe ``home`` holds qpos0 and the home
motor targets. Numbers are in rsrkit's canonical form (``rsrkit._canonical``: lengths
to 12 significant digits, joint values on a 1e-12 grid, quaternions on 1e-13), so the same
mechanism gives the same bytes on every CPU.
"""

from __future__ import annotations

import contextlib
import math
import os
import shutil
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from .._atomic import OutputError, atomic_folder, folder_lock, is_temporary, write_text
from .._canonical import canonical_xml
from .._validate import listed
from ..core.io.folder import FolderNotReplaceable
from ..core.io.resources import is_mesh, resources_of
from ..core.mechanism import Mechanism
from ..core.model.limits import ball_cone
from ..errors import ModelFormatError, ParameterError
from ..rsr.layout import stack_names
from ..rsr.parameters import StackDesign
from .mjcf_inertia import BOUND_FRACTION, inertia_bounds, unusable, violates_triangle
from .mjcf_joints import FLOATING_BALL, FLOATING_SLIDES, JointMap, joint_maps, qpos_values
from .mjcf_meshes import (
    MESH_FORMATS,
    MESH_MODES,
    MeshAsset,
    MeshPlan,
    copy_meshes,
    mesh_version,
    plan_meshes,
)
from .mjcf_servos import ServoGains, joint_damping, servo_gains
from .mjcf_validation import ExportCheck, check_mjcf

__all__ = [
    "PLATFORM_BALL",
    "PLATFORM_SLIDES",
    "MjcfExport",
    "MjcfSettings",
    "check_export",
    "export_mjcf",
    "joint_layout",
    "mesh_folder",
    "mjcf_tree",
    "mjcf_xml",
    "motor_joints",
    "write_export",
    "write_mjcf",
]

#: Suffixes of the four joints that float a platform (any free-flyer below another body).
PLATFORM_SLIDES = FLOATING_SLIDES
PLATFORM_BALL = FLOATING_BALL


@dataclass(frozen=True)
class MjcfSettings:
    """Simulation settings written into the MJCF.

    With gravity off the settled pose under the position servos is the kinematic one;
    with gravity on the motors sag by (T^T g(q))_i / kp_i and MuJoCo's soft constraints
    stretch a little (docs/mujoco_agreement.md has the figures per robot).

    Attributes:
        gravity: write the model's gravity (Pinocchio's, -9.81 m/s^2 along z); False writes
            zero gravity, the scene in which the settled pose is purely kinematic.
        timestep: integration step [s] (implicitfast integrator).
        servo_frequency: natural frequency of every motor's position servo about the
            inertia it drives [rad/s]; at most 0.5 / timestep.
        servo_damping_ratio: damping ratio of the servos.
        servo_kp, servo_kv: a stiffness [N m/rad] / damping [N m s/rad] for every motor
            instead of the derived ones (None: derived).
        motor_armature: rotor inertia added to each motor joint [kg m^2 or kg]; None: the
            inertia the motor drives (a matched rotor, [`mjcf_servos`][] says why).
        joint_damping: the numerical damping aid on every joint [N m s/rad or N s/m],
            added to the robot's own ``model.damping`` (which is always written; a
            negative or non-finite one is refused); None: the aid is the joint's inertia
            times ``damping_rate``. Each joint's ``damping`` is own + aid
            ([`mjcf_servos`][]), a ball's the mean over its three degrees of freedom.
        damping_rate: [1/s], see ``joint_damping``; 0 writes the robot's own damping alone.
        equality_solref: (time constant [s], damping ratio) of the loop and coupling
            constraints; MuJoCo needs the time constant >= 2 timesteps.
        equality_solimp: MuJoCo's constraint impedance (dmin, dmax, width [m], midpoint,
            power); dmin = dmax close to 1 makes the constraints nearly hard.
        joint_limits: write the URDF joint limits (None: when the mechanism respects them).
        force_limits: limit each servo's force to the URDF effort (when the URDF gives one).
        contacts: enable MuJoCo's contacts (default off: ``<flag contact="disable"/>``);
            the collision geometry is written either way, unless ``collision_geometry``.
        collision_geometry: write the collision geometry (default); False leaves it out
            (with contacts off MuJoCo only places those geoms: a timing of its step on
            the mechanism alone leaves them out, benchmarks/simulation_speed.py).
        solver_tolerance: MuJoCo's early-termination threshold of its constraint solver
            (``<option tolerance>``, relative cost improvement). MuJoCo's default 1e-8 leaves
            force residuals that keep light links on stiff loops trembling for ever (the
            0.016 kg rods of digit_like_2legs at 1e-6 rad/s, reachy_mini's at 1e-5), so
            nothing ever comes to rest; 1e-14 lets them settle to 1e-12 rad/s at the same
            cost per step (at rest the warm-started Newton solver needs one iteration).
    """

    gravity: bool = True
    timestep: float = 5e-4
    servo_frequency: float = 100.0
    servo_damping_ratio: float = 1.0
    servo_kp: float | None = None
    servo_kv: float | None = None
    motor_armature: float | None = None
    joint_damping: float | None = None
    damping_rate: float = 20.0
    equality_solref: tuple[float, float] = (0.001, 1.0)
    equality_solimp: tuple[float, float, float, float, float] = (0.9999, 0.9999, 1e-4, 0.5, 2.0)
    joint_limits: bool | None = None
    force_limits: bool = True
    contacts: bool = False
    solver_tolerance: float = 1e-14
    collision_geometry: bool = True

    def __post_init__(self) -> None:
        for name in ("timestep", "servo_frequency", "servo_damping_ratio"):
            if not (_is_number(getattr(self, name)) and getattr(self, name) > 0):
                raise ParameterError(
                    f"{name} must be a finite positive number, got {getattr(self, name)!r}"
                )
        for name in ("servo_kp", "servo_kv", "joint_damping", "motor_armature"):
            value = getattr(self, name)
            if value is not None and not (_is_number(value) and value >= 0):
                raise ParameterError(f"{name} must be None or a finite number >= 0, got {value!r}")
        if self.servo_kp is not None and not self.servo_kp > 0:
            raise ParameterError(f"servo_kp must be None or > 0, got {self.servo_kp!r}")
        for name in ("damping_rate", "solver_tolerance"):
            value = getattr(self, name)
            if not (_is_number(value) and value >= 0):
                raise ParameterError(f"{name} must be a finite number >= 0, got {value!r}")
        solref = _numbers(self.equality_solref, 2)
        if solref is None or solref[0] <= 0 or solref[1] <= 0:
            raise ParameterError(
                f"equality_solref must be 2 positive numbers (time constant [s], damping "
                f"ratio), got {self.equality_solref!r}"
            )
        if solref[0] < 2.0 * self.timestep:
            raise ParameterError(
                f"equality_solref time constant {solref[0]!r} s must be at least twice the "
                f"timestep ({2.0 * self.timestep:g} s), or MuJoCo clamps it"
            )
        imp = _numbers(self.equality_solimp, 5)
        if imp is None or not (0 < imp[0] < 1 and 0 < imp[1] < 1 and imp[2] > 0):
            raise ParameterError(
                f"equality_solimp must be 5 numbers with 0 < dmin, dmax < 1 and width > 0, got "
                f"{self.equality_solimp!r}"
            )
        if self.servo_frequency * self.timestep > 0.5:
            raise ParameterError(
                f"servo_frequency {self.servo_frequency!r} rad/s is too stiff for the timestep "
                f"{self.timestep!r} s: keep it at most 0.5 / timestep = {0.5 / self.timestep:g}"
            )
        for name in ("gravity", "force_limits", "contacts", "collision_geometry"):
            if not isinstance(getattr(self, name), bool):
                raise ParameterError(f"{name} must be True or False, got {getattr(self, name)!r}")
        if self.contacts and not self.collision_geometry:
            raise ParameterError(
                "contacts=True needs the collision geometry: collision_geometry must be True"
            )
        if self.joint_limits is not None and not isinstance(self.joint_limits, bool):
            raise ParameterError(
                f"joint_limits must be None, True or False, got {self.joint_limits!r}"
            )


def _numbers(value: object, count: int) -> tuple[float, ...] | None:
    """``count`` finite numbers as floats, or None."""
    if not isinstance(value, (tuple, list)) or len(value) != count:
        return None
    if not all(map(_is_number, value)):
        return None
    return tuple(float(v) for v in value)


def _is_number(value: object) -> bool:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    try:
        return math.isfinite(float(value))
    except OverflowError:  # an int beyond the float range
        return False


@dataclass(frozen=True, eq=False)
class MjcfExport:
    """An MJCF document and what went into it.

    Attributes:
        xml: the MJCF text (UTF-8 XML with a declaration).
        reference: the configuration the bodies are written in (MuJoCo's qpos0): the closed
            home, with each coupling's follower at exactly m leader + offset.
        joints: how each Pinocchio joint was written ([`mjcf_joints.JointMap`][]).
        gains: the position servos' gains.
        meshes: the mesh assets (files to copy for ``meshes='copy'``).
        notes: what was left out or approximated, one sentence each.
        robot: the mechanism's name.
        mesh_dir: the folder the XML's ``meshdir`` names, relative to the XML
            (``<mesh folder>/v<hash>``, [`mjcf_meshes.mesh_version`][]; ``copy`` only).
    """

    xml: str
    reference: np.ndarray
    joints: tuple[JointMap, ...]
    gains: ServoGains
    meshes: tuple[MeshAsset, ...]
    notes: tuple[str, ...]
    robot: str = ""
    mesh_dir: str | None = None


def _fmt(value: float) -> str:
    """One number, MJCF style (no trailing ".0"); full precision until ``_canonical``
    rounds the finished tree."""
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def _num(values) -> str:
    """Space-separated numbers at full double precision (shortest round-trip form)."""
    return " ".join(_fmt(v) for v in np.atleast_1d(np.asarray(values, dtype=float)))


# Kind of each number attribute of the MJCF rsrkit writes (rsrkit._canonical): lengths
# and inertias to 12 digits of their group, joint values, quaternions, axes and other
# unit-scale numbers on the 1e-12 grid; attributes not listed are left as written.
_MJCF_KINDS: dict[str, str] = {
    "pos": "length",
    "size": "length",
    "anchor": "length",
    "fullinertia": "inertia",
    "mass": "mass",
    "quat": "quaternion",
    **dict.fromkeys(
        ("axis", "rgba", "scale", "solimp", "relpose", "polycoef", "qpos", "ctrl"), "unit"
    ),
    **dict.fromkeys(("ref", "range", "ctrlrange"), "unit"),
    **{k: k for k in ("timestep", "gravity", "tolerance", "solref", "damping", "armature")},
    **{k: k for k in ("kp", "kv", "forcerange")},
}


def _mjcf_kind(parent, element, attribute: str) -> tuple[str, str] | None:
    if element.tag == "light":
        return None
    kind = _MJCF_KINDS.get(attribute)
    return None if kind is None else (kind, attribute)


def _canonical(root: ET.Element) -> None:
    """Every number of the tree in rsrkit's canonical form: the same bytes on every CPU."""
    canonical_xml(root, _mjcf_kind, text=_fmt)


def _quat_wxyz(rotation: np.ndarray) -> np.ndarray:
    x, y, z, w = pin.Quaternion(rotation).normalized().coeffs()
    return np.array([w, x, y, z])


def _place(element: ET.Element, placement: pin.SE3) -> None:
    element.set("pos", _num(placement.translation))
    if not np.allclose(placement.rotation, np.eye(3), rtol=0.0, atol=1e-15):
        element.set("quat", _num(_quat_wxyz(placement.rotation)))


def _reference(mech: Mechanism) -> np.ndarray:
    """Home, with every coupling's follower set to m leader + offset exactly."""
    q = np.array(mech.q0, dtype=float, copy=True)
    for c in mech.couplings:
        q[c.follower_q] = c.multiplier * q[c.leader_q] + c.offset
    return q


def joint_layout(mech: Mechanism) -> tuple[JointMap, ...]:
    """How [`export_mjcf`][] writes each joint of ``mech`` (for mapping q to qpos)."""
    names = _body_names(mech.model)
    return joint_maps(mech.model, _reference(mech), free_at_root=names[0] == "world")


def _body_names(model: pin.Model) -> list[str]:
    """MuJoCo body name per joint id: its child link (the BODY frame right after it)."""
    names = [""] * model.njoints
    for frame in model.frames:
        if frame.type != pin.FrameType.BODY or names[frame.parentJoint]:
            continue
        previous = model.frames[frame.parentFrame]
        if (frame.parentJoint == 0 and frame.parentFrame == 0) or (
            previous.type == pin.FrameType.JOINT and frame.parentJoint != 0
        ):
            names[frame.parentJoint] = frame.name
    for j in range(1, model.njoints):
        names[j] = names[j] or f"{model.names[j]}_body"
    names[0] = names[0] or "world"
    return names


def _inertial(body: ET.Element, inertia: pin.Inertia) -> None:
    if inertia.mass <= 0.0:
        return
    I = np.asarray(inertia.inertia)
    ET.SubElement(
        body,
        "inertial",
        pos=_num(inertia.lever),
        mass=_fmt(inertia.mass),
        fullinertia=_num([I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]]),
    )


_PRIMITIVES = {
    "Cylinder": ("cylinder", lambda g: [g.radius, g.halfLength]),
    "Sphere": ("sphere", lambda g: [g.radius]),
    "Box": ("box", lambda g: list(g.halfSide)),
    "Capsule": ("capsule", lambda g: [g.radius, g.halfLength]),
    "Ellipsoid": ("ellipsoid", lambda g: list(g.radii)),
}


def _geom(body: ET.Element, obj, name: str, plan: MeshPlan, collision: bool) -> str | None:
    """Write one geometry object; returns a note when it cannot be written."""
    kind = type(obj.geometry).__name__
    attrs: dict[str, str] = {"name": name}
    if is_mesh(obj):
        asset = plan.asset_for(obj.meshPath, obj.meshScale)
        if asset is None:
            return None  # counted in the plan's skipped list
        attrs.update(type="mesh", mesh=asset)
    elif kind in _PRIMITIVES:
        shape, size = _PRIMITIVES[kind]
        attrs.update(type=shape, size=_num(size(obj.geometry)))
    else:
        return f"geometry {obj.name!r} ({kind}) has no MJCF shape and was left out"
    geom = ET.SubElement(body, "geom", attrs)
    _place(geom, obj.placement)
    if collision:
        geom.set("contype", "1")
        geom.set("conaffinity", "1")
        geom.set("group", "3")
    else:
        geom.set("group", "2")
        # meshColor is single precision: write its shortest float32 form
        rgba = np.clip(np.asarray(obj.meshColor, dtype=np.float32), 0.0, 1.0)
        geom.set("rgba", " ".join(np.format_float_positional(v, trim="-") for v in rgba))
    return None


def _geometry_models(mech: Mechanism, settings: MjcfSettings):
    """(geometry model, is collision) of what the MJCF holds: both, whether or not
    contacts are enabled (``settings.contacts``), unless ``settings.collision_geometry``
    is False."""
    visual = [(mech.visual_model, False)]
    return [*visual, (mech.collision_model, True)] if settings.collision_geometry else visual


def _mesh_geometry(mech: Mechanism, settings: MjcfSettings):
    return [
        (o, collision)
        for model, collision in _geometry_models(mech, settings)
        for o in model.geometryObjects
    ]


def export_mjcf(
    mech: Mechanism,
    settings: MjcfSettings | None = None,
    *,
    meshes: str = "reference",
    mesh_dir: str | None = None,
    resource_roots: Sequence[str | os.PathLike] = (),
) -> MjcfExport:
    """The MJCF of a loaded mechanism (module docstring).

    Args:
        mech: any loaded or built mechanism.
        settings: simulation settings (default [`MjcfSettings`][]).
        meshes: ``reference`` (absolute paths of the files the model loaded), ``copy``
            (file names inside ``mesh_dir``, see [`write_mjcf`][]) or ``none``.
        mesh_dir: the mesh folder, relative to the XML (``copy`` only).
        resource_roots: folders besides the model's own roots (``mech.resources``) whose
            meshes may be read.

    Raises:
        ModelFormatError: a joint without an MJCF counterpart, or an unusable mesh.
    """
    if not isinstance(mech, Mechanism):
        raise ParameterError(
            f"expected a Mechanism (rsrkit.load) or a StackDesign, got {type(mech).__name__}"
        )
    settings = MjcfSettings() if settings is None else settings
    if not isinstance(settings, MjcfSettings):
        raise ParameterError(f"settings must be an MjcfSettings, got {type(settings).__name__}")
    model = mech.model
    q_ref = _reference(mech)
    names = _body_names(model)
    maps = joint_maps(model, q_ref, free_at_root=names[0] == "world")
    by_joint = {jm.joint: jm for jm in maps}
    objects = _mesh_geometry(mech, settings)
    roots = resources_of(mech).widened(resource_roots)
    if meshes != "none":  # the loader's rule, as every reader of the model's files applies it
        roots.check_geometry(*(m for m, _ in _geometry_models(mech, settings)), where=mech.name)
    plan = plan_meshes(((o.meshPath, o.meshScale) for o, _ in objects if is_mesh(o)), meshes, roots)
    limits = mech.respect_limits if settings.joint_limits is None else settings.joint_limits
    gains = servo_gains(
        mech,
        settings.servo_frequency,
        settings.servo_damping_ratio,
        settings.motor_armature,
        settings.servo_kp,
        settings.servo_kv,
    )
    damping = joint_damping(mech, settings.damping_rate, settings.joint_damping)
    notes: list[str] = []
    uneven = [jm.name for jm in maps if jm.kind == "free" and np.ptp(_own_damping(model, jm)) > 0]
    if uneven:
        notes.append(
            f"free joint(s) {listed(uneven, 8)}: MuJoCo damps a free joint's six degrees of "
            "freedom alike; the mean of their damping is written"
        )

    root = ET.Element("mujoco", model=mech.name)
    compiler = ET.SubElement(
        root, "compiler", angle="radian", autolimits="true", inertiafromgeom="false"
    )
    folder = None
    if meshes == "copy" and plan.assets:
        folder = f"{mesh_dir or 'meshes'}/{mesh_version(plan.assets)}"
        compiler.set("meshdir", folder)
    gravity = model.gravity.linear if settings.gravity else np.zeros(3)
    option = ET.SubElement(
        root,
        "option",
        timestep=_fmt(settings.timestep),
        gravity=_num(gravity),
        integrator="implicitfast",
        tolerance=_fmt(settings.solver_tolerance),
    )
    if not settings.contacts:
        ET.SubElement(option, "flag", contact="disable")
    default = ET.SubElement(root, "default")
    ET.SubElement(default, "geom", contype="0", conaffinity="0")
    ET.SubElement(
        default,
        "equality",
        solref=_num(settings.equality_solref),
        solimp=_num(settings.equality_solimp),
    )
    if plan.assets:
        asset = ET.SubElement(root, "asset")
        for a in plan.assets:
            ET.SubElement(asset, "mesh", name=a.name, file=a.file, scale=_num(a.scale))
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", name="top", pos="0 0 1", dir="0 0 -1", directional="true")
    bodies: dict[int, ET.Element] = {}
    if names[0] == "world":
        bodies[0] = world
    else:
        base = ET.SubElement(world, "body", name=names[0])
        _inertial(base, model.inertias[0])
        bodies[0] = base
    data = model.createData()
    pin.forwardKinematics(model, data, q_ref)
    motor_dofs = {int(v): float(a) for v, a in zip(mech.motor_v, gains.armature, strict=True)}
    host = _hosts(mech, maps)
    chains: dict[int, list[int]] = {}
    for j in range(1, model.njoints):
        chains.setdefault(host[j], []).append(j)
    unbalanced: list[str] = []
    moving: dict[str, pin.Inertia] = {}  # written moving bodies
    for j in range(1, model.njoints):
        if host[j] != j:
            continue  # written in the body of the joint it is merged into
        chain = chains[j]
        jm = by_joint[j]
        up = model.parents[chain[0]]
        parent = world if jm.kind == "free" else bodies[up]
        body = ET.SubElement(parent, "body", name=names[j])
        _place(body, data.oMi[up].actInv(data.oMi[j]))
        for k in chain:
            # joint k's frame in the body's (a merged massless parent's joint sits above it)
            frame = pin.SE3.Identity() if k == j else data.oMi[j].actInv(data.oMi[k])
            _joint(body, model, by_joint[k], frame, q_ref, damping, motor_dofs, settings, limits)
        _inertial(body, model.inertias[j])
        moving[names[j]] = model.inertias[j]
        if violates_triangle(model.inertias[j]) and not unusable(model.inertias[j]):
            unbalanced.append(names[j])
        bodies[j] = body
    bounds = inertia_bounds(moving, mech.name)
    if bounds is not None:
        compiler.set("boundmass", _fmt(bounds.mass))
        compiler.set("boundinertia", _fmt(bounds.inertia))
        unusable_bodies = [n for n, i in moving.items() if unusable(i)]
        notes.append(
            f"bodies without a usable inertia ({listed(unusable_bodies, 8)}): MuJoCo's "
            f"boundmass={bounds.mass:g} kg and boundinertia={bounds.inertia:g} kg m^2 "
            f"({BOUND_FRACTION:g} of the heaviest body, rounded down) raise "
            f"{listed(list(bounds.raised), 8)}"
        )
    if unbalanced:
        compiler.set("balanceinertia", "true")
        notes.append(
            "inertias that violate the triangle inequality (MuJoCo refuses them) were "
            f"balanced by MuJoCo's balanceinertia: {listed(unbalanced, 8)}"
        )
    for k, (obj, collision) in enumerate(objects):
        name = obj.name + ("_collision" if collision else "")
        note = _geom(bodies[obj.parentJoint], obj, name or f"geom{k}", plan, collision)
        if note:
            notes.append(note)
    _sites(model, names, bodies)
    equality = ET.SubElement(root, "equality")
    for c in mech.closures:
        if c.type == "3d":
            ET.SubElement(
                equality,
                "connect",
                name=c.name,
                body1=names[c.joint_a],
                body2=names[c.joint_b],
                anchor=_num(c.placement_a.translation),
            )
        else:
            relpose = c.placement_a * c.placement_b.inverse()
            ET.SubElement(
                equality,
                "weld",
                name=c.name,
                body1=names[c.joint_a],
                body2=names[c.joint_b],
                anchor="0 0 0",
                relpose=_num([*relpose.translation, *_quat_wxyz(relpose.rotation)]),
            )
    for cp in mech.couplings:
        a0 = cp.multiplier * q_ref[cp.leader_q] + cp.offset - q_ref[cp.follower_q]
        ET.SubElement(
            equality,
            "joint",
            name=f"coupling_{cp.follower}",
            joint1=cp.follower,
            joint2=cp.leader,
            polycoef=_num([a0, cp.multiplier, 0.0, 0.0, 0.0]),
        )
    _actuators(root, mech, gains, settings, limits, notes)
    qpos = [v for jm in maps for _, values in qpos_values(jm, q_ref) for v in values]
    keyframe = ET.SubElement(root, "keyframe")
    home = mech.motor_values(q_ref)
    ET.SubElement(keyframe, "key", name="home", qpos=_num(qpos), ctrl=_num(home))
    if plan.skipped:
        notes.append(
            f"{len(plan.skipped)} mesh file(s) left out ("
            + ("meshes='none'" if meshes == "none" else "MuJoCo reads STL, OBJ and MSH only")
            + "): "
            + ", ".join(Path(p).name for p in plan.skipped[:5])
            + (", ..." if len(plan.skipped) > 5 else "")
        )
    for jm in maps:
        cone = ball_cone(model, model.joints[jm.joint]) if jm.kind == "ball" else None
        if limits and cone is not None and not _range_keeps_cone(jm):
            notes.append(
                f"ball joint {jm.name}'s cone of {cone:.6g} rad not written: MuJoCo "
                "would measure it from the ball's rotation at home, where its body is "
                "written, not from its zero"
            )
    if not limits and len(mech.joint_limits[0]):
        notes.append(
            "joint limits not written (the mechanism does not respect them: it was loaded "
            "with respect_limits=False)"
        )
    _canonical(root)
    tree = ET.ElementTree(root)
    ET.indent(tree, space="  ")
    text = "<?xml version='1.0' encoding='utf-8'?>\n"
    text += ET.tostring(root, encoding="unicode") + "\n"
    return MjcfExport(text, q_ref, maps, gains, plan.assets, tuple(notes), mech.name, folder)


def _joint(body, model, jm: JointMap, frame, q_ref, damping, motor_dofs, settings, limits) -> None:
    """Write the MJCF joint(s) of ``jm`` into ``body``; ``frame`` is the joint's frame (at
    q_ref) in the body's frame (the identity unless a massless parent was merged in)."""
    joint = model.joints[jm.joint]
    dofs = range(joint.idx_v, joint.idx_v + joint.nv)
    if jm.kind == "free":  # the robot's own damping only: no aid on a free base
        own = float(np.mean(_own_damping(model, jm)))
        if own:
            ET.SubElement(body, "joint", name=jm.name, type="free", damping=_fmt(own))
        else:
            ET.SubElement(body, "freejoint", name=jm.name)
        return
    if jm.kind in ("floating", "ball"):
        if jm.kind == "floating":
            for k, (name, axis) in enumerate(
                zip(jm.mjcf_names[:3], ("1 0 0", "0 1 0", "0 0 1"), strict=True)
            ):
                ET.SubElement(
                    body,
                    "joint",
                    name=name,
                    type="slide",
                    axis=axis,
                    damping=_fmt(damping[dofs[k]]),
                )
        ball_damping = float(np.mean([damping[v] for v in dofs[-3:]]))
        element = ET.SubElement(
            body, "joint", name=jm.mjcf_names[-1], type="ball", damping=_fmt(ball_damping)
        )
        cone = ball_cone(model, joint) if limits and jm.kind == "ball" else None
        if cone is not None and _range_keeps_cone(jm):
            element.set("range", _num([0.0, cone]))
            element.set("limited", "true")
        return
    element = ET.SubElement(
        body,
        "joint",
        name=jm.name,
        type="slide" if jm.kind == "slide" else "hinge",
    )
    if np.linalg.norm(frame.translation) > 0.0:
        element.set("pos", _num(frame.translation))
    element.set("axis", _num(frame.rotation @ jm.axis))
    (value,) = qpos_values(jm, q_ref)[0][1]
    element.set("ref", _fmt(value))
    if jm.kind != "continuous" and limits:
        lo = model.lowerPositionLimit[jm.idx_q]
        hi = model.upperPositionLimit[jm.idx_q]
        if lo < hi and math.isfinite(lo) and math.isfinite(hi):
            element.set("range", _num([lo, hi]))
            element.set("limited", "true")
    element.set("damping", _fmt(damping[dofs[0]]))
    if motor_dofs.get(dofs[0], 0.0) > 0.0:
        element.set("armature", _fmt(motor_dofs[dofs[0]]))


def _range_keeps_cone(jm: JointMap) -> bool:
    """Whether MuJoCo's range of ball ``jm`` can say its cone: MuJoCo measures a ball's
    angle from its body's frame, written at the ball's home rotation, so only a home at
    the ball's zero rotation keeps the cone's meaning."""
    return bool(np.array_equal(jm.home.rotation, np.eye(3)))


def _own_damping(model: pin.Model, jm: JointMap) -> np.ndarray:
    """The robot's own damping on the degrees of freedom of ``jm``'s joint."""
    joint = model.joints[jm.joint]
    return np.asarray(model.damping[joint.idx_v : joint.idx_v + joint.nv], dtype=float)


def _hosts(mech: Mechanism, maps: tuple[JointMap, ...]) -> list[int]:
    """Joint id whose MuJoCo body holds each joint. MuJoCo refuses moving bodies without
    mass, so a massless link between two one-dof joints (the middle links of a ball joint
    made of three revolutes) is not written: its joint goes into its child's body, where
    MuJoCo applies the body's joints in order, each about its axis as written, which is the
    same motion. Only bare links are merged: no geometry, no frame, no loop on them."""
    model = mech.model
    one_dof = {jm.joint for jm in maps if jm.kind in ("hinge", "slide", "continuous")}
    busy = {c.joint_a for c in mech.closures} | {c.joint_b for c in mech.closures}
    for geometry in (mech.visual_model, mech.collision_model):
        busy |= {o.parentJoint for o in geometry.geometryObjects}
    for frame in model.frames:
        if frame.type == pin.FrameType.OP_FRAME or (
            frame.type == pin.FrameType.BODY
            and model.frames[frame.parentFrame].type != pin.FrameType.JOINT
        ):
            busy.add(frame.parentJoint)
    host = list(range(model.njoints))
    for j in range(model.njoints - 1, 0, -1):
        children = list(model.children[j])
        inertia = model.inertias[j]
        bare = inertia.mass == 0.0 and not np.any(np.asarray(inertia.inertia))
        if bare and j in one_dof and j not in busy and len(children) == 1:
            if children[0] in one_dof:
                host[j] = host[children[0]]
    return host


def _sites(model: pin.Model, names: list[str], bodies: dict[int, ET.Element]) -> None:
    """Every BODY or OP_FRAME frame that is not a MuJoCo body becomes a site."""
    written = set(names)
    for frame in model.frames:
        if frame.type not in (pin.FrameType.BODY, pin.FrameType.OP_FRAME):
            continue
        if frame.name in written or frame.name == "universe":
            continue
        written.add(frame.name)
        site = ET.SubElement(bodies[frame.parentJoint], "site", name=frame.name)
        _place(site, frame.placement)


def _actuators(root, mech: Mechanism, gains: ServoGains, settings, limits, notes) -> None:
    actuator = ET.SubElement(root, "actuator")
    lo, hi, limited = mech.motor_limits
    effort = mech.model.effortLimit[mech.motor_v]
    for k, name in enumerate(mech.actuation.motors):
        element = ET.SubElement(
            actuator,
            "position",
            name=f"motor_{name}",
            joint=name,
            kp=_fmt(gains.kp[k]),
            kv=_fmt(gains.kv[k]),
        )
        if limits and limited[k]:
            element.set("ctrlrange", _num([lo[k], hi[k]]))
        if settings.force_limits and effort[k] > 0 and math.isfinite(effort[k]):
            element.set("forcerange", _num([-effort[k], effort[k]]))


def _stack(design: StackDesign) -> Mechanism:
    """The registered model of a design (its committed folder) or a built one."""
    from ..rsr.registry import MODELS, build, load

    for name, registered in MODELS.items():
        if registered == design:
            return load(name)
    return build(design.layer, layers=design.layers, coupled=design.coupled)


def _mechanism(source: Mechanism | StackDesign) -> Mechanism:
    if isinstance(source, StackDesign):
        return _stack(source)
    if not isinstance(source, Mechanism):
        raise ParameterError(
            f"expected a Mechanism (rsrkit.load) or a StackDesign, got {type(source).__name__}"
        )
    return source


def mjcf_xml(
    source: Mechanism | StackDesign,
    settings: MjcfSettings | None = None,
    *,
    meshes: str = "reference",
    resource_roots: Sequence[str | os.PathLike] = (),
) -> str:
    """The MJCF text of a mechanism (or of a 3-RSR design: its registered or built
    stack); meshes referenced by absolute path unless ``meshes='none'``. Not checked in
    MuJoCo ([`write_mjcf`][] checks before it writes; [`check_export`][] on demand)."""
    return export_mjcf(
        _mechanism(source), settings, meshes=meshes, resource_roots=resource_roots
    ).xml


def mjcf_tree(source: Mechanism | StackDesign, settings: MjcfSettings | None = None):
    """The MJCF document as an ``ElementTree``."""
    return ET.ElementTree(ET.fromstring(mjcf_xml(source, settings)))


def mesh_folder(path: str | Path) -> str:
    """Name of the mesh folder written beside ``path`` (``<stem>_meshes``)."""
    return f"{Path(path).stem}_meshes"


def write_mjcf(
    source: Mechanism | StackDesign,
    path: str | Path,
    settings: MjcfSettings | None = None,
    *,
    meshes: str = "copy",
    resource_roots: Sequence[str | os.PathLike] = (),
) -> Path:
    """Write the MJCF to ``path`` (parent folders created) and, with ``meshes='copy'``,
    the mesh files the model references into ``<stem>_meshes/v<hash>/`` beside it, once
    MuJoCo has loaded and stepped it ([`check_export`][]); the XML and its meshes are
    replaced together ([`write_export`][]), nothing is written when the check fails.
    Returns the XML's path."""
    mech = _mechanism(source)
    if meshes not in MESH_MODES:
        raise ParameterError(f"meshes must be one of {', '.join(MESH_MODES)}, got {meshes!r}")
    export = export_mjcf(
        mech, settings, meshes=meshes, mesh_dir=mesh_folder(path), resource_roots=resource_roots
    )
    return write_export(export, path)


def check_export(export: MjcfExport) -> ExportCheck:
    """Load an [`export_mjcf`][] result in MuJoCo (with the mesh files it will be written
    with), step it from home and check that its loops hold
    ([`rsrkit.interop.mjcf_validation`][]); MjcfRefusedError says why not."""
    assets = {}
    for a in export.meshes:
        if not Path(a.file).is_absolute():
            try:
                assets[f"{export.mesh_dir}/{a.file}"] = a.source.read_bytes()
            except OSError as exc:
                raise ModelFormatError(f"cannot read mesh {a.source}: {exc.strerror}") from None
    return check_mjcf(export.xml, assets, name=export.robot or "the model")


def write_export(export: MjcfExport, path: str | Path, *, check: bool = True) -> Path:
    """Write an [`export_mjcf`][] result to ``path`` with its mesh files (those of a
    ``copy`` export, into the folder its ``meshdir`` names: ``<stem>_meshes/v<hash>/``),
    after [`check_export`][] (``check=False``: written unchecked). Nothing is written when
    the check fails.

    The XML and its meshes are replaced together: at every instant the XML at ``path``
    names a complete mesh set, the old one or the new one. Under a lock on ``path``'s
    folder (a second writer waits):

    1. the new set is written as a folder of its own, ``<stem>_meshes/v<hash>/``
       (``rsrkit._atomic.atomic_folder``; the old XML reads the old set, untouched);
    2. the XML is replaced atomically (``rsrkit._atomic.write_text``): it names the new set;
    3. what the old XML read is removed from ``<stem>_meshes/`` (the old sets, the mesh
       files of an export written before the sets had folders of their own, what killed
       runs left).

    A failure in 1 or 2 removes the new set (unless the old XML reads it too) and leaves
    the old pair; a kill leaves the old pair or the new one, and the next export removes
    the rest. A mesh folder that holds files other than meshes is refused before anything
    is written (the export replaces its content and would lose them), and so is one that
    the XML's name does not allow (``path`` a folder).
    """
    if check:
        check_export(export)
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror}") from None
    if path.is_dir():
        raise OutputError(f"{path} is a folder; give a file name (for example {path / 'out'})")
    copies = [a for a in export.meshes if not Path(a.file).is_absolute()]
    if copies and export.mesh_dir:
        versioned = path.parent / export.mesh_dir
        base, keep = versioned.parent, versioned.name
    else:
        base, keep = path.parent / mesh_folder(path), None
    with folder_lock(path.parent):
        if keep is None:
            xml = write_text(path, export.xml)
            if base.is_dir() and not _not_meshes(base):
                _prune(base, None)  # an earlier copy export's meshes, no longer named
            return xml
        _refuse_other_files(base)
        existed = (base / keep).exists()
        try:
            if not _holds(base / keep, copies):  # else: the same set, left as the XML reads it
                with atomic_folder(base / keep) as staging:
                    copy_meshes(MeshPlan(tuple(copies), {}, ()), staging)
            _between_the_two_writes()
            xml = write_text(path, export.xml)
        except BaseException:
            if not existed:  # no XML reads it: the old one names the old set
                shutil.rmtree(base / keep, ignore_errors=True)
                with contextlib.suppress(OSError):
                    base.rmdir()  # created for this export, and empty again
            raise
        _prune(base, keep)
    return xml


def _holds(folder: Path, copies: list[MeshAsset]) -> bool:
    """Whether ``folder`` holds exactly the files ``copies`` copy, with their bytes."""
    wanted = {a.file: a.source for a in copies}
    try:
        if not folder.is_dir() or folder.is_symlink():
            return False
        if sorted(p.name for p in folder.iterdir()) != sorted(wanted):
            return False
        return all((folder / f).read_bytes() == s.read_bytes() for f, s in wanted.items())
    except OSError:
        return False


def _between_the_two_writes() -> None:
    """Called once the new mesh set is written and before the XML is (tests inject
    failures and kills here)."""


def _not_meshes(folder: Path) -> list[str]:
    """The files under ``folder`` that an export did not write: neither meshes nor an
    interrupted write's temporaries (relative paths, sorted)."""
    return sorted(
        path.relative_to(folder).as_posix()
        for path in folder.rglob("*")
        if (path.is_symlink() or not path.is_dir())
        and path.suffix.lower() not in MESH_FORMATS
        and not is_temporary(path.name)
    )


def _refuse_other_files(folder: Path) -> None:
    """Refuse a mesh folder that holds files besides meshes, which the export would lose."""
    if folder.exists() and not folder.is_dir():
        raise FolderNotReplaceable(
            f"{folder} is not a folder the export wrote; move it, or export under another name"
        )
    kept = _not_meshes(folder) if folder.is_dir() else []
    if kept:
        raise FolderNotReplaceable(
            f"{folder} holds files besides meshes ({listed(kept)}); the export replaces the "
            "whole folder and would lose them: move them, or export under another name"
        )


def _prune(folder: Path, keep: str | None) -> None:
    """Remove every entry of the mesh folder ``folder`` but ``keep`` (the set the new XML
    names): the old sets, an older export's loose mesh files, what killed runs left. With
    ``keep`` None the folder goes too."""
    for entry in list(folder.iterdir()):
        if entry.name == keep:
            continue
        if entry.is_dir() and not entry.is_symlink():
            if not _not_meshes(entry):
                shutil.rmtree(entry, ignore_errors=True)
        elif entry.suffix.lower() in MESH_FORMATS or is_temporary(entry.name):
            with contextlib.suppress(OSError):
                entry.unlink()
    if keep is None:
        with contextlib.suppress(OSError):
            folder.rmdir()


def motor_joints(design: StackDesign) -> tuple[str, ...]:
    """The actuated joints of a 3-RSR design in actuator order (``name_mot`` order)."""
    out = []
    for layer in stack_names(design.layers):
        if design.coupled and layer.layer > 1:
            break
        out += [leg.input_joint for leg in layer.legs]
    return tuple(out)
