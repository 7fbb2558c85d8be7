"""The convert check's per-loop gaps (``mechanism_check._loop_gaps``) and the closure test's
largest errors (``LoopSolver.errors``) are two computations kept apart on purpose: the check
compares each loop of a written folder with the same loop of its source, the closure test
takes the largest gap and the largest angle over all the loops. Their largest is the same
number."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.io.mechanism_check import _loop_gaps

from .conftest import ROOT


@pytest.mark.parametrize("name", ["double", "5bar_linkage", "drake_four_bar"])
def test_the_largest_per_loop_gap_is_the_closure_test_s_largest_error(name, request):
    """rsr_double (point loops and couplings), a five-bar closed in 6d, Drake's four-bar
    (a point loop): closed, slightly and widely open."""
    if name == "double":  # the session's
        mech = request.getfixturevalue("double")
    else:
        mech = rsrkit.load(str(ROOT / "tests" / "data" / "robots" / name))
    solver = mech.closed_loop.solver
    rng = np.random.default_rng(7)
    for step in (0.0, 0.01, 0.3):
        q = pin.integrate(mech.model, mech.q0, step * rng.standard_normal(mech.model.nv))
        gaps = _loop_gaps(mech, q)
        assert len(gaps) == len(mech.closures) + 1
        e, c = solver.loop_residual(q), solver.coupling_residual(q)
        gap, angle = solver.errors(e, c)
        assert max(gaps) == max(gap, angle) == solver.max_error(q)
        if step and mech.couplings:
            assert gaps[-1] == float(np.abs(c).max()) > 0.0
