"""``rsrkit torques`` and ``rsrkit export-mjcf --json``: the JSON contracts and one-line errors.

The numbers are those of the Python API (checked against virtual work and MuJoCo in
tests/test_inverse_dynamics.py and tests/test_mjcf_any.py); here the command line must
hand them over unchanged, in SI units, whatever the angle unit typed.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import rsrkit
from rsrkit._canonical import canonical_json
from rsrkit.cli import main
from rsrkit.core.dynamics.inverse_dynamics import (
    Payload,
    closed_loop_motion,
    gravity_compensation,
    inverse_dynamics,
)

from .robot_corpus import GEPETTO, ROBOTS_DIR, convert_sdf

DELTA = GEPETTO / "robot_delta"


def _run(capsys, *argv: str) -> dict:
    assert main(["torques", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def _error(capsys, *argv: str) -> str:
    assert main(["torques", *argv]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1, err
    return err


def test_home_gravity_compensation_of_a_stack(capsys):
    out = _run(capsys, "--mechanism", "double")
    mech = rsrkit.load("rsr_double")
    expected = gravity_compensation(mech, mech.q0)
    (pose,) = out["poses"]
    assert out["model"] == "rsr_double" and out["motor_names"] == list(mech.actuation.motors)
    assert out["idle"] == "fixed" and out["payload"] is None
    np.testing.assert_allclose(pose["torque"], expected.torque, rtol=1e-12)
    assert len(pose["loop_forces"]) == 6 and len(pose["coupling_forces"]) == 3
    assert main(["torques", "--mechanism", "double"]) == 0
    text = capsys.readouterr().out
    assert "gravity compensation" in text and "N m" in text


def test_motors_in_degrees_and_a_payload_on_any_model(capsys):
    out = _run(
        capsys, "--model", str(DELTA), "--motors", "-3", "9", "--deg",
        "--payload", "0.01", "--frame", "effector", "--offset", "0", "0", "0.01",
    )  # fmt: skip
    mech = rsrkit.load(DELTA)
    fk = mech.forward_kinematics(np.radians([-3.0, 9.0]))
    expected = gravity_compensation(mech, fk.q, payloads=[Payload("effector", 0.01, (0, 0, 0.01))])
    (pose,) = out["poses"]
    # echoed exactly in the canonical form of --json (12 significant digits of each number)
    assert pose["motors"] == json.loads(canonical_json(np.radians([-3.0, 9.0]).tolist()))
    np.testing.assert_allclose(pose["torque"], expected.torque, rtol=1e-10)
    assert out["payload"] == {"mass": 0.01, "frame": "effector", "offset": [0.0, 0.0, 0.01]}
    assert out["angles_in"] == "deg"


def test_the_text_report_gives_the_motors_in_si_with_their_unit(capsys):
    """Typed in degrees, the text report's motors are radians, and say so (they were bare
    numbers beside the degrees typed)."""
    assert main(["torques", "--mechanism", "double", "--motors", "40", "45", "50", "--deg"]) == 0
    rows = [line.split() for line in capsys.readouterr().out.splitlines()[1:4]]
    assert [r[0] for r in rows] == ["l1_input_1", "l1_input_2", "l1_input_3"]
    assert [r[2] for r in rows] == ["rad"] * 3
    np.testing.assert_allclose([float(r[1]) for r in rows], np.radians([40, 45, 50]), atol=1e-6)


def test_a_pose_file_with_velocities_and_accelerations(capsys, tmp_path):
    mech = rsrkit.load("rsr_single")
    names = mech.actuation.motors
    rows = [[0.7, 0.8, 0.75, 1.0, -0.5, 0.2, 0.0, 3.0, -2.0], [0.72, 0.79, 0.76, 0, 0, 0, 0, 0, 0]]
    header = [*names, *(f"v:{n}" for n in names), *(f"a:{n}" for n in names)]
    path = tmp_path / "poses.csv"
    path.write_text(",".join(header) + "\n" + "\n".join(",".join(map(str, r)) for r in rows))
    out = _run(capsys, "--mechanism", "single", "--pose-file", str(path))
    assert out["idle"] == "free" and len(out["poses"]) == 2
    for row, pose in zip(rows, out["poses"], strict=True):
        state = closed_loop_motion(mech, row[:3], row[3:6], row[6:])
        expected = inverse_dynamics(mech, state.q, state.v, state.a, idle="free")
        np.testing.assert_allclose(pose["torque"], expected.torque, rtol=1e-9)
        assert pose["velocity"] == row[3:6] and pose["acceleration"] == row[6:]
    degrees = tmp_path / "deg.csv"
    degrees.write_text(",".join(names) + "\n40,45,50\n")
    out = _run(capsys, "--mechanism", "single", "--pose-file", str(degrees), "--deg")
    np.testing.assert_allclose(out["poses"][0]["motors"], np.radians([40, 45, 50]))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "empty"),
        ("l1_input_1,l1_input_2\n0.7,0.8\n", "missing: ['l1_input_3']"),
        ("l1_input_1,l1_input_2,l1_input_3,knee\n0.7,0.8,0.7,1\n", "unknown: ['knee']"),
        ("l1_input_1,l1_input_2,l1_input_3\n", "no pose"),
        (
            "l1_input_1,l1_input_2,l1_input_3\n0.7,nan,0.7\n",
            "line 2, column l1_input_2 holds a NaN",
        ),
        ("l1_input_1,l1_input_2,l1_input_3\n0.7,x,0.7\n", "line 2, column l1_input_2: 'x' is not"),
        # float() reads 0.8_1 as 0.81: refused with the line and the column
        ("l1_input_1,l1_input_2,l1_input_3\n0.8_1,0.7,0.7\n", "line 2, column l1_input_1: '0.8_1'"),
        # a stray CR: said in plain words, not as csv's "universal-newline mode"
        ("l1_input_1,l1_input_2,l1_input_3\n0.8,0.7\r,0.7\n", "line 2 holds a carriage return"),
        # degrees without --deg: the file, the line and the hint (not --ignore-limits)
        (
            "l1_input_1,l1_input_2,l1_input_3\n0.7,0.7,0.7\n45,45,45\n",
            "line 3: l1_input_1 = 45 rad is outside its limits [0, 3.14159] rad; read as degrees "
            "every value is within its limits (= 0.785398 0.785398 0.785398 rad): add --deg",
        ),
        # 1e160 overflowed to "a must be finite, got nan" (velocities) or passed (accelerations)
        (
            "l1_input_1,l1_input_2,l1_input_3,v:l1_input_1\n0.7,0.7,0.7,1e160\n",
            "line 2, column v:l1_input_1: 1e+160 rad/s is outside [-10000, 10000] rad/s",
        ),
        (
            "l1_input_1,l1_input_2,l1_input_3,a:l1_input_1\n0.7,0.7,0.7,1e160\n",
            "line 2, column a:l1_input_1: 1e+160 rad/s^2 is outside [-1e+08, 1e+08] rad/s^2",
        ),
        ("l1_input_1,l1_input_2,l1_input_3\n0.7,0.8\n", "line 2 has 2 values"),
    ],
)
def test_bad_pose_files_give_one_line(capsys, tmp_path, text, message):
    path = tmp_path / "p.csv"
    path.write_bytes(text.encode())
    err = _error(capsys, "--mechanism", "single", "--pose-file", str(path))
    assert message in err and "universal-newline" not in err and "--ignore-limits" not in err


def test_a_pose_file_value_beyond_the_magnitude_limit_names_its_line(capsys, tmp_path):
    path = tmp_path / "p.csv"
    path.write_text("l1_input_1,l1_input_2,l1_input_3\n0.7,0.7,0.7\n1e160,0.7,0.7\n")
    err = _error(capsys, "--model", "rsr_single", "--ignore-limits", "--pose-file", str(path))
    assert f"{path}: line 3, column l1_input_1: 1e+160 rad is outside [-1024, 1024] rad" in err


def test_pose_files_with_cr_lf_or_cr_line_ends_are_read(capsys, tmp_path):
    for end in ("\r\n", "\r"):
        path = tmp_path / "p.csv"
        path.write_bytes(
            end.join(["l1_input_1,l1_input_2,l1_input_3", "0.7,0.8,0.75", ""]).encode()
        )
        out = _run(capsys, "--mechanism", "single", "--pose-file", str(path))
        assert out["poses"][0]["motors"] == [0.7, 0.8, 0.75]


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--payload", "nan"], "--payload nan kg: the payload mass must be in (0, 1e+06] kg"),
        (["--payload", "1e300"], "--payload 1e+300 kg: the payload mass must be in (0, 1e+06] kg"),
        (["--payload", "1", "--offset", "1e300", "0", "0"], "--offset X 1e+300 m is outside"),
        (["--payload", "1", "--offset", "0", "nan", "0"], "--offset Y must be a finite number"),
    ],
)
def test_payload_values_name_the_flag(capsys, extra, message):
    err = _error(capsys, "--mechanism", "single", "--frame", "l1_platform", *extra)
    assert message in err


def test_bad_arguments_give_one_line(capsys, tmp_path):
    assert "needs --frame NAME" in _error(capsys, "--model", str(DELTA), "--payload", "1")
    assert "has no frame 'moon'" in _error(
        capsys, "--model", str(DELTA), "--payload", "1", "--frame", "moon"
    )
    assert "go with --payload" in _error(capsys, "--model", str(DELTA), "--frame", "effector")
    assert "payload mass" in _error(
        capsys, "--model", str(DELTA), "--payload", "-1", "--frame", "effector"
    )
    assert "has 2 motors" in _error(capsys, "--model", str(DELTA), "--motors", "0.1")
    assert "cannot be combined" in _error(capsys, "--model", str(DELTA), "--mechanism", "single")
    assert "--ignore-limits goes with --model" in _error(capsys, "--ignore-limits")
    missing = _error(capsys, "--mechanism", "single", "--pose-file", str(tmp_path / "none.csv"))
    assert "--pose-file" in missing and "none.csv" in missing and "No such file" in missing
    err = _error(capsys, "--model", str(GEPETTO / "wl16_like"))
    assert "cannot balance" in err and "no motor drives" in err


def test_export_mjcf_json(capsys, tmp_path):
    out = tmp_path / "five.xml"
    five = GEPETTO / "5bar_linkage"
    assert main(["export-mjcf", "--model", str(five), "--out", str(out), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    mech = rsrkit.load(five)
    assert data["path"] == str(out) and data["motors"] == list(mech.actuation.motors)
    (version,) = (tmp_path / "five_meshes").iterdir()  # the mesh set five.xml names
    assert sorted(data["meshes"]) == sorted(p.name for p in version.iterdir())
    assert len(data["kp"]) == len(data["kv"]) == 2 and min(data["kp"]) > 0


def test_a_prismatic_motor_reports_a_force_in_newtons(capsys, tmp_path):
    """The 6-UPS platform ingram_stewart (converted from its SDF) has six prismatic motors:
    their efforts are forces [N], not torques [N m]; the numbers are the JSON's."""
    folder = convert_sdf("ingram_stewart", tmp_path)
    out = _run(capsys, "--model", str(folder))
    assert main(["torques", "--model", str(folder)]) == 0
    lines = [
        ln
        for ln in capsys.readouterr().out.splitlines()
        if ln.strip().startswith(tuple(out["motor_names"]))
    ]
    assert len(lines) == len(out["motor_names"]) == 6
    for line, force in zip(lines, out["poses"][0]["torque"], strict=True):
        assert line.endswith(" N") and "force" in line and "torque" not in line
        assert float(line.split("force")[1].split()[0]) == pytest.approx(force, rel=1e-6)


def test_the_singularity_threshold_is_the_models_own():
    """Cassie loads with singular_rcond 1e-8 (its home is at 1.3e-7, which FK accepts):
    inverse dynamics judges the same pose by the same threshold, and names the real cause
    (gravity loads its free rotors), where it said "forward singularity ... < 1e-06"."""
    cassie = rsrkit.load("cassie")
    sol = cassie.forward_kinematics(cassie.motor_values(cassie.q0))
    assert cassie.closed_loop.singular_rcond < sol.rcond < 1e-6
    with pytest.raises(rsrkit.UnderactuatedError):
        gravity_compensation(cassie, sol.q)


def test_a_load_on_idle_freedoms_at_rest_names_idle_free(capsys):
    """Robotiq's 2F-85 at rest: gravity loads freedoms no motor drives, so no torques hold
    it (exit 2, one line); the advice names --idle free only where it applies (not when
    --idle fixed was asked), and --idle free gives the torques of the motion."""
    model = ["torques", "--model", str(ROBOTS_DIR / "robotiq_2f85")]
    assert main(model) == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert "cannot balance this load" in err and "--idle free lets" in err
    assert main([*model, "--idle", "fixed"]) == 2
    assert "--idle free" not in capsys.readouterr().err
    assert main([*model, "--idle", "free"]) == 0
    assert "idle freedoms accelerate" in capsys.readouterr().out
