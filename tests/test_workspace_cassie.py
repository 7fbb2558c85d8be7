"""``workspace --model cassie``: the right foot's reach is sampled over the right leg's
motors only, and a sample the motor path from home could not reach is reported as that
(checked against a plain-numpy closure search and SVD), not as a singular sample."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.analysis.workspace import ON_THE_PATH, moving_motors, reachable_cloud
from rsrkit.core.model.closed_loop import closed_loop_of
from rsrkit.core.model.motors import motor_values
from rsrkit.core.solve.forward import forward_kinematics
from rsrkit.core.solve.options import FKOptions
from rsrkit.errors import SingularityError


@pytest.fixture(scope="module")
def cassie():
    return closed_loop_of(rsrkit.load_example_robot("cassie"))


def _rcond(cl, q: np.ndarray) -> float:
    """sigma_r / sigma_1 of the passive block (unit columns, position rows over the
    size), r its generic rank: plain numpy SVD."""
    J = cl.solver.constraint_jacobian(q)
    J[cl.solver.row_weights(cl.scale) != 1.0] /= cl.scale
    passive = np.setdiff1d(np.arange(cl.nv), cl.motors.v)
    Jp = J[:, passive]
    norms = np.linalg.norm(Jp, axis=0)
    s = np.linalg.svd(Jp / np.where(norms > 1e-8 * norms.max(), norms, 1.0), compute_uv=False)
    rank = int(np.count_nonzero(s > 1e-12 * s[0]))
    return float(s[rank - 1] / s[0])


def _closed(cl, motors: np.ndarray, starts: int = 6) -> np.ndarray | None:
    """A configuration within the joint limits that closes the loops at ``motors``, by
    plain Gauss-Newton on the passive joints from home's passive values and from random
    ones around them (the right leg's: the left one's motors are at home), or None."""
    rng = np.random.default_rng(1)
    passive = np.setdiff1d(np.arange(cl.nv), cl.motors.v)
    right = [v for v in passive if cl.model.names[int(v) + 1].startswith("right-")]
    low, high = cl.model.lowerPositionLimit, cl.model.upperPositionLimit
    for k in range(starts):
        q = cl.q0.copy()
        q[cl.motors.v] = motors  # Cassie: revolute joints only, joint v + 1, q index == v
        if k:
            q[right] += rng.normal(0.0, 0.5, len(right))
        for _ in range(60):
            r = cl.solver.loop_residual(q)
            if np.abs(r).max() < 1e-11:
                break
            dv = np.zeros(cl.nv)
            J = cl.solver.constraint_jacobian(q)[:, passive]
            dv[passive] = -np.linalg.lstsq(J, r, rcond=1e-10)[0]
            q = pin.integrate(cl.model, q, dv)
        q = np.angle(np.exp(1j * q))
        closed = np.abs(cl.solver.loop_residual(q)).max() < 1e-11
        if closed and np.all(q >= low - 1e-9) and np.all(q <= high + 1e-9):
            return q
    return None


def test_the_left_legs_motors_do_not_move_the_right_foot(cassie):
    moving = moving_motors(cassie, "right-foot")
    assert [n for n, m in zip(cassie.motors.names, moving, strict=True) if m] == [
        n for n in cassie.motors.names if n.startswith("right-")
    ]


def test_refused_samples_are_named_for_the_path_that_stopped_not_as_singular(cassie):
    """Sampling every motor refused 1908 of 2000 samples as singular, half of them for
    the left leg, and each refused one had stopped on the way from home, at the fold of a
    knee-spring loop; no start closes the loops at the sample itself."""
    cloud = reachable_cloud(cassie, "right-foot", 6, seed=4, progress=False)
    home = motor_values(cassie, cassie.q0)
    left = np.array([n.startswith("left-") for n in cassie.motors.names])
    assert cloud.held == tuple(np.array(cassie.motors.names)[left])
    assert np.allclose(cloud.motors[:, left], home[left])
    assert np.allclose(cloud.refused[:, left], home[left])
    assert cloud.reached + sum(cloud.failures.values()) == 6
    assert cloud.refused.shape[0] == sum(cloud.failures.values()) > 0
    assert set(cloud.failures) == {"SingularityError" + ON_THE_PATH}
    for motors in cloud.refused:
        assert _closed(cassie, motors) is None  # not a singular sample: no closed one at all
        with pytest.raises(SingularityError) as info:
            forward_kinematics(cassie, motors, FKOptions(frames=["right-foot"]))
        stop = np.asarray(info.value.q)
        assert not np.allclose(motor_values(cassie, stop), motors)  # on the way
        assert _rcond(cassie, stop) < cassie.singular_rcond  # where it stopped: singular
    assert cloud.reached == 1
    for motors in cloud.motors:
        q = _closed(cassie, motors, starts=1)
        assert q is not None and _rcond(cassie, q) >= cassie.singular_rcond
    (note,) = cloud.notes
    assert "1.26e-07 at home" in note and f"{cloud.refused.shape[0]} of the 6 samples" in note
    assert set(cloud.seconds) == {"reached", *cloud.failures}
