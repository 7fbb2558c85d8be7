"""Trajectory simulation timings: simulated seconds per wall-clock second (not a test).

Run: python benchmarks/trajectory.py [--dt S] [--layers N ...]

For each stack (default: single and the paper's double), the paper's full 15 s
trajectory (smoothed reading, C2 blends of 0.5 s) is run: inputs by numerical IK on
10 ms knots, then Pinocchio's constraintDynamics at the time step dt (default 1 ms).
Printed: IK time, integration wall time, the real-time factor (target: 3, i.e. 15 s
simulated in 5 s), steps, and the largest theory-vs-simulation errors and loop drift,
for each drift handling: projection + Baumgarte with the light projection (the default)
and, in the same process, with the full one (proximal closure solve and conditioned
tangent at every step), then Baumgarte only. Last two lines per stack: the projection's
wall time per step in the two runs, their ratio and the largest difference between the
runs' configurations (they agree to round-off); then the two projections called
alternately on the run's states drifted by 1e-9 (a ratio that load changes during the
runs do not skew).
"""

from __future__ import annotations

import argparse
import math
import platform
import time

import numpy as np
import pinocchio as pin

import rsrkit
from rsrkit.core.dynamics.projection import StateProjection
from rsrkit.core.dynamics.simulation import (
    PROJECTION_ACCEPT,
    PROJECTION_TOLERANCE,
    SimulationSettings,
)
from rsrkit.core.solve.closure import ClosureTolerance
from rsrkit.rsr.experiment import simulate
from rsrkit.rsr.trajectory import TrajectoryReading, input_trajectory

RUNS = (("both", "light"), ("both", "full"), ("baumgarte", "light"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dt", type=float, default=1e-3, help="time step [s]")
    parser.add_argument("--layers", type=int, nargs="+", default=[1, 2], help="stack heights")
    args = parser.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}"
    )
    for layers in args.layers:
        mech = rsrkit.build(rsrkit.PAPER, layers=layers)
        reading = TrajectoryReading.smoothed(layers=layers)
        inputs = input_trajectory(mech, reading)
        print(f"\n{mech.name}: {reading.describe()}")
        print(
            f"  IK: {inputs.knot_time.size} knots in {inputs.solve_time:.2f} s "
            f"({inputs.iterations.mean():.2f} Newton steps per knot)"
        )
        runs = {}
        for stabilization, projection in RUNS:
            settings = SimulationSettings(
                dt=args.dt, stabilization=stabilization, projection=projection
            )
            r = runs[stabilization, projection] = simulate(mech, inputs, settings)
            label = f"{stabilization} ({projection})" if stabilization == "both" else stabilization
            print(
                f"  {label:12s}: {r.duration:g} s simulated in {r.wall_time:.2f} s wall clock "
                f"({r.steps} steps of {args.dt * 1e3:g} ms): real-time factor "
                f"{r.real_time_factor:.2f}; errors {r.max_position_error:.1e} m, "
                f"{math.degrees(r.max_tilt_error):.1e} deg; loop drift "
                f"{r.max_loop_drift:.1e} m; torques up to {r.max_torque.max() * 1e3:.1f} mN m"
                + (f"; {r.projection_fallbacks} fallbacks" if projection == "light" else "")
            )
        light, full = runs["both", "light"], runs["both", "full"]
        per_light = light.projection_time / light.steps
        per_full = full.projection_time / full.steps
        print(
            f"  projection per step: light {per_light * 1e6:.0f} us, full {per_full * 1e6:.0f} "
            f"us ({per_full / per_light:.1f}x); whole run {full.wall_time / light.wall_time:.2f}x "
            f"faster; configurations differ by {np.abs(light.q - full.q).max():.1e} at most"
        )
        per_light, per_full = _interleaved(mech, light.q[:: max(1, light.steps // 1000)])
        print(
            f"  projection interleaved on the run's states, drifted by 1e-9: light "
            f"{per_light * 1e6:.0f} us, full {per_full * 1e6:.0f} us ({per_full / per_light:.1f}x)"
        )


def _interleaved(mech, states: np.ndarray) -> tuple[float, float]:
    """Seconds per projection, light and full called alternately on the same drifted
    states (so that a change of machine load hits both alike)."""
    tol = ClosureTolerance.relative(PROJECTION_TOLERANCE, mech.scale)
    light = StateProjection(mech, tol, PROJECTION_ACCEPT * mech.scale, "light")
    full = StateProjection(mech, tol, PROJECTION_ACCEPT * mech.scale, "full")
    rng = np.random.default_rng(0)
    drifted = [pin.integrate(mech.model, q, 1e-9 * rng.standard_normal(mech.nv)) for q in states]
    v_motors = np.ones(mech.motor_v.size)
    spent = {"light": 0.0, "full": 0.0}
    for q in drifted:
        for name, projector in (("light", light), ("full", full)):
            start = time.perf_counter()
            projector.project(q, v_motors, 0.0)
            spent[name] += time.perf_counter() - start
    return spent["light"] / len(drifted), spent["full"] / len(drifted)


if __name__ == "__main__":
    main()
