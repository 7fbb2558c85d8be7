"""MuJoCo (MJCF) export of a 3-RSR stack, from the same parameters as the URDF.

The body tree is the URDF's (docs/mechanisms.md, "How the mechanism becomes a URDF"), written with
:mod:`xml.etree.ElementTree` from :mod:`rsrkit.layout` (anchor frames, home pose, names)
and :mod:`rsrkit.bodies` (primitives and inertias), so the two files describe the same
bodies, masses and joints:

- ``base`` is a body without a joint (welded to the world). Each leg's lower link hangs
  from the layer's base on its input hinge, each layer's platform floats on its base,
  and the upper links hang from the platform on the passive hinges.
- A platform floats through three slide joints (x, y, z of the base frame) followed by
  a ball joint, named ``<platform_joint>_x/_y/_z`` and ``<platform_joint>_ball``: the
  same six degrees of freedom as the URDF's ``floating`` joint. A ``<freejoint/>`` is
  not possible: MuJoCo accepts free joints only in children of the worldbody, and
  Pinocchio's MJCF parser reads only the first body of the worldbody, so every body
  hangs below ``base``.
- Every body is written in the designed home pose (all inputs at ``home_input``, level
  platforms) and each hinge carries ``ref`` = its home angle. MuJoCo's qpos0 is then
  the closed home configuration, and a hinge's qpos means what the URDF joint value
  means (``ref`` is the joint value of the pose as written).
- Each knee is ``<equality><connect body1=lower body2=upper anchor=(-l, 0, 0)>``: the
  anchor is the knee centre in the lower link's frame; MuJoCo (and Pinocchio's parser)
  place the upper link's point from qpos0, where the loops are closed. Sites
  ``closedloop<k>_A`` / ``closedloop<k>_B`` mark the knee on both links, as the URDF's
  loop frames do.
- A coupled stack's couplings are ``<equality><joint joint1=follower joint2=leader
  polycoef="a0 m 0 0 0">``. MuJoCo's polynomial acts on deviations from qpos0,
  ``y - y0 = a0 + a1 (x - x0) + ...`` with y = joint1, x = joint2; for the URDF's
  ``follower = m leader + offset`` this is a1 = m and a0 = m x0 + offset - y0, which is
  0 here since the home pose satisfies the coupling (``polycoef="0 -1 0 0 0"``).
- The motors are ``<position>`` actuators on the input joints (ctrl = target angle
  [rad], the joint's qpos), force-limited to the URDF's effort.

Contacts are disabled (``contype = conaffinity = 0``): the links touch at the knees by
construction. The settings that make the static pose match the kinematic one are in
:class:`MjcfSettings` (see tests/test_mujoco.py for what was measured).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from ..errors import ParameterError, RsrkitError
from ..rsr.bodies import Primitive, body_inertia, disc, lower_link, upper_link
from ..rsr.generator import BASE_RGBA, COUPLING_MULTIPLIER, COUPLING_OFFSET, layer_rgba
from ..rsr.layout import anchor_placement, level_pose, stack_names
from ..rsr.parameters import LayerParameters, StackDesign

#: Suffixes of the four joints that float a platform on its base.
PLATFORM_SLIDES = ("_x", "_y", "_z")
PLATFORM_BALL = "_ball"


@dataclass(frozen=True)
class MjcfSettings:
    """Simulation settings written into the MJCF.

    The defaults make the static pose under the position servos the kinematic one: with
    gravity off it matches rsrkit's FK to ~1e-12 m after 1-3 s of simulated time; with
    gravity on the inputs sag by (closed-loop tangent)^T g(q) / kp (~1e-5 rad for the
    paper's dimensions) and MuJoCo's soft constraints stretch by ~1e-9 m.

    Attributes:
        gravity: write standard gravity (0, 0, -9.81) m/s^2; False writes zero gravity,
            the scene in which the settled pose is purely kinematic.
        timestep: integration step [s] (implicitfast integrator).
        servo_kp: position-servo stiffness [N m/rad].
        servo_kv: position-servo damping [N m s/rad]; None: critical damping of the
            motor armature, 2 sqrt(kp armature).
        motor_armature: reflected rotor inertia of each motor [kg m^2] (a small geared
            motor); it keeps the stiff servo stable at ``timestep``.
        joint_damping: viscous damping of every joint [N m s/rad or N s/m].
        equality_solref: (time constant [s], damping ratio) of the knee and coupling
            constraints; MuJoCo needs the time constant >= 2 timesteps.
        equality_solimp: MuJoCo's constraint impedance (dmin, dmax, width [m], midpoint,
            power); dmin = dmax close to 1 makes the constraint nearly hard (its static
            stretch under a load scales with 1 - d).
    """

    gravity: bool = True
    timestep: float = 5e-4
    servo_kp: float = 2000.0
    servo_kv: float | None = None
    motor_armature: float = 0.01
    joint_damping: float = 0.01
    equality_solref: tuple[float, float] = (0.001, 1.0)
    equality_solimp: tuple[float, float, float, float, float] = (0.9999, 0.9999, 1e-4, 0.5, 2.0)

    def __post_init__(self) -> None:
        for name in ("timestep", "servo_kp"):
            value = getattr(self, name)
            if not (_is_number(value) and value > 0):
                raise ParameterError(f"{name} must be a finite positive number, got {value!r}")
        for name in ("motor_armature", "joint_damping"):
            value = getattr(self, name)
            if not (_is_number(value) and value >= 0):
                raise ParameterError(f"{name} must be a finite number >= 0, got {value!r}")
        if self.servo_kv is not None and not (_is_number(self.servo_kv) and self.servo_kv >= 0):
            raise ParameterError(f"servo_kv must be None or >= 0, got {self.servo_kv!r}")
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
        if not isinstance(self.gravity, bool):
            raise ParameterError(f"gravity must be True or False, got {self.gravity!r}")

    @property
    def kv(self) -> float:
        """The servo damping actually written [N m s/rad]."""
        if self.servo_kv is not None:
            return float(self.servo_kv)
        return 2.0 * math.sqrt(self.servo_kp * self.motor_armature)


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


def _num(values) -> str:
    """Space-separated numbers at full double precision."""
    return " ".join(repr(float(v)) for v in np.atleast_1d(values))


def _quat_wxyz(rotation: np.ndarray) -> np.ndarray:
    x, y, z, w = pin.Quaternion(rotation).normalized().coeffs()
    return np.array([w, x, y, z])


def _place(element: ET.Element, placement: pin.SE3) -> None:
    element.set("pos", _num(placement.translation))
    if not np.allclose(placement.rotation, np.eye(3), rtol=0.0, atol=1e-15):
        element.set("quat", _num(_quat_wxyz(placement.rotation)))


def _inertial(body: ET.Element, primitives: list[Primitive], params: LayerParameters) -> None:
    inertia = body_inertia(primitives, params.density)
    I = np.asarray(inertia.inertia)
    ET.SubElement(
        body,
        "inertial",
        pos=_num(inertia.lever),
        mass=repr(float(inertia.mass)),
        fullinertia=_num([I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]]),
    )


def _geoms(body: ET.Element, name: str, primitives: list[Primitive], rgba) -> None:
    for k, p in enumerate(primitives):
        geom = ET.SubElement(body, "geom", name=f"{name}_{p.role}{k}", type=p.shape)
        if p.shape == "sphere":
            geom.set("size", _num([p.radius]))
        else:
            geom.set("size", _num([p.radius, p.length / 2.0]))
        _place(geom, p.placement)
        geom.set("rgba", _num(rgba))


def _body(parent: ET.Element, name: str, placement: pin.SE3) -> ET.Element:
    body = ET.SubElement(parent, "body", name=name)
    _place(body, placement)
    return body


def _dress(body: ET.Element, primitives: list[Primitive], params: LayerParameters, rgba) -> None:
    """The body's inertial and geoms (after its joints, as MJCF files usually read)."""
    _inertial(body, primitives, params)
    _geoms(body, body.get("name"), primitives, rgba)


def _hinge(body: ET.Element, name: str, home: float, limits: tuple[float, float]) -> ET.Element:
    return ET.SubElement(
        body,
        "joint",
        name=name,
        type="hinge",
        axis="0 1 0",
        ref=repr(float(home)),
        range=_num(limits),
        limited="true",
    )


def _rotate_y(angle: float) -> pin.SE3:
    return pin.SE3(pin.utils.rotate("y", angle), np.zeros(3))


def mjcf_tree(design: StackDesign, settings: MjcfSettings | None = None) -> ET.ElementTree:
    """The MJCF document of ``design`` as an ElementTree (see the module doc)."""
    if not isinstance(design, StackDesign):
        raise ParameterError(f"design must be a StackDesign, got {type(design).__name__}")
    settings = MjcfSettings() if settings is None else settings
    p = design.layer
    home = level_pose(p.base_radius, p.platform_radius, p.link_length, p.home_input)
    names = stack_names(design.layers)
    knee = np.array([-p.link_length, 0.0, 0.0])

    root = ET.Element("mujoco", model=design.name)
    ET.SubElement(root, "compiler", angle="radian", autolimits="true")
    ET.SubElement(
        root,
        "option",
        timestep=_num(settings.timestep),
        gravity="0 0 -9.81" if settings.gravity else "0 0 0",
        integrator="implicitfast",
    )
    default = ET.SubElement(root, "default")
    ET.SubElement(default, "geom", contype="0", conaffinity="0")
    ET.SubElement(default, "joint", damping=_num(settings.joint_damping))
    ET.SubElement(
        default,
        "equality",
        solref=_num(settings.equality_solref),
        solimp=_num(settings.equality_solimp),
    )
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", name="top", pos="0 0 1", dir="0 0 -1", directional="true")
    base = _body(world, names[0].base_link, pin.SE3.Identity())
    _dress(base, disc(p.base_radius, p), p, BASE_RGBA)
    bodies = {names[0].base_link: base}
    motors = motor_joints(design)
    equality = ET.Element("equality")
    couplings = ET.Element("equality")  # appended after the knees
    actuator = ET.Element("actuator")
    home_ctrl = []
    for layer in names:
        base = bodies[layer.base_link]
        link_rgba = layer_rgba(layer.layer, "link")
        base_radius = p.base_radius if layer.layer == 1 else p.platform_radius
        for i, leg in enumerate(layer.legs):
            lower = _body(
                base, leg.lower_link, anchor_placement(i, base_radius) * _rotate_y(p.home_input)
            )
            hinge = _hinge(lower, leg.input_joint, p.home_input, p.input_limits)
            if leg.input_joint in motors:
                hinge.set("armature", _num(settings.motor_armature))
            _dress(lower, lower_link(p), p, link_rgba)
            ET.SubElement(lower, "site", name=leg.frame_a, pos=_num(knee))
        platform = _body(
            base, layer.platform_link, pin.SE3(np.eye(3), np.array([0.0, 0.0, home.height]))
        )
        for suffix, axis in zip(PLATFORM_SLIDES, ("1 0 0", "0 1 0", "0 0 1"), strict=True):
            ET.SubElement(
                platform, "joint", name=layer.platform_joint + suffix, type="slide", axis=axis
            )
        ET.SubElement(platform, "joint", name=layer.platform_joint + PLATFORM_BALL, type="ball")
        _dress(platform, disc(p.platform_radius, p), p, layer_rgba(layer.layer, "platform"))
        bodies[layer.platform_link] = platform
        for i, leg in enumerate(layer.legs):
            upper = _body(
                platform,
                leg.upper_link,
                anchor_placement(i, p.platform_radius) * _rotate_y(home.passive_angle),
            )
            _hinge(upper, leg.passive_joint, home.passive_angle, p.passive_limits)
            _dress(upper, upper_link(p), p, link_rgba)
            ET.SubElement(upper, "site", name=leg.frame_b, pos=_num(knee))
            ET.SubElement(
                equality,
                "connect",
                name=f"closedloop{leg.loop}",
                body1=leg.lower_link,
                body2=leg.upper_link,
                anchor=_num(knee),
            )
            if design.coupled and layer.layer > 1:
                leader = names[layer.layer - 2].legs[i].passive_joint
                # y - y0 = a0 + m (x - x0): follower y, leader x, both from qpos0 (home).
                a0 = COUPLING_MULTIPLIER * home.passive_angle + COUPLING_OFFSET - p.home_input
                ET.SubElement(
                    couplings,
                    "joint",
                    name=f"coupling_{leg.input_joint}",
                    joint1=leg.input_joint,
                    joint2=leader,
                    polycoef=_num([a0, COUPLING_MULTIPLIER, 0.0, 0.0, 0.0]),
                )
            else:
                ET.SubElement(
                    actuator,
                    "position",
                    name=f"motor_{leg.input_joint}",
                    joint=leg.input_joint,
                    kp=_num(settings.servo_kp),
                    kv=_num(settings.kv),
                    ctrlrange=_num(p.input_limits),
                    forcerange=_num([-p.effort, p.effort]),
                )
                home_ctrl.append(p.home_input)
    equality.extend(list(couplings))
    root.append(equality)
    root.append(actuator)
    keyframe = ET.SubElement(root, "keyframe")
    ET.SubElement(keyframe, "key", name="home", ctrl=_num(home_ctrl))
    tree = ET.ElementTree(root)
    ET.indent(tree, space="  ")
    return tree


def mjcf_xml(design: StackDesign, settings: MjcfSettings | None = None) -> str:
    """The MJCF text of ``design`` (UTF-8 XML with a declaration)."""
    tree = mjcf_tree(design, settings)
    body = ET.tostring(tree.getroot(), encoding="unicode")
    return "<?xml version='1.0' encoding='utf-8'?>\n" + body + "\n"


def write_mjcf(design: StackDesign, path: str | Path, settings: MjcfSettings | None = None) -> Path:
    """Write the MJCF of ``design`` to ``path`` (parent folders created); returns it."""
    text = mjcf_xml(design, settings)
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise RsrkitError(f"cannot write {path}: {exc.strerror}") from None
    return path


def motor_joints(design: StackDesign) -> tuple[str, ...]:
    """The actuated joints in actuator order (the sidecar's ``name_mot`` order)."""
    out = []
    for layer in stack_names(design.layers):
        if design.coupled and layer.layer > 1:
            break
        out += [leg.input_joint for leg in layer.legs]
    return tuple(out)


__all__ = [
    "MjcfSettings",
    "mjcf_tree",
    "mjcf_xml",
    "motor_joints",
    "write_mjcf",
]
