"""Batched forward kinematics against a loop of single calls, and its scaling with threads.

Issue 23's claim: ``forward_kinematics_batch`` picks the fast start itself (the family's
prediction, or a warm chain only when the rows are a path), runs natively with the GIL
released, scales with the cores (>= 1.8x on 2), and beats a Python loop of single calls
by >= 4x. All figures are measured side by side in one run (the least of ``--rounds``
interleaved rounds); the machine's load is printed beside them, as the ratios move with it.
The thread scaling of the claim comes from rounds of its own (`scaling`), in which two
spawned processes also run the one-thread batch alone and at once: the machine's own
2-core ceiling at the same moments (on this VM 1.97-2.02x when the host gives it two
cores, 1.45-1.56x in other minutes, and the threads' figure follows it).

    python benchmarks/batch_speed.py [--rows 5000] [--rounds 5]
"""

from __future__ import annotations

import argparse
import contextlib
import math
import multiprocessing
import os
import time
from pathlib import Path

import numpy as np

import rsrkit

ROBOTS = Path(__file__).resolve().parents[1] / "tests" / "data" / "robots"


def _rows(mech: rsrkit.Mechanism, n: int, spread: float, seed: int) -> np.ndarray:
    home = mech.motor_values(mech.q0)
    rng = np.random.default_rng(seed)
    rows = home + rng.uniform(-spread, spread, (n, home.size)) * mech.motor_units
    lo, hi = mech.motor_bounds
    return np.clip(rows, lo, hi)


def _path(mech: rsrkit.Mechanism, n: int, amplitude: float) -> np.ndarray:
    home = mech.motor_values(mech.q0)
    t = np.linspace(0.0, 1.0, n)[:, None]
    phase = np.linspace(0.0, 2.0, home.size)
    rows = home + amplitude * np.sin(2 * np.pi * t + phase) * mech.motor_units
    lo, hi = mech.motor_bounds
    return np.clip(rows, lo, hi)


def measure(
    label: str, mech: rsrkit.Mechanism, rows: np.ndarray, rounds: int, path: bool = False
) -> dict[str, float]:
    """The loop of single calls chains a path (``q0`` the previous answer), as a user would,
    over the same rows as the batch. A row that fails (a singular pose) costs the chained
    single call the native solve's continuation and its error, worded from the engine's
    attempts; the independent batch starts it cold from the family's
    prediction, refuses it after that attempt (forward.py: a singular attempt from the
    prediction gets no continuation) and reports it (tests/test_batch_refusals.py)."""
    n = len(rows)

    def loop() -> None:
        previous = None
        for motors in rows:
            sol = mech.forward_kinematics(motors, q0=previous, raise_on_failure=False)
            previous = sol if path and sol.converged else None

    options = {
        "default (its own choice)": {},
        "default, 1 thread": {"threads": 1},
        "default, 2 threads": {"threads": 2},
        "warm=True (a chain)": {"warm": True, "threads": 1},
    }
    outs = {name: mech.forward_kinematics_batch(rows, **o) for name, o in options.items()}
    # Interleaved rounds, the least time of each (the machine's contention only adds):
    # every figure sees the same stretches of a shared machine's load. Within a round each
    # runs twice in a row and the second counts too: right after another configuration's
    # work the caches hold that one's data (the loop's Python objects cost a 2-thread
    # batch 10-15 %), so each figure is its own steady state, as in repeated use.
    best = dict.fromkeys(["loop", *options], math.inf)
    for _ in range(rounds):
        for name in best:
            for _ in range(2):
                start = time.perf_counter()
                if name == "loop":
                    loop()
                else:
                    mech.forward_kinematics_batch(rows, **options[name])
                best[name] = min(best[name], time.perf_counter() - start)
    per_single = best["loop"] / n
    results = {name: (n / best[name], outs[name]) for name in options}
    print(f"\n{label}: {n} rows, nv {mech.model.nv}")
    print(f"  {'loop of single calls':34s} {1 / per_single:10.0f} /s")
    for name, (rate, out) in results.items():
        chosen = "warm chain" if out.warm else "independent"
        print(
            f"  {name:34s} {rate:10.0f} /s  {rate * per_single:5.1f}x the loop  "
            f"({chosen}, {out.native_rows}/{n} native, {int(out.converged.sum())} converged)"
        )
    one, two = results["default, 1 thread"][0], results["default, 2 threads"][0]
    print(f"  2 threads / 1 thread: {two / one:.2f}x  (cores: {os.cpu_count()})")
    rates = {name: rate for name, (rate, _) in results.items()}
    rates["loop"] = 1 / per_single
    return rates


def _ceiling_worker(name: str, rows: np.ndarray, barrier, connection) -> None:
    """One process of `process_ceiling`: a one-thread batch of ``rows`` on ``name`` per
    request, alone or (after ``barrier``) beside the other process; replies its seconds."""
    mech = rsrkit.load(name)
    mech.forward_kinematics_batch(rows[:50], threads=1)  # the engine built, caches warm
    while (request := connection.recv()) is not None:
        if request == "together":
            barrier.wait()
        start = time.perf_counter()
        mech.forward_kinematics_batch(rows, threads=1)
        connection.send(time.perf_counter() - start)


def scaling(mech: rsrkit.Mechanism, name: str, rows: np.ndarray, rounds: int):
    """(2 threads / 1 thread, two processes / one) on the batch of ``rows``, measured in the
    same interleaved rounds (the least time of each): the batch on 1 then 2 threads in
    this process, then the one-thread batch in a spawned process alone and in two at once.
    The second is the machine's own 2-core ceiling for the batch's work (no GIL, no shared
    memory: what two threads could reach at best on these cores; a VM's two vCPUs may
    share a physical core or be taken by the host), at the same moments as the first."""
    spawn = multiprocessing.get_context("spawn")
    barrier = spawn.Barrier(2)
    pipes = [spawn.Pipe() for _ in range(2)]
    workers = [
        spawn.Process(target=_ceiling_worker, args=(name, rows, barrier, child), daemon=True)
        for _, child in pipes
    ]
    for w in workers:
        w.start()
    for _, child in pipes:  # the workers hold their ends: a worker that dies ends recv()
        child.close()
    best = dict.fromkeys(("1 thread", "2 threads", "alone", "together"), math.inf)

    def batch(threads: int) -> float:
        start = time.perf_counter()
        mech.forward_kinematics_batch(rows, threads=threads)
        return time.perf_counter() - start

    try:
        for _ in range(rounds):
            best["1 thread"] = min(best["1 thread"], batch(1))
            best["2 threads"] = min(best["2 threads"], batch(2))
            pipes[0][0].send("alone")
            best["alone"] = min(best["alone"], pipes[0][0].recv())
            for parent, _ in pipes:
                parent.send("together")
            best["together"] = min(best["together"], max(parent.recv() for parent, _ in pipes))
        return best["1 thread"] / best["2 threads"], 2.0 * best["alone"] / best["together"]
    finally:
        for parent, _ in pipes:
            with contextlib.suppress(OSError):  # a worker that died has closed its end
                parent.send(None)
        for w in workers:
            w.join(timeout=30)


def claims(quick: bool = True) -> list[dict]:
    """Issue 23's batch claims, measured on the double layer's random rows (see
    benchmarks/measured.py): scaling with 2 threads, and the batch against the loop."""
    double = rsrkit.load("rsr_double")
    rows = _rows(double, 2000 if quick else 5000, 0.3, 1)
    r = measure("double layer, random rows (+-0.3 rad)", double, rows, 2 if quick else 5)
    threads, ceiling = scaling(double, "rsr_double", rows, 3 if quick else 10)
    versus = r["default (its own choice)"] / r["loop"]
    best = max(r["default, 1 thread"], r["default, 2 threads"], r["warm=True (a chain)"])
    picked = r["default (its own choice)"] / best
    return [
        {
            "claim": "FK batch, 2 threads / 1 thread (double layer)",
            "figure": f"{threads:.2f}x (two processes: {ceiling:.2f}x, the machine's ceiling)",
            "target": ">= 1.8x",
            "met": threads >= 1.8,
        },
        {
            "claim": (
                f"FK batch (its default: {os.cpu_count()} threads) / loop of single calls "
                "(double layer, random rows)"
            ),
            "figure": f"{versus:.1f}x (one thread: {r['default, 1 thread'] / r['loop']:.1f}x)",
            "target": ">= 4x",
            "met": versus >= 4.0,
        },
        {
            "claim": "FK batch default / best explicit start",
            "figure": f"{picked:.2f}",
            "target": ">= 0.9",
            "met": picked >= 0.9,
        },
    ]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=5000)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args(argv)
    print(rsrkit.native_status())
    print(f"load average: {open('/proc/loadavg').read().split()[:3]}")
    double = rsrkit.load("rsr_double")
    rows = _rows(double, args.rows, 0.3, 1)
    measure("double layer, random rows (+-0.3 rad)", double, rows, args.rounds)
    threads, ceiling = scaling(double, "rsr_double", rows, 2 * args.rounds)
    print(
        f"  in rounds of their own: 2 threads / 1 thread {threads:.2f}x, two processes / one "
        f"(the machine's ceiling for 2 threads) {ceiling:.2f}x"
    )
    digit = rsrkit.load(ROBOTS / "digit_like_2legs")
    measure(
        "digit_like_2legs, random rows (+-0.1)",
        digit,
        _rows(digit, args.rows // 5, 0.1, 2),
        args.rounds,
    )
    measure(
        "digit_like_2legs, a path", digit, _path(digit, args.rows // 5, 0.1), args.rounds, path=True
    )
    print(f"load average: {open('/proc/loadavg').read().split()[:3]}")


if __name__ == "__main__":
    main()
