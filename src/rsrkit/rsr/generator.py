"""Generate the URDF and loop sidecar of a 3-RSR stack from its parameters.

Built on yourdfpy's dataclasses (no xacro, no XML templates). The URDF is a tree
(docs/mechanisms.md): each layer's platform floats on the link below it, every leg is
cut at its knee, and the knee frames ``closedloop<k>_A`` (lower link) and
``closedloop<k>_B`` (upper link) are closed by a 3-D point constraint listed in the
sidecar. In a coupled stack, each upper layer's input revolute mimics the output
revolute of the layer below with multiplier -1, so that its input equals the lower
input in the designed (mirror) assembly mode.

Every number is written in rsrkit's canonical form (``rsrkit._canonical``), so a
design gives the same bytes on every CPU; the sidecar's home values are rounded here
already, so that a model built in memory equals the folder loaded from disk.
"""

from __future__ import annotations

import colorsys
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import yourdfpy as yd

from .._canonical import canonical_angle
from .._compat.yourdfpy import write_urdf_xml
from ..core.io.sidecar import LoopSidecar
from .bodies import Primitive, body_inertia, disc, lower_link, upper_link
from .layout import LEGS_PER_LAYER, anchor_placement, level_pose, motor_names, stack_names
from .parameters import LayerParameters, StackDesign

__all__ = [
    "BASE_RGBA",
    "COUPLING_MULTIPLIER",
    "COUPLING_OFFSET",
    "LAYER_HUES",
    "GeneratedModel",
    "build_robot",
    "generate",
    "layer_rgba",
]


#: Hue of each layer's material (cycled for tall stacks); the base is grey.
LAYER_HUES = (0.58, 0.08, 0.33, 0.78, 0.0, 0.15)
BASE_RGBA = (0.55, 0.55, 0.55, 1.0)

#: Multiplier of the coupling mimic: beta'_i = -q(passive_i of the layer below).
COUPLING_MULTIPLIER = -1.0
COUPLING_OFFSET = 0.0


@dataclass(frozen=True)
class GeneratedModel:
    """What the generator writes for one mechanism.

    Attributes:
        name: model name (also the URDF robot name and the folder name).
        urdf_xml: the robot.urdf text.
        sidecar: the robot.yaml contents.
    """

    name: str
    urdf_xml: str
    sidecar: LoopSidecar


def layer_rgba(layer: int, part: str) -> tuple[float, float, float, float]:
    """Colour of a layer's links (``part="link"``) or platform (``part="platform"``)."""
    hue = LAYER_HUES[(layer - 1) % len(LAYER_HUES)]
    light, sat = (0.45, 0.75) if part == "link" else (0.72, 0.55)
    r, g, b = colorsys.hls_to_rgb(hue, light, sat)
    return (round(r, 4), round(g, 4), round(b, 4), 1.0)


def _material(name: str, rgba: tuple[float, ...]) -> yd.Material:
    return yd.Material(name=name, color=yd.Color(rgba=np.array(rgba)))


def _link(name: str, primitives: list[Primitive], params: LayerParameters, material: yd.Material):
    visuals, collisions = [], []
    for k, p in enumerate(primitives):
        if p.shape == "sphere":
            geometry = yd.Geometry(sphere=yd.Sphere(radius=p.radius))
        else:
            geometry = yd.Geometry(cylinder=yd.Cylinder(radius=p.radius, length=p.length))
        origin = p.placement.homogeneous
        visuals.append(
            yd.Visual(
                name=f"{name}_{p.role}{k}",
                origin=origin,
                geometry=geometry,
                material=yd.Material(name=material.name),
            )
        )
        collisions.append(
            yd.Collision(name=f"{name}_{p.role}{k}", origin=origin, geometry=geometry)
        )
    inertia = body_inertia(primitives, params.density)
    inertial = yd.Inertial(
        origin=pin.SE3(np.eye(3), inertia.lever).homogeneous,
        mass=float(inertia.mass),
        inertia=np.array(inertia.inertia),
    )
    return yd.Link(name=name, inertial=inertial, visuals=visuals, collisions=collisions)


def _frame_link(name: str) -> yd.Link:
    return yd.Link(name=name)


def _revolute(name, parent, child, placement: pin.SE3, limits, params, mimic=None) -> yd.Joint:
    return yd.Joint(
        name=name,
        type="revolute",
        parent=parent,
        child=child,
        origin=placement.homogeneous,
        axis=np.array([0.0, 1.0, 0.0]),
        limit=yd.Limit(
            effort=params.effort, velocity=params.velocity, lower=limits[0], upper=limits[1]
        ),
        mimic=mimic,
    )


def build_robot(design: StackDesign) -> tuple[yd.Robot, LoopSidecar]:
    """The yourdfpy Robot of ``design`` and its loop sidecar."""
    p = design.layer
    R, Rp = p.radii
    home = level_pose(R, Rp, p.link_length, p.home_input)
    names = stack_names(design.layers)
    knee = pin.SE3(np.eye(3), np.array([-p.link_length, 0.0, 0.0]))

    materials = [_material("base", BASE_RGBA)]
    links = [_link(names[0].base_link, disc(p.base_radius, p), p, materials[0])]
    joints: list[yd.Joint] = []
    loops, home_q = [], {}
    for layer in names:
        link_mat = _material(f"layer{layer.layer}", layer_rgba(layer.layer, "link"))
        plate_mat = _material(f"layer{layer.layer}_platform", layer_rgba(layer.layer, "platform"))
        materials += [link_mat, plate_mat]
        base_radius = R if layer.layer == 1 else Rp
        links.append(_link(layer.platform_link, disc(Rp, p), p, plate_mat))
        joints.append(
            yd.Joint(
                name=layer.platform_joint,
                type="floating",
                parent=layer.base_link,
                child=layer.platform_link,
                origin=pin.SE3(np.eye(3), np.array([0.0, 0.0, home.height])).homogeneous,
            )
        )
        for i, leg in enumerate(layer.legs):
            mimic = None
            if design.coupled and layer.layer > 1:
                leader = names[layer.layer - 2].legs[i].passive_joint
                mimic = yd.Mimic(
                    joint=leader, multiplier=COUPLING_MULTIPLIER, offset=COUPLING_OFFSET
                )
            links.append(_link(leg.lower_link, lower_link(p), p, link_mat))
            links.append(_link(leg.upper_link, upper_link(p), p, link_mat))
            joints.append(
                _revolute(
                    leg.input_joint,
                    layer.base_link,
                    leg.lower_link,
                    anchor_placement(i, base_radius),
                    p.input_limits,
                    p,
                    mimic,
                )
            )
            joints.append(
                _revolute(
                    leg.passive_joint,
                    layer.platform_link,
                    leg.upper_link,
                    anchor_placement(i, Rp),
                    p.passive_limits,
                    p,
                )
            )
            for frame, parent in ((leg.frame_a, leg.lower_link), (leg.frame_b, leg.upper_link)):
                links.append(_frame_link(frame))
                joints.append(
                    yd.Joint(
                        name=f"{frame}_fixed",
                        type="fixed",
                        parent=parent,
                        child=frame,
                        origin=knee.homogeneous,
                    )
                )
            loops.append((leg.frame_a, leg.frame_b))
            # as robot.yaml writes them, so that a built model equals the loaded folder
            home_q[leg.input_joint] = canonical_angle(p.home_input)
            home_q[leg.passive_joint] = canonical_angle(home.passive_angle)

    robot = yd.Robot(name=design.name, links=links, joints=joints, materials=materials)
    sidecar = LoopSidecar(
        closed_loop=tuple(loops),
        types=("3d",) * len(loops),
        motors=motor_names(design.layers, design.coupled),
        design={
            "layers": design.layers,
            "coupled": design.coupled,
            "legs_per_layer": LEGS_PER_LAYER,
            "parameters": p.as_dict(),
        },
        home=home_q,
    )
    return robot, sidecar


def generate(design: StackDesign) -> GeneratedModel:
    """URDF text and sidecar of ``design``."""
    robot, sidecar = build_robot(design)
    return GeneratedModel(name=design.name, urdf_xml=write_urdf_xml(robot), sidecar=sidecar)
