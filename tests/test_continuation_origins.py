"""A refused solve whose start is home follows the motor path from home once, not twice.

Forward kinematics from a start ``q0`` follows the straight motor path from the start,
then from home. When the start is home itself (a workspace sweep restarts from home after
each refusal), the second path is the first one again and fails the same way: Cassie's
refused samples spent half their time on it. The reference is the cold call (``q0=None``),
which starts from home and follows that path once, by construction: a call from
``q0=cl.q0`` must spend the same iterations and give the same refusal.
"""

from __future__ import annotations

import numpy as np
import pytest

import rsrkit
from rsrkit.core.analysis.workspace import motor_samples
from rsrkit.core.model.closed_loop import closed_loop_of
from rsrkit.core.solve import batch, native
from rsrkit.core.solve.forward import python_forward_kinematics
from rsrkit.core.solve.options import FKOptions
from rsrkit.errors import SingularityError


@pytest.fixture(scope="module")
def cassie():
    return closed_loop_of(rsrkit.load_example_robot("cassie"))


def _refused_samples(cl, n: int = 3) -> np.ndarray:
    """A seeded workspace sweep's samples of the right foot (seed 0): Cassie's motor
    paths from home stop at a singularity on the way to each (test_workspace_cassie)."""
    return motor_samples(cl, "right-foot", n, 0)


def test_python_path_from_home_follows_one_path(cassie):
    for motors in _refused_samples(cassie):
        cold = python_forward_kinematics(cassie, motors, FKOptions(raise_on_failure=False))
        for start in (cassie.q0, cassie.q0.copy()):
            warm = python_forward_kinematics(
                cassie, motors, FKOptions(q0=start, raise_on_failure=False)
            )
            assert not cold.converged and not warm.converged
            assert warm.iterations == cold.iterations
            assert warm.reason == cold.reason
        with pytest.raises(SingularityError) as from_home:
            python_forward_kinematics(cassie, motors, FKOptions(q0=cassie.q0))
        with pytest.raises(SingularityError) as from_none:
            python_forward_kinematics(cassie, motors)
        assert str(from_home.value) == str(from_none.value)


def test_engine_from_home_follows_one_path(cassie):
    """The engine's own attempt (before a batch hands the row to the Python solver): from
    home as q0 it spends the iterations of the cold engine solve of the same row."""
    engine = native.engine_of(cassie)
    if engine is None:
        pytest.skip("the native engine is not built")
    rows = _refused_samples(cassie)
    spent = []
    for q0 in (None, cassie.q0):
        out = batch._Out(cassie, rows.shape[0], 1)
        options = FKOptions(raise_on_failure=False)
        ids = [cassie.model.getFrameId("right-foot")]
        code = engine.requested[None]
        call = batch._Native(cassie, engine, rows, ids, code, 1.0, options, out)
        call.run(q0, None, False, 0, rows.shape[0])
        assert set(out.status.tolist()) <= set(batch._REFUSED), out.status
        spent.append(out.iterations.copy())
    np.testing.assert_array_equal(spent[1], spent[0])
