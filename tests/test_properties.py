"""Property-based tests: claims that must hold for every design and input, not one.

Designs range over R in [20, 100] mm and l / R in [0.5, 2] (both l < R and l > R, the
latter with the home pose past the knee crossing beta* = acos(R/l)); inputs range over
a box around home. Each property is checked against a reference computed apart from
the code under test: knee gaps measured on the frames, the inputs fed to FK, the rank
of the constraint Jacobian, the exception hierarchy.

Runs are bounded (``max_examples``, no deadline, no example database) and, by default,
derandomized so that CI sees the same examples every run; set
``HYPOTHESIS_PROFILE=explore`` to search more widely.

Mobility is computed here as nv - rank(constraint Jacobian) with an explicit SVD gap,
and compared with rsrkit.core.analysis.mobility (the DOF analysis), which must agree.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import rsrkit
from rsrkit.core.analysis.mobility import mobility as rsrkit_mobility
from rsrkit.errors import RsrkitError
from rsrkit.interop.mjcf import MjcfSettings, mjcf_xml
from rsrkit.rsr import closed_form
from rsrkit.rsr.kinematics import pose_ik, top_task

settings.register_profile(
    "ci",
    max_examples=25,
    deadline=None,
    database=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
settings.register_profile(
    "explore", parent=settings.get_profile("ci"), max_examples=300, derandomize=False
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

#: Smallest passive-block conditioning and knee-crossing margin [rad] counted as "away
#: from singularities".
RCOND_MIN = 2e-2
CROSSING_MARGIN = 0.05
#: Singular values below RANK_TOL * s_max count as zero; the others must stay above
#: GAP * s_max, so that the rank is not a matter of where the line is drawn.
RANK_TOL = 1e-10
GAP = 1e-6


@st.composite
def designs(draw) -> rsrkit.LayerParameters:
    """A valid layer: l < R with home in [25, 80] deg, or l > R with home past beta*."""
    R = draw(st.floats(0.02, 0.1))
    ratio = draw(st.floats(0.5, 2.0))
    l = ratio * R
    if l > R:
        crossing = math.acos(R / l)
        home = crossing + draw(st.floats(0.3, 0.8)) * (math.pi / 2 - crossing)
    else:
        home = math.radians(draw(st.floats(25.0, 80.0)))
    return rsrkit.LayerParameters(base_radius=R, link_length=l, home_input=home)


def offsets(size: int):
    return hnp.arrays(float, size, elements=st.floats(-0.25, 0.25))


_MECHANISMS: dict[tuple, rsrkit.Mechanism] = {}


def _build(params: rsrkit.LayerParameters, layers: int, coupled: bool) -> rsrkit.Mechanism:
    key = (params, layers, coupled)
    if key not in _MECHANISMS:
        _MECHANISMS[key] = rsrkit.build(params, layers=layers, coupled=coupled)
    return _MECHANISMS[key]


def _knee_gaps(mech: rsrkit.Mechanism, q: np.ndarray) -> np.ndarray:
    """Distance between each loop's two frames, measured on the frames themselves."""
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, q)
    return np.array(
        [
            np.linalg.norm(
                data.oMf[mech.model.getFrameId(c.frame_a)].translation
                - data.oMf[mech.model.getFrameId(c.frame_b)].translation
            )
            for c in mech.closures
        ]
    )


def _away_from_singularities(params, fk, beta) -> bool:
    if not fk.converged or fk.mode != "designed" or fk.rcond < RCOND_MIN:
        return False
    crossing = params.knee_crossing_input
    return crossing is None or bool(np.all(beta > crossing + CROSSING_MARGIN))


@given(
    params=designs(),
    layers=st.sampled_from([1, 2]),
    coupled=st.booleans(),
    extra=offsets(6),
)
def test_converged_means_closed(params, layers, coupled, extra):
    """Whenever FK says converged, every knee gap measured on the frames is within the
    tolerance, the motors sit exactly at the inputs, and the couplings hold."""
    mech = _build(params, layers, coupled)
    beta = params.home_input + extra[: len(mech.actuation.motors)]
    tol = 1e-12
    try:
        fk = mech.forward_kinematics(beta, tol=tol, raise_on_failure=False, check_singularity=False)
    except RsrkitError:
        assume(False)
    assume(fk.converged)
    assert fk.residual <= tol
    assert _knee_gaps(mech, fk.q).max() <= tol * (1 + 1e-9) + 1e-16
    np.testing.assert_array_equal(fk.q[mech.motor_q], beta)
    for c in mech.couplings:
        assert abs(fk.q[c.follower_q] - c.multiplier * fk.q[c.leader_q] - c.offset) <= tol


def _branch(mech: rsrkit.Mechanism, q: np.ndarray, beta: np.ndarray) -> str | None:
    """Which IK branch the bottom layer's inputs are on, from the knees on the frames.

    Knee i lies on its lower link's circle A_i + l (-cos b u_i + sin b z) and in the
    plane of the three knees n . x = d; that gives a cos b + b' sin b = c with two
    roots psi +- alpha, psi = atan2(b', a), so the other root is 2 psi - beta_i. A leg is
    inward when its knee is the one nearer the axis (larger cos). None: mixed legs, or
    the two roots too close to tell (the leg circle nearly tangent to the plane).
    """
    l = mech.design.layer.link_length
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, q)
    knees = np.array(
        [data.oMf[mech.model.getFrameId(c.frame_a)].translation for c in mech.closures[:3]]
    )
    n = np.cross(knees[1] - knees[0], knees[2] - knees[0])
    n /= np.linalg.norm(n) * np.sign(n[2])
    inward = []
    for i, b in enumerate(beta):
        u = np.array([math.cos(2 * math.pi * i / 3), math.sin(2 * math.pi * i / 3), 0.0])
        other = 2.0 * math.atan2(l * n[2], -l * (n @ u)) - b
        gap = math.cos(b) - math.cos(other)
        if abs(gap) < 0.05:
            return None
        inward.append(gap > 0)
    if all(inward):
        return "inward"
    return "outward" if not any(inward) else None


@given(params=designs(), layers=st.sampled_from([1, 2, 3]), extra=offsets(3))
def test_inverse_of_forward_is_identity(params, layers, extra):
    """IK(FK(beta)) = beta for coupled stacks, away from singularities, on the branch
    the inputs are on (read from the knees); the pose round trip holds as well."""
    mech = _build(params, layers, True)
    beta = params.home_input + extra
    try:
        fk = mech.forward_kinematics(beta, raise_on_failure=False, check_singularity=False)
    except RsrkitError:
        assume(False)
    assume(_away_from_singularities(params, fk, beta))
    branch = _branch(mech, fk.q, beta)
    assume(branch is not None)
    z, rx, ry = top_task(mech, fk.q)
    ik = mech.height_tilt_ik(z, rx, ry, branch=branch)
    np.testing.assert_allclose(ik.beta, beta, atol=1e-8)
    np.testing.assert_allclose(top_task(mech, ik.q), [z, rx, ry], atol=1e-11)
    # the full-pose variant lands on the same inputs
    full = pose_ik(mech, fk.top, branch=branch)
    np.testing.assert_allclose(full.beta, beta, atol=1e-8)


#: Counterexamples hypothesis found with RCOND_MIN = 1e-2 (l > R, tilt ~35-46 deg, rcond
#: ~0.01): Newton from the home inputs either stalled (case 1) or landed on a mixed-
#: branch solution while asked for "inward" (case 2), although the closed form gives the
#: inward inputs. The IK now backtracks and falls back to continuation along the task
#: path with a branch check; these cases stay as regression tests.
IK_COUNTEREXAMPLES = [
    pytest.param(0.0625, 0.109375, 1.1526274912941274, id="stalls-l=1.75R"),
    pytest.param(0.0625, 0.125, 1.24354709204596, id="mixed-branch-l=2R"),
]


@pytest.mark.parametrize(("R", "l", "home"), IK_COUNTEREXAMPLES)
def test_inverse_of_forward_known_counterexamples(R, l, home):
    params = rsrkit.LayerParameters(base_radius=R, link_length=l, home_input=home)
    mech = _build(params, 1, True)
    beta = np.array([home - 0.125, home, home])
    fk = mech.forward_kinematics(beta)
    assert fk.mode == "designed" and fk.rcond > 1e-2
    assert _branch(mech, fk.q, beta) == "inward"
    np.testing.assert_allclose(
        closed_form.inverse_kinematics(*top_task(mech, fk.q), params, branch="inward").beta[0],
        beta,
        atol=1e-9,
    )
    ik = mech.height_tilt_ik(*top_task(mech, fk.q), branch="inward")
    np.testing.assert_allclose(ik.beta, beta, atol=1e-8)


def _mobility(jacobian: np.ndarray, nv: int) -> int:
    s = np.linalg.svd(jacobian, compute_uv=False)
    big = s > RANK_TOL * s[0]
    assert np.all(s[big] > GAP * s[0]), f"no clear rank gap: {s / s[0]}"
    return nv - int(big.sum())


@given(
    params=designs(),
    layers=st.sampled_from([1, 2, 3]),
    coupled=st.booleans(),
    extra=offsets(9),
)
def test_mobility_away_from_singularities(params, layers, coupled, extra):
    """nv - rank(J) is 3 for coupled stacks (the paper's 2R1T, whatever N) and 3 N
    uncoupled, at every closed, well-conditioned configuration."""
    mech = _build(params, layers, coupled)
    beta = params.home_input + extra[: len(mech.actuation.motors)]
    try:
        fk = mech.forward_kinematics(beta, raise_on_failure=False, check_singularity=False)
    except RsrkitError:
        assume(False)
    assume(_away_from_singularities(params, fk, beta))
    J = mech.solver.constraint_jacobian(fk.q)
    expected = 3 if (coupled or layers == 1) else 3 * layers
    assert _mobility(J, mech.model.nv) == expected
    # rsrkit's DOF analysis agrees, and the motors determine the motion
    report = rsrkit_mobility(mech, fk.q)
    assert report.mobility == expected and report.actuation_ok
    if coupled or layers == 1:
        assert report.motion_type == "2R1T"


# -- no exception escapes but rsrkit's own ---------------------------------------------

_scalars = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-(10**30), 10**30),
    st.booleans(),
    st.none(),
    st.text(max_size=5),
    st.just(float("nan")),
    st.just(1e308),
)
_anything = st.one_of(
    _scalars,
    st.lists(_scalars, max_size=8),
    st.lists(st.lists(st.floats(allow_nan=True), max_size=4), max_size=4),
    hnp.arrays(
        float,
        hnp.array_shapes(min_dims=0, max_dims=3, max_side=4),
        elements=st.floats(allow_nan=True, allow_infinity=True),
    ),
    st.dictionaries(st.text(max_size=4), _scalars, max_size=3),
)


def _only_rsrkit_errors(call, *args, **kwargs):
    try:
        call(*args, **kwargs)
    except RsrkitError:
        pass


@pytest.fixture(scope="module")
def paper_single():
    return rsrkit.load("rsr_single")


@pytest.fixture(scope="module")
def paper_double():
    return rsrkit.load("rsr_double_uncoupled")


@given(
    fields=st.dictionaries(
        st.sampled_from(
            [
                "base_radius",
                "link_length",
                "platform_radius",
                "home_input",
                "link_radius",
                "knee_radius",
                "platform_thickness",
                "density",
                "input_limits",
                "passive_limits",
                "effort",
                "velocity",
            ]
        ),
        _anything,
        max_size=4,
    )
)
def test_parameters_raise_only_rsrkit_errors(fields):
    kwargs = {"base_radius": 0.045, "link_length": 0.04, **fields}
    _only_rsrkit_errors(rsrkit.LayerParameters, **kwargs)
    _only_rsrkit_errors(rsrkit.LayerParameters.from_dict, fields)


@given(layers=_anything, coupled=_anything, name=_anything)
def test_designs_and_names_raise_only_rsrkit_errors(layers, coupled, name):
    _only_rsrkit_errors(rsrkit.StackDesign, rsrkit.PAPER, layers=layers, coupled=coupled)
    _only_rsrkit_errors(rsrkit.preset, name)
    if not isinstance(name, str) or "/" not in name:  # never read the disk at random
        _only_rsrkit_errors(rsrkit.load, name if isinstance(name, str) else repr(name))


@given(beta=_anything, beta2=_anything, q0=_anything)
def test_forward_kinematics_raises_only_rsrkit_errors(paper_single, paper_double, beta, beta2, q0):
    for mech in (paper_single, paper_double):
        _only_rsrkit_errors(mech.forward_kinematics, beta)
        _only_rsrkit_errors(mech.forward_kinematics, beta, beta2)
        _only_rsrkit_errors(mech.forward_kinematics, [0.7, 0.8, 0.75], q0=q0)


@given(height=_anything, rx=_anything, ry=_anything, branch=_anything)
def test_inverse_kinematics_raises_only_rsrkit_errors(paper_single, height, rx, ry, branch):
    _only_rsrkit_errors(paper_single.height_tilt_ik, height, rx, ry)
    _only_rsrkit_errors(paper_single.height_tilt_ik, 0.06, 0.0, 0.0, branch=branch)


@given(target=_anything, frame=_anything)
def test_frame_inverse_kinematics_raises_only_rsrkit_errors(paper_single, target, frame):
    _only_rsrkit_errors(paper_single.inverse_kinematics, {"l1_platform": target})
    _only_rsrkit_errors(paper_single.inverse_kinematics, target)
    if isinstance(frame, str):
        _only_rsrkit_errors(paper_single.inverse_kinematics, {frame: [0.0, 0.0, 0.05]})


@given(beta=_anything, z=_anything, rx=_anything, layers=_anything)
def test_closed_form_raises_only_rsrkit_errors(beta, z, rx, layers):
    _only_rsrkit_errors(closed_form.layer_pose, beta, rsrkit.PAPER)
    _only_rsrkit_errors(closed_form.stack_poses, beta, rsrkit.PAPER, layers=layers)
    _only_rsrkit_errors(closed_form.inverse_kinematics, z, rx, 0.0, rsrkit.PAPER, layers=layers)
    _only_rsrkit_errors(closed_form.family_pose, z, rx, 0.0, layers=layers)
    _only_rsrkit_errors(closed_form.project_to_family, beta, layers=layers)


@given(q=_anything)
def test_configuration_queries_raise_only_rsrkit_errors(paper_single, q):
    _only_rsrkit_errors(paper_single.loop_residual, q)
    _only_rsrkit_errors(paper_single.platform_poses, q)
    _only_rsrkit_errors(rsrkit_mobility, paper_single, q)


@given(kp=_anything, timestep=_anything, solref=_anything, layers=st.integers(-2, 4))
def test_mjcf_export_raises_only_rsrkit_errors(kp, timestep, solref, layers):
    def export():
        design = rsrkit.StackDesign(rsrkit.PAPER, layers=layers)
        mjcf_xml(design, MjcfSettings(servo_kp=kp, timestep=timestep, equality_solref=solref))

    _only_rsrkit_errors(export)


def test_inputs_the_fuzzing_found_get_clear_messages(paper_single):
    """The cases the fuzzing above first found escaping as TypeError/ValueError/
    OverflowError/OSError/Boost.Python.ArgumentError, now ParameterError/UnknownNameError
    naming what was wrong."""
    P = rsrkit.ParameterError
    with pytest.raises(P, match="q must be 13 numbers"):
        paper_single.loop_residual("")
    with pytest.raises(P, match=r"q must have nq = 13 entries, got shape \(0,\)"):
        paper_single.platform_poses([])
    with pytest.raises(P, match="q must be finite"):
        paper_single.loop_residual(np.full(13, np.nan))
    with pytest.raises(P, match="q0 must be 13 numbers"):
        paper_single.forward_kinematics([0.7, 0.8, 0.75], q0={"a": 1})
    with pytest.raises(P, match="height, rx, ry must be numbers"):
        paper_single.height_tilt_ik(0.06, [], None)
    with pytest.raises(P, match=r"branch \[0\.0, 0\.0\] is not one of inward, outward"):
        paper_single.height_tilt_ik(0.06, 0.0, 0.0, branch=np.zeros(2))
    with pytest.raises(P, match=r"base_radius must be a finite number in \(0, 1024\]"):
        rsrkit.LayerParameters(base_radius=10**400, link_length=0.04)
    with pytest.raises(P, match="input_limits must be a pair"):
        rsrkit.LayerParameters(base_radius=0.045, link_length=0.04, input_limits=(0, 10**400))
    with pytest.raises(P, match=r"missing layer parameter\(s\) \['base_radius', 'link_length'\]"):
        rsrkit.LayerParameters.from_dict({})
    with pytest.raises(P, match="coupled must be True or False"):
        rsrkit.StackDesign(rsrkit.PAPER, layers=2, coupled=np.array([1, 0]))
    with pytest.raises(P, match="coupled must be True or False"):
        closed_form.stack_poses([0.7] * 3, rsrkit.PAPER, layers=2, coupled=np.ones(3))
    with pytest.raises(rsrkit.UnknownNameError, match="unknown preset"):
        rsrkit.preset([])
    with pytest.raises(rsrkit.UnknownNameError, match="unknown model"):
        rsrkit.load("x" * 5000)  # the OS refuses the name (ENAMETOOLONG)
    with pytest.raises(P, match="equality_solref must be 2 positive numbers"):
        MjcfSettings(equality_solref=0.0)


@given(q=_anything, name=_scalars, amplitude=_scalars, centre=_anything)
def test_analysis_functions_raise_only_rsrkit_errors(paper_single, q, name, amplitude, centre):
    from rsrkit.core.analysis import singularity
    from rsrkit.core.solve import conditioning
    from rsrkit.rsr import finite_screws, sweep, workspace_slice

    _only_rsrkit_errors(singularity.singularity_measures, paper_single, q)
    _only_rsrkit_errors(singularity.singularity_measures, paper_single, paper_single.q0, name)
    _only_rsrkit_errors(rsrkit_mobility, paper_single, None, platform=name)
    _only_rsrkit_errors(conditioning.passive_singular_values, paper_single, q)
    _only_rsrkit_errors(sweep.sweep_input_values, paper_single, 5, amplitude, amplitude, centre)
    _only_rsrkit_errors(workspace_slice.workspace_slice, paper_single, amplitude, 2, centre)
    _only_rsrkit_errors(finite_screws.displacement, q)
    _only_rsrkit_errors(finite_screws.screw_product, q, centre)
