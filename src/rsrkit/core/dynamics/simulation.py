"""The paper's experiment done again: theory path against a constrained-dynamics simulation.

The paper compares a MATLAB "theory" trajectory with a SolidWorks Motion simulation and
reports a largest position error below 0.1 mm. Here:

- theory: the paper's closed form (:func:`rsrkit.closed_form.stack_poses`) of the
  reference inputs beta_ref(t) that the numerical IK produced
  (:func:`rsrkit.trajectory.input_trajectory`);
- simulation: the whole multibody (every link with its inertia, gravity -9.81 m/s^2 along
  z) integrated in time by Pinocchio's ``constraintDynamics`` with ``ProximalSettings``,
  the knees held by 3-D loop constraints (legacy ``RigidConstraintModel``, Baumgarte
  corrected), the motors driven by a computed-torque controller tracking beta_ref;
- error: the top platform from Pinocchio's kinematics of the simulated configuration,
  against the theory pose: position [m] and rotation angle [rad].

Couplings of a stacked mechanism (layer n+1's input revolute = -1 x layer n's output
revolute) are part of the plant, enforced exactly: ``constraintDynamics`` cannot take
joint-space constraints and Pinocchio 4.1's mimic joints break its constraint algorithms
(DESIGN.md section 3), so the coupling rows G a = c are added by a Schur complement on
the KKT factorisation that ``constraintDynamics`` leaves in ``data.constraint_chol``:
the response X = d a / d tau to the generalized forces G^T mu comes from one extra
solve, and mu from the small system (G X) mu = c - G a. This is the exact constrained
dynamics of loops plus couplings (a transmission without compliance), not a stiff spring
between follower and leader, which would need a time step small enough for its
stiffness and would let the coupling error grow with the transmitted torque.

Integration: semi-implicit Euler, v += dt a, q = integrate(q, dt v). Drift: Baumgarte
gains on the loop and coupling accelerations, and (default) a projection after every
step that closes the loops with the motors held (``mech.solver.solve``) and sets the
passive velocities from the motor velocities through the closed-loop tangent. The loop
drift reported is measured before the projection.

Controller (computed torque): the motor torques that give the motors the acceleration
a_ff + Kd (v_ref - v) + Kp (beta_ref - q), solved through the same response matrices.
With ``feedforward="discrete"`` the reference velocity and acceleration are the
backward difference and the second central difference of beta_ref on the simulation
grid, the only ones that make the semi-implicit Euler step land on beta_ref; with
``"continuous"`` they are the analytic derivatives of the reference, which leaves a lag
of about dt v / 2 per motor. Torques are clipped at the URDF effort limits.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ...errors import ConvergenceError, ParameterError
from ...rsr import closed_form
from ...rsr.trajectory import (
    InputTrajectory,
    TrajectoryReading,
    input_trajectory,
    sample,
)
from ..mechanism import Mechanism
from ..solve.closure import HeldJoints
from ..solve.forward import closed_loop_tangent

FEEDFORWARD = ("discrete", "continuous")
STABILIZATION = ("both", "baumgarte", "projection", "none")
#: Closure tolerance of the projection step [m], and the largest residual accepted when
#: the solve stops at its floating-point floor short of it.
PROJECTION_TOLERANCE = 1e-14
PROJECTION_ACCEPT = 1e-12


@dataclass(frozen=True)
class SimulationSettings:
    """How the experiment is simulated.

    Attributes:
        dt: time step [s].
        bandwidth: natural frequency omega of the motors' tracking error [rad/s]:
            Kp = omega^2, Kd = 2 zeta omega (computed torque makes them mass-free).
        damping_ratio: zeta.
        feedforward: ``discrete`` or ``continuous`` (module docstring).
        stabilization: ``both`` (Baumgarte and projection), ``baumgarte``,
            ``projection`` or ``none``.
        baumgarte: natural frequency of the Baumgarte correction of the loop and coupling
            errors [rad/s], critically damped (Kp = w^2, Kd = 2 w); must stay well below
            1 / dt.
        proximal_accuracy, proximal_mu, proximal_max_iter: ``pin.ProximalSettings`` of
            ``constraintDynamics``.
        saturate: clip the motor torques at the model's effort limits.
    """

    dt: float = 1e-3
    bandwidth: float = 30.0
    damping_ratio: float = 1.0
    feedforward: str = "discrete"
    stabilization: str = "both"
    baumgarte: float = 50.0
    proximal_accuracy: float = 1e-12
    proximal_mu: float = 1e-12
    proximal_max_iter: int = 10
    saturate: bool = True

    def __post_init__(self) -> None:
        for name in ("dt", "bandwidth", "damping_ratio", "baumgarte", "proximal_accuracy"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
                raise ParameterError(f"{name} must be a positive number, got {value!r}")
        if self.dt > 0.05:
            raise ParameterError(f"dt must be at most 0.05 s, got {self.dt!r}")
        if self.bandwidth * self.dt >= 0.5 or self.baumgarte * self.dt >= 0.5:
            raise ParameterError(
                f"bandwidth ({self.bandwidth!r} rad/s) and baumgarte ({self.baumgarte!r} "
                f"rad/s) must stay below 0.5 / dt = {0.5 / self.dt:.4g} rad/s for a stable "
                "explicit step"
            )
        if self.feedforward not in FEEDFORWARD:
            raise ParameterError(
                f"feedforward {self.feedforward!r} is not one of {', '.join(FEEDFORWARD)}"
            )
        if self.stabilization not in STABILIZATION:
            raise ParameterError(
                f"stabilization {self.stabilization!r} is not one of {', '.join(STABILIZATION)}"
            )

    @property
    def uses_baumgarte(self) -> bool:
        return self.stabilization in ("both", "baumgarte")

    @property
    def uses_projection(self) -> bool:
        return self.stabilization in ("both", "projection")


def legacy_constraint_models(
    mech: Mechanism, baumgarte: tuple[float, float] = (0.0, 0.0)
) -> pin.StdVec_RigidConstraintModel:
    """The loops as legacy ``pin.RigidConstraintModel`` (CONTACT_3D, LOCAL), with Baumgarte gains.

    Pinocchio 4.1's ``initConstraintDynamics`` / ``constraintDynamics`` consume this
    legacy type, not the ``pin.ConstraintModel`` wrappers that :mod:`rsrkit.closure`
    builds for the closure solver (DESIGN.md section 3). It is built here rather than in
    closure.py because only the dynamics uses it; closure.py could absorb it as
    ``LoopSolver.rigid_constraint_models`` if other dynamic algorithms come to need it.

    Args:
        mech: the mechanism (only 3-D loops are supported).
        baumgarte: (Kp [1/s^2], Kd [1/s]) of the loop-acceleration correction
            a_loop = -Kp e - Kd de/dt.
    """
    models = pin.StdVec_RigidConstraintModel()
    gains = pin.BaumgarteCorrectorParameters(float(baumgarte[0]), float(baumgarte[1]))
    for c in mech.closures:
        if c.type != "3d":
            raise ParameterError(
                f"loop {c.name} is of type {c.type!r}: the simulation handles 3d loops only"
            )
        cm = pin.RigidConstraintModel(
            pin.ContactType.CONTACT_3D,
            mech.model,
            c.joint_a,
            c.placement_a,
            c.joint_b,
            c.placement_b,
            pin.ReferenceFrame.LOCAL,
        )
        cm.setBaumgarteCorrectorParameters(gains)
        models.append(cm)
    return models


class ConstrainedDynamics:
    """Accelerations of the closed-loop multibody: loops by ``constraintDynamics``,
    couplings by a Schur complement on its KKT factorisation (module docstring)."""

    def __init__(self, mech: Mechanism, settings: SimulationSettings):
        self.mech = mech
        self.model = mech.model
        self.data = mech.model.createData()
        w = settings.baumgarte if settings.uses_baumgarte else 0.0
        self.kp, self.kd = w * w, 2.0 * w
        self.constraints = legacy_constraint_models(mech, (self.kp, self.kd))
        self.constraint_datas = pin.StdVec_RigidConstraintData()
        for cm in self.constraints:
            self.constraint_datas.append(cm.createData())
        pin.initConstraintDynamics(self.model, self.data, self.constraints, self.constraint_datas)
        self.prox = pin.ProximalSettings(
            settings.proximal_accuracy, settings.proximal_mu, settings.proximal_max_iter
        )
        self.loop_rows = 3 * len(self.constraints)
        self.G = mech.solver.coupling_matrix
        nv, nm = self.model.nv, mech.motor_v.size
        # generalized-force directions: unit motor torques, then coupling forces G^T
        self._directions = np.zeros((self.loop_rows + nv, nm + self.G.shape[0]))
        self._directions[self.loop_rows + mech.motor_v, np.arange(nm)] = 1.0
        self._directions[self.loop_rows :, nm:] = self.G.T
        self._tau = np.zeros(nv)

    def _solve(self, q, v, tau):
        a = pin.constraintDynamics(
            self.model, self.data, q, v, tau, self.constraints, self.constraint_datas, self.prox
        )
        return np.array(a)  # the binding may hand back data.ddq itself

    def _coupling_target(self, q, v):
        """Desired G a: zero coupling acceleration with the Baumgarte correction."""
        return -self.kp * self.mech.solver.coupling_residual(q) - self.kd * (self.G @ v)

    def motor_response(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(a at zero motor torque, d a / d tau_motors) with loops and couplings enforced."""
        nm = self.mech.motor_v.size
        a = self._solve(q, v, self._tau)
        X = self.data.constraint_chol.solve(self._directions)[self.loop_rows :]
        Xm, Xg = X[:, :nm], X[:, nm:]
        if Xg.shape[1]:
            S = self.G @ Xg
            a = a + Xg @ np.linalg.solve(S, self._coupling_target(q, v) - self.G @ a)
            Xm = Xm - Xg @ np.linalg.solve(S, self.G @ Xm)
        return a, Xm

    def acceleration(self, q: np.ndarray, v: np.ndarray, motor_torque: np.ndarray) -> np.ndarray:
        """Joint accelerations [Pinocchio tangent space] under the given motor torques [N m]."""
        tau = np.zeros(self.model.nv)
        tau[self.mech.motor_v] = motor_torque
        a = self._solve(q, v, tau)
        if self.G.shape[0]:
            nm = self.mech.motor_v.size
            Xg = self.data.constraint_chol.solve(self._directions[:, nm:])[self.loop_rows :]
            a = a + Xg @ np.linalg.solve(self.G @ Xg, self._coupling_target(q, v) - self.G @ a)
        return a


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """Theory against simulation along a trajectory.

    Attributes:
        mechanism: mechanism name.
        inputs: the reference inputs (IK along the reading).
        settings: how it was simulated.
        time: (n,) [s].
        q: (n, nq) simulated configurations.
        reference: (n, motors) beta_ref at ``time`` [rad].
        torque: (n - 1, motors) motor torques applied over each step [N m].
        theory_position, simulated_position: (n, 3) top platform centre [m].
        theory_rotation, simulated_rotation: (n, 3, 3) top platform axes.
        target: (n, 3) the reading's (z, rx, ry) at ``time``.
        position_error: (n,) |simulated - theory| of the top platform centre [m].
        tilt_error: (n,) rotation angle between the simulated and theory frames [rad].
        loop_drift: (n,) largest loop or coupling error before any projection [m, rad].
        loop_residual: (n,) the same after the projection (= loop_drift without it).
        saturated_steps: steps where a motor torque was clipped.
        wall_time: wall-clock time of the integration [s].
    """

    mechanism: str
    inputs: InputTrajectory
    settings: SimulationSettings
    time: np.ndarray
    q: np.ndarray
    reference: np.ndarray
    torque: np.ndarray
    theory_position: np.ndarray
    theory_rotation: np.ndarray
    simulated_position: np.ndarray
    simulated_rotation: np.ndarray
    target: np.ndarray
    position_error: np.ndarray
    tilt_error: np.ndarray
    loop_drift: np.ndarray
    loop_residual: np.ndarray
    saturated_steps: int
    wall_time: float

    @property
    def steps(self) -> int:
        return self.time.size - 1

    @property
    def duration(self) -> float:
        """Simulated time [s]."""
        return float(self.time[-1] - self.time[0])

    @property
    def max_position_error(self) -> float:
        return float(self.position_error.max())

    @property
    def max_tilt_error(self) -> float:
        return float(self.tilt_error.max())

    @property
    def max_loop_drift(self) -> float:
        return float(self.loop_drift.max())

    @property
    def max_torque(self) -> np.ndarray:
        """(motors,) largest |torque| per motor [N m]."""
        return np.abs(self.torque).max(axis=0)

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall-clock second."""
        return self.duration / self.wall_time if self.wall_time > 0 else math.inf

    @property
    def max_reference_error(self) -> float:
        """Largest |theory (z, rx, ry) - reading target| [m or rad]: IK and interpolation."""
        rot = np.array([pin.log3(R) for R in self.theory_rotation])
        task = np.column_stack([self.theory_position[:, 2], rot[:, 0], rot[:, 1]])
        return float(np.abs(task - self.target).max())

    def to_json(self) -> dict:
        """The CLI's JSON object (SI units: m, rad, s, N m)."""
        return {
            "mechanism": self.mechanism,
            "reading": self.inputs.reading.name,
            "max_position_error": self.max_position_error,
            "max_tilt_error": self.max_tilt_error,
            "max_loop_drift": self.max_loop_drift,
            "max_loop_residual": float(self.loop_residual.max()),
            "max_reference_error": self.max_reference_error,
            "max_torque": [float(v) for v in self.max_torque],
            "saturated_steps": self.saturated_steps,
            "duration": self.duration,
            "steps": self.steps,
            "dt": self.settings.dt,
            "wall_time": self.wall_time,
            "real_time_factor": self.real_time_factor,
        }


def _motor_reference(inputs: InputTrajectory, times: np.ndarray, settings: SimulationSettings):
    """beta_ref, the reference velocity and acceleration at ``times`` (module docstring)."""
    dt = settings.dt
    if settings.feedforward == "continuous":
        return inputs.evaluate(times), inputs.evaluate(times, 1), inputs.evaluate(times, 2)
    grid = inputs.evaluate(np.concatenate([[times[0] - dt], times, [times[-1] + dt]]))
    beta = grid[1:-1]
    velocity = (grid[1:-1] - grid[:-2]) / dt
    acceleration = (grid[2:] - 2.0 * grid[1:-1] + grid[:-2]) / (dt * dt)
    return beta, velocity, acceleration


def simulate(
    mech: Mechanism, inputs: InputTrajectory, settings: SimulationSettings | None = None
) -> SimulationResult:
    """Simulate the mechanism tracking ``inputs`` and compare with the closed-form theory.

    Args:
        mech: the coupled 3-RSR stack the inputs were computed for.
        inputs: reference inputs (:func:`rsrkit.trajectory.input_trajectory`).
        settings: time step, controller and drift handling.

    Returns:
        The simulated and theory paths and their differences.
    """
    settings = settings or SimulationSettings()
    if inputs.mechanism != mech.name:
        raise ParameterError(
            f"the inputs were computed for {inputs.mechanism}, not for {mech.name}"
        )
    dt = settings.dt
    steps = max(1, round((inputs.stop - inputs.start) / dt))
    times = inputs.start + dt * np.arange(steps + 1)
    beta_ref, v_ref, a_ref = _motor_reference(inputs, times, settings)
    kp = settings.bandwidth**2
    kd = 2.0 * settings.damping_ratio * settings.bandwidth
    dynamics = ConstrainedDynamics(mech, settings)
    solver = mech.solver
    mq, mv = mech.motor_q, mech.motor_v
    limit = mech.model.effortLimit[mv]
    limit = np.where(limit > 0.0, limit, np.inf) if settings.saturate else np.full(mv.size, np.inf)

    # initial state: the IK's closed configuration, passive velocities from the motors'
    q = inputs.q[0].copy()
    v = closed_loop_tangent(mech, solver.constraint_jacobian(q)) @ v_ref[0]
    qs = np.empty((steps + 1, mech.model.nq))
    torque = np.empty((steps, mv.size))
    drift = np.empty(steps + 1)
    residual = np.empty(steps + 1)
    qs[0] = q
    drift[0] = residual[0] = mech.loop_residual(q)
    saturated = 0
    tick = time.perf_counter()
    for k in range(steps):
        a_free, response = dynamics.motor_response(q, v)
        wanted = a_ref[k] + kd * (v_ref[k] - v[mv]) + kp * (beta_ref[k] - q[mq])
        tau = np.linalg.solve(response[mv], wanted - a_free[mv])
        clipped = np.clip(tau, -limit, limit)
        saturated += bool(np.any(clipped != tau))
        a = dynamics.acceleration(q, v, clipped)
        v = v + dt * a
        if not np.isfinite(v).all():
            raise ConvergenceError(
                f"the simulation of {mech.name} diverged at t = {times[k + 1]:.4f} s (non-finite "
                "velocities); try a smaller dt or lower gains",
                math.inf,
                k + 1,
            )
        q = pin.integrate(mech.model, q, dt * v)
        drift[k + 1] = mech.loop_residual(q)
        if settings.uses_projection:
            closed = solver.solve(
                q, HeldJoints(mq, mv, q[mq].copy()), tol=PROJECTION_TOLERANCE, max_iter=10
            )
            if not closed.converged and closed.residual > PROJECTION_ACCEPT:
                raise ConvergenceError(
                    f"the projection of {mech.name} onto the closed loops failed at t = "
                    f"{times[k + 1]:.4f} s (residual {closed.residual:.3g} m; a singular "
                    "configuration?)",
                    closed.residual,
                    closed.iterations,
                )
            q = closed.q
            v = closed_loop_tangent(mech, closed.jacobian) @ v[mv]
            residual[k + 1] = closed.residual
        else:
            residual[k + 1] = drift[k + 1]
        qs[k + 1] = q
        torque[k] = clipped
    wall = time.perf_counter() - tick
    return _compare(
        mech, inputs, settings, times, qs, beta_ref, torque, drift, residual, saturated, wall
    )


def _compare(mech, inputs, settings, times, qs, beta_ref, torque, drift, residual, saturated, wall):
    design = mech.design
    theory = closed_form.stack_poses(beta_ref[:, :3], design.layer, layers=design.layers).top
    sim_pos = np.empty((times.size, 3))
    sim_rot = np.empty((times.size, 3, 3))
    for k, q in enumerate(qs):
        top = mech.platform_poses(q)[-1]
        sim_pos[k] = top.translation
        sim_rot[k] = top.rotation
    position_error = np.linalg.norm(sim_pos - theory.position, axis=1)
    tilt_error = np.array(
        [
            np.linalg.norm(pin.log3(Rt.T @ Rs))
            for Rt, Rs in zip(theory.rotation, sim_rot, strict=True)
        ]
    )
    reading = inputs.reading
    target = sample(reading, np.clip(times, 0.0, reading.duration)).target
    return SimulationResult(
        mechanism=mech.name,
        inputs=inputs,
        settings=settings,
        time=times,
        q=qs,
        reference=beta_ref,
        torque=torque,
        theory_position=theory.position,
        theory_rotation=theory.rotation,
        simulated_position=sim_pos,
        simulated_rotation=sim_rot,
        target=target,
        position_error=position_error,
        tilt_error=tilt_error,
        loop_drift=drift,
        loop_residual=residual,
        saturated_steps=saturated,
        wall_time=wall,
    )


def run_experiment(
    mech: Mechanism,
    reading: TrajectoryReading | None = None,
    settings: SimulationSettings | None = None,
    *,
    branch: str = "inward",
    start: float = 0.0,
    stop: float | None = None,
    knot_step: float | None = None,
) -> SimulationResult:
    """IK along the reading, then :func:`simulate`: the paper's Figs. 5-6 experiment.

    Args:
        mech: a coupled stack.
        reading: default the smoothed reading scaled to the stack's layers.
        settings: default :class:`SimulationSettings`.
        branch: IK branch.
        start, stop: time window [s].
        knot_step: IK knot spacing [s] (default :data:`rsrkit.trajectory.DEFAULT_KNOT_STEP`).
    """
    if mech.design is None:
        raise ParameterError(f"{mech.name} is not a 3-RSR stack")
    reading = reading or TrajectoryReading.smoothed(layers=mech.design.layers)
    options = {} if knot_step is None else {"knot_step": knot_step}
    inputs = input_trajectory(mech, reading, branch=branch, start=start, stop=stop, **options)
    return simulate(mech, inputs, settings)


def trajectory_summary(
    mech: Mechanism | None = None,
    reading: TrajectoryReading | None = None,
    settings: SimulationSettings | None = None,
    *,
    result: SimulationResult | None = None,
) -> str:
    """A few lines for ``rsrkit demo``: theory against simulation on the paper's trajectory.

    Args:
        mech: default the paper's double layer (``rsr_double``).
        reading, settings: see :func:`run_experiment`.
        result: an already computed result to describe instead.
    """
    if result is None:
        if mech is None:
            from ...rsr.registry import load

            mech = load("rsr_double")
        result = run_experiment(mech, reading, settings)
    r = result
    s = r.settings
    torques = ", ".join(f"{t * 1e3:.2f}" for t in r.max_torque)
    return "\n".join(
        [
            f"{r.mechanism}: {r.inputs.reading.describe()}",
            f"  inputs by numerical IK on {r.inputs.knot_time.size} knots "
            f"({r.inputs.solve_time:.2f} s; vs closed-form IK "
            f"{r.inputs.closed_form_deviation:.1e} rad)",
            f"  simulated {r.duration:g} s in {r.steps} steps of {s.dt * 1e3:g} ms "
            f"({s.stabilization} drift handling, {s.feedforward} feedforward): "
            f"{r.wall_time:.2f} s wall clock, {r.real_time_factor:.1f}x real time",
            f"  theory vs simulation: position {r.max_position_error * 1e3:.2e} mm, tilt "
            f"{math.degrees(r.max_tilt_error):.2e} deg (paper: < 0.1 mm; target < 1e-3 mm)",
            f"  loop drift per step {r.max_loop_drift:.1e} m (after projection "
            f"{r.loop_residual.max():.1e} m); largest motor torques ({torques}) mN m"
            + (f"; {r.saturated_steps} steps saturated" if r.saturated_steps else ""),
        ]
    )
