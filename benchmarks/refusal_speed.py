"""What a refused forward-kinematics call costs, side by side (not a test).

Run: python benchmarks/refusal_speed.py [--samples N]

A workspace sweep (``rsrkit workspace``) refuses most of Cassie's motor samples: the motor
path from home stops at a singularity. Over the first N refused samples of a seeded
right-foot sweep of 4N (``workspace.motor_samples``, in its order), interleaved in one run:
- the call as it runs: the native engine's solve, its error worded from the engine's
  attempts (forward.py's ``_engine_refusal``);
- the engine's solve followed by the Python solver's (what a refusal cost before the
  engine handed back its attempts: ``native.solve(..., refusals=False)``, then
  ``python_forward_kinematics``);
- the Python solver alone (``native.python_only()``, the reference);
and whether the three raise the same error class on every sample.
"""

from __future__ import annotations

import argparse
import time

import rsrkit
from rsrkit.core.analysis.workspace import motor_samples
from rsrkit.core.model.closed_loop import closed_loop_of
from rsrkit.core.solve import native
from rsrkit.core.solve.forward import forward_kinematics, python_forward_kinematics
from rsrkit.core.solve.options import FKOptions
from rsrkit.errors import RsrkitError


def _error(call, *args) -> type | None:
    try:
        call(*args)
    except RsrkitError as exc:
        return type(exc)
    return None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=20, help="refused samples timed")
    args = parser.parse_args()
    if not native.available():
        raise SystemExit(f"the native engine is not available: {native.native_status()}")
    cl = closed_loop_of(rsrkit.load_example_robot("cassie"))
    options = FKOptions(q0=cl.q0)
    refused = [
        m
        for m in motor_samples(cl, "right-foot", 4 * args.samples, 0)
        if _error(forward_kinematics, cl, m, options)
    ]
    rows = refused[: args.samples]

    def as_it_runs(motors):
        return forward_kinematics(cl, motors, options)

    def engine_then_python(motors):
        native.solve(cl, motors, options, refusals=False)
        return python_forward_kinematics(cl, motors, options)

    def python_alone(motors):
        with native.python_only():
            return forward_kinematics(cl, motors, options)

    ways = {
        "engine, its error from its attempts": as_it_runs,
        "engine, then the Python solver": engine_then_python,
        "the Python solver alone": python_alone,
    }
    seconds = dict.fromkeys(ways, 0.0)
    classes: dict[str, list] = {name: [] for name in ways}
    for motors in rows:  # interleaved: each sample by every way in turn
        for name, way in ways.items():
            tick = time.perf_counter()
            classes[name].append(_error(way, motors))
            seconds[name] += time.perf_counter() - tick
    first = next(iter(ways))
    print(f"cassie, {len(rows)} refused right-foot samples of the workspace sweep (q0 = home)")
    for name in ways:
        per = seconds[name] / max(len(rows), 1)
        ratio = seconds[name] / seconds[first] if seconds[first] else float("nan")
        print(f"  {name:38s} {1e3 * per:7.1f} ms a sample  ({ratio:.2f}x)")
    same = all(classes[name] == classes[first] for name in ways)
    kinds = sorted({c.__name__ for c in classes[first] if c is not None})
    print(f"  the same error class from all three on every sample: {same} ({', '.join(kinds)})")


if __name__ == "__main__":
    main()
