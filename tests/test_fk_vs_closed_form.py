"""Pinocchio's closure solve against the paper's closed form (errata fixed).

Two independent computations of the same poses: the numerical one knows only the URDF
tree and the knee constraints, the closed form only the paper's eqs. 9-40.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.errors import UnreachableError
from rsrkit.rsr import closed_form
from rsrkit.rsr.kinematics import top_task

RNG = np.random.default_rng(7)


def _inputs(params: rsrkit.LayerParameters, n: int) -> np.ndarray:
    """Random inputs over a wide valid box: knees neither crossed nor near a singularity.

    paper: beta in [0.35, 1.35] rad (tilts up to about 60 deg); paper_eq9 (l > R): beta
    from 0.25 rad above the knee-crossing angle beta* = acos(R/l) to 1.55 rad.
    """
    lo = 0.35 if params.knee_crossing_input is None else params.knee_crossing_input + 0.25
    return RNG.uniform(lo, 1.35 if params.knee_crossing_input is None else 1.55, (n, 3))


def _assert_same_pose(numerical: pin.SE3, position: np.ndarray, rotation: np.ndarray):
    np.testing.assert_allclose(numerical.translation, position, atol=1e-9, rtol=0)
    angle = np.linalg.norm(pin.log3(rotation.T @ numerical.rotation))
    assert angle < 1e-9


@pytest.mark.parametrize("preset", ["paper", "paper_eq9"])
@pytest.mark.parametrize(("layers", "coupled"), [(1, True), (2, True), (2, False)])
def test_numerical_fk_equals_the_closed_form(preset, layers, coupled):
    params = rsrkit.preset(preset)
    mech = rsrkit.build(params, layers=layers, coupled=coupled)
    n = 12
    beta = _inputs(params, n)
    if coupled:
        expected = closed_form.stack_poses(beta, params, layers=layers)
        motors = beta
    else:
        beta2 = _inputs(params, n)
        expected = closed_form.stack_poses(np.stack([beta, beta2]), params, layers=2, coupled=False)
        motors = np.hstack([beta, beta2])
    for k in range(n):
        sol = mech.forward_kinematics(motors[k])
        assert sol.mode == "designed" and sol.residual < 1e-12
        for layer, numerical in enumerate(sol.platforms):
            world = expected.platforms[layer]
            _assert_same_pose(numerical, world.position[k], world.rotation[k])


@pytest.mark.parametrize("branch", ["inward", "outward"])
@pytest.mark.parametrize("layers", [1, 2])
def test_numerical_ik_equals_the_closed_form_ik(layers, branch):
    params = rsrkit.PAPER
    mech = rsrkit.build(params, layers=layers)
    centre = params.home_input if branch == "inward" else np.pi - params.home_input
    for beta in centre + RNG.uniform(-0.25, 0.25, (4, 3)):
        z, rx, ry = top_task(mech, mech.forward_kinematics(beta, tol=1e-15).q)
        numerical = mech.height_tilt_ik(z, rx, ry, branch=branch)
        exact = closed_form.inverse_kinematics(z, rx, ry, params, layers=layers, branch=branch)
        np.testing.assert_allclose(numerical.beta, exact.beta[0], atol=1e-10)


def test_unreachable_ik_names_the_leg_and_the_shortfall():
    """A level target above the reach of the legs: every leg misses by z/2 - l."""
    mech = rsrkit.build(rsrkit.PAPER)
    z = 0.1  # the platform's highest level pose is at 2 l = 0.07848 m
    with pytest.raises(UnreachableError) as info:
        mech.height_tilt_ik(z, 0.0, 0.0)
    assert set(info.value.legs) == {1, 2, 3}
    assert info.value.shortfall == pytest.approx(z / 2 - rsrkit.PAPER.link_length, rel=1e-9)
