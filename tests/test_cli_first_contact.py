"""What a new user types in the first minutes (issue 20): ``dof --beta`` on any model
folder, angles typed in degrees without ``--deg``, outputs that cannot be written, and
outputs that would replace the command's own inputs."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.analysis.mobility import mobility

DATA = Path(__file__).resolve().parent / "data"
FIVE_BAR = DATA / "robots" / "5bar_linkage"


def _one_error(capsys, argv: list[str]) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


@pytest.mark.parametrize(
    "model, motors",
    [
        ("rsr_single", [0.9, 1.0, 1.1]),  # a generated model folder (urdf/rsr_single)
        (str(FIVE_BAR), [0.1, 0.2]),  # a corpus model: not a 3-RSR stack
    ],
)
def test_dof_at_typed_motors_is_the_analysis_at_their_closed_configuration(capsys, model, motors):
    assert main(["dof", "--model", model, "--beta", *map(str, motors), "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    mech = rsrkit.load(model)
    q = mech.forward_kinematics(np.array(motors), check_singularity=False).q
    assert np.allclose(mech.motor_values(q), motors, atol=1e-9)
    want = mobility(mech, q).as_dict()
    assert got["mobility"] == want["mobility"] and got["platform_dof"] == want["platform_dof"]
    for key, value in want["sigma_min"].items():
        assert got["sigma_min"][key] == pytest.approx(value, rel=1e-9)
    home = mobility(mech, mech.q0).as_dict()["sigma_min"]["constraint"]
    assert abs(got["sigma_min"]["constraint"] - home) > 1e-6  # not the home analysis


def test_dof_with_degrees_on_a_model_folder_converts_the_angles(capsys):
    argv = ["dof", "--model", "rsr_single", "--beta", "50", "55", "60", "--deg", "--json"]
    assert main(argv) == 0
    got = json.loads(capsys.readouterr().out)
    mech = rsrkit.load("rsr_single")
    q = mech.forward_kinematics(np.radians([50, 55, 60]), check_singularity=False).q
    want = mobility(mech, q).as_dict()["sigma_min"]["constraint"]
    assert got["sigma_min"]["constraint"] == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize("command", [["fk"], ["dof"], ["plot", "pose", "--out", "x.png"]])
def test_degrees_typed_without_deg_get_the_hint(capsys, command):
    line = _one_error(capsys, [*command, "--beta", "40", "45", "50"])
    assert "40 rad is outside its limits" in line and "add --deg" in line


def test_no_degree_hint_when_degrees_would_not_fit_either(capsys):
    # 500 deg is out of [0, 180] deg too: the hint would be wrong advice
    line = _one_error(capsys, ["fk", "--beta", "40", "45", "500"])
    assert "outside its limits" in line and "--deg" not in line
    # with --deg the values are degrees already: no hint either
    line = _one_error(capsys, ["fk", "--beta", "400", "45", "50", "--deg"])
    assert "400 deg is outside" in line and "add --deg" not in line


# -- outputs: writable, and never one of the command's inputs -----------------------------------
from rsrkit.cli import build_parser  # noqa: E402
from rsrkit.cli.outputs import INPUTS, OUTPUTS  # noqa: E402

#: Positional arguments a command needs before its options.
_POSITIONAL = {"plot": ["pose"]}


def _model_copy(tmp_path: Path) -> Path:
    import shutil

    folder = tmp_path / "M"
    shutil.copytree(rsrkit.models_dir() / "rsr_single", folder)
    return folder


def _over_an_input(command: str, dest: str, folder: Path) -> list[str] | None:
    """argv whose ``dest`` names one of the command's own inputs (None: it reads none)."""
    output = OUTPUTS[(command, dest)]
    if command == "convert":
        return ["convert", str(folder), str(folder), "--force"]
    if command == "calibrate":  # its --out is a model folder: the model's own
        return [
            "calibrate",
            "--model",
            str(folder),
            "--measurements",
            str(folder / "robot.yaml"),
            "--out",
            str(folder),
        ]
    options = {a.dest for a in _subparsers()[command]._actions}
    if "model" not in options:
        return None
    target = folder / "robot.urdf"
    if output.suffixes:  # a name with the right ending that is the model's URDF
        target = folder / f"robot{output.suffixes[0]}"
        target.symlink_to("robot.urdf")
    flag = f"--{dest.replace('_', '-')}"
    return [command, *_POSITIONAL.get(command, []), "--model", str(folder), flag, str(target)]


def _subparsers() -> dict[str, object]:
    parser = build_parser()
    (sub,) = [a for a in parser._actions if a.dest == "command"]
    return dict(sub.choices)


@pytest.mark.parametrize("command, dest", sorted(OUTPUTS))
def test_no_command_writes_over_its_own_inputs(capsys, tmp_path, command, dest):
    folder = _model_copy(tmp_path)
    before = {p.name: p.read_bytes() for p in folder.iterdir()}
    argv = _over_an_input(command, dest, folder)
    if argv is None:  # the command reads no file, so there is nothing to write over
        options = {a.dest for a in _subparsers()[command]._actions}
        assert not options & set(INPUTS) and "mechanism" not in options
        return
    line = _one_error(capsys, argv)
    assert "would write over" in line and "an input of this command" in line
    assert {p.name: p.read_bytes() for p in folder.iterdir() if p.suffix in (".urdf", ".yaml")} == {
        k: v for k, v in before.items() if k.endswith((".urdf", ".yaml"))
    }


def test_export_mjcf_over_the_urdf_or_yaml_is_refused_and_a_new_name_is_written(capsys, tmp_path):
    folder = _model_copy(tmp_path)
    urdf = (folder / "robot.urdf").read_bytes()
    for name in ("robot.urdf", "robot.yaml", "./robot.urdf"):
        argv = ["export-mjcf", "--model", str(folder), "--out", f"{folder}/{name}"]
        assert "would write over" in _one_error(capsys, argv)
    assert (folder / "robot.urdf").read_bytes() == urdf
    assert main(["export-mjcf", "--model", str(folder), "--out", str(folder / "robot.xml")]) == 0
    assert b"<mujoco" in (folder / "robot.xml").read_bytes()
    assert (folder / "robot.urdf").read_bytes() == urdf


def test_a_file_output_over_a_mesh_of_the_model_is_refused(capsys, tmp_path):
    """The model folder's other files are read too (its meshes): a file output does not
    replace them (export-mjcf over part_1.stl used to, and the model no longer loaded)."""
    import shutil

    folder = tmp_path / "five_bar"
    shutil.copytree(DATA / "robots" / "5bar_linkage_iso3d", folder)
    mesh = folder / "part_1.stl"
    before = mesh.read_bytes()
    argv = ["export-mjcf", "--model", str(folder), "--out", str(mesh)]
    line = _one_error(capsys, argv)
    assert "would write over a file of the folder of --model" in line
    assert mesh.read_bytes() == before
    assert main(["fk", "--model", str(folder)]) == 0


def test_the_shipped_models_are_inputs_of_the_3rsr_commands(capsys, tmp_path, monkeypatch):
    import shutil

    import rsrkit.rsr.registry as registry

    shipped = tmp_path / "urdf"
    for name in registry.MODELS:
        shutil.copytree(rsrkit.models_dir() / name, shipped / name)
    monkeypatch.setattr(registry, "models_dir", lambda: shipped)
    urdf = shipped / "rsr_double" / "robot.urdf"
    before = urdf.read_bytes()
    line = _one_error(capsys, ["export-mjcf", "--mechanism", "double", "--out", str(urdf)])
    assert "registered model rsr_double" in line and urdf.read_bytes() == before


def test_a_folder_output_never_replaces_a_shipped_model(capsys, tmp_path, monkeypatch):
    """design --export urdf/rsr_single replaced the shipped folder although design reads
    none of them: a folder replaced whole is refused on a shipped model, for any command."""
    import shutil

    import rsrkit.rsr.registry as registry

    shipped = tmp_path / "urdf"
    for name in registry.MODELS:
        shutil.copytree(rsrkit.models_dir() / name, shipped / name)
    monkeypatch.setattr(registry, "models_dir", lambda: shipped)
    folder = shipped / "rsr_single"
    before = {p.name: p.read_bytes() for p in folder.iterdir()}
    argv = ["design", "--serial", "--budget", "2", "--samples", "10", "--export", str(folder)]
    line = _one_error(capsys, argv)
    assert "registered model rsr_single, shipped with rsrkit" in line
    assert {p.name: p.read_bytes() for p in folder.iterdir()} == before


def test_every_path_option_is_listed_as_an_output_or_an_input():
    path_like = {"FILE", "DIR", "FOLDER", "PATH", "CSV", "IN", "OUT"}
    missing = []
    for command, sub in _subparsers().items():
        for action in sub._actions:
            metavar = str(action.metavar or "").split(".")[0]
            if metavar in path_like and (command, action.dest) not in OUTPUTS:
                if action.dest not in INPUTS:
                    missing.append(f"{command} {action.dest}")
    assert missing == []
    assert all(_subparsers()[c] for c, _ in OUTPUTS)  # every listed command exists


@pytest.mark.parametrize(
    "argv, words",
    [
        (["demo", "--out", "/proc/forbidden"], "cannot create files in /proc"),
        (["demo", "--out", "/dev/full"], "not a folder"),
        (["export-html", "--out", "a" * 300 + ".html"], "at most 255"),
        (["generate", "--out", "a" * 300], "at most 255"),
        (["plot", "pose", "--out", "a" * 300 + ".png"], "at most 255"),
        (["trajectory", "--plot", "a" * 300 + ".png"], "at most 255"),
        (["export-mjcf", "--out", "/dev/full"], "special file"),
        (["plot", "workspace", "--out", "w.png", "--span", "1e308"], "--span 1e+308 rad"),
    ],
)
def test_outputs_that_cannot_be_written_are_one_line_before_any_work(
    capsys, tmp_path, monkeypatch, argv, words
):
    monkeypatch.chdir(tmp_path)
    line = _one_error(capsys, argv)
    assert words in line
    assert list(tmp_path.iterdir()) == []


def test_fk_and_ik_print_motors_in_the_same_units(capsys):
    """ik --model printed its motors in radians ("[rad or m]") where fk --model prints
    degrees beside its poses in mm and deg: both now print degrees (or mm), and ik's
    answer to the pose fk printed is fk's motors."""
    model = str(DATA / "robots" / "5bar_linkage")
    assert main(["fk", "--model", model, "--motors", "0.1", "0.2", "--json"]) == 0
    position = json.loads(capsys.readouterr().out)["frames"]["effector"]["position"]
    assert main(["fk", "--model", model, "--motors", "0.1", "0.2"]) == 0
    fk_line = capsys.readouterr().out.splitlines()[0]
    argv = ["ik", "--model", model, "--frame", "effector", "--position", *map(str, position)]
    assert main(argv) == 0
    ik_line = capsys.readouterr().out.splitlines()[0]
    assert fk_line == ik_line == "5bar_linkage: motors (mot1 5.7296 deg, mot2 11.4592 deg)"


def test_ik_prints_the_frame_it_was_asked_to_place(capsys):
    """ik --frame on a frame that is not an end effector (the 5-bar's rod_2 tip): its
    placement is printed, first, beside the end effectors' (it printed only theirs), and
    is where Pinocchio's forward kinematics of the returned q puts that frame."""
    import pinocchio as pin

    model = str(DATA / "robots" / "5bar_linkage")
    mech = rsrkit.load(model)
    q = mech.forward_kinematics([0.1, 0.2]).q
    target = mech.frame_placements(q, ["closedloop1_A"])["closedloop1_A"].translation
    argv = ["ik", "--model", model, "--frame", "closedloop1_A", "--position", *map(str, target)]
    assert main([*argv, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert list(out["frames"])[:2] == ["closedloop1_A", "effector"]
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, np.array(out["q"]))
    placed = data.oMf[mech.model.getFrameId("closedloop1_A")].translation
    np.testing.assert_allclose(out["frames"]["closedloop1_A"]["position"], placed, atol=1e-9)
    np.testing.assert_allclose(placed, target, atol=1e-8)
    assert main(argv) == 0
    assert "closedloop1_A" in capsys.readouterr().out
