"""The Gazebo SDF robots of the corpus (tests/data/robots_sdf/) against an SDF reference.

For every robot of tests/robot_corpus.py's ``SDF_ROBOTS``: ``rsrkit convert`` reads the
published file (motors from ``--motors``, the file names none); the mobility rsrkit
reports equals the hand count of docs/robot_corpus.md ("SDF robots") and the rank of
tests/reference/sdf_joints.py (every link a free body, every SDF joint its forbidden
relative twists: no tree, no cut, no rsrkit code); forward kinematics at moved motors
returns a configuration in which, read with plain Pinocchio from the written URDF, every
SDF joint of the original file does only what its type allows and every motor sits where
it was asked; the default platform is the moving platform; every command runs on it from
the command line (dof, fk, ik to a reachable and an unreachable target, export-mjcf),
each answer re-checked. ``EXPECTED`` is the doc's table; a test keeps the two equal.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main as cli_main
from tests.reference import load_reference, loop_residual
from tests.reference.closure import load_mjcf_reference, mjcf_residual
from tests.reference.sdf_joints import joint_errors, mobility, read_sdf_ref
from tests.robot_corpus import SDF_DIR, SDF_ROBOTS, convert_sdf, sdf_file

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "robot_corpus.md"

#: name -> root link, tree size nq/nv of the written URDF, loops, hand-count mobility
#: (``mob``), freedoms left with the motors locked (``idle``: they do not move the
#: platform, a rod's spin), the moving platform, its
#: freedoms and their kind, the motor offsets of the moved pose, and a fragment of the
#: conversion's notes.
EXPECTED = {
    "ingram_stewart": dict(
        root="base_link",
        nq=43,
        nv=42,
        loops="6x6d",
        mob=6,
        idle=0,
        platform="platform_link",
        platform_dof=6,
        motion="3R3T",
        moved=0.01 * np.arange(1, 7),  # piston extensions [m]: lengths 0.01..0.06 m
        note="read as SDFormat reads them",  # the 0.1" radii
    ),
    "archirob_delta": dict(
        root="base_link",
        nq=24,
        nv=24,
        loops="5x3d",
        mob=9,
        idle=6,  # the six rods' spins
        platform="platform_link",
        platform_dof=3,
        motion="0R3T",
        moved=np.array([0.05, -0.03, 0.02]),  # crank angles [rad]
        note="ball joints in the tree",
    ),
}


@pytest.fixture(scope="module", params=sorted(SDF_ROBOTS))
def robot(request, tmp_path_factory):
    name = request.param
    folder = convert_sdf(name, tmp_path_factory.mktemp(name))
    return name, folder, rsrkit.load(folder), read_sdf_ref(sdf_file(name), EXPECTED[name]["root"])


def _link_poses(folder: Path, q: np.ndarray) -> dict[str, pin.SE3]:
    """World pose of every URDF link at q, by plain Pinocchio on the written file."""
    model = pin.buildModelFromUrdf(str(folder / "robot.urdf"))
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    return {f.name: data.oMf[k] for k, f in enumerate(model.frames) if f.type == pin.FrameType.BODY}


def test_convert_from_the_command_line(tmp_path, capsys):
    for name, (_rel, motors) in SDF_ROBOTS.items():
        out = tmp_path / name
        assert (
            cli_main(["convert", str(sdf_file(name)), str(out), "--motors", ",".join(motors)]) == 0
        )
        assert (out / "robot.urdf").is_file() and (out / "robot.yaml").is_file()
        # the conversion's notes head the written URDF (here: the 0.1" radii)
        head = (out / "robot.urdf").read_text(encoding="utf-8").split("-->", 1)[0]
        assert head.startswith("<!-- rsrkit:") and EXPECTED[name]["note"] in head
        mech = rsrkit.load(out)
        assert tuple(mech.actuation.motors) == motors
        assert (mech.model.nq, mech.model.nv) == (EXPECTED[name]["nq"], EXPECTED[name]["nv"])


def test_mobility_is_the_hand_count_and_the_reference_rank(robot):
    name, _, mech, ref = robot
    report = mech.dof()
    rank_mob, s = mobility(ref)
    assert s[-1] > 1e-6 * s[0]  # a clear rank: no near-dependent joint rows
    assert report.mobility == rank_mob == EXPECTED[name]["mob"]
    assert report.idle_motions == EXPECTED[name]["idle"]
    assert report.motor_locked_dof == 0  # the motors hold the platform
    assert report.near is None or report.near.mobility == report.mobility


def test_default_platform_is_the_moving_platform(robot):
    name, _, mech, _ = robot
    report = mech.dof()
    assert report.platform.name == EXPECTED[name]["platform"]
    assert report.platform_dof == EXPECTED[name]["platform_dof"]
    assert report.motion_type == EXPECTED[name]["motion"]


def test_fk_at_moved_motors_closes_every_sdf_joint(robot):
    name, folder, mech, ref = robot
    home = mech.motor_values(mech.q0)
    for motors in (home, home + EXPECTED[name]["moved"]):
        fk = mech.forward_kinematics(motors)
        poses = _link_poses(folder, fk.q)
        errors = joint_errors(ref, poses)
        assert set(errors) == {j.name for j in ref.joints}
        assert max(e for e, _ in errors.values()) < 1e-9
        # and the written folder's own loops (plain Pinocchio): the copies the conversion
        # makes of a loop joint's child stay welded to it
        assert np.max(np.abs(loop_residual(load_reference(folder), fk.q))) < 1e-9
        moved = [errors[m][1] for m in mech.actuation.motors]
        np.testing.assert_allclose(moved, motors, atol=1e-9)
        # the reference's rank at that configuration, too
        assert mobility(ref, poses)[0] == EXPECTED[name]["mob"]
    assert (
        np.linalg.norm(
            poses[EXPECTED[name]["platform"]].translation
            - ref.links[EXPECTED[name]["platform"]].translation
        )
        > 1e-3
    )  # the platform moved


def test_the_published_template_renders_to_the_stored_file():
    erb = shutil.which("erb")
    if erb is None:
        pytest.skip("erb (Debian package ruby) is not installed")
    for name in SDF_ROBOTS:
        sdf = sdf_file(name)
        template = sdf.with_name(sdf.name + ".erb")
        if template.is_file():
            out = subprocess.run(
                [erb, template.name], cwd=sdf.parent, capture_output=True, check=True
            )
            assert out.stdout == sdf.read_bytes()


def test_doc_table_matches_expected():
    text = DOC.read_text(encoding="utf-8")
    section = text.split("## SDF robots", 1)[1].split("\n## ", 1)[0]
    rows = {
        m.group(1): m.group(0)
        for m in re.finditer(r"^\| `([a-z0-9_]+)` \|.*$", section, flags=re.MULTILINE)
    }
    assert set(rows) == set(EXPECTED) == set(SDF_ROBOTS)
    for name, exp in EXPECTED.items():
        cells = [c.strip() for c in rows[name].strip("|").split("|")]
        assert cells[2] == f"{exp['nq']}/{exp['nv']}"
        assert cells[3] == exp["loops"]
        assert cells[5].endswith(f"= {exp['mob']}")
        assert cells[6] == str(exp["mob"]) and cells[7] == str(exp["idle"])


def test_every_command_from_the_command_line(robot, tmp_path, capsys):
    """dof, fk at moved motors, ik to that pose and to one 100 m away, export-mjcf: each
    answer re-checked by the references, the refusal one line."""
    name, folder, mech, ref = robot
    model = ["--model", str(folder)]
    platform = EXPECTED[name]["platform"]
    assert cli_main(["dof", "--json", *model]) == 0
    assert json.loads(capsys.readouterr().out)["mobility"] == EXPECTED[name]["mob"]
    motors = mech.motor_values(mech.q0) + EXPECTED[name]["moved"]
    assert cli_main(["fk", "--json", *model, "--motors", *[repr(float(m)) for m in motors]]) == 0
    pose = json.loads(capsys.readouterr().out)["frames"][platform]
    target = ["--frame", platform, "--position", *map(repr, pose["position"])]
    rot = [repr(v) for row in pose["rotation"] for v in row]
    assert cli_main(["ik", "--json", *model, *target, "--rotation", *rot]) == 0
    q = np.array(json.loads(capsys.readouterr().out)["q"])
    poses = _link_poses(folder, q)
    assert max(e for e, _ in joint_errors(ref, poses).values()) < 1e-9
    np.testing.assert_allclose(poses[platform].translation, pose["position"], atol=1e-9)
    np.testing.assert_allclose(poses[platform].rotation, pose["rotation"], atol=1e-9)
    far = ["--frame", platform, "--position", *[repr(v + 100.0) for v in pose["position"]]]
    assert cli_main(["ik", *model, *far]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "cannot bring" in err
    xml = tmp_path / f"{name}.xml"
    assert cli_main(["export-mjcf", *model, "--out", str(xml), "--meshes", "none"]) == 0
    mj = load_mjcf_reference(xml)
    assert mj.equalities  # the loops, as welds or connects
    assert np.max(np.abs(mjcf_residual(mj, mj.neutral()))) < 1e-9


def test_the_platform_is_found_by_its_loops_not_only_by_its_name(tmp_path):
    """Renamed so that no rule of names applies, the moving platform is still chosen: the
    body where the six legs' loops meet (issue 22, item 4)."""
    from rsrkit.core.io.sdf import read_sdf, with_motors, write_model_folder

    for name, (_rel, motors) in SDF_ROBOTS.items():
        platform = EXPECTED[name]["platform"]
        text = sdf_file(name).read_text(encoding="utf-8").replace(platform, "top_plate")
        renamed = tmp_path / name / "model.sdf"
        renamed.parent.mkdir()
        renamed.write_text(text, encoding="utf-8")
        folder = write_model_folder(
            with_motors(read_sdf(renamed), motors), tmp_path / f"{name}_out"
        )
        choice = rsrkit.load(folder).dof().platform
        assert choice.name == "top_plate" and "loops meet" in choice.rule


def test_every_sdf_folder_is_registered_with_its_licence_and_source():
    folders = {p.name for p in SDF_DIR.iterdir() if p.is_dir()}
    assert folders == set(SDF_ROBOTS) == set(EXPECTED)
    for name in SDF_ROBOTS:
        for required in ("SOURCE.md", "LICENSE"):
            assert (SDF_DIR / name / required).is_file(), f"{name}/{required}"
        assert sdf_file(name).is_file() and (sdf_file(name).parent / "model.config").is_file()
