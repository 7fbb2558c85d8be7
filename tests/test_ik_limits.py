"""Frame IK reaches the reachable targets of robots whose home puts motors at a limit.

Talos' arms start at home with two joints and the gripper at a limit, and Panda's fingers
closed at theirs. A step clipped to the limits after it is solved is no descent direction
there, and the IK used to stall: of 39 such targets, 5 of each of Talos' grippers and 11 of
Panda's finger were refused as unreachable, some 1e-7 m from the target. Targets here are
plain Pinocchio placements of configurations within the joint limits near home (so
reachable by construction), and each answer is re-checked with plain Pinocchio: the frame
at the target within the tolerance, every joint within its limits.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.solve.reach import frame_reach

#: The IK's default task tolerance (relative to the robot's size for positions, rad).
TOL = 1e-10
#: Targets: configurations up to SPREAD [rad, or m] from home within the limits, whose
#: frame lies within BOX [m] of home's on every axis.
SPREAD = 0.5
BOX = 0.1


def _reachable_targets(mech: rsrkit.Mechanism, frame: str, count: int, seed: int):
    """``count`` placements of ``frame`` at seeded configurations within the limits: home
    moved by up to SPREAD per joint, clipped to the limits (a joint often ends at one, as
    a closed gripper or a stretched knee does)."""
    model, data = mech.model, mech.model.createData()
    assert not mech.constraint_models  # a tree: every q within the limits is closed
    fid = model.getFrameId(frame)
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    pin.framesForwardKinematics(model, data, mech.q0)
    home = data.oMf[fid].translation.copy()
    rng = np.random.default_rng(seed)
    targets = []
    for _ in range(50 * count):
        q = np.clip(mech.q0 + rng.uniform(-SPREAD, SPREAD, model.nq), lo, hi)
        pin.framesForwardKinematics(model, data, q)
        if np.max(np.abs(data.oMf[fid].translation - home)) <= BOX:
            targets.append(data.oMf[fid].copy())
            if len(targets) == count:
                return targets
    raise AssertionError(f"fewer than {count} targets of {frame} within {BOX} m of home")


@pytest.mark.parametrize(
    "name,frame,seed",
    [
        ("talos", "gripper_left_motor_double_link", 41),
        ("talos", "gripper_right_motor_double_link", 42),
        ("panda", "panda_leftfinger", 43),
    ],
)
def test_every_reachable_full_pose_near_home_is_reached_within_the_limits(
    request, name, frame, seed
):
    mech = request.getfixturevalue(name)
    model, data = mech.model, mech.model.createData()
    fid = model.getFrameId(frame)
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    refused = []
    for target in _reachable_targets(mech, frame, 16, seed):
        try:
            ik = mech.inverse_kinematics({frame: target})
        except rsrkit.RsrkitError as exc:
            refused.append(f"{type(exc).__name__}: {exc}")
            continue
        pin.forwardKinematics(model, data, ik.q)
        pin.updateFramePlacements(model, data)
        reached = data.oMf[fid]
        assert np.linalg.norm(reached.translation - target.translation) <= TOL * mech.scale
        assert np.linalg.norm(pin.log3(reached.rotation.T @ target.rotation)) <= TOL
        assert np.all(ik.q >= lo) and np.all(ik.q <= hi)
    assert not refused, f"{len(refused)} of 16 reachable targets refused; first: {refused[0]}"


def test_a_target_the_limits_put_out_of_reach_is_refused_naming_them(talos):
    """Talos' left gripper 0.9 of its reach bound in front of the base: within the bound,
    but the torso cannot lean that far. The refusal says how close it came and which
    motor's limit stops it there."""
    mech, frame = talos, "gripper_left_motor_double_link"
    bound = frame_reach(mech.closed_loop, [frame])[frame]
    with pytest.raises(rsrkit.UnreachableError, match="the closest pose found from") as err:
        mech.inverse_kinematics({frame: (0.9 * bound, 0.0, 0.0)})
    assert err.value.shortfall > 1e-3
    assert "torso_2_joint beyond the limit" in str(err.value)
