"""The analysis functions' inputs are checked as the facade's are: an open or non-finite
configuration, a wrong length, a frame id or a motor index that is not one, a rank
tolerance that is not a small positive number each raise one ParameterError naming it.
They returned numbers ("regular" measures of an open configuration; finite Jacobians of a
NaN; a mobility of 12 at tol = nan and 9 at tol = 0.5 where it is 3) or raw errors
(Pinocchio's ValueError, an IndexError)."""

from __future__ import annotations

import numpy as np
import pytest

import rsrkit
from rsrkit.core.analysis.mobility import mobility, platform_twist_system
from rsrkit.core.analysis.singularity import (
    closed_loop_jacobian,
    forward_jacobian,
    platform_jacobian,
    scan_inputs,
    singularity_measures,
)
from rsrkit.errors import ParameterError


@pytest.fixture(scope="module")
def single():
    return rsrkit.load("rsr_single")


def _open(mech):
    q = mech.q0.copy()
    q[-1] += 0.3  # one passive joint turned: a loop gap of about 12 mm
    assert mech.loop_residual(q) > 1e-3  # the premise, by the loops' own residual
    return q


def _nan(mech):
    q = mech.q0.copy()
    q[2] = np.nan
    return q


CASES = {
    "measures of an open q": (lambda m: singularity_measures(m, _open(m)), "not a closed"),
    "tangent of an open q": (lambda m: closed_loop_jacobian(m, _open(m)), "not a closed"),
    "tangent of a NaN": (lambda m: closed_loop_jacobian(m, _nan(m)), "finite"),
    "forward Jacobian of a NaN": (lambda m: forward_jacobian(m, _nan(m)), "finite"),
    "tangent of a short q": (lambda m: closed_loop_jacobian(m, m.q0[:3]), "nq = 13"),
    "a frame id out of range": (lambda m: platform_jacobian(m, m.q0, 10**6), "not a frame"),
    "a motor index 0.5": (lambda m: scan_inputs(m, (0.5, 1), ([0.1], [0.2])), "indices"),
    "tol nan": (lambda m: mobility(m, None, None, float("nan")), "rank tolerance"),
    "tol 0.5": (lambda m: mobility(m, None, None, 0.5), "rank tolerance"),
    "twist tol 0": (lambda m: platform_twist_system(m, m.q0, None, 0.0), "rank tolerance"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_analysis_input_is_one_named_error(single, case):
    call, words = CASES[case]
    with pytest.raises(ParameterError, match=words) as info:
        call(single)
    assert "\n" not in str(info.value)


def test_the_checked_calls_still_answer_at_closed_configurations(single):
    """The checks refuse nothing they should take: FK's answers, home, the default tol."""
    q = single.forward_kinematics(np.radians([40.0, 45.0, 50.0])).q
    assert closed_loop_jacobian(single, q).shape == (single.model.nv, 3)
    assert forward_jacobian(single, q).shape == (6, 3)
    assert singularity_measures(single, q).types == ()
    assert mobility(single, q).mobility == 3
