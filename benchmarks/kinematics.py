"""Forward kinematics timings, measured side by side in one run (not a test).

Run: python benchmarks/kinematics.py [--samples N]

Prints the median time per pose of
- rsrkit's Pinocchio FK (proximal closure solve), cold from the level home pose and
  warm along a smooth trajectory (previous solution as warm start), single and double;
- the paper's closed form, one pose at a time and per pose in a batch of 10^5;
- the obvious alternative a user would write: scipy.optimize.least_squares on the six
  leg equations (rsrkit.rsr.leg_equations), started from the level home pose;
and the ratios between them, with the targets of issue 3.

Cold inputs are random within +-0.3 rad of the home input (tilts up to ~35 deg per
layer); the trajectory is a smooth closed loop of amplitude 0.2 rad in 400 steps.
"""

from __future__ import annotations

import argparse
import math
import platform
import statistics
import time

import numpy as np
from _timing import median_us

import rsrkit
from rsrkit.rsr import closed_form
from rsrkit.rsr.leg_equations import solve_legs_least_squares


def _trajectory(home: float, steps: int = 400) -> np.ndarray:
    t = np.linspace(0.0, 2.0 * math.pi, steps)
    return home + 0.2 * np.stack([np.cos(t), np.cos(t + 2.1), np.cos(t + 4.2)], axis=1)


def _warm_us(mech: rsrkit.Mechanism, path: np.ndarray) -> tuple[float, float]:
    sol = mech.forward_kinematics(path[0])
    times, iterations = [], []
    for beta in path[1:]:
        start = time.perf_counter()
        sol = mech.forward_kinematics(beta, q0=sol)
        times.append(time.perf_counter() - start)
        iterations.append(sol.iterations)
    return statistics.median(times) * 1e6, float(np.mean(iterations))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=300, help="poses per timed case")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    params = rsrkit.PAPER
    cold = params.home_input + rng.uniform(-0.3, 0.3, (args.samples, 3))
    path = _trajectory(params.home_input)
    single, double = rsrkit.load("rsr_single"), rsrkit.load("rsr_double")
    for mech in (single, double):  # warm up caches and imports
        mech.forward_kinematics(cold[0])

    rows: dict[str, float] = {}
    rows["pinocchio FK cold, single"] = median_us(single.forward_kinematics, cold)
    rows["pinocchio FK cold, double"] = median_us(double.forward_kinematics, cold)
    warm_single, it_single = _warm_us(single, path)
    warm_double, it_double = _warm_us(double, path)
    rows["pinocchio FK warm, single"] = warm_single
    rows["pinocchio FK warm, double"] = warm_double
    rows["closed form, one pose, single"] = median_us(
        lambda b: closed_form.layer_pose(b, params), cold
    )
    rows["closed form, one pose, double"] = median_us(
        lambda b: closed_form.stack_poses(b, params, layers=2), cold
    )
    batch = params.home_input + rng.uniform(-0.3, 0.3, (100_000, 3))
    for layers in (1, 2):
        best = math.inf
        for _ in range(3):
            start = time.perf_counter()
            closed_form.stack_poses(batch, params, layers=layers)
            best = min(best, time.perf_counter() - start)
        name = "single" if layers == 1 else "double"
        rows[f"closed form, batch 1e5, {name} (per pose)"] = best / batch.shape[0] * 1e6
    few = cold[: max(20, args.samples // 10)]
    rows["scipy least_squares, single"] = median_us(
        lambda b: solve_legs_least_squares(b, params), few
    )

    print(
        f"rsrkit {rsrkit.__version__}, Python {platform.python_version()}, numpy "
        f"{np.__version__}, {platform.machine()}; medians per pose"
    )
    for name, us in rows.items():
        print(f"  {name:44s} {us:10.2f} us")
    print(f"  (warm iterations per step: single {it_single:.2f}, double {it_double:.2f})")
    batch_rate = 1e6 / rows["closed form, batch 1e5, double (per pose)"]
    ratio = rows["scipy least_squares, single"] / rows["pinocchio FK cold, single"]
    print("ratios")
    print(f"  least_squares / pinocchio FK cold (single)   {ratio:8.1f} x")
    print(
        f"  pinocchio FK cold / closed form one pose     "
        f"{rows['pinocchio FK cold, single'] / rows['closed form, one pose, single']:8.1f} x"
    )
    print(
        f"  cold / warm (single)                         "
        f"{rows['pinocchio FK cold, single'] / rows['pinocchio FK warm, single']:8.1f} x"
    )
    print("targets (issue 3)")
    checks = [
        ("cold FK single <= 150 us", rows["pinocchio FK cold, single"] <= 150),
        ("cold FK double <= 300 us", rows["pinocchio FK cold, double"] <= 300),
        ("warm FK <= 60 us (single)", rows["pinocchio FK warm, single"] <= 60),
        ("warm FK <= 60 us (double)", rows["pinocchio FK warm, double"] <= 60),
        (f"batched closed form >= 1e6 poses/s (double: {batch_rate:.2e})", batch_rate >= 1e6),
        (f"pinocchio FK >= 10x faster than least_squares ({ratio:.0f}x)", ratio >= 10),
    ]
    for label, ok in checks:
        print(f"  [{'met' if ok else 'NOT met'}] {label}")


if __name__ == "__main__":
    main()
