"""One rank tolerance for the whole DOF report (review of e418a80): ``mobility`` raised its
rank tolerance to the model's closure tolerance, but the platform's twist system, the
parasitic motion and the singularity measures it reports ranked at 1e-9 regardless, the
report did not say which tolerance it used, and a smaller ``tol`` asked for was raised
without a word. Now every rank goes through ``rank_tolerance`` (the caller's tol, default
1e-9, raised to the closure tolerance), the report records it and warns when it raised a
``tol`` given. The references are MuJoCo's own equality Jacobian (ToddlerBot), the hand
count of a four-bar, and plain numpy SVD counts of the Jacobians."""

from __future__ import annotations

import json

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.analysis.mobility import (
    mobility,
    parasitic_motion,
    platform_twist_system,
    rank_tolerance,
)
from rsrkit.core.analysis.singularity import singularity_measures
from rsrkit.errors import ParameterError
from rsrkit.reports import dof_report

from .test_cad_rounding import four_bar_folder
from .test_cad_tolerance import TODDLERBOT


def _count(a: np.ndarray, tol: float) -> int:
    """Plain numpy: singular values above tol times max(1, the largest)."""
    s = np.linalg.svd(a, compute_uv=False)
    return int(np.count_nonzero(s > tol * max(1.0, s[0]))) if s.size else 0


def _null(a: np.ndarray, tol: float) -> np.ndarray:
    _, s, vt = np.linalg.svd(a, full_matrices=True)
    return vt[int(np.count_nonzero(s > tol * max(1.0, s[0]))) :].T


def _world_jacobian(cl, q: np.ndarray, frame: str) -> np.ndarray:
    """Plain Pinocchio: the frame's 6 x nv Jacobian, world frame."""
    data = cl.model.createData()
    pin.computeJointJacobians(cl.model, data, q)
    pin.updateFramePlacements(cl.model, data)
    fid = cl.model.getFrameId(frame)
    return np.asarray(pin.getFrameJacobian(cl.model, data, fid, pin.WORLD)).reshape(6, -1)


# -- ToddlerBot: loaded at 1e-6, a 5.7e-9 singular value from its printed digits ---------
@pytest.fixture(scope="module")
def toddlerbot():
    pytest.importorskip("mujoco")
    if not TODDLERBOT.is_file():
        pytest.skip(f"{TODDLERBOT} is not in this checkout")
    return rsrkit.load(TODDLERBOT).closed_loop


@pytest.fixture(scope="module")
def toddlerbot_report(toddlerbot):
    return mobility(toddlerbot, toddlerbot.q0)


def _mujoco_equality_singular_values() -> np.ndarray:
    """MuJoCo's analytic equality rows (4 connects, 9 gears) at qpos0, relative to the
    largest singular value: no rsrkit, no Pinocchio."""
    import mujoco

    m = mujoco.MjModel.from_xml_path(str(TODDLERBOT))
    m.opt.jacobian = mujoco.mjtJacobian.mjJAC_DENSE
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    rows = np.flatnonzero(d.efc_type[: d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
    jac = np.array(d.efc_J[: d.nefc * m.nv]).reshape(d.nefc, m.nv)[rows]
    s = np.linalg.svd(jac, compute_uv=False)
    return s / s[0]


def test_toddlerbot_report_records_the_closure_tolerance(toddlerbot, toddlerbot_report):
    r = toddlerbot_report
    assert toddlerbot.tolerance == pytest.approx(1e-6)
    assert r.rank_tolerance == toddlerbot.tolerance == rank_tolerance(toddlerbot)
    assert r.as_dict()["rank_tolerance"] == toddlerbot.tolerance
    assert "rank 12 (relative tolerance 1e-06)" in dof_report(r)
    assert r.warnings == ()  # the default tol raised is no news


def test_toddlerbot_singularity_ranks_use_the_same_tolerance(toddlerbot, toddlerbot_report):
    """MuJoCo's equality Jacobian has rank 12 at the closure tolerance (its 13th-15th
    singular values, 4e-8..9e-9 of the largest, are the printed digits' gaps, counted at
    1e-9); so has rsrkit's, whose 13th is 5.7e-9. The constraint measure's generic rank
    was 13, so its sigma_r was that 5.7e-9 of the scale and the report called home a
    constraint singularity."""
    rel = _mujoco_equality_singular_values()
    assert np.count_nonzero(rel > 1e-9) > 12
    assert np.count_nonzero(rel > toddlerbot.tolerance) == 12
    J = toddlerbot.solver.constraint_jacobian(toddlerbot.q0)
    assert (_count(J, 1e-9), _count(J, toddlerbot.tolerance)) == (13, 12)
    r = toddlerbot_report
    assert r.constraint_rank == 12
    assert r.singularity.constraint.expected_rank == 12
    assert r.singularity.constraint.ratio > 1e-3 and r.singularity.types == ()
    alone = singularity_measures(toddlerbot, toddlerbot.q0)
    assert alone.constraint.expected_rank == 12 and alone.types == ()


def test_toddlerbot_twist_system_and_parasitic_motion_agree_with_the_report(
    toddlerbot, toddlerbot_report
):
    r, q = toddlerbot_report, toddlerbot.q0
    assert platform_twist_system(toddlerbot, q).size == r.platform_dof == 6  # free base
    p = parasitic_motion(toddlerbot, q)
    assert np.array_equal(p.translation, r.parasitic.translation)
    assert np.array_equal(p.rotation, r.parasitic.rotation) and p.rate == r.parasitic.rate


def test_toddlerbot_a_smaller_tol_is_raised_with_a_warning(toddlerbot, toddlerbot_report):
    r = mobility(toddlerbot, toddlerbot.q0, tol=1e-12)
    assert r.rank_tolerance == toddlerbot.tolerance
    assert (r.mobility, r.constraint_rank) == (38, 12)  # as the default, MuJoCo's count
    assert len(r.warnings) == 1
    line = r.warnings[0]
    assert "rank tolerance 1e-12 asked for" in line
    assert "closure tolerance 1e-06" in line and "the ranks use 1e-06" in line
    assert "\n" not in line
    looser = mobility(toddlerbot, toddlerbot.q0, tol=1e-5)
    assert looser.rank_tolerance == 1e-5 and looser.warnings == ()


def test_toddlerbot_dof_json_carries_the_tolerance(capsys):
    pytest.importorskip("mujoco")
    if not TODDLERBOT.is_file():
        pytest.skip(f"{TODDLERBOT} is not in this checkout")
    assert main(["dof", "--model", str(TODDLERBOT), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["rank_tolerance"] == 1e-6 and d["constraint_rank"] == 12
    assert d["mobility"] == 38 and d["singular"] == [] and d["warnings"] == []


# -- a CAD-rounded four-bar loaded at 1e-4: the tolerance decides its mobility ------------
@pytest.fixture(scope="module")
def four_bar(tmp_path_factory):
    return rsrkit.load(four_bar_folder(tmp_path_factory), tolerance=1e-4)


def test_four_bar_twist_system_is_the_reports(four_bar):
    """A four-bar moves (hand count 1). At 1e-4 the rank drops the 4e-6 tilt of the
    coupler axis; the twist system alone ranked at 1e-9 and found the crank locked."""
    cl, q = four_bar.closed_loop, four_bar.q0
    J = cl.solver.constraint_jacobian(q)
    assert cl.model.nv - _count(J, 1e-9) == 0 and cl.model.nv - _count(J, 1e-4) == 1
    r = mobility(cl, q)
    assert r.rank_tolerance == 1e-4
    assert (r.mobility, r.platform_dof, r.motion_type) == (1, 1, "1R0T")
    Je = _world_jacobian(cl, q, r.platform.name)
    assert _count(Je @ _null(J, 1e-4), 1e-4) == 1
    assert platform_twist_system(cl, q).size == r.platform_dof == 1
    assert r.singularity.constraint.expected_rank == _count(J, 1e-4) == 2
    # three revolutes about z span {wz, vx, vy}, the ball of the 3d loop adds wx, wy: the
    # loop's order is 5 and sum f - sum lambda = 3 + 3 - 5 = 1 (6 and 0 at 1e-9)
    assert r.grubler.loop_orders == (5,) and r.grubler.order_count == r.mobility


def test_four_bar_free_rotation_is_not_parasitic(four_bar):
    """Turn the crank (the platform) by 0.1 rad: that is its free motion, nothing of it
    parasitic; ranked at 1e-9 all of the 0.1 rad was."""
    cl = four_bar.closed_loop
    motors = four_bar.motor_values(four_bar.q0) + 0.1
    q = four_bar.forward_kinematics(motors, check_singularity=False).q
    r = mobility(cl, q)
    data = cl.model.createData()
    poses = []
    for x in (cl.q0, q):
        pin.framesForwardKinematics(cl.model, data, x)
        poses.append(data.oMf[r.platform.frame_id].rotation.copy())
    turned = float(np.linalg.norm(pin.log3(poses[1] @ poses[0].T)))
    assert turned == pytest.approx(0.1, abs=1e-9)
    for p in (r.parasitic, parasitic_motion(cl, q)):
        assert float(np.linalg.norm(p.rotation)) < 1e-9 * turned
        assert float(np.linalg.norm(p.translation)) < 1e-12


# -- the default tolerance: nothing changes -------------------------------------------------
@pytest.fixture(scope="module")
def single():
    return rsrkit.load("rsr_single")


def test_a_model_at_the_default_tolerance_ranks_at_1e_9(single):
    cl = single.closed_loop
    assert cl.tolerance == pytest.approx(1e-11)
    q = single.forward_kinematics(single.motor_values(single.q0) + 0.05).q
    r = mobility(cl, q)
    assert r.rank_tolerance == rank_tolerance(cl) == 1e-9 and r.warnings == ()
    J = cl.solver.constraint_jacobian(q)
    assert r.constraint_rank == _count(J, 1e-9) == 9
    assert r.mobility == cl.model.nv - _count(J, 1e-9) == 3
    Je = _world_jacobian(cl, q, r.platform.name)
    assert r.platform_dof == _count(Je @ _null(J, 1e-9), 1e-9) == 3
    assert platform_twist_system(cl, q).size == 3 and r.motion_type == "2R1T"
    assert r.singularity.constraint.expected_rank == 9
    asked = mobility(cl, q, tol=1e-10)
    assert asked.rank_tolerance == 1e-10 and asked.warnings == ()
    assert (asked.constraint_rank, asked.platform_dof) == (9, 3)


def test_below_the_default_closure_tolerance_also_warns(single):
    r = mobility(single.closed_loop, None, tol=1e-12)
    assert r.rank_tolerance == pytest.approx(1e-11) and r.mobility == 3
    assert len(r.warnings) == 1 and "rank tolerance 1e-12 asked for" in r.warnings[0]


@pytest.mark.parametrize("tol", [0.0, -1e-9, float("nan"), 0.5])
def test_the_tolerance_is_checked_once_for_all(single, tol):
    for call in (
        lambda: rank_tolerance(single, tol),
        lambda: mobility(single, None, None, tol),
        lambda: parasitic_motion(single, single.q0, None, None, tol),
        lambda: singularity_measures(single, single.q0, tol=tol),
    ):
        with pytest.raises(ParameterError, match="rank tolerance"):
            call()
