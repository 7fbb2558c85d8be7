"""The batch's own choice of start (``warm=None``): the family's prediction when there is
one, a warm chain when the rows form a path, independent rows otherwise; the answers are
the ones of the start it chose, checked row by row against single calls."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

import rsrkit
from rsrkit.core.solve.batch import PATH_STEP, choose_start

ROBOTS = Path(__file__).resolve().parent / "data" / "robots"


def _home(mech: rsrkit.Mechanism) -> np.ndarray:
    return mech.motor_values(mech.q0)


def _path(mech: rsrkit.Mechanism, n: int, amplitude: float) -> np.ndarray:
    t = np.linspace(0.0, 1.0, n)[:, None]
    rng = np.random.default_rng(7)
    phase = rng.uniform(0, 6, len(_home(mech)))
    rows = _home(mech) + amplitude * np.sin(2 * np.pi * t + phase) * mech.motor_units
    lo, hi = mech.motor_bounds
    return np.clip(rows, lo, hi)


def _scattered(mech: rsrkit.Mechanism, n: int, spread: float) -> np.ndarray:
    rng = np.random.default_rng(11)
    rows = _home(mech) + rng.uniform(-spread, spread, (n, len(_home(mech))))
    lo, hi = mech.motor_bounds
    return np.clip(rows, lo, hi)


def _same_as_single_calls(mech, batch, rows, chained: bool) -> None:
    previous = None
    for i, motors in enumerate(rows):
        single = mech.forward_kinematics(motors, q0=previous if chained else None)
        assert batch.converged[i] == single.converged
        dq = pin.difference(mech.model, single.q, batch.q[i]) / mech.velocity_units
        assert np.max(np.abs(dq)) <= 1e-12, f"{mech.name} row {i}"
        previous = single if chained else None


def test_a_generic_robot_chains_a_path_and_not_scattered_rows():
    mech = rsrkit.load(ROBOTS / "digit_like_2legs")
    path = _path(mech, 30, 0.05)
    assert np.abs(np.diff(path, axis=0)).max() <= PATH_STEP  # a path by the rule
    batch = mech.forward_kinematics_batch(path)
    assert batch.warm
    _same_as_single_calls(mech, batch, path, chained=True)
    rows = _scattered(mech, 12, 0.2)
    assert np.abs(np.diff(rows, axis=0)).max() > PATH_STEP
    batch = mech.forward_kinematics_batch(rows)
    assert not batch.warm
    _same_as_single_calls(mech, batch, rows, chained=False)


def test_a_family_with_a_prediction_is_solved_independently_even_on_a_path():
    double = rsrkit.load("rsr_double")
    path = _path(double, 20, 0.05)
    cl = double.closed_loop
    assert not choose_start(cl, path)
    batch = double.forward_kinematics_batch(path)
    assert not batch.warm and batch.converged.all()
    _same_as_single_calls(double, batch, path, chained=False)
    # asked explicitly, the chain is still there
    assert double.forward_kinematics_batch(path, warm=True).warm


def test_one_row_is_never_chained():
    mech = rsrkit.load(ROBOTS / "digit_like_2legs")
    assert not choose_start(mech.closed_loop, _home(mech)[None, :])
