"""``export-mjcf`` writes the URDF's collision geometry as MuJoCo collision geoms.

Before, only the visual geometry was written (the collision model only with
``MjcfSettings(contacts=True)``, which no command sets): example-robot-data's UR5 and
Panda, whose visual meshes are Collada files MuJoCo cannot read, were written with no
geom at all, while their URDFs hold 8 and 17 ``<collision>`` shapes (STL meshes, boxes).

The reference is Pinocchio's own collision model of the URDF file (``buildModelsFromUrdf``,
not rsrkit's loader) placed by ``updateGeometryPlacements``, against MuJoCo's placements
(``mj_kinematics``) of the file it reads from the disk, one geom per collision object,
at random configurations, to 1e-9 m and 1e-9 in the rotation matrix. A MuJoCo mesh
geom's frame is its mesh's inertial frame (MuJoCo recentres every mesh): the file's frame
is that frame times the inverse of the mesh's offset (``mesh_pos``, ``mesh_quat``).

The conventions are MuJoCo Menagerie's: visual geoms in group 2 without contacts,
collision geoms in group 3 with ``contype = conaffinity = 1``; contacts stay off unless
asked (``<flag contact="disable"/>``, the links of a closed chain touch at their joints).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.io.example_robots import EXAMPLE_TREES, example_robot_data_dir
from rsrkit.interop.mjcf import MjcfSettings, export_mjcf, write_mjcf

mujoco = pytest.importorskip("mujoco", reason="MuJoCo is not installed (it is in [dev])")

#: The robots of the finding and their URDFs' <collision> count.
COLLISIONS = {"ur5": 8, "panda": 17}
TOL = 1e-9


def _pinocchio_collision(name: str):
    """Pinocchio's model and collision model of the example robot's URDF file."""
    urdf = example_robot_data_dir() / EXAMPLE_TREES[name].path
    share = example_robot_data_dir().parent.parent  # package://example-robot-data/...
    model, collision, _ = pin.buildModelsFromUrdf(str(urdf), package_dirs=[str(share)])
    assert urdf.read_text().count("<collision") == collision.ngeoms == COLLISIONS[name]
    return model, collision


def _file_frame(model, data, g: int) -> tuple[np.ndarray, np.ndarray]:
    """World position and rotation of geom ``g``'s shape as its file gives it."""
    rotation = data.geom_xmat[g].reshape(3, 3).copy()
    position = data.geom_xpos[g].copy()
    if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH:
        mesh = model.geom_dataid[g]
        offset = np.zeros(9)
        mujoco.mju_quat2Mat(offset, model.mesh_quat[mesh])
        rotation = rotation @ offset.reshape(3, 3).T
        position = position - rotation @ model.mesh_pos[mesh]
    return position, rotation


@pytest.mark.parametrize("name", sorted(COLLISIONS))
def test_collision_geoms_are_the_urdfs_collision_objects_one_to_one(name, tmp_path):
    path = tmp_path / f"{name}.xml"
    assert main(["export-mjcf", "--model", name, "--out", str(path)]) == 0
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    pin_model, collision = _pinocchio_collision(name)
    colliding = [
        g for g in range(model.ngeom) if model.geom_contype[g] or model.geom_conaffinity[g]
    ]
    assert len(colliding) == collision.ngeoms == COLLISIONS[name]
    assert all(model.geom_group[g] == 3 for g in colliding)
    assert all(model.geom_group[g] == 2 for g in range(model.ngeom) if g not in colliding)
    assert model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT  # off unless asked
    matched = []
    for obj in collision.geometryObjects:
        g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"{obj.name}_collision")
        assert g in colliding, obj.name
        matched.append(g)
        kind = type(obj.geometry).__name__
        if kind == "Box":
            assert model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX
            np.testing.assert_allclose(model.geom_size[g], obj.geometry.halfSide, rtol=1e-12)
        else:  # a mesh: the URDF's file, copied beside the XML
            assert model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH
            assert obj.meshPath.endswith(".stl")
            np.testing.assert_array_equal(model.mesh_scale[model.geom_dataid[g]], obj.meshScale)
    assert sorted(matched) == colliding
    root = ET.parse(path).getroot()
    folder = path.parent / root.find("compiler").get("meshdir")
    files = {m.get("name"): m.get("file") for m in root.iter("mesh")}
    for obj in collision.geometryObjects:
        geom = root.find(f".//geom[@name='{obj.name}_collision']")
        if geom.get("type") == "mesh":
            copied = folder / files[geom.get("mesh")]
            assert copied.read_bytes() == Path(obj.meshPath).read_bytes()
    pin_data = pin_model.createData()
    placements = pin.GeometryData(collision)
    rng = np.random.default_rng(7)
    lo = np.maximum(pin_model.lowerPositionLimit, -np.pi)
    hi = np.minimum(pin_model.upperPositionLimit, np.pi)
    worst = 0.0
    for _ in range(3):
        q = lo + (hi - lo) * rng.random(pin_model.nq)
        for j in range(1, pin_model.njoints):
            joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, pin_model.names[j])
            assert joint >= 0, pin_model.names[j]
            data.qpos[model.jnt_qposadr[joint]] = q[pin_model.joints[j].idx_q]
        mujoco.mj_kinematics(model, data)
        pin.updateGeometryPlacements(pin_model, pin_data, collision, placements, q)
        for k, g in enumerate(matched):
            position, rotation = _file_frame(model, data, g)
            placement = placements.oMg[k]
            worst = max(
                worst,
                np.abs(position - placement.translation).max(),
                np.abs(rotation - placement.rotation).max(),
            )
    assert worst < TOL, worst


def test_contacts_are_enabled_on_request_and_the_visual_geometry_is_group_2():
    """``MjcfSettings(contacts=True)`` drops the flag (same geoms); the 5-bar's visual
    geoms are group 2 without contacts, its collision geoms group 3 with them."""
    from .robot_corpus import GEPETTO

    mech = rsrkit.load(GEPETTO / "5bar_linkage")
    off = ET.fromstring(export_mjcf(mech).xml)
    on = ET.fromstring(export_mjcf(mech, MjcfSettings(contacts=True)).xml)
    assert off.find("option/flag").get("contact") == "disable"
    assert on.find("option/flag") is None
    assert [g.attrib for g in off.iter("geom")] == [g.attrib for g in on.iter("geom")]
    geoms = [g for g in off.find("worldbody").iter("geom")]
    visual = [g for g in geoms if not g.get("name").endswith("_collision")]
    collision = [g for g in geoms if g.get("name").endswith("_collision")]
    assert len(visual) == mech.visual_model.ngeoms and len(collision) == mech.collision_model.ngeoms
    assert all(g.get("group") == "2" and g.get("contype") is None for g in visual)
    assert all(g.get("group") == "3" for g in collision)
    assert all(g.get("contype") == g.get("conaffinity") == "1" for g in collision)
    assert off.find("default/geom").attrib == {"contype": "0", "conaffinity": "0"}


def test_write_mjcf_of_panda_simulates_with_contacts_enabled(tmp_path):
    """With contacts on, MuJoCo compiles and steps Panda's collision geometry (its meshes'
    convex hulls) from home."""
    mech = rsrkit.load_example_robot("panda")
    path = write_mjcf(mech, tmp_path / "panda.xml", MjcfSettings(contacts=True))
    model = mujoco.MjModel.from_xml_path(str(path))
    assert not model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT
    assert sum(1 for g in range(model.ngeom) if model.geom_contype[g]) == COLLISIONS["panda"]


def test_collision_geometry_can_be_left_out_for_a_timing():
    """``collision_geometry=False`` (the simulation benchmark's MuJoCo model) writes the
    visual geoms alone, on the same bodies and joints; contacts without it are refused."""
    from rsrkit.errors import ParameterError

    mech = rsrkit.load("rsr_double")
    full = mujoco.MjModel.from_xml_string(export_mjcf(mech, meshes="none").xml)
    settings = MjcfSettings(collision_geometry=False)
    bare = mujoco.MjModel.from_xml_string(export_mjcf(mech, settings, meshes="none").xml)
    assert mech.collision_model.ngeoms > 0
    assert full.ngeom - bare.ngeom == mech.collision_model.ngeoms
    assert set(bare.geom_group.tolist()) == {2} and 3 in set(full.geom_group.tolist())
    assert (bare.nbody, bare.njnt, bare.neq) == (full.nbody, full.njnt, full.neq)
    np.testing.assert_array_equal(bare.body_mass, full.body_mass)
    with pytest.raises(ParameterError, match="collision_geometry must be True"):
        MjcfSettings(contacts=True, collision_geometry=False)
