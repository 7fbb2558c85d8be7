"""The home search gives the same home on every CPU.

A free loop closure can be chaotic (Newton's path from a far start, a drift along the free
motion): round-off in the last bits then moves the closure by O(1), so that another
CPU's libm gives another home. The search takes a start only when the model with its
joint placements moved by one ulp closes it to the same place (home.py: REPRODUCIBLE).
The checks are independent of that rule: another perturbation (each placement's
rotation entries one ulp up, as another libm's sin and cos of a URDF rpy give), and the
same robots loaded in a process whose glibc runs its maths without AVX and FMA (where
this machine's CPU has them, the libm path of a machine without them). Before the rule,
drake_strandbeest's crank went from 0.65 to 174.7 degrees and cassie_like's joints moved
up to 6.7 rad between the two processes.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit.core.io.loader as loader
import rsrkit.core.solve.home as home
from rsrkit.core.solve.home import REPRODUCIBLE
from rsrkit.errors import ConvergenceError

from .robot_corpus import load_robot

ROOT = Path(__file__).resolve().parents[1]
#: the corpus robots whose free closure from their first starts is chaotic
FRAGILE = ("drake_strandbeest", "cassie_like")


def _home(name: str, workdir: Path) -> np.ndarray:
    return np.array(load_robot(name, workdir).q0)


@pytest.mark.parametrize("name", FRAGILE)
def test_a_one_ulp_rotation_of_the_geometry_keeps_the_home(name, tmp_path, monkeypatch):
    """Every joint placement's rotation entries (other than 0 and +-1) one ulp up: the
    home is where it was, within the rule's bound."""
    home = _home(name, tmp_path / "as_is")
    search = loader._home

    def rotated_search(model: pin.Model, *args, **kwargs):
        for j in range(1, model.njoints):
            placement = model.jointPlacements[j]
            r = np.array(placement.rotation)
            r = np.where((r == 0) | (np.abs(r) == 1), r, np.nextafter(r, np.inf))
            model.jointPlacements[j] = pin.SE3(r, np.array(placement.translation))
        return search(model, *args, **kwargs)

    monkeypatch.setattr(loader, "_home", rotated_search)
    moved = _home(name, tmp_path / "rotated")
    assert np.abs(moved - home).max() < REPRODUCIBLE


_PRINT_HOMES = """
import json, sys, tempfile
from pathlib import Path
sys.path.insert(0, {root!r})
from tests.robot_corpus import load_robot
work = Path(tempfile.mkdtemp())
print(json.dumps({{n: [float(x) for x in load_robot(n, work).q0] for n in {names!r}}}))
"""


def test_the_home_is_the_same_with_glibcs_maths_without_avx_and_fma(tmp_path):
    """The fragile robots loaded in a process whose glibc picks its maths functions
    without AVX, AVX2 and FMA (GLIBC_TUNABLES): the same homes as in this process."""
    here = {name: _home(name, tmp_path) for name in FRAGILE}
    env = dict(os.environ, GLIBC_TUNABLES="glibc.cpu.hwcaps=-AVX2,-FMA,-AVX,-FMA4")
    code = _PRINT_HOMES.format(root=str(ROOT), names=FRAGILE)
    run = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300
    )
    assert run.returncode == 0, run.stderr
    there = json.loads(run.stdout.splitlines()[-1])
    for name in FRAGILE:
        assert np.abs(np.array(there[name]) - here[name]).max() < REPRODUCIBLE, name


@pytest.mark.parametrize("name", ["5bar_linkage_iso6d", "rsr_single"])
def test_when_no_closure_is_reproducible_the_error_says_so(name, tmp_path, monkeypatch):
    """Every closed start rejected (a bound no closure meets): a ConvergenceError naming
    the cause, not a crash (min() of no failed start) nor a false "outside the limits"."""
    mech = load_robot(name, tmp_path)
    monkeypatch.setattr(home, "REPRODUCIBLE", -1.0)
    with pytest.raises(ConvergenceError, match=r"none reproducibly.*give a home"):
        load_robot(name, tmp_path / "again")
    with pytest.raises(ConvergenceError, match=r"none reproducibly.*near a singularity"):
        mech.rehome(motors=mech.motor_values(mech.q0))
