"""How forward kinematics scales with the robot, side by side in one run (issue 23; not a test).

Run: python benchmarks/fk_scaling.py [--layers 1 2 4 8 16] [--steps N] [--rounds N] [--no-limit]

Prints, per robot, the median wall-clock us per warm FK call (along a Lissajous motor
path, each call warm-started from the previous solution) and per cold call (from home,
the default options: the 3-RSR family's closed-form prediction where there is one), and
the same per loop, for

- N-layer 3-RSR stacks (``rsrkit.build(PAPER, layers=N)``, what ``rsrkit generate
  --layers N`` writes), with the ratio of the 16-layer (the largest asked) to the 2-layer;
- example-robot-data's Cassie (``rsrkit.load("cassie")``: nv 42, 10 motors, 6d loops) and
  the corpus's largest robots (tests/robot_corpus.py, by nv);
- beside each, the C++ limit: the same engine (fk_engine.hpp) in a standalone program
  with no Python in the loop (benchmarks/native/fk_limit.cpp, built as fk_speed.py builds
  it; ``--no-limit`` skips it), and for the stacks the engine with its sparse
  factorisation turned off (``RSRKIT_NATIVE_BAND=never``: the dense LU) and with the band
  instead of the default block-triangular form (``RSRKIT_NATIVE_BAND=always``), so both
  gains are measured in the same run.

Each figure is the smallest median over ``--rounds`` rounds, the robots interleaved in
every round (contention from other processes only adds). The load average is printed at
the start and at the end: absolute numbers move with it, the ratios much less.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from _timing import fk_engine_header

import rsrkit
from rsrkit.core.solve import native

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from tests.robot_corpus import load_robot  # noqa: E402

#: The corpus's largest robots by nv (tests/robot_corpus.py; strandbeest nv 73, 36 loops).
LARGEST = ("drake_strandbeest", "old_digit_like_2legs", "true_talos_2_legs")


def _path(mech, steps: int, amplitude: float) -> np.ndarray:
    """A smooth motor path through home (each motor its own frequency and phase)."""
    home = mech.motor_values(mech.q0)
    t = np.linspace(0.0, 2.0 * math.pi, steps)[:, None]
    k = np.arange(home.size)[None, :]
    lo, hi = mech.motor_bounds
    return np.clip(home + amplitude * np.sin((1 + k % 3) * t + 0.7 * k), lo, hi)


def _warm_us(mech, path: np.ndarray) -> float:
    sol = mech.forward_kinematics(path[0])
    times = []
    for motors in path[1:]:
        start = time.perf_counter()
        sol = mech.forward_kinematics(motors, q0=sol)
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e6


def _cold_us(mech, samples: np.ndarray) -> float:
    times = []
    for motors in samples:
        start = time.perf_counter()
        mech.forward_kinematics(motors)
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e6


def _forced(mech, choice: str):
    """The same mechanism whose engine was built with RSRKIT_NATIVE_BAND=choice ("never":
    the dense LU, "always": the band)."""
    os.environ["RSRKIT_NATIVE_BAND"] = choice
    try:
        copy = mech.copy()  # a new workspace, hence a new engine built now
        native.engine_of(copy)
    finally:
        del os.environ["RSRKIT_NATIVE_BAND"]
    return copy


def _limit(program, mech, path, cold, rounds, work) -> dict[str, float]:
    from fk_speed import run_limit

    cases = {
        # predict, as a Python call: a family's closed form where it agrees (forward.py)
        "warm": {"warm": True, "predict": True, "motors": path},
        "cold": {"warm": False, "predict": True, "motors": cold},
    }
    out = run_limit(program, mech, cases, rounds, work)
    return {name: us for name, (us, _, finished, n) in out.items() if finished == n}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layers", type=int, nargs="+", default=[1, 2, 4, 8, 16])
    parser.add_argument("--steps", type=int, default=200, help="warm path steps")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds")
    parser.add_argument("--no-limit", action="store_true", help="skip the C++ limit")
    args = parser.parse_args()
    if not fk_engine_header("measure"):
        return
    robots: dict[str, object] = {}
    forced: dict[str, dict[str, object]] = {"dense warm": {}, "band warm": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.layers:
            robots[f"{n}-layer"] = mech = rsrkit.build(rsrkit.PAPER, layers=n)
            forced["dense warm"][f"{n}-layer"] = _forced(mech, "never")
            forced["band warm"][f"{n}-layer"] = _forced(mech, "always")
        robots["cassie"] = rsrkit.load("cassie")
        for name in LARGEST:
            robots[name] = load_robot(name, Path(tmp))
        rng = np.random.default_rng(0)
        paths, colds = {}, {}
        for name, mech in robots.items():
            paths[name] = _path(mech, args.steps, 0.05)
            home = mech.motor_values(mech.q0)
            lo, hi = mech.motor_bounds
            spread = rng.uniform(-0.05, 0.05, (max(20, args.steps // 4), home.size))
            colds[name] = np.clip(home + spread * mech.motor_units, lo, hi)
        limits: dict[str, dict[str, list[float]]] = {}
        program = None
        if not args.no_limit:
            from fk_speed import build_limit

            program, why = build_limit(ROOT / "build" / "fk-limit")
            if program is None:
                print(f"C++ limit skipped: {why}")
        rows: dict[str, dict[str, list[float]]] = {name: {} for name in robots}
        for _ in range(args.rounds):
            for name, mech in robots.items():
                r = rows[name]
                r.setdefault("warm", []).append(_warm_us(mech, paths[name]))
                r.setdefault("cold", []).append(_cold_us(mech, colds[name]))
                for column, copies in forced.items():
                    if name in copies:
                        r.setdefault(column, []).append(_warm_us(copies[name], paths[name]))
                if program is not None:
                    got = _limit(program, mech, paths[name], colds[name], 1, Path(tmp))
                    for case, us in got.items():
                        limits.setdefault(name, {}).setdefault(case, []).append(us)
    best = {name: {k: min(v) for k, v in r.items()} for name, r in rows.items()}
    best_limit = {name: {k: min(v) for k, v in r.items()} for name, r in limits.items()}
    print(
        "\nmedian us per FK call (smallest over rounds), per loop in brackets; C++ limit: the "
        "same engine without Python; dense, band: the engine with RSRKIT_NATIVE_BAND=never, "
        "=always"
    )
    print(
        f"{'robot':22} {'nv':>4} {'loops':>5} {'warm':>16} {'cold':>16} {'C++ warm':>9} "
        f"{'C++ cold':>9} {'dense warm':>10} {'band warm':>10}"
    )
    for name, mech in robots.items():
        b, lim = best[name], best_limit.get(name, {})
        loops = len(mech.closed_loop.closures)
        cells = [
            f"{b['warm']:7.1f} [{b['warm'] / loops:6.2f}]",
            f"{b['cold']:7.1f} [{b['cold'] / loops:6.2f}]",
            f"{lim['warm']:9.1f}" if "warm" in lim else f"{'n/a':>9}",
            f"{lim['cold']:9.1f}" if "cold" in lim else f"{'n/a':>9}",
            f"{b['dense warm']:10.1f}" if "dense warm" in b else f"{'':>10}",
            f"{b['band warm']:10.1f}" if "band warm" in b else f"{'':>10}",
        ]
        print(f"{name:22} {mech.nv:4d} {loops:5d} " + " ".join(cells))
    largest = f"{max(args.layers)}-layer"
    if "2-layer" in best and largest != "2-layer":
        warm = best[largest]["warm"] / best["2-layer"]["warm"]
        cold = best[largest]["cold"] / best["2-layer"]["cold"]
        dense_ratio = best[largest]["dense warm"] / best["2-layer"]["dense warm"]
        band_ratio = best[largest]["band warm"] / best["2-layer"]["band warm"]
        print(
            f"\n{largest} / 2-layer: warm {warm:.1f}x, cold {cold:.1f}x (target: within 10x); "
            f"with the dense LU: warm {dense_ratio:.1f}x; with the band: warm {band_ratio:.1f}x"
        )
    if "warm" in best_limit.get("cassie", {}):
        ratio = best["cassie"]["warm"] / best_limit["cassie"]["warm"]
        cold = best["cassie"]["cold"] / best_limit["cassie"]["cold"]
        print(
            f"cassie against the C++ limit: warm {ratio:.2f}x, cold {cold:.2f}x (target: "
            "within 1.5x)"
        )
    print(f"load average {os.getloadavg()[0]:.2f} at the end")


def claims(quick: bool = True) -> list[dict]:
    """Issue 23's scaling claims (see benchmarks/measured.py): warm FK of the 16-layer
    stack against the 2-layer, and Cassie against the C++ limit (the same engine, no
    Python), measured side by side."""
    steps, rounds = (60, 2) if quick else (200, 3)
    stacks = {n: rsrkit.build(rsrkit.PAPER, layers=n) for n in (2, 16)}
    warm = {
        n: min(_warm_us(m, _path(m, steps, 0.1)) for _ in range(rounds)) for n, m in stacks.items()
    }
    ratio = warm[16] / warm[2]
    out = [
        {
            "claim": "warm FK, 16-layer / 2-layer stack",
            "figure": f"{ratio:.1f}x ({warm[16]:.0f} / {warm[2]:.0f} us)",
            "target": "<= 10x",
            "met": ratio <= 10.0,
        }
    ]
    cassie = rsrkit.load("cassie")
    path = _path(cassie, steps, 0.05)
    from fk_speed import build_limit

    program, why = build_limit(ROOT / "build" / "fk-limit")  # before any round: a build
    if program is None:
        out.append(
            {
                "claim": "Cassie warm FK / C++ limit",
                "figure": f"no limit: {why}",
                "target": "<= 1.5x",
                "met": None,
            }
        )
        return out
    # interleaved rounds, the least of each: both sides see the same stretches of the load
    ours, limit = math.inf, math.inf
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(rounds):
            ours = min(ours, _warm_us(cassie, path))
            once = _limit(program, cassie, path, path[:20], 1, Path(tmp)).get("warm")
            limit = math.inf if once is None else min(limit, once)
    if not math.isfinite(limit):
        out.append(
            {
                "claim": "Cassie warm FK / C++ limit",
                "figure": "the limit did not finish",
                "target": "<= 1.5x",
                "met": None,
            }
        )
        return out
    out.append(
        {
            "claim": "Cassie warm FK / C++ limit (same engine, no Python)",
            "figure": f"{ours / limit:.2f}x ({ours:.0f} / {limit:.0f} us)",
            "target": "<= 1.5x",
            "met": ours / limit <= 1.5,
        }
    )
    return out


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    main()
