"""Closed-loop FK and IK through Pinocchio: claims checked on the model's own frames."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
import rsrkit.rsr.kinematics
from rsrkit.errors import ParameterError, RsrkitError, SingularityError, UnreachableError
from rsrkit.rsr.kinematics import top_task

from .conftest import EXTERNAL_ROBOTS

RNG = np.random.default_rng(20261212)


def _random_inputs(params: rsrkit.LayerParameters, n: int, spread: float = 0.3) -> np.ndarray:
    """Inputs within +-spread rad of home (moderate tilts, away from singularities)."""
    return params.home_input + RNG.uniform(-spread, spread, size=(n, 3))


def _frame_gaps(mech: rsrkit.Mechanism, q: np.ndarray) -> float:
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, q)
    return max(
        np.linalg.norm(
            data.oMf[mech.model.getFrameId(c.frame_a)].translation
            - data.oMf[mech.model.getFrameId(c.frame_b)].translation
        )
        for c in mech.closures
    )


def _knees(mech, q, layer=0):
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, q)
    return np.array(
        [
            data.oMf[mech.model.getFrameId(f"closedloop{3 * layer + i + 1}_A")].translation
            for i in range(3)
        ]
    )


@pytest.fixture(scope="module", params=["paper", "paper_eq9"])
def singles(request):
    return rsrkit.build(rsrkit.preset(request.param), layers=1)


def test_fk_closes_every_knee_in_the_designed_mode(singles):
    for beta in _random_inputs(singles.design.layer, 20):
        sol = singles.forward_kinematics(beta)
        assert sol.converged and sol.residual < 1e-12
        assert _frame_gaps(singles, sol.q) < 1e-12
        assert sol.mode == "designed"
        np.testing.assert_allclose(sol.q[singles.motor_q], beta, atol=0)


def test_the_platform_is_the_mirror_image_of_the_base(singles):
    """O1 = 2 d n and Rot = (I - 2 n n^T) diag(1, 1, -1), n the knee-plane normal."""
    for beta in _random_inputs(singles.design.layer, 10):
        sol = singles.forward_kinematics(beta, tol=1e-14)
        C = _knees(singles, sol.q)
        n = np.cross(C[1] - C[0], C[2] - C[0])
        n /= np.linalg.norm(n)
        n *= np.sign(n[2])
        d = n @ C[0]
        np.testing.assert_allclose(sol.top.translation, 2 * d * n, atol=1e-12)
        mirror = (np.eye(3) - 2 * np.outer(n, n)) @ np.diag([1.0, 1.0, -1.0])
        np.testing.assert_allclose(sol.top.rotation, mirror, atol=1e-11)
        # and the vertical component of the rotation vector is zero (2R1T family)
        assert abs(pin.log3(sol.top.rotation)[2]) < 1e-11


def test_coupled_double_top_is_the_middle_platform_squared(double):
    for beta in _random_inputs(double.design.layer, 10, spread=0.25):
        sol = double.forward_kinematics(beta)
        mid, top = sol.platforms
        assert sol.mode == "designed"
        assert _frame_gaps(double, sol.q) < 1e-12
        composed = mid * mid
        np.testing.assert_allclose(top.translation, composed.translation, atol=1e-12)
        np.testing.assert_allclose(top.rotation, composed.rotation, atol=1e-11)
        # the coupling holds: upper inputs = lower inputs
        np.testing.assert_allclose(sol.q[double.layer_input_q[1]], beta, atol=1e-12)


def test_uncoupled_double_composes_two_single_layers(double_uncoupled, single):
    for beta in _random_inputs(single.design.layer, 6, spread=0.25):
        beta2 = single.design.layer.home_input + RNG.uniform(-0.25, 0.25, 3)
        sol = double_uncoupled.forward_kinematics(beta, beta2)
        lower = single.forward_kinematics(beta).top
        upper = single.forward_kinematics(beta2).top
        expected = lower * upper
        np.testing.assert_allclose(sol.platforms[0].homogeneous, lower.homogeneous, atol=1e-11)
        np.testing.assert_allclose(sol.top.translation, expected.translation, atol=1e-12)
        np.testing.assert_allclose(sol.top.rotation, expected.rotation, atol=1e-11)


def test_far_inputs_still_reach_the_designed_mode(single):
    """Large tilts, where the direct solve from home can slide into the other mode."""
    for beta in ([0.50, 0.99, 0.96], [1.01, 0.47, 0.92], [0.3, 1.4, 0.9]):
        sol = single.forward_kinematics(beta)
        assert sol.mode == "designed" and sol.residual < 1e-12


@pytest.mark.parametrize("branch", ["inward", "outward"])
@pytest.mark.parametrize("name", ["rsr_single", "rsr_double"])
def test_ik_of_fk_returns_the_inputs(name, branch):
    mech = rsrkit.load(name)
    home = mech.design.layer.home_input
    centre = home if branch == "inward" else math.pi - home
    for _ in range(5):
        beta = centre + RNG.uniform(-0.2, 0.2, 3)
        z, rx, ry = top_task(mech, mech.forward_kinematics(beta, tol=1e-15).q)
        ik = mech.height_tilt_ik(z, rx, ry, branch=branch)
        np.testing.assert_allclose(ik.beta, beta, atol=1e-10)
        assert ik.branch == branch
        reached = top_task(mech, ik.q)
        np.testing.assert_allclose(reached, [z, rx, ry], atol=1e-11)


def test_ik_of_a_full_pose_says_when_it_is_off_the_family(single):
    sol = single.forward_kinematics([0.7, 0.8, 0.9])
    ik = rsrkit.rsr.kinematics.pose_ik(single, sol.top)
    np.testing.assert_allclose(ik.beta, [0.7, 0.8, 0.9], atol=1e-10)
    shifted = pin.SE3(sol.top.rotation, sol.top.translation + np.array([0.002, 0.0, 0.0]))
    with pytest.raises(UnreachableError, match="not reachable exactly") as info:
        rsrkit.rsr.kinematics.pose_ik(single, shifted)
    assert info.value.shortfall == pytest.approx(0.002, rel=1e-6)


def test_warm_start_follows_a_smooth_path_in_few_iterations(double):
    t = np.linspace(0.0, 2.0 * math.pi, 400)  # steps of ~3 mrad
    home = double.design.layer.home_input
    path = home + 0.2 * np.stack([np.cos(t), np.cos(t + 2.1), np.cos(t + 4.2)], axis=1)
    sol = double.forward_kinematics(path[0])
    counts = []
    for beta in path[1:]:
        sol = double.forward_kinematics(beta, q0=sol)
        assert sol.mode == "designed" and sol.residual < 1e-12
        counts.append(sol.iterations)
    # the warm start predicts along the tangent and extrapolates the last step's
    # second-order correction: one Newton step per sample after the first two
    assert max(counts) <= 2 and np.mean(counts) <= 1.05


@pytest.mark.parametrize("robot", EXTERNAL_ROBOTS)
def test_fk_of_external_robots(robot, external):
    mech = external[robot]
    beta = mech.q0[mech.motor_q] + 0.02
    sol = mech.forward_kinematics(beta, check_singularity=False)
    assert sol.converged and sol.mode == "unclassified"
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, sol.q)
    for c in mech.closures:
        Ma = data.oMf[mech.model.getFrameId(c.frame_a)]
        Mb = data.oMf[mech.model.getFrameId(c.frame_b)]
        assert np.linalg.norm(Ma.translation - Mb.translation) < 1e-10
        if c.type == "6d":
            assert np.linalg.norm(pin.log3(Ma.rotation.T @ Mb.rotation)) < 1e-10
    np.testing.assert_allclose(sol.q[mech.motor_q], beta, atol=0)


def test_knees_on_the_axis_are_reported_as_singular():
    """paper_eq9 (l > R): all inputs at beta* = acos(R/l) put the three knees together."""
    mech = rsrkit.build(rsrkit.PAPER_EQ9)
    crossing = mech.design.layer.knee_crossing_input
    with pytest.raises(SingularityError, match="legs") as info:
        mech.forward_kinematics([crossing] * 3)
    assert info.value.measure < 1e-6
    assert set(info.value.legs) == {1, 2, 3}


def test_bad_inputs(single, double_uncoupled):
    with pytest.raises(ParameterError, match="3 motors"):
        single.forward_kinematics([0.1, 0.2])
    with pytest.raises(ParameterError, match="give beta2"):
        double_uncoupled.forward_kinematics([0.7, 0.8, 0.9])
    with pytest.raises(ParameterError, match="finite"):
        single.forward_kinematics([0.7, math.nan, 0.8])
    with pytest.raises(ParameterError, match="outside its limits"):
        single.forward_kinematics([0.7, 0.8, 4.0])
    with pytest.raises(ParameterError, match="branch"):
        single.height_tilt_ik(0.05, 0.0, 0.0, branch="sideways")
    with pytest.raises(ParameterError, match="uncoupled"):
        double_uncoupled.height_tilt_ik(0.1, 0.0, 0.0)
    with pytest.raises(UnreachableError, match=r"out of reach.*leg 1 by 0\.21076 m"):
        single.height_tilt_ik(0.5, 0.0, 0.0)  # half a metre: far above 2 l


def test_ik_names_the_leg_whose_input_would_leave_its_limits(single):
    """Outward knees at a large tilt: leg 1 would need beta slightly past pi."""
    z, rx, ry = top_task(single, single.forward_kinematics(np.radians([35, 55, 45])).q)
    with pytest.raises(UnreachableError, match="outside their limits") as info:
        single.height_tilt_ik(z, rx, ry, branch="outward")
    assert info.value.legs == (1,)
    assert 0 < info.value.shortfall < 0.01


def test_with_the_limits_lifted_the_closed_form_ik_answers_past_them():
    """Loaded with respect_limits=False, the same target is reached on the outward
    branch with leg 1 past pi: the answer's FK (plain Pinocchio) meets the target, where
    the IK refused it by the URDF limits the model does not keep."""
    free = rsrkit.load("rsr_single", respect_limits=False)
    z, rx, ry = top_task(free, free.forward_kinematics(np.radians([35, 55, 45])).q)
    answer = free.height_tilt_ik(z, rx, ry, branch="outward")
    assert answer.branch == "outward"
    assert np.angle(np.exp(1j * answer.beta[0])) < 0.0 or answer.beta[0] > np.pi  # past pi
    np.testing.assert_allclose(top_task(free, answer.q), [z, rx, ry], atol=1e-12)
    assert free.closed_loop.solver.max_error(answer.q) < 1e-12


def test_a_target_met_only_off_the_asked_branch_is_refused_for_that_cause():
    """Unequal radii (the numerical IK): a target whose legs are outward, inward, outward
    cannot be met with every leg outward; the refusal names the branch the path leaves
    and has no task shortfall to report (it said "task error 1.67e-15" as the cause)."""
    import dataclasses

    mech = rsrkit.build(dataclasses.replace(rsrkit.PAPER, platform_radius=0.035))
    z, rx, ry = top_task(mech, mech.forward_kinematics([2.53645, 1.27496, 2.17266]).q)
    with pytest.raises(
        UnreachableError, match=r"leaves that branch at .* \(legs outward, inward"
    ) as info:
        mech.height_tilt_ik(z, rx, ry, branch="outward")
    assert info.value.shortfall == math.inf


def test_stack_forward_kinematics_takes_the_mechanism_options():
    """Stack.forward_kinematics names Mechanism.forward_kinematics's keyword options one by
    one (and passes them on): the two lists, their defaults and their order must agree, and
    each option must reach the solve (a bad value of each is refused by its name)."""
    import inspect

    def keywords(f):
        return [
            (p.name, p.default)
            for p in inspect.signature(f).parameters.values()
            if p.kind is p.KEYWORD_ONLY
        ]

    stack, mechanism = rsrkit.Stack.forward_kinematics, rsrkit.Mechanism.forward_kinematics
    assert keywords(stack) == keywords(mechanism)
    mech = rsrkit.load("rsr_single")
    home = mech.motor_values(mech.q0)
    bad = {
        "frames": (["no_such_frame"], "no frame 'no_such_frame'"),
        "mode": ("no_such_mode", "mode 'no_such_mode'"),
        "tol": (-1.0, "tolerance"),
        "max_iter": (0, "max_iter"),
    }
    for name, (value, message) in bad.items():
        with pytest.raises(RsrkitError, match=message):
            mech.forward_kinematics(home, **{name: value})
    start = mech.forward_kinematics(home + 0.05)
    warm = mech.forward_kinematics(home + 0.06, q0=start, predict=False)
    assert warm.last_step is not None  # a warm start's answer (a cold one has none) ...
    assert warm.iterations >= 1  # ... that Newton closed, not the closed form
    flat = np.zeros(3)  # the level singularity: refused unless asked not to check
    with pytest.raises(SingularityError):
        mech.forward_kinematics(flat)
    assert not mech.forward_kinematics(flat, raise_on_failure=False).converged
    assert mech.forward_kinematics(flat, check_singularity=False).converged
