"""Our model folders read the way Gepetto's loader reads the extended-URDF format.

Gepetto's ``example_parallel_robots.loader_tools.completeRobotLoader`` (Batto, De
Matteis, Mansard) builds the tree with Pinocchio's URDF parser (``mimic=False``), reads
``robot.yaml`` and makes, for each ``closed_loop`` pair and its ``type``, a legacy
``pin.RigidConstraintModel`` (CONTACT_3D for '3d'/'3D', CONTACT_6D otherwise) between
the two frames' parent joints at the frames' placements, in the LOCAL reference
frame; the motors are the ``name_mot`` joints. That reading is reproduced here
independently of rsrkit's loader (plain Pinocchio and PyYAML) and compared with what
rsrkit builds. Their own package cannot be imported on Pinocchio 4.1 from PyPI (see
docs/comparison.md); the last test uses it when it can.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import yaml

import rsrkit

from .conftest import ROOT

FOLDERS = ("rsr_single", "rsr_double", "rsr_double_uncoupled")
INPUTS = np.radians([40.0, 50.0, 45.0, 47.0, 43.0, 52.0])


def _gepetto_reading(folder):
    """(model, constraint models, motor q indices) the way completeRobotLoader reads."""
    model = pin.buildModelFromUrdf(str(folder / "robot.urdf"))
    spec = yaml.safe_load((folder / "robot.yaml").read_text())
    constraints = []
    for (name1, name2), kind in zip(spec["closed_loop"], spec["type"], strict=True):
        f1 = model.frames[model.getFrameId(name1)]
        f2 = model.frames[model.getFrameId(name2)]
        contact = pin.ContactType.CONTACT_3D if kind in ("3D", "3d") else pin.ContactType.CONTACT_6D
        cm = pin.RigidConstraintModel(
            contact,
            model,
            f1.parentJoint,
            f1.placement,
            f2.parentJoint,
            f2.placement,
            pin.ReferenceFrame.LOCAL,
        )
        cm.name = f"{name1}C{name2}"
        constraints.append(cm)
    motors = [model.joints[model.getJointId(n)].idx_q for n in spec["name_mot"]]
    return model, constraints, np.array(motors)


def _their_residual(model, data, constraints, q) -> float:
    """Largest |oMc1.translation - oMc2.translation| (their constraintResidual3d)."""
    pin.forwardKinematics(model, data, q)
    gaps = []
    for cm in constraints:
        c1 = data.oMi[cm.joint1_id] * cm.joint1_placement
        c2 = data.oMi[cm.joint2_id] * cm.joint2_placement
        gaps.append(np.linalg.norm(c1.translation - c2.translation))
    return max(gaps)


@pytest.fixture(scope="module", params=FOLDERS)
def both(request):
    folder = ROOT / "urdf" / request.param
    return rsrkit.load(folder), _gepetto_reading(folder)


def _their_constraint_jacobian(model, constraints, q) -> np.ndarray:
    """The stacked Jacobian of their legacy RigidConstraintModels at q."""
    data = model.createData()
    pin.computeJointJacobians(model, data, q)
    datas = [cm.createData() for cm in constraints]
    for cm, cd in zip(constraints, datas, strict=True):
        cm.calc(model, data, cd)
    return np.vstack(
        [
            pin.getConstraintJacobian(model, data, cm, cd)
            for cm, cd in zip(constraints, datas, strict=True)
        ]
    )


def test_same_tree_loops_and_motors(both):
    mech, (model, constraints, motors) = both
    assert list(model.names) == list(mech.model.names)
    assert (model.nq, model.nv) == (mech.model.nq, mech.model.nv)
    assert len(constraints) == len(mech.closures)
    for cm, c in zip(constraints, mech.closures, strict=True):
        assert cm.type == pin.ContactType.CONTACT_3D and c.type == "3d"
        assert (cm.joint1_id, cm.joint2_id) == (c.joint_a, c.joint_b)
        assert cm.joint1_placement.isApprox(c.placement_a, 1e-15)
        assert cm.joint2_placement.isApprox(c.placement_b, 1e-15)
    np.testing.assert_array_equal(motors, mech.actuation.idx_q)
    # completeRobotLoader's simplifyModel turns runs of three revolutes whose first two
    # bodies weigh < 1e-5 kg into a spherical joint; ours all weigh grams, so their
    # loader keeps the tree as read.
    assert min(i.mass for i in model.inertias[1:]) > 1e-3


def test_rsrkit_fk_closes_their_constraints(both):
    mech, (model, constraints, _motors) = both
    data = model.createData()
    beta = INPUTS[: len(mech.actuation.motors)]
    fk = mech.forward_kinematics(beta)
    assert _their_residual(model, data, constraints, fk.q) < 1e-12
    opened = fk.q.copy()
    opened[mech.motor_q] = mech.q0[mech.motor_q]
    assert _their_residual(model, data, constraints, opened) > 1e-4


def test_their_constraint_jacobian_annihilates_our_closed_loop_tangent(both):
    """The legacy RigidConstraintModel Jacobian (a different constraint class from the
    PointAnchorConstraintModel rsrkit uses) has the same rank, and rsrkit's closed-loop
    tangent dq/dbeta lies in its null space."""
    mech, (model, constraints, _motors) = both
    fk = mech.forward_kinematics(INPUTS[: len(mech.actuation.motors)])
    J = _their_constraint_jacobian(model, constraints, fk.q)
    ours = mech.solver.loop_jacobian(fk.q)
    assert np.linalg.matrix_rank(J, tol=1e-9) == np.linalg.matrix_rank(ours, tol=1e-9)
    assert np.abs(J @ fk.tangent).max() < 1e-10
    # and a direction that opens a knee is not in it
    assert np.abs(J[:, mech.motor_v[0]]).max() > 1e-3


def test_their_reading_sees_no_coupling():
    """The double layer's coupling lives in a URDF <mimic>; a mimic=False reading (theirs)
    keeps the follower as a free joint, so their model of rsr_double has the mobility of
    the uncoupled stack (6) with only 3 motors named."""
    mech = rsrkit.load("rsr_double")
    model, constraints, motors = _gepetto_reading(ROOT / "urdf" / "rsr_double")
    fk = mech.forward_kinematics(INPUTS[:3])
    J = _their_constraint_jacobian(model, constraints, fk.q)
    s = np.linalg.svd(J, compute_uv=False)
    mobility_theirs = model.nv - int((s > 1e-9 * s[0]).sum())
    s = np.linalg.svd(mech.solver.constraint_jacobian(fk.q), compute_uv=False)
    mobility_ours = mech.model.nv - int((s > 1e-9 * s[0]).sum())
    assert (mobility_theirs, mobility_ours, motors.size) == (6, 3, 3)


def _toolbox():
    try:
        import toolbox_parallel_robots
    except ImportError as exc:  # casadi / pinocchio.casadi / qpsolvers, see docs/comparison.md
        pytest.skip(f"toolbox-parallel-robots is not importable here: {exc}")
    return toolbox_parallel_robots


def test_toolbox_reads_our_actuation_and_residuals(both):
    tpr = _toolbox()
    mech, (model, constraints, _motors) = both
    actuation = tpr.ActuationModel(model, list(mech.actuation.motors))
    np.testing.assert_array_equal(actuation.mot_ids_q, np.sort(mech.actuation.idx_q))
    data = model.createData()
    fk = mech.forward_kinematics(INPUTS[: len(mech.actuation.motors)])
    datas = [cm.createData() for cm in constraints]
    residual = tpr.constraintsResidual(model, data, constraints, datas, fk.q)
    assert np.abs(residual).max() < 1e-12
