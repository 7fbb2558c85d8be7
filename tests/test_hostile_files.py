"""Hostile model folders (issue 10, items 7 and 8): files outside the folder, size bombs,
entities that the two URDF parsers read differently, silently dropped shapes.

Each case starts from the valid four-bar of tests/data/broken/valid and changes one thing.
The reference for "what reaches a page" is the geometry Pinocchio built: every mesh path
the viewer and the page exporter read comes from ``visual_model``.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.io.resources import example_robot_data_robots
from rsrkit.errors import ModelFormatError
from rsrkit.limits import MAX_LINKS, MAX_NV

from .conftest import DATA

VALID = DATA / "broken" / "valid"
#: An ASCII STL triangle: the smallest mesh file Pinocchio (coal/assimp) loads.
STL = b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.01 0 0\n" + (
    b"vertex 0 0.01 0\nendloop\nendfacet\nendsolid t\n"
)


def _folder(tmp_path: Path, name: str = "model") -> Path:
    folder = tmp_path / name
    shutil.copytree(VALID, folder)
    return folder


def _with_mesh(folder: Path, filename: str, tag: str = "visual") -> Path:
    urdf = folder / "robot.urdf"
    text = urdf.read_text()
    shape = f'<{tag}><geometry><mesh filename="{filename}"/></geometry></{tag}>'
    urdf.write_text(text.replace('<link name="base">', f'<link name="base">{shape}', 1))
    return folder


def _mesh_paths(mech) -> list[Path]:
    return [Path(g.meshPath) for g in mech.visual_model.geometryObjects if g.meshPath]


def test_a_mesh_in_the_folder_loads_and_resolves_inside_it(tmp_path):
    folder = _with_mesh(_folder(tmp_path), "meshes/part.stl")
    (folder / "meshes").mkdir()
    (folder / "meshes" / "part.stl").write_bytes(STL)
    mech = rsrkit.load(folder)
    paths = _mesh_paths(mech)
    assert paths == [(folder / "meshes" / "part.stl").resolve()]
    # package:/// (Gepetto's form) names the same file
    folder2 = _with_mesh(_folder(tmp_path, "gepetto"), "package:///part.stl")
    (folder2 / "part.stl").write_bytes(STL)
    assert _mesh_paths(rsrkit.load(folder2)) == [(folder2 / "part.stl").resolve()]


@pytest.mark.parametrize(
    "name",
    [
        "{outside}",  # absolute
        "../secret/part.stl",
        "file://{outside}",
        "package://../secret/part.stl",
        "package://model/../secret/part.stl",
        "meshes/../../secret/part.stl",
    ],
)
@pytest.mark.parametrize("tag", ["visual", "collision"])
def test_meshes_outside_the_folder_are_refused(tmp_path, name, tag):
    secret = tmp_path / "secret"
    secret.mkdir()
    (secret / "part.stl").write_bytes(STL)
    folder = _with_mesh(_folder(tmp_path), name.format(outside=secret / "part.stl"), tag)
    (folder / "meshes").mkdir()
    with pytest.raises(ModelFormatError, match="outside the model's folders") as info:
        rsrkit.load(folder)
    message = str(info.value)
    assert "trust=True" in message and "--trust-resources" in message
    assert "\n" not in message


def test_a_symlink_out_of_the_folder_is_refused(tmp_path):
    secret = tmp_path / "secret.stl"
    secret.write_bytes(STL)
    folder = _with_mesh(_folder(tmp_path), "part.stl")
    os.symlink(secret, folder / "part.stl")
    with pytest.raises(ModelFormatError, match="outside the model's folders"):
        rsrkit.load(folder)
    # a symlink that stays inside the folder is fine
    inside = _with_mesh(_folder(tmp_path, "inside"), "link.stl")
    (inside / "real.stl").write_bytes(STL)
    os.symlink(inside / "real.stl", inside / "link.stl")
    assert _mesh_paths(rsrkit.load(inside)) == [(inside / "real.stl").resolve()]


def test_trust_and_declared_package_roots_open_the_door(tmp_path):
    shared = tmp_path / "shared" / "parts"
    shared.mkdir(parents=True)
    (shared / "part.stl").write_bytes(STL)
    folder = _with_mesh(_folder(tmp_path), str(shared / "part.stl"))
    with pytest.raises(ModelFormatError, match="outside"):
        rsrkit.load(folder)
    assert _mesh_paths(rsrkit.load(folder, trust=True)) == [shared / "part.stl"]
    assert _mesh_paths(rsrkit.load(folder, package_dirs=[tmp_path / "shared"])) == [
        shared / "part.stl"
    ]
    pkg = _with_mesh(_folder(tmp_path, "pkg"), "package://parts/part.stl")
    assert _mesh_paths(rsrkit.load(pkg, package_dirs=[tmp_path / "shared"])) == [
        shared / "part.stl"
    ]


@pytest.mark.parametrize("uri", ["http://127.0.0.1/part.stl", "model://x/part.stl"])
def test_other_schemes_are_refused(tmp_path, uri):
    folder = _with_mesh(_folder(tmp_path), uri)
    with pytest.raises(ModelFormatError, match="only file paths"):
        rsrkit.load(folder)


COLLADA = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <library_images><image id="tex"><init_from>{texture}</init_from></image></library_images>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 0.01 0 0 0 0.01 0</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n">
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""


@pytest.mark.parametrize("texture", ["/etc/passwd", "../../secret.png"])
def test_a_collada_texture_outside_the_folder_is_refused(tmp_path, texture):
    (tmp_path / "secret.png").write_bytes(b"\x89PNG secret")
    folder = _with_mesh(_folder(tmp_path), "part.dae")
    (folder / "part.dae").write_text(COLLADA.format(texture=texture))
    with pytest.raises(ModelFormatError, match=r"texture of part.dae.*outside"):
        rsrkit.load(folder)


@pytest.mark.parametrize(
    "texture, words",
    [
        # Pinocchio's viewer reads the text as written: "skin.png " is the link below
        ("skin.png ", "not a plain file path"),
        (" skin.png", "not a plain file path"),
        ("file:///etc/passwd", "not a plain file path"),
    ],
)
def test_a_collada_texture_the_viewer_would_read_otherwise_is_refused(tmp_path, texture, words):
    """What is checked is what Pinocchio's MeshcatVisualizer reads (the text unstripped,
    from the file's folder): a name with spaces around it, here a link to a file outside,
    or a URI, is refused, where the check had read it stripped."""
    (tmp_path / "secret.png").write_bytes(b"\x89PNG secret")
    folder = _with_mesh(_folder(tmp_path), "part.dae")
    (folder / "skin.png").write_bytes(b"\x89PNG")
    (folder / "skin.png ").symlink_to(tmp_path / "secret.png")
    (folder / "part.dae").write_text(COLLADA.format(texture=texture))
    with pytest.raises(ModelFormatError, match=rf"texture of part.dae: <init_from> .*{words}"):
        rsrkit.load(folder)


def test_every_init_from_element_the_viewer_reads_is_checked(tmp_path):
    """Pinocchio's viewer takes every library_images element whose tag contains init_from
    (an <init_from_backup> too): one naming a file outside is refused."""
    (tmp_path / "secret.png").write_bytes(b"\x89PNG secret")
    folder = _with_mesh(_folder(tmp_path), "part.dae")
    text = COLLADA.format(texture="skin.png").replace(
        "</image>",
        f"</image><image id='b'><init_from_backup>{tmp_path / 'secret.png'}"
        "</init_from_backup></image>",
    )
    (folder / "part.dae").write_text(text)
    (folder / "skin.png").write_bytes(b"\x89PNG")
    with pytest.raises(ModelFormatError, match=r"texture of part.dae.*outside"):
        rsrkit.load(folder)


def test_a_collada_texture_inside_the_folder_is_accepted(tmp_path):
    folder = _with_mesh(_folder(tmp_path), "part.dae")
    (folder / "part.dae").write_text(COLLADA.format(texture="skin.png"))
    (folder / "skin.png").write_bytes(b"\x89PNG")
    assert _mesh_paths(rsrkit.load(folder)) == [(folder / "part.dae").resolve()]


def test_example_robot_data_meshes_are_an_allowed_root():
    robots = example_robot_data_robots()
    if robots is None:
        pytest.skip("example-robot-data is not installed")
    from rsrkit.core.io.sdf import read_sdf

    conv = read_sdf(robots / "cassie_description" / "robots" / "cassie.sdf")
    assert "meshes" in conv.urdf_xml and str(robots.resolve()) in conv.urdf_xml


def test_the_sdf_converter_refuses_meshes_outside_its_roots(tmp_path):
    secret = tmp_path / "secret.stl"
    secret.write_bytes(STL)
    (tmp_path / "robot").mkdir()
    sdf = tmp_path / "robot" / "m.sdf"
    sdf.write_text(
        '<sdf version="1.7"><model name="m"><link name="a"><visual name="v"><geometry>'
        "<mesh><uri>../secret.stl</uri></mesh></geometry></visual></link></model></sdf>"
    )
    from rsrkit.core.io.sdf import read_sdf

    with pytest.raises(ModelFormatError, match="outside the model's folders"):
        read_sdf(sdf)
    assert str(secret.resolve()) in read_sdf(sdf, trust=True).urdf_xml
    assert str(secret.resolve()) in read_sdf(sdf, package_dirs=[tmp_path]).urdf_xml


# -- size and parser bombs ---------------------------------------------------------------------
def test_a_yaml_alias_bomb_gives_a_short_error(tmp_path):
    folder = _folder(tmp_path)
    lines = ["a: &a [x, x, x, x, x, x, x, x, x]"]
    for k in range(1, 9):
        prev = chr(ord("a") + k - 1)
        name = chr(ord("a") + k)
        lines.append(f"{name}: &{name} [*{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}]")
    lines.append("closed_loop: [*i]")
    bomb = "\n".join(lines) + "\n"
    assert len(bomb) < 500
    (folder / "robot.yaml").write_text(bomb)
    with pytest.raises(ModelFormatError, match="alias") as info:
        rsrkit.load(folder)
    assert len(str(info.value)) < 400


@pytest.mark.parametrize(
    "text",
    [
        "closed_loop: " + "[" * 5000 + "]" * 5000 + "\n",
        "closed_loop: " + "[" * 500_000 + "\n",  # PyYAML's scanner is quadratic in this
        "closed_loop:\n" + "- " * 5000 + "x\n",  # block style: the composer's recursion
    ],
)
def test_deeply_nested_yaml_is_refused(tmp_path, text):
    folder = _folder(tmp_path)
    (folder / "robot.yaml").write_text(text)
    with pytest.raises(ModelFormatError, match="nested deeper"):
        rsrkit.load(folder)
    # brackets inside quotes and comments are text, not nesting
    (folder / "robot.yaml").write_text(
        (VALID / "robot.yaml").read_text() + "# [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\n"
        "note: '[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[['\n"
    )
    rsrkit.load(folder)


@pytest.mark.parametrize(
    "doctype",
    [
        '<!DOCTYPE robot [<!ENTITY m "0.2">]>',
        '<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///etc/passwd">]>',
    ],
)
def test_xml_entities_are_refused(tmp_path, doctype):
    """urdfdom does not expand internal entities: the inertial written with one would be
    dropped by Pinocchio while rsrkit's checker saw it; external ones read other files."""
    folder = _folder(tmp_path)
    urdf = folder / "robot.urdf"
    text = urdf.read_text().replace('<mass value="0.2"/>', '<mass value="&m;"/>', 1)
    if "SYSTEM" in doctype:
        text = text.replace('<mass value="&m;"/>', '<mass value="&x;"/>')
    urdf.write_text(text.replace("<robot ", doctype + "\n<robot ", 1))
    with pytest.raises(ModelFormatError, match=r"DOCTYPE|external entity"):
        rsrkit.load(folder)


def test_urdfdom_really_drops_the_entity_inertial():
    """The reason for the refusal, checked on Pinocchio itself: same robot, the mass written
    through an entity, and the link's inertia is gone."""
    text = (VALID / "robot.urdf").read_text()
    plain = pin.buildModelFromXML(text)
    tricked = text.replace('<mass value="0.2"/>', '<mass value="&m;"/>', 1)
    tricked = tricked.replace("<robot ", '<!DOCTYPE robot [<!ENTITY m "0.2">]>\n<robot ', 1)
    try:
        built = pin.buildModelFromXML(tricked)
    except (RuntimeError, ValueError):
        return  # refused outright: also a disagreement with lxml, which expands it
    assert sum(i.mass for i in built.inertias) != pytest.approx(sum(i.mass for i in plain.inertias))


@pytest.mark.parametrize(
    "shape",
    [
        '<sphere radius="nan"/>',
        '<cylinder radius="-0.01" length="0.1"/>',
        '<box size="0.1 -0.1 0.1"/>',
        '<cylinder radius="0.01" length="inf"/>',
    ],
)
def test_nan_or_negative_shapes_are_refused(tmp_path, shape):
    folder = _folder(tmp_path)
    urdf = folder / "robot.urdf"
    visual = f"<visual><geometry>{shape}</geometry></visual>"
    urdf.write_text(urdf.read_text().replace('<link name="base">', f'<link name="base">{visual}'))
    # NaN and inf are not numbers urdfdom reads; negative ones are read but impossible
    with pytest.raises(ModelFormatError, match=r"sizes must be finite and >= 0|finite decimal"):
        rsrkit.load(folder)


def _chain(n: int, joint: str = "revolute", cycle: bool = False) -> str:
    links = "".join(f'<link name="l{i}"/>' for i in range(n + 1))
    joints = "".join(
        f'<joint name="j{i}" type="{joint}"><parent link="l{i}"/><child link="l{i + 1}"/>'
        '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        for i in range(n)
    )
    if cycle:  # l0 becomes the child of the last link: every link has a parent
        joints += f'<joint name="back" type="fixed"><parent link="l{n}"/><child link="l0"/></joint>'
    return f'<robot name="chain">{links}{joints}</robot>'


def test_a_big_cycle_is_found_and_the_message_is_capped():
    """2 000 links in one cycle (13 s with the old cubic check; linear now)."""
    from rsrkit.core.io.urdf import parse_urdf, tree_problems

    problems = tree_problems(parse_urdf(_chain(2000, cycle=True), "<chain>").robot)
    cycles = [p for p in problems if "cycle" in p]
    assert len(cycles) == 2  # "no root link" and the one cycle, reported once
    assert len(max(cycles, key=len)) < 400 and "2001 links" in max(cycles, key=len)


def test_too_many_links_or_velocities_are_refused_before_pinocchio_allocates(tmp_path):
    from rsrkit.core.io.loader import load_text
    from rsrkit.core.io.sidecar import parse_sidecar

    sidecar = parse_sidecar("closed_loop: []\ntype: []\nname_mot: [j0]\n")
    with pytest.raises(ModelFormatError, match=f"above the limit of {MAX_LINKS}"):
        load_text(_chain(MAX_LINKS + 1, "fixed"), sidecar)
    # 40 floating joints: nv 240 > MAX_NV; Pinocchio's Data would need ~0.9 GB
    floating = _chain(40, "floating").replace("j0", "jx", 1)
    floating = floating.replace("</robot>", "") + (
        '<link name="m"/><joint name="j0" type="revolute"><parent link="l0"/><child link="m"/>'
        '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>'
    )
    with pytest.raises(ModelFormatError, match=f"coordinates, above the limit of {MAX_NV}"):
        load_text(floating, sidecar)


def test_an_oversized_file_is_refused_without_reading_it(tmp_path):
    folder = _folder(tmp_path)
    with open(folder / "robot.yaml", "ab") as f:
        f.truncate(2 * 2**20)
    with pytest.raises(ModelFormatError, match="above the limit"):
        rsrkit.load(folder)


@pytest.mark.parametrize("axis", ["0 0 0", "0 0 1e200", "0 0 1e-200", "nan 0 1", "0 inf 0"])
def test_a_joint_axis_without_a_direction_is_refused_by_name(tmp_path, axis):
    """A revolute's axis of no usable length (zero, or one whose squared length overflows
    or underflows, as Pinocchio normalizes it) is a ModelFormatError naming the joint; a
    1e200 axis was loaded and gave a wrong mobility (3 for 2) with numpy's warnings."""
    folder = tmp_path / "five_bar"
    shutil.copytree(DATA / "robots" / "5bar_linkage_iso3d", folder)
    urdf = folder / "robot.urdf"
    text = urdf.read_text()
    start = text.index('<axis xyz="', text.index('type="revolute"')) + len('<axis xyz="')
    urdf.write_text(text[:start] + axis + text[text.index('"', start) :])
    with pytest.raises(ModelFormatError, match=r"joint '\w+'(: <axis| has an invalid axis)"):
        rsrkit.load(folder)
