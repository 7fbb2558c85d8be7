"""A limited MJCF ``ball`` joint's range is a cone, and rsrkit checks it as MuJoCo does.

MuJoCo limits the rotation angle of a limited ball (the angle of its quaternion) to the
second number of its ``range`` (``"0 theta"``, in the compiler's angle unit). Pinocchio
4.1's MJCF parser drops it: the quaternion keeps the limits +-1.01 whatever the range,
and rsrkit's limit checks looked at one-dof joints only, so forward kinematics returned a
configuration MuJoCo holds outside the limit (ball angle 0.6 rad, cone 0.5236 rad) as
``within_limits``. The reference is MuJoCo's compiled model (``jnt_range``,
``jnt_limited``) and, at a configuration, the ball's angle 2 acos(|w|) of its qpos
quaternion and the limit rows MuJoCo instantiates there (``MjData.nl``).

The quaternion joints' other loss: the home keyframe's ball and free-joint values, which
the home search ignored (it read hinges and slides), are where it starts now, checked
against MuJoCo's placements at the keyframe.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rsrkit
from rsrkit.core.model.limits import ball_cone
from rsrkit.core.solve.forward import python_forward_kinematics
from rsrkit.errors import JointLimitError, ModelFormatError

from .test_corpus_mjcf import MJCF as MJCF_DIR

mujoco = pytest.importorskip("mujoco", reason="MuJoCo is not installed (it is in [dev])")

_GEOM = '<geom type="sphere" size="0.05" mass="1"/>'


def _chain(ball: str, compiler: str = "", defaults: str = "") -> str:
    """A hinge (the motor) and a ball below it."""
    return f"""<mujoco model="chain">{compiler}{defaults}
<worldbody><body name="base">{_GEOM}
  <body name="link1" pos="0 0 0.2"><joint name="j1" axis="0 0 1" range="-90 90"/>{_GEOM}
    <body name="link2" pos="0 0 0.2">{ball}{_GEOM}</body>
  </body>
</body></worldbody>
<actuator><motor joint="j1"/></actuator>
</mujoco>"""


#: A motor hinge about z and a ball at the same point, welded together: the ball turns
#: with the motor, its angle is |motor| (cone: 30 degrees = 0.5236 rad).
WELDED = f"""<mujoco model="welded">
<worldbody><body name="base">{_GEOM}
  <body name="arm"><joint name="drive" axis="0 0 1" range="-90 90"/>
    <geom type="box" size="0.2 0.02 0.02" pos="0.2 0 0" mass="1"/></body>
  <body name="cup"><joint name="ball" type="ball" range="0 30"/>
    <geom type="box" size="0.02 0.2 0.02" pos="0 0.2 0" mass="1"/></body>
</body></worldbody>
<equality><weld body1="cup" body2="arm"/></equality>
<actuator><motor joint="drive"/></actuator>
</mujoco>"""


def _write(tmp_path, text: str):
    path = tmp_path / "robot.xml"
    path.write_text(text)
    return path


def _mujoco_cones(mj) -> dict[str | None, float | None]:
    """Each ball joint's cone [rad] as MuJoCo compiles it (None: not limited)."""
    out: dict[str, float | None] = {}
    for j in range(mj.njnt):
        if int(mj.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_BALL):
            name = mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_JOINT, j)
            out[name] = float(mj.jnt_range[j][1]) if mj.jnt_limited[j] else None
    return out


def _rsrkit_cones(mech) -> dict[str, float | None]:
    model = mech.closed_loop.model
    return {
        model.names[j]: ball_cone(model, model.joints[j])
        for j in range(1, model.njoints)
        if model.joints[j].nq == 4
    }


@pytest.mark.parametrize(
    "ball, compiler, defaults",
    [
        ('<joint name="b" type="ball" range="0 30" limited="true"/>', "", ""),
        ('<joint name="b" type="ball" range="0 30"/>', '<compiler autolimits="true"/>', ""),
        ('<joint name="b" type="ball" range="0 0.7"/>', '<compiler angle="radian"/>', ""),
        ('<joint name="b" type="ball"/>', "", '<default><joint range="0 45"/></default>'),
        ('<joint name="b" type="ball" range="0 30" limited="false"/>', "", ""),
        ('<joint name="b" type="ball"/>', "", ""),
        ('<joint name="b" type="ball" range="0 200"/>', "", ""),  # a cone of pi or more
        ('<joint type="ball" range="0 20"/>', "", ""),  # unnamed
    ],
)
def test_a_balls_cone_is_mujocos(tmp_path, ball, compiler, defaults):
    """The cone rsrkit holds for each ball is MuJoCo's jnt_range[1] where jnt_limited (and
    below pi), none otherwise; Pinocchio alone keeps +-1.01 on the quaternion."""
    path = _write(tmp_path, _chain(ball, compiler, defaults))
    mj = mujoco.MjModel.from_xml_path(str(path))
    want = {k: (v if v is not None and v < math.pi else None) for k, v in _mujoco_cones(mj).items()}
    mech = rsrkit.load(path, respect_limits=False)
    got = _rsrkit_cones(mech)
    assert len(got) == len(want)  # by their place: an unnamed ball has no name in MuJoCo
    for mine, angle in zip(got.values(), want.values(), strict=True):
        assert mine == (None if angle is None else pytest.approx(angle, rel=1e-15, abs=0))
    limits = mech.closed_loop.joint_limits
    assert limits.cone_rows.size == sum(v is not None for v in want.values())


def test_forward_kinematics_refuses_a_ball_outside_mujocos_cone(tmp_path):
    """At motor 0.4 rad the ball is within its 30 degree cone (MuJoCo: no limit row), at
    0.6 rad outside it (MuJoCo instantiates its limit): FK, on the native path and the
    Python one, refuses the second, naming the joint, its angle and the cone in rad, and
    without respect_limits returns it as outside; the batch agrees."""
    path = _write(tmp_path, WELDED)
    mj = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(mj)
    cone = float(mj.jnt_range[1][1])
    mech = rsrkit.load(path)
    free = rsrkit.load(path, respect_limits=False)

    def mujoco_view(q):
        x, y, z, w = q[1:5]  # Pinocchio's quaternion order; MuJoCo's is w, x, y, z
        data.qpos[:] = [q[0], w, x, y, z]
        mujoco.mj_forward(mj, data)
        return 2.0 * math.acos(min(1.0, abs(w))), int(data.nl)

    for fk in (mech.forward_kinematics, lambda m: python_forward_kinematics(mech.closed_loop, m)):
        sol = fk([0.4])
        angle, rows = mujoco_view(sol.q)
        assert sol.within_limits and angle <= cone and rows == 0
        with pytest.raises(JointLimitError, match=r"ball joint ball is rotated by 0\.6 rad") as e:
            fk([0.6])
        assert "outside its cone of 0.523599 rad" in str(e.value)
        assert e.value.joint == "ball" and e.value.upper == cone
    outside = free.forward_kinematics([0.6])
    angle, rows = mujoco_view(outside.q)
    assert angle == pytest.approx(0.6, abs=1e-12) and angle > cone and rows == 1
    assert not outside.within_limits
    assert not python_forward_kinematics(free.closed_loop, [0.6]).within_limits
    assert free.worst_limit(outside.q) == ("ball", pytest.approx(0.6), 0.0, cone)
    batch = free.forward_kinematics_batch(np.array([[0.4], [0.6], [-0.6]]))
    assert batch.converged.all() and batch.within_limits.tolist() == [True, False, False]


def test_the_cone_is_checked_on_the_rotation_not_the_quaternions_sign(tmp_path):
    """q and -q are one rotation: the limit check gives both the same answer."""
    mech = rsrkit.load(_write(tmp_path, WELDED), respect_limits=False)
    q = mech.forward_kinematics([0.5]).q
    flipped = q.copy()
    flipped[1:5] *= -1.0
    assert mech.within_limits(q) and mech.within_limits(flipped)
    q = mech.forward_kinematics([-0.55]).q
    flipped = q.copy()
    flipped[1:5] *= -1.0
    assert mech.worst_limit(q) == mech.worst_limit(flipped) != None  # noqa: E711


@pytest.mark.parametrize(
    "ball, message",
    [
        ('range="10 30"', "a ball's range is '0 theta'"),
        ('range="0 -5"', "a negative cone angle"),
    ],
)
def test_a_ball_range_mujoco_would_refuse_or_never_meet_is_refused(tmp_path, ball, message):
    path = _write(tmp_path, _chain(f'<joint name="b" type="ball" {ball} limited="true"/>'))
    with pytest.raises(ModelFormatError, match=f"ball joint 'b' has range .*{message}"):
        rsrkit.load(path)


def test_cassies_balls_are_unlimited_as_in_mujoco():
    """Menagerie Cassie's two achilles-rod balls have no range: no cone, as MuJoCo."""
    path = MJCF_DIR / "menagerie_agility_cassie" / "cassie.xml"
    mj = mujoco.MjModel.from_xml_path(str(path))
    assert _mujoco_cones(mj) == {"left-achilles-rod": None, "right-achilles-rod": None}
    assert _rsrkit_cones(rsrkit.load(path)) == _mujoco_cones(mj)


def test_the_writers_keep_the_cone_or_say_they_drop_it(tmp_path):
    """export-mjcf writes the cone as MuJoCo's range where the ball's body is written at
    its zero rotation (MuJoCo measures the angle from there): compiled by MuJoCo, the
    same cone; with a home that turns the ball, it would mean another cone, so it is
    left out with a note, as the URDF writer (convert) notes that its folder drops it."""
    from rsrkit.core.io.urdf_writer import mechanism_folder_text
    from rsrkit.interop.mjcf import export_mjcf

    mech = rsrkit.load(_write(tmp_path, WELDED))
    cone = ball_cone(mech.closed_loop.model, mech.closed_loop.model.joints[2])
    export = export_mjcf(mech, meshes="none")
    compiled = mujoco.MjModel.from_xml_string(export.xml)
    assert _mujoco_cones(compiled) == {"ball": pytest.approx(cone, abs=1e-12)}
    assert not any("cone" in n for n in export.notes)
    written = mechanism_folder_text(mech)
    assert [n for n in written.notes if "cone" in n] == [
        "ball joint ball's cone of 0.523599 rad (the largest angle of its rotation) left "
        "out: the written folder does not limit it"
    ]

    turned = WELDED.replace(
        "</mujoco>",
        f'<keyframe><key name="home" qpos="0.3 {math.cos(0.15)!r} 0 0 {math.sin(0.15)!r}"/>'
        "</keyframe></mujoco>",
    )
    folder = tmp_path / "turned"
    folder.mkdir()
    mech = rsrkit.load(_write(folder, turned))
    # home is the file's keyframe, the ball's rotation included (it was read for the
    # hinge only, and the search closed the weld halfway, at 0.15 rad)
    assert mech.motor_values(mech.q0) == pytest.approx([0.3], abs=1e-12)
    key = mujoco.MjModel.from_xml_path(str(folder / "robot.xml")).key_qpos[0]
    np.testing.assert_allclose(mech.q0[[4, 1, 2, 3]], key[1:5], atol=1e-12)  # w x y z
    export = export_mjcf(mech, meshes="none")
    assert _mujoco_cones(mujoco.MjModel.from_xml_string(export.xml)) == {"ball": None}
    assert [n for n in export.notes if "cone" in n] == [
        "ball joint ball's cone of 0.523599 rad not written: MuJoCo would measure it from "
        "the ball's rotation at home, where its body is written, not from its zero"
    ]


def test_menagerie_cassies_home_is_its_keyframe():
    """Menagerie Cassie's home keyframe, its achilles-rod balls' rotations included, is
    where the home search starts: every joint of the closed home lies within 0.03 rad of
    the keyframe, which MuJoCo's own equalities leave 1.5e-3 open (the balls started at
    the identity instead, and the home closed 0.21 rad from the keyframe's rods, 0.15
    from its heel springs)."""
    import pinocchio as pin

    path = MJCF_DIR / "menagerie_agility_cassie" / "cassie.xml"
    mj = mujoco.MjModel.from_xml_path(str(path))
    key = mj.key_qpos[0]
    mech = rsrkit.load(path)
    model, q = mech.closed_loop.model, mech.q0
    off = {}
    for j in range(1, model.njoints):
        name = model.names[j]
        k = mujoco.mj_name2id(mj, mujoco.mjtObj.mjOBJ_JOINT, name)
        at, joint = int(mj.jnt_qposadr[k]), model.joints[j]
        if joint.nq == 1:
            off[name] = abs(float(q[joint.idx_q]) - float(key[at]))
        elif joint.nq == 4:  # Pinocchio's x y z w, MuJoCo's w x y z
            x, y, z, w = q[joint.idx_q : joint.idx_q + 4]
            ours = pin.Quaternion(w, x, y, z).toRotationMatrix()
            theirs = pin.Quaternion(*key[at : at + 4]).normalized().toRotationMatrix()
            off[name] = float(np.linalg.norm(pin.log3(ours.T @ theirs)))
    assert {"left-achilles-rod", "right-achilles-rod", "left-heel-spring"} <= set(off)
    assert max(off.values()) < 0.03, sorted(off.items(), key=lambda kv: -kv[1])[:3]


@pytest.mark.parametrize(
    "folder, file, tolerance",
    [
        ("menagerie_agility_cassie", "cassie.xml", None),
        ("menagerie_toddlerbot_2xc", "toddlerbot_2xc.xml", 1e-6),
    ],
)
def test_a_free_base_starts_where_the_keyframe_puts_it(folder, file, tolerance):
    """A free joint's keyframe pose, which MuJoCo writes in the world: the home's base is
    MuJoCo's body placement at the keyframe (mj_forward's xpos, xmat), to 1e-12. It was
    left at Pinocchio's neutral: Cassie's pelvis 1.006 m below it, ToddlerBot's 0.31 m."""
    import pinocchio as pin

    path = MJCF_DIR / folder / file
    mj = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(mj)
    names = [mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_KEY, k) for k in range(mj.nkey)]
    mujoco.mj_resetDataKeyframe(mj, data, names.index("home"))
    mujoco.mj_forward(mj, data)
    free = [k for k in range(mj.njnt) if mj.jnt_type[k] == mujoco.mjtJoint.mjJNT_FREE]
    body = int(mj.jnt_bodyid[free[0]])
    mech = rsrkit.load(path) if tolerance is None else rsrkit.load(path, tolerance=tolerance)
    model = mech.closed_loop.model
    (base,) = [j for j in range(1, model.njoints) if model.joints[j].nq == 7]
    placed = model.createData()
    pin.forwardKinematics(model, placed, mech.q0)
    np.testing.assert_allclose(placed.oMi[base].translation, data.xpos[body], atol=1e-12)
    np.testing.assert_allclose(placed.oMi[base].rotation, data.xmat[body].reshape(3, 3), atol=1e-12)


@pytest.mark.parametrize("kind", ["hinge", "slide"])
def test_a_limited_joint_without_a_range_is_refused_as_mujoco_refuses_it(tmp_path, kind):
    """``limited="true"`` with no range: MuJoCo refuses a hinge or slide (its range
    defaults to 0 0); rsrkit left the joint unbounded, and now refuses it in one line
    naming it. A ball gets the cone 0 (held still), as MuJoCo compiles it."""
    text = _chain(f'<joint name="b" type="{kind}" limited="true"/>')
    path = _write(tmp_path, text)
    with pytest.raises(ValueError, match="range"):
        mujoco.MjModel.from_xml_path(str(path))
    with pytest.raises(ModelFormatError, match=r"joint 'b' is limited but has no range"):
        rsrkit.load(path)


def test_a_limited_ball_without_a_range_is_held_still_as_in_mujoco(tmp_path):
    path = _write(tmp_path, _chain('<joint name="b" type="ball" limited="true"/>'))
    mj = mujoco.MjModel.from_xml_path(str(path))
    assert _mujoco_cones(mj) == {"b": 0.0}
    assert _rsrkit_cones(rsrkit.load(path)) == _mujoco_cones(mj)
