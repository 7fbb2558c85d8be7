"""``export-mjcf`` replaces its XML and its mesh folder together ("outputs are written
atomically; nothing is lost").

A copy export writes its meshes into ``<stem>_meshes/v<hash>/``, a set named after its
files' bytes, which the XML's ``meshdir`` names; the set is written first, the XML
replaced atomically next, the old set removed last (``rsrkit.interop.mjcf.write_export``).
The references here are the files on disk: every ``<mesh file>`` of the XML found under
its ``meshdir`` with the bytes of the model it was exported from, and MuJoCo loading the
XML from the disk.

- a failure between the two writes (an exception, Ctrl-C, a failing XML write) leaves
  the old XML, the old set, and nothing else;
- a ``kill -9`` between them leaves the old pair consistent, and the next export leaves
  exactly the new pair;
- a successful export over an old one (of another robot, of the same robot with other
  mesh bytes, of an export written before the sets had folders) leaves exactly the new
  pair and no temporary; the same export twice gives the same bytes and leaves the set
  the XML reads as it was;
- an export that copies no mesh removes the set the old XML named.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import rsrkit
from rsrkit._atomic import OutputError
from rsrkit.cli import main
from rsrkit.interop import mjcf
from rsrkit.interop.mjcf import write_mjcf

from .robot_corpus import GEPETTO

mujoco = pytest.importorskip("mujoco", reason="MuJoCo is not installed (it is in [dev])")

FIVE = GEPETTO / "5bar_linkage"


def _meshes_of(xml: Path) -> dict[str, bytes]:
    """The mesh files the XML names (under its meshdir), by name, with their bytes; fails
    the test when one is missing."""
    root = ET.parse(xml).getroot()
    folder = xml.parent / root.find("compiler").get("meshdir", "")
    files = {m.get("file") for m in root.iter("mesh")}
    missing = sorted(f for f in files if not (folder / f).is_file())
    assert not missing, f"{xml.name} names meshes that are not there: {missing}"
    return {f: (folder / f).read_bytes() for f in files}


def _source_bytes(mech) -> dict[str, bytes]:
    """The mesh files the model's geometry references, by name, with their bytes."""
    paths = {
        Path(g.meshPath)
        for geometry in (mech.visual_model, mech.collision_model)
        for g in geometry.geometryObjects
    }
    return {p.name: p.read_bytes() for p in paths}


def _tree(folder: Path) -> list[str]:
    """Every entry under ``folder`` (hidden ones too), relative, sorted."""
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*"))


@pytest.fixture(scope="module")
def models(tmp_path_factory):
    """Two copies of the 5-bar: ``old`` as shipped, ``new`` with other bytes in rod.stl (its
    80-byte binary STL header rewritten: the same triangles, another file)."""
    root = tmp_path_factory.mktemp("models")
    old, new = root / "old", root / "new"
    shutil.copytree(FIVE, old)
    shutil.copytree(FIVE, new)
    rod = bytearray((new / "rod.stl").read_bytes())
    assert not rod.startswith(b"solid")  # binary: the header is free text
    rod[:80] = b"rsrkit test: the same rod, other bytes".ljust(80)
    (new / "rod.stl").write_bytes(bytes(rod))
    return {"old": rsrkit.load(old), "new": rsrkit.load(new), "old_dir": old, "new_dir": new}


def _old_pair(models, out: Path) -> tuple[bytes, list[str]]:
    xml = write_mjcf(models["old"], out / "five.xml")
    return xml.read_bytes(), _tree(out)


def _assert_old_pair(models, out: Path, xml_bytes: bytes, tree: list[str]) -> None:
    assert (out / "five.xml").read_bytes() == xml_bytes
    assert _tree(out) == tree  # no new set, no staging, no temporary
    files = _meshes_of(out / "five.xml")
    assert files == _source_bytes(models["old"])
    assert mujoco.MjModel.from_xml_path(str(out / "five.xml")).nmesh == len(files)


def _assert_new_pair(models, out: Path) -> None:
    root = ET.parse(out / "five.xml").getroot()
    meshdir = root.find("compiler").get("meshdir")
    (version,) = (out / "five_meshes").iterdir()
    assert meshdir == f"five_meshes/{version.name}"
    files = _meshes_of(out / "five.xml")
    assert files == _source_bytes(models["new"])  # the new rod's bytes
    assert files["rod.stl"] != _source_bytes(models["old"])["rod.stl"]
    assert _tree(out) == sorted(
        ["five.xml", "five_meshes", f"five_meshes/{version.name}"]
        + [f"five_meshes/{version.name}/{name}" for name in files]
    )
    assert mujoco.MjModel.from_xml_path(str(out / "five.xml")).nmesh == len(files)


@pytest.mark.parametrize("failure", ["exception", "ctrl-c", "xml-write"])
def test_a_failure_between_the_two_writes_leaves_the_old_pair(
    models, tmp_path, monkeypatch, failure
):
    out = tmp_path / "out"
    xml_bytes, tree = _old_pair(models, out)
    assert (out / "five_meshes").is_dir() and len(list((out / "five_meshes").iterdir())) == 1

    def fail(*args, **kwargs):
        if failure == "ctrl-c":
            raise KeyboardInterrupt
        if failure == "xml-write":
            raise OutputError("cannot write five.xml: No space left on device")
        raise RuntimeError("a bug between the two writes")

    if failure == "xml-write":
        monkeypatch.setattr(mjcf, "write_text", fail)  # the second write itself fails
    else:
        monkeypatch.setattr(mjcf, "_between_the_two_writes", fail)
    expected = {"ctrl-c": KeyboardInterrupt, "xml-write": OutputError}.get(failure, RuntimeError)
    with pytest.raises(expected):
        write_mjcf(models["new"], out / "five.xml")
    _assert_old_pair(models, out, xml_bytes, tree)
    monkeypatch.undo()
    write_mjcf(models["new"], out / "five.xml")
    _assert_new_pair(models, out)


def test_the_command_line_refuses_in_one_line_and_keeps_the_old_pair(
    models, tmp_path, monkeypatch, capsys
):
    out = tmp_path / "out"
    xml_bytes, tree = _old_pair(models, out)

    def full(*args, **kwargs):
        raise OutputError(f"cannot write {out / 'five.xml'}: No space left on device")

    monkeypatch.setattr(mjcf, "write_text", full)
    argv = ["export-mjcf", "--model", str(models["new_dir"]), "--out", str(out / "five.xml")]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "No space left on device" in err
    _assert_old_pair(models, out, xml_bytes, tree)
    monkeypatch.undo()
    assert main(argv) == 0
    _assert_new_pair(models, out)


KILLED = textwrap.dedent(
    """
    import os, signal, sys
    import rsrkit
    from rsrkit.interop import mjcf

    mjcf._between_the_two_writes = lambda: os.kill(os.getpid(), signal.SIGKILL)
    mjcf.write_mjcf(rsrkit.load(sys.argv[1]), sys.argv[2])
    """
)


def test_a_kill_between_the_two_writes_leaves_a_consistent_pair_the_next_export_cleans(
    models, tmp_path
):
    out = tmp_path / "out"
    xml_bytes, _ = _old_pair(models, out)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    run = subprocess.run(
        [sys.executable, "-c", KILLED, str(models["new_dir"]), str(out / "five.xml")],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == -9, run.stderr
    assert (out / "five.xml").read_bytes() == xml_bytes  # the old XML, reading the old set
    files = _meshes_of(out / "five.xml")
    assert files == _source_bytes(models["old"])
    assert len(list((out / "five_meshes").iterdir())) == 2  # the killed run's set, unnamed
    write_mjcf(models["new"], out / "five.xml")
    _assert_new_pair(models, out)


def test_an_export_over_an_old_one_leaves_exactly_the_new_pair(models, tmp_path):
    out = tmp_path / "out"
    write_mjcf(models["old"], out / "five.xml")
    write_mjcf(models["new"], out / "five.xml")
    _assert_new_pair(models, out)
    first = (out / "five.xml").read_bytes()
    (version,) = (out / "five_meshes").iterdir()
    inode = version.stat().st_ino
    write_mjcf(models["new"], out / "five.xml")  # the same export again: the same bytes
    assert (out / "five.xml").read_bytes() == first
    assert version.stat().st_ino == inode  # the set the XML reads, left untouched
    _assert_new_pair(models, out)


def test_an_export_of_the_flat_layout_is_replaced_whole(models, tmp_path):
    """An XML written before the sets had folders (``meshdir="five_meshes"``, the meshes
    loose in it): the new pair replaces it, the loose files go."""
    out = tmp_path / "out"
    write_mjcf(models["old"], out / "five.xml")
    (version,) = (out / "five_meshes").iterdir()
    for mesh in version.iterdir():
        mesh.rename(out / "five_meshes" / mesh.name)
    version.rmdir()
    text = (out / "five.xml").read_text()
    (out / "five.xml").write_text(text.replace(f"five_meshes/{version.name}", "five_meshes"))
    assert mujoco.MjModel.from_xml_path(str(out / "five.xml")).nmesh == 3
    write_mjcf(models["new"], out / "five.xml")
    _assert_new_pair(models, out)


def test_an_export_without_copies_removes_the_set_the_old_xml_named(models, tmp_path):
    out = tmp_path / "out"
    write_mjcf(models["old"], out / "five.xml")
    write_mjcf(models["new"], out / "five.xml", meshes="reference")
    assert _tree(out) == ["five.xml"]
    assert mujoco.MjModel.from_xml_path(str(out / "five.xml")).nmesh == 3
    write_mjcf(models["new"], out / "five.xml", meshes="none")
    assert _tree(out) == ["five.xml"]
