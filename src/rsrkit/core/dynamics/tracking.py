"""How well any mechanism follows a motor reference in constrained dynamics: motor
tracking error, loop drift and, for a frame path, the frame's distance to its target.

The simulation is [`rsrkit.core.dynamics.simulation.track`][] from the closed
configuration at the reference's start (forward kinematics from home). The frame error
is measured with Pinocchio's kinematics of the simulated configuration at each target's
time (the simulation sample nearest it) against that target: an independent check of
the IK that made the motor reference and of the tracking.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..frames import frame_id
from ..model.closed_loop import ModelLike, closed_loop_of
from ..model.motors import motor_values
from ..solve.forward import forward_kinematics
from .simulation import MotorTrack, SimulationSettings, track

if TYPE_CHECKING:
    from .simulation import MotorReference

__all__ = ["TrackingReport", "track_reference"]


@dataclass(frozen=True, eq=False)
class TrackingReport:
    """A simulated run against its reference.

    Attributes:
        mechanism: the mechanism's name.
        run: the simulation (time, q, reference, torque, loop drift and residual).
        settings: how it was simulated.
        motors: (n, motors) simulated motor values [rad or m].
        motor_error: (n,) largest |simulated - reference| motor value [rad or m].
        frame: the frame of a frame path, or None.
        frame_error: (targets,) distance of the frame's origin to each target [m], or None.
        rotation_error: (targets,) rotation angle of the frame to each target [rad], or None.
    """

    mechanism: str
    run: MotorTrack
    settings: SimulationSettings
    motors: np.ndarray
    motor_error: np.ndarray
    frame: str | None = None
    frame_error: np.ndarray | None = None
    rotation_error: np.ndarray | None = None

    @property
    def steps(self) -> int:
        return int(self.run.time.size - 1)

    @property
    def duration(self) -> float:
        return float(self.run.time[-1] - self.run.time[0])

    def to_json(self) -> dict:
        """A JSON-ready summary (SI units)."""

        def peak(a):
            return None if a is None else float(np.max(a))

        return {
            "frame": self.frame,
            "steps": self.steps,
            "dt": self.settings.dt,
            "duration": self.duration,
            "max_motor_error": float(self.motor_error.max()),
            "max_loop_drift": float(self.run.loop_drift.max()),
            "max_loop_residual": float(self.run.loop_residual.max()),
            "max_frame_error": peak(self.frame_error),
            "max_rotation_error": peak(self.rotation_error),
            "max_torque": [float(v) for v in np.abs(self.run.torque).max(axis=0)],
            "saturated_steps": int(self.run.saturated_steps),
            "wall_time": float(self.run.wall_time),
        }


def track_reference(
    mechanism: ModelLike,
    reference: MotorReference,
    settings: SimulationSettings | None = None,
    *,
    frame: str | None = None,
    target_time: np.ndarray | None = None,
    targets: np.ndarray | None = None,
) -> TrackingReport:
    """Simulate ``mechanism`` tracking ``reference`` and measure how well it does.

    Args:
        mechanism: any loaded mechanism (or its closed-loop model).
        reference: motor values over time (``start``, ``stop``, ``evaluate``).
        settings: time step, controller and drift handling.
        frame, target_time, targets: for a frame path: the frame, the target times [s]
            and (n, 3) positions [m] (or (n, 6) with a rotation vector [rad]).
    """
    cl = closed_loop_of(mechanism)
    settings = settings or SimulationSettings()
    start = forward_kinematics(cl, reference.evaluate(np.array([reference.start]))[0])
    run = track(cl, reference, start.q, settings)
    motors = np.array([motor_values(cl, q) for q in run.q])
    motor_error = np.abs(motors - run.reference).max(axis=1)
    frame_error = rotation_error = None
    if frame is not None and targets is not None and target_time is not None:
        fid = frame_id(cl.model, frame)
        data = cl.model.createData()
        picks = np.clip(np.searchsorted(run.time, target_time), 0, run.time.size - 1)
        before = np.clip(picks - 1, 0, run.time.size - 1)
        closer = np.abs(run.time[before] - target_time) < np.abs(run.time[picks] - target_time)
        picks = np.where(closer, before, picks)
        frame_error = np.empty(picks.size)
        rotation_error = np.empty(picks.size) if targets.shape[1] == 6 else None
        for k, i in enumerate(picks):
            pin.framesForwardKinematics(cl.model, data, run.q[i])
            placement = data.oMf[fid]
            frame_error[k] = np.linalg.norm(placement.translation - targets[k, :3])
            if rotation_error is not None:
                wanted = pin.exp3(targets[k, 3:])
                rotation_error[k] = np.linalg.norm(pin.log3(wanted.T @ placement.rotation))
    return TrackingReport(
        mechanism=cl.name,
        run=run,
        settings=settings,
        motors=motors,
        motor_error=motor_error,
        frame=frame,
        frame_error=frame_error,
        rotation_error=rotation_error,
    )
