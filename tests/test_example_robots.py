"""example-robot-data's Cassie, loaded with its SDF loop joints from a fresh install.

References: tests/reference/ (loop residuals from Pinocchio's frame placements, with no
rsrkit code) on the converted folder, and the hand count of the mobility by Grübler with
each loop's order (tests/test_sdf.py states it: nv - sum of the loops' orders).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.io.convert import convert
from rsrkit.core.io.example_robots import EXAMPLE_ROBOTS, example_robot_data_dir, load_sdf
from rsrkit.errors import UnknownNameError

from .reference import load_reference, loop_residual, motor_values

#: Mobility with the motors free, counted by hand in tests/test_sdf.py (nv minus each
#: loop's order, redundant rows of planar loops added back): cassie.sdf 20, cassie_v2 12.
HAND_MOBILITY = {"cassie": 20, "cassie_v2": 12}


@pytest.fixture(scope="module")
def cassie():
    return rsrkit.load_example_robot("cassie")


@pytest.fixture(scope="module")
def cassie_folder(tmp_path_factory):
    out = tmp_path_factory.mktemp("cassie") / "cassie"
    convert("cassie", out)
    return out


def test_the_names_are_listed_and_unknown_ones_say_which_exist():
    assert "cassie" in rsrkit.list_example_robots()
    with pytest.raises(rsrkit.UnknownNameError, match="cassie"):
        rsrkit.load_example_robot("cassy")


def test_cassies_loops_close_at_its_reference_pose(cassie, cassie_folder):
    ref = load_reference(cassie_folder)
    assert ref.model.nq == cassie.nq
    assert len(cassie.closures) == 6
    assert np.abs(loop_residual(ref, cassie.q0)).max() < 1e-9


@pytest.mark.parametrize("name", sorted(HAND_MOBILITY))
def test_mobility_matches_the_hand_count(name):
    assert rsrkit.load_example_robot(name).dof().mobility == HAND_MOBILITY[name]


def test_fk_near_home_is_rechecked_by_the_reference(cassie, cassie_folder):
    ref = load_reference(cassie_folder)
    home = cassie.motor_values(cassie.q0)
    lo, hi = cassie.motor_bounds
    rng = np.random.default_rng(5)
    answered = 0
    for _ in range(8):
        motors = np.clip(home + rng.uniform(-0.05, 0.05, home.size), lo, hi)
        sol = cassie.forward_kinematics(motors)
        answered += 1
        assert np.abs(loop_residual(ref, sol.q)).max() < 1e-9
        np.testing.assert_allclose(motor_values(ref, sol.q), motors, atol=1e-10)
        assert set(sol.frames) == {"left-foot", "right-foot"}
    assert answered == 8


def test_ik_brings_both_feet_to_targets(cassie):
    home = cassie.motor_values(cassie.q0)
    lo, hi = cassie.motor_bounds
    sol = cassie.forward_kinematics(np.clip(home + 0.03, lo, hi))
    goal = {f: sol.frames[f].translation for f in ("left-foot", "right-foot")}
    ik = cassie.inverse_kinematics(goal)
    data = cassie.model.createData()
    pin.framesForwardKinematics(cassie.model, data, ik.q)
    for frame, target in goal.items():
        reached = data.oMf[cassie.model.getFrameId(frame)].translation
        assert np.linalg.norm(reached - target) < 1e-8


def test_load_reads_an_sdf_file_and_the_example_name(cassie):
    root = example_robot_data_dir()
    direct = rsrkit.load(root / "cassie_description/robots/cassie.sdf")
    assert direct.nq == cassie.nq and len(direct.closures) == len(cassie.closures)
    assert rsrkit.load("cassie").nq == cassie.nq


def test_the_table_settings_are_given_at_construction(cassie):
    entry = EXAMPLE_ROBOTS["cassie"]
    assert cassie.singular_rcond == entry.singular_rcond == 1e-8  # its knee springs
    assert cassie.closed_loop.singular_rcond == entry.singular_rcond
    assert cassie.end_effectors == entry.end_effectors == ("left-foot", "right-foot")
    root = example_robot_data_dir()
    with pytest.raises(UnknownNameError, match="has no frame 'toe'"):
        load_sdf(root / entry.path, motors=entry.motors, end_effectors=["toe"])


def test_the_dof_report_takes_the_given_feet_as_platform(cassie):
    """Cassie's table names its feet: the report takes the last one, the right foot, which
    its five right-leg motors (hip roll, yaw, pitch, knee, foot) hold in 5 DOF. The same
    file loaded without the table's end effectors gets the default rule's platform: the
    body where two of a leg's three loops meet, the right shin."""
    r = cassie.dof()
    assert r.platform.name == EXAMPLE_ROBOTS["cassie"].end_effectors[-1] == "right-foot"
    right_motors = [m for m in EXAMPLE_ROBOTS["cassie"].motors if m.startswith("right-")]
    assert r.platform_dof == len(right_motors) == 5 and r.actuation_ok
    plain = rsrkit.load(example_robot_data_dir() / EXAMPLE_ROBOTS["cassie"].path)
    default = plain.dof().platform
    assert default.name == "right-shin" and "2 of the 6 loops meet" in default.rule


def test_convert_writes_a_folder_every_command_loads(tmp_path, capsys, cassie):
    out = tmp_path / "cassie"
    assert main(["convert", "cassie", str(out)]) == 0
    again = rsrkit.load(out)
    assert again.nq == cassie.nq and again.actuation.motors == cassie.actuation.motors
    assert main(["convert", "cassie", str(out)]) == 0  # over its own earlier output
    (out / "notes.txt").write_text("mine")  # a file the new folder would not hold: refused
    assert main(["convert", "cassie", str(out)]) == 2
    err = capsys.readouterr().err
    assert "notes.txt" in err and "--force" in err and len(err.strip().splitlines()) == 1
    assert (out / "notes.txt").read_text() == "mine"
    assert main(["convert", "cassie", str(out), "--force"]) == 0  # replaced whole
    assert sorted(p.name for p in out.iterdir()) == ["robot.urdf", "robot.yaml"]
    # a folder that is not a model's is never replaced, --force or not
    project = tmp_path / "project"
    project.mkdir()
    (project / "important.txt").write_text("mine")
    for force in ([], ["--force"]):
        assert main(["convert", "cassie", str(project), *force]) == 2
        assert "is not a model folder" in capsys.readouterr().err
        assert (project / "important.txt").read_text() == "mine"


def test_a_converted_example_robot_loads_with_its_own_settings(cassie, cassie_folder, capsys):
    """The folder convert writes records the robot's singularity threshold (rsrkit.
    singular_rcond: Cassie's knee springs keep its reciprocal condition near 1e-7 at every
    pose), so it loads as rsrkit.load("cassie") does; before, fk --model on it refused
    home as singular. An explicit argument still wins over the file's tolerance."""
    assert "singular_rcond: 1.0e-08" in (cassie_folder / "robot.yaml").read_text()
    folder = rsrkit.load(cassie_folder)
    assert folder.closed_loop.singular_rcond == cassie.closed_loop.singular_rcond == 1e-8
    assert main(["fk", "--model", str(cassie_folder)]) == 0
    capsys.readouterr()
    assert rsrkit.load(cassie_folder, tolerance=1e-9).closed_loop.tolerance == 1e-9


def test_a_converted_cassie_v2_keeps_its_tolerance_and_lifted_limits(tmp_path):
    """cassie_v2 loads with tolerance 1e-8 and its limits lifted (its reference pose puts
    the foot motors at 0, outside their ranges): the converted folder records both and
    loads the same way, its home closing as the name's does."""
    out = tmp_path / "cassie_v2"
    convert("cassie_v2", out)
    text = (out / "robot.yaml").read_text()
    assert "tolerance: 1.0e-08" in text and "respect_limits: false" in text
    named, folder = rsrkit.load("cassie_v2"), rsrkit.load(out)
    for mech in (named, folder):
        assert mech.closed_loop.tolerance == 1e-8 and mech.closed_loop.respect_limits is False
    home = named.motor_values(named.q0)
    assert np.allclose(folder.motor_values(folder.q0), home, atol=1e-9)
    assert folder.forward_kinematics(home).residual <= 1e-8 * folder.scale


def test_the_viewer_page_of_cassie_carries_its_meshes(tmp_path, capsys):
    page = tmp_path / "cassie.html"
    assert main(["export-html", "--model", "cassie", "--out", str(page)]) == 0
    text = page.read_text()
    assert page.stat().st_size > 1_000_000  # the STL meshes are embedded
    assert "meshcat" in text.lower()


def test_a_converted_example_robot_keeps_its_end_effectors(cassie, cassie_folder):
    """The folder records the table's end effectors (rsrkit.end_effectors in robot.yaml):
    it reports the feet and analyses the right foot as the name does (it took the default
    rule's right shin and ten *-reference frames: platform DOF 4 where the name has 5)."""
    assert "end_effectors:" in (cassie_folder / "robot.yaml").read_text()
    folder = rsrkit.load(cassie_folder)
    assert folder.end_effectors == cassie.end_effectors == EXAMPLE_ROBOTS["cassie"].end_effectors
    ours, theirs = folder.dof(), cassie.dof()
    assert ours.platform.name == theirs.platform.name == "right-foot"
    assert ours.platform_dof == theirs.platform_dof == 5


def test_a_sidecars_end_effectors_must_be_frame_names(tmp_path):
    from rsrkit.core.io.sidecar import parse_sidecar

    text = "closed_loop: []\ntype: []\nname_mot: [a]\nrsrkit:\n  end_effectors: [1, 2]\n"
    with pytest.raises(rsrkit.ModelFormatError, match="end_effectors must be a list"):
        parse_sidecar(text, "robot.yaml")
