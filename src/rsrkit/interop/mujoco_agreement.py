"""MuJoCo against rsrkit on any robot: where its servos settle, and what they hold.

MuJoCo shares no code with rsrkit: it integrates the exported bodies under position servos
with soft loop constraints. Two comparisons:

- [`agreement`][] (zero gravity, the kinematic scene): drive the servos to motor targets,
  let the motion die out, and compare every MuJoCo body and site with the Pinocchio frame of
  the same name in rsrkit's forward kinematics at those targets. Idle freedoms (passive
  motions the motors do not fix) are wherever MuJoCo's dynamics left them, so rsrkit's FK is
  started from MuJoCo's rest pose and keeps them; ``branch_error`` then checks that the
  frames the motors do fix are those of rsrkit's FK from home (same assembly branch).
- [`holding`][] (gravity on): at rest the servos' forces balance gravity; compare
  MuJoCo's actuator forces with rsrkit's gravity compensation at the pose MuJoCo holds.
  A pose that is still creeping when the time runs out counts as held when it is
  quasi-static: every velocity- or acceleration-dependent force below
  [`QUASI_STATIC`][] of the servo forces (reachy_mini's rods turn about their own axes
  at 8e-5 rad/s under a 5e-11 N m gravity torque, their centres of mass being a hair off
  those axes: an overdamped pendulum with a time constant of minutes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..core.dynamics.inverse_dynamics import gravity_compensation
from ..core.frames import frame_id
from ..core.mechanism import Mechanism
from ..core.solve.structure import idle_basis
from .mjcf import MjcfSettings, mjcf_xml
from .mujoco_check import (
    MAX_DURATION,
    RAMP_DURATION,
    configuration_from_qpos,
    load_model,
    settle,
)

__all__ = ["QUASI_STATIC", "HoldingTorques", "MujocoAgreement", "agreement", "holding"]

#: Settings of the kinematic comparison: zero gravity, servos not force-limited (an
#: effort limit only slows the motion down, and the Gepetto models' 1 N m placeholders
#: cannot move their 1e6 kg links in any reasonable time).
KINEMATIC = MjcfSettings(gravity=False, force_limits=False)
#: Settings of the holding comparison (gravity on, no force limit).
HOLDING = MjcfSettings(gravity=True, force_limits=False)
#: A pose still moving at the end of the budget is held when its dynamic forces (inertial,
#: Coriolis, damping) stay below this fraction of the largest servo force: they then change
#: the holding torques by no more than that (500 times below the tests' tolerance).
QUASI_STATIC = 1e-6
#: A frame counts as fixed by the motors when the idle motions move it by less than this
#: [m per unit idle motion, or rad].
_FIXED = 1e-9


@dataclass(frozen=True)
class MujocoAgreement:
    """MuJoCo's settled pose against rsrkit's FK at one motor setting.

    Attributes:
        robot: mechanism name.
        motors: the motor targets [rad or m].
        position_error: largest distance between a MuJoCo body or site and the rsrkit frame
            of the same name [m].
        rotation_error: largest rotation angle between them [rad].
        worst: the body or site with the largest position error.
        motor_error: largest |MuJoCo motor position - target| [rad or m].
        loop_residual: rsrkit's loop residual at MuJoCo's rest configuration [m or rad].
        constraint_residual: MuJoCo's own largest equality-constraint violation.
        branch_error: largest difference, over the frames the motors fix, between rsrkit's
            FK from MuJoCo's pose and rsrkit's FK from home [m] (0 without idle freedoms).
        settle_time: simulated time until rest [s].
        idle: idle freedoms of the mechanism.
        compared: number of bodies and sites compared.
    """

    robot: str
    motors: np.ndarray
    position_error: float
    rotation_error: float
    worst: str
    motor_error: float
    loop_residual: float
    constraint_residual: float
    branch_error: float
    settle_time: float
    idle: int
    compared: int


@dataclass(frozen=True)
class HoldingTorques:
    """MuJoCo's servo forces holding a pose against gravity, and rsrkit's statics there.

    Attributes:
        robot: mechanism name.
        mujoco: (motors,) MuJoCo's actuator forces at rest [N m or N].
        rsrkit: (motors,) rsrkit's gravity compensation at MuJoCo's rest pose [N m or N].
        relative_error: max |mujoco - rsrkit| / max |rsrkit|.
        q: the closed configuration compared (rsrkit's, from MuJoCo's rest pose).
        settled: MuJoCo came to rest (every joint velocity below the settling threshold);
            False: the pose was quasi-static (``dynamic_ratio`` <= [`QUASI_STATIC`][]).
        dynamic_ratio: MuJoCo's dynamic forces at the end over its largest servo force.
    """

    robot: str
    mujoco: np.ndarray
    rsrkit: np.ndarray
    relative_error: float
    q: np.ndarray
    settled: bool
    dynamic_ratio: float


def _frames(model, data) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """World (position, rotation) of every named MuJoCo body (but the world) and site."""
    out = {}
    for b in range(1, model.nbody):
        out[model.body(b).name] = (data.xpos[b].copy(), data.xmat[b].reshape(3, 3).copy())
    for s in range(model.nsite):
        out[model.site(s).name] = (data.site_xpos[s].copy(), data.site_xmat[s].reshape(3, 3))
    return out


def _rest_data(model, qpos: np.ndarray):
    import mujoco

    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    return data


def _fixed_frames(mech: Mechanism, q: np.ndarray, names) -> list[str]:
    """The frames whose placement no idle motion changes at q."""
    if not mech.passive.idle:
        return list(names)
    N = idle_basis(mech.closed_loop, mech.solver.constraint_jacobian(q))
    data = mech.model.createData()
    pin.computeJointJacobians(mech.model, data, q)
    pin.updateFramePlacements(mech.model, data)
    out = []
    for name in names:
        Jf = pin.getFrameJacobian(
            mech.model, data, frame_id(mech.model, name), pin.ReferenceFrame.LOCAL
        )
        if np.abs(Jf @ N).max() <= _FIXED:
            out.append(name)
    return out


def agreement(
    mech: Mechanism,
    motors,
    *,
    model=None,
    ramp: float = RAMP_DURATION,
    max_duration: float = MAX_DURATION,
) -> MujocoAgreement:
    """MuJoCo's settled pose against rsrkit's FK at ``motors`` [rad or m] (module
    docstring); ``model``: a compiled zero-gravity export of ``mech`` (default: exported
    with ``KINEMATIC``)."""
    model = load_model(mjcf_xml(mech, KINEMATIC, meshes="none")) if model is None else model
    cold = mech.forward_kinematics(motors)
    rest = settle(model, cold.motors, ramp=ramp, max_duration=max_duration)
    q_mj = configuration_from_qpos(model, mech, rest.qpos)
    warm = mech.forward_kinematics(cold.motors, q0=q_mj) if mech.passive.idle else cold
    frames = _frames(model, _rest_data(model, rest.qpos))
    names = [n for n in frames if mech.model.existFrame(n)]
    ref = mech.frame_placements(warm.q, names)
    dp, dr, worst = 0.0, 0.0, ""
    for name in names:
        p, R = frames[name]
        d = float(np.linalg.norm(p - ref[name].translation))
        if d >= dp:
            dp, worst = d, name
        dr = max(dr, float(np.linalg.norm(pin.log3(R.T @ ref[name].rotation))))
    branch = 0.0
    if mech.passive.idle:
        fixed = _fixed_frames(mech, cold.q, names)
        home = mech.frame_placements(cold.q, fixed)
        there = mech.frame_placements(warm.q, fixed)
        branch = max(
            (float(np.linalg.norm(home[n].translation - there[n].translation)) for n in fixed),
            default=0.0,
        )
    motor_error = float(np.abs(mech.motor_values(q_mj) - cold.motors).max(initial=0.0))
    return MujocoAgreement(
        robot=mech.name,
        motors=cold.motors,
        position_error=dp,
        rotation_error=dr,
        worst=worst,
        motor_error=motor_error,
        loop_residual=mech.solver.max_error(q_mj),
        constraint_residual=rest.constraint_residual,
        branch_error=branch,
        settle_time=rest.time,
        idle=mech.passive.idle,
        compared=len(names),
    )


def holding(
    mech: Mechanism,
    motors,
    *,
    model=None,
    ramp: float = RAMP_DURATION,
    max_duration: float = MAX_DURATION,
) -> HoldingTorques:
    """MuJoCo's actuator forces at rest under gravity against rsrkit's gravity compensation
    at the pose MuJoCo holds (module docstring); ``motors``: the held motor values [rad,
    or m for prismatic motors]; ``ramp``: the servos' ramp to them [s]; ``max_duration``:
    simulated time allowed to come to rest [s]; ``model``: a compiled export of ``mech``
    with gravity (default: exported with ``HOLDING``)."""
    model = load_model(mjcf_xml(mech, HOLDING, meshes="none")) if model is None else model
    target = mech.motor_vector(motors)
    rest = settle(model, target, ramp=ramp, max_duration=max_duration, static_tol=QUASI_STATIC)
    force = float(np.abs(rest.actuator_force).max(initial=0.0))
    ratio = rest.dynamic_force / force if force > 0.0 else math.inf
    q_mj = configuration_from_qpos(model, mech, rest.qpos)
    # MuJoCo's soft loops leave its rest pose open by ~1e-10 of the size: close it to 1e-9
    held = mech.forward_kinematics(mech.motor_values(q_mj), q0=q_mj, tol=1e-9)
    ours = gravity_compensation(mech, held.q).torque
    theirs = rest.actuator_force
    scale = float(np.abs(ours).max(initial=0.0))
    error = float(np.abs(theirs - ours).max(initial=0.0)) / scale if scale > 0 else 0.0
    return HoldingTorques(mech.name, theirs, ours, error, held.q, rest.settled, ratio)
