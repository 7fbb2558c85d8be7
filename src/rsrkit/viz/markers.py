"""What the viewer draws beside the bodies: frame triads, knee markers, screw axes.

Triads (x red, y green, z blue) follow the world frame and each platform frame; knee
markers are translucent spheres around the loop-closure points (the spherical
joints); screw axes are drawn once, in the world frame, at the displayed
configuration. Sizes scale with the mechanism (``size``, about its base radius).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import meshcat
import meshcat.geometry as mg
import numpy as np
import pinocchio as pin

from ..core.analysis.screw_axes import ScrewAxis
from ..core.frames import frame_id
from ..core.mechanism import Mechanism

__all__ = [
    "AXIS_COLOURS",
    "GRID_COLOUR",
    "GRID_HALF_WIDTH",
    "HELIX_RADIUS",
    "KNEE_COLOUR",
    "KNEE_RADIUS",
    "SCREW_COLOURS",
    "SCREW_LENGTH",
    "SCREW_RADIUS",
    "TRIAD_LENGTH",
    "TRIAD_RADIUS",
    "FrameMarker",
    "SceneMarkers",
    "draw_screw_axes",
    "floor_grid",
    "screw_node",
    "screw_pose",
]


#: Colours (0xRRGGBB) of the triad axes, the knee markers, the two kinds of screw and
#: the floor grid (rsrkit.viz.legend says what each means). Twists are teal, not green:
#: green is the triads' y axis and the third layer's colour.
AXIS_COLOURS = (0xE02020, 0x20B020, 0x2040E0)
KNEE_COLOUR = 0xFFD020
SCREW_COLOURS = {"twist": 0x00A8A0, "wrench": 0xD01890}
GRID_COLOUR = 0xC8C8C8

#: Proportions relative to the mechanism size.
TRIAD_LENGTH = 1.25
TRIAD_RADIUS = 0.025
KNEE_RADIUS = 0.16
SCREW_LENGTH = 3.0
SCREW_RADIUS = 0.015
HELIX_RADIUS = 0.12
GRID_HALF_WIDTH = 3.0

_Y = np.array([0.0, 1.0, 0.0])  # axis of meshcat's (three.js) cylinders


def _along(direction: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """4x4 pose taking three.js's cylinder axis (y) onto ``direction``, centred at ``centre``."""
    rotation = pin.Quaternion.FromTwoVectors(_Y, np.asarray(direction, dtype=float))
    return pin.SE3(rotation.toRotationMatrix(), np.asarray(centre, dtype=float)).homogeneous


def _material(colour: int, opacity: float = 1.0) -> mg.MeshLambertMaterial:
    return mg.MeshLambertMaterial(color=colour, opacity=opacity)


@dataclass(frozen=True)
class FrameMarker:
    """A marker that follows a model frame.

    Attributes:
        path: node path under the visualizer root.
        frame: model frame id followed.
        orientation: True to follow the frame's rotation (triads), False for its
            origin only (knee spheres).
    """

    path: str
    frame: int
    orientation: bool


class SceneMarkers:
    """Triads of the world and platform frames, and knee markers, of one mechanism."""

    def __init__(self, mech: Mechanism, root: str, size: float, triads=True, knees=True):
        self.size = float(size)
        model = mech.model
        markers = []
        if triads:
            # Not "<root>/frames": Pinocchio's visualizer owns that group and hides it.
            markers.append(FrameMarker(f"{root}/triads/world", 0, True))
            for name in mech.end_effectors:
                markers.append(FrameMarker(f"{root}/triads/{name}", frame_id(model, name), True))
        if knees:
            for k, closure in enumerate(mech.closures, start=1):
                frame = frame_id(model, closure.frame_a)
                markers.append(FrameMarker(f"{root}/knees/knee{k}", frame, False))
        self.markers: tuple[FrameMarker, ...] = tuple(markers)

    def load(self, vis: meshcat.Visualizer) -> None:
        """Create the marker objects in the viewer."""
        length, radius = TRIAD_LENGTH * self.size, TRIAD_RADIUS * self.size
        for marker in self.markers:
            node = vis[marker.path]
            if marker.orientation:
                for axis, colour in enumerate(AXIS_COLOURS):
                    direction = np.eye(3)[axis]
                    part = node["xyz"[axis]]
                    part.set_object(mg.Cylinder(length, radius), _material(colour))
                    part.set_transform(_along(direction, 0.5 * length * direction))
            else:
                node.set_object(mg.Sphere(KNEE_RADIUS * self.size), _material(KNEE_COLOUR, 0.45))

    def extent(self, data: pin.Data) -> np.ndarray:
        """Points (k, 3) [m] that the markers reach: knee centres and triad tips."""
        points = []
        for marker in self.markers:
            pose = data.oMf[marker.frame]
            points.append(pose.translation)
            if marker.orientation:
                tips = pose.translation[:, None] + TRIAD_LENGTH * self.size * pose.rotation
                points.extend(tips.T)
        return np.array(points).reshape(-1, 3)

    def transforms(self, data: pin.Data) -> dict[str, np.ndarray]:
        """World poses (4x4) of the marker nodes; ``data.oMf`` must be up to date."""
        out = {}
        for marker in self.markers:
            pose = data.oMf[marker.frame]
            if marker.orientation:
                out[marker.path] = pose.homogeneous
            else:
                out[marker.path] = pin.SE3(np.eye(3), pose.translation).homogeneous
        return out


def screw_node(path: str, axis: ScrewAxis, index: int) -> str:
    """Node path of a screw axis under ``path``: its name (or ``screw<k>``) and kind."""
    return f"{path}/{axis.name or f'screw{index + 1}'}_{axis.kind}"


def screw_pose(axis: ScrewAxis) -> np.ndarray:
    """4x4 world pose of a screw axis's node: origin on its point, local y along it."""
    return _along(axis.direction, axis.point)


def draw_screw_axes(
    vis: meshcat.Visualizer, path: str, axes: Sequence[ScrewAxis], size: float
) -> None:
    """Draw ``axes`` under ``path`` (replacing what was there), in the world frame.

    A finite-pitch screw is a rod of length ``SCREW_LENGTH * size`` centred on its
    point, with an arrowhead on its direction and, for a non-zero pitch, a helix whose
    handedness and advance show the pitch. An infinite-pitch screw (a translation or a
    couple) is a free vector: an arrow starting at its point. Each axis is one node
    placed by [`screw_pose`][] (its parts are fixed in it), so that an animation moves
    it with one transform per key frame.
    """
    vis[path].delete()
    length, radius = SCREW_LENGTH * size, SCREW_RADIUS * size
    head = 8.0 * radius
    y = np.array([0.0, 1.0, 0.0])
    for k, axis in enumerate(axes):
        node = vis[screw_node(path, axis, k)]
        colour = SCREW_COLOURS[axis.kind]
        start = 0.0 if axis.infinite_pitch else -0.5 * length
        node.set_transform(screw_pose(axis))
        node["rod"].set_object(mg.Cylinder(length - head, radius), _material(colour))
        node["rod"].set_transform(_along(y, (start + 0.5 * (length - head)) * y))
        cone = mg.Cylinder(head, radiusTop=0.0, radiusBottom=3.0 * radius)
        node["head"].set_object(cone, _material(colour))
        node["head"].set_transform(_along(y, (start + length - 0.5 * head) * y))
        if not axis.infinite_pitch and axis.pitch != 0.0:
            node["helix"].set_object(_helix(axis.pitch, length, HELIX_RADIUS * size, colour))


def _helix(pitch: float, length: float, radius: float, colour: int) -> mg.Line:
    """Three turns around the node's y axis; one turn advances 2 pi |pitch| (shown up to
    ``length``), right-handed for a positive pitch."""
    turn = min(2.0 * math.pi * abs(pitch), length / 3.0)
    angle = np.linspace(0.0, 3 * 2.0 * math.pi, 180)
    if pitch < 0.0:
        angle = -angle
    advance = np.abs(angle) / (2.0 * math.pi) * turn - 1.5 * turn
    # Right-handed about +y: from z toward x.
    points = np.stack([radius * np.sin(angle), advance, radius * np.cos(angle)])
    return mg.Line(mg.PointsGeometry(points.astype(np.float32)), mg.LineBasicMaterial(color=colour))


def floor_grid(size: float) -> mg.LineSegments:
    """A light square grid on the world plane z = 0, about ``2 GRID_HALF_WIDTH size`` wide
    (``size``: the scene's size [m]), with cells of a round length (1, 2 or 5 times a
    power of ten metres) near ``size / 2``."""
    target = size / 2.0
    power = 10.0 ** math.floor(math.log10(target))
    cell = min((m * power for m in (1.0, 2.0, 5.0, 10.0)), key=lambda c: abs(c - target))
    n = max(1, round(GRID_HALF_WIDTH * size / cell))
    ticks = cell * np.arange(-n, n + 1)
    edge = n * cell
    segments = []
    for t in ticks:
        segments += [[t, -edge, 0.0], [t, edge, 0.0], [-edge, t, 0.0], [edge, t, 0.0]]
    points = np.array(segments, dtype=np.float32).T
    return mg.LineSegments(mg.PointsGeometry(points), mg.LineBasicMaterial(color=GRID_COLOUR))
