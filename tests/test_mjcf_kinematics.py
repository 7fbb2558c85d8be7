"""Every MJCF robot of the corpus that rsrkit loads has its bodies where MuJoCo puts them,
at seeded configurations all over the joint ranges (not only at ``qpos0``, where a joint
turning about the wrong point does not show): the tree rsrkit builds through Pinocchio's
parser, its workarounds and the composite-joint split, against MuJoCo's own forward
kinematics of the file."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.errors import RsrkitError

from .robot_corpus import MJCF_ROBOTS, model_path

mujoco = pytest.importorskip("mujoco")


def _qpos(m, mech: rsrkit.Mechanism, q: np.ndarray) -> np.ndarray:
    """MuJoCo's qpos of rsrkit's q, joint by joint by name (quaternions w x y z)."""
    qpos = np.array(m.qpos0)
    model = mech.model
    for j in range(1, model.njoints):
        joint = model.joints[j]
        k = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, model.names[j])
        adr = m.jnt_qposadr[k if k >= 0 else 0]  # Pinocchio names a free joint itself
        value = q[joint.idx_q : joint.idx_q + joint.nq]
        if joint.nq in (4, 7):
            value = np.concatenate([value[:-4], value[-1:], value[-4:-1]])
        qpos[adr : adr + joint.nq] = value
    return qpos


def seeded_configuration(model: pin.Model, rng: np.random.Generator) -> np.ndarray:
    """A configuration from ``rng``: every coordinate moved by up to 1 (rad or m) from
    neutral, then each one-coordinate joint uniform in its range (clipped to +-pi)."""
    q = pin.integrate(model, pin.neutral(model), rng.uniform(-1.0, 1.0, model.nv))
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if joint.nq == 1:
            lo = max(model.lowerPositionLimit[joint.idx_q], -np.pi)
            hi = min(model.upperPositionLimit[joint.idx_q], np.pi)
            q[joint.idx_q] = rng.uniform(lo, hi)
    return q


@pytest.mark.parametrize("name", MJCF_ROBOTS)
def test_bodies_are_where_mujoco_puts_them(name):
    path = model_path(name)
    try:
        mech = rsrkit.load(path)
    except RsrkitError:
        pytest.skip("refused at load (tests/test_corpus_rsrkit.py checks the refusal)")
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    model, data = mech.model, mech.model.createData()
    rng = np.random.default_rng(5)
    for _ in range(3):
        q = seeded_configuration(model, rng)
        d.qpos[:] = _qpos(m, mech, q)
        mujoco.mj_kinematics(m, d)
        pin.framesForwardKinematics(model, data, q)
        for b in range(1, m.nbody):
            body = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b)
            if not model.existFrame(body, pin.FrameType.BODY):
                continue  # a body Pinocchio merges (a jointless child): its frame is kept
            placement = data.oMf[model.getFrameId(body, pin.FrameType.BODY)]
            assert np.abs(placement.translation - d.xpos[b]).max() < 1e-9, body
            assert np.abs(placement.rotation - d.xmat[b].reshape(3, 3)).max() < 1e-9, body
