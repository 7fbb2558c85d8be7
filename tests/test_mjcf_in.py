"""MJCF in: a MuJoCo file read by Pinocchio's MJCF parser, its equality loops, joint
couplings and actuators, checked against the planar closed form of a four-bar (the
intersection of the coupler's and the rocker's circles, Freudenstein's equation solved
geometrically) and against the file's own polynomial."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.errors import ModelFormatError

from .test_corpus_mjcf import EXPECTED as MJCF_CORPUS
from .test_corpus_mjcf import MJCF as MJCF_DIR

# Ground pivots O2 = (0, 0), O4 = (D, 0); the crank points along +y at q = 0; the coupler
# point B is the anchor, given in the coupler's frame (at the crank tip A = (0, A_LEN)).
A_LEN, D = 0.1, 0.3
B_HOME = np.array([0.32, 0.22])  # world position of the loop point at q = 0

FOUR_BAR = f"""<mujoco model="fourbar">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base">
      <geom type="box" size="0.01 0.01 0.01" mass="1"/>
      <body name="crank">
        <joint name="crank_joint" type="hinge" axis="0 0 1" range="-3 3"/>
        <geom type="capsule" fromto="0 0 0 0 {A_LEN} 0" size="0.01" mass="0.1"/>
        <body name="coupler" pos="0 {A_LEN} 0">
          <joint name="coupler_joint" type="hinge" axis="0 0 1"/>
          <geom type="capsule" fromto="0 0 0 0.32 0.12 0" size="0.01" mass="0.1"/>
        </body>
      </body>
      <body name="rocker" pos="{D} 0 0">
        <joint name="rocker" type="hinge" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0.02 0.22 0" size="0.01" mass="0.1"/>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="close" body1="coupler" body2="rocker" anchor="0.32 0.12 0"/>
  </equality>
  <actuator>
    <motor name="m" joint="crank_joint"/>
  </actuator>
</mujoco>
"""


def _closed_form(crank: float) -> np.ndarray:
    """World B for a crank angle: the circle about A (radius |B-A| at home) met with the
    circle about O4 (radius |B-O4|), on the side of the home assembly."""
    a_home = np.array([0.0, A_LEN])
    o4 = np.array([D, 0.0])
    b_len = np.linalg.norm(B_HOME - a_home)
    c_len = np.linalg.norm(B_HOME - o4)
    a = A_LEN * np.array([-np.sin(crank), np.cos(crank)])
    gap = o4 - a
    dist = np.linalg.norm(gap)
    along = (b_len**2 - c_len**2 + dist**2) / (2 * dist)
    across = np.sqrt(b_len**2 - along**2)
    normal = np.array([-gap[1], gap[0]]) / dist
    u, w = o4 - a_home, B_HOME - a_home
    side = np.sign(u[0] * w[1] - u[1] * w[0])  # home: B left of A->O4 or right of it
    return a + along * gap / dist + side * across * normal


@pytest.fixture(scope="module")
def four_bar(tmp_path_factory):
    path = tmp_path_factory.mktemp("mjcf") / "fourbar.xml"
    path.write_text(FOUR_BAR)
    return path


def test_loads_the_loop_and_the_motor(four_bar):
    mech = rsrkit.load(four_bar)
    assert mech.closed_loop.actuation.motors == ("crank_joint",)
    (loop,) = mech.closed_loop.closures
    assert loop.type == "3d"
    names = mech.closed_loop.model.names
    # the rocker's joint is named like its body
    assert (names[loop.joint_a], names[loop.joint_b]) == ("coupler_joint", "rocker")
    assert mech.dof().mobility == 1


@pytest.mark.parametrize("crank", [-0.6, -0.2, 0.25, 0.7])
def test_fk_closes_the_loop_where_the_closed_form_puts_it(four_bar, crank):
    mech = rsrkit.load(four_bar)
    sol = mech.forward_kinematics(np.array([crank]))
    assert sol.converged
    model = mech.closed_loop.model
    data = model.createData()
    pin.framesForwardKinematics(model, data, sol.q)
    a = data.oMf[model.getFrameId("mjcf_connect0_a")].translation
    b = data.oMf[model.getFrameId("mjcf_connect0_b")].translation
    np.testing.assert_allclose(a, b, atol=1e-9)  # the loop is closed
    np.testing.assert_allclose(a[:2], _closed_form(crank), atol=1e-9)
    assert abs(a[2]) < 1e-12


# A planar 3R chain (hinges about z) whose last body is welded to a body sliding along y,
# the slide the motor: one DOF, the weld holding position and orientation.
WELDED = """<mujoco><compiler angle="radian"/><worldbody><body name="base">
  <geom type="sphere" size="0.01" mass="1"/>
  <body name="a"><joint name="ja" axis="0 0 1"/><geom type="sphere" size="0.01" mass="0.1"/>
  <body name="b" pos="0.1 0.05 0"><joint name="jb" axis="0 0 1"/>
  <geom type="sphere" size="0.01" mass="0.1"/>
  <body name="c" pos="0.1 0 0"><joint name="jc" axis="0 0 1"/>
  <geom type="sphere" size="0.01" mass="0.1"/></body></body></body>
  <body name="d" pos="0.2 0.1 0"><joint name="jd" axis="0 1 0" type="slide"/>
  <geom type="sphere" size="0.01" mass="0.1"/></body>
  </body></worldbody>
  <equality><weld body1="c" body2="d"/></equality>
  <actuator><motor joint="jd"/></actuator></mujoco>"""


@pytest.mark.parametrize("slide", [-0.04, -0.02, 0.01])
def test_weld_holds_where_mujoco_says_it_holds(tmp_path, slide):
    """rsrkit's solution put in MuJoCo (qpos = q: hinges and a slide): MuJoCo's own weld
    violation (efc_pos, 6 rows) is zero, and the slide is where the motor put it."""
    mujoco = pytest.importorskip("mujoco")
    path = tmp_path / "welded.xml"
    path.write_text(WELDED)
    mech = rsrkit.load(path)
    (loop,) = mech.closed_loop.closures
    assert loop.type == "6d"
    assert mech.dof().mobility == 1
    sol = mech.forward_kinematics(np.array([slide]))
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    d.qpos[:] = sol.q
    mujoco.mj_forward(m, d)
    rows = d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    assert rows.sum() == 6
    np.testing.assert_allclose(d.efc_pos[rows], 0.0, atol=1e-10)
    assert sol.q[3] == pytest.approx(slide, abs=1e-12)
    assert np.abs(sol.q[:3]).max() > 1e-3  # the chain moved to follow


def test_linear_joint_equality_is_a_coupling(tmp_path):
    xml = """<mujoco><worldbody><body name="l1"><joint name="j1" axis="0 0 1"/>
      <geom type="sphere" size="0.01" mass="0.1"/>
      <body name="l2" pos="0.1 0 0"><joint name="j2" axis="0 0 1"/>
      <geom type="sphere" size="0.01" mass="0.1"/></body></body></worldbody>
      <equality><joint joint1="j2" joint2="j1" polycoef="0.1 -0.5 0 0 0"/></equality>
      <actuator><position joint="j1"/></actuator></mujoco>"""
    path = tmp_path / "coupled.xml"
    path.write_text(xml)
    mech = rsrkit.load(path)
    (c,) = mech.closed_loop.couplings
    assert (c.follower, c.leader, c.multiplier, c.offset) == ("j2", "j1", -0.5, 0.1)
    sol = mech.forward_kinematics(np.array([0.4]))
    assert sol.q[c.follower_q] == pytest.approx(0.1 - 0.5 * 0.4, abs=1e-10)


def test_coupling_about_the_joints_refs_agrees_with_mujoco(tmp_path):
    """MuJoCo's joint equality is written about the reference positions (in degrees
    here, MuJoCo's default unit): at rsrkit's solution, MuJoCo's own equality
    violation (efc_pos) is zero."""
    mujoco = pytest.importorskip("mujoco")
    xml = """<mujoco><worldbody><body name="l1"><joint name="j1" axis="0 0 1" ref="20"/>
      <geom type="sphere" size="0.01" mass="0.1"/>
      <body name="l2" pos="0.1 0 0"><joint name="j2" axis="0 0 1" ref="-35"/>
      <geom type="sphere" size="0.01" mass="0.1"/></body></body></worldbody>
      <equality><joint joint1="j2" joint2="j1" polycoef="0.1 -0.5 0 0 0"/></equality>
      <actuator><motor joint="j1"/></actuator></mujoco>"""
    path = tmp_path / "refs.xml"
    path.write_text(xml)
    mech = rsrkit.load(path)
    sol = mech.forward_kinematics(np.array([0.4]))
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    d.qpos[:] = sol.q  # two hinges: Pinocchio's q is MuJoCo's qpos
    mujoco.mj_forward(m, d)
    rows = d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    assert rows.sum() == 1
    assert abs(d.efc_pos[rows][0]) < 1e-12
    assert abs(sol.q[1] - (0.1 - 0.5 * 0.4)) > 0.1  # the refs matter here


@pytest.mark.parametrize(
    ("edit", "said"),
    [
        (('polycoef="0.1 -0.5 0 0 0"', 'polycoef="0 1 0.2 0 0"'), "is not linear"),
        (('<position joint="j1"/>', '<motor tendon="t"/>'), "drives tendon 't'"),
        (('polycoef="0.1 -0.5 0 0 0"', 'active="false"'), "is inactive"),
        (("<equality>", '<equality><distance geom1="a" geom2="b"/>'), "distance> is not read"),
    ],
)
def test_refusals_name_the_element(tmp_path, edit, said):
    xml = """<mujoco><worldbody><body name="l1"><joint name="j1" axis="0 0 1"/>
      <geom type="sphere" size="0.01" mass="0.1"/>
      <body name="l2" pos="0.1 0 0"><joint name="j2" axis="0 0 1"/>
      <geom type="sphere" size="0.01" mass="0.1"/></body></body></worldbody>
      <equality><joint joint1="j2" joint2="j1" polycoef="0.1 -0.5 0 0 0"/></equality>
      <actuator><position joint="j1"/></actuator></mujoco>"""
    path = tmp_path / "bad.xml"
    path.write_text(xml.replace(*edit))
    with pytest.raises(ModelFormatError, match=said):
        rsrkit.load(path)


def test_cli_dof_reads_the_mjcf(four_bar, capsys):
    assert main(["dof", "--model", str(four_bar)]) == 0
    assert "mobility 1" in capsys.readouterr().out


@pytest.mark.parametrize(
    "text",
    [
        "<mujoco><worldbody><body name='b'></worldbody></mujoco>",  # not XML
        FOUR_BAR.replace('body2="rocker"', 'body2="nobody"'),  # Pinocchio refuses it
    ],
)
def test_cli_bad_mjcf_is_one_line_and_exit_2(tmp_path, capsys, text):
    path = tmp_path / "broken.xml"
    path.write_text(text)
    assert main(["dof", "--model", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "broken.xml" in err and "Traceback" not in err


def test_meshes_are_read_only_from_the_model_folder(tmp_path, four_bar):
    """An included file is checked like the main one: its mesh outside the model's
    folder is refused before Pinocchio reads anything, naming the line."""
    outside = tmp_path / "elsewhere.obj"
    outside.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    folder = tmp_path / "robot"
    folder.mkdir()
    (folder / "assets.xml").write_text(
        f'<mujoco><asset><mesh name="m" file="{outside}"/></asset></mujoco>'
    )
    (folder / "robot.xml").write_text(
        FOUR_BAR.replace("<worldbody>", '<include file="assets.xml"/><worldbody>')
    )
    with pytest.raises(ModelFormatError, match=r"assets.xml: line 1: <mesh file=.*outside"):
        rsrkit.load(folder / "robot.xml")


def _assert_closes_where_the_closed_form_says(mech, crank: float) -> None:
    """FK of the four-bar at ``crank`` puts its loop point where _closed_form does."""
    sol = mech.forward_kinematics(np.array([crank]))
    model = mech.closed_loop.model
    data = model.createData()
    pin.framesForwardKinematics(model, data, sol.q)
    b = data.oMf[model.getFrameId("mjcf_connect0_b")].translation
    np.testing.assert_allclose(b[:2], _closed_form(crank), atol=1e-9)


def test_convert_writes_an_mjcf_file_as_a_model_folder(four_bar, tmp_path):
    """The written folder is the four-bar (tests/test_mjcf_convert.py checks it against MuJoCo)."""
    assert main(["convert", str(four_bar), str(tmp_path / "out")]) == 0
    _assert_closes_where_the_closed_form_says(rsrkit.load(tmp_path / "out"), 0.25)


_TENDON_HAND = """<mujoco><worldbody>
  <body name="l1"><joint name="j1" axis="0 0 1"/><geom type="sphere" size="0.01" mass="0.1"/>
    <site name="s1" pos="0.05 0 0"/>
    <body name="l2" pos="0.1 0 0"><joint name="j2" axis="0 0 1"/>
      <geom type="sphere" size="0.01" mass="0.1"/><site name="s2" pos="0.05 0 0"/>
    </body></body></worldbody>
  <tendon><spatial name="pull"><site site="s1"/><site site="s2"/></spatial></tendon>
  <actuator><position joint="j1"/><position tendon="pull"/><motor site="s2" gear="0 0 1 0 0 0"/>
  </actuator></mujoco>"""


def test_actuators_that_drive_no_joint_are_left_out_in_one_note(tmp_path):
    """A spatial tendon's or a site's actuator moves no joint of its own: the robot loads
    with its joint motors, and one note names the others (rsrkit's motors are joints)."""
    path = tmp_path / "hand.xml"
    path.write_text(_TENDON_HAND)
    mech = rsrkit.load(path)
    assert list(mech.actuation.motors) == ["j1"]
    (note,) = mech.load_notes
    assert "2 actuator(s) drive no joint" in note
    assert "spatial tendon 'pull'" in note and "site 's2'" in note
    sol = mech.forward_kinematics(np.array([0.3]))
    assert abs(sol.q[0] - 0.3) < 1e-12  # the motor, where asked; j2 passive (no loop)


def test_an_actuator_that_drives_nothing_is_refused(tmp_path):
    path = tmp_path / "bad.xml"
    path.write_text(_TENDON_HAND.replace('<motor site="s2" gear="0 0 1 0 0 0"/>', "<motor/>"))
    with pytest.raises(ModelFormatError, match="drives nothing"):
        rsrkit.load(path)


def test_the_aero_hand_loads_with_its_joint_motor():
    """Menagerie's Aero hand drives six spatial tendons and one joint (the thumb's
    abduction): it loads with that motor, and its mobility is the hand count of
    docs/robot_corpus.md (11: 16 hinges, five pip-dip couplings)."""
    from tests.test_corpus_mjcf import EXPECTED, MJCF

    exp = EXPECTED["menagerie_aero_hand"]
    mech = rsrkit.load(MJCF / "menagerie_aero_hand" / exp["file"])
    assert len(mech.actuation.motors) == 1
    assert "6 actuator(s) drive no joint" in mech.load_notes[0]
    assert mech.dof().mobility == exp["mob"]


# The four-bar with its equality and its actuator in included files (nested: the actuator's
# file includes the equality's), as Menagerie's ALOHA keeps its actuators in
# joint_position_actuators.xml.
_SPLIT = {
    "robot.xml": FOUR_BAR.replace(
        FOUR_BAR[FOUR_BAR.index("  <equality>") : FOUR_BAR.index("</mujoco>")],
        '  <include file="parts/drive.xml"/>\n',
    ),
    "parts/drive.xml": '<mujoco>\n  <include file="parts/loop.xml"/>\n'
    '  <actuator><motor name="m" joint="crank_joint"/></actuator>\n</mujoco>\n',
    "parts/loop.xml": "<mujoco>\n  <equality>\n"
    '    <connect name="close" body1="coupler" body2="rocker" anchor="0.32 0.12 0"/>\n'
    "  </equality>\n</mujoco>\n",
}


def _write(folder, files):
    for name, text in files.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text(text)
    return folder / "robot.xml"


def test_actuators_and_equalities_of_included_files_are_read_as_mujoco_reads_them(tmp_path):
    """MuJoCo reads an <include> as its file's text: the loop and the motor of the
    included files are the model's, as MuJoCo compiles them (its actuator's joint, its
    equality), and FK closes that loop where the closed form puts it."""
    mujoco = pytest.importorskip("mujoco")
    path = _write(tmp_path, _SPLIT)
    mj = mujoco.MjModel.from_xml_path(str(path))
    mech = rsrkit.load(path)
    driven = [mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_JOINT, j) for j in mj.actuator_trnid[:, 0]]
    assert mech.closed_loop.actuation.motors == tuple(driven) == ("crank_joint",)
    assert len(mech.closed_loop.closures) == mj.neq == 1
    assert mech.dof().mobility == mj.nv - mj.neq * 2  # a planar connect removes 2 freedoms
    _assert_closes_where_the_closed_form_says(mech, 0.25)


def _mujoco_at(mujoco, path, qpos):
    """MuJoCo's model of ``path`` and its data after mj_forward at ``qpos``."""
    mj = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(mj)
    d.qpos[:] = qpos
    mujoco.mj_forward(mj, d)
    return mj, d


def test_a_joint_coupling_of_an_included_file_is_a_coupling(tmp_path):
    """An included <equality><joint> couples the joints (j2 = 2 j1 here) and an included
    actuator drives j1: mobility 1, not 2 with no motor."""
    mujoco = pytest.importorskip("mujoco")
    arm = """<mujoco model="arm"><worldbody><body name="a">
  <joint name="j1" axis="0 0 1"/><geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.01"/>
  <body name="b" pos="0.1 0 0"><joint name="j2" axis="0 0 1"/>
  <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.01"/></body></body></worldbody>
  <include file="extra.xml"/></mujoco>"""
    extra = """<mujoco><equality><joint joint1="j2" joint2="j1" polycoef="0 2 0 0 0"/>
  </equality><actuator><position name="m1" joint="j1"/></actuator></mujoco>"""
    path = tmp_path / "arm.xml"
    path.write_text(arm)
    (tmp_path / "extra.xml").write_text(extra)
    mech = rsrkit.load(path)
    assert mech.closed_loop.actuation.motors == ("j1",) and mech.dof().mobility == 1
    sol = mech.forward_kinematics(np.array([0.3]))
    _, d = _mujoco_at(mujoco, path, sol.q)
    assert abs(d.efc_pos[0]) < 1e-12 and abs(sol.q[1] - 0.6) < 1e-12  # MuJoCo's equality holds


def test_a_problem_in_an_included_file_names_that_file_and_its_line(tmp_path):
    files = dict(_SPLIT)
    files["parts/loop.xml"] = files["parts/loop.xml"].replace(
        "<connect", '<tendon tendon1="t"/>\n    <connect'
    )
    with pytest.raises(
        ModelFormatError, match=r"parts/loop.xml: line 3: <equality><tendon> is not"
    ):
        rsrkit.load(_write(tmp_path, files))


def test_a_mesh_of_an_included_file_is_found_in_the_main_files_meshdir(tmp_path):
    """MuJoCo resolves an included file's mesh against the main file's compiler meshdir."""
    pytest.importorskip("mujoco")
    files = dict(_SPLIT)
    files["robot.xml"] = (
        files["robot.xml"]
        .replace(
            '<compiler angle="radian"/>',
            '<compiler angle="radian" meshdir="meshes"/>\n  <include file="parts/assets.xml"/>',
        )
        .replace('<geom type="box"', '<geom type="mesh" mesh="tri" mass="1"/><geom type="box"')
    )
    files["parts/assets.xml"] = '<mujoco><asset><mesh name="tri" file="tri.obj"/></asset></mujoco>'
    files["meshes/tri.obj"] = (
        "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 0 0 0.01\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"
    )
    mech = rsrkit.load(_write(tmp_path, files))
    assert mech.closed_loop.actuation.motors == ("crank_joint",)


_TRI = "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 0 0 0.01\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"


def _with_mesh(compiler: str, mesh_file: str) -> dict[str, str]:
    """The four-bar with a mesh geometry, under the given compiler attributes."""
    files = dict(_SPLIT)
    files["robot.xml"] = (
        files["robot.xml"]
        .replace('<compiler angle="radian"/>', compiler)
        .replace(
            '<geom type="box"',
            '<geom type="mesh" mesh="tri" mass="1"/><geom type="box"',
            1,
        )
        .replace(
            "<worldbody>", f'<asset><mesh name="tri" file="{mesh_file}"/></asset>\n  <worldbody>'
        )
    )
    return files


def test_strippath_resolves_meshes_as_pinocchio_reads_them(tmp_path):
    """Under strippath="true" MuJoCo and Pinocchio read meshdir/NAME, the file's folders
    dropped: the check names that file (outside the folder here), not the decoy that the
    written path points at inside it."""
    model = tmp_path / "model"
    files = _with_mesh(
        '<compiler angle="radian" meshdir="../outside" strippath="true"/>', "decoy/tri.obj"
    )
    files["decoy/tri.obj"] = _TRI
    (tmp_path / "outside").mkdir()
    (tmp_path / "outside" / "tri.obj").write_text(_TRI)
    with pytest.raises(ModelFormatError, match=r"<mesh file='tri.obj'>: .*outside the model"):
        rsrkit.load(_write(model, files))
    files["robot.xml"] = files["robot.xml"].replace('meshdir="../outside" ', "")
    files["tri.obj"] = _TRI
    assert rsrkit.load(_write(model, files)).collision_model.ngeoms >= 1  # strippath, inside


def test_compilers_that_name_different_mesh_folders_are_refused(tmp_path):
    """Pinocchio 4.1 reads the first <compiler>, MuJoCo merges them: two meshdirs would
    have them read different files (one outside the folder)."""
    files = _with_mesh(
        '<compiler angle="radian" meshdir="../outside"/><compiler meshdir="meshes"/>', "tri.obj"
    )
    files["meshes/tri.obj"] = _TRI
    with pytest.raises(ModelFormatError, match=r"<compiler meshdir='meshes'> after meshdir="):
        rsrkit.load(_write(tmp_path, files))


def test_the_meshes_pinocchio_read_are_checked_after_it_read_them(tmp_path, monkeypatch):
    """Whatever the MJCF pre-check concludes, the geometry Pinocchio built is checked by
    the rule of every command (resources.check_geometry) before the model is returned."""
    from rsrkit.core.io import mjcf

    monkeypatch.setattr(mjcf, "_check_files", lambda *args: 0)  # a pre-check that missed it
    model = tmp_path / "model"
    (tmp_path / "outside").mkdir()
    (tmp_path / "outside" / "tri.obj").write_text(_TRI)
    files = _with_mesh('<compiler angle="radian" meshdir="../outside"/>', "tri.obj")
    with pytest.raises(ModelFormatError, match=r"geometry .*tri.obj.* outside the model"):
        rsrkit.load(_write(model, files))


def test_a_tendon_over_a_chain_of_coupled_joints_drives_the_chains_leader(tmp_path):
    """Stretch 3's telescopic arm: a fixed tendon over four slides coupled as a chain (s0 =
    s1, s1 = s2, s2 = s3), its actuator on the tendon: no joint is coupled to all the
    others directly. The motor is the joint they all follow, s3; with it held, MuJoCo's
    equalities hold at rsrkit's FK and the tendon is as long as MuJoCo says."""
    mujoco = pytest.importorskip("mujoco")
    bodies = ""
    for k in range(4):
        bodies += (
            f'<body name="b{k}" pos="0 0 {0.1 if k else 0}"><joint name="s{k}" type="slide" '
            f'axis="1 0 0" range="0 0.2"/><geom type="box" size="0.02 0.02 0.02" mass="0.1"/>'
        )
    text = f"""<mujoco model="arm"><worldbody>{bodies}{"</body>" * 4}</worldbody>
  <equality><joint joint1="s0" joint2="s1"/><joint joint1="s1" joint2="s2"/>
  <joint joint1="s2" joint2="s3"/></equality>
  <tendon><fixed name="extend"><joint joint="s0" coef="1"/><joint joint="s1" coef="1"/>
  <joint joint="s2" coef="1"/><joint joint="s3" coef="1"/></fixed></tendon>
  <actuator><position name="m" tendon="extend" kp="100"/></actuator></mujoco>"""
    path = tmp_path / "arm.xml"
    path.write_text(text)
    mech = rsrkit.load(path)
    assert mech.closed_loop.actuation.motors == ("s3",) and mech.dof().mobility == 1
    sol = mech.forward_kinematics(np.array([0.05]))
    mj, d = _mujoco_at(mujoco, path, sol.q)
    np.testing.assert_allclose(d.efc_pos[: mj.neq], 0.0, atol=1e-12)  # the equalities hold
    assert abs(d.ten_length[0] - 0.2) < 1e-12  # s0 + ... + s3, each at the motor's 0.05


_GEOM = '<geom type="sphere" size="0.01" mass="0.1"/>'


_SLIDE = '<joint name="s" type="slide" axis="1 0 0" range="-0.1 0.2"/>'
_CLASS = '<default><default class="sl"><joint type="slide" range="-0.1 0.2"/></default></default>'


@pytest.mark.parametrize(
    "compiler, defaults, joints",
    [
        ("", "", _SLIDE),
        ('<compiler angle="radian"/>', "", _SLIDE),
        ("", '<default><joint range="-0.1 0.2"/></default>', '<joint name="s" type="slide"/>'),
        ("", _CLASS, '<joint name="s" class="sl" axis="1 0 0"/>'),
        ("", "", _SLIDE + '<joint name="h" type="hinge" axis="0 0 1" range="-30 30"/>'),
        ("", "", '<joint name="s" type="slide" limited="false" range="-0.1 0.2"/>'),
        ("", "", '<joint name="h" type="hinge" limited="false" range="-30 30"/>'),
        ("", "", '<joint name="h" type="hinge" limited="true" range="-30 40"/>'),
        ("", "", '<joint name="h" type="hinge" axis="0 0 1"/>'),
        ("", "", '<joint name="h" type="hinge" ref="45" range="-30 60"/>'),
        ("", "", '<joint name="s" type="slide" ref="0.05" range="-0.1 0.2"/>'),
    ],
)
def test_joint_limits_are_the_ones_mujoco_compiles(tmp_path, compiler, defaults, joints):
    """A slide's range is metres whatever the compiler's angle unit, limited="false" lifts
    a range, and a default class's range and type count: the model's limits are MuJoCo's
    (jnt_range where jnt_limited, else none). Pinocchio 4.1 alone reads a slide's range
    as degrees (0.2 m -> 0.0035 m), keeps the range of limited="false" and shifts the
    limits of a joint with a ref by -ref (Menagerie Cassie's knees were 0.785 rad off)."""
    mujoco = pytest.importorskip("mujoco")
    first = joints.split('name="')[1].split('"')[0]
    text = (
        f'<mujoco model="j">{compiler}{defaults}<worldbody><body name="a">{joints}{_GEOM}'
        f'</body></worldbody><actuator><motor joint="{first}"/></actuator></mujoco>'
    )
    path = tmp_path / "j.xml"
    path.write_text(text)
    mj = mujoco.MjModel.from_xml_path(str(path))
    model = rsrkit.load(path, respect_limits=False).closed_loop.model
    for j in range(mj.njnt):
        name = mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_JOINT, j)
        q = model.joints[model.getJointId(name)].idx_q
        want = mj.jnt_range[j] if mj.jnt_limited[j] else (-np.inf, np.inf)
        got = (model.lowerPositionLimit[q], model.upperPositionLimit[q])
        np.testing.assert_allclose(got, want, rtol=1e-15, err_msg=name)


@pytest.mark.parametrize(
    "defaults, geom",
    [
        ("", '<geom type="sdf" mesh="m" size="0.1"/>'),
        ('<default><default class="g"><geom type="hfield"/></default></default>',
         '<geom class="g" size="0.1"/>'),
    ],
)  # fmt: skip
def test_a_geom_pinocchio_cannot_build_is_named_with_its_line(tmp_path, defaults, geom):
    """Pinocchio 4.1's parser stops at an sdf or hfield geom with "geomType does not
    exist": the refusal names the geom's line and type (its class's too)."""
    text = f"""<mujoco model="g">{defaults}<worldbody><body name="a">
<joint name="h" axis="0 0 1"/>{_GEOM}
{geom}</body></worldbody><actuator><motor joint="h"/></actuator></mujoco>"""
    path = tmp_path / "g.xml"
    path.write_text(text)
    with pytest.raises(ModelFormatError, match=r"g.xml: line 3: <geom type='(sdf|hfield)'>"):
        rsrkit.load(path)


@pytest.mark.parametrize("name", sorted(MJCF_CORPUS))
def test_the_corpus_robots_have_mujocos_joint_limits(name):
    """Every MJCF robot of the corpus: each hinge's and slide's limits are MuJoCo's
    jnt_range (unbounded where not jnt_limited). Menagerie Cassie's knees and tarsi were
    0.785 rad off (Pinocchio shifts a joint's limits by its ref)."""
    mujoco = pytest.importorskip("mujoco")
    path = MJCF_DIR / name / MJCF_CORPUS[name]["file"]
    mj = mujoco.MjModel.from_xml_path(str(path))
    model = rsrkit.load(path, respect_limits=False).closed_loop.model
    checked = 0
    for j in range(mj.njnt):
        if mj.jnt_type[j] not in (
            int(mujoco.mjtJoint.mjJNT_HINGE),
            int(mujoco.mjtJoint.mjJNT_SLIDE),
        ):
            continue
        joint = mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_JOINT, j)
        q = model.joints[model.getJointId(joint)].idx_q
        want = mj.jnt_range[j] if mj.jnt_limited[j] else (-np.inf, np.inf)
        got = (model.lowerPositionLimit[q], model.upperPositionLimit[q])
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15, err_msg=joint)
        checked += 1
    assert checked > 0


def _assert_mujocos_joint_dynamics(path) -> int:
    """Every named joint of the MJCF file ``path``, loaded by rsrkit: its degrees of
    freedom's damping, dry friction and armature are MuJoCo's compiled dof_damping,
    dof_frictionloss and dof_armature. Returns the joints checked."""
    mujoco = pytest.importorskip("mujoco")
    mj = mujoco.MjModel.from_xml_path(str(path))
    model = rsrkit.load(path, respect_limits=False).closed_loop.model
    width = {0: 6, 1: 3, 2: 1, 3: 1}  # MuJoCo's free, ball, slide, hinge
    checked = 0
    for j in range(mj.njnt):
        nv = width[int(mj.jnt_type[j])]
        joint = mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_JOINT, j)
        if not joint:  # an unnamed joint (Menagerie Cassie's free base): no name to match
            continue
        v, dof = model.joints[model.getJointId(joint)].idx_v, mj.jnt_dofadr[j]
        for ours, theirs in (
            (model.damping, mj.dof_damping),
            (model.friction, mj.dof_frictionloss),
            (model.armature, mj.dof_armature),
        ):
            np.testing.assert_array_equal(ours[v : v + nv], theirs[dof : dof + nv], joint)
        checked += 1
    return checked


def test_a_ball_joints_damping_and_friction_are_mujocos(tmp_path):
    """Pinocchio 4.1 reads a ball's or free joint's armature but leaves its damping and
    frictionloss at 0: the loader gives them MuJoCo's values, the joint's own or its
    class's."""
    text = """<mujoco model="b"><default><joint damping="0.2"/>
<default class="rod"><joint type="ball" frictionloss="0.4"/></default></default>
<worldbody><body name="a"><joint name="b" type="ball" damping="0.01" armature="0.03"/>
<geom type="sphere" size="0.1" mass="1"/><body name="c" pos="0 0 0.2" childclass="rod">
<joint name="r"/><geom type="sphere" size="0.1" mass="1"/>
<body name="e" pos="0 0 0.2"><joint name="h" type="hinge" axis="0 0 1" frictionloss="0.6"/>
<geom type="sphere" size="0.1" mass="1"/></body></body></body>
<body name="f"><joint name="fr" type="free" damping="0.5" frictionloss="0.1"/>
<geom type="sphere" size="0.1" mass="1"/></body></worldbody>
<actuator><motor joint="h"/></actuator></mujoco>"""
    path = tmp_path / "b.xml"
    path.write_text(text)
    assert _assert_mujocos_joint_dynamics(path) == 4
    model = rsrkit.load(path).closed_loop.model
    assert model.damping[:3].tolist() == [0.01] * 3 and model.friction[3:6].tolist() == [0.4] * 3


@pytest.mark.parametrize("name", sorted(MJCF_CORPUS))
def test_the_corpus_robots_have_mujocos_joint_damping_friction_and_armature(name):
    """Every MJCF robot of the corpus (Menagerie Cassie's two ball joints, damping 0.01,
    lost theirs to Pinocchio's parser)."""
    assert _assert_mujocos_joint_dynamics(MJCF_DIR / name / MJCF_CORPUS[name]["file"]) > 0


@pytest.mark.parametrize("preset", ["paper", "paper_eq9"])
def test_an_exported_stack_loads_at_its_keyframe_home_in_the_designed_mode(tmp_path, preset):
    """rsrkit's MJCF export of the double layer, read back (and converted to a folder):
    the home search starts from the file's home keyframe (else from MuJoCo's qpos0, the
    hinges at their refs), so FK answers where the paper's closed form puts the top
    platform. From Pinocchio's neutral (every hinge at 0,
    singular) the search had closed in another mode, 8 cm off at random motors."""
    from rsrkit.rsr.closed_form import design_poses

    out = tmp_path / "double.xml"
    args = ["export-mjcf", "--mechanism", "double", "--out", str(out)]
    assert main(args + ([] if preset == "paper" else ["--preset", preset])) == 0
    assert main(["convert", str(out), str(tmp_path / "folder")]) == 0
    # without its keyframe, MuJoCo's qpos0 (every hinge at its ref) is the start
    text = out.read_text(encoding="utf-8")
    keyless = tmp_path / "keyless.xml"
    keyless.write_text(text[: text.index("<keyframe>")] + text[text.index("</keyframe>") + 11 :])
    design = rsrkit.load("rsr_double").design if preset == "paper" else None
    if design is None:
        design = rsrkit.build(rsrkit.PAPER_EQ9, layers=2).design
    home = design.layer.home_input
    rng = np.random.default_rng(2)
    for mech in (rsrkit.load(out), rsrkit.load(tmp_path / "folder"), rsrkit.load(keyless)):
        for beta in [np.full(3, home), *(home + rng.uniform(-0.2, 0.2, (5, 3)))]:
            top = mech.forward_kinematics(beta, frames=["l2_platform"]).frames["l2_platform"]
            paper = design_poses(design, beta).top
            np.testing.assert_allclose(top.translation, paper.position[0], atol=1e-9)
            np.testing.assert_allclose(top.rotation, paper.rotation[0], atol=1e-9)


def test_the_freedoms_of_a_single_hinge_are_its_rotation(tmp_path, capsys):
    """A one-joint model: Pinocchio's 6 x 1 frame Jacobian comes back from eigenpy as a
    (6,) array, and ``dof`` tracebacked on the product with it. Its one freedom is the
    hinge's rotation about z through the joint, 0.1 m up (the file's own numbers)."""
    from rsrkit.cli import main
    from rsrkit.core.analysis.mobility import mobility

    path = tmp_path / "hinge.xml"
    path.write_text(
        '<mujoco model="hinge"><worldbody><body name="link1" pos="0 0 0.1">'
        '<joint name="j1" type="hinge" axis="0 0 1" range="-1 1"/>'
        '<geom type="box" size="0.05 0.01 0.01" mass="0.1"/></body></worldbody>'
        '<actuator><position name="a1" joint="j1"/></actuator></mujoco>'
    )
    mech = rsrkit.load(path)
    report = mobility(mech, mech.q0)
    assert report.mobility == 1
    assert main(["dof", "--model", str(path)]) == 0
    out = capsys.readouterr().out
    assert "rotation about (+0.0000, +0.0000, +1.0000) through (+0.000, +0.000, +100.000) mm" in out
