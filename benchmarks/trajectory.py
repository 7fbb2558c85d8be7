"""Trajectory simulation timings: simulated seconds per wall-clock second (not a test).

Run: python benchmarks/trajectory.py [--dt S] [--layers N ...]

For each stack (default: single and the paper's double), the paper's full 15 s
trajectory (smoothed reading, C2 blends of 0.5 s) is run: inputs by numerical IK on
10 ms knots, then Pinocchio's constraintDynamics at the time step dt (default 1 ms).
Printed: IK time, integration wall time, the real-time factor (target: 3, i.e. 15 s
simulated in 5 s), steps, and the largest theory-vs-simulation errors and loop drift,
for each drift handling: projection + Baumgarte with the light projection (the default)
and, in the same process, with the full one (proximal closure solve and conditioned
tangent at every step), then Baumgarte only. Last line per stack: the projection's wall
time per step, light against full, their ratio, and the largest difference between the
two runs' configurations (they agree to round-off).
"""

from __future__ import annotations

import argparse
import math
import platform

import numpy as np

import rsrkit
from rsrkit.core.dynamics.simulation import SimulationSettings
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


if __name__ == "__main__":
    main()
