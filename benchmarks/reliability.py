"""The reliability sweeps of tests/test_reliability.py at full size: thousands of seeded
inputs per mechanism against the independent references, with a table of outcomes.

    python benchmarks/reliability.py [--samples N] [--corpus-samples M] [--ik-samples K]
    python benchmarks/reliability.py --only frame-ik   # the frame-IK sweeps alone
    python benchmarks/reliability.py --only simulation # both simulation loops, every robot

Every answer rsrkit returns is compared with tests/rsr_reference.py (3-RSR stacks) or
tests/reference/ (the public corpus); "wrong" must be 0 everywhere, "refused regular" is
the share of regular, reachable inputs that rsrkit refused. The frame-IK part also
times hostile targets: the slowest call [s of CPU] over targets drawn in the ball of
each frame's reach bound (mostly outside the workspace) and one far beyond it. The
simulation part runs every corpus robot and example-robot-data's Cassie for 30 ms on
the compiled loop and on the Python one, each projection: the largest configuration
difference, and the largest loop error of the compiled run's states
(``solver.max_error``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import rsrkit  # noqa: E402
from tests import rsr_reference as rr  # noqa: E402
from tests.reference import load_reference, loop_residual, motor_values  # noqa: E402
from tests.robot_corpus import CORPUS_OPTIONS, CORPUS_REFUSED  # noqa: E402
from tests.test_reliability import CORPUS  # noqa: E402


def stacks(samples: int) -> None:
    print(f"3-RSR stacks, {samples} inputs per sweep (seeded)")
    print(
        f"{'mechanism':18s} {'sweep':8s} {'cases':>6s} {'right':>6s} {'wrong':>6s} "
        f"{'refused regular':>16s} {'refused near-singular':>22s} {'s':>6s}"
    )
    for label, params, layers, coupled in rr.mechanism_cases():
        mech = rsrkit.build(params, layers=layers, coupled=coupled)
        args = (mech, params, layers, coupled, samples)
        sweeps = {
            "cold": (rr.sweep_fk, args, {"seed": 11}),
            "numeric": (rr.sweep_fk, args, {"seed": 12, "predict": False}),
            "warm": (rr.sweep_fk, args, {"seed": 13, "warm_jump": 0.5}),
        }
        if coupled:
            sweeps["ik"] = (rr.sweep_ik, (mech, params, layers, samples), {"seed": 14})
        for kind, (run, positional, keywords) in sweeps.items():
            tick = time.perf_counter()
            t = run(*positional, **keywords)
            c = t.counts
            print(
                f"{label:18s} {kind:8s} {t.total:6d} {c['right_regular'] + c['right_near']:6d} "
                f"{c['wrong']:6d} {c['refused_regular']:8d} ({100 * t.refusal_rate():5.2f} %) "
                f"{c['refused_near']:22d} {time.perf_counter() - tick:6.1f}"
            )
            for case in t.wrong[:3]:
                print("   WRONG", case)


def corpus(samples: int) -> None:
    print(f"\nPublic corpus, {samples} random motor offsets within +-0.05 of home")
    rng = np.random.default_rng(2026)
    total = answered = 0
    for folder in sorted(p for p in CORPUS.iterdir() if (p / "robot.yaml").is_file()):
        if folder.name in CORPUS_REFUSED:
            print(f"{folder.name:22s} refused at load, as documented")
            continue
        mech = rsrkit.load(folder, **CORPUS_OPTIONS.get(folder.name, {}))
        ref = load_reference(folder)
        home = mech.motor_values(mech.q0)
        lo, hi = mech.motor_bounds
        ok = wrong = refused = 0
        tick = time.perf_counter()
        for _ in range(samples):
            motors = np.clip(home + rng.uniform(-0.05, 0.05, home.size) * mech.motor_units, lo, hi)
            try:
                sol = mech.forward_kinematics(motors)
            except rsrkit.RsrkitError:
                refused += 1
                continue
            gap = np.abs(loop_residual(ref, sol.q)).max()
            off = np.abs(motor_values(ref, sol.q) - motors).max()
            if gap > 1e-8 * mech.scale * max(1.0, mech.tolerance / 1e-11) or off > 1e-10:
                wrong += 1
            else:
                ok += 1
        total += samples
        answered += ok
        print(
            f"{folder.name:22s} right {ok:5d} wrong {wrong} refused {refused:4d} "
            f"({time.perf_counter() - tick:.1f} s)"
        )
    print(f"corpus: {answered} of {total} answered ({100 * answered / max(total, 1):.1f} %)")


def simulation() -> None:
    """Both loops on every robot: the same states (Cassie's soft passive directions
    amplify round-off to ~1e-10), closed within the projection's acceptance."""
    import tempfile

    from rsrkit.core.dynamics import native
    from rsrkit.core.dynamics.reference import spline_reference
    from rsrkit.core.dynamics.simulation import SimulationSettings, projection_accept, track
    from tests.robot_corpus import ROBOTS, load_robot

    print(
        "\nSimulation, 30 ms of motor moves (+-0.02 of home), compiled loop vs Python "
        f"({native.native_status()})"
    )
    work = Path(tempfile.mkdtemp())
    differ = 0
    # the corpus ("cassie": the SDF one of its repository) and example-robot-data's Cassie
    robots = [(name, lambda name=name: load_robot(name, work)) for name in ROBOTS]
    robots.append(("cassie (ERD)", lambda: rsrkit.load_example_robot("cassie")))
    for name, load in robots:
        mech = load()
        if mech.closed_loop.solver.rows == 0:
            continue
        home = mech.motor_values(mech.q0)
        offset = np.random.default_rng(3).uniform(-0.02, 0.02, home.size) * mech.motor_units
        reference = spline_reference([0.0, 0.03], np.vstack([home, home + offset]))
        for path in ("light", "full"):
            settings = SimulationSettings(dt=5e-4, projection=path)
            try:
                fast = track(mech, reference, mech.q0, settings)
                with native.python_only():
                    slow = track(mech, reference, mech.q0, settings)
            except rsrkit.RsrkitError as exc:
                print(f"{name:24s} {path:5s} refused: {exc}")
                continue
            gap = np.abs(fast.q - slow.q).max()
            closed = max(mech.closed_loop.solver.max_error(q) for q in fast.q)
            bad = gap > 1e-9 or closed > projection_accept(mech)
            differ += bad
            print(
                f"{name:24s} {path:5s} {fast.native_steps:2d}/{fast.torque.shape[0]} compiled, "
                f"states {gap:.1e} apart, loops {closed:.1e}{'  DIFFER' if bad else ''}"
            )
    print(f"simulation: {differ} runs that differ")


def frame_ik(samples: int) -> None:
    print(
        f"\nFrame IK from home to targets of random inputs ({samples} full poses, "
        f"{2 * samples} positions per stack; seeded)"
    )
    print(
        f"{'mechanism':18s} {'target':9s} {'cases':>6s} {'right':>6s} {'wrong':>6s} "
        f"{'refused regular':>16s} {'s':>6s}"
    )
    for label, mech in (
        ("rsr_double", rsrkit.load("rsr_double")),
        ("3-layer stack", rsrkit.build(rsrkit.PAPER, layers=3)),
    ):
        layers = mech.design.layers
        for full, n, seed in ((True, samples, 21), (False, 2 * samples, 22)):
            tick = time.process_time()
            t = rr.sweep_frame_ik(mech, mech.design.layer, layers, n, seed, full=full)
            c = t.counts
            print(
                f"{label:18s} {'pose' if full else 'position':9s} {t.total:6d} "
                f"{c['right_regular'] + c['right_near']:6d} {c['wrong']:6d} "
                f"{c['refused_regular']:8d} ({100 * t.refusal_rate():5.2f} %) "
                f"{time.process_time() - tick:6.1f}"
            )
            for case in (t.wrong + t.refused_regular)[:3]:
                print("   ", case)
        hostile_targets(label, mech)


def hostile_targets(label: str, mech, count: int = 40) -> None:
    """The slowest IK call [s of CPU] over targets in the reach bound's ball."""
    import pinocchio as pin

    from rsrkit.core.solve.reach import frame_reach

    frame = mech.platform
    bound = frame_reach(mech, [frame])[frame]
    rng = np.random.default_rng(23)
    slowest = {"position": 0.0, "pose": 0.0}
    for _ in range(count):
        d = rng.normal(size=3)
        p = d / np.linalg.norm(d) * bound * rng.uniform() ** (1 / 3)
        for kind, target in (("position", p), ("pose", pin.SE3(pin.exp3(rng.normal(size=3)), p))):
            tick = time.process_time()
            try:
                mech.inverse_kinematics({frame: target})
            except rsrkit.RsrkitError:
                pass
            slowest[kind] = max(slowest[kind], time.process_time() - tick)
    tick = time.process_time()
    try:
        mech.inverse_kinematics({frame: (1e308, 0.0, 0.06)})
    except rsrkit.UnreachableError:
        pass
    far = time.process_time() - tick
    print(
        f"{label:18s} hostile: slowest of {count} targets in the reach ball "
        f"{slowest['position']:.2f} s (position), {slowest['pose']:.2f} s (pose); "
        f"(1e308, 0, 0.06): {far:.4f} s"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--samples", type=int, default=2000)
    parser.add_argument("--corpus-samples", type=int, default=200)
    parser.add_argument("--ik-samples", type=int, default=750)
    parser.add_argument("--only", choices=("stacks", "corpus", "frame-ik", "simulation"))
    args = parser.parse_args()
    if args.only in (None, "stacks"):
        stacks(args.samples)
    if args.only in (None, "corpus"):
        corpus(args.corpus_samples)
    if args.only in (None, "frame-ik"):
        frame_ik(args.ik_samples)
    if args.only in (None, "simulation"):
        simulation()


if __name__ == "__main__":
    main()
