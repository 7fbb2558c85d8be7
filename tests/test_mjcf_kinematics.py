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


def _loaded(name: str):
    """(rsrkit's mechanism, MuJoCo's model and data) of a corpus MJCF file; a skip when
    rsrkit refuses it."""
    path = model_path(name)
    try:
        mech = rsrkit.load(path)
    except RsrkitError:
        pytest.skip("refused at load (tests/test_corpus_rsrkit.py checks the refusal)")
    m = mujoco.MjModel.from_xml_path(str(path))
    return mech, m, mujoco.MjData(m)


@pytest.mark.parametrize("name", MJCF_ROBOTS)
def test_bodies_are_where_mujoco_puts_them(name):
    mech, m, d = _loaded(name)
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


def _mujoco_connects(m, d) -> list[tuple[np.ndarray, np.ndarray]]:
    """World positions of both ends of every connect equality, as MuJoCo computes them."""
    ends = []
    for k in range(m.neq):
        if m.eq_type[k] != mujoco.mjtEq.mjEQ_CONNECT:
            continue
        one, two = m.eq_obj1id[k], m.eq_obj2id[k]
        if m.eq_objtype[k] == mujoco.mjtObj.mjOBJ_SITE:
            ends.append((d.site_xpos[one].copy(), d.site_xpos[two].copy()))
            continue
        a = d.xpos[one] + d.xmat[one].reshape(3, 3) @ m.eq_data[k, 0:3]
        b = d.xpos[two] + d.xmat[two].reshape(3, 3) @ m.eq_data[k, 3:6]
        ends.append((a, b))
    return ends


@pytest.mark.parametrize("name", MJCF_ROBOTS)
def test_loop_anchors_are_where_mujoco_puts_them(name):
    """Each end of every connect, at seeded configurations where the loops are open: a
    connect's anchor is in body1's frame (Pinocchio 4.1 reads it in body1's joint frame,
    which differs for a joint with a pos or a jointless body1)."""
    mech, m, d = _loaded(name)
    model, data = mech.model, mech.model.createData()
    ours = [c for c in mech.closures if c.frame_a.startswith("mjcf_connect")]
    rng = np.random.default_rng(6)
    for _ in range(3):
        q = seeded_configuration(model, rng)
        d.qpos[:] = _qpos(m, mech, q)
        mujoco.mj_kinematics(m, d)
        theirs = _mujoco_connects(m, d)
        assert len(theirs) == len(ours)
        pin.framesForwardKinematics(model, data, q)
        for closure in ours:
            a = data.oMf[model.getFrameId(closure.frame_a)].translation
            b = data.oMf[model.getFrameId(closure.frame_b)].translation
            gaps = [max(np.abs(a - x).max(), np.abs(b - y).max()) for x, y in theirs]
            assert min(gaps) < 1e-9, (closure.frame_a, min(gaps))


#: A connect whose body1 has no joint of its own (welded to ``arm``, offset and turned)
#: and whose other end's joint has a pos: the two cases Pinocchio 4.1 misreads.
OFFSET_CONNECT = """<mujoco model="offset_connect">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base">
      <geom type="sphere" size="0.01" mass="1"/>
      <body name="arm">
        <joint name="crank" type="hinge" axis="0 0 1" pos="0 0.02 0"/>
        <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.005" mass="0.1"/>
        <body name="tip" pos="0.1 0 0" euler="0 0 0.5">
          <geom type="sphere" size="0.005" mass="0.01"/>
        </body>
      </body>
      <body name="rocker" pos="0.1 0.15 0">
        <joint name="pivot" type="hinge" axis="0 0 1" pos="0.01 0 0"/>
        <geom type="capsule" fromto="0 0 0 0 -0.15 0" size="0.005" mass="0.1"/>
        <body name="link" pos="0 -0.15 0">
          <joint name="knee" type="hinge" axis="0 0 1"/>
          <geom type="capsule" fromto="0 0 0 0 0.05 0" size="0.005" mass="0.1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect body1="tip" body2="link" anchor="0.02 0 0"/>
  </equality>
  <actuator><motor joint="crank"/></actuator>
</mujoco>
"""


def test_a_connect_on_a_jointless_offset_body_is_read_where_mujoco_has_it(tmp_path):
    path = tmp_path / "offset_connect.xml"
    path.write_text(OFFSET_CONNECT)
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    (expected,) = _mujoco_connects(m, d)
    mech = rsrkit.load(path)
    (closure,) = mech.closures
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, pin.neutral(mech.model))
    a = data.oMf[mech.model.getFrameId(closure.frame_a)].translation
    assert np.abs(a - expected[0]).max() < 1e-12
    sol = mech.forward_kinematics(mech.motor_values(mech.q0) + 0.03)  # a moved closed pose
    d.qpos[:] = _qpos(m, mech, sol.q)
    mujoco.mj_kinematics(m, d)
    ((x, y),) = _mujoco_connects(m, d)
    assert np.abs(x - y).max() < 1e-12  # MuJoCo finds the loop rsrkit closed, closed


def test_a_default_joint_pos_reaches_the_joints_of_included_files(tmp_path):
    """A class's joint pos applies to the bodies an <include> brings in (MuJoCo inserts
    the file's text): there too the joint turns about it, where MuJoCo turns it."""
    (tmp_path / "arm.xml").write_text(
        """<mujocoinclude>
  <body name="arm">
    <joint name="shoulder" type="hinge" class="offset"/>
    <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.005" mass="0.1"/>
    <body name="hand" pos="0.1 0 0"><geom type="sphere" size="0.01" mass="0.1"/></body>
  </body>
</mujocoinclude>
"""
    )
    path = tmp_path / "main.xml"
    path.write_text(
        """<mujoco model="included">
  <default><default class="offset"><joint axis="0 0 1" pos="0 0.03 0"/></default></default>
  <worldbody><body name="base"><geom type="sphere" size="0.01" mass="1"/>
    <include file="arm.xml"/>
  </body></worldbody>
  <actuator><motor joint="shoulder"/></actuator>
</mujoco>
"""
    )
    mech = rsrkit.load(path)
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    q = np.array([0.7])
    d.qpos[:] = q
    mujoco.mj_kinematics(m, d)
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, q)
    hand = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "hand")
    placement = data.oMf[mech.model.getFrameId("hand", pin.FrameType.BODY)]
    assert np.abs(placement.translation - d.xpos[hand]).max() < 1e-12


@pytest.mark.parametrize("anchor", ["0.02 0", "0.02 0 nan", "a b c", "0.02 0 0 5"])
def test_a_malformed_connect_anchor_is_refused_in_one_line(anchor, tmp_path, capsys):
    """Pinocchio 4.1 reads a short or malformed anchor without a word; rsrkit names it."""
    from rsrkit.cli import main

    path = tmp_path / "bad.xml"
    path.write_text(OFFSET_CONNECT.replace('anchor="0.02 0 0"', f'anchor="{anchor}"'))
    with pytest.raises(rsrkit.ModelFormatError, match="must hold 3 finite numbers"):
        rsrkit.load(path)
    assert main(["dof", "--model", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"<connect anchor={anchor!r}>" in err[0]


@pytest.mark.parametrize(
    "old, new, named",
    [
        ('pos="0 0.02 0"/>', 'pos="0 0.02"/>', "<joint pos='0 0.02'>"),
        ('axis="0 0 1" pos="0 0.02 0"', 'axis="0 0 x" pos="0 0.02 0"', "<joint axis='0 0 x'>"),
        ('euler="0 0 0.5"', 'euler="0 0.5"', "<body euler='0 0.5'>"),
        ('size="0.01" mass="1"', 'size="0.01" mass="1 2"', "<geom mass='1 2'>"),
    ],
)
def test_a_malformed_number_pinocchio_would_take_is_refused_naming_it(old, new, named, tmp_path):
    """MuJoCo refuses these files; Pinocchio 4.1 reads them without a word."""
    assert old in OFFSET_CONNECT  # the premise: the valid file holds the value replaced
    path = tmp_path / "bad.xml"
    path.write_text(OFFSET_CONNECT.replace(old, new, 1))
    with pytest.raises(rsrkit.ModelFormatError, match="must hold"):
        rsrkit.load(path)
    with pytest.raises(rsrkit.ModelFormatError) as caught:
        rsrkit.load(path)
    assert named in str(caught.value)
    with pytest.raises(ValueError):  # MuJoCo's own parser refuses the file too
        mujoco.MjModel.from_xml_path(str(path))
