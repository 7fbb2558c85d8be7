"""The paper's closed form (errata fixed) against independent references.

References: the leg equations written out here from B_i, C_i, w_i; Pinocchio's exp3,
log3 and SE3 products; the generated URDF models' loop residual; dense sampling of the
lower link's circle for reachability; and the paper's printed equations (errata), which
must fail those same checks.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.errors import ParameterError, SingularityError, UnreachableError
from rsrkit.rsr import closed_form as cf

PAPER = rsrkit.PAPER
EQ9 = rsrkit.PAPER_EQ9
AZIMUTHS = (0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0)
BETA_STAR = math.acos(EQ9.base_radius / EQ9.link_length)  # knees meet on the axis

#: (params, inward range, outward range) of inputs [rad]: every leg's knee on that side,
#: away from the knee crossing of paper_eq9 and with knees not crossed.
RANGES = {
    "paper": (PAPER, (0.45, 1.0), (2.0, 2.6)),
    "paper_eq9": (EQ9, (BETA_STAR + 0.15, 1.3), (1.9, 2.5)),
}


def _rng(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


def _leg_errors(position, rotation, beta, params) -> float:
    """Largest | |B_i - C_i| - l | or |(B_i - C_i) . w_i| over a batch, sample by sample [m]."""
    R, l = params.base_radius, params.link_length
    worst = 0.0
    for o1, rot, b in zip(position, rotation, beta, strict=True):
        for a, bi in zip(AZIMUTHS, b, strict=True):
            u = np.array([math.cos(a), math.sin(a), 0.0])
            t = np.array([-math.sin(a), math.cos(a), 0.0])
            knee = R * u + l * (-math.cos(bi) * u + math.sin(bi) * np.array([0.0, 0.0, 1.0]))
            anchor = o1 + rot @ (R * u)
            axis = rot @ t
            worst = max(
                worst,
                abs(np.linalg.norm(anchor - knee) - l),
                abs(np.dot(anchor - knee, axis)),
            )
    return worst


def _mirror_pose(knees: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eqs. 12-15 + mirror, written per sample from three knee points (one sample)."""
    c1, c2, c3 = knees
    normal = np.cross(c2 - c1, c3 - c1)
    n = normal / np.linalg.norm(normal) * (1.0 if normal[2] > 0 else -1.0)
    d = float(n @ c1)
    return 2 * d * n, (np.eye(3) - 2 * np.outer(n, n)) @ np.diag([1.0, 1.0, -1.0])


def _target(poses: cf.PlatformPoses) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(z, rx, ry) of a batch of poses via pin.log3, asserting the vertical part is 0."""
    rv = np.array([pin.log3(r) for r in poses.rotation])
    np.testing.assert_allclose(rv[:, 2], 0.0, atol=1e-12)
    return poses.position[:, 2].copy(), rv[:, 0], rv[:, 1]


# --------------------------------------------------------------------------- forward


@pytest.mark.parametrize("preset", sorted(RANGES))
def test_the_mirror_pose_closes_every_leg(preset):
    params, inward, outward = RANGES[preset]
    rng = _rng(1)
    beta = np.concatenate([rng.uniform(*inward, (150, 3)), rng.uniform(*outward, (50, 3))])
    beta[:20] = rng.uniform(inward[0], outward[1], (20, 3))  # mixed branches too
    pose = cf.layer_pose(beta, params)
    assert pose.position.shape == (200, 3) and pose.rotation.shape == (200, 3, 3)
    assert _leg_errors(pose.position, pose.rotation, beta, params) < 1e-12
    # the passive joint angle of the designed mode is -beta
    np.testing.assert_array_equal(pose.passive, -beta)


def test_knee_points_are_eqs_9_to_11_corrected():
    b = np.array([0.3, 0.8, 1.3])
    R, l = PAPER.base_radius, PAPER.link_length
    c, s = np.cos(b), np.sin(b)
    expected = np.array(
        [
            [R - l * c[0], 0.0, l * s[0]],
            [-0.5 * (R - l * c[1]), math.sqrt(3) / 2 * (R - l * c[1]), l * s[1]],
            [-0.5 * (R - l * c[2]), -math.sqrt(3) / 2 * (R - l * c[2]), l * s[2]],
        ]
    )
    got = cf.knee_points(b, PAPER)
    assert got.shape == (1, 3, 3)
    np.testing.assert_allclose(got[0], expected, atol=1e-16)


def test_paper_parameters_and_eq27_eq37():
    """Eq. 27 (fixed) = mirror rotation = exp3(theta axis); eq. 37 = O1; eqs. 14-17."""
    rng = _rng(2)
    beta = rng.uniform(0.45, 1.0, (50, 3))
    pose = cf.layer_pose(beta, PAPER)
    eq27 = cf.rotation_eq27(pose.delta, pose.theta)
    np.testing.assert_allclose(eq27, pose.rotation, atol=1e-14)
    for n in range(50):
        axis = np.array([-math.sin(pose.delta[n]), math.cos(pose.delta[n]), 0.0])
        np.testing.assert_allclose(pin.exp3(pose.theta[n] * axis), pose.rotation[n], atol=1e-14)
        o1, rot = _mirror_pose(pose.knees[n])
        np.testing.assert_allclose(pose.position[n], o1, atol=1e-15)
        np.testing.assert_allclose(pose.rotation[n], rot, atol=1e-15)
        # eq. 14 as printed (with the corrected m, k, p): d = |-(m(R - l cb1) + p l sb1)| / |N|
        R, l = PAPER.base_radius, PAPER.link_length
        m, k, p = pose.m[n], pose.k[n], pose.p[n]
        d14 = abs(-(m * (R - l * math.cos(beta[n, 0])) + p * l * math.sin(beta[n, 0])))
        assert pose.d[n] == pytest.approx(d14 / math.sqrt(m * m + k * k + p * p), abs=1e-16)
        # eq. 17: theta = 2 atan(sqrt(m^2 + k^2) / p), p > 0 here
        assert pose.theta[n] == pytest.approx(2 * math.atan(math.hypot(m, k) / p), abs=1e-14)
    np.testing.assert_allclose(
        cf.position_eq37(pose.center_distance, pose.delta, pose.theta), pose.position, atol=1e-16
    )
    np.testing.assert_allclose(pose.center_distance, np.linalg.norm(pose.position, axis=1))


def test_level_home_pose():
    """All inputs equal: platform level at height 2 l sin(beta) (docs/mechanisms.md)."""
    pose = cf.layer_pose([PAPER.home_input] * 3, PAPER)
    np.testing.assert_allclose(
        pose.position[0], [0, 0, 2 * PAPER.link_length * math.sin(PAPER.home_input)], atol=1e-16
    )
    np.testing.assert_allclose(pose.rotation[0], np.eye(3), atol=1e-16)
    assert pose.theta[0] == 0.0


# --------------------------------------------------------------------------- errata


def test_erratum_eq11_as_printed_breaks_the_legs():
    """C3 with +(sqrt3/2)(R - l cb2) (printed) moves the platform by mm and opens legs."""
    rng = _rng(3)
    beta = rng.uniform(0.5, 1.0, (20, 3))
    R, l = PAPER.base_radius, PAPER.link_length
    good = cf.layer_pose(beta, PAPER)
    for n, b in enumerate(beta):
        knees = good.knees[n].copy()
        knees[2, 1] = math.sqrt(3) / 2 * (R - l * math.cos(b[1]))  # eq. 11 as printed
        o1, rot = _mirror_pose(knees)
        assert np.linalg.norm(o1 - good.position[n]) > 1e-3
        assert _leg_errors([o1], [rot], [b], PAPER) > 1e-3
    # with equal inputs the printed C3 is C2: the knee "triangle" is a segment
    knees = cf.knee_points([0.7] * 3, PAPER)[0]
    printed_c3_y = math.sqrt(3) / 2 * (R - l * math.cos(0.7))
    np.testing.assert_allclose([knees[2, 0], printed_c3_y, knees[2, 2]], knees[1], atol=1e-16)


def test_erratum_eq12_as_printed_breaks_the_legs():
    """C1C2's x with cos(beta3) (printed) instead of cos(beta2) gives a wrong normal."""
    beta = np.array([0.6, 0.8, 1.0])
    R, l = PAPER.base_radius, PAPER.link_length
    c, s = np.cos(beta), np.sin(beta)
    c1 = np.array([R - l * c[0], 0.0, l * s[0]])
    e12 = np.array(
        [
            -0.5 * (3 * R - 2 * l * c[0] - l * c[2]),
            math.sqrt(3) / 2 * (R - l * c[1]),
            l * (s[1] - s[0]),
        ]
    )  # eq. 12 as printed
    e13 = np.array(
        [
            -0.5 * (3 * R - 2 * l * c[0] - l * c[2]),
            -math.sqrt(3) / 2 * (R - l * c[2]),
            l * (s[2] - s[0]),
        ]
    )  # eq. 13 (correct)
    o1, rot = _mirror_pose(np.array([c1, c1 + e12, c1 + e13]))
    good = cf.layer_pose(beta, PAPER)
    np.testing.assert_allclose(good.knees[0, 2] - good.knees[0, 0], e13, atol=1e-16)
    assert _leg_errors([o1], [rot], [beta], PAPER) > 1e-4
    assert _leg_errors(good.position, good.rotation, [beta], PAPER) < 1e-15


def _eq27_printed(delta: float, theta: float, v: float, square: bool) -> np.ndarray:
    sd, cd, st, ct = math.sin(delta), math.cos(delta), math.sin(theta), math.cos(theta)
    return np.array(
        [
            [(sd * sd if square else sd) * v + ct, -sd * cd * v, cd * st],
            [-sd * cd * v, cd * cd * v + ct, sd * st],
            [-cd * st, -sd * st, ct],
        ]
    )


def test_erratum_eq27_as_printed_is_not_a_rotation():
    delta, theta = 0.9, 0.5
    fixed = cf.rotation_eq27(np.array([delta]), np.array([theta]))[0]
    np.testing.assert_allclose(fixed.T @ fixed, np.eye(3), atol=1e-15)
    assert np.linalg.det(fixed) == pytest.approx(1.0, abs=1e-15)
    np.testing.assert_allclose(
        _eq27_printed(delta, theta, 1 - math.cos(theta), square=True), fixed, atol=1e-16
    )
    for v, square in [(1 - math.cos(delta), True), (1 - math.cos(theta), False)]:
        printed = _eq27_printed(delta, theta, v, square)
        assert np.abs(printed.T @ printed - np.eye(3)).max() > 1e-2


# --------------------------------------------------------------------------- the URDF models


def _free_flyer(mech: rsrkit.Mechanism, joint: str, relative: pin.SE3) -> np.ndarray:
    jid = mech.model.getJointId(joint)
    return pin.SE3ToXYZQUAT(mech.model.jointPlacements[jid].inverse() * relative)


def test_closed_form_closes_the_urdf_single(single):
    rng = _rng(4)
    for beta in rng.uniform(0.45, 1.0, (5, 3)):
        pose = cf.layer_pose(beta, PAPER)
        q = single.q0.copy()
        (layer,) = single.layers
        q[list(layer.input_q)] = beta
        q[list(layer.passive_q)] = pose.passive[0]
        q[3:10] = _free_flyer(single, "l1_platform_joint", pose.se3(0))
        assert single.loop_residual(q) < 1e-12
        # and a wrong passive angle opens the loops: the check can fail
        q[layer.passive_q[0]] += 1e-3
        assert single.loop_residual(q) > 1e-6


@pytest.mark.parametrize("coupled", [True, False])
def test_closed_form_closes_the_urdf_double(coupled, double, double_uncoupled):
    mech = double if coupled else double_uncoupled
    rng = _rng(5)
    for _ in range(3):
        b1 = rng.uniform(0.45, 1.0, 3)
        b2 = b1 if coupled else rng.uniform(0.45, 1.0, 3)
        stack = cf.stack_poses(b1 if coupled else [b1, b2], PAPER, layers=2, coupled=coupled)
        q = mech.q0.copy()
        for idx, b, layer, rel in zip(mech.layers, (b1, b2), (1, 2), stack.layers, strict=True):
            q[list(idx.input_q)] = b
            q[list(idx.passive_q)] = rel.passive[0]
            jid = mech.model.getJointId(f"l{layer}_platform_joint")
            iq = mech.model.joints[jid].idx_q
            q[iq : iq + 7] = _free_flyer(mech, f"l{layer}_platform_joint", rel.se3(0))
        assert mech.loop_residual(q) < 1e-12
        mid, top = mech.platform_poses(q)
        np.testing.assert_allclose(mid.homogeneous, stack.platforms[0].homogeneous()[0], atol=1e-15)
        np.testing.assert_allclose(top.homogeneous, stack.top.homogeneous()[0], atol=1e-15)


# --------------------------------------------------------------------------- stacks


def test_coupled_stacks_are_powers_of_one_layer():
    rng = _rng(6)
    beta = rng.uniform(0.45, 1.0, (10, 3))
    one = cf.layer_pose(beta, PAPER)
    two = cf.stack_poses(beta, PAPER, layers=2)
    three = cf.stack_poses(beta, PAPER, layers=3)
    for n in range(10):
        t = one.se3(n)
        np.testing.assert_allclose(two.platforms[0].homogeneous()[n], t.homogeneous, atol=1e-16)
        np.testing.assert_allclose(two.top.homogeneous()[n], (t * t).homogeneous, atol=1e-15)
        np.testing.assert_allclose(three.top.homogeneous()[n], (t * t * t).homogeneous, atol=1e-15)
        # the tilt doubles about the same axis
        r1, r2 = pin.log3(t.rotation), pin.log3(two.top.rotation[n])
        np.testing.assert_allclose(r2, 2 * r1, atol=1e-14)
    # eqs. 37-40: O O2 = O O1 + Rot_O1 O1O2 and L = |O O2|
    oo2 = one.position + np.einsum(
        "nij,nj->ni",
        one.rotation,
        cf.position_eq37(one.center_distance, one.delta, one.theta),
    )
    np.testing.assert_allclose(two.top.position, oo2, atol=1e-16)
    np.testing.assert_allclose(two.center_distance[1], np.linalg.norm(oo2, axis=1), atol=1e-16)
    np.testing.assert_allclose(two.center_distance[0], one.center_distance, atol=1e-16)


def test_uncoupled_stack_composes_its_layers():
    rng = _rng(7)
    b = rng.uniform(0.45, 1.0, (3, 8, 3))
    stack = cf.stack_poses(b, PAPER, layers=3, coupled=False)
    as_list = cf.stack_poses(list(b), PAPER, layers=3, coupled=False)
    for n in range(8):
        t = [cf.layer_pose(b[j, n], PAPER).se3(0) for j in range(3)]
        expected = t[0] * t[1] * t[2]
        np.testing.assert_allclose(stack.top.homogeneous()[n], expected.homogeneous, atol=1e-15)
        np.testing.assert_allclose(
            stack.platforms[1].homogeneous()[n], (t[0] * t[1]).homogeneous, atol=1e-15
        )
    np.testing.assert_array_equal(as_list.top.position, stack.top.position)
    assert _leg_errors(stack.layers[2].position, stack.layers[2].rotation, b[2], PAPER) < 1e-12


# --------------------------------------------------------------------------- inverse


@pytest.mark.parametrize("preset", sorted(RANGES))
@pytest.mark.parametrize("branch", cf.BRANCHES)
@pytest.mark.parametrize("layers", [1, 2])
def test_inverse_of_forward_is_identity(preset, branch, layers):
    params, inward, outward = RANGES[preset]
    beta = _rng(8).uniform(*(inward if branch == "inward" else outward), (40, 3))
    top = cf.stack_poses(beta, params, layers=layers).top
    z, rx, ry = _target(top)
    ik = cf.inverse_kinematics(z, rx, ry, params, layers=layers, branch=branch)
    np.testing.assert_allclose(ik.beta, beta, atol=1e-10)
    other = "outward" if branch == "inward" else "inward"
    # the other branch is a different input set reaching the same pose
    ik_other = cf.inverse_kinematics(z, rx, ry, params, layers=layers, branch=other)
    assert np.all(np.abs(ik_other.beta - beta).max(axis=1) > 1e-3)
    assert np.all(np.cos(ik.beta) >= np.cos(ik_other.beta)) == (branch == "inward")
    again = cf.stack_poses(ik_other.beta, params, layers=layers).top
    np.testing.assert_allclose(again.position, top.position, atol=1e-14)
    np.testing.assert_allclose(again.rotation, top.rotation, atol=1e-13)
    # batch == per sample
    for n in (0, 17, 39):
        single = cf.inverse_kinematics(z[n], rx[n], ry[n], params, layers=layers, branch=branch)
        np.testing.assert_allclose(single.beta[0], ik.beta[n], atol=1e-15)


@pytest.mark.parametrize(
    ("params", "layers", "heights", "tilt", "branch"),
    [
        (PAPER, 1, (0.045, 0.06), 0.3, "inward"),
        (PAPER, 2, (0.095, 0.115), math.radians(40.0), "inward"),  # the paper's trajectory
        (PAPER, 3, (0.15, 0.17), 0.6, "inward"),
        (EQ9, 1, (0.14, 0.15), 0.12, "inward"),
        (EQ9, 2, (0.095, 0.115), math.radians(40.0), "outward"),  # docs/mechanisms.md
    ],
)
def test_forward_of_inverse_reaches_the_target(params, layers, heights, tilt, branch):
    rng = _rng(9)
    z = rng.uniform(*heights, 30)
    angle = rng.uniform(0.0, tilt, 30)
    azimuth = rng.uniform(-math.pi, math.pi, 30)
    rx, ry = angle * np.cos(azimuth), angle * np.sin(azimuth)
    ik = cf.inverse_kinematics(z, rx, ry, params, layers=layers, branch=branch)
    # knees not crossed (radial coordinate R - l cos beta > 0)
    assert np.all(params.base_radius - params.link_length * np.cos(ik.beta) > 0)
    top = cf.stack_poses(ik.beta, params, layers=layers).top
    got = _target(top)
    np.testing.assert_allclose(got[0], z, atol=1e-14)
    np.testing.assert_allclose(got[1], rx, atol=1e-13)
    np.testing.assert_allclose(got[2], ry, atol=1e-13)
    family = cf.family_pose(z, rx, ry, layers=layers)
    np.testing.assert_allclose(family.position, top.position, atol=1e-14)
    np.testing.assert_allclose(ik.top.position, top.position, atol=1e-14)
    np.testing.assert_allclose(ik.knees, cf.knee_points(ik.beta, params), atol=1e-16)
    assert _leg_errors(ik.layer.position, ik.layer.rotation, ik.beta, params) < 1e-12


def test_paper_eq9_trajectory_needs_outward_knees():
    """Literal eq. 9 dims: the paper's double-layer targets cross the legs when inward."""
    z = np.array([0.095, 0.105, 0.115])
    rx = np.radians([5.0, 20.0, 40.0])
    ik = cf.inverse_kinematics(z, rx, 0.0, EQ9, layers=2, branch="inward")
    assert np.all(EQ9.base_radius - EQ9.link_length * np.cos(ik.beta) < 0)


def test_family_position_sum_formula():
    """Top height of N coupled layers = s sin(theta) / (2 sin(theta / 2N)) (sum of cosines)."""
    rx, ry = 0.3, -0.2
    theta = math.hypot(rx, ry)
    for layers in (1, 2, 3, 5):
        z = 0.05 * layers
        ik = cf.inverse_kinematics(z, rx, ry, PAPER, layers=layers) if layers < 4 else None
        family = cf.family_pose(z, rx, ry, layers=layers)
        assert family.position[0, 2] == pytest.approx(z, abs=1e-16)
        np.testing.assert_allclose(
            family.rotation[0], pin.exp3(np.array([rx, ry, 0.0])), atol=1e-14
        )
        if ik is not None:
            s = float(np.linalg.norm(ik.layer.position[0]))
            expected = s * math.sin(theta) / (2 * math.sin(theta / (2 * layers)))
            assert z == pytest.approx(expected, abs=1e-15)


def test_project_to_family():
    z, rx, ry = np.array([0.1, 0.105]), np.array([0.2, -0.1]), np.array([0.05, 0.3])
    member = cf.family_pose(z, rx, ry, layers=2)
    reading = cf.project_to_family([member.se3(0), member.se3(1)], layers=2)
    np.testing.assert_allclose(reading.height, z, atol=1e-16)
    np.testing.assert_allclose(reading.rx, rx, atol=1e-14)
    np.testing.assert_allclose(reading.ry, ry, atol=1e-14)
    np.testing.assert_allclose(reading.position_offset, 0.0, atol=1e-15)
    np.testing.assert_allclose(reading.rotation_offset, 0.0, atol=1e-15)
    # a twist about the platform normal and a horizontal shift: the offsets say how much
    twist, shift = 0.05, np.array([0.002, -0.001, 0.0])
    off = pin.SE3(member.rotation[0] @ pin.utils.rotate("z", twist), member.position[0] + shift)
    reading = cf.project_to_family(off.homogeneous, layers=2)
    assert reading.height[0] == pytest.approx(z[0], abs=1e-16)
    assert reading.rx[0] == pytest.approx(rx[0], abs=1e-14)
    assert reading.ry[0] == pytest.approx(ry[0], abs=1e-14)
    assert reading.position_offset[0] == pytest.approx(np.linalg.norm(shift), abs=1e-15)
    assert reading.rotation_offset[0] == pytest.approx(twist, abs=1e-12)


# --------------------------------------------------------------------------- errors


def _circle_gap(params, z, rx, ry, layers=1) -> np.ndarray:
    """Distance from the knee plane to each leg's circle, by sampling the circle densely."""
    family = cf.family_pose(z, rx, ry, layers=layers)
    # the layer platform: top = T1^N, and T1 is the mirror in the plane n.x = s/2
    r1 = pin.exp3(np.array([rx, ry, 0.0]) / layers)
    n = r1[:, 2] + np.array([0.0, 0.0, 1.0])
    n /= np.linalg.norm(n)  # z1 = mirror of -z: n bisects z and z1
    total = sum(np.linalg.matrix_power(r1, j) @ n for j in range(layers))
    s = family.position[0, 2] / total[2]
    b = np.linspace(-math.pi, math.pi, 400001)
    gaps = []
    for a in AZIMUTHS:
        u = np.array([math.cos(a), math.sin(a), 0.0])
        circle = (params.base_radius - params.link_length * np.cos(b))[:, None] * u
        circle[:, 2] = params.link_length * np.sin(b)
        gaps.append(np.abs(circle @ n - s / 2).min())
    return np.array(gaps)


def test_unreachable_target_names_the_legs_and_the_shortfall():
    # tilted hard about the x axis: leg 1's side is fine, legs 2 and 3 split
    z, rx, ry = 0.06, 0.0, 0.9
    gaps = _circle_gap(PAPER, z, rx, ry)
    assert gaps.max() > 1e-4
    # the sampled gap of a leg that does meet the plane is below the grid's resolution
    missing = tuple(int(i) + 1 for i in np.flatnonzero(gaps > 2e-6))
    assert missing == (2, 3)
    with pytest.raises(UnreachableError, match=r"leg \d") as info:
        cf.inverse_kinematics(z, rx, ry, PAPER)
    assert info.value.legs == missing
    assert info.value.shortfall == pytest.approx(gaps.max(), abs=1e-9)
    # too high for every leg
    gaps = _circle_gap(PAPER, 0.2, 0.0, 0.0)
    with pytest.raises(UnreachableError) as info:
        cf.inverse_kinematics([0.05, 0.2], 0.0, 0.0, PAPER)
    assert info.value.legs == (1, 2, 3)
    assert info.value.shortfall == pytest.approx(gaps.max(), abs=1e-9)
    # level plane at z / 2 = 0.1 m, highest knee at l: analytic shortfall 0.1 - l
    assert info.value.shortfall == pytest.approx(0.1 - PAPER.link_length, abs=1e-15)
    assert "sample 1 of 2" in str(info.value)


def test_knees_on_the_axis_are_singular():
    with pytest.raises(SingularityError, match="three knees coincide") as info:
        cf.layer_pose([BETA_STAR] * 3, EQ9)
    assert info.value.legs == (1, 2, 3)
    assert info.value.measure < 1e-15
    # two legs at beta*: their knees meet on the axis, the third is elsewhere
    beta = np.array([[0.6, 0.7, 0.8], [BETA_STAR, BETA_STAR + 2e-9, 1.2]])
    knees = cf.knee_points(beta, EQ9)[1]
    with pytest.raises(SingularityError, match=r"sample 1 of 2.*knees 1 and 2") as info:
        cf.layer_pose(beta, EQ9)
    assert info.value.legs == (1, 2)
    assert info.value.measure == pytest.approx(np.linalg.norm(knees[0] - knees[1]), rel=1e-9)
    # exactly one point (R = l, beta = 0: every knee at O), where every length is 0
    flat = rsrkit.LayerParameters(base_radius=0.04, link_length=0.04)
    np.testing.assert_array_equal(cf.knee_points([0.0] * 3, flat), 0.0)
    with pytest.raises(SingularityError, match="three knees coincide") as info:
        cf.layer_pose([0.0] * 3, flat)
    assert info.value.measure == 0.0
    # 1e-4 rad away from beta* the triangle is fine
    pose = cf.layer_pose([BETA_STAR + 1e-4] * 3, EQ9)
    assert _leg_errors(pose.position, pose.rotation, [[BETA_STAR + 1e-4] * 3], EQ9) < 1e-12


@pytest.mark.parametrize(
    ("beta", "match"),
    [
        ([0.5, math.nan, 0.7], "finite"),
        ([0.5, 0.6], r"shape \(3,\) or \(N, 3\)"),
        (np.zeros((2, 4)), r"shape \(3,\) or \(N, 3\)"),
        ([[0.5, 0.6, math.inf]], "finite"),
        ("abc", "numbers"),
    ],
)
def test_bad_inputs(beta, match):
    with pytest.raises(ParameterError, match=match):
        cf.layer_pose(beta, PAPER)


def test_bad_parameters_and_options():
    unequal = rsrkit.LayerParameters(base_radius=0.045, link_length=0.04, platform_radius=0.04)
    with pytest.raises(ParameterError, match="platform_radius == base_radius"):
        cf.layer_pose([0.7] * 3, unequal)
    with pytest.raises(ParameterError, match="platform_radius == base_radius"):
        cf.inverse_kinematics(0.05, 0.0, 0.0, unequal)
    with pytest.raises(ParameterError, match="LayerParameters"):
        cf.knee_points([0.7] * 3, (0.045, 0.04))
    with pytest.raises(ParameterError, match="layers"):
        cf.stack_poses([0.7] * 3, PAPER, layers=0)
    with pytest.raises(ParameterError, match=r"\(2, N, 3\)"):
        cf.stack_poses(np.array([0.7] * 3), PAPER, layers=2, coupled=False)
    with pytest.raises(ParameterError, match="2 input arrays"):
        cf.stack_poses([[0.7] * 3] * 3, PAPER, layers=2, coupled=False)
    with pytest.raises(ParameterError, match="branch"):
        cf.inverse_kinematics(0.05, 0.0, 0.0, PAPER, branch="sideways")
    with pytest.raises(ParameterError, match="uncoupled"):
        cf.inverse_kinematics(0.1, 0.0, 0.0, PAPER, layers=2, coupled=False)
    with pytest.raises(ParameterError, match="below pi"):
        cf.inverse_kinematics(0.05, 3.2, 0.0, PAPER)
    with pytest.raises(ParameterError, match="> 0"):
        cf.family_pose(-0.01, 0.0, 0.0)
    with pytest.raises(ParameterError, match="same length"):
        cf.inverse_kinematics([0.05, 0.06], [0.0, 0.1, 0.2], 0.0, PAPER)
    with pytest.raises(ParameterError, match="finite"):
        cf.inverse_kinematics(0.05, math.nan, 0.0, PAPER)
    with pytest.raises(ParameterError, match="not a rotation"):
        cf.project_to_family(np.diag([2.0, 1.0, 1.0, 1.0]))
