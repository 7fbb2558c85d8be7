"""Simulation step cost: rsrkit's compiled loop, its Python loop and MuJoCo's mj_step.

Run: python benchmarks/simulation_speed.py [--dt S] [--duration S] [--robots NAME ...]

For each robot, measured side by side in one process at the same time step dt (default
0.5 ms, the MJCF export's default):
- rsrkit native: ``track`` with the compiled loop (rsrkit.core.dynamics.native):
  Pinocchio's constraintDynamics (or the reduced dynamics on 3d loops), the
  computed-torque controller and the projection (the light path, or the full one where
  the passive block is not square, as Cassie's), per step;
- rsrkit Python: the same run on the Python loop (``native.python_only``);
- MuJoCo: its steps on the MJCF rsrkit exports for the same mechanism (``export_mjcf``,
  timestep dt), its position servos fed the same motor reference every step, in its own
  C loop (``mujoco.rollout``: no Python between the steps, as in rsrkit's compiled loop;
  the claim's figure); the same fed step by step from Python (``mj_step``, about 1 us of
  Python more per step) and ``mj_step(nstep=N)`` with the targets held are printed too.
After each run, the largest loop error of the states it produced, by rsrkit's own
measure (``solver.max_error``: loop gaps [m], 6d rotations and couplings [rad]):
rsrkit's before its projection (the drift of one step) and after it; MuJoCo's soft
equality constraints are never projected.

single and double follow a window of the paper's trajectory (smoothed reading) from
``--start``; cassie (example-robot-data) and any robot of tests/robot_corpus.py (e.g.
digit_like_2legs, 12 motors) hold their motors at home, under gravity. Times are CPU
seconds of this process (``time.process_time``: what another job on the core does not
add), the smallest of ``--rounds`` rounds, each round running every engine once (rsrkit's
and MuJoCo's interleaved: a machine speeding up during the run favours neither), with the
wall clock beside rsrkit's. Ratios are printed, never asserted; the machine's load is
printed before and after.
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
from mujoco import rollout as mujoco_rollout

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


def _cpu(run) -> tuple[float, object]:
    """(CPU time of one call of ``run`` [s], its result)."""
    tick = time.process_time()
    out = run()
    return time.process_time() - tick, out


def _refusal(mech, settings) -> str | None:
    """Why the compiled loop does not take this robot's run (None: it does)."""
    from rsrkit.core.dynamics.projection import StateProjection
    from rsrkit.core.dynamics.simulation import (
        PROJECTION_TOLERANCE,
        ConstrainedDynamics,
        projection_accept,
    )
    from rsrkit.core.solve.closure import ClosureTolerance

    projector = StateProjection(
        mech,
        ClosureTolerance.relative(PROJECTION_TOLERANCE, mech.scale),
        projection_accept(mech),
        settings.projection,
    )
    return native.refusal(ConstrainedDynamics(mech, settings), projector, settings)


def _mujoco(mech, reference, q_start, dt: float, steps: int):
    """MuJoCo's runs of ``steps`` steps: (the run with the servo targets set each step, the
    bare ``mj_step(nstep=steps)`` run, the largest loop error of the fed run's states), or a
    reason string."""
    try:
        # Without the collision geoms: with contacts off MuJoCo would only place them
        # (4 % of the double layer's step), and rsrkit's step places no geometry.
        settings = MjcfSettings(timestep=dt, force_limits=False, collision_geometry=False)
        export = export_mjcf(mech, settings, meshes="none")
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

    # MuJoCo's own C loop fed the same targets (``mujoco.rollout``): the fed run without
    # the Python between its steps, as rsrkit's compiled loop has none
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    reset()
    initial = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, initial, spec)
    controls = np.ascontiguousarray(ctrl[1 : steps + 1][None])
    states = np.empty((1, steps, initial.size))

    def rollout_run():
        mujoco_rollout.rollout(model, data, initial, controls, state=states)

    fed_run()
    fed_qpos = data.qpos.copy()
    rollout_run()
    qpos = states[0, -1, 1 : 1 + model.nq]  # FULLPHYSICS: time, qpos, qvel, ...
    if not np.allclose(qpos, fed_qpos, rtol=0.0, atol=1e-9):  # the same run, or no figure
        return f"MuJoCo's rollout is {np.abs(qpos - fed_qpos).max():.1e} from its fed run"

    def drift() -> float:
        reset()
        largest = 0.0
        every = max(1, steps // 200)
        for k in range(steps):
            data.ctrl[:] = ctrl[k + 1]
            mujoco.mj_step(model, data)
            if k % every == every - 1 or k == steps - 1:
                q = configuration_from_qpos(model, mech, data.qpos)
                largest = max(largest, mech.solver.max_error(q))
        return largest

    return fed_run, bare_run, rollout_run, drift


def measure(
    name: str,
    dt: float,
    duration: float,
    start: float = 4.5,
    rounds: int = 3,
    loops: tuple[str, ...] = ("native", "python"),
    echo=print,
) -> dict:
    """One robot side by side: rsrkit's ``loops`` and MuJoCo, ``echo`` printing each line.

    Every round runs each rsrkit loop and MuJoCo's two runs once, one after another, and
    each figure is its least CPU time over the rounds: a machine that speeds up or slows
    down during the process (a cold start, another job) moves them all alike, where
    measuring one engine's rounds before the other's would favour the later one.

    Returns a dict with, per rsrkit loop that ran, ``<loop>`` (CPU s per step),
    ``<loop> drift`` and ``<loop> residual`` (largest loop error before and after the
    projection) [m or rad]; ``ran``: the loop that took the run (``python`` where the
    compiled loop refuses it, which then runs in its place); ``mujoco``
    (CPU s per step of its rollout loop fed the targets), ``mujoco fed`` (step by step
    from Python), ``mujoco bare`` (targets held) and ``mujoco drift`` when MuJoCo ran.
    """
    settings = SimulationSettings(dt=dt)
    mech, reference, q_start = _case(name, start, duration)
    cl = mech.closed_loop
    echo(
        f"\n{mech.name} (nq {cl.nq}, nv {cl.nv}, {len(cl.closures)} loops, "
        f"{len(cl.couplings)} couplings, {cl.motors.v.size} motors), dt {dt * 1e3:g} ms, "
        f"{duration:g} s simulated:"
    )
    why = _refusal(mech, settings)
    labels = list(loops)
    if "native" in labels and why is not None:
        echo(f"  rsrkit native: not taken ({why}): the Python loop runs")
        labels.remove("native")
        if "python" not in labels:
            labels.append("python")

    def rsrkit_run(label: str):
        context = native.python_only() if label == "python" else contextlib.nullcontext()
        with context:
            return track(mech, reference, q_start, settings, progress=False)

    # the first round: each loop's result (and its error, the same on both loops: a
    # singular configuration), then MuJoCo's runs of as many steps
    runs, cpu = {}, {}
    for label in labels:
        try:
            cpu[label], runs[label] = _cpu(functools.partial(rsrkit_run, label))
        except RsrkitError as exc:
            echo(f"  rsrkit {label}: {exc}")
    out: dict = {}
    if not runs:
        return out
    steps = next(iter(runs.values())).torque.shape[0]
    found = _mujoco(mech, reference, q_start, dt, steps)
    timed = {label: functools.partial(rsrkit_run, label) for label in runs}
    if not isinstance(found, str):
        fed_run, bare_run, rollout_run, drift = found
        timed.update({"mujoco fed": fed_run, "mujoco bare": bare_run, "mujoco": rollout_run})
        cpu.update({name: _cpu(timed[name])[0] for name in ("mujoco fed", "mujoco bare", "mujoco")})
    for _ in range(rounds - 1):
        for label, run in timed.items():
            cpu[label] = min(cpu[label], _cpu(run)[0])
    for label, r in runs.items():
        out[label] = cpu[label] / steps
        out[f"{label} drift"] = float(r.loop_drift.max())
        out[f"{label} residual"] = float(r.loop_residual.max())
        echo(
            f"  rsrkit {label:6s}: {cpu[label] / steps * 1e6:8.1f} us/step CPU "
            f"({r.wall_time / steps * 1e6:.1f} wall; projection "
            f"{r.projection_time / steps * 1e6:.1f} wall, {r.projection_fallbacks} "
            f"fallbacks, {r.native_steps} steps native); loop drift "
            f"{r.loop_drift.max():.1e} before the projection, {r.loop_residual.max():.1e} after"
        )
    if "native" in runs and "python" in runs:
        a, b = runs["native"], runs["python"]
        echo(
            f"  native vs python: {cpu['python'] / cpu['native']:.1f}x less CPU; "
            f"largest configuration difference {np.abs(a.q - b.q).max():.1e}"
        )
    out["ran"] = "native" if "native" in runs else "python"
    if isinstance(found, str):
        echo(f"  MuJoCo: {found}")
        return out
    looped, fed, bare = (cpu[k] / steps for k in ("mujoco", "mujoco fed", "mujoco bare"))
    out.update({"mujoco": looped, "mujoco fed": fed, "mujoco bare": bare})
    out["mujoco drift"] = drift()
    echo(
        f"  MuJoCo: {looped * 1e6:8.1f} us/step CPU in its rollout loop fed the targets, "
        f"{fed * 1e6:.1f} us fed from Python step by step, {bare * 1e6:.1f} us with the "
        f"targets held (mj_step nstep); loop error of its states {out['mujoco drift']:.1e}"
    )
    for label in runs:
        per = out[label]
        echo(
            f"  rsrkit {label} / MuJoCo: {per / looped:.2f}x its rollout step, "
            f"{per / fed:.2f}x the fed step, {per / bare:.2f}x the held one"
        )
    return out


def claims(quick: bool = True) -> list[dict]:
    """Issue 23's simulation claims (see benchmarks/measured.py), at the MJCF export's
    0.5 ms step: the double layer's step against MuJoCo's, both loop drifts over 1 s of
    the paper's trajectory, and Cassie's step against MuJoCo's (0.1 s quick, 1 s full)."""
    dt, rounds = 5e-4, 2 if quick else 3
    silent = lambda *_: None  # noqa: E731
    double = measure("double", dt, 1.0, rounds=rounds, loops=("native",), echo=silent)
    cassie = measure(
        "cassie",
        dt,
        0.1 if quick else 1.0,
        rounds=1 if quick else 2,
        loops=("native",),
        echo=silent,
    )
    rows = []
    ran = double.get("ran")
    if ran is None or "mujoco" not in double:
        rows.append(
            {"claim": "double layer step", "figure": "did not run", "target": "", "met": None}
        )
        return rows
    ratio = double[ran] / double["mujoco"]
    rows.append(
        {
            "claim": f"double layer step ({ran} loop) / MuJoCo's step in its rollout loop "
            "(same dt, same targets)",
            "figure": (
                f"{ratio:.2f}x ({double[ran] * 1e6:.1f} vs {double['mujoco'] * 1e6:.1f} us; "
                f"{double[ran] / double['mujoco fed']:.2f}x its step fed from Python)"
            ),
            "target": "<= 1x",
            "met": ratio <= 1.0,
        }
    )
    drift = double[f"{ran} drift"]
    rows.append(
        {
            "claim": "loop drift over 1 s (rsrkit's per step; the states' loop error, both)",
            "figure": (
                f"{drift:.1e} m per step before the projection; the states' largest loop "
                f"error {double[f'{ran} residual']:.0e} vs MuJoCo's "
                f"{double['mujoco drift']:.1e} (m or rad)"
            ),
            "target": "< 1e-9 m",
            "met": drift < 1e-9,
        }
    )
    ran = cassie.get("ran")
    if ran is not None and "mujoco" in cassie:
        ratio = cassie[ran] / cassie["mujoco"]
        figure = f"{ratio:.1f}x ({cassie[ran] * 1e6:.0f} vs {cassie['mujoco'] * 1e6:.1f} us)"
    else:
        ratio, figure = None, "did not run"
    rows.append(
        {
            "claim": f"Cassie step ({ran or 'no'} loop) / MuJoCo's step in its rollout loop "
            "(same dt)",
            "figure": figure,
            "target": "printed beside MuJoCo's",
            "met": None,
        }
    )
    return rows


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
    for name in args.robots:
        measure(name, args.dt, args.duration, args.start, args.rounds)
    print(f"\nload after: {_load()}")


if __name__ == "__main__":
    main()
