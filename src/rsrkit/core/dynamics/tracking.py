"""How well any mechanism follows a motor reference in constrained dynamics: motor
tracking error, loop drift and, for a frame path, the frame's distance to its target.

The simulation is [`rsrkit.core.dynamics.simulation.track`][] from the closed
configuration at the reference's start (forward kinematics from home). The frame error
is measured with Pinocchio's kinematics of the simulated configuration at each target's
time (the simulation sample nearest it) against that target: an independent check of
the IK that made the motor reference and of the tracking.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ...errors import RsrkitError
from ..model.closed_loop import ModelLike, closed_loop_of
from ..model.configuration import frame_placements
from ..model.motors import motor_values
from ..solve.forward import forward_kinematics
from ..solve.options import FKOptions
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
    if run.dt != settings.dt:  # the step that divides the window (MotorTrack.dt)
        settings = replace(settings, dt=run.dt)
    motors = np.array([motor_values(cl, q) for q in run.q])
    motor_error = np.abs(motors - run.reference).max(axis=1)
    frame_error = rotation_error = None
    if frame is not None and targets is not None and target_time is not None:
        placements = _frame_at_times(cl, run, reference, motors, frame, target_time)
        pairs = list(zip(placements, targets, strict=True))
        frame_error = np.array([np.linalg.norm(m.translation - t[:3]) for m, t in pairs])
        if targets.shape[1] == 6:
            rotation_error = np.array(
                [np.linalg.norm(pin.log3(pin.exp3(t[3:]).T @ m.rotation)) for m, t in pairs]
            )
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


def _frame_at_times(cl, run: MotorTrack, reference, motors, frame: str, times) -> list:
    """The simulated frame's placement at each of ``times`` [s], between the run's samples:
    closed (FK, warm from the nearest sample) at the motors the run had there, the
    reference's plus its tracking error interpolated from the two samples around. Judged
    at the nearest sample instead, a target between samples was off by the frame's speed
    times up to dt / 2 (5.7e-5 m for a 4e-14 m IK path at 1 ms)."""
    lag = motors - run.reference  # the simulated motors minus the reference's, at samples
    last = run.time.size - 1
    wanted = reference.evaluate(np.asarray(times, dtype=float))
    out = []
    for t, motors_t in zip(times, wanted, strict=True):
        i = int(np.clip(np.searchsorted(run.time, t) - 1, 0, max(last - 1, 0)))
        j = min(i + 1, last)
        span = run.time[j] - run.time[i]
        w = float(np.clip((t - run.time[i]) / span, 0.0, 1.0)) if span > 0.0 else 0.0
        nearest = i if w < 0.5 else j
        at = motors_t + (1.0 - w) * lag[i] + w * lag[j]
        try:
            sol = forward_kinematics(cl, at, FKOptions(q0=run.q[nearest], frames=[frame]))
            out.append(sol.frames[frame])
        except RsrkitError:  # not closed there (a singularity): the nearest sample's
            out.append(frame_placements(cl, run.q[nearest], [frame])[frame])
    return out
