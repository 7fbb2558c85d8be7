"""Inverse dynamics of closed chains against independent references.

- Statics against virtual work: the motor torques that hold a pose are the gradient of the
  potential energy along the closed chain, d V(FK(m)) / dm, by finite differences of
  forward kinematics and Pinocchio's potential energy (no Jacobian, no rnea).
- Dynamics against energy: along a path on the closed-loop manifold the work of the motors
  is the change of kinetic plus potential energy (Gauss-Legendre quadrature of the power
  against Pinocchio's energy functions); at an instant, the motor power is dE/dt.
- Against Pinocchio's constrained forward dynamics (the engine of the 3-RSR experiment):
  torques in, accelerations out, the same torques back.
(MuJoCo's servo forces holding a pose are in tests/test_mjcf_any.py.)
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rsrkit
from rsrkit.core.dynamics.inverse_dynamics import (
    Payload,
    closed_loop_motion,
    gravity_compensation,
    inverse_dynamics,
    loop_drift,
)
from rsrkit.core.dynamics.simulation import ConstrainedDynamics, SimulationSettings

from .robot_corpus import corpus, motor_samples

#: Relative agreement asked by the issue (1e-9 N m relative).
VIRTUAL_WORK_TOL = 1e-9
#: Finite-difference step [rad]: 4th-order stencils at this step and half of it (FK closure
#: noise, 1e-14 of the size, divided by the step stays near 1e-12 relative).
STEP = 1e-3
STATICS = ("rsr_single", "rsr_double", "rsr_double_uncoupled", "5bar_linkage", "cassie_like",
           "digit_like", "robot_delta")  # fmt: skip


@pytest.fixture(scope="module")
def robots() -> dict[str, rsrkit.Mechanism]:
    return corpus()


def _potential(mech, motors, start, payload: Payload | None = None) -> float:
    fk = mech.forward_kinematics(motors, q0=start, tol=1e-14)
    V = pin.computePotentialEnergy(mech.model, mech.model.createData(), fk.q)
    if payload is not None:
        frame = mech.frame_placements(fk.q, [payload.frame])[payload.frame]
        point = frame.act(np.asarray(payload.offset))
        V -= payload.mass * float(mech.model.gravity.linear @ point)
    return V


def _gradient(mech, motors, start, payload=None) -> np.ndarray:
    """dV/dm: 4th-order central differences at STEP and STEP / 2, Richardson-combined
    (6th order: the small delta robot's potential needs it)."""

    def V(x):
        return _potential(mech, x, start, payload)

    def central(i: int, h: float) -> float:
        e = np.zeros(motors.size)
        e[i] = h * mech.motor_units[i]
        return (-V(motors + 2 * e) + 8 * V(motors + e) - 8 * V(motors - e) + V(motors - 2 * e)) / (
            12 * e[i]
        )

    return np.array(
        [(16 * central(i, STEP / 2) - central(i, STEP)) / 15 for i in range(motors.size)]
    )


@pytest.mark.parametrize("name", STATICS)
def test_gravity_compensation_is_the_gradient_of_the_potential_energy(robots, name):
    mech = robots[name]
    motors = motor_samples(mech, 1, seed=3)[1]
    fk = mech.forward_kinematics(motors)
    hold = gravity_compensation(mech, fk.q)
    assert hold.balanced and hold.torque_unique and np.abs(hold.torque).max() > 0
    reference = _gradient(mech, motors, fk)
    np.testing.assert_allclose(
        hold.torque, reference, rtol=0, atol=VIRTUAL_WORK_TOL * np.abs(reference).max()
    )


@pytest.mark.parametrize("name", ["rsr_double", "robot_delta"])
def test_a_payload_adds_its_weight_through_the_chain(robots, name):
    mech = robots[name]
    frame = mech.platform_names[-1] if isinstance(mech, rsrkit.Stack) else "effector"
    payload = Payload(frame, 0.2 if isinstance(mech, rsrkit.Stack) else 0.01, (0.01, -0.005, 0.02))
    motors = motor_samples(mech, 1, seed=3)[1]
    fk = mech.forward_kinematics(motors)
    loaded = gravity_compensation(mech, fk.q, payloads=[payload])
    bare = gravity_compensation(mech, fk.q)
    reference = _gradient(mech, motors, fk, payload)
    scale = np.abs(reference).max()
    np.testing.assert_allclose(loaded.torque, reference, rtol=0, atol=VIRTUAL_WORK_TOL * scale)
    assert np.abs(loaded.torque - bare.torque).max() > 0.1 * scale  # the payload matters


def _path(mech, duration: float, seed: int):
    home = mech.motor_values(mech.q0)
    rng = np.random.default_rng(seed)
    A = 0.1 * rng.uniform(0.5, 1.0, home.size) * mech.motor_units
    phase = rng.uniform(0.0, 2 * np.pi, home.size)
    w = 2 * np.pi / duration * 0.8  # not a whole period: the energy really changes

    def at(t):
        s = np.sin(w * t + phase)
        return home + A * s, A * w * np.cos(w * t + phase), -A * w * w * s

    return at


@pytest.mark.parametrize("name", ["rsr_single", "rsr_double", "rsr_double_uncoupled"])
def test_motor_work_along_a_path_is_the_change_of_energy(robots, name):
    """Gauss-Legendre quadrature of tau . dm/dt over [0, T] against E(T) - E(0), E the
    kinetic plus potential energy of the whole tree (Pinocchio's energy functions)."""
    mech = robots[name]
    duration = 0.4
    at = _path(mech, duration, seed=5)
    data = mech.model.createData()

    def energy(state) -> float:
        return pin.computeKineticEnergy(
            mech.model, data, state.q, state.v
        ) + pin.computePotentialEnergy(mech.model, data, state.q)

    nodes, weights = np.polynomial.legendre.leggauss(20)
    work = magnitude = 0.0
    previous = None
    for k in range(3):
        a, b = duration * k / 3, duration * (k + 1) / 3
        for x, wx in zip(nodes, weights, strict=True):
            t = 0.5 * (a + b) + 0.5 * (b - a) * x
            m, dm, ddm = at(t)
            state = closed_loop_motion(mech, m, dm, ddm, q0=previous)
            previous = state.forward
            power = inverse_dynamics(mech, state.q, state.v, state.a).torque @ dm
            work += 0.5 * (b - a) * wx * power
            magnitude += 0.5 * (b - a) * wx * abs(power)
    change = energy(closed_loop_motion(mech, *at(duration), q0=previous)) - energy(
        closed_loop_motion(mech, *at(0.0))
    )
    assert abs(change) > 0.1 * magnitude  # not a closed cycle
    assert abs(work - change) < VIRTUAL_WORK_TOL * magnitude, (work, change)


@pytest.mark.parametrize("name", [*STATICS, "wl16_like"])
def test_motor_power_is_the_rate_of_change_of_energy(robots, name):
    """At a moving state, tau . dm/dt = dE/dt (4th-order differences of the energy along
    the motion with the acceleration the forces produce; idle freedoms free)."""
    mech = robots[name]
    rng = np.random.default_rng(4)
    motors = motor_samples(mech, 1, seed=3)[1]
    dm, ddm = rng.standard_normal(motors.size), rng.standard_normal(motors.size)
    state = closed_loop_motion(mech, motors, dm, ddm)
    f = inverse_dynamics(mech, state.q, state.v, state.a, idle="free")
    data = mech.model.createData()

    def energy(t: float) -> float:
        q = pin.integrate(mech.model, state.q, t * state.v + 0.5 * t * t * f.acceleration)
        v = state.v + t * f.acceleration
        return pin.computeKineticEnergy(mech.model, data, q, v) + pin.computePotentialEnergy(
            mech.model, data, q
        )

    h = 1e-4
    rate = (-energy(2 * h) + 8 * energy(h) - 8 * energy(-h) + energy(-2 * h)) / (12 * h)
    power = float(f.torque @ dm)
    assert abs(power - rate) < VIRTUAL_WORK_TOL * abs(power), (power, rate)
    assert (f.idle_acceleration.size > 0) == (mech.passive.idle > 0)


@pytest.mark.parametrize(
    "name", ["rsr_double", "rsr_double_uncoupled", "cassie_like", "digit_like"]
)
def test_constrained_forward_dynamics_gives_the_same_torques_back(robots, name):
    """Pinocchio's constraintDynamics (with the couplings by Schur complement, as in the
    3-RSR experiment): random torques -> accelerations -> rsrkit's inverse dynamics."""
    mech = robots[name]
    rng = np.random.default_rng(8)
    motors = motor_samples(mech, 1, seed=3)[1]
    state = closed_loop_motion(
        mech, motors, rng.standard_normal(motors.size), np.zeros(motors.size)
    )
    dynamics = ConstrainedDynamics(mech, SimulationSettings(stabilization="projection"))
    tau = 0.1 * rng.standard_normal(motors.size)
    a = dynamics.acceleration(state.q, state.v, tau)
    back = inverse_dynamics(mech, state.q, state.v, a)
    np.testing.assert_allclose(back.torque, tau, rtol=0, atol=1e-10 * np.abs(tau).max())


def test_loop_forces_are_what_the_loops_transmit(robots):
    """A 3d loop's lambda is the force on frame B's body at its origin (frame A's axes),
    a 6d loop's the wrench there; frame A's body feels the opposite: their generalized
    forces through the frame Jacobians add up to the loops' share of the balance."""
    for name in ("rsr_double", "robot_delta"):
        mech = robots[name]
        fk = mech.forward_kinematics(motor_samples(mech, 1, seed=3)[1])
        f = gravity_compensation(mech, fk.q)
        data = mech.model.createData()
        pin.computeJointJacobians(mech.model, data, fk.q)
        pin.updateFramePlacements(mech.model, data)
        total = np.zeros(mech.nv)
        for c, lam in zip(mech.closures, f.loop_forces, strict=True):
            ia, ib = mech.model.getFrameId(c.frame_a), mech.model.getFrameId(c.frame_b)
            R = data.oMf[ia].rotation
            wrench = np.concatenate([R @ lam[:3], R @ lam[3:] if lam.size == 6 else np.zeros(3)])
            frame = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
            JB = pin.getFrameJacobian(mech.model, data, ib, frame)
            JA = pin.getFrameJacobian(mech.model, data, ia, frame)
            total += JB.T @ wrench - JA.T @ wrench
        S = np.zeros(mech.nv)
        S[mech.motor_v] = f.torque
        G = mech.solver.coupling_matrix
        expected = f.tree_torque - S - G.T @ f.coupling_forces
        np.testing.assert_allclose(total, expected, atol=1e-9 * np.abs(f.tree_torque).max())


def test_the_drift_term_keeps_the_loops_closed(robots):
    """closed_loop_motion's acceleration is the second derivative of the closed path:
    against central differences of v(t) = T(q(t)) dm(t) along forward kinematics."""
    mech = robots["rsr_double"]
    at = _path(mech, 0.4, seed=2)
    t, h = 0.13, 1e-5
    states = [closed_loop_motion(mech, *at(s)) for s in (t - h, t, t + h)]
    # v is in Pinocchio's tangent space: compare on the one-dof joints only
    one_dof = [j.idx_v for j in mech.model.joints[1:] if j.nv == 1]
    fd = (states[2].v - states[0].v)[one_dof] / (2 * h)
    np.testing.assert_allclose(states[1].a[one_dof], fd, atol=1e-5 * np.abs(fd).max())
    assert np.abs(loop_drift(mech, states[1].q, states[1].v)).max() > 1e-3  # not trivial


def test_bad_states_and_unbalanced_loads_raise_named_errors(robots):
    mech = robots["rsr_single"]
    fk = mech.forward_kinematics(motor_samples(mech, 1, seed=3)[1])
    zero = np.zeros(mech.nv)
    opened = fk.q.copy()
    opened[mech.motor_q[0]] += 0.05
    with pytest.raises(rsrkit.ParameterError, match="does not close the loops"):
        gravity_compensation(mech, opened)
    with pytest.raises(rsrkit.ParameterError, match="not tangent"):
        inverse_dynamics(mech, fk.q, np.ones(mech.nv), zero)
    moving = closed_loop_motion(mech, fk.motors, [1.0, -1.0, 0.5], [0.0, 0.0, 0.0])
    no_drift = fk.tangent @ np.zeros(3)  # ignores Jdot v: the loops would open
    with pytest.raises(rsrkit.ParameterError, match="does not keep the loops"):
        inverse_dynamics(mech, moving.q, moving.v, no_drift)
    with pytest.raises(rsrkit.ParameterError, match="v must have 12 entries"):
        inverse_dynamics(mech, fk.q, zero[:3], zero)
    with pytest.raises(rsrkit.ParameterError, match="idle must be one of"):
        inverse_dynamics(mech, fk.q, zero, zero, idle="loose")
    with pytest.raises(rsrkit.UnknownNameError, match="has no frame 'nowhere'"):
        gravity_compensation(mech, fk.q, payloads=[Payload("nowhere", 1.0)])
    with pytest.raises(rsrkit.ParameterError, match="payload mass"):
        Payload("l1_platform", -1.0)
    wl16 = robots["wl16_like"]
    with pytest.raises(rsrkit.UnderactuatedError, match="cannot balance") as err:
        gravity_compensation(wl16, wl16.q0)
    assert err.value.joints and err.value.residual > 1e-3
    free = gravity_compensation(wl16, wl16.q0, raise_on_failure=False)
    assert not free.balanced and free.unbalanced == pytest.approx(err.value.residual)


def test_a_forward_singularity_is_refused():
    """paper_eq9: the three knees meet on the axis at beta* = acos(R / l) (docs/mechanisms.md)."""
    p = rsrkit.PAPER_EQ9
    mech = rsrkit.build(p, layers=1)
    star = np.arccos(p.base_radius / p.link_length)
    fk = mech.forward_kinematics([star] * 3, check_singularity=False)
    with pytest.raises(rsrkit.SingularityError, match="forward singularity"):
        gravity_compensation(mech, fk.q)


_junk = st.one_of(
    st.none(),
    st.text(max_size=3),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-(10**30), 10**30),
    st.lists(st.floats(allow_nan=True), max_size=14),
    st.dictionaries(st.text(max_size=2), st.integers(), max_size=2),
)


@settings(max_examples=20, deadline=None)
@given(q=_junk, v=_junk, a=_junk, tol=_junk, idle=_junk, payloads=_junk)
def test_junk_raises_only_rsrkit_errors(q, v, a, tol, idle, payloads):
    mech = corpus()["rsr_single"]
    for call in (
        lambda: inverse_dynamics(mech, q, v, a),
        lambda: inverse_dynamics(mech, mech.q0, np.zeros(12), np.zeros(12), tol=tol, idle=idle),
        lambda: gravity_compensation(mech, mech.q0, payloads=payloads),
        lambda: closed_loop_motion(mech, q, v, a),
        lambda: Payload("l1_platform", tol, q),
    ):
        try:
            call()
        except rsrkit.RsrkitError:
            pass


def test_the_experiments_computed_torques_are_the_inverse_dynamics_of_its_reference(robots):
    """track() (the 3-RSR experiment's simulation: constraintDynamics, couplings by Schur
    complement, computed-torque motors) with the discrete feedforward lands the motors on
    the reference, with the reference's backward-difference velocity and second central
    difference acceleration; the torques it applied are rsrkit's inverse dynamics there."""
    from rsrkit.core.dynamics.simulation import track

    mech = robots["rsr_double"]
    home = mech.motor_values(mech.q0)
    amplitude, w = np.array([0.1, -0.05, 0.08]), 2 * np.pi * 2

    class Reference:
        start, stop = 0.0, 0.06

        def evaluate(self, times, derivative=0):
            t = np.asarray(times)[:, None]
            return [home + amplitude * np.sin(w * t), amplitude * w * np.cos(w * t),
                    -amplitude * w * w * np.sin(w * t)][derivative]  # fmt: skip

    settings = SimulationSettings(stabilization="projection")  # no Baumgarte term
    run = track(mech, Reference(), mech.q0, settings)
    dt = settings.dt
    grid = Reference().evaluate(np.concatenate([[-dt], run.time, [run.time[-1] + dt]]))
    velocity = (grid[1:-1] - grid[:-2]) / dt
    acceleration = (grid[2:] - 2 * grid[1:-1] + grid[:-2]) / dt**2
    for k in range(0, run.torque.shape[0], 15):
        state = closed_loop_motion(mech, grid[k + 1], velocity[k], acceleration[k], q0=run.q[k])
        ours = inverse_dynamics(mech, state.q, state.v, state.a).torque
        scale = np.abs(run.torque[k]).max()
        np.testing.assert_allclose(ours, run.torque[k], rtol=0, atol=1e-9 * scale)
