"""CAD rounding and mobility: a planar four-bar written the way a CAD export writes it
(rpy 1.57075 for pi / 2, 4.6e-5 rad off), so that its coupler axis tilts by 4.6e-5 rad
from the crank and rocker axes. The exact rank then counts the out-of-plane row of its
point closure (mobility 0: locked), the rank within the stated tolerance does not
(mobility 1, the hand count of a four-bar); the report says both and warns, and an
independent numpy SVD of plain Pinocchio's frame Jacobians gives the same ranks."""

from __future__ import annotations

import json

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit._canonical import canonical_json
from rsrkit.core.analysis.mobility import NEAR_RANK_TOL, near_mobility
from rsrkit.reports import dof_report

HALF_PI_CAD = "1.57075"


def _link(name: str) -> str:
    return (
        f'<link name="{name}"><inertial><mass value="0.1"/><origin xyz="0 0 0"/>'
        '<inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>'
    )


def _joint(name, parent, child, xyz, rpy, axis, kind="revolute") -> str:
    limit = (
        '<limit lower="-6.3" upper="6.3" effort="1" velocity="1"/>' if kind == "revolute" else ""
    )
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>{limit}</joint>'
    )


def four_bar_urdf() -> str:
    """Crank 0.1 m and rocker 0.2 m pivoted 0.25 m apart, coupler 0.2 m, in the plane
    normal to the world z axis. The crank and the rocker joints turn their frames by
    +pi/2 about x and give the axis as y (z in the world); the coupler joint turns back by
    -pi/2 and gives z: every angle written 1.57075."""
    a = HALF_PI_CAD
    parts = [_link(n) for n in ("base", "crank", "coupler", "rocker", "tip_c", "tip_r")]
    parts += [
        _joint("crank_joint", "base", "crank", "0 0 0", f"{a} 0 0", "0 1 0"),
        _joint("coupler_joint", "crank", "coupler", "0.1 0 0", f"-{a} 0 0", "0 0 1"),
        _joint("rocker_joint", "base", "rocker", "0.25 0 0", f"{a} 0 0", "0 1 0"),
        _joint("tip_c_joint", "coupler", "tip_c", "0.2 0 0", "0 0 0", "0 0 1", "fixed"),
        _joint("tip_r_joint", "rocker", "tip_r", "0.2 0 0", "0 0 0", "0 0 1", "fixed"),
    ]
    return '<?xml version="1.0"?><robot name="four_bar_cad">' + "".join(parts) + "</robot>"


@pytest.fixture(scope="module")
def four_bar(tmp_path_factory):
    return four_bar_folder(tmp_path_factory)


def four_bar_folder(tmp_path_factory):
    """The CAD-rounded four-bar's model folder, written under a fresh temporary folder."""
    folder = tmp_path_factory.mktemp("cad") / "four_bar_cad"
    folder.mkdir()
    (folder / "robot.urdf").write_text(four_bar_urdf())
    (folder / "robot.yaml").write_text(
        "closed_loop: [[tip_c, tip_r]]\ntype: [3d]\nname_mot: [crank_joint]\n"
        # where the loader's search from neutral closes it (given: a quicker load)
        "rsrkit:\n  home: {crank_joint: 2.278381, coupler_joint: -3.141593, "
        "rocker_joint: 3.531353}\n"
    )
    return folder


def _svd_rank(folder, q: np.ndarray, tol: float) -> int:
    """Plain Pinocchio: the point closure's world Jacobian, ranked by numpy's SVD."""
    model = pin.buildModelFromUrdf(str(folder / "robot.urdf"))
    data = model.createData()
    pin.computeJointJacobians(model, data, q)
    pin.framesForwardKinematics(model, data, q)
    rows = []
    for name in ("tip_c", "tip_r"):
        fid = model.getFrameId(name)
        rows.append(pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)[:3])
    s = np.linalg.svd(rows[0] - rows[1], compute_uv=False)
    return int(np.count_nonzero(s > tol * max(1.0, s[0])))


def test_exact_and_tolerance_mobility_differ_and_the_report_warns(four_bar):
    mech = rsrkit.load(four_bar)
    r = mech.dof()
    nv = mech.model.nv
    assert nv == 3
    assert r.mobility == nv - _svd_rank(four_bar, r.q, 1e-9) == 0  # exact: locked
    near = r.near
    assert near.tolerance == NEAR_RANK_TOL
    assert near.mobility == nv - _svd_rank(four_bar, r.q, NEAR_RANK_TOL) == 1  # a four-bar
    assert len(near.singular_values) == 1 and 1e-9 < near.singular_values[0] < NEAR_RANK_TOL
    assert near.directions[0]  # the joints of the near-admissible motion, named
    assert len(r.warnings) == 1 and "mobility 0 exactly, 1 within" in r.warnings[0]
    assert "WARNING: mobility 0 exactly, 1 within" in dof_report(r)
    d = json.loads(canonical_json(r.as_dict()))  # what dof --json prints
    assert d["mobility"] == 0 and d["mobility_within_tolerance"]["mobility"] == 1
    assert d["warnings"] == list(r.warnings)


def test_the_closure_tolerance_reaches_the_rank_decision(four_bar):
    """load(tolerance=) (the command line's --tolerance) sets the tolerance of the rank
    decision when looser than NEAR_RANK_TOL."""
    for tol, expected in ((1e-3, 1e-3), (1e-6, NEAR_RANK_TOL)):
        cl = rsrkit.load(four_bar, tolerance=tol).closed_loop
        near = near_mobility(cl, cl.solver.constraint_jacobian(cl.q0))
        assert near.tolerance == expected and near.mobility == 1


def test_the_exact_model_has_no_warning(tmp_path, four_bar):
    folder = tmp_path / "four_bar"
    folder.mkdir()
    text = four_bar_urdf().replace(HALF_PI_CAD, repr(np.pi / 2))
    (folder / "robot.urdf").write_text(text)
    (folder / "robot.yaml").write_text((four_bar / "robot.yaml").read_text())
    r = rsrkit.load(folder).dof()
    assert r.mobility == r.near.mobility == 1 and r.warnings == ()
    assert r.mobility == 3 - _svd_rank(folder, r.q, 1e-9)
