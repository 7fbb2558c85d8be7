"""The generated models: counts, closure at home, inertia, and the files under urdf/."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

import rsrkit
from rsrkit.core.io.urdf import tree_problems
from rsrkit.rsr.generator import generate
from rsrkit.rsr.layout import LEG_AZIMUTHS
from rsrkit.rsr.registry import MODELS

from .conftest import ROOT
from .file_numbers import value_changes


@pytest.mark.parametrize(
    ("name", "nq", "nv", "rows", "motors", "couplings"),
    [
        ("rsr_single", 13, 12, 9, 3, 0),
        ("rsr_double", 26, 24, 18, 3, 3),
        ("rsr_double_uncoupled", 26, 24, 18, 6, 0),
    ],
)
def test_counts(name, nq, nv, rows, motors, couplings):
    mech = rsrkit.load(name)
    assert (mech.model.nq, mech.model.nv) == (nq, nv)
    assert mech.loop_rows == rows
    assert len(mech.actuation.motors) == motors
    assert len(mech.couplings) == couplings
    assert all(c.type == "3d" for c in mech.closures)
    assert all(cm.shortname() == "PointAnchorConstraintModel" for cm in mech.constraint_models)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_home_closes_the_knees(name):
    """At home every knee frame pair coincides, measured on frame placements directly."""
    mech = rsrkit.load(name)
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, mech.q0)
    for c in mech.closures:
        a = data.oMf[mech.model.getFrameId(c.frame_a)].translation
        b = data.oMf[mech.model.getFrameId(c.frame_b)].translation
        assert np.linalg.norm(a - b) < 1e-12
    assert mech.loop_residual(mech.q0) < 1e-12


def test_home_is_the_level_pose_of_the_paper(single):
    """Knee i at C_i = (R - l cos b) u_i + l sin b z (eq. 9-11), platform at 2 l sin b."""
    p = rsrkit.PAPER
    data = single.model.createData()
    pin.framesForwardKinematics(single.model, data, single.q0)
    b = p.home_input
    for i, a in enumerate(LEG_AZIMUTHS):
        u = np.array([math.cos(a), math.sin(a), 0.0])
        expected = (p.base_radius - p.link_length * math.cos(b)) * u + np.array(
            [0, 0, p.link_length * math.sin(b)]
        )
        got = data.oMf[single.model.getFrameId(f"closedloop{i + 1}_A")].translation
        np.testing.assert_allclose(got, expected, atol=1e-15)
    (platform,) = single.platform_poses(single.q0)
    np.testing.assert_allclose(platform.translation, [0, 0, 2 * p.link_length * math.sin(b)])
    np.testing.assert_allclose(platform.rotation, np.eye(3), atol=1e-15)


def test_coupling_matches_the_mimic_tags(double):
    assert {(c.follower, c.leader, c.multiplier, c.offset) for c in double.couplings} == {
        (f"l2_input_{i}", f"l1_passive_{i}", -1.0, 0.0) for i in (1, 2, 3)
    }


@pytest.mark.parametrize("name", sorted(MODELS))
def test_committed_files_are_fresh(name):
    """urdf/<name>/ is byte for byte what the generator writes now; a difference is first
    reported value by value (which number moved, by how much)."""
    g = generate(MODELS[name])
    folder = ROOT / "urdf" / name
    urdf = (folder / "robot.urdf").read_text(encoding="utf-8")
    sidecar = (folder / "robot.yaml").read_text(encoding="utf-8")
    assert value_changes(urdf, g.urdf_xml) == []
    assert value_changes(sidecar, g.sidecar.to_yaml(), kind="yaml") == []
    assert urdf == g.urdf_xml
    assert sidecar == g.sidecar.to_yaml()


def test_generator_is_deterministic():
    design = rsrkit.StackDesign(rsrkit.PAPER_EQ9, layers=3)
    a, b = generate(design), generate(design)
    assert a.urdf_xml == b.urdf_xml
    assert a.sidecar.to_yaml() == b.sidecar.to_yaml()


@pytest.mark.parametrize("name", sorted(MODELS))
def test_urdf_round_trip_through_both_parsers(name):
    """yourdfpy and urdfdom (Pinocchio, mimic=True) read the same joints, limits, mimics."""
    path = ROOT / "urdf" / name / "robot.urdf"
    robot = yourdfpy.URDF.load(str(path), build_scene_graph=False, load_meshes=False).robot
    assert tree_problems(robot) == []
    model = pin.buildModelFromUrdf(str(path), True)
    moving = {j.name: j for j in robot.joints if j.type != "fixed"}
    assert set(moving) == set(model.names[1:])
    for jname, j in moving.items():
        jm = model.joints[model.getJointId(jname)]
        if j.mimic is not None:
            mimic = jm.extract()
            assert mimic.shortname() == "JointModelMimic"
            assert mimic.scaling == j.mimic.multiplier == -1.0
            assert mimic.offset == j.mimic.offset == 0.0
            continue
        if j.type == "revolute":
            assert jm.shortname() == "JointModelRY"
            assert model.lowerPositionLimit[jm.idx_q] == j.limit.lower
            assert model.upperPositionLimit[jm.idx_q] == j.limit.upper
            assert model.effortLimit[jm.idx_v] == j.limit.effort
            assert model.velocityLimit[jm.idx_v] == j.limit.velocity
        else:
            assert j.type == "floating" and jm.shortname() == "JointModelFreeFlyer"
    n_mimic = sum(j.mimic is not None for j in robot.joints)
    assert n_mimic == len(rsrkit.load(name).couplings)


def test_inertia_of_the_lower_link_from_its_primitives(single):
    """Mass and centre of mass of a lower link against hand formulas (rod, hub, knee)."""
    p = rsrkit.PAPER
    rho, r, l = p.density, p.link_radius, p.link_length
    m_rod = rho * math.pi * r**2 * l
    m_hub = rho * math.pi * (1.6 * r) ** 2 * (4.0 * r)
    m_knee = rho * 4.0 / 3.0 * math.pi * p.knee_radius**3
    mass = m_rod + m_hub + m_knee
    com_x = (m_rod * (-l / 2) + m_knee * (-l)) / mass
    inertia = single.model.inertias[single.model.getJointId("l1_input_1")]
    assert inertia.mass == pytest.approx(mass, rel=1e-12)
    np.testing.assert_allclose(inertia.lever, [com_x, 0, 0], atol=1e-15)
    # Rod about its own centre, moved to the COM: the inertia about y (perpendicular).
    i_rod_y = m_rod * (3 * r**2 + l**2) / 12 + m_rod * (-l / 2 - com_x) ** 2
    i_hub_y = m_hub * (1.6 * r) ** 2 / 2 + m_hub * com_x**2
    i_knee_y = 2 / 5 * m_knee * p.knee_radius**2 + m_knee * (-l - com_x) ** 2
    assert inertia.inertia[1, 1] == pytest.approx(i_rod_y + i_hub_y + i_knee_y, rel=1e-12)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_every_body_has_a_physical_inertia(name):
    model = rsrkit.load(name).model
    for jid in range(1, model.njoints):
        inertia = model.inertias[jid]
        eig = np.linalg.eigvalsh(inertia.inertia)
        assert inertia.mass > 0 and eig.min() > 0
        # principal moments obey the triangle inequality of a real body
        assert eig[0] + eig[1] >= eig[2] * (1 - 1e-12)


def test_colours_differ_per_layer(double):
    colours = {}
    for g in double.visual_model.geometryObjects:
        layer = g.name[:2]
        colours.setdefault(layer, set()).add(tuple(np.round(g.meshColor, 4)))
    assert len(colours["l1"] & colours["l2"]) == 0
    assert len(colours["ba"]) == 1


def test_n_layer_stack_counts():
    for layers, coupled in ((3, True), (3, False), (4, True)):
        mech = rsrkit.build(rsrkit.PAPER, layers=layers, coupled=coupled)
        assert mech.model.nv == 12 * layers
        assert mech.loop_rows == 9 * layers
        assert len(mech.actuation.motors) == (3 if coupled else 3 * layers)
        assert len(mech.couplings) == (3 * (layers - 1) if coupled else 0)
        assert mech.loop_residual(mech.q0) < 1e-12
