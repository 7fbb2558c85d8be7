"""The built-in sweep closes the loops along a smooth closed path, in the designed
mode: every platform pose matches the mirror construction computed from the inputs."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.errors import ConvergenceError, ParameterError
from rsrkit.rsr.platform_pose import platform_pose_series, tilt_azimuth
from rsrkit.rsr.sweep import (
    SWEEP_HEAVE,
    SWEEP_TILT,
    closed_configuration,
    closed_configurations,
    sweep_input_values,
    sweep_inputs,
)

from .mirror_geometry import layer_pose, stack_top_pose

FRAMES = 25


def _dimensions(mech):
    p = mech.design.layer
    return p.base_radius, p.link_length


@pytest.mark.parametrize("name", ["single", "double", "double_uncoupled"])
def test_sweep_poses_match_the_mirror_construction(name, request):
    mech = request.getfixturevalue(name)
    inputs = sweep_input_values(mech, frames=FRAMES)
    configurations = sweep_inputs(mech, frames=FRAMES)
    R, l = _dimensions(mech)
    for beta, q in zip(inputs, configurations, strict=True):
        assert mech.loop_residual(q) < 1e-10
        np.testing.assert_allclose(q[list(mech.actuation.idx_q)], beta, atol=1e-12)
        layer_inputs = [beta[:3]] * len(mech.layers) if len(beta) == 3 else [beta[:3], beta[3:]]
        expected = stack_top_pose(R, l, layer_inputs)
        np.testing.assert_allclose(mech.platform_poses(q)[-1].homogeneous, expected, atol=1e-9)
        bottom = mech.platform_poses(q)[0].homogeneous
        np.testing.assert_allclose(bottom, layer_pose(R, l, beta[:3]), atol=1e-9)


def test_sweep_is_a_closed_path_around_home_with_the_stated_amplitudes(single):
    inputs = sweep_input_values(single, frames=FRAMES)
    home = single.design.layer.home_input
    np.testing.assert_allclose(inputs[0], inputs[-1], atol=1e-15)
    s = np.linspace(0.0, 2.0 * math.pi, FRAMES)
    # beta_1 = home + tilt cos(s) + heave sin(2 s): leg 1 sits at azimuth 0.
    np.testing.assert_allclose(
        inputs[:, 0], home + SWEEP_TILT * np.cos(s) + SWEEP_HEAVE * np.sin(2 * s), atol=1e-15
    )
    # The three legs are a third of a turn apart.
    np.testing.assert_allclose(
        inputs[:, 1], home + SWEEP_TILT * np.cos(s - 2 * math.pi / 3) + SWEEP_HEAVE * np.sin(2 * s)
    )


def test_closed_configuration_away_from_home_matches_the_mirror_construction(double):
    beta = np.radians([52.0, 38.0, 47.0])
    q = closed_configuration(double, beta)
    R, l = _dimensions(double)
    np.testing.assert_allclose(
        double.platform_poses(q)[-1].homogeneous, stack_top_pose(R, l, [beta, beta]), atol=1e-9
    )


def test_inputs_out_of_reach_are_reported_with_their_sample():
    # Small platform, short links: with equal inputs the platform stays level, and a leg
    # closes only if the knee's radius R - l cos(b) is within l of the platform radius.
    params = rsrkit.LayerParameters(
        base_radius=0.045,
        link_length=0.015,
        platform_radius=0.02,
        knee_radius=0.003,
        link_radius=0.002,
    )
    mech = rsrkit.build(params)
    reachable, unreachable = math.radians(45.0), math.radians(60.0)
    for b, ok in ((reachable, True), (unreachable, False)):
        gap = abs(params.base_radius - params.link_length * math.cos(b) - params.platform_radius)
        assert (gap <= params.link_length) == ok
    with pytest.raises(ConvergenceError, match=r"sample 1 .*60\.0, 60\.0, 60\.0"):
        closed_configurations(mech, np.array([np.full(3, reachable), np.full(3, unreachable)]))


def test_bad_inputs_name_the_valid_shape(single, double_uncoupled):
    with pytest.raises(ParameterError, match=r"6 motors"):
        double_uncoupled.inputs([0.7, 0.7, 0.7])
    with pytest.raises(ParameterError, match="finite"):
        single.inputs([0.7, float("nan"), 0.7])
    with pytest.raises(ParameterError, match="3 columns"):
        closed_configurations(single, np.zeros((2, 4)))
    with pytest.raises(ParameterError, match="frames must be an integer >= 2"):
        sweep_input_values(single, frames=1)
    np.testing.assert_array_equal(
        double_uncoupled.inputs([0.1, 0.2, 0.3], [0.4, 0.5, 0.6]),
        [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
    )


def test_tilt_and_azimuth_invert_the_papers_rotation():
    for theta, delta in [(0.3, 0.0), (0.7, 2.0), (1.2, -2.5), (0.05, math.pi / 2)]:
        axis = np.array([-math.sin(delta), math.cos(delta), 0.0])
        pose = pin.SE3(pin.AngleAxis(theta, axis).toRotationMatrix(), np.zeros(3))
        assert tilt_azimuth(pose) == pytest.approx((theta, delta))
    assert tilt_azimuth(pin.SE3.Identity()) == (0.0, 0.0)


def test_pose_series_of_the_double_layer_doubles_the_tilt(double):
    # T_top = T_mid T_mid in the designed mode (docs/mechanisms.md): the top platform
    # tilts twice as much as the intermediate one, toward the same azimuth.
    series = platform_pose_series(double, sweep_inputs(double, frames=FRAMES))
    mid, top = series
    np.testing.assert_allclose(top.tilt, 2.0 * mid.tilt, atol=1e-9)
    np.testing.assert_allclose(np.cos(top.azimuth - mid.azimuth), 1.0, atol=1e-9)
    assert mid.platform == "l1_platform" and top.platform == "l2_platform"
