"""The default camera frames the whole mechanism, meshes included, for any robot, and the
floor grid lies under it: checked against every vertex of the visual meshes, placed by
Pinocchio, seen through a pinhole camera with meshcat's field of view."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit._compat import meshcat as meshcat_compat
from rsrkit.viz.explorer.channel import SceneChannel, visualizer
from rsrkit.viz.scene import ROOT, MechanismScene

from .conftest import EXTERNAL_DIR


def _vertices(mech: rsrkit.Mechanism, q: np.ndarray) -> np.ndarray:
    """World positions of every vertex of every visual mesh (and primitive centres) at q."""
    data, gdata = mech.model.createData(), mech.visual_model.createData()
    pin.updateGeometryPlacements(mech.model, data, mech.visual_model, gdata, q)
    points = []
    for gid, geom in enumerate(mech.visual_model.geometryObjects):
        pose = gdata.oMg[gid]
        local = geom.geometry.vertices() if hasattr(geom.geometry, "vertices") else np.zeros((1, 3))
        points.append(np.asarray(local) @ pose.rotation.T + pose.translation)
    return np.vstack(points)


@pytest.mark.parametrize("name", ["digit_like", "wl16_like", "rsr_double"])
def test_camera_sees_every_vertex_and_the_floor_is_below_them(name, monkeypatch):
    mech = rsrkit.load(name if name.startswith("rsr") else EXTERNAL_DIR / name)
    motors = mech.motor_values(mech.q0)
    shown = [mech.q0, mech.forward_kinematics(motors + 0.1 * mech.motor_units).q]
    cameras = []
    monkeypatch.setattr(
        meshcat_compat, "set_camera", lambda vis, eye, target: cameras.append((eye, target))
    )
    channel = SceneChannel()
    scene = MechanismScene(mech, visualizer(channel))
    scene.frame_camera(shown)
    eye, target = cameras[-1]
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    half = math.tan(math.radians(meshcat_compat.CAMERA_FOV_DEG) / 2.0)
    floor = channel.transform(f"/meshcat/{ROOT}/floor")[2, 3]
    for q in shown:
        points = _vertices(mech, q)
        depth = (points - eye) @ forward
        assert depth.min() > 0.0
        assert np.max(np.abs((points - eye) @ up) / depth) < half
        assert np.max(np.abs((points - eye) @ right) / depth) < half
        assert floor <= points[:, 2].min() + 1e-12
