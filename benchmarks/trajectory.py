"""Trajectory simulation timings: simulated seconds per wall-clock second (not a test).

Run: python benchmarks/trajectory.py [--dt S] [--layers N ...]

For each stack (default: single and the paper's double), the paper's full 15 s
trajectory (smoothed reading, C2 blends of 0.5 s) is run twice: inputs by numerical IK
on 10 ms knots, then Pinocchio's constraintDynamics at the time step dt (default 1 ms).
Printed: IK time, integration wall time, the real-time factor (target of issue 6: > 1,
i.e. 15 s simulated in < 15 s), steps, and the largest theory-vs-simulation errors and
loop drift, for each drift handling (projection + Baumgarte, Baumgarte only).
"""

from __future__ import annotations

import argparse
import math
import platform

import rsrkit
from rsrkit.core.dynamics.simulation import SimulationSettings
from rsrkit.rsr.experiment import simulate
from rsrkit.rsr.trajectory import TrajectoryReading, input_trajectory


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
        for stabilization in ("both", "baumgarte"):
            r = simulate(mech, inputs, SimulationSettings(dt=args.dt, stabilization=stabilization))
            print(
                f"  {stabilization:9s}: {r.duration:g} s simulated in {r.wall_time:.2f} s "
                f"wall clock ({r.steps} steps of {args.dt * 1e3:g} ms): real-time factor "
                f"{r.real_time_factor:.2f}; errors {r.max_position_error:.1e} m, "
                f"{math.degrees(r.max_tilt_error):.1e} deg; loop drift "
                f"{r.max_loop_drift:.1e} m; torques up to {r.max_torque.max() * 1e3:.1f} mN m"
            )


if __name__ == "__main__":
    main()
