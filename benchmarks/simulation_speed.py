"""Simulation step cost: rsrkit's compiled loop, its Python loop and MuJoCo's mj_step.

Run: python benchmarks/simulation_speed.py [--dt S] [--duration S] [--robots NAME ...]

For each robot, measured side by side in one process at the same time step dt (default
0.5 ms, the MJCF export's default):
- rsrkit native: ``track`` with the compiled loop (rsrkit.core.dynamics.native):
  Pinocchio's constraintDynamics, the computed-torque controller and the light
  projection, per step;
- rsrkit Python: the same run on the Python loop (``native.python_only``);
- MuJoCo: ``mj_step`` on the MJCF rsrkit exports for the same mechanism (``export_mjcf``,
  timestep dt), its position servos fed the same motor reference every step; the cost
  of the bare ``mj_step(nstep=N)`` call is printed too (no Python between the steps).
After each run, the largest loop error of the states it produced, by rsrkit's own
measure (``solver.max_error``: loop gaps [m], 6d rotations and couplings [rad]):
rsrkit's before its projection (the drift of one step) and after it; MuJoCo's soft
equality constraints are never projected.

single and double follow a window of the paper's trajectory (smoothed reading) from
``--start``; cassie (example-robot-data) and any robot of tests/robot_corpus.py (e.g.
digit_like_2legs, 12 motors) hold their motors at home, under gravity. Times are CPU
seconds of this process (``time.process_time``: what another job on the core does not
add), the smallest of ``--rounds`` runs, with the wall clock beside rsrkit's. Ratios are
printed, never asserted; the machine's load is printed before and after.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import mujoco
import numpy as np

import rsrkit
from rsrkit.core.dynamics import native
from rsrkit.core.dynamics.reference import spline_reference
from rsrkit.core.dynamics.simulation import SimulationSettings, track
from rsrkit.errors import RsrkitError
from rsrkit.interop.mjcf import MjcfSettings, export_mjcf
from rsrkit.interop.mujoco_check import (
    configuration_from_qpos,
    load_model,
    qpos_from_configuration,
)
from rsrkit.rsr.trajectory import TrajectoryReading, input_trajectory

ROOT = Path(__file__).resolve().parents[1]


def _load() -> str:
    try:
        with open("/proc/loadavg") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return "n/a"


def _case(name: str, start: float, duration: float):
    """(mechanism, motor reference, start configuration)."""
    if name in ("single", "double"):
        layers = 1 if name == "single" else 2
        mech = rsrkit.build(rsrkit.PAPER, layers=layers)
        reading = TrajectoryReading.smoothed(layers=layers)
        inputs = input_trajectory(mech, reading, start=start, stop=start + duration)
        return mech, inputs, inputs.q[0]
    if name == "cassie":
        mech = rsrkit.load_example_robot(name)
    else:  # a robot of the test corpus
        sys.path.insert(0, str(ROOT))
        from tests.robot_corpus import load_robot

        mech = load_robot(name, Path(tempfile.mkdtemp()))
    home = mech.motor_values(mech.q0)
    times = np.array([0.0, duration])
    return mech, spline_reference(times, np.vstack([home, home])), mech.q0


def _cpu(run, rounds: int):
    """(smallest CPU time of ``rounds`` calls [s], the last call's result)."""
    best, out = float("inf"), None
    for _ in range(rounds):
        tick = time.process_time()
        out = run()
        best = min(best, time.process_time() - tick)
    return best, out


def _refusal(mech, settings) -> str | None:
    """Why the compiled loop does not take this robot's run (None: it does)."""
    from rsrkit.core.dynamics.projection import StateProjection
    from rsrkit.core.dynamics.simulation import (
        PROJECTION_ACCEPT,
        PROJECTION_TOLERANCE,
        ConstrainedDynamics,
    )
    from rsrkit.core.solve.closure import ClosureTolerance

    projector = StateProjection(
        mech,
        ClosureTolerance.relative(PROJECTION_TOLERANCE, mech.scale),
        PROJECTION_ACCEPT * mech.scale,
        settings.projection,
    )
    return native.refusal(ConstrainedDynamics(mech, settings), projector, settings)


def _mujoco(mech, reference, q_start, dt: float, steps: int, rounds: int):
    """(CPU s per step with the servo targets set each step, per bare mj_step, largest
    loop error of MuJoCo's states) or a reason string."""
    try:
        export = export_mjcf(mech, MjcfSettings(timestep=dt, force_limits=False), meshes="none")
        model = load_model(export.xml)
    except RsrkitError as exc:
        return f"no MJCF: {exc}"
    names = [
        mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, int(j))
        for j in model.actuator_trnid[:, 0]
    ]
    motors = list(mech.actuation.motors)
    if sorted(names) != sorted(motors):
        return f"the MJCF actuators drive {names}, not the motors {motors}"
    order = [motors.index(n) for n in names]
    times = reference.start + dt * np.arange(steps + 1)
    ctrl = np.ascontiguousarray(reference.evaluate(times)[:, order])
    data = mujoco.MjData(model)
    qpos0 = qpos_from_configuration(model, mech, q_start)

    def reset():
        mujoco.mj_resetData(model, data)
        data.qpos[:] = qpos0
        mujoco.mj_forward(model, data)

    def fed_run():
        reset()
        for k in range(steps):
            data.ctrl[:] = ctrl[k + 1]
            mujoco.mj_step(model, data)

    def bare_run():
        reset()
        data.ctrl[:] = ctrl[0]
        mujoco.mj_step(model, data, nstep=steps)

    fed = _cpu(fed_run, rounds)[0] / steps
    bare = _cpu(bare_run, rounds)[0] / steps
    reset()
    drift = 0.0
    every = max(1, steps // 200)
    for k in range(steps):
        data.ctrl[:] = ctrl[k + 1]
        mujoco.mj_step(model, data)
        if k % every == every - 1 or k == steps - 1:
            q = configuration_from_qpos(model, mech, data.qpos)
            drift = max(drift, mech.solver.max_error(q))
    return fed, bare, drift


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dt", type=float, default=5e-4, help="time step [s]")
    parser.add_argument("--duration", type=float, default=1.0, help="simulated time [s]")
    parser.add_argument("--start", type=float, default=4.5, help="trajectory window start [s]")
    parser.add_argument("--rounds", type=int, default=3, help="timed runs; the least CPU wins")
    parser.add_argument(
        "--robots", nargs="+", default=["single", "double", "cassie"], help="robots"
    )
    args = parser.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"python {platform.python_version()}, mujoco {mujoco.__version__}; load {_load()}"
    )
    print(f"rsrkit: {native.native_status()}")
    settings = SimulationSettings(dt=args.dt)
    for name in args.robots:
        mech, reference, q_start = _case(name, args.start, args.duration)
        cl = mech.closed_loop
        print(
            f"\n{mech.name} (nq {cl.nq}, nv {cl.nv}, {len(cl.closures)} loops, "
            f"{len(cl.couplings)} couplings, {cl.motors.v.size} motors), dt {args.dt * 1e3:g} ms, "
            f"{args.duration:g} s simulated:"
        )
        runs, cpu = {}, {}
        why = _refusal(mech, settings)
        for label in ("native", "python"):
            if label == "native" and why is not None:
                print(f"  rsrkit native: not taken ({why}): the Python loop runs")
                continue
            context = native.python_only() if label == "python" else contextlib.nullcontext()
            try:
                with context:
                    cpu[label], r = _cpu(
                        functools.partial(
                            track, mech, reference, q_start, settings, progress=False
                        ),
                        args.rounds,
                    )
            except RsrkitError as exc:  # the same on both loops (a singular configuration)
                print(f"  rsrkit {label}: {exc}")
                continue
            runs[label] = r
            steps = r.torque.shape[0]
            print(
                f"  rsrkit {label:6s}: {cpu[label] / steps * 1e6:8.1f} us/step CPU "
                f"({r.wall_time / steps * 1e6:.1f} wall; projection "
                f"{r.projection_time / steps * 1e6:.1f} wall, {r.projection_fallbacks} "
                f"fallbacks, {r.native_steps} steps native); loop drift "
                f"{r.loop_drift.max():.1e} before the projection, {r.loop_residual.max():.1e} after"
            )
        if "native" in runs and "python" in runs:
            a, b = runs["native"], runs["python"]
            print(
                f"  native vs python: {cpu['python'] / cpu['native']:.1f}x less CPU; "
                f"largest configuration difference {np.abs(a.q - b.q).max():.1e}"
            )
        if not runs:
            continue
        steps = next(iter(runs.values())).torque.shape[0]
        found = _mujoco(mech, reference, q_start, args.dt, steps, args.rounds)
        if isinstance(found, str):
            print(f"  MuJoCo: {found}")
            continue
        fed, bare, drift = found
        print(
            f"  MuJoCo mj_step: {fed * 1e6:8.1f} us/step CPU with the targets set from "
            f"Python, {bare * 1e6:.1f} us bare; loop drift {drift:.1e}"
        )
        for label, r in runs.items():
            per = cpu[label] / r.torque.shape[0]
            print(
                f"  rsrkit {label} / MuJoCo: {per / fed:.2f}x the fed step, {per / bare:.2f}x "
                "the bare one"
            )
    print(f"\nload after: {_load()}")


if __name__ == "__main__":
    main()
