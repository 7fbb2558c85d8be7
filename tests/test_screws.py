"""Screws on Pinocchio's spatial algebra: orderings, reciprocity, systems, joint twists.

References: the textbook Plücker formulas (direction; r x direction) written with
numpy cross products, the classical reciprocal product s1.s02 + s2.s01, and the joint
axes of the 3-RSR from rsrkit.rsr.layout (A_i = R u_i, axis t_i).
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from rsrkit import ParameterError
from rsrkit.core.analysis.screws import (
    ScrewSystem,
    couple_wrench,
    force_wrench,
    joint_twists,
    plucker_to_twist,
    reciprocal_product,
    rotation_twist,
    screw_geometry,
    screw_twist,
    spherical_twists,
    translation_twist,
    twist_to_plucker,
    wrench_to_plucker,
)
from rsrkit.rsr.layout import radial, tangent

RNG = np.random.default_rng(7)


def _unit(v):
    return v / np.linalg.norm(v)


def _random_line():
    return _unit(RNG.normal(size=3)), RNG.uniform(-0.1, 0.1, size=3)


def test_rotation_twist_in_the_papers_ordering_is_direction_then_moment():
    s, r = _random_line()
    twist = rotation_twist(s, r)
    np.testing.assert_allclose(twist_to_plucker(twist), np.r_[s, np.cross(r, s)], atol=1e-15)
    np.testing.assert_allclose(plucker_to_twist(twist_to_plucker(twist)), twist.vector)
    # Pinocchio's order: linear velocity of the origin first.
    np.testing.assert_allclose(twist.linear, np.cross(r, s), atol=1e-15)


def test_force_wrench_has_the_same_order_in_both_conventions():
    f, r = _random_line()
    w = force_wrench(f, r)
    np.testing.assert_allclose(wrench_to_plucker(w), np.r_[f, np.cross(r, f)], atol=1e-15)


def test_reciprocal_product_is_the_classical_formula_and_frame_independent():
    for _ in range(10):
        s1, r1 = _random_line()
        s2, r2 = _random_line()
        h1, h2 = RNG.uniform(-0.05, 0.05, size=2)
        t = screw_twist(s1, r1, h1)
        w = pin.Force(s2, np.cross(r2, s2) + h2 * s2)
        a, b = twist_to_plucker(t), wrench_to_plucker(w)
        classical = a[:3] @ b[3:] + b[:3] @ a[3:]
        assert reciprocal_product(t, w) == pytest.approx(classical, abs=1e-15)
        M = pin.SE3.Random()
        assert reciprocal_product(M.act(t), M.act(w)) == pytest.approx(classical, abs=1e-13)
        # Textbook: (h1 + h2) cos(alpha) - d sin(alpha) for two lines.
        n = np.cross(s1, s2)
        alpha = math.atan2(np.linalg.norm(n), s1 @ s2)
        d = (r2 - r1) @ _unit(n)
        assert classical == pytest.approx((h1 + h2) * math.cos(alpha) - d * math.sin(alpha))


def test_the_constraint_wrenches_of_a_spherical_joint_are_the_forces_through_its_centre():
    c = np.array([0.01, -0.02, 0.03])
    sph = spherical_twists(c)
    wrenches = sph.reciprocal()
    assert sph.rank() == 3 and wrenches.rank() == 3
    for g in wrenches.geometry(reference=c):
        assert g.kind == "force" and g.pitch == 0.0
        np.testing.assert_allclose(g.point, c, atol=1e-14)
    for d in np.eye(3):
        assert wrenches.contains(force_wrench(d + 0.3, c))
    assert not wrenches.contains(couple_wrench([0, 0, 1]))


def test_a_revolute_admits_forces_meeting_its_axis_and_no_skew_force():
    s, r = np.array([0.0, 1.0, 0.0]), np.array([0.1, 0.0, 0.0])
    recip = ScrewSystem.from_motions([rotation_twist(s, r)]).reciprocal()
    assert recip.size == 5
    assert recip.contains(force_wrench([1, 0, 1], r + 0.2 * s))  # meets the axis
    assert recip.contains(force_wrench(s, r + np.array([0, 0, 0.3])))  # parallel to it
    assert not recip.contains(force_wrench([1, 0, 0], r + np.array([0, 0, 0.3])))  # skew
    assert recip.contains(couple_wrench([1, 0, 0])) and not recip.contains(couple_wrench(s))


def test_reciprocal_of_reciprocal_and_dimensions():
    for k in range(7):
        twists = ScrewSystem(RNG.normal(size=(6, k)), "twist")
        wrenches = twists.reciprocal()
        assert twists.rank() + wrenches.rank() == 6
        np.testing.assert_allclose(twists.pairing(wrenches), 0.0, atol=1e-14)
        assert wrenches.reciprocal().same_span(twists.basis())


def test_intersection_and_union_of_systems_with_a_known_common_screw():
    common = rotation_twist([0, 0, 1], [0.02, 0.0, 0.0])
    a = ScrewSystem.from_motions(
        [common, translation_twist([1, 0, 0]), screw_twist([0, 1, 0], [0, 0, 0], 0.01)]
    )
    b = ScrewSystem.from_motions(
        [common, rotation_twist([1, 1, 0], [0, 0, 0.05]), translation_twist([0, 1, 1])]
    )
    both = a.intersection(b)
    assert both.rank() == 1 and both.contains(common)
    assert a.union(b).rank() == 5
    # Screw theory's statement: the intersection is reciprocal to the union of constraints.
    assert both.same_span(a.reciprocal().union(b.reciprocal()).reciprocal())


def test_change_of_frame_moves_the_line():
    s, r = _random_line()
    M = pin.SE3.Random()
    moved = ScrewSystem.from_motions([rotation_twist(s, r)], "a").transformed(M, "b")
    expected = rotation_twist(M.rotation @ s, M.act(r))
    np.testing.assert_allclose(moved.matrix[:, 0], expected.vector, atol=1e-14)
    f = ScrewSystem.from_forces([force_wrench(s, r)], "a").transformed(M, "b")
    np.testing.assert_allclose(
        f.matrix[:, 0], force_wrench(M.rotation @ s, M.act(r)).vector, atol=1e-14
    )


def test_geometry_recovers_axis_point_and_pitch():
    s, r = _random_line()
    ref = np.array([0.3, -0.1, 0.2])
    g = screw_geometry(screw_twist(s, r, 0.02), reference=ref)
    foot = r + s * (s @ (ref - r))  # the axis point closest to ref
    assert g.kind == "screw" and g.pitch == pytest.approx(0.02)
    np.testing.assert_allclose(g.point, foot, atol=1e-14)
    np.testing.assert_allclose(g.direction, s, atol=1e-14)
    t = screw_geometry(translation_twist([0, 0, 2]))
    assert t.kind == "translation" and math.isinf(t.pitch) and t.point is None
    w = screw_geometry(pin.Force(np.r_[0.0, 0.0, 2.0], np.cross(r, [0.0, 0.0, 2.0])))
    assert w.kind == "force" and w.amplitude == pytest.approx(2.0)


def test_rank_uses_an_explicit_tolerance():
    t1 = rotation_twist([0, 0, 1], [0, 0, 0]).vector
    t2 = rotation_twist([1, 0, 0], [0, 0, 0]).vector
    near = t1 + 1e-13 * t2
    assert ScrewSystem(np.column_stack([t1, near]), "twist").rank() == 1
    assert ScrewSystem(np.column_stack([t1, t1 + 1e-6 * t2]), "twist").rank() == 2
    assert ScrewSystem(np.column_stack([t1, t1 + 1e-6 * t2]), "twist").rank(tol=1e-5) == 1


def test_bad_screws_raise_parameter_errors():
    with pytest.raises(ParameterError, match="6 x k"):
        ScrewSystem(np.zeros((5, 2)), "twist")
    with pytest.raises(ParameterError, match="kind"):
        ScrewSystem(np.zeros((6, 1)), "motion")
    with pytest.raises(ParameterError, match="direction"):
        rotation_twist([0, 0, 0], [0, 0, 0])
    twists = ScrewSystem(np.eye(6)[:, :2], "twist")
    with pytest.raises(ParameterError, match="same kind"):
        twists.union(twists.reciprocal())
    with pytest.raises(ParameterError, match="same kind"):
        twists.intersection(ScrewSystem(np.eye(6)[:, :2], "twist", "other"))


def test_joint_twists_of_the_3rsr_inputs_are_the_base_revolutes(single):
    """Joint Jacobian columns vs the layout: a rotation about t_i through A_i = R u_i."""
    R = single.design.layer.base_radius
    twists = joint_twists(
        single.model,
        single.model.createData(),
        single.q0,
        [f"l1_input_{i + 1}" for i in range(3)],
    )
    for i in range(3):
        expected = rotation_twist(tangent(i), R * radial(i))
        np.testing.assert_allclose(twists.matrix[:, i], expected.vector, atol=1e-15)
    assert twists.labels == ("l1_input_1", "l1_input_2", "l1_input_3")
