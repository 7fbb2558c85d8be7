"""Frame IK's refusal names why the search ended where it did, as the search observed it.

A start's Newton search ends short of the target for one of two reasons: its ``max_iter``
steps ran out while the error was still falling, or it stalled (no step decreases the
error, or the squared error does not halve in STALL_STEPS steps). The refusal used to name
the motors the limits hold at the closest pose in both cases: Panda's finger, which starts
at its limit, was named as what stops a reachable target given three steps per start. Now
only a stall names limits (the motors held there, or none: no limit is mentioned), and
only a budget spent while descending advises a larger ``max_iter``. Reachable targets are
plain Pinocchio placements (``tests/test_ik_limits.py``) that a large budget reaches, re-checked
with plain Pinocchio.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.solve.inverse import MAX_ITER_LIMIT, MAX_STARTS, FrameTarget
from rsrkit.core.solve.reach import frame_reach
from tests.test_ik_limits import TOL, _reachable_targets


def _count(message: str, word: str) -> int:
    """The number before the first ``word`` of the message (``8 starts``, ``24 steps``)."""
    words = message.split()
    return int(words[words.index(word) - 1])


def test_a_reachable_target_given_too_few_steps_is_refused_for_its_budget(panda):
    """Panda's finger at a reachable full pose: met within 1000 steps per start (checked
    with plain Pinocchio), refused with 3, because the budget ran out while the error was
    still falling (the message says so, with the budget and the steps spent, and advises a
    larger max_iter), not because of the finger's limit, where home holds it."""
    mech, frame = panda, "panda_leftfinger"
    model, data = mech.model, mech.model.createData()
    fid = model.getFrameId(frame)
    target = _reachable_targets(mech, frame, 1, 43)[0]
    finger = model.idx_qs[model.getJointId("panda_finger_joint1")]
    assert mech.q0[finger] < model.lowerPositionLimit[finger] + 0.01  # home, near its limit
    ik = mech.inverse_kinematics({frame: target}, max_iter=MAX_ITER_LIMIT)
    pin.framesForwardKinematics(model, data, ik.q)
    assert np.linalg.norm(data.oMf[fid].translation - target.translation) <= TOL * mech.scale
    assert np.linalg.norm(pin.log3(data.oMf[fid].rotation.T @ target.rotation)) <= TOL
    assert ik.iterations > 3  # more than one start's budget below

    with pytest.raises(rsrkit.UnreachableError) as err:
        mech.inverse_kinematics({frame: target}, max_iter=3)
    message = str(err.value)
    assert "\n" not in message
    starts, steps = _count(message, "starts"), _count(message, "steps")
    assert starts == MAX_STARTS and steps == 3 * starts  # every start spent its budget
    assert "used all of its max_iter=3 Newton steps while the error was still decreasing" in (
        message
    )
    assert f"a larger max_iter (at most {MAX_ITER_LIMIT})" in message
    assert "limit" not in message.replace("max_iter", "").replace("MAX_ITER_LIMIT", "")
    assert "panda_finger_joint1" not in message and "stalled" not in message
    assert err.value.shortfall > TOL


def test_a_target_beyond_a_joint_limit_is_refused_naming_the_held_motor(talos):
    """Talos' left gripper 0.9 of its reach bound in front of the base: the torso's limit
    stops it. With the largest budget the search stalls there and the refusal names
    torso_2_joint, advising no larger max_iter; with 3 steps per start the same target
    is refused for its budget, naming no limit."""
    mech, frame = talos, "gripper_left_motor_double_link"
    bound = frame_reach(mech.closed_loop, [frame])[frame]
    target = {frame: (0.9 * bound, 0.0, 0.0)}
    with pytest.raises(rsrkit.UnreachableError) as err:
        mech.inverse_kinematics(target, max_iter=MAX_ITER_LIMIT)
    message = str(err.value)
    assert "the search stalled there" in message
    assert "need torso_2_joint beyond the limit the closest pose holds it at" in message
    assert "max_iter" not in message and "Newton steps" not in message
    assert err.value.shortfall > 1e-3

    with pytest.raises(rsrkit.UnreachableError) as err:
        mech.inverse_kinematics(target, max_iter=3)
    message = str(err.value)
    assert "used all of its max_iter=3 Newton steps while the error was still decreasing" in (
        message
    )
    assert "torso_2_joint" not in message and "stalled" not in message


@pytest.mark.parametrize("full", [False, True])
def test_a_stall_with_no_motor_held_names_no_limit(full):
    """rsr_double's top platform at a target inside its reach bound but outside its
    workspace (tests/test_ik_reachable.py): the search stalls with no motor held at a
    limit, and the refusal mentions neither limits nor a larger budget."""
    double = rsrkit.load("rsr_double")
    rotation = pin.exp3(np.array([0.0, 1.2, 0.0])) if full else None
    goal = FrameTarget("l2_platform", np.array([0.2, 0.0, 0.05]), rotation)
    with pytest.raises(rsrkit.UnreachableError) as err:
        double.inverse_kinematics({"l2_platform": goal}, max_iter=MAX_ITER_LIMIT)
    message = str(err.value)
    assert "the search stalled there" in message
    assert "need more freedoms than the motors give" in message
    assert "limit" not in message and "max_iter" not in message
    assert 1 <= _count(message, "starts") <= MAX_STARTS


def test_on_the_command_line_the_budget_advice_is_said_as_pythons(panda):
    """``rsrkit ik`` runs the API's default max_iter and has no option for it: the same
    refusal, through the command line's rewording (rsrkit.cli.advice), advises it as
    open in Python, and keeps every fact."""
    import argparse

    from rsrkit.cli.advice import for_command_line

    target = _reachable_targets(panda, "panda_leftfinger", 1, 43)[0]
    with pytest.raises(rsrkit.UnreachableError) as err:
        panda.inverse_kinematics({"panda_leftfinger": target}, max_iter=3)
    api = str(err.value)
    said = for_command_line(api, argparse.Namespace(command="ik", model="panda"))
    assert f"a larger max_iter (at most {MAX_ITER_LIMIT})" in api
    assert "a larger max_iter (" not in said and "a larger max_iter," not in said
    assert (
        f"in Python, a larger inverse_kinematics(..., max_iter=...), at most {MAX_ITER_LIMIT}"
        in said
    )
    assert said.split("; in Python")[0] == api.split("; a larger max_iter")[0]
