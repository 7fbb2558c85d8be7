"""Robots rsrkit did not write: load time (and where it goes), FK of a 12-motor biped,
and the DOF command, measured side by side in one run.

    python benchmarks/any_robot.py

Targets (issue "any closed-loop robot"): a mesh-heavy load under 2 s or an account of
where the time goes; FK of a 12-motor legged robot near home under 1 ms;
``rsrkit dof --model`` under 3 s.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

import rsrkit
from rsrkit.core.io.loader import read_folder

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ROOT / "tests" / "data" / "robots"


def _mesh_bytes(folder: Path) -> int:
    return sum(
        p.stat().st_size for p in folder.rglob("*") if p.suffix.lower() in (".stl", ".dae", ".obj")
    )


def load_breakdown(name: str) -> None:
    folder = ROBOTS / name
    times = {}
    tick = time.perf_counter()
    text, _, _ = read_folder(folder)
    times["read files"] = time.perf_counter() - tick
    tick = time.perf_counter()
    model = pin.buildModelFromXML(text)
    times["Pinocchio model"] = time.perf_counter() - tick
    for kind in (pin.GeometryType.VISUAL, pin.GeometryType.COLLISION):
        tick = time.perf_counter()
        pin.buildGeomFromUrdfString(model, text, kind, package_dirs=[str(folder)])
        times[f"{kind} meshes"] = time.perf_counter() - tick
    tick = time.perf_counter()
    mech = rsrkit.load(folder)
    total = time.perf_counter() - tick
    tick = time.perf_counter()
    _ = mech.passive
    structure = time.perf_counter() - tick
    print(
        f"{name}: {_mesh_bytes(folder) / 1e6:.1f} MB of meshes, nq {mech.nq}; rsrkit.load "
        f"{total:.2f} s, then the passive structure {structure:.2f} s"
    )
    for what, seconds in times.items():
        print(f"   {what:28s} {seconds:7.3f} s")


def fk_timing(name: str, repeats: int = 200) -> None:
    mech = rsrkit.load(ROBOTS / name)
    home = mech.motor_values(mech.q0)
    rng = np.random.default_rng(0)
    offsets = rng.uniform(-0.05, 0.05, (repeats, home.size))
    mech.forward_kinematics(home + offsets[0])  # warm up the caches
    cold = []
    for d in offsets:
        tick = time.perf_counter()
        mech.forward_kinematics(home + d)
        cold.append(time.perf_counter() - tick)
    direction = rng.uniform(-1, 1, home.size)
    sol = mech.forward_kinematics(home)
    warm = []
    for k in range(repeats):
        tick = time.perf_counter()
        sol = mech.forward_kinematics(home + 0.002 * direction * (k % 25), q0=sol)
        warm.append(time.perf_counter() - tick)
    print(
        f"{name}: {len(mech.actuation.motors)} motors, nv {mech.nv}: FK near home "
        f"{statistics.median(cold) * 1e6:.0f} us cold, {statistics.median(warm) * 1e6:.0f} us "
        f"warm (medians of {repeats}; target 1000 us)"
    )


def dof_command(name: str) -> None:
    tick = time.perf_counter()
    run = subprocess.run(
        [sys.executable, "-m", "rsrkit", "dof", "--model", str(ROBOTS / name)],
        capture_output=True,
        text=True,
        env={**os.environ},
    )
    seconds = time.perf_counter() - tick
    status = "ok" if run.returncode == 0 else f"exit {run.returncode}"
    print(f"rsrkit dof --model {name}: {seconds:.2f} s wall clock ({status}; target 3 s)")


def main() -> None:
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    load_breakdown("battobot_6d")
    load_breakdown("digit_like_2legs")
    fk_timing("digit_like_2legs")
    fk_timing("5bar_linkage")
    dof_command("digit_like_2legs")
    dof_command("battobot_6d")


if __name__ == "__main__":
    main()
