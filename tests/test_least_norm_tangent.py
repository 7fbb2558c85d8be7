"""The closed-loop tangent dq/d(motors) of a robot with idle freedoms is the least one:
dv_p = -pinv(J_p) J_m, the idle motions (a rod spinning between two ball joints) left
out. The rank is decided on unit columns, and their own solution is least in the scaled
norm instead: where a ball joint's axis lies nearly along its rod (reachy_mini's, a column
1e-6 of the largest) it spun the rod at 7.5e4 rad/s per rad/s of the motors, which
forward kinematics' predictions, the velocities of ``closed_loop_motion`` and the
virtual-work check of the torques took up (``rsrkit torques`` refused reachy_mini's home).
The reference: the null space of the whole constraint Jacobian by numpy's SVD, N, and
T = N pinv(N_motors), the least tangent whose motor rows are the identity."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.dynamics.inverse_dynamics import closed_loop_motion, gravity_compensation
from rsrkit.core.solve import native

from .robot_corpus import ROBOTS_DIR

ROBOTS = {
    "reachy_mini": lambda: rsrkit.load(ROBOTS_DIR / "reachy_mini"),
    "digit_like_2legs": lambda: rsrkit.load(ROBOTS_DIR / "digit_like_2legs"),
    "cassie (example-robot-data)": lambda: rsrkit.load_example_robot("cassie"),
}


def _least_tangent(mech: rsrkit.Mechanism, q: np.ndarray) -> np.ndarray:
    J = mech.closed_loop.solver.constraint_jacobian(q)
    _, s, Vt = np.linalg.svd(J, full_matrices=True)
    null = Vt[int(np.count_nonzero(s > 1e-8 * s[0])) :].T
    return null @ np.linalg.pinv(null[mech.closed_loop.motors.v])


@pytest.fixture(scope="module", params=sorted(ROBOTS))
def robot(request):
    return ROBOTS[request.param]()


@pytest.mark.parametrize("path", ["native", "python"])
def test_the_tangent_is_the_least_one(robot, path):
    home = robot.motor_values(robot.q0)
    rng = np.random.default_rng(5)
    for _ in range(3):
        motors = home + rng.uniform(-0.02, 0.02, home.size) * robot.motor_units
        if path == "python":
            with native.python_only():
                sol = robot.forward_kinematics(motors)
        else:
            sol = robot.forward_kinematics(motors)
        reference = _least_tangent(robot, sol.q)
        assert np.abs(sol.tangent - reference).max() < 1e-8 * np.abs(reference).max()


def test_idle_rods_do_not_spin_in_a_motion_and_the_torques_are_not_refused():
    """reachy_mini at home, every motor at 0.5 rad/s: the passive velocities are the least
    ones (it gave 9 133 rad/s on passive_1_x); gravity compensation and ``rsrkit torques``
    answer (they refused: 'too close to a singularity to trust')."""
    mech = ROBOTS["reachy_mini"]()
    home = mech.motor_values(mech.q0)
    motion = closed_loop_motion(mech, home, np.full(home.size, 0.5), np.zeros(home.size))
    reference = _least_tangent(mech, motion.q) @ np.full(home.size, 0.5)
    assert np.abs(motion.v - reference).max() < 1e-9
    assert np.abs(motion.v).max() < 2.0
    # gravity: the motor torques and loop forces that balance Pinocchio's generalized
    # gravity, by numpy's least squares on [S^T J^T]
    q = mech.q0
    gravity = pin.computeGeneralizedGravity(mech.model, mech.model.createData(), q)
    J = mech.closed_loop.solver.constraint_jacobian(q)
    S = np.zeros((home.size, mech.model.nv))
    S[np.arange(home.size), mech.closed_loop.motors.v] = 1.0
    x = np.linalg.lstsq(np.vstack([S, J]).T, gravity, rcond=None)[0]
    torque = gravity_compensation(mech, q).torque
    assert np.abs(torque - x[: home.size]).max() < 1e-9
    assert main(["torques", "--model", str(ROBOTS_DIR / "reachy_mini")]) == 0
