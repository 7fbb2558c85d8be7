"""How far forward kinematics moves the idle freedoms of the corpus robots (not a test).

Run: python benchmarks/idle_drift.py [--samples N]

An idle freedom is a passive motion the motors do not fix (``Mechanism.passive.idle``).
Each Newton step of forward kinematics is of minimum norm, with no component along them,
but a whole solve still moves them. For every robot of tests/data/robots with idle
freedoms, over N seeded motor samples within 0.1 rad (or sizes) of home, this prints:
- at the same motors, how far a cold solve and one warm-started from a solve 0.02 away
  differ along the idle directions (the passive block's null space beyond its generic
  rank, at the cold answer) and across them;
- how far a cold solve moves them from home.
docs/solvers.md quotes the figures.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pinocchio as pin

import rsrkit
from rsrkit.core.solve.structure import idle_basis, passive

ROBOTS = Path(__file__).resolve().parents[1] / "tests" / "data" / "robots"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=5, help="motor samples per robot")
    args = parser.parse_args()
    head = f"{'robot':22s} {'idle':>4s} {'n':>2s} {'starts: along':>14s} {'across':>8s}"
    print(f"{head} {'from home':>10s}")
    for folder in sorted(p for p in ROBOTS.iterdir() if (p / "robot.yaml").is_file()):
        try:
            mech = rsrkit.load(folder)
        except rsrkit.RsrkitError:
            continue  # the corpus's refused folders (tests/test_corpus_rsrkit.py)
        cl, structure = mech.closed_loop, passive(mech.closed_loop)
        if not structure.idle:
            continue
        lo, hi = mech.motor_bounds
        home = mech.motor_values(mech.q0)
        rng = np.random.default_rng(1)
        along = across = from_home = 0.0
        done = 0
        at_home = idle_basis(cl, cl.solver.constraint_jacobian(mech.q0))
        for _ in range(args.samples):
            motors = np.clip(home + rng.uniform(-0.1, 0.1, home.size) * mech.motor_units, lo, hi)
            try:
                cold = mech.forward_kinematics(motors)
                near = mech.forward_kinematics(np.clip(motors + 0.02 * mech.motor_units, lo, hi))
                warm = mech.forward_kinematics(motors, q0=near)
            except rsrkit.RsrkitError:
                continue
            done += 1
            N = idle_basis(cl, cl.solver.constraint_jacobian(cold.q))
            d = pin.difference(mech.model, cold.q, warm.q)
            idle = N @ (N.T @ d)
            along = max(along, float(np.abs(idle).max()))
            across = max(across, float(np.abs((d - idle)[structure.passive_v]).max()))
            moved = pin.difference(mech.model, mech.q0, cold.q)
            from_home = max(from_home, float(np.abs(at_home.T @ moved).max()))
        print(
            f"{folder.name:22s} {structure.idle:4d} {done:2d} {along:14.2g} {across:8.2g} "
            f"{from_home:10.2g}"
        )


if __name__ == "__main__":
    main()
