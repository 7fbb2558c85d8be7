"""A warm start takes the family's closed form where it agrees with its own first-order
prediction (forward.py's PREDICTION_AGREEMENT, fk_engine.hpp's closed_form_guess).

Each answer is judged against the independent reference of tests/rsr_reference.py (the
mirror configuration, no rsrkit solver code), and the compiled and Python paths must take
the same decisions (iterations) and answers.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.solve import forward, native

from .rsr_reference import judge_fk, loops_of, reference

CASES = [("paper-1", 1), ("paper-2", 2)]


def _path(mech, steps: int, amplitude: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    home = mech.motor_values(mech.q0)
    phase = rng.uniform(0.0, 2.0 * np.pi, home.size)
    t = np.linspace(0.0, 2.0 * np.pi, steps)[:, None]
    lo, hi, _ = mech.motor_limits
    return np.clip(home + amplitude * np.sin(t + phase), lo, hi)


def _judge(mech, layers: int, motors, call) -> str:
    ref = reference(
        mech.model, loops_of(mech), rsrkit.PAPER.base_radius, rsrkit.PAPER.link_length,
        motors, layers, True, mech.scale,
    )  # fmt: skip
    kind, case = judge_fk(mech, motors, ref, call)
    assert kind.startswith("right"), case
    return kind


@pytest.mark.parametrize(("label", "layers"), CASES)
def test_a_warm_path_starts_from_the_closed_form_and_stays_right(label, layers):
    mech = rsrkit.build(rsrkit.PAPER, layers=layers)
    path = _path(mech, 60, 0.3, seed=layers)
    previous = mech.forward_kinematics(path[0])
    for motors in path[1:]:
        sol = mech.forward_kinematics(motors, q0=previous)
        _judge(mech, layers, motors, lambda s=sol: s)
        # The closed form closed the loops: no Newton iteration (with predict=False the
        # first-order prediction needs one along the same path).
        assert sol.iterations == 0
        first_order = mech.forward_kinematics(motors, q0=previous, predict=False)
        assert first_order.iterations >= 1
        gap = np.abs(pin.difference(mech.model, sol.q, first_order.q)).max()
        assert gap < 1e-8 / min(sol.rcond, 1.0)  # the same configuration, to the tolerance
        with native.python_only():
            slow = mech.forward_kinematics(motors, q0=previous)
        assert slow.iterations == sol.iterations
        assert np.abs(pin.difference(mech.model, sol.q, slow.q)).max() < 1e-12
        previous = sol


def test_a_warm_start_far_from_its_target_keeps_its_own_prediction():
    """From 0.6 rad away the first-order prediction misses the closed form by more than
    PREDICTION_AGREEMENT: the solve starts from its own prediction (and is still right)."""
    mech = rsrkit.build(rsrkit.PAPER, layers=1)
    cl = mech.closed_loop
    home = mech.motor_values(mech.q0)
    start = mech.forward_kinematics(home)
    target = home + np.array([0.6, -0.4, 0.5])
    step = target - home
    first_order = pin.integrate(cl.model, start.q, start.tangent @ step)
    closed_form = forward._predict(cl, target)
    assert forward._jump(cl, first_order, closed_form) > forward.PREDICTION_AGREEMENT
    assert not forward._agrees(cl, first_order, closed_form)
    sol = mech.forward_kinematics(target, q0=start)
    assert sol.iterations >= 1  # Newton from the first-order prediction
    _judge(mech, 1, target, lambda: sol)
    with native.python_only():
        slow = mech.forward_kinematics(target, q0=start)
    assert slow.iterations == sol.iterations


def test_the_closed_form_never_starts_a_warm_solve_in_another_mode():
    """The closed form is a configuration of the designed mode: only a request for that
    mode (None, or its name) or for any mode lets it start a warm solve."""
    mech = rsrkit.build(rsrkit.PAPER, layers=1)
    cl = mech.closed_loop
    engine = native.engine_of(cl)
    assert forward._closed_form_mode(cl, forward._requested_mode(cl, None))
    assert forward._closed_form_mode(cl, forward.ANY)
    assert forward._closed_form_mode(cl, "designed")
    assert not forward._closed_form_mode(cl, "other")
    if engine is not None:  # the engine's codes say the same
        for mode in (None, "any", "designed", "other"):
            python = forward._closed_form_mode(cl, forward._requested_mode(cl, mode))
            assert native.closed_form_mode(engine, engine.requested[mode]) == python


def test_a_warm_chained_batch_takes_the_same_starts_as_single_calls():
    mech = rsrkit.build(rsrkit.PAPER, layers=2)
    path = _path(mech, 40, 0.2, seed=7)
    batch = mech.forward_kinematics_batch(path, warm=True)
    assert batch.converged.all()
    previous = None
    for i, motors in enumerate(path):
        single = mech.forward_kinematics(motors, q0=previous)
        assert batch.iterations[i] == single.iterations
        assert np.abs(batch.q[i] - single.q).max() < 1e-12
        previous = single
    assert (batch.iterations[1:] == 0).all()
