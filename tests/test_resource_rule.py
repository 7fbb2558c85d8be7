"""One rule for the files a model may read, the same in every command (issue 20).

``export-mjcf --model cassie`` used to refuse Cassie's meshes (installed with
example-robot-data) that ``explore`` and ``export-html`` showed: the MJCF export had a rule
of its own. Now the loader records the roots it resolved the model's files by
(``Mechanism.resources``) and the MJCF export, the meshcat scene (explore, view,
export-html) and ``Mechanism.show`` check the geometry's files against those same roots.
Each case below gives one model to all of them and expects the same answer from each.
"""

from __future__ import annotations

import shutil
import struct
from pathlib import Path

import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.io.resources import example_robot_data_robots, resources_of
from rsrkit.errors import ModelFormatError
from rsrkit.interop.mjcf import export_mjcf
from rsrkit.viz.explorer.channel import SceneChannel, visualizer
from rsrkit.viz.html_export import export_html
from rsrkit.viz.scene import MechanismScene

from .conftest import DATA
from .test_hostile_files import _with_mesh

VALID = DATA / "broken" / "valid"
#: A 1 cm tetrahedron as a binary STL (MuJoCo reads no ASCII STL, nor fewer than 4
#: vertices, and export-mjcf loads its file in MuJoCo before writing it).
_CORNERS = ((0, 0, 0), (0.01, 0, 0), (0, 0.01, 0), (0, 0, 0.01))
STL = bytes(80) + struct.pack("<I", 4)
for _face in ((0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)):
    STL += struct.pack("<12fH", 0, 0, 0, *(c for k in _face for c in _CORNERS[k]), 0)


def _consumers(mech, tmp_path: Path):
    """Each reader of a loaded model's files, as a call that raises or returns."""
    return {
        "export-mjcf (copy)": lambda: export_mjcf(mech, meshes="copy", mesh_dir="m"),
        "export-mjcf (reference)": lambda: export_mjcf(mech, meshes="reference"),
        "explore/view scene": lambda: MechanismScene(mech, visualizer(SceneChannel())),
        "export-html": lambda: export_html(mech, tmp_path / "page.html"),
        "Mechanism.show": lambda: mech.show(),  # refused before any server starts
    }


def _outcomes(mech, tmp_path: Path, skip=()) -> dict[str, str]:
    out = {}
    for name, call in _consumers(mech, tmp_path).items():
        if name in skip:
            continue
        try:
            call()
            out[name] = "accepted"
        except ModelFormatError as exc:
            out[name] = str(exc)
    return out


def _model(tmp_path: Path, mesh: str, name: str = "model") -> Path:
    folder = tmp_path / name
    shutil.copytree(VALID, folder)
    return _with_mesh(folder, mesh)


@pytest.mark.skipif(example_robot_data_robots() is None, reason="example-robot-data missing")
def test_cassie_is_accepted_by_every_reader(tmp_path):
    """Built in memory from example-robot-data's SDF, it carries the SDF's roots."""
    cassie = rsrkit.load("cassie")
    erd = example_robot_data_robots().resolve()
    assert cassie.source is None and erd in resources_of(cassie).roots
    meshes = resources_of(cassie).check_geometry(cassie.visual_model, where="cassie")
    assert meshes and all(p.is_relative_to(erd) for p in meshes)
    outcomes = _outcomes(cassie, tmp_path, skip={"Mechanism.show"})
    assert set(outcomes.values()) == {"accepted"}, outcomes
    copied = {a.source for a in export_mjcf(cassie, meshes="copy", mesh_dir="m").meshes}
    assert copied == {p for p in meshes if p.suffix.lower() == ".stl"}


def test_a_folder_model_with_its_mesh_inside_is_accepted_by_every_reader(tmp_path):
    folder = _model(tmp_path, "meshes/part.stl")
    (folder / "meshes").mkdir()
    (folder / "meshes" / "part.stl").write_bytes(STL)
    mech = rsrkit.load(folder)
    outcomes = _outcomes(mech, tmp_path, skip={"Mechanism.show"})
    assert set(outcomes.values()) == {"accepted"}, outcomes
    assert [a.source for a in export_mjcf(mech, meshes="copy", mesh_dir="m").meshes] == [
        (folder / "meshes" / "part.stl").resolve()
    ]


def _secret(tmp_path: Path) -> Path:
    secret = tmp_path / "outside" / "part.stl"
    secret.parent.mkdir()
    secret.write_bytes(STL)
    return secret


def test_a_model_reaching_outside_its_folder_is_refused_by_every_command(tmp_path, capsys):
    """``../outside/part.stl``: refused at load, with the same line, by export-mjcf,
    export-html and explore (which therefore never serves it); accepted by all three
    with --trust-resources."""
    _secret(tmp_path)
    folder = _model(tmp_path, "../outside/part.stl")
    commands = {
        "export-mjcf": ["export-mjcf", "--model", str(folder), "--out", str(tmp_path / "m.xml")],
        "export-html": ["export-html", "--model", str(folder), "--out", str(tmp_path / "p.html")],
        "explore": ["explore", "--model", str(folder), "--port", "0"],
    }
    errors = {}
    for name, argv in commands.items():
        assert main(argv) == 2, name
        err = capsys.readouterr().err
        assert err.count("\n") == 1, err
        errors[name] = err.split(": ", 1)[1]  # after "rsrkit COMMAND"
    assert len(set(errors.values())) == 1, errors
    assert "outside the model's folders" in errors["explore"]
    assert "--trust-resources" in errors["explore"]
    assert not (tmp_path / "m.xml").exists() and not (tmp_path / "p.html").exists()
    for name in ("export-mjcf", "export-html"):
        assert main([*commands[name], "--trust-resources"]) == 0, capsys.readouterr().err
    trusted = rsrkit.load(folder, trust=True)  # what explore --trust-resources serves
    outcomes = _outcomes(trusted, tmp_path, skip={"Mechanism.show"})
    assert set(outcomes.values()) == {"accepted"}, outcomes


def test_a_mesh_moved_outside_after_loading_is_refused_by_every_reader(tmp_path):
    """The rule is applied again by each reader, on the loaded model's own roots: a
    geometry pointed at a file outside them is refused alike by all, naming it."""
    folder = _model(tmp_path, "part.stl")
    (folder / "part.stl").write_bytes(STL)
    mech = rsrkit.load(folder)
    secret = _secret(tmp_path)
    mesh = next(g for g in mech.visual_model.geometryObjects if g.meshPath)
    mesh.meshPath = str(secret)
    outcomes = _outcomes(mech, tmp_path)
    assert len(set(outcomes.values())) == 1, outcomes
    message = next(iter(outcomes.values()))
    assert str(secret) in message and "outside the model's folders" in message
    assert not (tmp_path / "page.html").exists()
    # the same mechanism built from Pinocchio objects directly has no roots: its
    # geometry is the caller's own, read by every reader alike
    mech.resources = None
    outcomes = _outcomes(mech, tmp_path, skip={"Mechanism.show"})
    assert set(outcomes.values()) == {"accepted"}, outcomes
