"""The MJCF export read back by a second parser: Pinocchio's MJCF loader with constraints.

The reference is the URDF model rsrkit loads: Pinocchio's MJCF parser builds its own
tree, masses and knee constraints from the exported file, and at the same joint values
every body must sit where the URDF model puts it, every loop must join the same points,
and every closed configuration rsrkit's FK finds must close the MJCF's loops.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.interop.mjcf import MjcfSettings, mjcf_tree, mjcf_xml, motor_joints, write_mjcf

CASES = {
    "single": rsrkit.StackDesign(rsrkit.PAPER, 1),
    "double": rsrkit.StackDesign(rsrkit.PAPER, 2, coupled=True),
    "double-uncoupled": rsrkit.StackDesign(rsrkit.PAPER, 2, coupled=False),
    "stack3": rsrkit.StackDesign(rsrkit.PAPER, 3, coupled=True),
    "double-eq9": rsrkit.StackDesign(rsrkit.PAPER_EQ9, 2, coupled=True),
}


def _mechanism(design: rsrkit.StackDesign) -> rsrkit.Mechanism:
    return rsrkit.build(design.layer, layers=design.layers, coupled=design.coupled)


def _configuration_for(pin_model: pin.Model, mech: rsrkit.Mechanism, q: np.ndarray) -> np.ndarray:
    """Map rsrkit's q onto the MJCF model's joints by name.

    Pinocchio's MJCF parser turns a platform's three slides + ball into one composite
    joint ``Composite_<platform_joint>_x`` (q = x, y, z, quaternion x y z w), which is
    exactly the URDF's free-flyer q.
    """
    out = pin.neutral(pin_model)
    for j in range(1, pin_model.njoints):
        name = pin_model.names[j]
        source = name.removeprefix("Composite_").removesuffix("_x")
        joint = pin_model.joints[j]
        src = mech.model.joints[mech.model.getJointId(source)]
        assert src.nq == joint.nq, name
        out[joint.idx_q : joint.idx_q + joint.nq] = q[src.idx_q : src.idx_q + src.nq]
    return out


@dataclass(frozen=True)
class Exported:
    """A design, rsrkit's model of it, and what Pinocchio's MJCF loader reads."""

    design: rsrkit.StackDesign
    mech: rsrkit.Mechanism
    model: pin.Model
    points: list  # PointAnchorConstraintModel per <connect>
    frames: list  # FrameAnchorConstraintModel per <weld>


@pytest.fixture(scope="module", params=sorted(CASES))
def exported(request, tmp_path_factory) -> Exported:
    design = CASES[request.param]
    path = write_mjcf(design, tmp_path_factory.mktemp("mjcf") / f"{request.param}.xml")
    model, points, frames = pin.buildModelAndConstraintsFromMJCF(str(path))
    return Exported(design, _mechanism(design), model, list(points), list(frames))


def test_same_joints_bodies_and_mass_as_the_urdf(exported):
    mech, model = exported.mech, exported.model
    one_dof = {n for n, j in zip(mech.model.names, mech.model.joints, strict=True) if j.nq == 1}
    mjcf_one_dof = {n for n, j in zip(model.names, model.joints, strict=True) if j.nq == 1}
    assert mjcf_one_dof == one_dof
    assert model.nq == mech.model.nq and model.nv == mech.model.nv
    floating = {n for n, j in zip(mech.model.names, mech.model.joints, strict=True) if j.nq == 7}
    assert {n for n in model.names if n.startswith("Composite_")} == {
        f"Composite_{n}_x" for n in floating
    }
    total = sum(i.mass for i in model.inertias)
    assert total == pytest.approx(sum(i.mass for i in mech.model.inertias), rel=1e-14)


def test_bodies_and_inertias_sit_where_the_urdf_puts_them(exported):
    """At random joint values (loops open), each body frame and each body's spatial
    inertia in the world agree between the URDF model and the MJCF model."""
    mech, model = exported.mech, exported.model
    data, ref = model.createData(), mech.model.createData()
    rng = np.random.default_rng(7)
    for _ in range(3):
        q = pin.integrate(mech.model, mech.q0, 0.3 * rng.standard_normal(mech.model.nv))
        pin.framesForwardKinematics(mech.model, ref, q)
        pin.framesForwardKinematics(model, data, _configuration_for(model, mech, q))
        bodies = [f.name for f in mech.model.frames if f.type == pin.FrameType.BODY]
        for name in bodies:
            if not model.existFrame(name, pin.FrameType.BODY):
                continue  # URDF-only frame links (closedloop*) are sites in the MJCF
            a = ref.oMf[mech.model.getFrameId(name, pin.FrameType.BODY)]
            b = data.oMf[model.getFrameId(name, pin.FrameType.BODY)]
            assert np.linalg.norm(pin.log6(a.actInv(b))) < 1e-12, name
        for j_ref in range(1, mech.model.njoints):
            name = mech.model.names[j_ref]
            j = model.getJointId(name) if model.existJointName(name) else None
            if j is None:
                continue
            world_ref = ref.oMi[j_ref].act(mech.model.inertias[j_ref])
            world = data.oMi[j].act(model.inertias[j])
            assert world.mass == pytest.approx(world_ref.mass, rel=1e-12)
            np.testing.assert_allclose(world.lever, world_ref.lever, atol=1e-13)
            np.testing.assert_allclose(world.inertia, world_ref.inertia, atol=1e-15)


def _world_anchors(model, data, cm) -> tuple[np.ndarray, np.ndarray]:
    return (
        data.oMi[cm.joint1_id].act(cm.joint1_placement).translation,
        data.oMi[cm.joint2_id].act(cm.joint2_placement).translation,
    )


def test_knee_constraints_join_the_same_points_as_ours(exported):
    """Same number of loops, one point anchor per knee joining the same two joints, and
    at open configurations the same world anchor points as rsrkit's loop frames."""
    mech, model, points = exported.mech, exported.model, exported.points
    assert len(exported.frames) == 0
    assert len(points) == len(mech.closures) == 3 * exported.design.layers
    ours = {(mech.model.names[c.joint_a], mech.model.names[c.joint_b]): c for c in mech.closures}
    theirs = {(model.names[cm.joint1_id], model.names[cm.joint2_id]): cm for cm in points}
    assert set(theirs) == set(ours)
    data, ref = model.createData(), mech.model.createData()
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = pin.integrate(mech.model, mech.q0, 0.3 * rng.standard_normal(mech.model.nv))
        pin.framesForwardKinematics(mech.model, ref, q)
        pin.forwardKinematics(model, data, _configuration_for(model, mech, q))
        for key, c in ours.items():
            a, b = _world_anchors(model, data, theirs[key])
            np.testing.assert_allclose(
                a, ref.oMf[mech.model.getFrameId(c.frame_a)].translation, atol=1e-13
            )
            np.testing.assert_allclose(
                b, ref.oMf[mech.model.getFrameId(c.frame_b)].translation, atol=1e-13
            )


@pytest.mark.parametrize("beta_deg", [(45, 45, 45), (40, 50, 45), (30, 60, 52)])
def test_rsrkit_fk_closes_the_mjcf_loops(exported, beta_deg):
    """Pinocchio's own constraint residual, on the MJCF-built model, vanishes at the
    configuration rsrkit's FK returns (it is far from zero before the solve)."""
    mech, model, points = exported.mech, exported.model, exported.points
    home = exported.design.layer.home_input
    offsets = np.radians(beta_deg) - np.radians(45.0)
    beta = np.resize(home + offsets, len(mech.actuation.motors))
    fk = mech.forward_kinematics(beta)
    data = model.createData()
    cms = [pin.ConstraintModel(cm) for cm in points]
    cds = [cm.createData() for cm in cms]

    def worst(q_mjcf):
        pin.forwardKinematics(model, data, q_mjcf)
        gaps = []
        for cm, cd in zip(cms, cds, strict=True):
            cm.calc(model, data, cd)
            gaps.append(np.linalg.norm(cd.extract().constraint_position_error))
        return max(gaps)

    assert worst(_configuration_for(model, mech, fk.q)) < 1e-12
    if np.any(offsets):
        opened = fk.q.copy()
        opened[mech.motor_q] = mech.q0[mech.motor_q]
        assert worst(_configuration_for(model, mech, opened)) > 1e-4


def test_xml_structure_names_the_urdf_parts():
    design = CASES["double"]
    mech = _mechanism(design)
    root = mjcf_tree(design).getroot()
    connects = root.findall("./equality/connect")
    urdf_parent = {
        j.get("name"): j.find("parent").get("link")
        for j in ET.fromstring(mech.urdf_xml).iter("joint")
    }
    assert [(c.get("body1"), c.get("body2")) for c in connects] == [
        (urdf_parent[f"{c.frame_a}_fixed"], urdf_parent[f"{c.frame_b}_fixed"])
        for c in mech.closures
    ]
    for c in connects:
        np.testing.assert_allclose(
            [float(v) for v in c.get("anchor").split()], [-design.layer.link_length, 0, 0]
        )
    joints = root.findall("./equality/joint")
    assert [(j.get("joint1"), j.get("joint2")) for j in joints] == [
        (c.follower, c.leader) for c in mech.couplings
    ]
    # MuJoCo: joint1 - y0 = a0 + a1 (joint2 - x0); the URDF mimic multiplier is a1.
    for j, c in zip(joints, mech.couplings, strict=True):
        a0, a1, *rest = (float(v) for v in j.get("polycoef").split())
        assert (a0, a1, rest) == (0.0, c.multiplier, [0.0, 0.0, 0.0])
    actuated = [a.get("joint") for a in root.findall("./actuator/position")]
    assert tuple(actuated) == mech.actuation.motors == motor_joints(design)
    hinges = {j.get("name"): float(j.get("ref")) for j in root.iter("joint") if j.get("ref")}
    for name, ref in hinges.items():
        joint = mech.model.joints[mech.model.getJointId(name)]
        assert ref == pytest.approx(mech.q0[joint.idx_q], abs=1e-12), name


def test_gravity_setting_and_bad_settings():
    assert 'gravity="0 0 0"' in mjcf_xml(CASES["single"], MjcfSettings(gravity=False))
    assert 'gravity="0 0 -9.81"' in mjcf_xml(CASES["single"])
    with pytest.raises(rsrkit.ParameterError, match="twice the timestep"):
        MjcfSettings(timestep=0.01, equality_solref=(0.01, 1.0))
    with pytest.raises(rsrkit.ParameterError, match="servo_kp"):
        MjcfSettings(servo_kp=float("nan"))
    with pytest.raises(rsrkit.ParameterError, match="StackDesign"):
        mjcf_xml("rsr_single")  # type: ignore[arg-type]


def test_cli_writes_the_same_file_as_the_api(tmp_path, capsys):
    out = tmp_path / "sub" / "double.xml"
    assert main(["export-mjcf", "--mechanism", "double", "--out", str(out)]) == 0
    assert out.read_text() == mjcf_xml(CASES["double"])
    assert capsys.readouterr().out.strip() == str(out)
    stack = tmp_path / "s3.xml"
    args = ["export-mjcf", "--layers", "3", "--uncoupled", "--preset", "paper_eq9"]
    assert main([*args, "--out", str(stack), "--no-gravity"]) == 0
    design = rsrkit.StackDesign(rsrkit.PAPER_EQ9, 3, coupled=False)
    assert stack.read_text() == mjcf_xml(design, MjcfSettings(gravity=False))
    dims = ["--base-radius", "0.05", "--link-length", "0.07"]
    assert main(["export-mjcf", *dims, "--out", str(tmp_path / "c.xml")]) == 0
    root = ET.parse(tmp_path / "c.xml").getroot()
    assert root.find("./equality/connect").get("anchor").startswith("-0.07 ")


def test_cli_errors_are_one_line(tmp_path, capsys):
    assert main(["export-mjcf", "--layers", "0", "--out", str(tmp_path / "x.xml")]) == 2
    assert "--layers 0 is outside [1, 16]" in capsys.readouterr().err  # rsrkit.limits.MAX_LAYERS
    blocked = tmp_path / "file"
    blocked.write_text("")
    assert main(["export-mjcf", "--out", str(blocked / "x.xml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "cannot write" in err
    assert not (tmp_path / "x.xml").exists()
