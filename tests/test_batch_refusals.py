"""A row that the native engine refuses in an independent batch is refused by the Python
solver too.

The batch reports such a row from the engine's last attempt instead of running the Python
solver on it again (batch.py: a second solve took 5-50 ms a row, in series after the
threads). That is only right if the engine never refuses what the Python solver would
solve: seeded sweeps over our stacks and robots we did not write, wide enough to meet
singularities, joint limits and unreachable motors, solve every refused row again with
the Python solver alone (``native.python_only``) and require its refusal, naming the same
problem among its attempts'.
"""

from __future__ import annotations

import numpy as np
import pytest

import rsrkit
from rsrkit.core.solve import native

from .test_native import ROBOTS, needs_native

#: (robot, spread of the motors around home [rad or model scale], rows, seed)
SWEEPS = (
    ("rsr_single", 1.2, 400, 1),
    ("rsr_double", 1.0, 300, 2),
    ("digit_like", 0.25, 120, 3),
    ("robot_delta", 0.25, 120, 4),
    ("talos_like", 0.25, 120, 5),
)

#: Refused rows solved again per robot (the Python solver takes up to ~50 ms for one).
CHECKED = 12


def _mechanism(name: str) -> rsrkit.Mechanism:
    return rsrkit.load(name if name.startswith("rsr_") else ROBOTS / name)


@needs_native
@pytest.mark.parametrize(("name", "spread", "n", "seed"), SWEEPS)
def test_every_row_the_engine_refuses_the_python_solver_refuses(name, spread, n, seed):
    mech = _mechanism(name)
    home = mech.motor_values(mech.q0)
    rng = np.random.default_rng(seed)
    lo, hi = mech.motor_bounds
    rows = np.clip(home + rng.uniform(-spread, spread, (n, home.size)) * mech.motor_units, lo, hi)
    batch = mech.forward_kinematics_batch(rows, warm=False, threads=1)
    refused = [i for i, why in batch.reasons.items() if why.endswith("of the native solve)")]
    if not refused:
        pytest.skip(f"{name}: the engine refused none of {n} rows (sweep too narrow)")
    for i in refused[:CHECKED]:
        problem = batch.reasons[i].split(":", 1)[0]
        with native.python_only():
            sol = mech.forward_kinematics(rows[i], raise_on_failure=False)
        assert not sol.converged, f"{name} row {i}: the engine refused it, Python solved it"
        assert f"{problem}: " in sol.reason, (batch.reasons[i], sol.reason)


def test_the_sweeps_meet_refusals():
    """The sweeps above are wide enough to test something: our stacks alone refuse rows."""
    counts = []
    for name, spread, n, seed in SWEEPS[:2]:
        mech = _mechanism(name)
        home = mech.motor_values(mech.q0)
        rows = np.clip(
            home + np.random.default_rng(seed).uniform(-spread, spread, (n, home.size)),
            *mech.motor_bounds,
        )
        counts.append(int((~mech.forward_kinematics_batch(rows, threads=1).converged).sum()))
    assert min(counts) >= 5, counts


def test_from_a_given_start_a_refused_row_goes_to_the_python_solver():
    """With ``q0`` the Python solver tries one start more than the engine (the family's
    closed-form prediction), so the batch runs it on a row the engine refused: the row's
    reason is the single call's from the same start."""
    mech = _mechanism("rsr_double")
    rows = np.array([(0.8284264207917627, 0.0, 0.0), (0.7, 0.8, 0.9)])  # singular, regular
    batch = mech.forward_kinematics_batch(rows, warm=False, threads=1, q0=mech.q0)
    assert batch.converged.tolist() == [False, True]
    single = mech.forward_kinematics(rows[0], q0=mech.q0, raise_on_failure=False)
    assert batch.reasons[0] == single.reason and not single.converged
