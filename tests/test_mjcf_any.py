"""MJCF export of any loaded robot, read back by MuJoCo, an engine that shares no code with rsrkit.

For every robot of the corpus (tests/robot_corpus.py):
- MuJoCo's own kinematics and mass matrix at open configurations (loops not closed) are
  Pinocchio's: the tree, the joint axes, the inertias and the gravity were exported;
- driven by its position servos in zero gravity, MuJoCo comes to rest where rsrkit's
  forward kinematics puts every body and site, at home and at random motor offsets;
- with gravity, the servo forces that hold a pose are rsrkit's gravity compensation there.
docs/mujoco_agreement.md has the measured figures (benchmarks/mujoco_agreement.py).
"""

from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit._atomic import OutputError
from rsrkit.cli import main
from rsrkit.core.dynamics.inverse_dynamics import gravity_compensation
from rsrkit.core.io.loader import load_text
from rsrkit.core.io.sidecar import LoopSidecar
from rsrkit.interop.mjcf import MjcfSettings, export_mjcf, joint_layout, mjcf_xml, write_mjcf

from .robot_corpus import ROBOTS, corpus, motor_samples

mujoco = pytest.importorskip("mujoco", reason="MuJoCo is not installed (it is in [dev])")

from rsrkit.interop.mujoco_agreement import agreement, holding  # noqa: E402
from rsrkit.interop.mujoco_check import (  # noqa: E402
    configuration_from_qpos,
    load_model,
    qpos_from_configuration,
)

#: The issue asks for 1e-6 m "where MuJoCo's soft constraints allow"; every robot here
#: settles within 1e-11 m (docs/mujoco_agreement.md), so the tests hold it to 1e-9 m.
POSITION_TOL = 1e-9  # [m]
ROTATION_TOL = 1e-8  # [rad]
#: Holding torques: MuJoCo's soft loops stretch under the load (1e-7 to 7e-5 relative).
HOLDING_TOL = 5e-4
#: Robots whose motors cannot hold them against gravity: gravity loads a freedom no motor
#: drives (rsrkit's statics has no equilibrium: UnderactuatedError naming these joints),
#: so MuJoCo's servos hold no pose to compare; in MuJoCo the idle freedoms swing (wl16_like,
#: disney_like: still moving after 20 s), rest on their joint limits (robotiq_2f85's
#: followers, the spring freedoms of the real gripper) or on the springs (cassie).
UNHOLDABLE = {
    "wl16_like": "foot_part_axis_1_6_rev2",
    "disney_like": "free_universal4",
    "robotiq_2f85": "left_follower_joint",
    "cassie": "achilles-spring-joint",
}
HOLDABLE = tuple(r for r in ROBOTS if r not in UNHOLDABLE)


@pytest.fixture(scope="module")
def robots() -> dict[str, rsrkit.Mechanism]:
    return corpus()


@pytest.fixture(scope="module")
def kinematic(robots) -> dict[str, object]:
    """Each robot's zero-gravity MJCF, compiled."""
    settings = MjcfSettings(gravity=False, force_limits=False)
    return {n: load_model(mjcf_xml(m, settings, meshes="none")) for n, m in robots.items()}


def _open_configuration(mech, rng) -> np.ndarray:
    return pin.integrate(mech.model, mech.q0, 0.3 * rng.standard_normal(mech.nv))


def _qvel_to_v(model, mech, qpos: np.ndarray, qvel: np.ndarray) -> np.ndarray:
    """Pinocchio's v for a MuJoCo qvel (hinges and slides one to one; a floating joint's
    slides are along its home axes; a ball's rate, alone or a floating joint's, is in the
    body frame)."""
    v = np.zeros(mech.nv)
    for jm in joint_layout(mech):
        joint = mech.model.joints[jm.joint]
        dofs = [model.jnt_dofadr[model.joint(n).id] for n in jm.mjcf_names]
        if jm.kind in ("hinge", "slide", "continuous"):
            v[joint.idx_v] = qvel[dofs[0]]
        elif jm.kind == "floating":
            w, x, y, z = qpos[model.jnt_qposadr[model.joint(jm.mjcf_names[3]).id] :][:4]
            Rb = pin.Quaternion(w, x, y, z).toRotationMatrix()
            rate = np.array([qvel[d] for d in dofs[:3]])
            omega = qvel[dofs[3] : dofs[3] + 3]
            # M(q) = M0 (Trans(s) Rot(Rb)): local linear velocity (R0 Rb)^T R0 sdot
            v[joint.idx_v : joint.idx_v + 6] = np.concatenate([Rb.T @ rate, omega])
        elif jm.kind == "ball":
            # the body is written turned by the home rotation R0 and the ball turns it by
            # R0^T R: MuJoCo's body frame is Pinocchio's joint frame, and both rates are
            # the angular velocity in it
            v[joint.idx_v : joint.idx_v + 3] = qvel[dofs[0] : dofs[0] + 3]
        else:
            pytest.fail(f"no velocity map for {jm.kind} joints in this test")
    return v


@pytest.mark.parametrize("name", ROBOTS)
def test_mujoco_kinematics_and_inertia_are_pinocchios(robots, kinematic, name):
    """At random open configurations, MuJoCo puts every body and site where Pinocchio puts
    the frame of the same name, its kinetic energy for a random velocity is Pinocchio's
    (the rotors' armature added), and with gravity its bias force at rest is Pinocchio's
    generalized gravity."""
    mech, model = robots[name], kinematic[name]
    export = export_mjcf(mech, MjcfSettings(force_limits=False), meshes="none")
    heavy = load_model(export.xml)
    np.testing.assert_allclose(
        qpos_from_configuration(model, mech, mech.q0), model.qpos0, rtol=1e-7, atol=1e-12
    )
    assert sum(model.body_mass) == pytest.approx(sum(i.mass for i in mech.model.inertias))
    rng = np.random.default_rng(11)
    data = mujoco.MjData(heavy)
    for _ in range(2):
        q = _open_configuration(mech, rng)
        data.qpos[:] = qpos_from_configuration(heavy, mech, q)
        _assert_same_configuration(mech, configuration_from_qpos(heavy, mech, data.qpos), q)
        data.qvel[:] = rng.standard_normal(heavy.nv)
        mujoco.mj_forward(heavy, data)
        compared = 0
        for b in range(1, heavy.nbody):
            frame = mech.frame_placements(q, [heavy.body(b).name])[heavy.body(b).name]
            np.testing.assert_allclose(data.xpos[b], frame.translation, atol=1e-12)
            np.testing.assert_allclose(data.xmat[b].reshape(3, 3), frame.rotation, atol=1e-11)
            compared += 1
        for s in range(heavy.nsite):
            frame = mech.frame_placements(q, [heavy.site(s).name])[heavy.site(s).name]
            np.testing.assert_allclose(data.site_xpos[s], frame.translation, atol=1e-12)
        assert compared >= mech.model.njoints - 1 - _merged(mech)
        M = np.zeros((heavy.nv, heavy.nv))
        mujoco.mj_fullM(heavy, data, M)
        armature = heavy.dof_armature
        kinetic = 0.5 * data.qvel @ (M - np.diag(armature)) @ data.qvel
        v = _qvel_to_v(heavy, mech, data.qpos, data.qvel)
        ours = pin.computeKineticEnergy(mech.model, mech.model.createData(), q, v)
        assert kinetic == pytest.approx(ours, rel=1e-9, abs=1e-12)
        if not any(jm.kind == "floating" for jm in joint_layout(mech)):
            data.qvel[:] = 0.0
            mujoco.mj_forward(heavy, data)
            g = pin.computeGeneralizedGravity(mech.model, mech.model.createData(), q)
            scale = np.abs(g).max()
            np.testing.assert_allclose(data.qfrc_bias, g, atol=1e-10 * scale)


def _assert_same_configuration(mech, q1: np.ndarray, q2: np.ndarray) -> None:
    """Same joint positions (a quaternion and its opposite are the same rotation: compare on
    the configuration manifold, not entry by entry)."""
    np.testing.assert_allclose(pin.difference(mech.model, q1, q2), 0.0, atol=1e-12)


def _displacement(mech, q1: np.ndarray, q2: np.ndarray) -> float:
    """Largest distance a frame of the model moves between q1 and q2 [m] (every frame: an
    end effector on a joint axis does not move when the joint turns)."""
    names = [f.name for f in mech.model.frames]
    a, b = mech.frame_placements(q1, names), mech.frame_placements(q2, names)
    return max(float(np.linalg.norm(a[n].translation - b[n].translation)) for n in names)


def _merged(mech) -> int:
    """Massless links between one-dof joints are not MuJoCo bodies."""
    from rsrkit.interop.mjcf import _hosts

    host = _hosts(mech, joint_layout(mech))
    return sum(1 for j in range(1, mech.model.njoints) if host[j] != j)


@pytest.mark.parametrize("sample", range(3))
@pytest.mark.parametrize("name", ROBOTS)
def test_mujoco_settles_where_rsrkit_fk_puts_every_body(robots, kinematic, name, sample):
    """Zero gravity: MuJoCo's rest pose under the servos is rsrkit's FK at the targets, for
    every body and site; read back, it closes rsrkit's loops with the motors on target."""
    mech, model = robots[name], kinematic[name]
    motors = motor_samples(mech, 2, seed=3)[sample]
    a = agreement(mech, motors, model=model)
    assert a.compared >= 3
    assert a.position_error < POSITION_TOL, (a.worst, a.position_error)
    assert a.rotation_error < ROTATION_TOL
    assert a.motor_error < 1e-9
    assert a.loop_residual < 1e-9 * mech.scale
    assert a.branch_error < POSITION_TOL
    if sample:  # the check can fail: the robot really moved away from home
        fk_home = mech.forward_kinematics(motor_samples(mech, 0)[0])
        fk = mech.forward_kinematics(motors)
        assert _displacement(mech, fk.q, fk_home.q) > 1e-4 * mech.scale


@pytest.mark.parametrize("name", HOLDABLE)
def test_servo_forces_holding_a_pose_are_rsrkits_gravity_compensation(robots, name):
    """Gravity on: at rest MuJoCo's actuator forces balance gravity through its own
    constraint solver; rsrkit's closed-chain statics at the pose MuJoCo holds give the
    same torques."""
    mech = robots[name]
    h = holding(mech, motor_samples(mech, 1, seed=3)[1])
    assert np.abs(h.rsrkit).max() > 0.0
    np.testing.assert_allclose(h.mujoco, h.rsrkit, atol=HOLDING_TOL * np.abs(h.rsrkit).max())
    assert h.relative_error < HOLDING_TOL


@pytest.mark.parametrize("name", [r for r in ROBOTS if r in UNHOLDABLE])
def test_robots_whose_motors_cannot_hold_them_are_named_by_rsrkits_statics(robots, name):
    """The documented exception to the holding test: at the same pose, no motor torques
    balance gravity (the load left on an idle freedom is not round-off)."""
    mech = robots[name]
    fk = mech.forward_kinematics(motor_samples(mech, 1, seed=3)[1])
    with pytest.raises(rsrkit.UnderactuatedError) as caught:
        gravity_compensation(mech, fk.q)
    assert any(UNHOLDABLE[name] in joint for joint in caught.value.joints)
    scale = np.abs(gravity_compensation(mech, fk.q, raise_on_failure=False).tree_torque).max()
    assert caught.value.residual > 1e-6 * scale


def test_a_second_export_under_one_name_replaces_its_meshes(robots, tmp_path):
    """The delta, then the 5-bar, exported as m.xml: m_meshes/ holds the 5-bar's mesh set
    only, in the folder the XML names (the delta's 9 were left beside them); a file of the
    user's there is refused, named, and kept with the folder as it was."""
    path = tmp_path / "m.xml"
    write_mjcf(robots["robot_delta"], path)
    write_mjcf(robots["5bar_linkage"], path)
    five = {
        g.meshPath.rsplit("/", 1)[-1] for g in robots["5bar_linkage"].visual_model.geometryObjects
    }
    (version,) = (tmp_path / "m_meshes").iterdir()
    assert ET.parse(path).getroot().find("compiler").get("meshdir") == f"m_meshes/{version.name}"
    assert sorted(p.name for p in version.iterdir()) == sorted(five)
    assert mujoco.MjModel.from_xml_path(str(path)).nmesh == len(five)
    (tmp_path / "m_meshes" / "notes.txt").write_text("mine")
    with pytest.raises(OutputError, match=r"notes\.txt"):
        write_mjcf(robots["robot_delta"], path)
    assert (tmp_path / "m_meshes" / "notes.txt").read_text() == "mine"
    assert sorted(p.name for p in (tmp_path / "m_meshes").iterdir()) == [
        "notes.txt",
        version.name,
    ]
    assert sorted(p.name for p in version.iterdir()) == sorted(five)


def test_meshes_are_copied_beside_the_xml_and_only_those_referenced(robots, tmp_path):
    # the corpus folder holds only the meshes its URDF uses: add one it does not use, so
    # that a folder listing would be caught
    model_dir = tmp_path / "five"
    shutil.copytree(robots["5bar_linkage"].source, model_dir)
    shutil.copy(model_dir / "rod.stl", model_dir / "unused.stl")
    mech = rsrkit.load(model_dir)
    path = write_mjcf(mech, tmp_path / "out" / "five.xml")
    (folder,) = (tmp_path / "out" / "five_meshes").iterdir()  # the set this XML names
    referenced = {
        g.meshPath
        for geometry in (mech.visual_model, mech.collision_model)
        for g in geometry.geometryObjects
    }
    copied = sorted(p.name for p in folder.iterdir())
    assert copied == sorted({p.rsplit("/", 1)[-1] for p in referenced})
    assert "unused.stl" not in copied and "rod.stl" in copied
    model = mujoco.MjModel.from_xml_path(str(path))
    assert model.nmesh == len(copied)
    for name in copied:
        assert (folder / name).read_bytes() == (mech.source / name).read_bytes()
    root = ET.parse(path).getroot()
    assert root.find("compiler").get("meshdir") == f"five_meshes/{folder.name}"
    # reference mode: absolute paths to the files the model loaded; none: no mesh at all
    resolved = {str(Path(p).resolve()) for p in referenced}
    assert {m.get("file") for m in ET.fromstring(mjcf_xml(mech)).iter("mesh")} == resolved
    bare = export_mjcf(mech, meshes="none")
    assert not ET.fromstring(bare.xml).findall(".//mesh") and "left out" in bare.notes[0]


def test_every_corpus_folder_exports_with_only_meshes_from_inside_it(robots):
    """``meshes='copy'`` reads nothing outside a model's folder (the loader confines the
    URDF's meshes to it, the exporter checks again): each asset is a file in the folder."""
    folders = {n: m for n, m in robots.items() if m.source is not None and n != "cassie"}
    assert len(folders) >= 20
    for name, mech in folders.items():
        export = export_mjcf(mech, meshes="copy")
        root = mech.source.resolve()
        for asset in export.meshes:
            assert root in asset.source.parents, (name, asset.source)
            assert asset.source.is_file() and "/" not in asset.file


def test_cli_exports_the_corpus_robots_that_need_load_options(tmp_path, capsys):
    """robotiq_2f85's CAD-rounded loops close only above the default tolerance: loaded a
    decade above their floor, said in one line, or at the --tolerance given;
    true_talos_2_legs lists mimicking joints as motors (--no-mimic) and closes outside
    its limits (--ignore-limits)."""
    from .robot_corpus import ROBOTS_DIR

    robotiq = ["export-mjcf", "--model", str(ROBOTS_DIR / "robotiq_2f85")]
    assert main([*robotiq, "--out", str(tmp_path / "r.xml")]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "(CAD-rounded coordinates)" in err[0]
    assert main([*robotiq, "--tolerance", "1e-12", "--out", str(tmp_path / "r.xml")]) == 2
    assert "do not close" in capsys.readouterr().err
    assert main([*robotiq, "--tolerance", "1e-9", "--out", str(tmp_path / "r.xml")]) == 0
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "r.xml"))
    assert model.nu == 2 and model.neq == 2 and model.nmesh > 0
    talos = ["export-mjcf", "--model", str(ROBOTS_DIR / "true_talos_2_legs")]
    out = str(tmp_path / "t.xml")
    assert main([*talos, "--ignore-limits", "--no-mimic", "--out", out]) == 0
    assert mujoco.MjModel.from_xml_path(out).nu == 44
    capsys.readouterr()
    assert main([*robotiq, "--tolerance", "-1", "--out", str(tmp_path / "r.xml")]) == 2
    err = capsys.readouterr().err
    assert (
        err.count("\n") == 1
        and "tolerance (relative to the mechanism's size) must be a finite number in "
        "[1e-15, 0.01], got -1"
        in err
    )
    assert "got -1.0" in err


def test_meshes_follow_the_loaders_rule_and_resource_roots_widen_it(robots, tmp_path):
    """The converted Cassie's meshes live in example-robot-data, a root the loader trusts,
    so they are copied as the viewers show them (tests/test_resource_rule.py); a mesh
    outside every root of the model is refused unless ``resource_roots`` names its folder."""
    from .robot_corpus import CASSIE_DIR

    mech = robots["cassie"]
    path = write_mjcf(mech, tmp_path / "c.xml")
    assert mujoco.MjModel.from_xml_path(str(path)).nmesh > 0
    moved = tmp_path / "elsewhere"
    shutil.copytree(CASSIE_DIR.parent / "meshes", moved)
    clone = mech.copy()
    clone.visual_model = mech.visual_model.copy()
    for g in clone.visual_model.geometryObjects:
        if g.meshPath.endswith(".stl"):
            g.meshPath = str(moved / Path(g.meshPath).name)
    with pytest.raises(rsrkit.ModelFormatError, match="outside the model's folder"):
        write_mjcf(clone, tmp_path / "d.xml")
    assert not (tmp_path / "d.xml").exists()
    path = write_mjcf(clone, tmp_path / "d.xml", resource_roots=[moved])
    assert mujoco.MjModel.from_xml_path(str(path)).nmesh > 0


def test_what_is_written_follows_the_model(robots):
    double = ET.fromstring(mjcf_xml(robots["rsr_double"]))
    assert len(double.findall("./equality/connect")) == 6
    assert len(double.findall("./equality/joint")) == 3
    hinges = [j for j in double.find("worldbody").iter("joint") if j.get("type") == "hinge"]
    assert len(hinges) == 12 and all(j.get("range") for j in hinges)
    delta = ET.fromstring(mjcf_xml(robots["robot_delta"]))
    assert len(delta.findall("./equality/weld")) == 3
    assert [a.get("joint") for a in delta.iter("position")] == list(
        robots["robot_delta"].actuation.motors
    )
    cassie = export_mjcf(robots["cassie"], meshes="none")
    assert not [j for j in ET.fromstring(cassie.xml).iter("joint") if j.get("range")]
    assert any("joint limits not written" in n for n in cassie.notes)
    assert all(
        a.get("forcerange") is None
        for a in ET.fromstring(mjcf_xml(robots["rsr_single"], MjcfSettings(force_limits=False)))
        .find("actuator")
        .iter("position")
    )


_FOUR_BAR = """<robot name="fourbar">
  <link name="ground"><inertial><mass value="1"/>
    <inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="crank"><inertial><mass value="0.2"/><origin xyz="0.05 0 0"/>
    <inertia ixx="1e-5" iyy="2e-4" izz="2e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="rocker"><inertial><mass value="0.3"/><origin xyz="0.1 0 0"/>
    <inertia ixx="1e-5" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="coupler"><inertial><mass value="0.25"/><origin xyz="0.1 0 0"/>
    <inertia ixx="1e-5" iyy="8e-4" izz="8e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip_a"/><link name="tip_b"/>
  <joint name="crank_joint" type="continuous"><parent link="ground"/><child link="crank"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="rocker_joint" type="revolute"><parent link="ground"/><child link="rocker"/>
    <origin xyz="0.2 0 0" rpy="0 0 1.5707963267948966"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="5" velocity="1"/></joint>
  <joint name="coupler_joint" type="continuous"><parent link="crank"/><child link="coupler"/>
    <origin xyz="0.1 0 0" rpy="0 0 0.7"/><axis xyz="0 0 1"/></joint>
  <joint name="tip_a_fixed" type="fixed"><parent link="coupler"/><child link="tip_a"/>
    <origin xyz="0.2 0 0"/></joint>
  <joint name="tip_b_fixed" type="fixed"><parent link="rocker"/><child link="tip_b"/>
    <origin xyz="0.2 0 0"/></joint>
</robot>"""


def test_continuous_joints_become_hinges_and_the_loop_closes_in_mujoco():
    """A four-bar on continuous joints (Pinocchio stores cos, sin: nq = 2), closed by a 3d
    loop: hinges in MJCF, the angle as qpos, and MuJoCo settles on rsrkit's FK. (The motor
    is the revolute rocker: rsrkit's FK cannot take a continuous motor yet, its predictor
    subtracts the motor values from the motor's two q entries.)"""
    sidecar = LoopSidecar((("tip_a", "tip_b"),), ("3d",), ("rocker_joint",))
    mech = load_text(_FOUR_BAR, sidecar, name="fourbar")
    for name in ("crank_joint", "coupler_joint"):
        assert mech.model.joints[mech.model.getJointId(name)].nq == 2
    export = export_mjcf(mech, MjcfSettings(gravity=False, force_limits=False))
    hinges = {j.get("name"): j for j in ET.fromstring(export.xml).iter("joint")}
    assert hinges["crank_joint"].get("type") == "hinge" and not hinges["crank_joint"].get("range")
    assert hinges["rocker_joint"].get("range") == "-3 3"
    model = load_model(export.xml)
    for offset in (0.0, 0.2):
        a = agreement(mech, mech.motor_values(mech.q0) + offset, model=model)
        assert a.position_error < POSITION_TOL and a.motor_error < 1e-9


def test_a_floating_root_becomes_a_freejoint_and_other_joints_are_refused():
    floating = _FOUR_BAR.replace(
        '<link name="tip_a"/>',
        '<link name="tip_a"/><link name="world"/><joint name="float" type="floating">'
        '<parent link="world"/><child link="ground"/><origin xyz="0 0 1"/></joint>',
    )
    sidecar = LoopSidecar((("tip_a", "tip_b"),), ("3d",), ("rocker_joint",))
    mech = load_text(floating, sidecar, name="floating")
    root = ET.fromstring(mjcf_xml(mech))
    free = root.find("./worldbody/body/freejoint")
    assert free is not None and free.get("name") == "float"
    model = load_model(mjcf_xml(mech))
    q = _open_configuration(mech, np.random.default_rng(2))
    np.testing.assert_allclose(
        configuration_from_qpos(model, mech, qpos_from_configuration(model, mech, q)), q, atol=1e-12
    )
    data = mujoco.MjData(model)
    data.qpos[:] = qpos_from_configuration(model, mech, q)
    mujoco.mj_kinematics(model, data)
    frame = mech.frame_placements(q, ["coupler"])["coupler"]
    np.testing.assert_allclose(data.xpos[model.body("coupler").id], frame.translation, atol=1e-12)
    planar = _FOUR_BAR.replace(
        'name="rocker_joint" type="revolute"', 'name="rocker_joint" type="planar"'
    )
    with pytest.raises(rsrkit.ModelFormatError, match=r"rocker_joint.*no MJCF counterpart"):
        mjcf_xml(load_text(planar, LoopSidecar((), (), ("crank_joint",)), name="planar"))
    massless = floating.replace(
        '<link name="ground"><inertial><mass value="1"/>',
        '<link name="ground"><inertial><mass value="0"/>',
    )
    notes = export_mjcf(load_text(massless, sidecar, name="massless")).notes
    assert any("without a usable inertia (ground)" in n for n in notes)  # mjcf_inertia


def test_cli_exports_any_model_folder(robots, tmp_path, capsys):
    from .robot_corpus import GEPETTO

    out = tmp_path / "delta.xml"
    assert main(["export-mjcf", "--model", str(GEPETTO / "robot_delta"), "--out", str(out)]) == 0
    assert capsys.readouterr().out.splitlines()[0] == str(out)
    model = mujoco.MjModel.from_xml_path(str(out))
    assert model.nu == 2 and model.neq == 3 and (tmp_path / "delta_meshes").is_dir()
    assert main(["export-mjcf", "--model", str(tmp_path / "nowhere"), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not a folder" in err
