"""The paper's trajectory (eqs. 41-43): the reading, its jumps, and its inputs by IK."""

from __future__ import annotations

import math

import numpy as np
import pytest

import rsrkit
from rsrkit.errors import ParameterError, UnreachableError
from rsrkit.rsr import closed_form
from rsrkit.rsr.trajectory import TrajectoryReading, input_trajectory, sample

DEG = math.pi / 180.0


def p_mm(t):
    """Eq. 41 as printed (0 <= t <= 5), heights in mm."""
    return -0.8 * t**2 + 8 * t + 95


def theta_deg(t):
    """Eq. 42 as printed (5 < t <= 10), tilts in degrees."""
    return -0.32 * t**3 + 7.4 * t**2 - 48 * t + 100


def test_the_literal_reading_follows_eqs_41_42_with_p_and_theta_held():
    reading = TrajectoryReading.literal()
    t = np.array([0.0, 1.3, 2.5, 4.99, 5.0, 5.01, 7.7, 10.0, 12.0, 15.0])
    path = sample(reading, t)
    height = np.where(t <= 5, p_mm(t), p_mm(5.0)) * 1e-3
    tilt = np.where(t <= 5, 0.0, np.where(t <= 10, theta_deg(t), 40.0)) * DEG
    np.testing.assert_allclose(path.z, height, atol=1e-15)
    np.testing.assert_allclose(path.ry, tilt, atol=1e-15)  # about y by default
    np.testing.assert_array_equal(path.rx, 0.0)
    assert p_mm(5.0) == pytest.approx(115.0) and theta_deg(10.0) == pytest.approx(40.0)


def test_the_literal_reading_lists_exactly_the_jumps_of_the_printed_pieces():
    # hand derivatives: theta'(t) = -0.96 t^2 + 14.8 t - 48, theta'' = -1.92 t + 14.8,
    # p'' = -1.6 mm/s^2
    expected = {
        (5.0, "height", 2): (-1.6e-3, 0.0),
        (5.0, "tilt", 0): (0.0, theta_deg(5.0) * DEG),
        (5.0, "tilt", 1): (0.0, (-0.96 * 25 + 14.8 * 5 - 48) * DEG),
        (5.0, "tilt", 2): (0.0, (-1.92 * 5 + 14.8) * DEG),
        (10.0, "tilt", 1): ((-0.96 * 100 + 148 - 48) * DEG, 0.0),
        (10.0, "tilt", 2): ((-1.92 * 10 + 14.8) * DEG, 0.0),
    }
    for tilt_after, extra in (("hold", {}), ("zero", {(10.0, "tilt", 0): (40 * DEG, 0.0)})):
        jumps = TrajectoryReading.literal(tilt_after=tilt_after).discontinuities()
        got = {(d.time, d.quantity, d.order): (d.left, d.right) for d in jumps}
        want = {**expected, **extra}
        assert set(got) == set(want)
        for key, (left, right) in want.items():
            assert got[key] == pytest.approx((left, right), abs=1e-12)
    assert theta_deg(5.0) == pytest.approx(5.0)


def test_the_smoothed_reading_is_c2_and_equals_the_literal_outside_the_blends():
    literal, smooth = TrajectoryReading.literal(), TrajectoryReading.smoothed(blend=0.5)
    assert smooth.discontinuities() == ()
    t = np.linspace(0.0, 15.0, 3001)
    outside = (np.abs(t - 5.0) > 0.25) & (np.abs(t - 10.0) > 0.25)
    a, b = sample(literal, t[outside]), sample(smooth, t[outside])
    np.testing.assert_allclose(b.target, a.target, atol=1e-15)
    # rates and accelerations against central differences of the values (off the blend
    # edges, where the third derivative jumps: C2, not C3)
    h = 1e-5
    tt = np.linspace(0.013, 14.993, 1499)
    plus, minus, mid = sample(smooth, tt + h), sample(smooth, tt - h), sample(smooth, tt)
    np.testing.assert_allclose(mid.rate, (plus.target - minus.target) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(mid.acceleration, (plus.rate - minus.rate) / (2 * h), atol=1e-7)
    # no jump left at the blend edges
    for edge in (4.75, 5.25, 9.75, 10.25):
        left, right = sample(smooth, [edge - 1e-9]), sample(smooth, [edge + 1e-9])
        np.testing.assert_allclose(left.target, right.target, atol=1e-10)
        np.testing.assert_allclose(left.rate, right.rate, atol=1e-8)


def test_the_tilt_direction_and_the_layer_scaling_are_parameters():
    about_x = sample(TrajectoryReading.literal(tilt_azimuth=0.0), [7.0])
    assert about_x.rx[0] == pytest.approx(theta_deg(7.0) * DEG) and about_x.ry[0] == 0.0
    diagonal = sample(TrajectoryReading.literal(tilt_azimuth=math.pi / 4), [7.0])
    assert diagonal.rx[0] == pytest.approx(diagonal.ry[0])
    single = sample(TrajectoryReading.literal(layers=1), [0.0, 8.0])
    assert single.z == pytest.approx([47.5e-3, 57.5e-3])
    assert single.tilt[1] == pytest.approx(0.5 * theta_deg(8.0) * DEG)


@pytest.mark.parametrize(
    "options",
    [{"blend": 0.0}, {"blend": 5.0}, {"blend": -1.0}, {"tilt_after": "back"}, {"duration": 20.0}],
)
def test_bad_readings_are_parameter_errors(options):
    with pytest.raises(ParameterError):
        TrajectoryReading(**options)


def test_sampling_outside_the_trajectory_is_an_error():
    with pytest.raises(ParameterError, match="outside the trajectory"):
        sample(TrajectoryReading.literal(), [16.0])


def test_the_knot_inputs_are_the_closed_form_ik_checked_by_forward_kinematics(double):
    """Every knot takes the closed form's inputs, which forward kinematics closes on the
    target (no Newton step was needed), and the report says so: it had called them
    numerical IK, compared with the closed form they are."""
    from rsrkit.reports import _ik_method

    reading = TrajectoryReading.smoothed()
    inputs = input_trajectory(double, reading, start=4.6, stop=5.6)
    assert inputs.closed_form_deviation < 1e-9
    assert inputs.task_error < 1e-10
    assert not inputs.iterations.any()
    assert _ik_method(inputs) == "by closed-form IK"
    # between the knots: cubic Hermite against the closed form at the same times
    t = np.linspace(4.6, 5.6, 1001)
    path = sample(reading, t)
    exact = closed_form.inverse_kinematics(path.z, path.rx, path.ry, rsrkit.PAPER, layers=2).beta
    assert np.abs(inputs.evaluate(t) - exact).max() < 1e-7
    # input rates against central differences of the closed-form IK
    h = 1e-6
    up, down = sample(reading, t + h), sample(reading, t - h)
    rate = (
        closed_form.inverse_kinematics(up.z, up.rx, up.ry, rsrkit.PAPER, layers=2).beta
        - closed_form.inverse_kinematics(down.z, down.rx, down.ry, rsrkit.PAPER, layers=2).beta
    ) / (2 * h)
    assert np.abs(inputs.evaluate(t, 1) - rate).max() < 1e-5


def test_a_literal_jump_is_a_segment_boundary_not_interpolated(double):
    inputs = input_trajectory(double, TrajectoryReading.literal(), start=4.98, stop=5.02)
    assert len(inputs.segments) == 2
    before, after = inputs.evaluate([5.0]), inputs.evaluate([5.0 + 1e-12])
    l = rsrkit.PAPER.link_length
    # left of the jump: level at 115 mm, every input asin(z / (4 l)) (level-pose height)
    np.testing.assert_allclose(before[0], math.asin(0.115 / (4 * l)), atol=1e-10)
    jump = closed_form.inverse_kinematics(0.115, 0.0, 5 * DEG, rsrkit.PAPER, layers=2).beta[0]
    np.testing.assert_allclose(after[0], jump, atol=1e-9)


def test_an_unreachable_height_names_the_first_unreachable_time(single):
    # 0.7 x 2 x eq. 41 exceeds the single layer's highest level pose 2 l at
    # -0.8 t^2 + 8 t + 95 = 2 l / 0.7 / 1e-3 / 2 x 2 (quadratic formula by hand)
    reading = TrajectoryReading.smoothed(layers=1, height_scale=0.7)
    p_star = 2 * rsrkit.PAPER.link_length / 0.7 * 1e3
    t_star = (8 - math.sqrt(64 - 4 * 0.8 * (p_star - 95))) / 1.6
    with pytest.raises(UnreachableError) as info:
        input_trajectory(single, reading)
    err = info.value
    assert err.time == pytest.approx(t_star, abs=2e-4)
    assert f"t = {err.time:.5f} s" in str(err)
    assert err.legs == (1, 2, 3) and "leg 1 by" in str(err)


def test_a_tilt_past_the_workspace_names_the_first_unreachable_time(double):
    reading = TrajectoryReading.smoothed(tilt_scale=3.0)  # up to 120 deg
    with pytest.raises(UnreachableError) as info:
        input_trajectory(double, reading, start=6.5, stop=8.0)
    err = info.value
    assert 6.5 < err.time < 8.0 and "tilt" in str(err) and err.legs
    # just before it the IK succeeds, at it the leg-by-leg reach test fails
    before = sample(reading, err.time - 2e-4).target[0]
    double.height_tilt_ik(*before)
    at = sample(reading, err.time).target[0]
    with pytest.raises(UnreachableError):
        closed_form.inverse_kinematics(*at, rsrkit.PAPER, layers=2)


def test_paper_eq9_reaches_the_trajectory_only_with_knees_outward():
    mech = rsrkit.build(rsrkit.PAPER_EQ9, layers=2)
    with pytest.raises(UnreachableError, match="legs cross") as info:
        input_trajectory(mech, TrajectoryReading.smoothed(), stop=0.05)
    assert info.value.time == 0.0
    outward = input_trajectory(mech, TrajectoryReading.smoothed(), branch="outward", stop=0.05)
    crossing = math.acos(rsrkit.PAPER_EQ9.base_radius / rsrkit.PAPER_EQ9.link_length)
    assert np.all(outward.beta > math.pi / 2) and np.all(outward.beta > crossing)


def test_a_three_layer_stack_follows_the_scaled_trajectory():
    mech = rsrkit.build(rsrkit.PAPER, layers=3)
    inputs = input_trajectory(mech, TrajectoryReading.smoothed(layers=3), stop=0.05)
    # level start at 1.5 x 95 mm: every input asin(z / (2 N l)), N = 3
    l = rsrkit.PAPER.link_length
    np.testing.assert_allclose(inputs.beta[0], math.asin(0.1425 / (6 * l)), atol=1e-10)


def test_an_uncoupled_stack_has_no_trajectory(double_uncoupled):
    with pytest.raises(ParameterError, match="uncoupled"):
        input_trajectory(double_uncoupled, TrajectoryReading.smoothed(), stop=0.1)
