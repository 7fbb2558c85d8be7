"""The motors an SDF names (Gazebo's joint-actuating plugins, transmissions), ``rsrkit
convert --motors``, and a ``model://`` mesh that cannot be found, refused at convert time
with the advice that applies (issue 22, item 6)."""

from __future__ import annotations

import json
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

from rsrkit.cli import main
from rsrkit.core.io.sdf import read_sdf
from rsrkit.errors import ModelFormatError

from .test_sdf import _four_bar_16, _write

POSITION = """<plugin filename="gz-sim-joint-position-controller-system"
    name="gz::sim::systems::JointPositionController"><joint_name>{}</joint_name></plugin>"""
STATES = """<plugin filename="gz-sim-joint-state-publisher-system"
    name="gz::sim::systems::JointStatePublisher"><joint_name>jc</joint_name></plugin>"""


MESH = Path(__file__).resolve().parent / "data" / "robots" / "digit_like" / "crank.stl"


def _sdf(tmp_path: Path, plugins: str) -> Path:
    (tmp_path / "meshes").mkdir(exist_ok=True)
    shutil.copyfile(MESH, tmp_path / "meshes" / "part.stl")
    text = _four_bar_16().replace("</model>", plugins + "\n</model>")
    return _write(tmp_path, text)


def test_actuating_plugins_name_the_motors_and_a_state_publisher_does_not(tmp_path):
    path = _sdf(tmp_path, POSITION.format("fourbar::ja") + STATES)
    assert read_sdf(path).motors == ("ja",)
    ignition = POSITION.format("jc").replace("gz-sim-", "ignition-gazebo-")
    assert read_sdf(_sdf(tmp_path, ignition)).motors == ("jc",)
    assert read_sdf(_sdf(tmp_path, STATES)).motors == ()
    with pytest.raises(ModelFormatError, match="'nope', not a one-dof joint"):
        read_sdf(_sdf(tmp_path, POSITION.format("nope")))


def _closed_gap(folder: Path, q: np.ndarray) -> float:
    """The loop gap of the written folder at q, by plain Pinocchio on its URDF."""
    model = pin.buildModelFromUrdf(str(folder / "robot.urdf"))
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    a = data.oMf[model.getFrameId("closedloop_jl_A")].translation
    b = data.oMf[model.getFrameId("closedloop_jl_B")].translation
    return float(np.linalg.norm(a - b))


def test_convert_writes_the_plugin_motor_and_fk_drives_it(tmp_path, capsys):
    path = _sdf(tmp_path, POSITION.format("ja"))
    out = tmp_path / "out"
    assert main(["convert", str(path), str(out)]) == 0
    assert yaml.safe_load((out / "robot.yaml").read_text())["name_mot"] == ["ja"]
    capsys.readouterr()
    assert main(["fk", "--model", str(out), "--motors", "0.2", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    model = pin.buildModelFromUrdf(str(out / "robot.urdf"))
    q = np.array(report["q"])
    assert q[model.joints[model.getJointId("ja")].idx_q] == pytest.approx(0.2, abs=1e-12)
    assert _closed_gap(out, q) < 1e-9


def test_convert_motors_replaces_what_the_source_says(tmp_path, capsys):
    path = _sdf(tmp_path, POSITION.format("ja"))
    out = tmp_path / "out"
    assert main(["convert", str(path), str(out), "--motors", "jc"]) == 0
    assert yaml.safe_load((out / "robot.yaml").read_text())["name_mot"] == ["jc"]
    # a model folder keeps its other keys
    (out / "robot.yaml").write_text((out / "robot.yaml").read_text() + "extra_key: 3\n")
    again = tmp_path / "again"
    assert main(["convert", str(out), str(again), "--motors", "ja"]) == 0
    content = yaml.safe_load((again / "robot.yaml").read_text())
    assert content["name_mot"] == ["ja"] and content["extra_key"] == 3
    capsys.readouterr()
    bad = tmp_path / "bad"
    assert main(["convert", str(path), str(bad), "--motors", "ja,nope"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "'nope'" in err and "valid: " in err
    assert not bad.exists()


def test_a_model_uri_that_cannot_be_found_is_refused_at_convert_time(tmp_path, capsys, monkeypatch):
    for var in (
        "GZ_SIM_RESOURCE_PATH",
        "IGN_GAZEBO_RESOURCE_PATH",
        "GAZEBO_MODEL_PATH",
        "SDF_PATH",
    ):
        monkeypatch.delenv(var, raising=False)
    text = _four_bar_16().replace("meshes/part.stl", "model://mymodel/meshes/m.stl")
    path = _write(tmp_path, text)
    out = tmp_path / "out"
    assert main(["convert", str(path), str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "'mymodel'" in err and "GAZEBO_MODEL_PATH" in err and not out.exists()
    # found on the resource path: converted, and the folder loads on its own
    root = tmp_path / "models" / "mymodel" / "meshes"
    root.mkdir(parents=True)
    (root / "m.stl").write_bytes(b"solid x\nendsolid x\n")  # no triangle: unreadable
    monkeypatch.setenv("GZ_SIM_RESOURCE_PATH", str(tmp_path / "models"))
    assert main(["convert", str(path), str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "m.stl cannot be read" in err and not out.exists()
    shutil.copyfile(MESH, root / "m.stl")
    monkeypatch.setenv("GZ_SIM_RESOURCE_PATH", str(tmp_path / "models"))
    assert main(["convert", str(path), str(out)]) == 0
    monkeypatch.delenv("GZ_SIM_RESOURCE_PATH")
    mesh = ET.parse(out / "robot.urdf").getroot().find(".//mesh").get("filename")
    assert (out / mesh).is_file()
    assert main(["dof", "--model", str(out)]) == 0


def test_an_actuating_plugin_that_names_no_joint_is_said_in_a_note(tmp_path):
    """daniel-s-ingram/stewart's ``libjoint_controller.so`` drives the model's joints in
    file order, as many as it is sent values: no motor can be read from the file, and the
    conversion says so instead of writing an empty name_mot silently."""
    path = _sdf(tmp_path, '<plugin name="joint_controller" filename="libjoint_controller.so"/>')
    conv = read_sdf(path)
    assert conv.motors == ()
    (note,) = [n for n in conv.notes if "name no joint" in n]
    assert "['joint_controller']" in note and "--motors" in note
    named = read_sdf(_sdf(tmp_path, POSITION.format("ja")))
    assert named.motors == ("ja",) and not any("name no joint" in n for n in named.notes)
