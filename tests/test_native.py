"""The native forward-kinematics engine gives the Python solver's answers, and its absence
is survivable.

The reference is rsrkit's pure-Python solver (``native.python_only()``), which the
reliability sweeps check against independent references: on seeded cold, warm and
q0-array sweeps of 3-RSR stacks and corpus robots, every call the engine finishes must
return the Python path's configuration (to 1e-12 in radians and mechanism sizes), mode,
iteration count, conditioning, tangent and frames, and the engine must finish most
calls (else the comparison would be empty). Calls it hands back run the Python path by
construction. The batch must equal a loop of single calls; with ``RSRKIT_NATIVE=0`` or
without the compiled module rsrkit says so in one line and still solves.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.solve import native
from rsrkit.core.solve.options import FKOptions
from rsrkit.rsr import native as rsr_native

ROBOTS = Path(__file__).resolve().parent / "data" / "robots"
MJCF = Path(__file__).resolve().parent / "data" / "robots_mjcf"
needs_native = pytest.mark.skipif(
    not native.available(), reason=f"no native engine: {native.native_status()}"
)


def _stack(name: str) -> rsrkit.Mechanism:
    if name == "eq9_double":
        return rsrkit.build(rsrkit.PAPER_EQ9, layers=2)
    if name == "three_layers":
        return rsrkit.build(rsrkit.PAPER, layers=3)
    return rsrkit.load(name)


#: (mechanism, motor spread of the cold sweep [rad or sizes], samples)
CASES = {
    "rsr_single": (lambda: rsrkit.load("rsr_single"), 0.3, 40),
    "rsr_double": (lambda: rsrkit.load("rsr_double"), 0.3, 30),
    "rsr_double_uncoupled": (lambda: rsrkit.load("rsr_double_uncoupled"), 0.2, 20),
    "eq9_double": (lambda: _stack("eq9_double"), 0.3, 30),
    "three_layers": (lambda: _stack("three_layers"), 0.2, 15),
    "5bar_linkage": (lambda: rsrkit.load(ROBOTS / "5bar_linkage"), 0.1, 20),
    "digit_like_2legs": (lambda: rsrkit.load(ROBOTS / "digit_like_2legs"), 0.05, 8),
    "cassie_like": (lambda: rsrkit.load(ROBOTS / "cassie_like"), 0.05, 10),
    "robot_delta": (lambda: rsrkit.load(ROBOTS / "robot_delta"), 0.1, 15),
    "drake_four_bar": (lambda: rsrkit.load(ROBOTS / "drake_four_bar"), 0.3, 15),
    # 6d loops (the exact Jacobian of log6)
    "5bar_linkage_iso6d": (lambda: rsrkit.load(ROBOTS / "5bar_linkage_iso6d"), 0.1, 20),
    "digit_like_2legs_6D": (lambda: rsrkit.load(ROBOTS / "digit_like_2legs_6D"), 0.05, 8),
    # a floating base and rods spinning about their axes (columns of round-off size)
    "menagerie_cassie": (
        lambda: rsrkit.load(MJCF / "menagerie_agility_cassie" / "cassie.xml"),
        0.02,
        6,
    ),
    "menagerie_robotiq_2f85": (
        lambda: rsrkit.load(MJCF / "menagerie_robotiq_2f85" / "2f85.xml"),
        0.05,
        8,
    ),
}


@pytest.fixture(scope="module")
def mechanisms():
    return {}


def _mech(mechanisms, name):
    if name not in mechanisms:
        mechanisms[name] = CASES[name][0]()
    return mechanisms[name]


def _python(mech, motors, **options):
    """The Python path's answer, or the type of the error it raises."""
    with native.python_only():
        try:
            return mech.forward_kinematics(motors, **options)
        except rsrkit.RsrkitError as exc:
            return type(exc)


def _native(mech, motors, q0=None, predict=True, frames=None, mode=None, check=True):
    """The engine's answer, the type of the error it words from its attempts, or None
    (handed back to the Python path)."""
    options = FKOptions(q0=q0, frames=frames, mode=mode, check_singularity=check, predict=predict)
    try:
        return native.solve(mech.closed_loop, motors, options)
    except rsrkit.RsrkitError as exc:
        return type(exc)


def _same_outcome(mech, fast, slow, where: str) -> None:
    """The engine's answer or refusal is the Python one (a refusal: the same error)."""
    if isinstance(fast, type):
        assert slow is fast, f"{where}: the engine refused ({fast.__name__}), Python: {slow}"
    else:
        _same(mech, fast, slow, where)


def _same(mech, fast, slow, where: str) -> None:
    """The engine's answer equals the Python one."""
    assert not isinstance(slow, type), f"{where}: Python refused ({slow.__name__}), native solved"
    dq = pin.difference(mech.model, slow.q, fast.q) / mech.velocity_units
    assert np.max(np.abs(dq)) <= 1e-12, f"{where}: q differs by {np.max(np.abs(dq)):.3g}"
    np.testing.assert_array_equal(fast.motors, slow.motors)
    assert fast.mode == slow.mode and fast.converged and slow.converged, where
    assert fast.iterations == slow.iterations, where
    assert fast.within_limits == slow.within_limits and fast.sign == slow.sign, where
    assert fast.idle == slow.idle, where
    if abs(fast.rcond - slow.rcond) > 1e-9 * max(1.0, slow.rcond):
        # The LU's rcond is Hager's estimate, which depends on the pivot order, and equal
        # pivots (the 3-RSR's symmetric poses) may be taken in either order: both must then
        # be valid estimates of the exact 1-norm rcond (never below it, within 3x).
        exact = _exact_rcond(mech, slow.q)
        for rcond in (fast.rcond, slow.rcond):
            assert exact * (1 - 1e-9) <= rcond <= 3 * exact, f"{where}: rcond {rcond} vs {exact}"
    np.testing.assert_allclose(fast.tangent, slow.tangent, rtol=0, atol=1e-9, err_msg=where)
    assert fast.residual <= mech.tolerance * mech.scale
    assert list(fast.frames) == list(slow.frames), where
    for name, M in slow.frames.items():
        err = pin.log6(M.actInv(fast.frames[name])).vector
        assert np.max(np.abs(err[:3])) / mech.scale <= 1e-11, where
        assert np.max(np.abs(err[3:])) <= 1e-11, where
    if slow.last_correction is None:
        assert fast.last_correction is None, where
    else:
        np.testing.assert_allclose(fast.last_step, slow.last_step, atol=1e-15, err_msg=where)
        np.testing.assert_allclose(
            fast.last_correction, slow.last_correction, atol=1e-11, err_msg=where
        )


def _exact_rcond(mech, q) -> float:
    """1 / (|A|_1 |A^-1|_1) of the square passive block with unit columns at q."""
    J = mech.solver.constraint_jacobian(q) * mech.row_weights[:, None]
    A = J[:, mech.passive.passive_v]
    A = A / np.linalg.norm(A, axis=0)
    assert mech.passive.square
    return float(1.0 / (np.linalg.norm(A, 1) * np.linalg.norm(np.linalg.inv(A), 1)))


def _home_motors(mech) -> np.ndarray:
    return mech.motor_values(mech.q0)


def _cold_motors(mech, spread, samples, seed):
    rng = np.random.default_rng(seed)
    lo, hi = mech.motor_bounds
    steps = rng.uniform(-spread, spread, (samples, len(mech.actuation.motors)))
    return np.clip(_home_motors(mech) + steps * mech.motor_units, lo, hi)


@needs_native
@pytest.mark.parametrize("name", list(CASES))
def test_the_engine_returns_the_python_answer_on_seeded_sweeps(mechanisms, name):
    mech = _mech(mechanisms, name)
    _, spread, samples = CASES[name]
    finished = total = 0
    # cold (with and without the family's prediction) and from a configuration array
    for k, motors in enumerate(_cold_motors(mech, spread, samples, seed=7)):
        for options in ({}, {"predict": False}, {"q0": mech.q0.copy()}):
            total += 1
            fast = _native(mech, motors, **options)
            if fast is None:
                continue
            finished += 1
            slow = _python(mech, motors, **options)
            _same_outcome(mech, fast, slow, f"{name} cold #{k} {options}")
    # warm along a path (the second-order predictor engaged), from each path's solutions
    rng = np.random.default_rng(11)
    lo, hi = mech.motor_bounds
    direction = rng.normal(size=len(mech.actuation.motors))
    direction *= 0.004 / np.linalg.norm(direction)
    start = _python(mech, _home_motors(mech))
    assert not isinstance(start, type)
    previous = start
    for k in range(12):
        motors = np.clip(previous.motors + direction * mech.motor_units * (1 + 0.1 * k), lo, hi)
        slow = _python(mech, motors, q0=previous)
        fast = _native(mech, motors, q0=previous)
        total += 1
        if fast is not None:
            finished += 1
            _same_outcome(mech, fast, slow, f"{name} warm step {k}")
        if isinstance(slow, type):
            break
        previous = slow
    assert finished >= 0.8 * total, f"{name}: the engine finished only {finished}/{total} calls"


@needs_native
def test_the_engine_hands_back_what_it_cannot_finish_and_the_answer_stays_pythons():
    """Inputs the Python path refuses or solves by continuation: bad input is handed back
    and stays the Python error, a refusal raises the Python path's error class (worded
    from the engine's attempts); a continuation the engine finishes itself (it runs the
    continuation in C++) must be the Python answer, else it is handed back too."""
    eq9 = _stack("eq9_double")
    beta = [0.4044598249906142, 1.0143430597395557, 0.23891763521930776]  # needs continuation
    slow = _python(eq9, beta, predict=False)
    fast = _native(eq9, beta, predict=False)
    if fast is not None:
        _same_outcome(eq9, fast, slow, "eq9 continuation input")
    single = rsrkit.load("rsr_single")
    _, hi, _ = single.motor_limits
    # outside the limits, NaN: handed back, and the full call raises the Python error
    for bad in ([np.nan, 0.7, 0.7], [hi[0] + 0.1, 0.7, 0.7]):
        assert _native(single, bad, predict=False) is None
        with pytest.raises(rsrkit.ParameterError):
            single.forward_kinematics(bad)
    # a forward singularity: refused by both (paper_eq9's knee crossing, beta* = 55.04 deg)
    eq9_single = rsrkit.build(rsrkit.PAPER_EQ9, layers=1)
    star = float(np.arccos(rsrkit.PAPER_EQ9.base_radius / rsrkit.PAPER_EQ9.link_length))
    refused = _python(eq9_single, [star] * 3)
    assert refused is rsrkit.SingularityError
    assert _native(eq9_single, [star] * 3) is refused
    # mode="any" and frames= are honoured
    motors = _home_motors(single) + 0.1
    fast = _native(single, motors, mode="any", frames=("l1_platform",))
    slow = _python(single, motors, mode="any", frames=("l1_platform",))
    _same(single, fast, slow, "mode=any, frames")


@needs_native
def test_the_engine_uses_the_models_own_singularity_threshold():
    """Cassie's knee-spring loops keep the passive block at rcond ~1.3e-7 everywhere, so the
    model sets 1e-8: the engine must solve it (not refuse it as singular at the default
    1e-6), and its answers are the Python ones. q and the tangent are not compared to
    1e-12 here: along the near-singular spring direction two closures to the floating-point
    floor differ by round-off over 1e-7 (up to 6e-11); what is compared is what the
    conditioning does not blur: closure, motors, iterations, conditioning and the feet."""
    cassie = rsrkit.load_example_robot("cassie")
    assert cassie.singular_rcond < 1e-6
    for k, motors in enumerate(_cold_motors(cassie, 0.05, 6, seed=7)):
        fast, slow = _native(cassie, motors), _python(cassie, motors)
        assert fast is not None, f"cassie #{k}: handed back"
        assert not isinstance(slow, type), f"cassie #{k}: Python refused ({slow.__name__})"
        assert cassie.singular_rcond <= fast.rcond < 1e-6
        # the smallest singular value of a block conditioned 1e7, at two q that differ by
        # round-off over 1e-7: equal to 1e-6 of itself (seen: 4e-8)
        assert abs(fast.rcond - slow.rcond) <= 1e-6 * slow.rcond, f"cassie #{k}"
        assert fast.iterations == slow.iterations and fast.mode == slow.mode
        loop = cassie.solver.loop_residual(fast.q)  # re-checked by the Python solver's residual
        assert np.max(np.abs(loop)) <= cassie.tolerance * cassie.scale
        np.testing.assert_allclose(cassie.motor_values(fast.q), slow.motors, rtol=0, atol=1e-12)
        for name, M in slow.frames.items():
            err = pin.log6(M.actInv(fast.frames[name])).vector
            assert np.max(np.abs(err[:3])) / cassie.scale <= 1e-11, f"cassie #{k} {name}"
            assert np.max(np.abs(err[3:])) <= 1e-11, f"cassie #{k} {name}"


@needs_native
def test_the_batch_equals_a_loop_of_single_calls():
    for mech in (rsrkit.load("rsr_double"), rsrkit.load(ROBOTS / "digit_like_2legs")):
        home = _home_motors(mech)
        t = np.linspace(0.0, 1.0, 40)[:, None]
        rng = np.random.default_rng(3)
        path = home + 0.05 * np.sin(2 * np.pi * t + rng.uniform(0, 6, home.size)) * mech.motor_units
        lo, hi = mech.motor_bounds
        path = np.clip(path, lo, hi)
        batch = mech.forward_kinematics_batch(path, warm=True)
        assert batch.native_rows >= 0.9 * (len(path) - 1)
        previous = None
        for i, motors in enumerate(path):
            single = mech.forward_kinematics(motors, q0=previous)
            dq = pin.difference(mech.model, single.q, batch.q[i]) / mech.velocity_units
            assert np.max(np.abs(dq)) <= 1e-12, f"{mech.name} warm row {i}"
            assert batch.converged[i] and batch.iterations[i] == single.iterations
            assert batch.modes[batch.mode[i]] == single.mode
            for name, M in single.frames.items():
                assert np.allclose(batch.placement(i, name).homogeneous, M.homogeneous, atol=1e-12)
            previous = single
        cold = mech.forward_kinematics_batch(path, warm=False, threads=2)
        for i, motors in enumerate(path):
            single = mech.forward_kinematics(motors)
            dq = pin.difference(mech.model, single.q, cold.q[i]) / mech.velocity_units
            assert np.max(np.abs(dq)) <= 1e-12, f"{mech.name} independent row {i}"
            assert cold.iterations[i] == single.iterations and cold.converged[i]


def test_a_batch_reports_failed_rows_and_refuses_bad_rows():
    eq9 = rsrkit.build(rsrkit.PAPER_EQ9, layers=1)
    star = float(np.arccos(rsrkit.PAPER_EQ9.base_radius / rsrkit.PAPER_EQ9.link_length))
    rows = [[1.2, 1.25, 1.3], [star, star, star], [1.3, 1.3, 1.25]]
    batch = eq9.forward_kinematics_batch(rows, warm=False, threads=1)
    assert list(batch.converged) == [True, False, True]
    assert list(batch.reasons) == [1] and "singular" in batch.reasons[1].lower()
    single = rsrkit.load("rsr_single")
    with pytest.raises(rsrkit.ParameterError, match=r"motor_rows\[1\]"):
        single.forward_kinematics_batch([[0.7, 0.7, 0.7], [0.7, np.nan, 0.7]])
    with pytest.raises(rsrkit.ParameterError, match="shape"):
        single.forward_kinematics_batch([[0.7, 0.7]])
    with pytest.raises(rsrkit.ParameterError, match="threads"):
        single.forward_kinematics_batch([[0.7, 0.7, 0.7]], threads=0)
    with pytest.raises(rsrkit.ParameterError, match="mode"):
        single.forward_kinematics_batch([[0.7, 0.7, 0.7]], mode="sideways")


@needs_native
@pytest.mark.parametrize("warm", [False, True])
def test_a_row_the_batch_engine_failed_is_not_solved_natively_again(warm, monkeypatch):
    """The batch engine runs a row's whole native solve, continuations included; a row it
    refuses is not solved again (a single native call from the same start would repeat
    the same work): an independent batch reports the engine's last attempt, a warm chain
    the Python solver's failure. A single call refuses it too."""
    eq9 = rsrkit.build(rsrkit.PAPER_EQ9, layers=1)
    star = float(np.arccos(rsrkit.PAPER_EQ9.base_radius / rsrkit.PAPER_EQ9.link_length))
    rows = [[1.2, 1.25, 1.3], [star, star, star], [1.3, 1.3, 1.25]]
    calls = []
    real = native.solve
    monkeypatch.setattr(native, "solve", lambda *a, **k: calls.append(a[1]) or real(*a, **k))
    batch = eq9.forward_kinematics_batch(rows, warm=warm, threads=1)
    assert list(batch.converged) == [True, False, True]
    assert batch.reasons[1].startswith("singular: reciprocal condition ")
    assert ("continuation" if warm else "the last attempt of the native solve") in batch.reasons[1]
    assert not any(np.array_equal(np.asarray(m, dtype=float), rows[1]) for m in calls)
    with pytest.raises(rsrkit.SingularityError):
        eq9.forward_kinematics(rows[1])
    for i in (0, 2):  # the rows around it: the single calls' answers
        single = eq9.forward_kinematics(rows[i])
        assert np.abs(pin.difference(eq9.model, single.q, batch.q[i])).max() < 1e-12


@needs_native
@pytest.mark.parametrize("robot", ["rsr_double", "digit_like_2legs"])
def test_an_independent_batch_gives_the_same_rows_on_any_number_of_threads(robot):
    """The engine spreads an independent batch's rows over its own threads, each taking
    the next rows from a shared counter: every row, failed ones (singular poses mixed in)
    included, must come out exactly as on one thread, also while another Python thread
    runs a batch of the same engine."""
    mech = rsrkit.load(robot if robot.startswith("rsr") else ROBOTS / robot)
    rows = _cold_motors(mech, 0.3 if robot.startswith("rsr") else 0.1, 300, seed=8)
    if robot == "rsr_double":  # two legs flat in the base plane: refused as singular
        rows[::37] = [0.8284, 0.0, 0.0]
    serial = mech.forward_kinematics_batch(rows, warm=False, threads=1)
    if robot == "rsr_double":
        assert not serial.converged[::37].any() and serial.converged.sum() >= 250
    others: dict[int, object] = {}

    def work(k: int) -> None:
        others[k] = mech.forward_kinematics_batch(rows, warm=False, threads=3)

    side = threading.Thread(target=work, args=(0,))
    side.start()
    others[1] = mech.forward_kinematics_batch(rows, warm=False, threads=2)
    side.join()
    for batch in others.values():
        for field in ("q", "residual", "iterations", "converged", "mode", "rcond", "positions"):
            np.testing.assert_array_equal(getattr(batch, field), getattr(serial, field), field)
        assert batch.reasons == serial.reasons
        assert batch.native_rows == serial.native_rows


@needs_native
def test_damped_steps_near_a_singularity_give_the_python_answers():
    """Near the double layer's singular pose (two legs flat in the base plane) the steps
    from a tangent start or a warm start are damped least squares: the engine's (a QR of
    the block stacked on sqrt(lambda) I) and the Python solver's (an SVD) must agree on
    every answer and every failure; their answers to within 1e-9 rad (both close the
    loops to 1e-10 relative)."""
    mech = rsrkit.load("rsr_double")
    rng = np.random.default_rng(4)
    singular = np.array([0.8284, 0.0, 0.0])
    damped = 0
    for spread in (1e-7, 1e-5, 1e-3, 1e-1):
        for motors in np.abs(singular + rng.normal(0.0, spread, (8, 3))):
            nearby = mech.forward_kinematics(np.abs(motors + 0.05), check_singularity=False)
            for start in ({"predict": False}, {"q0": nearby.q}):
                options = {"check_singularity": False, "raise_on_failure": False, **start}
                fast = mech.forward_kinematics(motors, **options)
                with native.python_only():
                    reference = mech.forward_kinematics(motors, **options)
                assert fast.converged == reference.converged, (motors, start)
                damped += fast.iterations >= 10
                if fast.converged:
                    dq = pin.difference(mech.model, fast.q, reference.q)
                    assert np.abs(dq).max() <= 1e-9, (motors, start)
    assert damped >= 10  # the damped regime was reached


@needs_native
def test_alternating_models_each_solve_on_their_own_engine():
    """native.solve remembers the last model's engine: calls that alternate between models
    of other sizes must each be solved on their own (checked against the Python path), and
    the memory must not keep a model alive."""
    import dataclasses
    import gc
    import weakref

    wide = rsrkit.build(dataclasses.replace(rsrkit.PAPER, base_radius=0.06), layers=1)
    models = (rsrkit.load("rsr_single"), wide, rsrkit.load("rsr_single"))
    motors = _home_motors(models[0]) + 0.1
    for _ in range(2):
        for mech in models:
            fast = mech.forward_kinematics(motors)
            with native.python_only():
                reference = mech.forward_kinematics(motors)
            dq = pin.difference(mech.model, fast.q, reference.q)
            assert np.abs(dq).max() <= 1e-9
    paper = models[0].forward_kinematics(motors).q
    assert not np.allclose(wide.forward_kinematics(motors).q, paper)  # two geometries
    gone = weakref.ref(wide.closed_loop)  # the last model solved: the one remembered
    del wide, models, mech
    gc.collect()
    assert gone() is None


@needs_native
def test_copies_get_their_own_engine_and_threads_agree():
    mech = rsrkit.load("rsr_single")
    mech.forward_kinematics(_home_motors(mech))
    twin = mech.copy()
    assert native.engine_of(twin) is not native.engine_of(mech)
    motors = _cold_motors(mech, 0.3, 40, seed=5)
    expected = [mech.forward_kinematics(m).q for m in motors]
    results: dict[int, list] = {}

    def work(k: int, target) -> None:
        results[k] = [target.forward_kinematics(m).q for m in motors]

    threads = [threading.Thread(target=work, args=(k, m)) for k, m in enumerate((mech, twin, mech))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(3):
        np.testing.assert_array_equal(np.array(results[k]), np.array(expected))


@needs_native
def test_the_engine_spec_refuses_unknown_missing_and_mistyped_fields():
    mech = rsrkit.load("rsr_single")
    spec = native._spec(mech)
    fields = {name: getattr(spec, name) for name in type(spec).FIELDS}
    assert len(fields) == 36 and fields["predictor"] is not None  # the family's capsule
    EngineSpec = type(spec)
    EngineSpec(**fields)  # the values read back build it again
    with pytest.raises(TypeError, match="EngineSpec has no field 'scal'"):
        EngineSpec(**fields, scal=1.0)
    with pytest.raises(TypeError, match=r"misses the field\(s\) rank, scale$"):
        EngineSpec(**{k: v for k, v in fields.items() if k not in ("rank", "scale")})
    for name, value, expected in (
        ("rank", 1.5, "an int"),
        ("square", 1, "a bool"),
        ("q_home", [[0.0]], "a 1-D float array"),
        ("predictor", object(), "None or a PyCapsule named rsrkit.predictor"),
    ):
        with pytest.raises(TypeError, match=f"EngineSpec.{name}: expected {expected}"):
            EngineSpec(**{**fields, name: value})
    with pytest.raises(AttributeError):
        spec.typo = 1.0


def test_a_module_of_another_calling_convention_is_refused(tmp_path):
    from rsrkit._native import header_abi

    header = Path(native.__file__).parent / "engine_abi.hpp"
    assert native.ABI == header_abi(header, "RSRKIT_FK_ENGINE_ABI") > 0
    if native._switch.module is not None:
        assert native._switch.module.ABI == native.ABI  # the number the module was compiled with
    stale = type("Stale", (), {"ABI": native.ABI - 1, "PINOCCHIO_VERSION": pin.__version__})
    module, status = native._load({}, lambda name: stale)
    assert module is None
    assert status == "the compiled module is from another rsrkit version: reinstall rsrkit"
    assert header_abi(tmp_path / "missing.hpp", "RSRKIT_FK_ENGINE_ABI") is None


def test_a_module_built_against_another_pinocchio_is_refused():
    """One rule in rsrkit._native for every compiled module that links Pinocchio."""
    from rsrkit.core.dynamics import native as sim_native

    for loader, abi in ((native, native.ABI), (sim_native, sim_native.ABI)):
        other = type("Other", (), {"ABI": abi, "PINOCCHIO_VERSION": "0.0.1"})
        module, status = loader._load({}, lambda name, m=other: m)
        assert module is None
        assert status == (
            f"built against pinocchio 0.0.1, running {pin.__version__}: "
            "reinstall rsrkit to rebuild it"
        )


def test_without_the_engine_rsrkit_says_so_once_and_solves_in_python(capsys):
    def missing(name):
        raise ImportError(f"No module named {name!r}")

    module, status = native._load({}, missing)
    # a module that is there but does not load, or the build's own line when it made none
    # (an install without a compiler)
    record = (native._HERE / "BUILD_STATUS").read_text().strip()
    expected = record if record.startswith("not built") else "does not load"
    assert module is None and expected in status
    module, status = native._load({"RSRKIT_NATIVE": "0"})
    assert module is None and status == "disabled by RSRKIT_NATIVE=0"
    code = (
        "import numpy as np, rsrkit; from rsrkit.core.solve import native; "
        "print(native.native_status()); m = rsrkit.load('rsr_single'); "
        "s = m.forward_kinematics([0.7, 0.8, 0.9]); print(s.converged, s.mode); "
        "print(repr(m.forward_kinematics_batch([[0.7, 0.8, 0.9]] * 3).native_rows))"
    )
    env = {**os.environ, "RSRKIT_NATIVE": "0"}
    done = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    )
    lines = done.stdout.splitlines()
    assert lines == [
        "pure-Python forward kinematics: disabled by RSRKIT_NATIVE=0",
        "True designed",
        "0",
    ]
    assert done.stderr == ""
    assert rsrkit.native_status() == native.native_status()


def test_the_fallback_notice_is_one_line_on_stderr_at_the_first_solve(monkeypatch, capsys):
    monkeypatch.setattr(native._switch, "module", None)
    monkeypatch.setattr(native._switch, "status", "not built: g++ failed: no compiler")
    monkeypatch.setattr(native, "_told", False)
    mech = rsrkit.load("rsr_single")
    a = mech.forward_kinematics([0.7, 0.8, 0.9])
    b = mech.forward_kinematics([0.7, 0.8, 0.95])
    err = capsys.readouterr().err
    assert err == "rsrkit: pure-Python forward kinematics: not built: g++ failed: no compiler\n"
    assert a.converged and b.converged


def test_the_mode_test_as_data_is_the_stacks_classifier():
    """Mechanism.mode_pairs (what the engine judges with) against Stack.assembly_mode."""
    rng = np.random.default_rng(2)
    for mech in (rsrkit.load("rsr_double"), _stack("three_layers")):
        pairs = mech.mode_pairs
        sol = mech.forward_kinematics(_home_motors(mech) + 0.1)
        for k in range(50):
            q = sol.q.copy()
            if k % 2:
                q[pairs.first[k % pairs.first.size]] += rng.choice([1e-7, 1e-5, 2 * np.pi])
            assert pairs.mode(q) == mech.assembly_mode(q)
    assert rsrkit.load(ROBOTS / "robot_delta").mode_pairs is None


def test_the_version_line_names_the_forward_kinematics_path(capsys):
    from rsrkit.cli import main

    with pytest.raises(SystemExit) as done:
        main(["--version"])
    assert done.value.code == 0
    line = capsys.readouterr().out.strip()
    assert line.startswith(f"rsrkit {rsrkit.__version__}; ")
    # its label and why (a reason every compiled path shares is said once, after them all)
    label, _, reason = native.native_status().partition(": ")
    assert label in line and reason in line


@needs_native
def test_the_native_solution_is_a_complete_forward_solution():
    from dataclasses import fields

    from rsrkit.core.solve.forward import ForwardSolution

    mech = rsrkit.load("rsr_single")
    fast = _native(mech, _home_motors(mech) + 0.1)
    assert fast is not None and type(fast) is ForwardSolution
    values = {f.name: getattr(fast, f.name) for f in fields(ForwardSolution)}
    assert set(fast.__dict__) == set(values)
    rebuilt = ForwardSolution(**values)
    for name, value in values.items():
        other = getattr(rebuilt, name)
        assert other is value or (isinstance(value, np.ndarray) and np.array_equal(other, value))


@needs_native
@pytest.mark.parametrize(
    "name", ["rsr_single", "rsr_double", "rsr_double_uncoupled", "eq9_double", "three_layers"]
)
def test_the_compiled_prediction_is_the_stacks_closed_form(mechanisms, name):
    """The family's compiled prediction, run by the engine, against Stack.predict's numpy
    path (rsrkit.rsr.closed_form)."""
    mech = _mech(mechanisms, name)
    core = native.engine_of(mech).core
    for motors in _cold_motors(mech, 0.5, 30, seed=4):
        with rsr_native.python_only():
            expected = mech.predict(motors)
        got = core.predict(motors)
        assert (expected is None) == (got is None)
        if got is not None:
            dq = pin.difference(mech.model, expected, got) / mech.velocity_units
            assert np.max(np.abs(dq)) <= 1e-12
            np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12)  # same quaternion sign
    eq9 = rsrkit.build(rsrkit.PAPER_EQ9, layers=1)
    star = float(np.arccos(rsrkit.PAPER_EQ9.base_radius / rsrkit.PAPER_EQ9.link_length))
    with rsr_native.python_only():
        assert eq9.predict(np.full(3, star)) is None
    assert native.engine_of(eq9).core.predict(np.full(3, star)) is None


def test_without_the_engine_a_command_that_fails_says_one_line_and_one_that_works_the_notice(
    monkeypatch, capsys
):
    """An install without a compiler: the notice that forward kinematics runs in Python
    comes after a command that succeeded, once; a command that fails says only its error
    (it said the notice first: two lines where bad input gets one)."""
    from rsrkit.cli import main

    monkeypatch.setattr(native._switch, "module", None)
    monkeypatch.setattr(native._switch, "status", "not built: g++ failed: no compiler")
    monkeypatch.setattr(native, "_told", False)
    singular = ["fk", "--preset", "paper_eq9", "--beta", "55.0397", "55.0397", "55.0397", "--deg"]
    assert main(singular) == 2  # refused by forward kinematics, on the Python path
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "error" in err
    monkeypatch.setattr(native, "_told", False)
    assert main(["fk", "--mechanism", "single", "--beta", "40", "45", "50", "--deg"]) == 0
    assert capsys.readouterr().err == (
        "rsrkit: pure-Python forward kinematics: not built: g++ failed: no compiler\n"
    )
