"""Calibration timing: the paper's double layer identified from 200 measured poses (not a
test; the claims are checked in tests/test_calibration_rsr.py).

Run: python benchmarks/calibration.py [--poses N] [--set legs|design] [--full-pose]
[--spread RAD] [--seed S]

A double layer perturbed like a manufactured one (per-leg radii and link lengths off by
0.1-1 mm, angles and motor zeros by 0.1-0.5 deg) is measured at N random poses over the
motor range (within ``--spread`` of home) where the nominal model is regular and the
built one closes on the nominal's branch, with 10 um of noise (its own forward
kinematics: this times rsrkit, the independent truth is the tests'). Printed: the load
average, the calibration's wall time (target: a few seconds) and its parts, as separate
calls of the same work: closing the N poses on the nominal model, one identification Jacobian,
and the rest (the Levenberg-Marquardt iterations and the report); then the iterations,
the RMS residual before and after and the largest error of a value in standard errors.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pinocchio as pin

import rsrkit
from rsrkit.core.calibration import calibrate, identification_jacobian
from rsrkit.core.calibration.measurements import from_arrays
from rsrkit.core.calibration.parameters import apply
from rsrkit.core.solve.forward import forward_kinematics
from rsrkit.core.solve.options import FKOptions
from rsrkit.rsr.calibration import calibration_parameters

NOISE = 10e-6
#: Poses are measured where the nominal model is this far from a forward singularity
#: (reciprocal condition of its passive block), as a plan would choose them (the tests' rule).
REGULAR = 1e-2


class Instance(NamedTuple):
    """One simulated calibration: the nominal model, the set, its true values, the data."""

    mech: object
    params: object
    truth: np.ndarray
    data: object


def instance(poses: int, set_name: str, full_pose: bool, seed: int, spread: float) -> Instance:
    """A built double layer and its simulated measurements (module docstring)."""
    mech = rsrkit.build(rsrkit.PAPER, layers=2)
    params = calibration_parameters(mech.design, set_name)
    rng = np.random.default_rng(seed)
    truth = np.array(
        [
            rng.choice([-1.0, 1.0])
            * (rng.uniform(0.1e-3, 1e-3) if u == "m" else math.radians(rng.uniform(0.1, 0.5)))
            for u in params.units
        ]
    )
    real = apply(mech, params, truth)
    frame = "l2_platform"
    lower, upper = mech.motor_bounds
    home = rsrkit.PAPER.home_input
    lower, upper = np.maximum(lower, home - spread), np.minimum(upper, home + spread)
    drawn = rng.uniform(lower, upper, (10 * poses, 3))
    nominal = mech.forward_kinematics_batch(drawn, warm=False)
    found = []
    for i in np.flatnonzero(nominal.converged & (nominal.rcond > REGULAR)):
        options = FKOptions(q0=nominal.q[i], frames=(frame,), mode="any", raise_on_failure=False)
        built = forward_kinematics(real, drawn[i], options)
        if built.converged:
            found.append((i, built.frames[frame]))
        if len(found) == poses:
            break
    if len(found) < poses:
        raise SystemExit(f"only {len(found)} of {len(drawn)} drawn poses are usable")
    readings = drawn[[i for i, _ in found]]
    targets = np.array([np.r_[M.translation, pin.log3(M.rotation)] for _, M in found])
    targets[:, :3] += rng.normal(0.0, NOISE, (poses, 3))
    if not full_pose:
        targets = targets[:, :3]
    return Instance(mech, params, truth, from_arrays(mech, readings, targets, frame=frame))


def _load() -> str:
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "n/a"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=200)
    parser.add_argument("--set", default="legs", choices=("legs", "design"))
    parser.add_argument("--full-pose", action="store_true")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--spread", type=float, default=np.pi, help="of the motors about home [rad]"
    )
    args = parser.parse_args()
    print(f"load average {_load()}")
    mech, params, truth, data = instance(
        args.poses, args.set, args.full_pose, args.seed, args.spread
    )
    readings, frame = data.readings, data.frame

    start = time.perf_counter()
    result = calibrate(mech, data, params)
    total = time.perf_counter() - start

    start = time.perf_counter()
    mech.forward_kinematics_batch(readings, frames=[frame], warm=False)
    closing = time.perf_counter() - start
    start = time.perf_counter()
    identification_jacobian(mech, params, readings, frame, pose=args.full_pose)
    jacobian = time.perf_counter() - start

    z = np.abs(result.values - truth) / result.standard_errors
    print(
        f"rsr_double, {args.poses} poses ({'poses' if args.full_pose else 'points'}), "
        f"{len(params)} parameters ({args.set}), noise {NOISE * 1e6:g} um"
    )
    print(f"calibration: {total:.2f} s, {result.iterations} iterations")
    print(f"  close the poses once (nominal): {closing * 1e3:.0f} ms")
    print(f"  one identification Jacobian:    {jacobian * 1e3:.0f} ms")
    print(f"  per iteration (all of it):      {total / max(result.iterations, 1) * 1e3:.0f} ms")
    print(
        f"RMS before {result.rms_before * 1e6:.1f} um, after {result.rms_after * 1e6:.2f} um; "
        f"largest |value - truth| {z.max():.2f} standard errors"
    )
    print(f"load average {_load()}")


def claims(quick: bool = True) -> list[dict]:
    """Issue 25's "one calibration of the double layer from 200 poses in a few seconds"
    (see benchmarks/measured.py): the legs set (36 parameters) from 200 points, the
    wall time of ``calibrate`` (quick: one run; else the best of three)."""
    mech, params, truth, data = instance(200, "legs", False, 0, np.pi)
    times = []
    for _ in range(1 if quick else 3):
        start = time.perf_counter()
        result = calibrate(mech, data, params)
        times.append(time.perf_counter() - start)
    z = float(np.max(np.abs(result.values - truth) / result.standard_errors))
    best = min(times)
    return [
        {
            "claim": "double layer, 200 poses, one calibration",
            "figure": f"{best:.2f} s ({result.iterations} iterations, "
            f"{len(params)} parameters, truth within {z:.1f} s.e.)",
            "target": "a few seconds (<= 5 s)",
            "met": best <= 5.0 and z < 3.0,
        }
    ]


if __name__ == "__main__":
    main()
