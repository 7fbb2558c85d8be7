"""Workspace sweep timings (not a test).

Run: python benchmarks/workspace.py [--samples N] [--check N]

Prints, for the paper's double layer (and the single for comparison):
- the time of a full sweep of N random inputs (default 10^5): the vectorised closed
  form classifying every sample (singular, legs crossing, colliding, closed), then the
  height bands and the Monte Carlo volume; the target of issue 6 is < 10 s for 10^5
  double-layer samples;
- the per-sample rate of the closed form alone (stack poses of a 10^5 batch) and of
  Pinocchio's closure solve (``mech.forward_kinematics`` from the home pose, the
  verification path) on a random subset, and their ratio; the subset's largest
  difference between the two.
"""

from __future__ import annotations

import argparse
import platform
import time

import rsrkit
from rsrkit.rsr import closed_form
from rsrkit.rsr import workspace as ws


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=100_000, help="inputs swept")
    parser.add_argument("--check", type=int, default=200, help="samples solved by Pinocchio")
    args = parser.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}"
    )
    params = rsrkit.PAPER
    for name, layers in (("rsr_double", 2), ("rsr_single", 1)):
        mech = rsrkit.load(name)
        start = time.perf_counter()
        report = ws.workspace(params, layers, args.samples, name=name)
        sweep = time.perf_counter() - start
        target = " (target < 10 s)" if layers == 2 and args.samples == 100_000 else ""
        print(
            f"\n{name}: sweep of {report.samples} random inputs + volume "
            f"({report.volume.points} Monte Carlo points): {sweep:.2f} s{target}"
        )
        print(ws.format_reports([report]))
        beta = ws.input_samples(params, args.samples, seed=1)
        start = time.perf_counter()
        closed_form.stack_poses(beta, params, layers=layers)
        per_cf = (time.perf_counter() - start) / beta.shape[0]
        start = time.perf_counter()
        classified = ws.classify(beta, params, layers)
        per_classify = (time.perf_counter() - start) / beta.shape[0]
        check = ws.check_with_pinocchio(mech, classified, count=args.check, seed=2)
        print(
            f"  closed form: {per_cf * 1e6:.3f} us/sample (poses), {per_classify * 1e6:.2f} "
            "us/sample (full classification)"
        )
        print(
            f"  Pinocchio closure solve: {check.seconds_per_sample * 1e6:.0f} us/sample on "
            f"{check.checked} samples; ratio {check.seconds_per_sample / per_cf:.0f}x (poses), "
            f"{check.seconds_per_sample / per_classify:.0f}x (classification)"
        )
        print(
            f"  agreement: {check.max_position_difference:.1e} m, "
            f"{check.max_rotation_difference:.1e} rad; {check.designed}/{check.checked} in "
            "the designed mode"
        )


if __name__ == "__main__":
    main()
