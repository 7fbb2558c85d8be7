"""The command line against hostile values (issue 10, item 9): one line on stderr and exit
2, never a traceback, never a silent wrong answer; outputs in the format and place asked.

Most cases run ``rsrkit.cli.main`` in-process (fast); the ones about the process itself
(a closed pipe, the installed entry point) run a subprocess.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.rsr.native import kernels_status

from .conftest import EXTERNAL_DIR

DELTA = str(EXTERNAL_DIR / "robot_delta")


def _one_line_error(capsys, argv, *words):
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err and "np.float64" not in err
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["fk", "--base-radius", "1e308", "--link-length", "0.05", "--beta", "1", "1", "1"],
         ["--base-radius", "10 m"]),
        (["trajectory", "--dt", "1e-9"], ["steps", "MAX_SIMULATION_STEPS"]),
        (["trajectory", "--blend", "1e-300"], ["--blend"]),
        (["trajectory", "--stop", "1e-9"], ["window", "10 time steps"]),
        (["workspace", "--samples", "99999999999999999999"], ["--samples", "outside"]),
        (["workspace", "--seed", "-1"], ["--seed -1"]),
        (["workspace", "--method", "grid", "--samples", "7"], ["27 samples"]),
        (["workspace", "--band", "1e-300"], ["--band", "bands"]),
        (["plot", "pose", "--out", "p.png", "--frames", "1e20"], ["--frames", "outside"]),
        (["plot", "workspace", "--out", "p.png", "--samples", "100000"], ["--samples 100000"]),
        (["export-mjcf", "--layers", "1000", "--out", "m.xml"], ["--layers 1000"]),
        (["fk", "--layers", "200", "--beta", "1", "1", "1"], ["--layers 200", "[1, 16]"]),
        (["generate", "--layers", "0"], ["--layers 0"]),
        (["fk", "--mechanism", "single", "--beta", "700", "40", "40", "--deg"],
         ["700 deg", "[0, 180] deg"]),
        (["fk", "--model", DELTA, "--motors", "1", "2", "3"], ["2 motors", "3 value(s)"]),
        (["fk", "--model", DELTA, "--motors", "400", "2", "--deg"],
         ["--motors 400 2 deg = [6.98132"]),
        (["ik", "--model", DELTA, "--frame", "effector", "--position", "0", "0", "nan"],
         ["--position"]),
        (["ik", "--model", DELTA, "--frame", "nope", "--position", "0", "0", "0"], ["nope"]),
        (["ik", "--model", DELTA, "--frame", "effector", "--position", "0", "0", "0",
          "--rotation", "1", "0", "0", "0", "1", "0", "0", "0", "2"], ["rotation matrix"]),
        (["dof", "--model", DELTA, "--mechanism", "double"], ["cannot be combined"]),
        (["plot", "pose", "--out", "x.jpg"], ["x.jpg", ".png"]),
    ],
)  # fmt: skip
def test_bad_values_give_one_line_and_exit_2(capsys, tmp_path, monkeypatch, argv, words):
    monkeypatch.chdir(tmp_path)
    _one_line_error(capsys, argv, *words)


def test_a_design_over_a_foreign_urdf_and_deep_yaml_are_one_line(capsys, tmp_path):
    import shutil

    folder = tmp_path / "foreign"
    shutil.copytree(DELTA, folder)
    record = (rsrkit.models_dir() / "rsr_single" / "robot.yaml").read_text()
    design = record[record.index("rsrkit:") : record.index("  home:")]
    with open(folder / "robot.yaml", "a") as f:
        f.write("\n" + design)
    _one_line_error(capsys, ["dof", "--model", str(folder)], "rsrkit.design", "does not match")
    (folder / "robot.yaml").write_text("closed_loop: " + "[" * 3000 + "]" * 3000 + "\n")
    _one_line_error(capsys, ["dof", "--model", str(folder)], "nested deeper")


def test_a_design_whose_motors_are_not_its_inputs_is_one_line(capsys, tmp_path):
    """A 3-RSR folder whose name_mot lists one of the three inputs: every command says the
    record and the motors disagree (it raised a ValueError from the kernels' prediction),
    and convert --motors refuses to write such a folder (it wrote one no command loads)."""
    import shutil

    folder = tmp_path / "one_motor"
    shutil.copytree(rsrkit.models_dir() / "rsr_single", folder)
    sidecar = folder / "robot.yaml"
    lines = sidecar.read_text().splitlines()
    lines = ["name_mot: [l1_input_1]" if ln.startswith("name_mot:") else ln for ln in lines]
    sidecar.write_text("\n".join(lines) + "\n")
    words = ("its motors are l1_input_1", "driven by l1_input_1, l1_input_2, l1_input_3")
    for command in ("fk", "dof", "torques"):
        _one_line_error(capsys, [command, "--model", str(folder)], *words)
    out = tmp_path / "converted"
    single = str(rsrkit.models_dir() / "rsr_single")
    _one_line_error(capsys, ["convert", single, str(out), "--motors", "l1_input_1"], *words)
    assert not out.exists()
    assert main(["convert", single, str(out), "--motors", "l1_input_1,l1_input_2,l1_input_3"]) == 0
    assert main(["fk", "--model", str(out)]) == 0


@pytest.mark.parametrize(
    "argv",
    [
        ["export-html", "--out", "{bad}/page.html"],
        ["plot", "pose", "--frames", "5", "--out", "{bad}/plot.png"],
        ["workspace", "--samples", "30", "--volume-points", "0", "--plot", "{bad}/w.png"],
        ["trajectory", "--stop", "0.05", "--knot-step", "0.01", "--plot", "{bad}/t.png"],
        ["trajectory", "--stop", "0.05", "--knot-step", "0.01", "--html", "{bad}/t.html"],
    ],
)
def test_unwritable_outputs_are_one_line(capsys, tmp_path, argv):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    argv = [a.format(bad=blocker) for a in argv]
    _one_line_error(capsys, argv, "cannot write", str(blocker))
    assert blocker.read_text() == "not a folder"


def test_a_folder_given_as_a_plot_file_is_refused_not_renamed(capsys, tmp_path):
    line = _one_line_error(
        capsys, ["workspace", "--samples", "30", "--plot", str(tmp_path)], "is a folder"
    )
    assert str(tmp_path) in line
    assert not (tmp_path.parent / (tmp_path.name + ".png")).exists()


@pytest.mark.parametrize(("suffix", "magic"), [(".svg", b"<?xml"), (".pdf", b"%PDF")])
def test_plot_writes_the_format_its_extension_names(capsys, tmp_path, suffix, magic):
    out = tmp_path / f"pose{suffix}"
    assert main(["plot", "pose", "--frames", "3", "--out", str(out)]) == 0
    assert out.read_bytes().startswith(magic)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary left


def test_a_negative_value_in_exponent_form_is_a_value(capsys):
    assert main(["ik", "--mechanism", "double", "--height", "0.1", "--rx", "-1e-05", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    # against FK of the answer: the top platform's rotation vector has x = -1e-5 rad
    import pinocchio as pin

    fk = rsrkit.load("rsr_double").forward_kinematics(out["beta"])
    assert pin.log3(fk.top.rotation)[0] == pytest.approx(-1e-5, abs=1e-10)


def test_json_names_a_stack_as_the_text_does(capsys):
    assert main(["fk", "--layers", "3", "--beta", "0.7", "0.8", "0.9", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert main(["fk", "--layers", "3", "--beta", "0.7", "0.8", "0.9"]) == 0
    text = capsys.readouterr().out
    assert out["mechanism"] == "rsr_stack3" and text.startswith("rsr_stack3:")


def test_version(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    # the version, then which forward-kinematics, simulation-loop and 3-RSR kernel paths
    # run (tests/test_native.py, tests/test_simulation_native.py, tests/test_rsr_kernels.py)
    from rsrkit.core.dynamics.native import native_status as simulation_status

    line = capsys.readouterr().out.strip()
    assert line.startswith(f"rsrkit {rsrkit.__version__}; ") and "\n" not in line
    for status in (rsrkit.native_status(), simulation_status(), kernels_status()):
        label, _, reason = status.partition(": ")
        assert label in line and reason in line


def test_one_reason_for_every_compiled_path_is_said_once(monkeypatch):
    """Without a compiler the three paths share one long reason: said once, not three
    times in one line."""
    import rsrkit.core.dynamics.native as sim
    import rsrkit.rsr.native as kernels

    why = "not built: the C++ build failed at install time"
    import rsrkit.core.solve.native as fk

    monkeypatch.setattr(fk, "native_status", lambda: f"pure-Python forward kinematics: {why}")
    monkeypatch.setattr(sim, "native_status", lambda: f"pure-Python simulation loop: {why}")
    monkeypatch.setattr(kernels, "kernels_status", lambda: f"numpy 3-RSR kernels: {why}")
    assert rsrkit.compiled_status() == (
        "pure-Python forward kinematics, pure-Python simulation loop and numpy 3-RSR "
        f"kernels: {why}"
    )
    monkeypatch.setattr(kernels, "kernels_status", lambda: "native C++ 3-RSR kernels")
    assert rsrkit.compiled_status() == (
        f"pure-Python forward kinematics: {why}; pure-Python simulation loop: {why}; "
        "native C++ 3-RSR kernels"
    )


def test_a_closed_pipe_is_no_traceback():
    """`rsrkit fk ... | head -0`: the reader is gone before the output."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "rsrkit", "fk", "--beta", "0.7", "0.8", "0.9"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    proc.stdout.close()
    err = proc.stderr.read().decode()
    proc.wait(timeout=300)
    assert "Traceback" not in err and "BrokenPipe" not in err, err
    assert proc.returncode in (0, 141)


def test_usage_errors_are_one_line_pointing_at_the_subcommands_help(capsys):
    for argv, words in ((["fk", "--nope"], "--nope"), (["workspace", "--samples"], "--samples")):
        with pytest.raises(SystemExit) as info:
            main(argv)
        assert info.value.code == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "Traceback" not in err
        assert err.startswith(f"rsrkit {argv[0]}: error: ") and words in err
        assert err.endswith(f"(see rsrkit {argv[0]} --help)\n")


# -- --model on every command, and the issue-12 JSON contracts ------------------------------
def test_fk_model_json_contract_against_pinocchio(capsys):
    import pinocchio as pin

    assert main(["fk", "--model", DELTA, "--motors", "5", "12", "--deg", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {
        "model", "motors", "motor_names", "q", "frames", "residual", "iterations", "converged",
        "mode",
    }  # fmt: skip
    mech = rsrkit.load(DELTA)
    assert out["motor_names"] == list(mech.actuation.motors)
    assert out["motors"] == pytest.approx([math.radians(5), math.radians(12)])
    q = np.array(out["q"])
    assert q.size == mech.nq and out["converged"]
    # independent: Pinocchio's own kinematics of the returned q, and the loop gap there
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, q)
    placement = data.oMf[mech.model.getFrameId("effector")]
    assert np.allclose(out["frames"]["effector"]["position"], placement.translation, atol=1e-12)
    assert np.allclose(out["frames"]["effector"]["rotation"], placement.rotation, atol=1e-12)
    assert mech.loop_residual(q) < 1e-9
    assert np.allclose(mech.motor_values(q), out["motors"], atol=1e-12)
    # no --motors: the home pose
    assert main(["fk", "--model", DELTA, "--json"]) == 0
    home = json.loads(capsys.readouterr().out)
    assert np.allclose(home["q"], mech.q0, atol=1e-9)


def test_ik_model_json_contract_round_trips_through_fk(capsys):
    mech = rsrkit.load(DELTA)
    goal = mech.forward_kinematics(np.array([0.1, 0.25])).frames["effector"]
    argv = ["ik", "--model", DELTA, "--frame", "effector", "--position"]
    argv += [str(v) for v in goal.translation] + ["--json"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"motors", "motor_names", "q", "frames", "residual", "converged"}
    assert out["converged"] and out["residual"] < 1e-9
    # independent: FK of the answer's motors puts the frame on the target
    check = mech.forward_kinematics(np.array(out["motors"]))
    assert np.allclose(check.frames["effector"].translation, goal.translation, atol=1e-9)


def test_workspace_model_json_and_plot(capsys, tmp_path):
    plot = tmp_path / "cloud.png"
    argv = ["workspace", "--model", DELTA, "--samples", "30", "--json", "--plot", str(plot)]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["samples"] == 30 and 0 < out["reached"] <= 30
    assert out["reached"] + sum(out["failures"].values()) == 30
    assert out["dimension"] == 2 and out["measure_unit"] == "m^2"  # a planar robot
    assert plot.read_bytes().startswith(b"\x89PNG")


def test_plot_and_export_take_a_model(capsys, tmp_path):
    for kind in ("pose", "singular"):
        out = tmp_path / f"{kind}.svg"
        assert main(["plot", kind, "--model", DELTA, "--frames", "4", "--out", str(out)]) == 0
        assert out.read_bytes().startswith(b"<?xml")
    page = tmp_path / "delta.html"
    assert (
        main(["export-html", "--model", DELTA, "--motors", "0.1", "0.2", "--out", str(page)]) == 0
    )
    assert (
        page.stat().st_size > 10_000 and b"<title>rsrkit: robot_delta</title>" in page.read_bytes()
    )


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["trajectory", "--dt", "0.00_1"], ["--dt", "'0.00_1' is not a number"]),
        (["fk", "--beta", "0.1", "0.2", "0x3"], ["--beta", "'0x3' is not a number"]),
        (["fk", "--layers", "1_0"], ["--layers", "'1_0' is not a whole number"]),
    ],
)
def test_numbers_are_typed_as_a_person_writes_them(capsys, argv, words):
    """Python's float and int take 0.00_1 (as 0.001), 1_0 (as 10) and int takes 0x3 only
    with a base; the command line reads numbers by the CSV readers' rule instead."""
    with pytest.raises(SystemExit) as exited:  # argparse's usage error, exit code 2
        main(argv)
    assert exited.value.code == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and all(w in lines[0] for w in words), lines
    assert main(["fk", "--beta", "0.5", "0.5", "+.5", "--layers", "1e0"]) == 0
