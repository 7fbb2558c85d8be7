"""Every corpus URDF that rsrkit loads has its links where a second parser puts them:
yourdfpy's own forward kinematics of the file (no Pinocchio, no urdfdom) at seeded
configurations over the joint ranges, against the placements of rsrkit's model (Pinocchio's
URDF parser, then rsrkit's loader). Robots whose sidecar replaces joints (``joint_name``:
a revolute placeholder becomes a ball joint) are read differently by design and left to
tests/test_corpus_reference.py."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
import yaml
import yourdfpy

import rsrkit

from .robot_corpus import FULL_ONLY, ROBOTS, model_path
from .test_mjcf_kinematics import seeded_configuration


def _folders() -> list[str]:
    names = []
    for name in (*ROBOTS, *FULL_ONLY):
        path = model_path(name)
        if path is None or not (path / "robot.urdf").is_file():
            continue  # a generated or converted model: not a published URDF
        sidecar = yaml.safe_load((path / "robot.yaml").read_text())
        if not sidecar.get("joint_name"):
            names.append(name)
    return names


@pytest.mark.parametrize("name", _folders())
def test_links_are_where_yourdfpy_puts_them(name):
    path = model_path(name)
    try:
        mech = rsrkit.load(path)
    except rsrkit.RsrkitError:
        pytest.skip("refused at load (tests/test_corpus_rsrkit.py checks the refusal)")
    urdf = yourdfpy.URDF.load(
        str(path / "robot.urdf"),
        build_scene_graph=True,
        load_meshes=False,
        build_collision_scene_graph=False,
    )
    model, data = mech.model, mech.model.createData()
    moving = [j.name for j in urdf.robot.joints if j.type != "fixed" and j.mimic is None]
    assert set(moving) <= set(model.names)  # the premise: one Pinocchio joint per URDF joint
    base = model.getFrameId(urdf.base_link, pin.FrameType.BODY)
    rng = np.random.default_rng(8)
    for _ in range(3):
        q = seeded_configuration(model, rng)
        for c in mech.couplings:  # the followers where the mimic tags put them
            q[c.follower_q] = c.multiplier * q[c.leader_q] + c.offset
        cfg = []
        for joint_name in urdf.actuated_joint_names:
            joint = model.joints[model.getJointId(joint_name)]
            value = q[joint.idx_q : joint.idx_q + joint.nq]
            cfg.append(float(value[0]) if joint.nq == 1 else math.atan2(value[1], value[0]))
        urdf.update_cfg(np.array(cfg))
        pin.framesForwardKinematics(model, data, q)
        world_base = data.oMf[base]
        for link in urdf.link_map:
            expected = urdf.get_transform(frame_to=link, frame_from=urdf.base_link)
            got = (
                world_base.inverse() * data.oMf[model.getFrameId(link, pin.FrameType.BODY)]
            ).homogeneous
            assert np.abs(got - expected).max() < 1e-9, link
