"""Composite joints (an MJCF body with several joints) split into chains of one-dof joints
(rsrkit.core.io.composite): against Pinocchio's own composite model of the same file, at
seeded configurations, and against MuJoCo's body poses; and the Menagerie robots whose
couplings or motors are joints of such bodies (IIT SoftFoot, Stanford TidyBot) load."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.io.composite import split_composites
from rsrkit.core.io.mjcf import composite_parts

from .test_mjcf_convert import MESH, RICH
from .test_mjcf_kinematics import seeded_configuration

mujoco = pytest.importorskip("mujoco")

MJCF = Path(__file__).parent / "data" / "robots_mjcf"
TIDYBOT = MJCF / "menagerie_stanford_tidybot" / "tidybot.xml"
SOFTFOOT = MJCF / "menagerie_iit_softfoot" / "softfoot.xml"


@pytest.fixture(scope="module")
def rich(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("composite")
    (root / "assets").mkdir()
    (root / "assets" / "tet.obj").write_text(MESH)
    (root / "rich.xml").write_text(RICH)
    return root / "rich.xml"


@pytest.mark.parametrize("which", ["rich", "tidybot", "softfoot"])
def test_the_split_model_is_pinocchios_composite_model_joint_by_joint(which, rich):
    path = {"rich": rich, "tidybot": TIDYBOT, "softfoot": SOFTFOOT}[which]
    model = pin.buildModelFromMJCF(str(path))
    geometry = pin.buildGeomFromMJCF(model, str(path), pin.GeometryType.VISUAL)
    composites = [
        j for j in range(model.njoints) if model.joints[j].shortname() == "JointModelComposite"
    ]
    assert composites  # the premise: Pinocchio made composite joints of the file
    split, joint_of = split_composites(model.copy(), [geometry], composite_parts(path))
    assert (split.nq, split.nv) == (model.nq, model.nv)
    assert split.njoints == model.njoints + sum(
        len(model.joints[j].extract().joints) - 1 for j in composites
    )
    for parts in composite_parts(path).values():
        assert all(split.existJointName(name) for name in parts)
    for attr in ("lowerPositionLimit", "upperPositionLimit", "damping", "armature"):
        assert np.array_equal(getattr(split, attr), getattr(model, attr))
    reference = pin.buildGeomFromMJCF(model, str(path), pin.GeometryType.VISUAL)
    data, split_data = model.createData(), split.createData()
    geometry_data, reference_data = geometry.createData(), reference.createData()
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = seeded_configuration(model, rng)
        pin.framesForwardKinematics(model, data, q)
        pin.framesForwardKinematics(split, split_data, q)
        for j in range(1, model.njoints):  # each joint where its last part is
            assert data.oMi[j].isApprox(split_data.oMi[joint_of[j]], 1e-12)
        for i, frame in enumerate(model.frames):
            if frame.type != pin.FrameType.JOINT:
                other = split.getFrameId(frame.name, frame.type)
                assert data.oMf[i].isApprox(split_data.oMf[other], 1e-12), frame.name
        pin.updateGeometryPlacements(model, data, reference, reference_data)
        pin.updateGeometryPlacements(split, split_data, geometry, geometry_data)
        for a, b in zip(reference_data.oMg, geometry_data.oMg, strict=True):
            assert a.isApprox(b, 1e-12)
        v = rng.uniform(-1, 1, model.nv)
        assert np.allclose(
            pin.rnea(model, data, q, v, 0 * v), pin.rnea(split, split_data, q, v, 0 * v), atol=1e-10
        )


def test_tidybots_base_joints_are_motors_where_mujoco_puts_them():
    mech = rsrkit.load(TIDYBOT)
    assert {"joint_x", "joint_y", "joint_th"} <= set(mech.actuation.motors)
    m = mujoco.MjModel.from_xml_path(str(TIDYBOT))
    d = mujoco.MjData(m)
    motors = mech.motor_values(mech.q0)
    lo, hi = mech.motor_bounds
    sol = mech.forward_kinematics(np.clip(motors + 0.05, lo, hi))
    d.qpos[:] = m.qpos0
    for j in range(1, mech.model.njoints):
        joint = mech.model.joints[j]
        adr = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, mech.model.names[j])]
        d.qpos[adr : adr + joint.nq] = sol.q[joint.idx_q : joint.idx_q + joint.nq]
    mujoco.mj_kinematics(m, d)
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, sol.q)
    for b in range(1, m.nbody):
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b)
        frame = mech.model.getFrameId(name, pin.FrameType.BODY)
        assert np.abs(data.oMf[frame].translation - d.xpos[b]).max() < 1e-9, name
