"""The RSR branch imposes one constraint wrench; the layers' twist systems; eq. 8.

Reference geometry: tests/mirror_geometry.py (knees from eq. 9, the platform as the
mirror image of the base in the knee plane), independent of the URDF and the Jacobians;
the Jacobian-rank platform twists (rsrkit.core.analysis.mobility) for the comparison with screw
theory; scipy's null_space for the self-motion of the uncoupled double.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from scipy.linalg import null_space

from rsrkit import ParameterError
from rsrkit.core.analysis.mobility import platform_twist_system
from rsrkit.core.analysis.screws import (
    ScrewSystem,
    force_wrench,
    reciprocal_product,
    rotation_twist,
    spherical_twists,
    translation_twist,
)
from rsrkit.core.analysis.singularity import platform_jacobian
from rsrkit.rsr.branches import (
    analyse_branch,
    analyse_layer,
    analyse_stack,
    branch_frame,
    double_branch_twists,
    paper_eq8,
)
from rsrkit.rsr.layout import radial, tangent

from . import mirror_geometry as mg

SPREAD = 0.25  # rad around home


def configurations(mech, count: int, seed: int):
    """(per-layer inputs, q) at random closed configurations in the designed mode,
    closed to 1e-15 so that comparisons with the closed form see the geometry, not the
    solver's default tolerance amplified by the conditioning."""
    rng = np.random.default_rng(seed)
    home = mech.q0[mech.motor_q]
    out = []
    for _ in range(count):
        motors = home + rng.uniform(-SPREAD, SPREAD, home.size)
        fk = mech.forward_kinematics(motors, tol=1e-15)
        assert fk.mode == "designed"
        layers = [motors[:3]] * len(mech.layers) if motors.size == 3 else [motors[:3], motors[3:]]
        out.append((layers, fk.q))
    return out


def layer_bases(mech, layers):
    """World pose of each layer's base frame, from the closed form."""
    p = mech.design.layer
    bases, T = [], pin.SE3.Identity()
    for betas in layers:
        bases.append(T)
        T = T * mg.mirror_platform(p.base_radius, p.link_length, betas)
    return bases


def meets(p, d, a, s, tol=1e-12):
    """True when the line (p, d) meets or is parallel to the line (a, s): their common
    perpendicular distance times the sine of their angle, (a - p).(d x s), vanishes."""
    return abs((a - p) @ np.cross(d, s)) < tol


@pytest.fixture(scope="module", params=["single", "double", "double_uncoupled"])
def mech(request):
    return request.getfixturevalue(request.param)


def test_every_rsr_branch_has_rank_5_and_one_constraint_wrench(mech):
    for _, q in [(None, mech.q0), *configurations(mech, 2, seed=1)]:
        for layer in range(1, len(mech.layers) + 1):
            for leg in (1, 2, 3):
                b = analyse_branch(mech, q, layer, leg)
                assert b.twists.size == 5 and b.rank == 5
                assert b.constraint_wrenches.size == 1


def test_the_constraint_force_is_reciprocal_to_the_joint_twists_of_the_geometry(mech):
    """The wrench from the model, checked against twists built from the closed form; it
    is a pure force through the knee meeting both revolute axes, in the knee plane."""
    p = mech.design.layer
    R, l = p.base_radius, p.link_length
    for layers, q in configurations(mech, 3, seed=2):
        for n, (base, betas) in enumerate(zip(layer_bases(mech, layers), layers, strict=True)):
            platform = base * mg.mirror_platform(R, l, betas)
            plane_n = base.rotation @ mg.knee_plane(R, l, betas).normal
            for i in range(3):
                A, t = mg.base_revolute(R, i)
                A, t = base.act(A), base.rotation @ t
                B, s = mg.platform_revolute(platform, R, i)
                C = base.act(mg.knee(R, l, betas[i], i))
                twists = [rotation_twist(t, A), rotation_twist(s, B), *spherical_twists(C).screws()]
                branch = analyse_branch(mech, q, n + 1, i + 1)
                wrench = branch.constraint_wrenches.screws()[0]
                # A unit force skew to an axis 1 mm away would give 1e-3.
                np.testing.assert_allclose(branch.knee, C, atol=1e-13)
                assert np.linalg.norm(wrench.vector) == pytest.approx(1.0)
                for tw in twists:
                    assert abs(reciprocal_product(tw, wrench)) < 1e-12
                g = branch.constraints[0]
                assert g.kind == "force" and g.pitch == 0.0
                np.testing.assert_allclose(g.point, C, atol=1e-12)  # through the knee
                assert meets(g.point, g.direction, A, t) and meets(g.point, g.direction, B, s)
                assert abs(g.direction @ plane_n) < 1e-9  # in the knee plane


def test_at_home_the_constraint_force_runs_through_the_knee_along_the_axes(single):
    p = single.design.layer
    for i in range(3):
        b = analyse_branch(single, single.q0, 1, i + 1)
        C = mg.knee(p.base_radius, p.link_length, p.home_input, i)
        expected = ScrewSystem.from_forces([force_wrench(tangent(i), C)])
        assert b.constraint_wrenches.same_span(expected)


def test_a_layer_may_rotate_about_lines_in_its_knee_plane_and_translate_along_its_normal(single):
    p = single.design.layer
    R, l = p.base_radius, p.link_length
    for layers, q in configurations(single, 2, seed=3):
        betas = layers[0]
        C = [mg.knee(R, l, b, i) for i, b in enumerate(betas)]
        n = mg.knee_plane(R, l, betas).normal
        expected = ScrewSystem.from_motions(
            [
                rotation_twist(C[1] - C[0], C[0]),
                rotation_twist(C[2] - C[0], C[0]),
                translation_twist(n),
            ]
        )
        layer = analyse_layer(single, q, 1)
        assert layer.dof == 3
        assert layer.platform_twists.same_span(expected)
        assert layer.platform_twists.same_span(layer.constraint_wrenches.reciprocal())


def test_screw_theory_and_jacobian_rank_give_the_same_platform_twists(mech):
    expected_dof = {"rsr_single": 3, "rsr_double": 3, "rsr_double_uncoupled": 5}[mech.name]
    for _, q in [(None, mech.q0), *configurations(mech, 2, seed=4)]:
        screws = analyse_stack(mech, q)
        jacobian = platform_twist_system(mech, q)
        assert screws.dof == jacobian.rank() == expected_dof
        assert screws.platform_twists.same_span(jacobian, tol=1e-8)


def test_the_uncoupled_double_loses_one_dof_to_the_common_line_of_its_knee_planes(
    double_uncoupled,
):
    """Independent argument for 5 = 3 + 3 - 1: each layer's relative twists are the
    rotations about lines in its knee plane (and the normal translation); both systems
    contain the rotation about the line common to the two planes, so the top platform
    has 5 DOF and the sixth input moves the intermediate platform about that line while
    the top platform stays still."""
    mech = double_uncoupled
    p = mech.design.layer
    R, l = p.base_radius, p.link_length
    for layers, q in configurations(mech, 2, seed=5):
        base2 = layer_bases(mech, layers)[1]
        k1 = mg.knee_plane(R, l, layers[0])
        k2 = mg.knee_plane(R, l, layers[1])
        n2 = base2.rotation @ k2.normal
        k2_world = mg.KneePlane(n2, float(n2 @ base2.act(k2.offset * k2.normal)))
        point, direction = mg.reflection_line(k1, k2_world)
        line = ScrewSystem.from_motions([rotation_twist(direction, point)])
        common = analyse_layer(mech, q, 1).platform_twists.intersection(
            analyse_layer(mech, q, 2).platform_twists
        )
        assert common.same_span(line, tol=1e-8)
        # The self-motion from the constraint Jacobian.
        N = null_space(mech.solver.constraint_jacobian(q))
        top = platform_jacobian(mech, q, mech.layers[1].platform_frame, pin.WORLD) @ N
        self_motion = N @ null_space(top, rcond=1e-9)
        assert self_motion.shape[1] == 1
        mid = platform_jacobian(mech, q, mech.layers[0].platform_frame, pin.WORLD) @ self_motion
        assert ScrewSystem(mid, "twist").same_span(line, tol=1e-8)


def test_paper_eq8_lists_the_stated_rotations_and_has_rank_6():
    a, b, c = 0.055, 0.028, 0.021
    y = [0, 1, 0]
    expected = [
        rotation_twist(y, [0, 0, 0]),
        rotation_twist(y, [0, 0, a]),
        rotation_twist(y, [0, 0, -a]),
    ]
    expected += spherical_twists([b, 0, c]).screws() + spherical_twists([-b, 0, -c]).screws()
    eq8 = paper_eq8(a, b, c)
    np.testing.assert_allclose(
        eq8.matrix, np.column_stack([e.vector for e in expected]), atol=1e-15
    )
    assert eq8.rank() == 6
    rng = np.random.default_rng(8)
    for a, b, c in rng.uniform(0.005, 0.1, size=(5, 3)):
        assert paper_eq8(a, b, c).rank() == 6


def test_the_models_double_branch_has_eq8s_layout_with_both_knees_inward(double):
    """At home in the branch frame at the intermediate pivot: revolutes along y at
    z = -a, 0 (twice: l1 passive and l2 input are coaxial), +a with a = 2 l sin b, knees
    at (b, 0, +-c) with b = l cos b, c = l sin b; rank 6, like eq. 8."""
    p = double.design.layer
    beta, l = p.home_input, p.link_length
    a, b, c = 2 * l * np.sin(beta), l * np.cos(beta), l * np.sin(beta)
    whole = double_branch_twists(double, double.q0, 1)
    y = [0, 1, 0]
    expected = ScrewSystem.from_motions(
        [
            rotation_twist(y, [0, 0, -a]),
            rotation_twist(y, [0, 0, 0]),
            rotation_twist(y, [0, 0, a]),
            *spherical_twists([b, 0, -c]).screws(),
            *spherical_twists([b, 0, c]).screws(),
        ],
        frame=whole.frame,
    )
    assert whole.size == 10 and whole.rank() == 6
    assert whole.same_span(expected)
    for col, e in zip(whole.matrix.T[[0, 4, 5, 9]], expected.matrix.T[[0, 1, 1, 2]], strict=True):
        np.testing.assert_allclose(np.abs(col), np.abs(e), atol=1e-12)


def test_branch_frame_at_home(single):
    p = single.design.layer
    h = 2 * p.link_length * np.sin(p.home_input)
    for i in range(3):
        frame = branch_frame(single, single.q0, 1, i + 1)
        np.testing.assert_allclose(
            frame.translation, p.base_radius * radial(i) + [0, 0, h], atol=1e-12
        )
        np.testing.assert_allclose(frame.rotation[:, 0], -radial(i), atol=1e-12)
        np.testing.assert_allclose(frame.rotation[:, 2], [0, 0, 1], atol=1e-12)


def test_branch_analysis_rejects_what_is_not_a_3rsr_branch(single, external):
    with pytest.raises(ParameterError, match="3-RSR stack"):
        analyse_branch(external["5bar_linkage"], external["5bar_linkage"].q0, 1, 1)
    with pytest.raises(ParameterError, match="leg must be"):
        analyse_branch(single, single.q0, 1, 4)
    with pytest.raises(ParameterError, match="layer must be"):
        analyse_branch(single, single.q0, 2, 1)
    with pytest.raises(ParameterError, match="not a double layer"):
        double_branch_twists(single, single.q0, 1)
