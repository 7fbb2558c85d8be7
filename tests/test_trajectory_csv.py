"""User trajectories for any robot (issue 13, deliverables 4-5): CSV files of motor values
or of a frame target, the spline reference, the simulation and its report.

References: the motor path a CSV was written from (frame CSVs are made by forward
kinematics followed along a known motor path, so the IK must give those motors back), finite
differences of the spline, and Pinocchio's kinematics of the simulated configurations.
"""

from __future__ import annotations

import json

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.analysis.motor_sweep import follow
from rsrkit.core.dynamics.reference import frame_path_motors, spline_reference
from rsrkit.core.io.trajectory_csv import read_trajectory_csv
from rsrkit.errors import ModelFormatError
from rsrkit.limits import MAX_CSV_ROWS

from .conftest import EXTERNAL_DIR

DELTA = EXTERNAL_DIR / "robot_delta"
#: Frame paths use the 3-RSR platform, whose position fixes the three motors (the
#: "effector" frames of Gepetto's delta and five-bar stay put along some motor motions:
#: several motor values reach the same point, so the IK need not return the CSV's).
PLATFORM = "l1_platform"


@pytest.fixture(scope="module")
def delta():
    return rsrkit.load(DELTA)


@pytest.fixture(scope="module")
def single():
    return rsrkit.load("rsr_single")


def _motor_path(mech, t):
    home = mech.motor_values(mech.q0)
    amplitude = [0.15, -0.1, 0.05][: home.size]
    return home + np.outer(np.sin(2 * np.pi * t / t[-1]), amplitude)


def _write(path, header, rows):
    lines = [",".join(header)] + [",".join(repr(float(v)) for v in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_the_spline_passes_through_the_samples_and_its_derivatives_are_right():
    t = np.linspace(0.0, 1.0, 11)
    values = np.column_stack([np.sin(3 * t), t**3])
    ref = spline_reference(t, values)
    np.testing.assert_allclose(ref.evaluate(t), values, atol=1e-14)
    s, h = np.linspace(0.05, 0.95, 7), 1e-5
    fd1 = (ref.evaluate(s + h) - ref.evaluate(s - h)) / (2 * h)
    fd2 = (ref.evaluate(s + h) - 2 * ref.evaluate(s) + ref.evaluate(s - h)) / h**2
    np.testing.assert_allclose(ref.evaluate(s, 1), fd1, atol=1e-7)
    np.testing.assert_allclose(ref.evaluate(s, 2), fd2, atol=1e-3)
    # outside the samples: the end values held, at rest
    np.testing.assert_allclose(ref.evaluate([-1.0, 2.0]), values[[0, -1]])
    np.testing.assert_allclose(ref.evaluate([-1.0, 2.0], 1), 0.0)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("", "empty file"),
        ("t,mot1_rod1,mot1_rod2\n0,0,0\n1,0,0\n", "first column must be 'time'"),
        ("time,mot1_rod2,mot1_rod1\n0,0,0\n1,0,0\n", "name_mot order"),
        ("time,a,b\n0,0,0\n1,0,0\n", "neither the motors"),
        ("time,mot1_rod1,mot1_rod2\n0,0,0\n1,0\n", "line 3 has 2 values"),
        ("time,mot1_rod1,mot1_rod2\n0,0,0\n1,nan,0\n", "column mot1_rod1: nan is not finite"),
        ("time,mot1_rod1,mot1_rod2\n0,0,0\n1,x,0\n", "'x' is not a number"),
        ("time,mot1_rod1,mot1_rod2\n0,0,0\n0,0,0\n", "time must increase strictly"),
        ("time,mot1_rod1,mot1_rod2\n1,0,0\n0.5,0,0\n", "time must increase strictly"),
        ("time,mot1_rod1,mot1_rod2\n0,0,0\n", "a trajectory needs >= 2"),
        ("time,x,y\n0,0,0\n1,0,0\n", "neither the motors"),
    ],
)  # fmt: skip
def test_malformed_csv_files_name_the_row_and_column(tmp_path, text, words):
    path = tmp_path / "t.csv"
    path.write_text(text)
    with pytest.raises(ModelFormatError, match=None) as info:
        read_trajectory_csv(path, ("mot1_rod1", "mot1_rod2"))
    assert words in str(info.value) and str(path) in str(info.value)


def test_too_many_rows_are_refused(tmp_path, monkeypatch):
    import rsrkit.core.io.trajectory_csv as reader

    assert reader.MAX_CSV_ROWS == MAX_CSV_ROWS  # the documented cap, lowered for speed
    monkeypatch.setattr(reader, "MAX_CSV_ROWS", 50)
    path = tmp_path / "long.csv"
    path.write_text("time,m\n" + "".join(f"{k},0\n" for k in range(51)))
    with pytest.raises(ModelFormatError, match="more than 50 rows"):
        read_trajectory_csv(path, ("m",))
    path.write_text("time,m\n" + "".join(f"{k},0\n" for k in range(50)))
    assert read_trajectory_csv(path, ("m",)).time.size == 50


def test_a_frame_path_gives_back_the_motors_it_was_made_from(single):
    t = np.linspace(0.0, 0.5, 6)
    motors = _motor_path(single, t)
    path = follow(single, motors, (PLATFORM,))
    xyz = np.array([s.frames[PLATFORM].translation for s in path])
    np.testing.assert_allclose(frame_path_motors(single, PLATFORM, t, xyz), motors, atol=1e-8)
    # full poses (position and rotation vector): rows solved directly, same motors
    rv = np.array([pin.log3(s.frames[PLATFORM].rotation) for s in path])
    solved = frame_path_motors(single, PLATFORM, t, np.hstack([xyz, rv]))
    np.testing.assert_allclose(solved, motors, atol=1e-7)


def test_a_motor_csv_is_simulated_and_tracked(tmp_path, capsys, delta):
    t = np.linspace(0.0, 0.3, 7)
    motors = _motor_path(delta, t)
    csv = _write(
        tmp_path / "m.csv", ["time", *delta.actuation.motors], np.column_stack([t, motors])
    )
    plot, page = tmp_path / "t.png", tmp_path / "t.html"
    argv = ["trajectory", "--model", str(DELTA), "--csv", str(csv), "--json"]
    assert main([*argv, "--plot", str(plot), "--html", str(page)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["kind"] == "motors" and out["steps"] == 300 and out["duration"] == pytest.approx(0.3)
    # the simulated motors sit on the CSV's values (computed torque, discrete feedforward)
    assert out["max_motor_error"] < 1e-8
    assert out["max_loop_residual"] < 1e-10 and out["max_loop_drift"] < 1e-5
    assert plot.read_bytes().startswith(b"\x89PNG") and page.stat().st_size > 10_000


def test_a_frame_csv_moves_the_frame_onto_its_targets(tmp_path, capsys, single):
    t = np.linspace(0.0, 0.3, 7)
    path = follow(single, _motor_path(single, t), (PLATFORM,))
    xyz = np.array([s.frames[PLATFORM].translation for s in path])
    csv = _write(tmp_path / "f.csv", ["time", "x", "y", "z"], np.column_stack([t, xyz]))
    argv = ["trajectory", "--model", "rsr_single", "--csv", str(csv), "--frame", PLATFORM]
    assert main([*argv, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["kind"] == "frame" and out["frame"] == PLATFORM
    assert out["max_frame_error"] < 1e-7  # Pinocchio's kinematics of the simulated q
    # the frame CSV needs --frame; a motor CSV refuses it
    assert main(argv[:-2]) == 2
    assert "--frame" in capsys.readouterr().err


@pytest.mark.parametrize("dt", ["0.001", "0.003"])
def test_targets_between_samples_are_judged_at_their_own_times(tmp_path, capsys, single, dt):
    """Targets at times off the dt grid, and a dt that does not divide the window: the run
    ends at the last target's time, and each target is judged at its own time (FK's
    kinematics of the frame there is the reference). Judged at the nearest sample, the
    error was the frame's speed times up to dt / 2 (5.7e-5 m for an exact path), and a dt
    of 3 ms stopped the run 1 ms short of the last target."""
    t = np.array([0.0, 0.0737, 0.19, 0.2011, 0.2503, 0.3])
    path = follow(single, _motor_path(single, t), (PLATFORM,))
    xyz = np.array([s.frames[PLATFORM].translation for s in path])
    csv = _write(tmp_path / "f.csv", ["time", "x", "y", "z"], np.column_stack([t, xyz]))
    argv = ["trajectory", "--model", "rsr_single", "--csv", str(csv), "--frame", PLATFORM]
    assert main([*argv, "--dt", dt, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["duration"] == pytest.approx(0.3, abs=1e-12)
    assert out["steps"] * out["dt"] == pytest.approx(0.3, abs=1e-12)
    assert out["dt"] <= float(dt)
    assert out["max_frame_error"] < 1e-9


def test_out_of_limit_motor_rows_are_named(tmp_path, capsys):
    single = rsrkit.load("rsr_single")
    rows = [[0.0, 0.7, 0.7, 0.7], [0.1, 0.7, 4.0, 0.7]]
    csv = _write(tmp_path / "m.csv", ["time", *single.actuation.motors], rows)
    assert main(["trajectory", "--model", "rsr_single", "--csv", str(csv)]) == 2
    err = capsys.readouterr().err
    assert "l1_input_2 = 4 at t = 0.1 s is outside its limits" in err


def test_the_papers_trajectory_is_scaled_only_when_asked(capsys):
    argv = ["trajectory", "--mechanism", "double", "--stop", "0.02", "--knot-step", "0.01"]
    custom = ["--base-radius", "0.05", "--link-length", "0.045"]
    assert main([*argv, *custom]) == 0
    assert "used unscaled" in capsys.readouterr().out
    assert main([*argv, *custom, "--scale-to-design"]) == 0
    text = capsys.readouterr().out
    assert "scaled by 1.147" in text and "--scale-to-design" in text
    assert main([*argv]) == 0  # the paper's own design: nothing to say
    text = capsys.readouterr().out
    assert "unscaled" not in text and "scaled by" not in text
