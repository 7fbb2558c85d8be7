"""The reciprocal condition of an LU never vouches for a singular matrix.

Eigen's PartialPivLU::rcond estimates |A^-1|_1 by solving with the factors: once a pivot
is exactly zero those solves are NaN and the estimate is any number. The double layer at
motors (0.83, 0, 0) (two legs flat in the base plane) has a passive block of rank 19 of
21, and its LU a zero pivot: forward kinematics returned it as regular (rcond 0.13) with a
NaN tangent. ``conditioning.lu_rcond`` (and the native engine's lu_rcond) give 0 there.

References that share no code with rsrkit: numpy's inverse and SVD for the matrices, and
tests/reference/closure.py (Pinocchio, finite differences, an SVD) for the mechanism's
idle freedoms at the closed configuration.
"""

from __future__ import annotations

import contextlib
from pathlib import Path

import eigenpy
import numpy as np
import pytest

import rsrkit
from rsrkit.core.solve import native
from rsrkit.core.solve.conditioning import lu_rcond
from rsrkit.errors import SingularityError

from .reference.closure import load_reference, loop_residual, mobility

ROOT = Path(__file__).resolve().parents[1]

#: Motor rows the batch benchmark met whose factorisation has an exactly zero pivot: both
#: paths returned them as regular before.
ONCE_REGULAR = ((0.8284264207917627, 0.0, 0.0), (1.0143352938884503, 0.0, 0.0))


def _true_rcond(A: np.ndarray) -> float:
    """1 / (|A|_1 |A^-1|_1) from numpy's inverse (0 for a singular A)."""
    try:
        inverse = np.linalg.inv(A)
    except np.linalg.LinAlgError:
        return 0.0
    return 1.0 / (np.linalg.norm(A, 1) * np.linalg.norm(inverse, 1))


def _kahan(n: int, theta: float = 1.2) -> np.ndarray:
    """Kahan's matrix: LU needs no pivoting and its pivots hide a tiny singular value."""
    s, c = np.sin(theta), np.cos(theta)
    return np.diag(s ** np.arange(n)) @ (np.eye(n) - c * np.triu(np.ones((n, n)), 1))


def test_lu_rcond_is_never_below_the_true_value_nor_above_eigens_estimate() -> None:
    rng = np.random.default_rng(11)
    matrices = [rng.standard_normal((n, n)) for n in (1, 2, 5, 12, 21) for _ in range(20)]
    matrices += [_kahan(n) for n in (5, 15, 30)]
    for n in (4, 9, 21):  # graded: singular values from 1 down to 1e-10
        u, _ = np.linalg.qr(rng.standard_normal((n, n)))
        v, _ = np.linalg.qr(rng.standard_normal((n, n)))
        matrices.append(u @ np.diag(np.logspace(0, -10, n)) @ v.T)
    for A in matrices:
        lu = eigenpy.PartialPivLU(A)
        value, truth = lu_rcond(lu, A), _true_rcond(A)
        # numpy's inverse of a matrix of condition 1e10 is itself good to ~1e-6
        assert truth * (1 - 1e-5) <= value <= float(lu.rcond()) * (1 + 1e-12)


def test_a_zero_pivot_gives_zero() -> None:
    singular = np.array([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [1.0, 0.0, 1.0]])
    assert lu_rcond(eigenpy.PartialPivLU(singular), singular) == 0.0
    zero = np.zeros((1, 1))
    assert lu_rcond(eigenpy.PartialPivLU(zero), zero) == 0.0
    bad = np.array([[np.nan, 1.0], [1.0, 1.0]])
    assert lu_rcond(eigenpy.PartialPivLU(bad), bad) == 0.0


def _rows() -> list[np.ndarray]:
    """Seeded motor rows of the double layer, many with one or two motors at their lower
    bound 0 (legs flat in the base plane)."""
    rng = np.random.default_rng(7)
    rows = [np.array(r) for r in ONCE_REGULAR]
    for _ in range(6):
        a, b, c = rng.uniform(0.1, 2.5, 3)
        rows += [np.array(r) for r in ((a, 0, 0), (0, a, 0), (0, 0, a), (a, b, 0), (a, b, c))]
    return rows


@pytest.mark.parametrize("path", ["native", "python"])
def test_double_layer_refuses_exactly_the_poses_the_reference_finds_singular(path) -> None:
    if path == "native" and not native.available():
        pytest.skip("the native engine is not built")
    ref = load_reference(ROOT / "urdf" / "rsr_double")
    mech = rsrkit.load("rsr_double")
    generic_idle = mobility(ref, mech.q0).idle  # the coupled second layer's inputs
    for motors in _rows():
        q = mech.predict(motors)  # the closed form: a closed configuration to judge
        assert np.abs(loop_residual(ref, q)).max() < 1e-12
        singular = mobility(ref, q).idle > generic_idle
        with native.python_only() if path == "python" else contextlib.nullcontext():
            if singular:
                with pytest.raises(SingularityError):
                    mech.forward_kinematics(motors)
                continue
            sol = mech.forward_kinematics(motors)
        assert np.isfinite(sol.tangent).all() and sol.rcond > 1e-4, motors
    assert any(mobility(ref, mech.predict(r)).idle > generic_idle for r in ONCE_REGULAR)


def test_batch_reports_those_rows_singular() -> None:
    mech = rsrkit.load("rsr_double")
    rows = np.array((*ONCE_REGULAR, (0.7, 0.8, 0.9)))
    out = mech.forward_kinematics_batch(rows, threads=1)
    assert out.converged.tolist() == [False, False, True]
    assert all(out.reasons[i].startswith("singular: reciprocal condition") for i in (0, 1))
