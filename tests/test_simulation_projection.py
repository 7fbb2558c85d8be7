"""The per-step projection of the simulation: the light path (reduced Newton on the
passive joints, one LU reused for the velocity) against the full one (Pinocchio's
proximal closure solve and the conditioned closed-loop tangent), the independent
reference; and what happens where the light path cannot vouch for its answer."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.dynamics.projection import LIGHT_MAX_STEP, StateProjection
from rsrkit.core.dynamics.simulation import (
    PROJECTION_ACCEPT,
    PROJECTION_TOLERANCE,
    ConstrainedDynamics,
    SimulationSettings,
    track,
)
from rsrkit.core.solve.closure import ClosureTolerance
from rsrkit.core.solve.conditioning import closed_loop_tangent
from rsrkit.errors import ConvergenceError, ParameterError

from .conftest import DATA


class _Wobble:
    """Motor references: home plus seeded sines of 1 Hz (a MotorReference)."""

    start, stop = 0.0, 0.12

    def __init__(self, mech, seed):
        self.home = mech.motor_values(mech.q0)
        self.amplitude = np.random.default_rng(seed).uniform(-0.08, 0.08, self.home.size)
        self.w = 2.0 * np.pi

    def evaluate(self, times, derivative=0):
        t = np.asarray(times, dtype=float)[:, None]
        a, w = self.amplitude, self.w
        return [self.home + a * np.sin(w * t), a * w * np.cos(w * t),
                -a * w * w * np.sin(w * t)][derivative]  # fmt: skip


def _projector(mech, path="light"):
    tol = ClosureTolerance.relative(PROJECTION_TOLERANCE, mech.scale)
    return StateProjection(mech, tol, PROJECTION_ACCEPT * mech.scale, path)


@pytest.fixture(scope="module")
def five_bar():
    """Gepetto's 5-bar closed by a 6d loop: a square passive block with rotation rows."""
    return rsrkit.load(DATA / "robots" / "5bar_linkage_iso6d")


@pytest.mark.parametrize("name", ["double", "five_bar"])
def test_the_light_and_full_projections_simulate_the_same_states(name, request):
    mech = request.getfixturevalue(name)
    reference = _Wobble(mech, seed=11)
    settings = {"saturate": False}
    light = track(mech, reference, mech.q0, SimulationSettings(projection="light", **settings))
    full = track(mech, reference, mech.q0, SimulationSettings(projection="full", **settings))
    assert _projector(mech).uses_light and light.projection_fallbacks == 0
    steps = light.time.size - 1
    assert steps == 120
    # the run goes somewhere and drifts between projections: the comparison can fail
    assert np.ptp(light.q[:, mech.passive.passive_v], axis=0).max() > 1e-2
    assert light.loop_drift[1:].min() > 1e3 * PROJECTION_TOLERANCE * mech.scale
    np.testing.assert_allclose(light.q, full.q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(light.torque, full.torque, rtol=0, atol=1e-9)
    np.testing.assert_allclose(light.loop_drift, full.loop_drift, rtol=1e-6, atol=1e-16)
    tol = ClosureTolerance.relative(PROJECTION_TOLERANCE, mech.scale)
    assert light.loop_residual[1:].max() <= max(tol.length, tol.angle)


@pytest.mark.parametrize("name", ["double", "five_bar"])
def test_the_step_acceleration_from_the_motor_response_is_constraint_dynamics(name, request):
    """track() applies a(0) + X tau with X the converged response (the dynamics is linear
    in the torques) instead of a second constraintDynamics call: the same acceleration to
    round-off, at torques as strong as gravity (the regularised response the controller
    inverts is off by 1e-12 relative on the double layer, 1e-10 on the light 5-bar)."""
    mech = request.getfixturevalue(name)
    dynamics = ConstrainedDynamics(mech, SimulationSettings())
    rng = np.random.default_rng(1)
    n = mech.motor_v.size
    fk = mech.forward_kinematics(mech.motor_values(mech.q0) + 0.05 * rng.standard_normal(n))
    v = fk.tangent @ rng.standard_normal(n)
    a0, _, response = dynamics.responses(fk.q, v)
    size = np.abs(a0).max() / np.abs(response).max()  # torques as strong as gravity's
    for _ in range(3):
        tau = size * rng.standard_normal(n)
        a = dynamics.acceleration(fk.q, v, tau)
        assert np.abs(response @ tau).max() > 1e-2 * np.abs(a).max()  # the torques matter
        np.testing.assert_allclose(a0 + response @ tau, a, rtol=0, atol=1e-12 * np.abs(a).max())


def test_one_light_projection_is_the_full_one(double):
    """From a drifted state: the same q, and v from Pinocchio's own tangent at that q."""
    fk = double.forward_kinematics(np.radians([40.0, 45.0, 52.0]))
    rng = np.random.default_rng(3)
    drifted = pin.integrate(double.model, fk.q, 1e-9 * rng.standard_normal(double.nv))
    v_motors = np.array([0.3, -0.2, 0.1])
    light = _projector(double).light(drifted, v_motors)
    full = _projector(double).full(drifted, v_motors, 0.0)
    assert light is not None and light.path == "light" and full.path == "full"
    assert light.drift > 1e-9  # it had something to close
    np.testing.assert_allclose(light.q, full.q, rtol=0, atol=1e-14)
    T = closed_loop_tangent(double, double.solver.constraint_jacobian(light.q))
    np.testing.assert_allclose(light.v, T @ v_motors, rtol=0, atol=1e-12)
    np.testing.assert_allclose(light.v, full.v, rtol=0, atol=1e-12)
    assert light.drift == pytest.approx(full.drift, rel=1e-9)
    assert light.residual < 1e-15 and full.residual < 1e-15


def test_a_state_far_from_closed_falls_back_to_the_full_projection(double):
    fk = double.forward_kinematics(np.radians([40.0, 45.0, 52.0]))
    rng = np.random.default_rng(5)
    far = pin.integrate(double.model, fk.q, 1e2 * LIGHT_MAX_STEP * rng.standard_normal(double.nv))
    projector = _projector(double)
    assert projector.light(far, np.zeros(3)) is None  # the light path refuses it
    state = projector.project(far, np.zeros(3), 1.25)
    assert state.path == "full" and projector.fallbacks == 1
    np.testing.assert_allclose(state.q, _projector(double).full(far, np.zeros(3), 1.25).q)
    assert double.loop_residual(state.q) < 1e-13 * double.scale


def test_an_ill_conditioned_passive_block_falls_back_to_the_full_projection(double, monkeypatch):
    """Where the final LU's condition is below the floor the light path does not answer
    (here the floor raised above any condition: every LU counts as near singular)."""
    from rsrkit.core.dynamics import projection

    fk = double.forward_kinematics(np.radians([40.0, 45.0, 52.0]))
    drifted = pin.integrate(double.model, fk.q, 1e-10 * np.ones(double.nv))
    reference = _projector(double).full(drifted, np.ones(3), 0.5)
    monkeypatch.setattr(projection, "LU_RCOND_FLOOR", 1.1)
    projector = _projector(double)
    assert projector.light(drifted, np.ones(3)) is None
    state = projector.project(drifted, np.ones(3), 0.5)
    assert state.path == "full" and projector.fallbacks == 1
    np.testing.assert_array_equal(state.q, reference.q)
    np.testing.assert_array_equal(state.v, reference.v)


def test_a_projection_that_cannot_close_raises_a_convergence_error_naming_the_time(double):
    q = double.q0.copy()
    q[double.motor_q] = np.radians([179.0, 0.0, 0.0])  # leg 1 folded back through the base
    projector = _projector(double)
    assert projector.light(q, np.zeros(3)) is None
    with pytest.raises(ConvergenceError, match=r"projection of rsr_double .* t = 2\.5000 s"):
        projector.project(q, np.zeros(3), 2.5)


def test_an_unknown_projection_path_is_a_parameter_error(double):
    with pytest.raises(ParameterError, match="projection 'fast' is not one of light, full"):
        SimulationSettings(projection="fast")
    with pytest.raises(ParameterError, match="light, full"):
        _projector(double, "fast")


def test_a_singular_passive_block_raises_a_singularity_error_naming_the_time(double, monkeypatch):
    """Where the passive block is singular the motors no longer fix the passive velocities:
    a named error, not passive velocities set to zero (the block reported exactly singular
    here, at a state that the light path cannot take either)."""
    from rsrkit.core.dynamics import projection
    from rsrkit.core.solve.conditioning import PassiveAnalysis
    from rsrkit.errors import SingularityError

    def singular(structure, weighted_jacobian, nv):
        return PassiveAnalysis(0.0, np.zeros((nv, structure.motor_v.size)))

    monkeypatch.setattr(projection, "analyse_passive", singular)
    monkeypatch.setattr(projection, "LU_RCOND_FLOOR", 1.1)
    fk = double.forward_kinematics(np.radians([40.0, 45.0, 52.0]))
    with pytest.raises(SingularityError, match=r"rsr_double are singular at t = 0\.7500 s"):
        _projector(double).project(fk.q, np.ones(3), 0.75)


def test_a_motor_path_into_a_singularity_is_refused_as_a_singularity(tmp_path):
    """cassie_v2 (its SDF converted): these 30 ms of motor moves from home reach a singular
    configuration of the passive joints near their end. The refusal names the singularity
    (it said only that the solve failed); the reference is a numpy SVD of the passive block
    at the refused state, and forward kinematics of the motors there, which refuses too."""
    import re

    from rsrkit.core.dynamics.reference import spline_reference
    from rsrkit.core.solve import structure
    from rsrkit.errors import RsrkitError, SingularityError

    from .robot_corpus import CASSIE_DIR, load_robot

    if not CASSIE_DIR.is_dir():
        pytest.skip("example-robot-data has no cassie_v2.sdf")
    mech = load_robot("cassie", tmp_path)
    home = mech.motor_values(mech.q0)
    offset = np.random.default_rng(3).uniform(-0.02, 0.02, home.size) * mech.motor_units
    reference = spline_reference([0.0, 0.03], np.vstack([home, home + offset]))
    with pytest.raises(SingularityError, match=r"cassie are singular at t = 0\.0\d+ s") as info:
        track(mech, reference, mech.q0, SimulationSettings(dt=5e-4))
    block = structure.passive(mech.closed_loop)

    def condition(q):  # the passive block's 2-norm reciprocal condition on its rank
        _, _, J = mech.closed_loop.solver.linearize(q)
        s = np.linalg.svd(J[:, block.passive_v], compute_uv=False)
        return s[block.rank - 1] / s[0]

    assert condition(info.value.q) < 1e-6 < 1e-4 < condition(mech.q0)
    refused_at = float(re.search(r"t = ([0-9.]+) s", str(info.value)).group(1))
    with pytest.raises(RsrkitError):
        mech.forward_kinematics(reference.evaluate(np.array([refused_at]))[0])
