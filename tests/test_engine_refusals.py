"""A refusal of the native engine is worded from its own attempts, not solved again.

The engine hands back a refused call's failed attempts (their checks and iterates) and the
Python path words the error from them with the same ``_failure`` (forward.py); before,
it ran its own solver from scratch, the same paths again: 86 % of a refused Cassie
sample's time. The reference is the Python path (``native.python_only()``) on seeded
sweeps of public robots and of the 3-RSR asked for its other assembly mode: the same
error class, the same words (numbers aside: a corrector that does not converge stops
after round-off-dependent iterations, so its residual and count are the engine's own),
and, where the deciding attempt closed the loops, the same configuration.
"""

from __future__ import annotations

import re

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.analysis.workspace import motor_box
from rsrkit.core.model.closed_loop import closed_loop_of
from rsrkit.core.solve import forward, native
from rsrkit.core.solve.closure import ClosureTolerance
from rsrkit.core.solve.forward import forward_kinematics
from rsrkit.core.solve.options import FKOptions
from rsrkit.errors import RsrkitError

from .conftest import EXTERNAL_DIR

pytestmark = pytest.mark.skipif(not native.available(), reason="the native engine is not built")

_NUMBER = re.compile(r"-?\d+(\.\d+)?(e[-+]?\d+)?")


def _outcome(cl, motors, options: FKOptions):
    """(error class or None, message or reason, configuration) of one call."""
    try:
        sol = forward_kinematics(cl, motors, options)
    except RsrkitError as exc:
        q = getattr(exc, "q", None)
        return type(exc), str(exc), None if q is None else np.asarray(q)
    return None, sol.reason, None if sol.converged else sol.q


def _closed(cl, q: np.ndarray) -> bool:
    tol = ClosureTolerance.relative(cl.tolerance, cl.scale)
    e, c = cl.solver.loop_residual(q), cl.solver.coupling_residual(q)
    return bool(cl.solver.is_closed(e, c, tol))


def _options(cl) -> list[FKOptions]:
    out = [FKOptions(), FKOptions(q0=cl.q0), FKOptions(raise_on_failure=False)]
    designed = cl.family.designed_mode
    if designed is None:
        return [*out, FKOptions(check_singularity=False)]
    other = [m for m in cl.family.assembly_modes if m != designed]
    return [*out, *(FKOptions(mode=m, q0=q0) for m in other for q0 in (None, cl.q0))]


@pytest.mark.parametrize(
    "name", ["5bar_linkage", "robot_delta", "cassie_like", "digit_like", "rsr_single"]
)
def test_engine_refusals_are_the_python_ones(name):
    source = name if name.startswith("rsr") else EXTERNAL_DIR / name
    cl = closed_loop_of(rsrkit.load(source))
    lo, hi = motor_box(cl)
    rows = lo + np.random.default_rng(7).random((10, lo.size)) * (hi - lo)
    refused = 0
    for k, motors in enumerate(rows):
        for options in _options(cl):
            fast = _outcome(cl, motors, options)
            with native.python_only():
                slow = _outcome(cl, motors, options)
            if fast[1] == slow[1] == "" and fast[0] is slow[0] is None:
                continue  # solved by both (test_native compares the answers)
            refused += 1
            where = f"{name} #{k} {options}"
            assert fast[0] is slow[0], f"{where}: {fast[0]} vs {slow[0]}"
            assert _NUMBER.sub("#", fast[1]) == _NUMBER.sub("#", slow[1]), where
            if fast[1] == slow[1] and fast[2] is not None and _closed(cl, fast[2]):
                # the same words and numbers, a closed configuration: the same deciding
                # attempt (an unclosed one is where a corrector stopped, round-off's)
                dq = pin.difference(cl.model, slow[2], fast[2]) / cl.velocity_units
                assert np.max(np.abs(dq)) <= 1e-6, f"{where}: q differs by {np.max(np.abs(dq))}"
    assert refused >= 4, f"{name}: only {refused} refusals in the sweep"


def test_a_refusal_runs_no_python_solve(monkeypatch):
    """The refusal of a seeded Cassie-like sample runs no corrector of the Python path."""
    cl = closed_loop_of(rsrkit.load(EXTERNAL_DIR / "cassie_like"))
    lo, hi = motor_box(cl)
    rows = lo + np.random.default_rng(7).random((10, lo.size)) * (hi - lo)
    errors = []
    for motors in rows:
        try:
            forward_kinematics(cl, motors)
        except RsrkitError as exc:
            errors.append((motors, type(exc), str(exc)))
    assert errors, "no refusal in the sample"

    def corrector(*args, **kwargs):
        raise AssertionError("the Python path solved again")

    monkeypatch.setattr(forward, "_correct", corrector)
    for motors, kind, message in errors:
        with pytest.raises(kind) as again:
            forward_kinematics(cl, motors)
        assert str(again.value) == message
