"""Forward kinematics refuses with its real cause and only advice that applies, and every
input has a bounded magnitude (issue 20).

Each cause (singularity, joint limit, assembly mode, no closure) is triggered by a case
made for it, and its message and data are checked against plain Pinocchio: the loop
gaps from the world placements of the loop frames, the joint values and URDF limits read
from the model, and the conditioning of the passive block from central finite
differences of those placements (tests/rsr_reference.py measures regularity the same
way). The seeded sweep at the end checks every refusal and every answer of random motor
sets the same way.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.solve import native, structure
from rsrkit.errors import (
    AssemblyModeError,
    ConvergenceError,
    JointLimitError,
    LimitError,
    ParameterError,
    SingularityError,
)
from rsrkit.limits import LIMIT_TOLERANCE, MAX_MAGNITUDE, MAX_SOLVER_ITERATIONS

from . import rsr_reference as rr

DOCS = Path(__file__).resolve().parents[1] / "docs"


@pytest.fixture(scope="module")
def single():
    return rsrkit.load("rsr_single")


@pytest.fixture(scope="module")
def double():
    return rsrkit.load("rsr_double")


@pytest.fixture(params=["native", "python"])
def path(request):
    """Both forward-kinematics paths: the native engine (when built) and pure Python."""
    if request.param == "native":
        if not native.available():
            pytest.skip(native.native_status())
        yield "native"
    else:
        with native.python_only():
            yield "python"


# -- plain Pinocchio: the independent checks ------------------------------------------------
def _gaps(mech, q: np.ndarray) -> np.ndarray:
    """Distance between the two frames of each loop at q [m] (the rsr loops are 3d)."""
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, q)
    ids = [
        (mech.model.getFrameId(c.frame_a), mech.model.getFrameId(c.frame_b)) for c in mech.closures
    ]
    return np.array(
        [np.linalg.norm(data.oMf[a].translation - data.oMf[b].translation) for a, b in ids]
    )


def _coupling_errors(mech, q: np.ndarray) -> np.ndarray:
    return np.array(
        [q[c.follower_q] - c.multiplier * q[c.leader_q] - c.offset for c in mech.couplings]
    )


def _value(mech, q: np.ndarray, joint: str) -> float:
    return float(q[mech.model.joints[mech.model.getJointId(joint)].idx_q])


def _limits(mech, joint: str) -> tuple[float, float]:
    iq = mech.model.joints[mech.model.getJointId(joint)].idx_q
    return float(mech.model.lowerPositionLimit[iq]), float(mech.model.upperPositionLimit[iq])


def _worst_outside(mech, q: np.ndarray) -> float:
    """How far the one-dof joint furthest outside its URDF limits is [rad]."""
    worst = 0.0
    for joint in mech.model.joints[1:]:
        if joint.nq != 1:
            continue
        lo = mech.model.lowerPositionLimit[joint.idx_q]
        hi = mech.model.upperPositionLimit[joint.idx_q]
        if np.isfinite(lo) and np.isfinite(hi) and lo < hi:
            worst = max(worst, lo - q[joint.idx_q], q[joint.idx_q] - hi)
    return worst


def _rcond(mech, q: np.ndarray) -> tuple[float, int]:
    """(sigma_min / sigma_max, size) of d(loop gap vectors / size, couplings)/d(passive v)
    with unit columns, by central finite differences of the loop frames' placements."""
    model = mech.model
    motor_v = {model.joints[model.getJointId(n)].idx_v for n in mech.actuation.motors}
    passive = [k for k in range(model.nv) if k not in motor_v]
    data = model.createData()
    ids = [(model.getFrameId(c.frame_a), model.getFrameId(c.frame_b)) for c in mech.closures]

    def residual(x):
        pin.framesForwardKinematics(model, data, x)
        gaps = [(data.oMf[a].translation - data.oMf[b].translation) / mech.scale for a, b in ids]
        return np.concatenate([*gaps, _coupling_errors(mech, x)])

    J = rr.central_differences(model, q, residual, passive)
    J /= np.linalg.norm(J, axis=0)
    s = np.linalg.svd(J, compute_uv=False)
    return float(s[-1] / s[0]), len(passive)


def _assert_singular(mech, q: np.ndarray) -> None:
    """rsrkit's measure is the LU's 1-norm estimate (never below the true 1-norm reciprocal
    condition), which bounds the 2-norm one: below the threshold means sigma_min /
    sigma_max below size x threshold."""
    ratio, n = _rcond(mech, q)
    assert ratio < n * mech.singular_rcond, (ratio, n)


def _assert_closed(mech, q: np.ndarray, tol: float = 1e-8) -> None:
    assert _gaps(mech, q).max() <= tol * mech.scale
    if mech.couplings:
        assert np.abs(_coupling_errors(mech, q)).max() <= tol


def _top(mech, q: np.ndarray) -> pin.SE3:
    data = mech.model.createData()
    pin.framesForwardKinematics(mech.model, data, q)
    return data.oMf[mech.model.getFrameId(mech.platform_names[-1])]


def _mirror(mech, motors) -> rr.Reference:
    """The designed (mirror) configuration, built without rsrkit's solvers."""
    layer = mech.design.layer
    return rr.reference(
        mech.model,
        rr.loops_of(mech),
        layer.base_radius,
        layer.link_length,
        motors,
        mech.design.layers,
        mech.design.coupled,
        mech.scale,
    )


def _in_designed_mode(mech, q: np.ndarray, motors) -> bool:
    ref = _mirror(mech, motors)
    return rr.pose_error(_top(mech, q), ref.top, mech.scale) <= 1e-6


# -- each cause, from a case made for it ------------------------------------------------------
@pytest.mark.parametrize("mode", ["any", None])
def test_a_singularity_is_named_with_its_conditioning_not_as_a_mode(double, path, mode):
    """rsr_double at motors (0, 0, 0): the loops close there, within the limits, at a forward
    singularity. It said "not in the requested mode (designed) ... pass mode='any'", even
    for mode='any'. The closed form's solution being the singular one, no continuation is
    tried (it could only stall before it): the refusal names that attempt alone."""
    with pytest.raises(SingularityError) as info:
        double.forward_kinematics([0.0, 0.0, 0.0], mode=mode)
    exc, text = info.value, str(info.value)
    assert "is singular" in text and "reciprocal condition" in text
    assert "mode='any'" not in text and "requested" not in text
    assert "continuation" not in text and "outside its limits" not in text
    assert "check_singularity=False" in text  # the advice given, and it applies:
    _assert_closed(double, exc.q)
    assert _worst_outside(double, exc.q) <= LIMIT_TOLERANCE
    assert exc.measure < double.singular_rcond
    _assert_singular(double, exc.q)
    sol = double.forward_kinematics([0.0, 0.0, 0.0], mode=mode, check_singularity=False)
    _assert_closed(double, sol.q)
    assert sol.rcond < double.singular_rcond


def test_a_limit_missed_at_a_singularity_is_named_as_the_singularity(double, path):
    """From a warm start, the only closed configuration rsr_double finds at (0, 0, 0) lies
    1.2e-9 rad past l2_input_2's lower limit, at a singularity: the refusal names both,
    and does not advise check_singularity=False, which alone would not return it."""
    warm = double.forward_kinematics([1.0, 0.5, 0.2])
    with pytest.raises(SingularityError) as info:
        double.forward_kinematics([0.0, 0.0, 0.0], q0=warm)
    exc, text = info.value, str(info.value)
    assert "is singular" in text and "misses a joint limit: joint l2_input_" in text
    assert "check_singularity=False" not in text and "mode='any'" not in text
    _assert_closed(double, exc.q)
    assert LIMIT_TOLERANCE < _worst_outside(double, exc.q) < 1e-8
    _assert_singular(double, exc.q)


def test_a_singular_motor_path_without_the_check_gives_no_advice_to_turn_it_off(double, path):
    """rsr_double at (0, 0, 1.60658) with check_singularity=False: the solve from the start
    does not close the loops and continuation stalls at a singularity (intermediate steps
    must stay regular even when the caller does not check): the refusal says so, and does
    not advise check_singularity=False, which was passed."""
    motors = [0.0, 0.0, 1.60657914]
    with pytest.raises(SingularityError) as info:
        double.forward_kinematics(motors, check_singularity=False, q0=double.q0, predict=False)
    exc, text = info.value, str(info.value)
    assert "no closed configuration was found there" in text and "ran into a singularity" in text
    assert "check_singularity=False" not in text and "mode='any'" not in text
    _assert_closed(double, exc.q, 1e-7)  # a continuation step, closed to its path tolerance
    _assert_singular(double, exc.q)
    # with the family's prediction (the default) the warm call falls back on it: an answer
    sol = double.forward_kinematics(motors, check_singularity=False, q0=double.q0)
    _assert_closed(double, sol.q, 1e-10)
    assert (
        _in_designed_mode(double, sol.q, motors)
        and _worst_outside(double, sol.q) <= LIMIT_TOLERANCE
    )


@pytest.fixture(scope="module")
def narrow(tmp_path_factory):
    """rsr_single with l1_passive_1 limited to [-2, pi]: the designed mode has
    l1_passive_1 = -input_1, so inputs above 2 rad put it outside."""
    folder = tmp_path_factory.mktemp("narrow") / "rsr_narrow"
    shutil.copytree(rsrkit.models_dir() / "rsr_single", folder)
    urdf = (folder / "robot.urdf").read_text()
    pattern = r'(<joint name="l1_passive_1".*?lower=")[^"]+(")'
    changed = re.sub(pattern, r"\g<1>-2.0\g<2>", urdf, count=1, flags=re.S)
    assert changed != urdf
    (folder / "robot.urdf").write_text(changed)
    return folder


@pytest.mark.parametrize("mode", ["any", None])
def test_a_joint_limit_is_named_with_the_joint_and_the_excess(narrow, path, mode):
    mech = rsrkit.load(narrow)
    assert _limits(mech, "l1_passive_1") == (-2.0, np.pi)
    with pytest.raises(JointLimitError) as info:
        mech.forward_kinematics([2.5, 1.0, 1.0], mode=mode)
    exc, text = info.value, str(info.value)
    assert (exc.joint, exc.lower, exc.upper) == ("l1_passive_1", -2.0, np.pi)
    assert exc.value == pytest.approx(-2.5, abs=1e-9) and exc.excess == pytest.approx(0.5, abs=1e-9)
    assert _value(mech, exc.q, "l1_passive_1") == exc.value  # at the configuration found
    _assert_closed(mech, exc.q)
    assert exc.requested == ("any" if mode == "any" else "designed")
    assert "joint l1_passive_1 = -2.5 is outside its limits [-2, 3.14159] by 0.5" in text
    assert "mode='any'" not in text and "singular" not in text
    assert "respect_limits=False" in text  # the advice given, and it applies:
    lifted = rsrkit.load(narrow, respect_limits=False).forward_kinematics(
        [2.5, 1.0, 1.0], mode=mode
    )
    assert _value(mech, lifted.q, "l1_passive_1") == pytest.approx(-2.5, abs=1e-9)


def test_a_mode_refusal_names_the_mode_asked_for_and_the_one_found(single, path):
    motors = [1.0, 1.2, 0.8]
    with pytest.raises(AssemblyModeError) as info:
        single.forward_kinematics(motors, mode="other")
    exc, text = info.value, str(info.value)
    assert not isinstance(exc, JointLimitError)
    assert (exc.requested, exc.reached) == ("other", "designed")
    assert "in the designed assembly mode, not the requested other" in text
    assert "the start is in the designed mode" in text  # why no path was followed
    _assert_closed(single, exc.q)
    assert _in_designed_mode(single, exc.q, motors)  # it really is the designed one
    assert "mode='any' to accept the designed one" in text  # the advice, and it applies:
    sol = single.forward_kinematics(motors, mode="any")
    assert sol.mode == "designed" and _in_designed_mode(single, sol.q, motors)
    warm = single.forward_kinematics([1.0, 1.0, 1.0])  # a warm start in the designed mode
    with pytest.raises(AssemblyModeError, match="the start is in the designed mode, so no motor"):
        single.forward_kinematics(motors, mode="other", q0=warm)


ROBOTS = Path(__file__).resolve().parent / "data" / "robots"


def test_a_branch_refusal_names_the_start_s_branch(path):
    """5bar_linkage_iso3d (no mode classifier): at (-2.074, -2.146) the solve from home
    closes the loops with the passive block's orientation reversed (across a singularity)
    and the continuation along the motor path stalls short of the motors; the refusal
    says so (not a mode it was never asked for) and its advice, mode='any', applies."""
    mech = rsrkit.load(ROBOTS / "5bar_linkage_iso3d")
    assert mech.designed_mode is None
    motors = [-2.074310087827426, -2.1459648271553395]
    with pytest.raises(AssemblyModeError) as info:
        mech.forward_kinematics(motors)
    exc, text = info.value, str(info.value)
    assert exc.requested == "branch" and not isinstance(exc, JointLimitError)
    assert "the loops close there only at configurations not confirmed on the start's" in text
    assert "crossed a singularity" in text and "continuation from home stalled" in text
    assert "designed" not in text and "is singular" not in text
    _assert_closed(mech, exc.q)
    sol = mech.forward_kinematics(motors, mode="any")
    _assert_closed(mech, sol.q)


def test_a_long_motor_step_keeps_the_start_s_branch(path):
    """drake_four_bar (no mode classifier, a continuous crank): from home (1.87 rad) to
    3.75 rad a direct solve jumps to the other branch; the answer is the one 400 small
    warm steps reach (the crank angle passes pi on the way, where its atan2 wraps)."""
    mech = rsrkit.load(ROBOTS / "drake_four_bar")
    target = 3.7501190580207493
    sol = mech.forward_kinematics([target])
    _assert_closed(mech, sol.q)
    chained = None
    for x in np.linspace(mech.motor_values(mech.q0)[0], target, 401)[1:]:
        chained = mech.forward_kinematics([x], q0=chained)
    assert _angle_gap(mech, sol.q, chained.q) < 1e-9
    again = mech.forward_kinematics([target - 2.0 * np.pi])  # the same crank angle
    assert _angle_gap(mech, again.q, sol.q) < 1e-9


def _angle_gap(mech, q1: np.ndarray, q2: np.ndarray) -> float:
    """Largest coordinate of q2 - q1 (Pinocchio's difference), angles modulo 2 pi."""
    return float(np.max(np.abs(np.angle(np.exp(1j * pin.difference(mech.model, q1, q2))))))


def test_motors_outside_the_workspace_are_a_convergence_error(path):
    """5bar_linkage at (0.787, -1.347): the independent reference's least squares cannot
    close the loops either (residual 0.17 m)."""
    from .reference import close_loops, load_reference

    mech = rsrkit.load(ROBOTS / "5bar_linkage")
    motors = np.array([0.7872636217464033, -1.3467732152344607])
    with pytest.raises(ConvergenceError) as info:
        mech.forward_kinematics(motors, mode="any")
    text = str(info.value)
    assert "no closed configuration was found" in text and "outside the workspace" in text
    assert "mode='any'" not in text and "respect_limits" not in text
    ref = close_loops(
        load_reference(ROBOTS / "5bar_linkage"), motors, q0=mech.q0, tol=1e-9 * mech.scale
    )
    assert not ref.success and ref.residual > 0.1


def test_a_warm_start_whose_paths_fail_falls_back_on_the_cold_prediction(path):
    """rsr_double with the limits lifted, motors tens of radians from home: the motor path
    from a warm start at home stalls at 18 % (it crosses the legs' singularities), which
    was refused as 'outside the workspace'; the cold call reaches it, and so does the warm
    call now, through the family's prediction, to the same pose."""
    mech = rsrkit.load("rsr_double", respect_limits=False)
    motors = [33.44829838933358, 41.979176732120955, 81.4455439604544]
    with pytest.raises(ConvergenceError, match=r"stalled at 18\.11 %"):
        mech.forward_kinematics(motors, q0=mech.q0, mode="any", predict=False)
    cold = mech.forward_kinematics(motors, mode="any")
    warm = mech.forward_kinematics(motors, q0=mech.q0, mode="any")
    _assert_closed(mech, warm.q)
    assert warm.mode == cold.mode == "designed"
    np.testing.assert_allclose(
        _top(mech, warm.q).homogeneous, _top(mech, cold.q).homogeneous, atol=1e-12
    )


# -- limits: one tolerance, the documented one -------------------------------------------------
def test_the_documented_limit_tolerance_is_the_code_s():
    text = (DOCS / "solvers.md").read_text()
    assert f"`rsrkit.limits.LIMIT_TOLERANCE` = {LIMIT_TOLERANCE:g} rad" in text
    assert f"`rsrkit.limits.MAX_MAGNITUDE` = {MAX_MAGNITUDE:g} rad" in text
    assert "(to 1e-10 rad" in text and LIMIT_TOLERANCE == 1e-10  # the motors' re-check


@pytest.mark.parametrize("side", ["lower", "upper"])
def test_motors_just_inside_the_tolerance_are_clamped_just_outside_refused(single, path, side):
    lo, hi, _ = single.motor_limits
    edge = lo[0] if side == "lower" else hi[0]
    out = -1.0 if side == "lower" else 1.0
    inside = np.array([edge + out * 0.9 * LIMIT_TOLERANCE, 1.0, 1.0])
    sol = single.forward_kinematics(inside, check_singularity=False)
    assert sol.motors[0] == edge  # clamped onto the limit
    assert _value(single, sol.q, "l1_input_1") == edge
    _assert_closed(single, sol.q)
    outside = np.array([edge + out * 1.1 * LIMIT_TOLERANCE, 1.0, 1.0])
    with pytest.raises(LimitError) as info:
        single.forward_kinematics(outside, check_singularity=False)
    exc = info.value
    assert (exc.joint, exc.index, exc.value) == ("l1_input_1", 0, outside[0])
    assert (exc.lower, exc.upper) == (lo[0], hi[0])
    assert exc.excess == pytest.approx(1.1 * LIMIT_TOLERANCE, rel=1e-3)
    assert "l1_input_1" in str(exc) and "outside its limits" in str(exc)
    with pytest.raises(LimitError, match=r"motor_rows\[1\]: motor l1_input_1"):
        single.forward_kinematics_batch([inside, outside], warm=False)
    batch = single.forward_kinematics_batch([inside], warm=False, check_singularity=False)
    assert batch.converged[0] and batch.q[0, 0] == edge


def test_a_limit_error_keeps_the_data_in_degrees_typed_without_deg(single):
    """`rsrkit fk --beta 40 45 50` (degrees typed as radians): the error carries what the
    command line needs to suggest --deg."""
    with pytest.raises(LimitError) as info:
        single.forward_kinematics([40.0, 45.0, 50.0])
    exc = info.value
    assert isinstance(exc, ParameterError)
    assert (exc.joint, exc.index, exc.value, exc.lower, exc.upper) == (
        "l1_input_1",
        0,
        40.0,
        0.0,
        np.pi,
    )
    assert exc.lower <= np.radians(40.0) <= exc.upper


# -- magnitudes: a named error, never numpy's --------------------------------------------------
@pytest.mark.parametrize("value", [1e20, 1e8, 1e300, -2e3])
def test_an_absurd_warm_start_is_refused_naming_the_value(double, path, value):
    q0 = np.full(double.nq, value)
    shown = re.escape(repr(value))
    with pytest.raises(
        ParameterError,
        match=rf"q0\[0\] \(joint l1_input_1\) = {shown} rad must lie within \+-1024 rad",
    ):
        double.forward_kinematics([1.0, 1.0, 1.0], q0=q0)
    with pytest.raises(ParameterError, match=r"q0\[0\]"):
        double.forward_kinematics_batch([[1.0, 1.0, 1.0]] * 3, q0=q0, warm=False)
    with pytest.raises(ParameterError, match=r"q0\[0\]"):
        double.forward_kinematics_batch([[1.0, 1.0, 1.0]] * 3, q0=q0, warm=True)


def test_wrapping_revolutes_of_a_warm_start_are_reduced_and_translations_refused(double, path):
    cold = double.forward_kinematics([1.0, 0.7, 1.3])
    iq = [double.model.joints[double.model.getJointId(f"l1_passive_{i}")].idx_q for i in (1, 2, 3)]
    assert all(
        _limits(double, f"l1_passive_{i}") == (-np.pi, np.pi) for i in (1, 2, 3)
    )  # a full turn
    q0 = double.q0.copy()
    q0[iq] = q0[iq] + 2.0 * np.pi * np.array([1e17, -3e15, 7e12])
    warm = double.forward_kinematics([1.0, 0.7, 1.3], q0=q0)
    np.testing.assert_allclose(
        _top(double, warm.q).homogeneous, _top(double, cold.q).homogeneous, atol=1e-12
    )
    _assert_closed(double, warm.q)
    platform = double.model.joints[double.model.getJointId("l1_platform_joint")].idx_q
    q0 = double.q0.copy()
    q0[platform] = 1e6
    with pytest.raises(
        ParameterError,
        match=rf"q0\[{platform}\] \(joint l1_platform_joint\) = 1000000.0 m must lie within",
    ):
        double.forward_kinematics([1.0, 0.7, 1.3], q0=q0)
    q0 = double.q0.copy()
    q0[platform + 3 : platform + 7] *= 3.0  # a quaternion of norm 3: normalized
    again = double.forward_kinematics([1.0, 0.7, 1.3], q0=q0)
    np.testing.assert_allclose(again.q, cold.q, atol=1e-9)
    q0[platform + 3 : platform + 7] *= 1e20
    with pytest.raises(
        ParameterError, match=r"joint l1_platform_joint, a quaternion\) has norm 3e\+20"
    ):
        double.forward_kinematics([1.0, 0.7, 1.3], q0=q0)


@pytest.mark.parametrize("value", [1e20, 1e8, -1025.0])
def test_motors_of_absurd_magnitude_are_refused_where_the_limits_are_lifted(path, value):
    mech = rsrkit.load("rsr_single", respect_limits=False)
    with pytest.raises(
        ParameterError,
        match=rf"motor l1_input_1 = {re.escape(repr(value))} rad must lie within \+-1024 rad",
    ):
        mech.forward_kinematics([value, 1.0, 1.0], mode="any")
    with pytest.raises(ParameterError, match=r"motor_rows\[1\]: motor l1_input_1"):
        mech.forward_kinematics_batch([[1.0, 1.0, 1.0], [value, 1.0, 1.0]], mode="any")
    sol = mech.forward_kinematics([100.0, 1.0, 1.0], mode="any")  # large but sane
    _assert_closed(mech, sol.q)
    assert _value(mech, sol.q, "l1_input_1") == 100.0


# -- complex values: a named error, never cast to their real part -----------------------------
def _complex(home: np.ndarray, kind: str) -> object:
    """Motor values with an imaginary part, as numpy would drop it (ComplexWarning only)."""
    first = complex(home[0], 5.0)
    return {
        "complex array": home + 5j,
        "zero imaginary part": home.astype(complex),
        "numpy complex in a list": [np.complex128(first), *home[1:]],
        "python complex in a list": [first, *home[1:]],
        "object array": np.array([np.complex128(first), *home[1:]], dtype=object),
    }[kind]


COMPLEX = (
    "complex array",
    "zero imaginary part",
    "numpy complex in a list",
    "python complex in a list",
    "object array",
)


@pytest.mark.parametrize("kind", COMPLEX)
def test_complex_values_are_refused_not_cast_to_their_real_part(double, kind):
    """Motors (one call and a batch's rows), a warm start and a target position with an
    imaginary part are the ParameterError of values that are not numbers."""
    home = double.motor_values(double.q0)
    motors = _complex(home, kind)
    names = r"\(l1_input_1, l1_input_2, l1_input_3\)"
    with (
        native.python_only(),
        pytest.raises(ParameterError, match=rf"motors must be 3 numbers {names} in rad or m, got"),
    ):
        double.forward_kinematics(motors)
    with pytest.raises(ParameterError, match=r"motor_rows must be an \(N, 3\) array of motor"):
        double.forward_kinematics_batch([home, motors])
    q0 = [*_complex(double.q0, kind)]
    with pytest.raises(ParameterError, match=rf"q0 must be {double.nq} numbers"):
        double.forward_kinematics(home, q0=q0)
    position = _complex(np.array([0.0, 0.0, 0.1]), kind)
    with pytest.raises(ParameterError, match="target position of l2_platform must be a sequence"):
        double.inverse_kinematics({"l2_platform": position})


@pytest.mark.skipif(not native.available(), reason=native.native_status())
def test_complex_motors_are_refused_on_the_native_path_too(double):
    """The native path hands complex motors to the Python path, which names them."""
    home = double.motor_values(double.q0)
    with pytest.raises(ParameterError, match="motors must be 3 numbers"):
        double.forward_kinematics(home + 5j)


def test_a_failed_linear_solve_becomes_a_singularity_error(single):
    mech = single.copy()

    def failing(Jp, r):
        raise np.linalg.LinAlgError("SVD did not converge")

    structure.structure_of(mech.closed_loop).step_solver = failing
    with (
        native.python_only(),
        pytest.raises(
            SingularityError,
            match="a linear solve of the constraint Jacobian failed \\(SVD did not converge\\)",
        ),
    ):
        mech.forward_kinematics([1.0, 1.1, 0.9], predict=False)


# -- the seeded sweep ---------------------------------------------------------------------------
def _sample(rng, lo, hi):
    """Motor sets within the limits, a third of the values on or near a limit (where the
    3-RSR legs are singular), so that both answers and refusals occur."""
    uniform = rng.uniform(lo, hi)
    edge = np.where(rng.random(lo.size) < 0.5, lo, hi)
    near = edge + np.where(edge == lo, 1.0, -1.0) * 10.0 ** rng.uniform(-9, -1, lo.size)
    pick = rng.integers(0, 6, lo.size)
    return np.where(pick == 0, edge, np.where(pick == 1, near, uniform))


#: (samples, fewest answers, singular and limit refusals expected) per swept model.
SWEPT = {"rsr_single": (100, 100, 10, 0), "rsr_double": (100, 100, 10, 0), "narrow": (40, 20, 3, 5)}


@pytest.mark.parametrize("name", sorted(SWEPT))
def test_every_refusal_of_a_seeded_sweep_states_a_cause_that_holds(name, request):
    """Random motor sets, each solved with mode='any' and mode='designed' (100 on each
    preset, 40 on rsr_single with l1_passive_1 limited to [-2, pi]): every refusal's cause
    checked at the configuration it names, every answer re-checked with plain Pinocchio."""
    mech = rsrkit.load(request.getfixturevalue("narrow") if name == "narrow" else name)
    samples, answers, singular, limits = SWEPT[name]
    lo, hi, _ = mech.motor_limits
    rng = np.random.default_rng(sorted(SWEPT).index(name) + 20)
    seen = {"answer": 0, "singular": 0, "limits": 0}
    for _ in range(samples):
        motors = _sample(rng, lo, hi)
        for mode in ("any", "designed"):
            try:
                sol = mech.forward_kinematics(motors, mode=mode)
            except SingularityError as exc:
                text = str(exc)
                assert "mode='any'" not in text and "requested" not in text, text
                _assert_closed(mech, exc.q, 1e-8 if "is singular" in text else 1e-7)
                _assert_singular(mech, exc.q)
                if "misses a joint limit" in text:  # the configuration found, outside a limit
                    assert _worst_outside(mech, exc.q) > LIMIT_TOLERANCE
                seen["singular"] += 1
                continue
            except JointLimitError as exc:
                text = str(exc)
                assert exc.requested == mode and "mode='any'" not in text, text
                assert _value(mech, exc.q, exc.joint) == exc.value
                assert (exc.lower, exc.upper) == _limits(mech, exc.joint)
                assert max(exc.lower - exc.value, exc.value - exc.upper) > LIMIT_TOLERANCE
                seen["limits"] += 1
                continue
            except AssemblyModeError as exc:
                assert mode == "designed" and exc.requested == "designed", str(exc)
                assert exc.reached != "designed" and not _in_designed_mode(mech, exc.q, motors)
                continue
            # any other error fails the test: no refusal here may be left unexplained
            seen["answer"] += 1
            assert sol.converged and np.array_equal(sol.motors, np.clip(motors, lo, hi))
            assert np.abs(mech.motor_values(sol.q) - motors).max() <= 1e-10
            _assert_closed(mech, sol.q, 1e-10)
            assert _worst_outside(mech, sol.q) <= LIMIT_TOLERANCE
            if sol.mode == "designed":
                ref = _mirror(mech, motors)
                tol = min(rr.POSE_TOL / max(min(ref.rcond, 1.0), 1e-12), rr.MAX_TOL)
                assert rr.pose_error(_top(mech, sol.q), ref.top, mech.scale) <= tol
            else:
                assert mode == "any"
    assert seen["answer"] >= answers and seen["singular"] >= singular, seen
    assert seen["limits"] >= limits, seen


@pytest.mark.parametrize("budget", [0, 10**12, MAX_SOLVER_ITERATIONS + 1, True, 2.5])
def test_an_iteration_budget_is_bounded(single, path, budget):
    with pytest.raises(
        ParameterError, match=rf"max_iter must be an integer in \[1, {MAX_SOLVER_ITERATIONS}\]"
    ):
        single.forward_kinematics([1.0, 1.0, 1.0], max_iter=budget)
    with pytest.raises(ParameterError, match="max_iter must be an integer"):
        single.forward_kinematics_batch([[1.0, 1.0, 1.0]], max_iter=budget)
    sol = single.forward_kinematics([1.0, 1.0, 1.0], max_iter=MAX_SOLVER_ITERATIONS)
    _assert_closed(single, sol.q)


def test_the_reported_line_with_rsrkit_native_0_gives_a_named_error():
    """The issue's reproduction as written, in a process with RSRKIT_NATIVE=0 (the other
    tests switch the engine off in-process): a ParameterError, not numpy's LinAlgError."""
    import os
    import subprocess
    import sys

    code = (
        "import numpy as np, rsrkit\n"
        "m = rsrkit.load('rsr_double')\n"
        "try:\n"
        "    m.forward_kinematics([1, 1, 1], q0=np.full(m.nq, 1e20))\n"
        "except rsrkit.RsrkitError as exc:\n"
        "    print(type(exc).__name__, exc)\n"
        "print(rsrkit.native_status())\n"
    )
    env = {**os.environ, "RSRKIT_NATIVE": "0"}
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr
    first, status = out.stdout.splitlines()[:2]
    assert first.startswith("ParameterError q0[0] (joint l1_input_1) = 1e+20 rad must lie within")
    assert status.startswith("pure-Python forward kinematics") and "Traceback" not in out.stderr


def test_a_solve_stalled_just_above_the_tolerance_says_so_and_what_accepts_it(path):
    """example-robot-data's cassie_v2 asked for tol=1e-10 (its 5-digit axes close these
    motors only to 5.5e-10 of its size): the solves stop making progress just above the
    tolerance, so the message says that and gives the tol that accepts the answer, with
    no max_iter advice (none used its budget; it said "need more than max_iter=1000");
    with that tol the call answers, closed. An attempt that used its whole budget does
    get the max_iter advice."""
    mech = rsrkit.load("cassie_v2")
    motors = [0.025146, -0.026421, 0.128085, 0.02098, -0.107134, 0.072319, 0.2608, 0.189416]
    motors += [-0.140747, -0.253084]
    with pytest.raises(ConvergenceError) as info:
        mech.forward_kinematics(motors, tol=1e-10, max_iter=1000)
    text = str(info.value)
    assert "every solve stopped making progress there" in text and "max_iter" not in text
    looser = float(re.search(r"tol=([0-9.e+-]+) accepts it", text).group(1))
    assert looser == 1e-9
    sol = mech.forward_kinematics(motors, tol=looser)
    _assert_closed(mech, sol.q, tol=looser)
    five_bar = rsrkit.load(ROBOTS / "5bar_linkage")
    outside = [0.7872636217464033, -1.3467732152344607]  # out of reach (see above)
    with pytest.raises(ConvergenceError, match=r"or need more than max_iter=1 iterations"):
        five_bar.forward_kinematics(outside, max_iter=1, mode="any")
