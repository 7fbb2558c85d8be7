"""MJCF to a model folder: ``rsrkit convert robot.xml OUT`` writes the mechanism Pinocchio
read from the file (``rsrkit.core.io.urdf_writer``), and the folder is checked against
independent references: MuJoCo's own kinematics of the source file (body and site poses,
``mj_kinematics``, its equality rows for the loop) at the joint values rsrkit solved from
the written folder, and plain ``pin.buildModelFromUrdf`` of the written URDF."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

import rsrkit
from rsrkit.cli import main
from rsrkit.core.io import convert as convert_module

from .test_mjcf_in import FOUR_BAR, WELDED

mujoco = pytest.importorskip("mujoco")

DATA = Path(__file__).parent / "data" / "robots"
MJCF_DATA = Path(__file__).parent / "data" / "robots_mjcf"

# A tetrahedron, the mesh of the ball's body.
MESH = "v 0 0 0\nv 0.02 0 0\nv 0 0.02 0\nv 0 0 0.02\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"

# A body with two hinges (one composite joint in Pinocchio), a joint offset from its body
# (pos), an unaligned slide, a ball, sites (one turned), a joint equality (coupling), an
# unlimited hinge, a mesh, a capsule; motors slide and j1.
RICH = """<mujoco model="rich">
  <compiler angle="radian" meshdir="assets"/>
  <asset><mesh name="tet" file="tet.obj" scale="1 2 1"/></asset>
  <worldbody>
    <body name="base">
      <geom type="box" size="0.02 0.03 0.01" mass="1"/>
      <body name="arm" pos="0.05 0 0.01" euler="0.1 0.2 0.3">
        <joint name="arm_a" type="hinge" axis="0 0 1" range="-2 2" pos="0.01 0 0"/>
        <joint name="arm_b" type="hinge" axis="1 1 0" range="-1 1.5"/>
        <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.01" mass="0.2"/>
        <site name="arm_tip" pos="0.1 0 0" quat="0 1 0 0"/>
        <body name="slider" pos="0.1 0 0">
          <joint name="slide" type="slide" axis="0.3 0.4 0" range="-0.05 0.05"/>
          <geom type="cylinder" size="0.01 0.02" mass="0.1" pos="0.01 0 0"/>
          <body name="ballb" pos="0.02 0.01 0" quat="0.8 0 0.6 0">
            <joint name="ball" type="ball" pos="0.005 0 0"/>
            <geom type="mesh" mesh="tet" mass="0.05"/>
            <site name="ball_site" pos="0 0.03 0.01"/>
          </body>
        </body>
      </body>
      <body name="other" pos="0 0.1 0">
        <joint name="j1" type="hinge" axis="0 1 0"/>
        <geom type="sphere" size="0.01" mass="0.1"/>
        <body name="other2" pos="0 0.05 0">
          <joint name="j2" type="hinge" axis="0 1 0" range="-1 1"/>
          <geom type="sphere" size="0.01" mass="0.1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <equality><joint joint1="j2" joint2="j1" polycoef="0.1 -0.5 0 0 0"/></equality>
  <actuator><motor joint="slide"/><motor joint="j1"/></actuator>
</mujoco>
"""


@pytest.fixture(scope="module")
def sources(tmp_path_factory):
    root = tmp_path_factory.mktemp("mjcf_convert")
    (root / "assets").mkdir()
    (root / "assets" / "tet.obj").write_text(MESH)
    (root / "fourbar.xml").write_text(FOUR_BAR)
    (root / "rich.xml").write_text(RICH)
    (root / "welded.xml").write_text(WELDED)
    return root


def _mujoco_q(m, mech: rsrkit.Mechanism, q: np.ndarray) -> np.ndarray:
    """MuJoCo's qpos of rsrkit's q, joint by joint by name (a ball: w first)."""
    model = mech.closed_loop.model
    qpos = np.zeros(m.nq)
    for k in range(m.njnt):
        joint = model.joints[model.getJointId(m.joint(k).name)]
        adr = m.jnt_qposadr[k]
        if m.jnt_type[k] == mujoco.mjtJoint.mjJNT_BALL:
            x, y, z, w = q[joint.idx_q : joint.idx_q + 4]
            qpos[adr : adr + 4] = (w, x, y, z)
        else:
            qpos[adr] = q[joint.idx_q]
    return qpos


def _named_poses(m, d):
    """{name: (position, rotation)} of MuJoCo's bodies (the world left out) and sites."""
    out = {m.body(b).name: (d.xpos[b], d.xmat[b].reshape(3, 3)) for b in range(1, m.nbody)}
    for s in range(m.nsite):
        out[m.site(s).name] = (d.site_xpos[s], d.site_xmat[s].reshape(3, 3))
    return out


def _check_against_mujoco(path, folder, settings) -> int:
    mech = rsrkit.load(folder)
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    model = mech.closed_loop.model
    data = model.createData()
    for motors in settings:
        sol = mech.forward_kinematics(np.array(motors))
        d.qpos[:] = _mujoco_q(m, mech, sol.q)
        mujoco.mj_forward(m, d)
        pin.framesForwardKinematics(model, data, sol.q)
        poses = _named_poses(m, d)
        for name, (x, R) in poses.items():
            frame = data.oMf[model.getFrameId(name, pin.FrameType.BODY)]
            np.testing.assert_allclose(frame.translation, x, atol=1e-9, err_msg=name)
            np.testing.assert_allclose(frame.rotation, R, atol=1e-9, err_msg=name)
        rows = d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
        np.testing.assert_allclose(d.efc_pos[rows], 0.0, atol=1e-9)  # MuJoCo's loop holds
    return len(poses)


def test_four_bar_converts_to_the_same_mechanism(sources, tmp_path):
    out = tmp_path / "fourbar"
    assert main(["convert", str(sources / "fourbar.xml"), str(out)]) == 0
    mech = rsrkit.load(out)
    assert mech.closed_loop.actuation.motors == ("crank_joint",)
    assert [(c.frame_a, c.frame_b, c.type) for c in mech.closed_loop.closures] == [
        ("mjcf_connect0_a", "mjcf_connect0_b", "3d")
    ]
    assert mech.dof().mobility == 1
    count = _check_against_mujoco(sources / "fourbar.xml", out, [[-0.6], [0.0], [0.25], [0.7]])
    assert count == 4  # base, crank, coupler, rocker
    # the body and the joint "rocker" share a name: two frames at one place, either answers
    model = mech.model
    shared = [i for i, f in enumerate(model.frames) if f.name == "rocker"]
    assert len(shared) == 2  # the premise, read from the model itself
    q = mech.forward_kinematics([0.25]).q
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    (placement,) = mech.frame_placements(q, ["rocker"]).values()
    for i in shared:
        assert np.abs(placement.homogeneous - data.oMf[i].homogeneous).max() < 1e-15


def test_menagerie_cassie_converts_keeping_its_home_and_answers_shared_names(tmp_path, capsys):
    """Menagerie's Cassie names bodies like their joints ("right-foot-crank", its default
    end effector): once converted, each such name is a JOINT and a BODY frame at one
    place, and FK of the converted robot answers there, as plain Pinocchio puts both."""
    source = MJCF_DATA / "menagerie_agility_cassie" / "cassie.xml"
    out = tmp_path / "cassie"
    assert main(["convert", str(source), str(out)]) == 0
    mech = rsrkit.load(out)
    # the home is kept, ball joints and the free base included: every body where it was
    source_mech = rsrkit.load(source)
    assert mech.home_choice.start == "home" and mech.home_choice.default
    datas = []
    for m in (source_mech, mech):
        datas.append(m.model.createData())
        pin.framesForwardKinematics(m.model, datas[-1], m.q0)
    bodies = [f.name for f in source_mech.model.frames if f.type == pin.FrameType.BODY]
    assert len(bodies) > 20
    # a body named like a ball joint is that joint's frame: Gepetto's loader asserts that
    # every frame named in joint_name is a JOINT frame (example-parallel-robots'
    # loader_tools), and refused the folder while the link kept the name
    balls = yaml.safe_load((out / "robot.yaml").read_text())["joint_name"]
    assert sorted(balls) == ["left-achilles-rod", "right-achilles-rod"]  # the premise
    urdf = pin.buildModelFromUrdf(str(out / "robot.urdf"))
    for ball in balls:
        assert {f.type for f in urdf.frames if f.name == ball} == {pin.FrameType.JOINT}
    for body in bodies:
        a = datas[0].oMf[source_mech.model.getFrameId(body, pin.FrameType.BODY)]
        kind = pin.FrameType.JOINT if body in balls else pin.FrameType.BODY
        b = datas[1].oMf[mech.model.getFrameId(body, kind)]
        assert np.abs(a.homogeneous - b.homogeneous).max() < 1e-9, body
    name = mech.closed_loop.end_effectors[-1]
    shared = [i for i, f in enumerate(mech.model.frames) if f.name == name]
    assert len(shared) == 2  # the premise, read from the model itself
    sol = mech.forward_kinematics(mech.motor_values(mech.q0))
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, sol.q)
    for i in shared:
        assert np.abs(sol.frames[name].homogeneous - data.oMf[i].homogeneous).max() < 1e-12
    capsys.readouterr()
    assert main(["fk", "--model", str(out)]) == 0
    assert name in capsys.readouterr().out


def test_a_weld_converts_to_a_6d_loop_that_mujoco_holds(sources, tmp_path):
    out = tmp_path / "welded"
    assert main(["convert", str(sources / "welded.xml"), str(out)]) == 0
    (loop,) = rsrkit.load(out).closed_loop.closures
    assert (loop.frame_a, loop.frame_b, loop.type) == ("mjcf_weld0_a", "mjcf_weld0_b", "6d")
    assert _check_against_mujoco(sources / "welded.xml", out, [[-0.04], [-0.02], [0.01]]) == 5


def test_rich_body_tree_converts_to_the_same_mechanism(sources, tmp_path, monkeypatch):
    out = tmp_path / "rich"
    monkeypatch.chdir(sources.parent)  # a relative path: the mesh is found all the same
    assert main(["convert", f"{sources.name}/rich.xml", str(out)]) == 0
    assert (out / "assets" / "tet.obj").read_text() == MESH  # the mesh went with the model
    mech = rsrkit.load(out)
    model = mech.closed_loop.model
    assert mech.closed_loop.actuation.motors == ("slide", "j1")
    (c,) = mech.closed_loop.couplings
    assert (c.follower, c.leader, c.multiplier, c.offset) == ("j2", "j1", -0.5, 0.1)
    assert model.joints[model.getJointId("ball")].shortname() == "JointModelSpherical"
    assert model.names[model.parents[model.getJointId("arm_b")]] == "arm_a"  # the composite
    count = _check_against_mujoco(
        sources / "rich.xml", out, [[0.0, 0.0], [0.03, -0.7], [-0.04, -1.7], [0.01, 2.1]]
    )
    assert count == 8  # 6 bodies, 2 sites
    text = (out / "robot.urdf").read_text()
    assert "capsule" in text.split("-->")[0]  # the note atop the URDF


def test_a_joint_of_a_several_joint_body_can_be_a_motor_once_converted(sources, tmp_path):
    """In the file, arm_a is one part of Pinocchio's composite joint (no motor can name it);
    in the written folder it is a joint of its own: --motors may name it."""
    out = tmp_path / "rich"
    assert main(["convert", str(sources / "rich.xml"), str(out), "--motors", "arm_a,j1"]) == 0
    mech = rsrkit.load(out)
    assert mech.closed_loop.actuation.motors == ("arm_a", "j1")
    sol = mech.forward_kinematics(np.array([0.4, 0.3]))
    model = mech.closed_loop.model
    assert sol.q[model.joints[model.getJointId("arm_a")].idx_q] == pytest.approx(0.4, abs=1e-12)


def test_a_coupled_joint_named_a_motor_becomes_one_and_the_folder_says_so(sources, tmp_path):
    """``--motors`` naming a joint the MJCF couples: the written folder's motors win over
    its mimic tag, as the loader treats every URDF (one note says so); the folder is
    checked like every conversion, so its frames are the file's."""
    out = tmp_path / "rich"
    assert main(["convert", str(sources / "rich.xml"), str(out), "--motors", "j2,slide"]) == 0
    mech = rsrkit.load(out)
    assert tuple(mech.actuation.motors) == ("j2", "slide")
    assert any("mimic" in note for note in mech.load_notes), mech.load_notes
    assert not any(c.follower == "slide" for c in mech.couplings)


def test_plain_pinocchio_reads_the_written_urdf_as_mujoco_does(sources, tmp_path):
    """The written URDF alone (the ball a revolute placeholder, here at 0: the identity),
    by Pinocchio's URDF parser, at seeded joint values, against MuJoCo at the same ones."""
    out = tmp_path / "rich"
    assert main(["convert", str(sources / "rich.xml"), str(out)]) == 0
    model = pin.buildModelFromUrdf(str(out / "robot.urdf"))
    data = model.createData()
    m = mujoco.MjModel.from_xml_path(str(sources / "rich.xml"))
    d = mujoco.MjData(m)
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = pin.neutral(model)
        for k in range(m.njnt):
            adr = m.jnt_qposadr[k]
            if m.jnt_type[k] == mujoco.mjtJoint.mjJNT_BALL:
                d.qpos[adr : adr + 4] = (1.0, 0.0, 0.0, 0.0)
                continue
            lo, hi = m.jnt_range[k] if m.jnt_limited[k] else (-3.0, 3.0)
            d.qpos[adr] = rng.uniform(lo, hi)
            q[model.joints[model.getJointId(m.joint(k).name)].idx_q] = d.qpos[adr]
        mujoco.mj_kinematics(m, d)
        pin.framesForwardKinematics(model, data, q)
        for name, (x, R) in _named_poses(m, d).items():
            frame = data.oMf[model.getFrameId(name, pin.FrameType.BODY)]
            np.testing.assert_allclose(frame.translation, x, atol=1e-9, err_msg=name)
            np.testing.assert_allclose(frame.rotation, R, atol=1e-9, err_msg=name)


def test_a_folder_that_is_not_the_same_mechanism_is_refused(sources, tmp_path, monkeypatch, capsys):
    """The written folder is loaded again and checked: a URDF whose joint moved by 1 um
    (about 3e-6 of the four-bar's scale) is refused in one line, nothing written."""
    real = convert_module.mechanism_folder_text

    def shifted(mech, **options):
        written = real(mech, **options)
        urdf = written.urdf_xml.replace(
            '<origin xyz="0.3 0.0 0.0"', '<origin xyz="0.300001 0.0 0.0"'
        )
        assert urdf != written.urdf_xml
        return type(written)(urdf, written.sidecar, written.notes, written.q_slices)

    monkeypatch.setattr(convert_module, "mechanism_folder_text", shifted)
    out = tmp_path / "out"
    assert main(["convert", str(sources / "fourbar.xml"), str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "of the written folder is" in err, err
    assert not out.exists()


def test_the_writer_is_generic_a_urdf_folder_round_trips(tmp_path):
    """A corpus folder with SPHERICAL and UJOINT replacements and loops, written again by
    the generic writer: plain Pinocchio reads both URDFs with every source BODY frame at the
    same world placement at seeded joint values (the replaced joints at 0: the identity in
    both), and the written folder passes the writer's own check (its meshes left where they
    are: the writer names them, convert bundles them)."""
    from rsrkit.core.io.folder import write_model_folder
    from rsrkit.core.io.mechanism_check import check_same_mechanism
    from rsrkit.core.io.urdf_writer import mechanism_folder_text

    source = DATA / "digit_like_2legs"
    mech = rsrkit.load(source)
    written = mechanism_folder_text(mech)
    spherical, universal = replaced_joints(source)
    assert set(written.sidecar.joint_names) == spherical  # a UJOINT is two revolutes now
    folder = write_model_folder(tmp_path / "again", written.urdf_xml, written.sidecar.to_yaml())
    assert (
        check_same_mechanism(
            mech, rsrkit.load(folder, package_dirs=[source]), written.q_slices, "digit"
        )
        >= 3
    )
    a = pin.buildModelFromUrdf(str(source / "robot.urdf"))
    b = pin.buildModelFromUrdf(str(folder / "robot.urdf"))
    da, db = a.createData(), b.createData()
    rng = np.random.default_rng(5)
    replaced = spherical | universal  # in b: placeholders or <name>_A/_B, at neutral 0
    for _ in range(3):
        qa, qb = pin.neutral(a), pin.neutral(b)
        for j in range(1, a.njoints):
            name = a.names[j]
            if name in replaced:
                continue
            value = rng.uniform(-1.0, 1.0)
            qa[a.joints[j].idx_q] = value
            qb[b.joints[b.getJointId(name)].idx_q] = value
        pin.framesForwardKinematics(a, da, qa)
        pin.framesForwardKinematics(b, db, qb)
        bodies = [f.name for f in a.frames if f.type == pin.FrameType.BODY]
        assert len(bodies) > 20
        for name in bodies:
            pa = da.oMf[a.getFrameId(name, pin.FrameType.BODY)]
            pb = db.oMf[b.getFrameId(name, pin.FrameType.BODY)]
            np.testing.assert_allclose(pb.translation, pa.translation, atol=1e-9, err_msg=name)
            np.testing.assert_allclose(pb.rotation, pa.rotation, atol=1e-9, err_msg=name)


def replaced_joints(folder: Path) -> tuple[set[str], set[str]]:
    """The joints the source's robot.yaml makes spherical and universal (plain YAML)."""
    content = yaml.safe_load((folder / "robot.yaml").read_text())
    pairs = list(zip(content["joint_name"], content["joint_type"], strict=True))
    return {n for n, t in pairs if t == "SPHERICAL"}, {n for n, t in pairs if "UJOINT" in t}


@pytest.mark.parametrize(
    "change",
    [
        '<body name="base" pos="0 0 0.1">',
        '<body name="base" euler="0 0.2 0">',
        '<body name="x" pos="0.5 0 0"><geom type="sphere" size="0.01" mass="0.1"/></body>'
        '<body name="base">',
    ],
)
def test_what_pinocchio_alone_would_misplace_is_read_where_mujoco_puts_it(tmp_path, change):
    """A jointless root's pose (Pinocchio's MJCF parser drops it) and a second top-level
    body (it reads only the first): rsrkit hands Pinocchio a copy with every top-level
    body inside one jointless body at the origin, so that every body (the second one
    too) sits where MuJoCo puts it, after conversion too."""
    path = tmp_path / "moved.xml"
    path.write_text(FOUR_BAR.replace('<body name="base">', change, 1))
    out = tmp_path / "out"
    assert main(["convert", str(path), str(out)]) == 0
    count = _check_against_mujoco(path, out, [[-0.4], [0.0], [0.5]])
    assert count == (5 if 'name="x"' in change else 4)


def test_a_joint_urdf_cannot_hold_is_refused_naming_it():
    """A helical joint (Pinocchio's JointModelHZ: a screw) has no URDF type: the writer
    refuses it in one line, naming the joint and what it writes."""
    from rsrkit.core.io.loader import assemble, motor_actuation
    from rsrkit.core.io.urdf_writer import mechanism_folder_text
    from rsrkit.errors import ModelFormatError

    model = pin.Model()
    screw = model.addJoint(0, pin.JointModelHZ(0.01), pin.SE3.Identity(), "screw")
    model.appendBodyToJoint(screw, pin.Inertia.FromSphere(1.0, 0.1), pin.SE3.Identity())
    model.addFrame(pin.Frame("nut", screw, 0, pin.SE3.Identity(), pin.FrameType.BODY))
    model.lowerPositionLimit = np.array([-1.0])
    model.upperPositionLimit = np.array([1.0])
    mech = assemble(
        model,
        (pin.GeometryModel(), pin.GeometryModel()),
        (),
        (),
        motor_actuation(model, ["screw"], "<test>"),
        name="screw",
        where="<test>",
    )
    with pytest.raises(ModelFormatError, match=r"joint 'screw' is a JointModelHZ joint") as err:
        mechanism_folder_text(mech, where="screw.xml")
    assert len(str(err.value).splitlines()) == 1 and "revolute, prismatic" in str(err.value)


def test_one_ulp_on_every_number_of_the_source_leaves_the_written_bytes(sources, tmp_path):
    """The written URDF's numbers are canonical (rsrkit._canonical): every number of the
    MJCF moved by one ulp, the written robot.urdf and robot.yaml are the same bytes."""
    import re

    def nudged(match: re.Match) -> str:
        value = float(match.group(0))
        return repr(float(np.nextafter(value, np.inf))) if value else match.group(0)

    moved = tmp_path / "moved"
    moved.mkdir()
    (moved / "assets").mkdir()
    (moved / "assets" / "tet.obj").write_text(MESH)
    head, body = RICH.split("<worldbody>")
    body = re.sub(r"(?<![\w.])-?\d+\.?\d*(?:e-?\d+)?", nudged, body)
    assert body != RICH.split("<worldbody>")[1]
    (moved / "rich.xml").write_text(head + "<worldbody>" + body)
    for name, source in (("a", sources / "rich.xml"), ("b", moved / "rich.xml")):
        assert main(["convert", str(source), str(tmp_path / name)]) == 0
    for file in ("robot.urdf", "robot.yaml"):
        assert (tmp_path / "a" / file).read_bytes() == (tmp_path / "b" / file).read_bytes()
