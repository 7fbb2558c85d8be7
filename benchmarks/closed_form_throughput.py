"""Throughput of the closed-form forward kinematics (poses per second).

Run: python benchmarks/closed_form_throughput.py [N]. Prints the best of five runs for
one batch of N random inputs (single layer, coupled double, uncoupled double), and the
closed-form inverse kinematics on the same batch.
"""

from __future__ import annotations

import sys
import time

import numpy as np
import pinocchio as pin

import rsrkit
from rsrkit.rsr import closed_form as cf


def _best(fn, repeats: int = 5) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def main(n: int) -> None:
    rng = np.random.default_rng(0)
    params = rsrkit.PAPER
    beta = rng.uniform(0.45, 1.0, (n, 3))
    beta2 = rng.uniform(0.45, 1.0, (n, 3))
    top = cf.stack_poses(beta, params, layers=1).top
    rv = np.array([pin.log3(r) for r in top.rotation])
    z, rx, ry = top.position[:, 2], rv[:, 0], rv[:, 1]
    cases = {
        "single layer FK": lambda: cf.layer_pose(beta, params),
        "double coupled FK": lambda: cf.stack_poses(beta, params, layers=2),
        "double uncoupled FK": lambda: cf.stack_poses(
            [beta, beta2], params, layers=2, coupled=False
        ),
        "single layer IK": lambda: cf.inverse_kinematics(z, rx, ry, params),
    }
    print(f"batch N = {n}, numpy {np.__version__}")
    for name, fn in cases.items():
        seconds = _best(fn)
        print(f"{name:22s} {seconds * 1e3:8.2f} ms  {n / seconds:12.3e} poses/s")


if __name__ == "__main__":
    main(int(float(sys.argv[1])) if len(sys.argv) > 1 else 100_000)
