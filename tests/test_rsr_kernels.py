"""The native 3-RSR kernels give the numpy reference's labels and numbers.

The reference is the numpy code of :mod:`rsrkit.rsr.closed_form`, :mod:`.workspace`,
:mod:`.collisions` and :mod:`.design.evaluate` (``native.python_only()``), which the other
tests check against Pinocchio's closure solve, finite differences and brute force. On
seeded sweeps over the whole input box of several designs (the paper's, crossed legs
l > R, thick links that collide often, one to three layers) the kernels must give the
same label for every sample, and poses, knee heights and conditioning equal to
rounding; the design objectives must be equal to rounding. Without the compiled module
(or with ``RSRKIT_NATIVE=0``) rsrkit says so and runs numpy.
"""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

import rsrkit
from rsrkit.errors import ParameterError, SingularityError
from rsrkit.rsr import closed_form, native
from rsrkit.rsr import workspace as ws
from rsrkit.rsr.design.evaluate import EvaluationSettings, evaluate
from rsrkit.rsr.design.objectives import parse_objective
from rsrkit.rsr.design.search import BASELINES
from rsrkit.rsr.design.space import DesignSpace, Envelope, check_candidate
from rsrkit.rsr.parameters import LayerParameters

needs_kernels = pytest.mark.skipif(
    not native.available(), reason=f"no native kernels: {native.kernels_status()}"
)

DESIGNS = {
    "paper": rsrkit.PAPER,
    # l > R: inward knees cross the axis (the ``crossing`` label)
    "crossed": LayerParameters(base_radius=0.04, link_length=0.07, home_input=1.2),
    # thick links and knees: most samples collide
    "thick": LayerParameters(
        base_radius=0.05, link_length=0.06, link_radius=0.009, knee_radius=0.012
    ),
}


def _inputs(params: LayerParameters, count: int, seed: int) -> np.ndarray:
    lo, hi = params.input_limits
    beta = np.random.default_rng(seed).uniform(lo, hi, (count, 3))
    # a few exactly degenerate triangles (all knees at one height and radius)
    beta[:5] = beta[:5, :1]
    return beta


@needs_kernels
@pytest.mark.parametrize("layers", [1, 2, 3])
@pytest.mark.parametrize("design", list(DESIGNS))
def test_classify_gives_the_numpy_labels_and_poses(design, layers):
    params = DESIGNS[design]
    beta = _inputs(params, 3000, seed=layers)
    fast = ws.classify(beta, params, layers)
    with native.python_only():
        ref = ws.classify(beta, params, layers)
    np.testing.assert_array_equal(fast.label, ref.label)
    counts = ref.counts()
    assert counts["singular"] >= 5 and counts["closed"] > 0  # the sweep meets several labels
    np.testing.assert_allclose(fast.knee_height, ref.knee_height, rtol=0, atol=1e-13)
    np.testing.assert_allclose(fast.condition, ref.condition, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(np.isnan(fast.position), np.isnan(ref.position))
    np.testing.assert_allclose(fast.position, ref.position, rtol=0, atol=1e-14 * layers)
    np.testing.assert_allclose(fast.rotation, ref.rotation, rtol=0, atol=1e-13 * layers)
    closed = ws.closed_samples(beta, params, layers)
    with native.python_only():
        closed_ref = ws.closed_samples(beta, params, layers)
    np.testing.assert_array_equal(closed.closed, closed_ref.closed)
    np.testing.assert_array_equal(closed.closed, ref.label == ws.CLOSED)
    np.testing.assert_allclose(closed.position, closed_ref.position, rtol=0, atol=1e-14 * layers)


@needs_kernels
def test_the_sweep_meets_every_label():
    seen = set()
    for design in DESIGNS.values():
        with native.python_only():
            seen |= {
                k for k, v in ws.classify(_inputs(design, 3000, 7), design, 2).counts().items() if v
            }
    assert seen == set(ws.LABELS)


@needs_kernels
def test_threads_give_the_serial_answer():
    params = rsrkit.PAPER
    beta = _inputs(params, 20_000, seed=11)
    kernel = native.coupled_stack(params, 2)
    serial = kernel.classify(beta, threads=1)
    for count in (2, 3, 7):
        for a, b in zip(kernel.classify(beta, threads=count), serial, strict=True):
            np.testing.assert_array_equal(a, b)


@needs_kernels
@pytest.mark.parametrize("layers", [1, 2, 3])
def test_closed_form_batches_give_the_numpy_numbers(layers):
    params = rsrkit.PAPER
    beta = _inputs(params, 2000, seed=3)[10:]
    fast = closed_form.stack_poses(beta, params, layers=layers)
    with native.python_only():
        ref = closed_form.stack_poses(beta, params, layers=layers)
    for name in ("position", "rotation", "knees", "normal", "m", "k", "p", "d", "center_distance"):
        np.testing.assert_allclose(
            getattr(fast.layers[0], name), getattr(ref.layers[0], name), rtol=0, atol=1e-15
        )
    for a, b in zip(fast.platforms, ref.platforms, strict=True):
        np.testing.assert_allclose(a.position, b.position, rtol=0, atol=1e-15 * layers)
        np.testing.assert_allclose(a.rotation, b.rotation, rtol=0, atol=1e-14 * layers)
    other = _inputs(params, 2000, seed=4)[10:]
    fast = closed_form.stack_poses([beta, other], params, layers=2, coupled=False)
    with native.python_only():
        ref = closed_form.stack_poses([beta, other], params, layers=2, coupled=False)
    np.testing.assert_allclose(fast.top.position, ref.top.position, rtol=0, atol=1e-15)
    np.testing.assert_allclose(fast.top.rotation, ref.top.rotation, rtol=0, atol=1e-14)


@needs_kernels
@pytest.mark.parametrize("layers, coupled", [(1, True), (3, True), (2, False)])
def test_the_compiled_prediction_gives_the_numpy_configuration(layers, coupled):
    """stack_kernels.hpp's StackPrediction against Stack.predict's numpy path."""
    mech = rsrkit.build(rsrkit.PAPER, layers=layers, coupled=coupled)
    compiled = native.prediction(mech)
    rng = np.random.default_rng(5)
    for _ in range(100):
        motors = rng.uniform(0.1, 3.0, len(mech.actuation.motors))
        got = compiled.predict(motors, mech.q0)
        with native.python_only():
            expected = mech.predict(motors)
        assert (got is None) == (expected is None)
        if got is not None:
            np.testing.assert_allclose(got, expected, rtol=0, atol=1e-14)
    star = float(np.arccos(rsrkit.PAPER_EQ9.base_radius / rsrkit.PAPER_EQ9.link_length))
    eq9 = rsrkit.build(rsrkit.PAPER_EQ9, layers=1)
    assert native.prediction(eq9).predict(np.full(3, star), eq9.q0) is None  # knees meet
    assert compiled.predict(np.full(len(mech.actuation.motors), np.nan), mech.q0) is None
    assert compiled.predict(np.zeros(2), mech.q0) is None  # not its number of motors


@needs_kernels
def test_a_degenerate_knee_triangle_raises_the_numpy_error():
    # l = R and every input 0: the three knees meet at the base centre
    params = LayerParameters(base_radius=0.05, link_length=0.05)
    beta = np.array([[0.7, 0.8, 0.9], [0.0, 0.0, 0.0]])
    with pytest.raises(SingularityError, match="sample 1 of 2: the three knees coincide") as fast:
        closed_form.layer_pose(beta, params)
    with native.python_only(), pytest.raises(SingularityError) as ref:
        closed_form.layer_pose(beta, params)
    assert str(fast.value) == str(ref.value)


@needs_kernels
@pytest.mark.parametrize("layers", [1, 2, 3])
def test_family_and_inverse_kinematics_give_the_numpy_numbers(layers):
    params = rsrkit.PAPER
    rng = np.random.default_rng(layers)
    z = rng.uniform(0.01, 0.08 * layers, 3000)
    rx, ry = rng.uniform(-0.4, 0.4, (2, 3000))
    fast = closed_form.family_pose(z, rx, ry, layers)
    fast_layer = closed_form.family_layer(z, rx, ry, layers)
    with native.python_only():
        ref = closed_form.family_pose(z, rx, ry, layers)
        ref_layer = closed_form.family_layer(z, rx, ry, layers)
    # rounding: the products of N layers are taken in another order
    np.testing.assert_allclose(fast.position, ref.position, rtol=0, atol=5e-15 * layers)
    np.testing.assert_allclose(fast.rotation, ref.rotation, rtol=0, atol=1e-14 * layers)
    for a, b in zip(fast_layer, ref_layer, strict=True):
        np.testing.assert_allclose(a, b, rtol=0, atol=5e-15 * layers)
    # reachable targets: the top poses of random inputs, solved on both branches
    top = closed_form.stack_poses(rng.uniform(0.5, 1.2, (3000, 3)), params, layers=layers).top
    rv = np.array([closed_form.pin.log3(r) for r in top.rotation])
    for branch in closed_form.BRANCHES:
        fast = closed_form.inverse_kinematics(
            top.position[:, 2], rv[:, 0], rv[:, 1], params, layers, branch
        )
        with native.python_only():
            ref = closed_form.inverse_kinematics(
                top.position[:, 2], rv[:, 0], rv[:, 1], params, layers, branch
            )
        np.testing.assert_allclose(fast.beta, ref.beta, rtol=0, atol=1e-12)
        np.testing.assert_allclose(fast.knees, ref.knees, rtol=0, atol=1e-13)
        np.testing.assert_allclose(fast.top.position, ref.top.position, rtol=0, atol=5e-15 * layers)


@needs_kernels
def test_family_and_inverse_kinematics_raise_the_numpy_errors():
    params = rsrkit.PAPER
    cases = [
        ((0.05, 4.0, 0.0), 1),  # tilt above pi
        ((0.5, 0.0, 0.0), 1),  # far above the reach of the legs
        ((-0.05, 0.0, 0.0), 1),  # below the base, level: no member
    ]
    for (z, rx, ry), layers in cases:
        with pytest.raises(rsrkit.RsrkitError) as fast:
            closed_form.inverse_kinematics([0.05, z], [0.0, rx], [0.0, ry], params, layers)
        with native.python_only(), pytest.raises(rsrkit.RsrkitError) as ref:
            closed_form.inverse_kinematics([0.05, z], [0.0, rx], [0.0, ry], params, layers)
        assert type(fast.value) is type(ref.value) and str(fast.value) == str(ref.value)
        assert "sample 1" in str(fast.value)


def _candidates(space: DesignSpace, count: int) -> list:
    rng = np.random.default_rng(0)
    found = []
    while len(found) < count:
        c = space.decode(rng.uniform(size=3))
        try:
            check_candidate(space, c)
        except ParameterError:
            continue
        found.append(c)
    return found


@needs_kernels
def test_design_objectives_are_the_numpy_ones():
    paper = dict(BASELINES)["paper double"]
    space = DesignSpace((0.02, 0.08), (0.02, 0.08), (1, 2, 3), Envelope.of(paper))
    objectives = tuple(
        parse_objective(o)
        for o in ("volume", "tilt@0.06", "dexterity", "torque@0.5,0.01,0,0.02", "span")
    )
    settings = EvaluationSettings(space, objectives, samples=2000, span_points=100)
    for candidate in _candidates(space, 4):
        fast = evaluate(candidate, settings, seed=2)
        with native.python_only():
            ref = evaluate(candidate, settings, seed=2)
        assert fast.feasible and ref.feasible
        assert fast.reachable == ref.reachable > 0
        for key, value in ref.values.items():
            assert fast.values[key] == pytest.approx(value, rel=1e-12, abs=1e-15), key


def test_without_the_kernels_rsrkit_says_so_and_runs_numpy():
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
        "import rsrkit; from rsrkit.rsr import native, workspace as ws; "
        "print(native.kernels_status()); "
        "print(ws.classify([[0.7, 0.8, 0.9]], rsrkit.PAPER, 2).counts())"
    )
    env = {**os.environ, "RSRKIT_NATIVE": "0"}
    done = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    )
    assert done.stdout.splitlines() == [
        "numpy 3-RSR closed form and workspace: disabled by RSRKIT_NATIVE=0",
        "{'closed': 1, 'singular': 0, 'crossing': 0, 'colliding': 0}",
    ]


def test_thread_count_comes_from_the_environment():
    assert native.threads_for(10) == 1
    assert native.threads_for(native.PARALLEL_FROM, {"RSRKIT_THREADS": "3"}) == 3
    assert native.threads_for(native.PARALLEL_FROM, {}) == (os.cpu_count() or 1)
    for bad in ("0", "two", "-1"):
        with pytest.raises(
            ParameterError, match=f"RSRKIT_THREADS must be an integer >= 1, got '{bad}'"
        ):
            native.threads_for(native.PARALLEL_FROM, {"RSRKIT_THREADS": bad})


@needs_kernels
def test_pooled_results_never_share_memory():
    """Large results come from a pool of reused buffers: a live result must never be
    overwritten by a later one, whatever was freed in between."""
    params = rsrkit.PAPER
    rng = np.random.default_rng(9)
    batches = [rng.uniform(0.5, 1.2, (60_000, 3)) for _ in range(4)]
    first = closed_form.layer_pose(batches[0], params)
    kept = first.rotation.copy()
    second = closed_form.layer_pose(batches[1], params)
    del second
    third = closed_form.layer_pose(batches[2], params)  # may reuse the second's buffers
    fourth = closed_form.stack_poses(batches[3], params, layers=2)
    np.testing.assert_array_equal(first.rotation, kept)
    assert not np.shares_memory(first.rotation, third.rotation)
    assert not np.shares_memory(third.position, fourth.top.position)
    with native.python_only():
        ref = closed_form.layer_pose(batches[2], params)
    np.testing.assert_allclose(third.rotation, ref.rotation, rtol=0, atol=1e-15)
    assert first.rotation.flags.writeable and first.rotation.flags.c_contiguous
