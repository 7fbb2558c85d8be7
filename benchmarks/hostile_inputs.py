"""Costs of hostile inputs (not a test): the URDF cycle check, and Pinocchio's Data memory.

Run: python benchmarks/hostile_inputs.py [--links N ...] [--nv N ...]

Prints:
- the time of rsrkit's URDF tree check on one cycle through N links (2 000 took 13 s
  with the old check on an idle machine: it walked every link's path to the root through
  a list), next to the old algorithm (a copy of it below) measured on the same tree, and the ratio;
- the resident memory of one ``model.createData()`` for a chain of N revolute joints (each
  in a fresh subprocess), and its ratio to 64 nv^3 bytes: the measured growth behind
  ``rsrkit.limits.MAX_NV``;
- the peak memory (maxrss) of ``rsrkit.load`` of such a chain, above that of ``import
  rsrkit`` (``--load-nv``; nv 199: 765 MB before the loader built one pin.Data at a time,
  about 510 MB after: one Data is 32 nv^3 bytes and Pinocchio's constructor doubles it
  for a moment).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time

from rsrkit.core.io.urdf import parse_urdf, tree_problems

_MEMORY = """
import sys
import pinocchio as pin

def rss():
    with open("/proc/self/status") as f:
        return next(int(l.split()[1]) * 1024 for l in f if l.startswith("VmRSS"))

n = int(sys.argv[1])
links = "".join(f'<link name="l{i}"/>' for i in range(n + 1))
joints = "".join(
    f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
    '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
    for i in range(n)
)
model = pin.buildModelFromXML(f'<robot name="r">{links}{joints}</robot>')
before = rss()
data = model.createData()
print(rss() - before)
"""


_LOAD = """
import resource, sys, tempfile
from pathlib import Path
import rsrkit

def peak():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024

n = int(sys.argv[1])
inertia = '<inertial><mass value="0.1"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" '
inertia += 'iyz="0" izz="1e-3"/></inertial>'
links = "".join(f'<link name="l{i}">{inertia}</link>' for i in range(n + 1))
joints = "".join(
    f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
    '<origin xyz="0 0 0.01"/><axis xyz="0 1 0"/>'
    '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
    for i in range(n)
)
folder = Path(tempfile.mkdtemp())
(folder / "robot.urdf").write_text(f'<robot name="r">{links}{joints}</robot>')
(folder / "robot.yaml").write_text("closed_loop: []\\ntype: []\\nname_mot: [j0]\\n")
before = peak()
rsrkit.load(folder)
print(peak() - before)
"""


def _cycle(n: int) -> str:
    links = "".join(f'<link name="l{i}"/>' for i in range(n + 1))
    joints = "".join(
        f'<joint name="j{i}" type="fixed"><parent link="l{i}"/><child link="l{i + 1}"/></joint>'
        for i in range(n)
    )
    joints += f'<joint name="back" type="fixed"><parent link="l{n}"/><child link="l0"/></joint>'
    return f'<robot name="cycle">{links}{joints}</robot>'


def _old_cycle_check(robot) -> int:
    """The check before this change: each link's walk kept its path in a list."""
    parent_of = {j.child: j.name for j in robot.joints}
    joint_by_name = {j.name: j for j in robot.joints}
    found = 0
    for start in parent_of:
        path, link = [], start
        while link in parent_of and link not in path:
            path.append(link)
            link = joint_by_name[parent_of[link]].parent
        found += link in path
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--links", type=int, nargs="+", default=[250, 500, 1000])
    parser.add_argument("--nv", type=int, nargs="+", default=[50, 100, 150])
    parser.add_argument("--load-nv", type=int, nargs="*", default=[100])
    args = parser.parse_args()
    print("URDF cycle check (one cycle through N links)")
    for n in args.links:
        robot = parse_urdf(_cycle(n), "<cycle>").robot
        tick = time.perf_counter()
        tree_problems(robot)
        new = time.perf_counter() - tick
        tick = time.perf_counter()
        _old_cycle_check(robot)
        old = time.perf_counter() - tick
        print(
            f"  N = {n:5d}: rsrkit {new * 1e3:8.2f} ms, old check {old:8.3f} s, {old / new:7.0f}x"
        )
    print("Pinocchio 4.1 createData() for a chain of nv revolute joints")
    for nv in args.nv:
        out = subprocess.run(
            [sys.executable, "-c", _MEMORY, str(nv)], capture_output=True, text=True, check=True
        )
        used = int(out.stdout.strip())
        print(f"  nv = {nv:4d}: {used / 2**20:8.1f} MiB, {used / (64 * nv**3):.2f} x 64 nv^3 bytes")
    print("Peak memory of rsrkit.load of a chain of nv revolute joints, above import rsrkit")
    for nv in args.load_nv:
        out = subprocess.run(
            [sys.executable, "-c", _LOAD, str(nv)], capture_output=True, text=True, check=True
        )
        used = int(out.stdout.strip())
        print(f"  nv = {nv:4d}: {used / 2**20:8.1f} MiB, {used / (32 * nv**3):.2f} x 32 nv^3 bytes")


if __name__ == "__main__":
    main()
