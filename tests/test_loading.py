"""The loader and registry: our models by name or folder, and robots nobody here wrote."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

import rsrkit
from rsrkit.core.solve.closure import LoopSolver

from .conftest import EXTERNAL_DIR, EXTERNAL_ROBOTS, ROOT


def test_registry_lists_the_three_models():
    assert rsrkit.list_models() == ["rsr_double", "rsr_double_uncoupled", "rsr_single"]
    for name in rsrkit.list_models():
        assert (rsrkit.models_dir() / name / "robot.urdf").is_file()


def test_load_by_name_equals_load_by_folder_and_build():
    by_name = rsrkit.load("rsr_double")
    by_folder = rsrkit.load(ROOT / "urdf" / "rsr_double")
    built = rsrkit.build(rsrkit.PAPER, layers=2, coupled=True)
    for other in (by_folder, built):
        assert list(other.model.names) == list(by_name.model.names)
        np.testing.assert_array_equal(other.q0, by_name.q0)
        assert other.design == by_name.design


@pytest.mark.parametrize("robot", EXTERNAL_ROBOTS)
def test_external_robot_loads_with_meshes_and_closes(robot, external):
    mech = external[robot]
    folder = EXTERNAL_DIR / robot
    spec = yaml.safe_load((folder / "robot.yaml").read_text())
    assert mech.actuation.motors == tuple(spec["name_mot"])
    assert len(mech.closures) == len(spec["closed_loop"])
    kinds = {"3d": "PointAnchorConstraintModel", "6d": "FrameAnchorConstraintModel"}
    for cm, t in zip(mech.constraint_models, spec["type"], strict=True):
        assert cm.shortname() == kinds[t.lower()]
    meshes = [Path(g.meshPath) for g in mech.visual_model.geometryObjects]
    assert meshes and all(p.suffix.lower() == ".stl" and p.is_file() for p in meshes)
    # The home configuration closes every loop, measured on the frames themselves.
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, mech.q0)
    for (a, b), t in zip(spec["closed_loop"], spec["type"], strict=True):
        Ma = data.oMf[mech.model.getFrameId(a)]
        Mb = data.oMf[mech.model.getFrameId(b)]
        assert np.linalg.norm(Ma.translation - Mb.translation) < 1e-9
        if t.lower() == "6d":
            assert np.linalg.norm(pin.log3(Ma.rotation.T @ Mb.rotation)) < 1e-9


def test_loop_residual_matches_frame_distance(single):
    """The constraint residual is the knee distance, checked away from the closed pose."""
    q = single.q0.copy()
    q[single.actuation.idx_q[0]] += 0.2
    data = single.model.createData()
    pin.framesForwardKinematics(single.model, data, q)
    c = single.closures[0]
    gap = (
        data.oMf[single.model.getFrameId(c.frame_b)].translation
        - data.oMf[single.model.getFrameId(c.frame_a)].translation
    )
    residual = single.solver.loop_residual(q)[:3]
    Ra = data.oMf[single.model.getFrameId(c.frame_a)].rotation
    np.testing.assert_allclose(residual, Ra.T @ gap, atol=1e-15)


def test_loop_jacobian_against_finite_differences(double):
    solver = LoopSolver(double.model, double.closures, double.couplings)
    rng = np.random.default_rng(1)
    q = pin.integrate(double.model, double.q0, 0.05 * rng.standard_normal(double.model.nv))
    J = solver.loop_jacobian(q)
    eps = 1e-7
    for k in range(double.model.nv):
        dv = np.zeros(double.model.nv)
        dv[k] = eps
        plus = solver.loop_residual(pin.integrate(double.model, q, dv))
        minus = solver.loop_residual(pin.integrate(double.model, q, -dv))
        np.testing.assert_allclose(J[:, k], (plus - minus) / (2 * eps), atol=1e-7)


@pytest.mark.parametrize("name", ["battobot_6d", "digit_like_2legs"])
def test_replaced_joints_are_named_as_gepettos_loader_names_them(name, tmp_path):
    """A sidecar UJOINT_AB becomes <joint>_A and <joint>_B with A and B its axis letters,
    as in Gepetto's loader (example-parallel-robots' loader_tools) and in the independent
    reference (tests/reference/closure.py); rsrkit wrote the letters A and B themselves,
    so a motor or frame named as their tools name it was not found."""
    import shutil

    from .reference import load_reference

    folder = ROOT / "tests" / "data" / "robots" / name
    assert list(rsrkit.load(folder).model.names) == list(load_reference(folder).model.names)
    if name == "battobot_6d":  # a revolute of a UJOINT as a motor, as Gepetto's tools lock it
        copy = shutil.copytree(folder, tmp_path / name)
        sidecar = yaml.safe_load((copy / "robot.yaml").read_text())
        sidecar["name_mot"] = [*sidecar["name_mot"], "free_knee_left_Y"]
        (copy / "robot.yaml").write_text(yaml.safe_dump(sidecar))
        mech = rsrkit.load(copy)
        assert mech.closed_loop.motors.names[-1] == "free_knee_left_Y"
