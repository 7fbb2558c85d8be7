"""Finite screws (eqs. 1-7) against pin.SE3, and the finite motion of the three stacks.

References: displacements built as products of pin.SE3 (translate to the axis, rotate,
translate back, slide), pin.SE3 composition for eq. 4, numpy cross products for eq. 5,
and the closed-form knee planes (tests/mirror_geometry.py) for the mirror-mode motion.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from rsrkit import ParameterError, SingularityError
from rsrkit.rsr.finite_screws import (
    FiniteScrew,
    displacement,
    finite_motion,
    finite_screw,
    finite_screw_vector,
    screw_from_vector,
    screw_product,
    triangle_product,
)

from . import mirror_geometry as mg
from .test_branches import configurations

RNG = np.random.default_rng(3)


def _screw_motion(s, r, theta, t) -> pin.SE3:
    """Rotate by theta about the line (r, s) and slide t along it, by SE3 products."""
    to_axis = pin.SE3(np.eye(3), np.asarray(r, float))
    rotate = pin.SE3(pin.exp3(theta * np.asarray(s, float)), np.zeros(3))
    slide = pin.SE3(np.eye(3), t * np.asarray(s, float))
    return slide * to_axis * rotate * to_axis.inverse()


def _random_displacement(max_angle=2.0) -> pin.SE3:
    w = RNG.normal(size=3)
    w *= RNG.uniform(0.05, max_angle) / np.linalg.norm(w)
    return pin.SE3(pin.exp3(w), RNG.uniform(-0.1, 0.1, size=3))


def test_finite_screw_recovers_axis_point_angle_and_translation():
    for _ in range(20):
        s = RNG.normal(size=3)
        s /= np.linalg.norm(s)
        r = RNG.uniform(-0.1, 0.1, size=3)
        r -= s * (s @ r)  # the axis point closest to the origin
        theta, t = RNG.uniform(0.01, 3.0), RNG.uniform(-0.05, 0.05)
        f = finite_screw(_screw_motion(s, r, theta, t))
        np.testing.assert_allclose(f.axis, s, atol=1e-12)
        np.testing.assert_allclose(f.point, r, atol=1e-12)
        assert f.angle == pytest.approx(theta, abs=1e-12)
        assert f.translation == pytest.approx(t, abs=1e-12)
        np.testing.assert_allclose(
            f.vector(),
            np.r_[2 * math.tan(theta / 2) * s, 2 * math.tan(theta / 2) * np.cross(r, s) + t * s],
            atol=1e-12,
        )


def test_finite_screw_vector_round_trips_through_se3():
    for _ in range(50):
        M = _random_displacement(3.0)
        back = displacement(finite_screw_vector(M))
        np.testing.assert_allclose(back.homogeneous, M.homogeneous, atol=1e-12)


def test_screw_product_is_eq5():
    for _ in range(10):
        s2, s1 = RNG.normal(size=6), RNG.normal(size=6)
        a2, m2, a1, m1 = s2[:3], s2[3:], s1[:3], s1[3:]
        expected = np.r_[np.cross(a2, a1), np.cross(a2, m1) + np.cross(m2, a1)]
        np.testing.assert_allclose(screw_product(s2, s1), expected, atol=1e-14)


def test_triangle_product_is_se3_composition_s1_first():
    """Eq. 4 gives the finite screw of M2 * M1 (S_f1 first, both in the fixed frame)."""
    checked = 0
    for _ in range(300):
        M1, M2 = _random_displacement(), _random_displacement()
        if np.linalg.norm(pin.log3((M2 * M1).rotation)) > 2.5:
            continue  # keep 2 tan(theta/2) of order 1 so that 1e-12 is meaningful
        S12 = triangle_product(finite_screw_vector(M1), finite_screw_vector(M2))
        np.testing.assert_allclose(S12, finite_screw_vector(M2 * M1), atol=1e-12)
        checked += 1
        if checked < 20:
            assert np.abs(S12 - finite_screw_vector(M1 * M2)).max() > 1e-6  # order matters
    assert checked > 100


def test_pure_translations_and_half_turns():
    M = pin.SE3(np.eye(3), np.array([0.01, -0.02, 0.03]))
    np.testing.assert_allclose(finite_screw_vector(M), [0, 0, 0, 0.01, -0.02, 0.03], atol=1e-15)
    assert math.isinf(finite_screw(M).pitch)
    quarter = pin.SE3(pin.exp3(np.array([0.0, 0.0, math.pi / 2])), np.zeros(3))
    with pytest.raises(SingularityError, match="half-turn"):
        triangle_product(finite_screw_vector(quarter), finite_screw_vector(quarter))
    half = finite_screw(quarter * quarter)
    assert half.angle == pytest.approx(math.pi)
    with pytest.raises(SingularityError, match="half-turn"):
        half.vector()
    # Pure translation composed with a rotation about an axis it is perpendicular to.
    t = finite_screw_vector(pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.02])))
    r = finite_screw_vector(_screw_motion([1, 0, 0], [0, 0, 0], 0.5, 0.0))
    np.testing.assert_allclose(
        triangle_product(t, r), finite_screw_vector(displacement(r) * displacement(t)), atol=1e-14
    )


def test_bad_vectors():
    with pytest.raises(ParameterError, match="6-vector"):
        screw_from_vector([1, 2, 3])
    assert isinstance(screw_from_vector(np.zeros(6)), FiniteScrew)


def _mirror_screw(k: mg.KneePlane, multiple: int):
    """Rotation about the line where the knee plane meets z = 0, by multiple * phi."""
    n = k.normal
    axis = np.cross([0, 0, 1], n)
    axis /= np.linalg.norm(axis)
    nh = n * [1, 1, 0]
    point = k.offset * nh / (nh @ nh)  # on z = 0, on the plane, closest to the origin
    return axis, point, multiple * k.tilt


def test_single_and_coupled_double_turn_about_the_knee_planes_trace_on_the_base(single, double):
    """From the base frame the top platform of the single layer is turned by 2 phi about
    the line K n {z = 0} (K the knee plane, phi its tilt): the product of the reflections
    in z = 0 and in K. The coupled double repeats the same displacement: 4 phi."""
    p = single.design.layer
    for mech, multiple in ((single, 2), (double, 4)):
        for layers, q in configurations(mech, 3, seed=21):
            k = mg.knee_plane(p.base_radius, p.link_length, layers[0])
            axis, point, angle = _mirror_screw(k, multiple)
            f = finite_screw(mech.platform_poses(q)[-1])
            np.testing.assert_allclose(f.axis, axis, atol=1e-10)  # z x n: docs/mechanisms.md
            np.testing.assert_allclose(f.point, point, atol=1e-10)
            assert f.angle == pytest.approx(angle, abs=1e-10)
            assert abs(f.translation) < 1e-11


def test_uncoupled_double_turns_about_the_common_line_of_two_planes(double_uncoupled):
    """As maps of R^3, T_top = T1 T2 = M_K1 M_0 M_K2 M_0 = M_K1 M_K2*, with K2 layer 2's
    knee plane in its own base coordinates and K2* = M_0(K2) its reflection through
    z = 0 (conjugating a reflection reflects its plane): a pure rotation about the
    common line of K1 and K2*, by twice their angle."""
    mech = double_uncoupled
    p = mech.design.layer
    R, l = p.base_radius, p.link_length
    for layers, q in configurations(mech, 3, seed=22):
        k1, k2 = mg.knee_plane(R, l, layers[0]), mg.knee_plane(R, l, layers[1])
        k2_star = mg.KneePlane(k2.normal * [1, 1, -1], k2.offset)
        p0, d = mg.reflection_line(k1, k2_star)
        angle = 2 * math.acos(abs(k1.normal @ k2_star.normal))  # alpha <= pi / 2
        f = finite_screw(mech.platform_poses(q)[-1])
        assert abs(f.translation) < 1e-11  # pitch 0
        assert np.linalg.norm(np.cross(f.axis, d)) < 1e-9
        assert np.linalg.norm(np.cross(f.point - p0, d)) < 1e-9
        assert f.angle == pytest.approx(angle, abs=1e-9)  # 2 alpha <= pi: theta itself
        assert abs(f.axis[2]) > 1e-3  # not horizontal in general


def test_finite_motion_sets_of_the_three_stacks(single, double, double_uncoupled):
    p = single.design.layer
    h0 = 2 * p.link_length * math.sin(p.home_input)
    for mech, dimension, home_plane in (
        (single, 3, h0 / 2),
        (double, 3, h0),
        (double_uncoupled, 5, None),
    ):
        base = finite_motion(mech, samples=4, reference="base")
        home = finite_motion(mech, samples=4, reference="home")
        assert base.dimension == home.dimension == dimension
        assert base.max_abs_pitch < 1e-9
        if home_plane is None:
            assert home.max_abs_pitch > 1e-3 and base.max_axis_vertical > 1e-3
            assert "general directions" in base.statement
        else:
            assert base.max_axis_vertical < 1e-9 and home.max_abs_pitch < 1e-9
            np.testing.assert_allclose(base.axis_heights, 0.0, atol=1e-10)
            np.testing.assert_allclose(home.axis_heights, home_plane, atol=1e-10)
            assert "pure rotations" in home.statement
    with pytest.raises(ParameterError, match="reference"):
        finite_motion(single, reference="world")
