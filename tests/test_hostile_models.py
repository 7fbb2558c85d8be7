"""Hostile model files (issue 20): none loads silently wrong, crashes, hangs or prints a
traceback.

- Numbers urdfdom cannot read make it drop what holds them without an error (an inertial
  with ``ixx="nan"`` loads with a zero inertia tensor); rsrkit refuses them, and the
  reason is checked on Pinocchio itself.
- A chain deeper than :data:`~rsrkit.limits.MAX_TREE_DEPTH` crashed Pinocchio's parser
  (segmentation fault) and an element with 200 000 attributes took minutes in it: both
  are refused before it runs (in a subprocess, so a regression cannot kill pytest).
- Malformed XML gives one line and exit 2 on every entry point.
- ``convert`` copies the meshes an SDF names into the folder it writes, or refuses.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.io.convert import convert
from rsrkit.errors import ModelFormatError
from rsrkit.limits import MAX_TREE_DEPTH, MAX_XML_ATTRIBUTES

from .conftest import DATA

VALID = DATA / "broken" / "valid"
STL = b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.01 0 0\n" + (
    b"vertex 0 0.01 0\nendloop\nendfacet\nendsolid t\n"
)
#: The crank's inertia in the valid four-bar, and the tag it is written in.
CRANK_INERTIA = '<inertia ixx="5e-6" ixy="0" ixz="0" iyy="5e-6" iyz="0" izz="1e-7"/>'


def _folder(tmp_path: Path, old: str = "", new: str = "", name: str = "model") -> Path:
    folder = tmp_path / name
    shutil.copytree(VALID, folder)
    if old:
        urdf = folder / "robot.urdf"
        text = urdf.read_text()
        assert old in text
        urdf.write_text(text.replace(old, new, 1))
    return folder


def _crank(model: pin.Model) -> pin.Inertia:
    return model.inertias[model.getJointId("crank_joint")]


# -- 1. numbers that urdfdom reads differently -------------------------------------------------
@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "1e999", "1_0", " 5e-6 ", "0x10", ""])
def test_an_inertia_urdfdom_cannot_read_is_refused_naming_link_and_value(tmp_path, value):
    folder = _folder(tmp_path, 'ixx="5e-6"', f'ixx="{value}"')
    with pytest.raises(ModelFormatError) as info:
        rsrkit.load(folder)
    message = str(info.value)
    assert f"link 'crank': <inertia ixx='{value}'> (line 16)" in message
    assert "not a finite decimal number" in message and "\n" not in message


@pytest.mark.parametrize("value", ["nan", " 5e-6 ", "1_0", "1e999"])
def test_pinocchio_really_loses_the_inertia_it_cannot_read(value):
    """The reason for the refusals, checked on Pinocchio: the crank's rotational inertia is
    (5e-6, 5e-6, 1e-7) kg m^2 when its ixx is written plainly, and zero (no error) when it
    is written ``value``, which Python reads as a number or NaN without complaint."""
    text = (VALID / "robot.urdf").read_text()
    plain = _crank(pin.buildModelFromXML(text)).inertia
    np.testing.assert_allclose(np.diag(plain), [5e-6, 5e-6, 1e-7], rtol=1e-12)
    float(value)  # what yourdfpy and a Python check read: no error
    bad = text.replace('ixx="5e-6"', f'ixx="{value}"', 1)
    assert not np.any(_crank(pin.buildModelFromXML(bad)).inertia)
    # a mass urdfdom cannot read loses the whole inertial: mass and centre of mass too
    bad = text.replace('<mass value="0.02"/>', f'<mass value="{value}"/>', 1)
    crank = _crank(pin.buildModelFromXML(bad))
    assert crank.mass == 0.0 and not np.any(crank.lever)


def test_torques_of_a_nan_inertia_exit_2_with_one_line(tmp_path, capsys):
    folder = _folder(tmp_path, 'ixx="5e-6"', 'ixx="nan"')
    assert main(["torques", "--model", str(folder)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "<inertia ixx='nan'>" in err and "Traceback" not in err


@pytest.mark.parametrize(
    ("old", "new", "fragment"),
    [
        ('<mass value="0.02"/>', "", "<inertial> has no <mass>"),
        (CRANK_INERTIA, "", "<inertial> has no <inertia>"),
        ('izz="1e-7"/>', "/>", "<inertia> (line 16) has no izz="),
        ('<origin xyz="0 0 0.025"', '<origin xyz="0 0"', "holds 2 values, expected 3"),
    ],
)
def test_an_incomplete_inertial_is_refused(tmp_path, old, new, fragment):
    """urdfdom drops each of these inertials whole; yourdfpy fills in defaults."""
    folder = _folder(tmp_path, old, new)
    with pytest.raises(ModelFormatError, match="link 'crank'") as info:
        rsrkit.load(folder)
    assert fragment in str(info.value)


def test_a_tab_in_an_attribute_reaches_pinocchio_as_lxml_read_it(tmp_path):
    """lxml reads a literal tab in an attribute as a space, urdfdom does not (and drops the
    inertial): Pinocchio is given the checked tree, so the crank keeps its centre of mass."""
    folder = _folder(tmp_path, '<origin xyz="0 0 0.025"', '<origin xyz="0\t0 0.025"')
    mech = rsrkit.load(folder)
    crank = _crank(mech.model)
    assert crank.mass == pytest.approx(0.02)
    np.testing.assert_allclose(crank.lever, [0, 0, 0.025], rtol=0, atol=1e-15)


def test_rounding_noise_in_an_inertia_loads(tmp_path):
    """icub writes ixz=1e-20 next to zeros (a principal moment of -1e-20): rounding, far
    below 1e-6 of the robot's largest moment (1e-4 kg m^2 here)."""
    noisy = '<inertia ixx="0" ixy="0" ixz="1e-20" iyy="0" iyz="0" izz="0"/>'
    mech = rsrkit.load(_folder(tmp_path, CRANK_INERTIA, noisy))
    assert _crank(mech.model).mass == pytest.approx(0.02)


@pytest.mark.parametrize(
    ("old", "new", "fragment"),
    [
        ('<robot name="fourbar">', "<robot>", "<robot> has no name="),
        ('<joint name="rocker_joint" type="revolute">', "<joint>", "<joint> number 2 (line"),
        ('<child link="coupler"/>', "<child/>", "joint 'coupler_joint' has no <child link=...>"),
    ],
)
def test_a_missing_name_is_named_not_a_key_error(tmp_path, old, new, fragment):
    """yourdfpy raised a bare KeyError ('name') for these (example-robot-data's ur3.urdf)."""
    with pytest.raises(ModelFormatError) as info:
        rsrkit.load(_folder(tmp_path, old, new))
    assert fragment in str(info.value)


def _sdf(tmp_path: Path, inertia: str = "", limit: str = "", mesh: str = "") -> Path:
    """A two-link SDF (a revolute joint), with the given inertia, limits and mesh."""
    inertia = inertia or "<ixx>1e-4</ixx><iyy>1e-4</iyy><izz>1e-4</izz>"
    limit = limit or "<lower>-1</lower><upper>1</upper>"
    visual = f"<visual name='v'><geometry><mesh><uri>{mesh}</uri></mesh></geometry></visual>"
    path = tmp_path / "robot" / "m.sdf"
    path.parent.mkdir(exist_ok=True)
    path.write_text(
        "<sdf version='1.7'><model name='m'>"
        "<link name='a'/>"
        f"<link name='b'><inertial><mass>0.1</mass><inertia>{inertia}</inertia></inertial>"
        f"{visual if mesh else ''}</link>"
        "<joint name='j' type='revolute'><parent>a</parent><child>b</child>"
        f"<axis><xyz>0 0 1</xyz><limit>{limit}</limit></axis></joint>"
        "</model></sdf>"
    )
    return path


@pytest.mark.parametrize(
    ("inertia", "limit", "fragment"),
    [
        ("<ixx>1e-4</ixx><iyy>1e-4</iyy><izz>1e-4</izz><ixy>3e-4</ixy>", "", "negative principal"),
        ("<ixx>nan</ixx>", "", "'nan' is not valid"),
        ("<ixx>1_0</ixx>", "", "'1_0' is not valid"),
        ("", "<lower>1</lower><upper>-1</upper>", "lower limit 1.0 is above the upper limit"),
    ],
)
def test_the_sdf_reader_refuses_impossible_inertias_and_limits(tmp_path, inertia, limit, fragment):
    from rsrkit.core.io.sdf import read_sdf

    with pytest.raises(ModelFormatError, match=r"m\.sdf") as info:
        read_sdf(_sdf(tmp_path, inertia, limit))
    message = str(info.value)
    assert fragment in message and ("link name='b'" in message or "joint name='j'" in message)


# -- 2 and 3. a crash and a hang of Pinocchio's parser, refused before it runs -----------------
_HOSTILE = """
import sys
from pathlib import Path
from rsrkit.cli import main
for folder in map(Path, sys.argv[1:]):
    for command, suffix in (("fk", ""), ("export-mjcf", ".xml"), ("export-html", ".html")):
        out = ["--out", str(folder.parent / (folder.name + suffix))] if suffix else []
        print(folder.name, command, main([command, "--model", str(folder), *out]), flush=True)
"""


def _write_model(folder: Path, urdf: str) -> Path:
    folder.mkdir()
    (folder / "robot.urdf").write_text(urdf)
    (folder / "robot.yaml").write_text("closed_loop: []\ntype: []\nname_mot: [j0]\n")
    return folder


def _chain(joints: int) -> str:
    links = "".join(f'<link name="l{i}"/>' for i in range(joints + 1))
    body = "".join(
        f'<joint name="j{i}" type="{"revolute" if i == 0 else "fixed"}"><parent link="l{i}"/>'
        f'<child link="l{i + 1}"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        for i in range(joints)
    )
    return f'<robot name="chain">{links}{body}</robot>'


@pytest.fixture(scope="module")
def parser_bombs(tmp_path_factory) -> dict[str, tuple[list[str], list[str]]]:
    """folder -> (exit codes, stderr lines) of fk, export-mjcf and export-html on a chain of
    5 000 links (MAX_LINKS: Pinocchio's recursive parser died with SIGSEGV) and on a
    link with 200 000 attributes (minutes in Pinocchio's quadratic parser), in one
    subprocess so that a regression cannot kill pytest."""
    tmp = tmp_path_factory.mktemp("bombs")
    attributes = " ".join(f'a{i}="1"' for i in range(200_000))
    text = (VALID / "robot.urdf").read_text()
    text = text.replace('<link name="base">', f'<link name="base" {attributes}>', 1)
    folders = [_write_model(tmp / "chain", _chain(4999)), _write_model(tmp / "attributes", text)]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    done = subprocess.run(
        [sys.executable, "-c", _HOSTILE, *map(str, folders)],
        capture_output=True,
        text=True,
        timeout=300,  # the guard: the attribute bomb took minutes, the chain crashed
        env=env,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert "Traceback" not in done.stderr
    codes = done.stdout.split()
    lines = done.stderr.strip().splitlines()
    return {"chain": (codes[:9], lines[:3]), "attributes": (codes[9:], lines[3:])}


def test_a_5000_link_chain_is_refused_before_pinocchio_overflows(parser_bombs):
    codes, lines = parser_bombs["chain"]
    assert codes == ["chain", "fk", "2", "chain", "export-mjcf", "2", "chain", "export-html", "2"]
    assert len(lines) == 3
    for line in lines:
        assert "the tree is 4999 joints deep (root to link 'l4999'), above the limit of " in line
        assert str(MAX_TREE_DEPTH) in line


def test_an_element_with_200000_attributes_is_refused(parser_bombs):
    codes, lines = parser_bombs["attributes"]
    assert codes[2::3] == ["2", "2", "2"] and len(lines) == 3
    for line in lines:
        assert "<link> has 200001 attributes, above the limit of" in line
        assert str(MAX_XML_ATTRIBUTES) in line and line.startswith("rsrkit ")


def test_a_chain_at_the_depth_limit_loads():
    from rsrkit.core.io.loader import load_text
    from rsrkit.core.io.sidecar import parse_sidecar

    sidecar = parse_sidecar("closed_loop: []\ntype: []\nname_mot: [j0]\n")
    mech = load_text(_chain(MAX_TREE_DEPTH), sidecar)
    assert mech.model.njoints == 2 and len(mech.model.frames) > MAX_TREE_DEPTH


# -- 4. malformed XML: one line and exit 2 everywhere ------------------------------------------
def _bomb(text: str) -> str:
    entities = '<!ENTITY a "aaaaaaaaaa">' + "".join(
        f'<!ENTITY {chr(98 + i)} "{("&" + chr(97 + i) + ";") * 10}">' for i in range(9)
    )
    text = text.replace("<robot ", f"<!DOCTYPE robot [{entities}]>\n<robot ", 1)
    return text.replace('name="fourbar"', 'name="&j;"', 1)


def _external(text: str) -> str:
    text = text.replace(
        "<robot ", '<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n<robot ', 1
    )
    return text.replace('name="fourbar"', 'name="&x;"', 1)


MALFORMED = {
    "nul": (lambda t: t.replace('<link name="crank">', '<link name="cr\x00ank">'), "line 12"),
    "bomb": (_bomb, "<!DOCTYPE>"),
    "external": (_external, "<!DOCTYPE>"),
    "symlink": (None, "not well-formed XML"),
}


def _malformed(tmp_path: Path, case: str) -> Path:
    folder = _folder(tmp_path, name=case)
    urdf = folder / "robot.urdf"
    change, _ = MALFORMED[case]
    if change is None:  # robot.urdf is a link to a file elsewhere that is not XML
        other = tmp_path / "elsewhere.txt"
        other.write_text("root:x:0:0:root:/root:/bin/bash\n")
        urdf.unlink()
        urdf.symlink_to(other)
    else:
        urdf.write_text(change(urdf.read_text()))
    return folder


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_xml_is_one_line_and_exit_2_everywhere(tmp_path, capsys, case):
    folder = _malformed(tmp_path, case)
    fragment = MALFORMED[case][1]
    for argv in (["convert", str(folder), str(tmp_path / "out")], ["fk", "--model", str(folder)]):
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and fragment in err and "robot.urdf" in err, err
        assert "Traceback" not in err and "ParseError" not in err
    assert not (tmp_path / "out").exists()
    with pytest.raises(ModelFormatError, match=fragment):
        rsrkit.load(folder)


def test_a_malformed_sdf_is_one_line_and_exit_2(tmp_path, capsys):
    sdf = _sdf(tmp_path)
    sdf.write_text(sdf.read_text().replace("<link name='a'/>", "<link name='a\x00'/>"))
    assert main(["convert", str(sdf), str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "m.sdf: line 1, column" in err and "Traceback" not in err


# -- 5. convert takes the meshes along, or refuses ---------------------------------------------
@pytest.mark.parametrize(
    ("uri", "fragment"),
    [
        ("../outside.stl", "outside the model's folders"),
        ("../missing.stl", "outside the model's folders"),
        ("missing.stl", "which is not a file"),
        ("package://../outside.stl", "outside the model's folders"),
        ("{outside}", "outside the model's folders"),
    ],
)
def test_convert_refuses_an_sdf_mesh_it_cannot_take_along(tmp_path, uri, fragment):
    (tmp_path / "outside.stl").write_bytes(STL)
    sdf = _sdf(tmp_path, mesh=uri.format(outside=tmp_path / "outside.stl"))
    with pytest.raises(ModelFormatError, match=fragment) as info:
        convert(sdf, tmp_path / "out")
    assert "outside.stl" in str(info.value) or "missing.stl" in str(info.value)
    assert not (tmp_path / "out").exists()


def test_convert_copies_the_sdf_meshes_and_the_folder_loads_on_its_own(tmp_path):
    sdf = _sdf(tmp_path, mesh="meshes/part.stl")
    (sdf.parent / "meshes").mkdir()
    (sdf.parent / "meshes" / "part.stl").write_bytes(STL)
    out = convert(sdf, tmp_path / "out")
    assert (out / "meshes" / "part.stl").read_bytes() == STL
    assert 'filename="meshes/part.stl"' in (out / "robot.urdf").read_text()
    shutil.rmtree(sdf.parent)  # the source is gone: the copy is what loads
    mech = rsrkit.load(out)
    paths = [Path(g.meshPath) for g in mech.visual_model.geometryObjects if g.meshPath]
    assert paths == [(out / "meshes" / "part.stl").resolve()]


def test_convert_of_a_folder_refuses_a_mesh_outside_it(tmp_path):
    """The copy would name a file it does not hold (the old converter left it out)."""
    (tmp_path / "outside.stl").write_bytes(STL)
    shape = '<visual><geometry><mesh filename="../outside.stl"/></geometry></visual>'
    folder = _folder(tmp_path, '<link name="crank">', f'<link name="crank">{shape}')
    with pytest.raises(ModelFormatError, match=r"'\.\./outside\.stl'.*outside the model's"):
        convert(folder, tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_convert_of_a_folder_takes_its_meshes_and_textures_along(tmp_path):
    from .test_hostile_files import COLLADA

    shape = (
        '<visual><geometry><mesh filename="package://model/parts/part.dae"/></geometry></visual>'
    )
    folder = _folder(tmp_path, '<link name="crank">', f'<link name="crank">{shape}')
    (folder / "parts").mkdir()
    (folder / "parts" / "part.dae").write_text(COLLADA.format(texture="skin.png"))
    (folder / "parts" / "skin.png").write_bytes(b"\x89PNG")
    out = convert(folder, tmp_path / "out")
    assert 'filename="parts/part.dae"' in (out / "robot.urdf").read_text()
    assert (out / "parts" / "skin.png").read_bytes() == b"\x89PNG"
    shutil.rmtree(folder)
    mech = rsrkit.load(out)
    paths = [Path(g.meshPath) for g in mech.visual_model.geometryObjects if g.meshPath]
    assert paths == [(out / "parts" / "part.dae").resolve()]


# -- 6. memory: the meshes of a model have a budget --------------------------------------------
def test_meshes_above_the_model_budget_are_refused_before_pinocchio_loads_them(
    tmp_path, monkeypatch
):
    """Each mesh costs about 15 bytes of memory per byte in coal: the sum is bounded (the
    limit lowered here to two small STL files, as the real one is 128 MiB)."""
    from rsrkit.core.io import loader

    shapes = "".join(
        f'<visual><geometry><mesh filename="part{k}.stl"/></geometry></visual>' for k in (1, 2)
    )
    folder = _folder(tmp_path, '<link name="crank">', f'<link name="crank">{shapes}')
    for k in (1, 2):
        (folder / f"part{k}.stl").write_bytes(STL + b" " * k)
    rsrkit.load(folder)  # within the real budget
    monkeypatch.setattr(loader, "MAX_MODEL_MESH_BYTES", 2 * len(STL))
    with pytest.raises(ModelFormatError, match="its 2 mesh files hold") as info:
        rsrkit.load(folder)
    assert f"{2 * len(STL) + 3} bytes, above the limit of {2 * len(STL)}" in str(info.value)
    assert "part2.stl" in str(info.value)


@pytest.mark.parametrize("which", ["source", "out"])
def test_convert_names_a_path_the_system_cannot_take(which, tmp_path):
    """rsrkit.convert with a 300-byte name raised the OS's OSError; now the named error."""
    from rsrkit._atomic import OutputError
    from rsrkit.core.io.convert import convert
    from rsrkit.errors import ModelFormatError

    long = str(tmp_path / ("a" * 300))
    source, out = (long, tmp_path / "out") if which == "source" else ("cassie", long)
    error = ModelFormatError if which == "source" else OutputError
    with pytest.raises(error, match="a name in it has 300 bytes"):
        convert(source, out)
    assert list(tmp_path.iterdir()) == []


def test_a_screw_file_that_never_ends_is_refused_at_the_limit():
    """/dev/zero reports size 0 and never ends: read_screw_axes read it until memory ran out."""
    from rsrkit.core.io.screw_file import read_screw_axes
    from rsrkit.errors import ParameterError

    with pytest.raises(ParameterError, match="above the limit for a screw file"):
        read_screw_axes("/dev/zero")
