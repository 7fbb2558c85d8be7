"""How the passive joints depend on the motors: rank, conditioning, closed-loop tangent.

Split the constraint Jacobian (loop and coupling rows) by columns into the motors and
the passive joints, J = [J_m, J_p]. At a closed configuration J_p dv_p + J_m dv_m = 0,
so (Gepetto's toolbox-parallel-robots' formula) dv_p / dv_m = -pinv(J_p) J_m.

The *passive structure* of a mechanism is fixed: the generic rank r of J_p (its rank
almost everywhere), the idle freedoms n_p - r (passive motions the motors do not fix:
a rod spinning between two ball joints, an unactuated joint in an open sub-chain) and
the redundant rows n_rows - r (the out-of-plane rows of a planar loop closed in 6d).
Forward kinematics leaves idle freedoms to their warm-start value to first order (each
step is of minimum norm: none along them), and singularity checks measure the r-th
singular value, not the smallest.

Conditioning is measured with the columns of J_p scaled to unit norm (revolute columns
are in m/rad, free-flyer translations dimensionless) and the position rows divided by
the mechanism's size, which makes it independent of units and of the design's size.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import eigenpy
import numpy as np

from ..model.closed_loop import ModelLike, closed_loop_of
from ..model.configuration import check_configuration

__all__ = [
    "LU_RCOND_FLOOR",
    "RANK_TOL",
    "STEP_DAMPING",
    "PassiveAnalysis",
    "PassiveStructure",
    "analyse_passive",
    "closed_loop_tangent",
    "force_basis",
    "lu_rcond",
    "passive_blocks",
    "passive_rank",
    "passive_singular_values",
]

#: Relative singular-value threshold of the generic rank.
RANK_TOL = 1e-8


@dataclass(frozen=True)
class PassiveStructure:
    """The fixed structure of the passive block of a mechanism's constraint Jacobian.

    Attributes:
        motor_v: v indices of the motors.
        passive_v: v indices of every other joint (increasing).
        rows: constraint rows (loops, then couplings).
        rank: generic rank of the passive block.
        blocks: when the square passive block splits into independent square blocks
            (rows of one never touch another's columns, e.g. the legs of a robot and the
            separate loops of one leg), each as (constraint rows, positions in
            ``passive_v``); empty when it does not split. The LU then factorises the
            blocks one by one ([`passive_blocks`][]).
    """

    motor_v: np.ndarray
    passive_v: np.ndarray
    rows: int
    rank: int
    blocks: tuple[tuple[np.ndarray, np.ndarray], ...] = ()

    @property
    def idle(self) -> int:
        """Passive freedoms the motors do not fix (each step of forward kinematics has no
        component along them: docs/solvers.md says how far a whole solve moves them)."""
        return int(self.passive_v.size - self.rank)

    @property
    def redundant(self) -> int:
        """Constraint rows that repeat others."""
        return int(self.rows - self.rank)

    @property
    def square(self) -> bool:
        """One LU solves the passive block: as many independent rows as passive joints."""
        return self.rows == self.passive_v.size == self.rank

    def step_solver(self) -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
        """``solve(J_p, r) -> dv_p`` with J_p dv_p = r: LU when square, else the
        minimum-norm least-squares solution truncated at the generic rank."""
        if self.square and self.blocks:
            blocks = self.blocks

            def solve_blocks(Jp: np.ndarray, r: np.ndarray) -> np.ndarray:
                return _block_lu_solve(Jp, r, blocks)

            return solve_blocks
        if self.square:
            return _lu_solve
        rank = self.rank

        def solve(Jp: np.ndarray, r: np.ndarray) -> np.ndarray:
            return _damped(Jp, r, rank)

        return solve


#: Below this reciprocal condition the LU step gives way to a damped least-squares step:
#: near a singularity round-off along the nearly singular direction would be amplified
#: into an arbitrary motion (at the singularity itself the Newton step is undefined).
LU_RCOND_FLOOR = 1e-6
#: Damping of that step, relative to the largest singular value: directions with
#: singular values well above it get the full Newton step.
STEP_DAMPING = 1e-8


def lu_rcond(lu: eigenpy.PartialPivLU, A: np.ndarray) -> float:
    """Reciprocal condition 1 / (|A|_1 |A^-1|_1) of the n x n matrix A that ``lu``
    factorises: Eigen's estimate, made safe (the native engine's lu_rcond is the same rule).

    Eigen estimates |A^-1|_1 by solving with the factors and returns any number once a
    pivot is zero or not finite (0.13 for the double layer's 21 x 21 passive block of
    rank 19 at motors (0.83, 0, 0), whose solves are NaN): such a factorisation gives 0.
    The estimate is an upper bound of the true value (a lower bound of |A^-1|_1); the
    pivots give another one, which catches a tiny pivot that the estimate's right-hand
    sides miss: with partial pivoting L is unit lower triangular with |l_ij| <= 1, so
    sigma_min(A) <= |L|_2 min|u_jj| and rcond <= n sqrt((n + 1) / 2) min|u_jj| / |A|_1.
    The smaller of the two is still never below the true value.
    """
    pivots = np.abs(np.diagonal(lu.matrixLU()))
    if not pivots.size:
        return 1.0
    smallest, norm = float(pivots.min()), _norm1(A)
    if not (smallest > 0.0 and math.isfinite(float(pivots.max())) and norm > 0.0):
        return 0.0  # a zero or NaN pivot (NaN > 0 is False), or an infinite one
    n = pivots.size
    bound = n * math.sqrt((n + 1) / 2.0) * smallest / norm
    estimate = float(lu.rcond())
    return min(estimate, bound) if estimate >= 0.0 else 0.0


def _norm1(A: np.ndarray) -> float:
    """The 1-norm of A (largest column sum of |a_ij|)."""
    return float(np.abs(A).sum(axis=0).max()) if A.size else 0.0


def _lu_solve(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    # Eigen's LU through eigenpy (Pinocchio's binding layer): a few us where numpy takes
    # tens. Its solve returns a 1 x 1 system's answer as (1, 1) and a one-column
    # right-hand side as a vector: reshape to what was asked.
    lu = eigenpy.PartialPivLU(A)
    if lu_rcond(lu, A) > LU_RCOND_FLOOR:
        return np.asarray(lu.solve(b)).reshape(b.shape)
    return _damped(A, b, A.shape[1])


def passive_blocks(pattern: np.ndarray) -> tuple[tuple[np.ndarray, np.ndarray], ...]:
    """Independent square blocks of a square passive block from its structural pattern
    ((rows, passive) bool: the entries that can be nonzero): the connected sets of rows and
    columns sharing an entry, ordered by first row, as (rows, columns). Empty when there is
    only one, or when one is not square (the block is then singular anyway)."""
    n_rows, n_cols = pattern.shape
    parent = list(range(n_rows + n_cols))  # union-find over rows, then columns

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i, j in zip(*np.nonzero(pattern), strict=True):
        a, b = root(int(i)), root(n_rows + int(j))
        if a != b:
            parent[max(a, b)] = min(a, b)
    groups: dict[int, tuple[list[int], list[int]]] = {}
    for i in range(n_rows + n_cols):
        rows, cols = groups.setdefault(root(i), ([], []))
        (rows if i < n_rows else cols).append(i if i < n_rows else i - n_rows)
    blocks = sorted(groups.values(), key=lambda g: g[0][0] if g[0] else n_rows)
    if len(blocks) < 2 or any(len(r) != len(c) or not r for r, c in blocks):
        return ()
    return tuple((np.array(r, dtype=int), np.array(c, dtype=int)) for r, c in blocks)


def _factor_blocks(A: np.ndarray, blocks) -> tuple[list, float]:
    """The LU of each block of A, and the reciprocal condition of A: in the 1-norm a
    block-diagonal matrix has |A| = max_k |A_k| and |A^-1| = max_k |A_k^-1|, so
    rcond = min_k(rcond_k |A_k|) / max_k |A_k| (each rcond_k the LU's, [`lu_rcond`][])."""
    lus, low, high = [], math.inf, 0.0
    for rows, cols in blocks:
        block = A[np.ix_(rows, cols)]
        norm = _norm1(block)
        lu = eigenpy.PartialPivLU(block)
        value = lu_rcond(lu, block) * norm
        low = min(low, value if value >= 0.0 else 0.0)
        high = max(high, norm)
        lus.append(lu)
    return lus, (low / high if high > 0.0 and low > 0.0 else 0.0)


def _block_lu_solve(A: np.ndarray, b: np.ndarray, blocks) -> np.ndarray:
    """_lu_solve block by block (the same floor on the whole block's rcond)."""
    lus, rcond = _factor_blocks(A, blocks)
    if rcond > LU_RCOND_FLOOR:
        x = np.empty((A.shape[1], *b.shape[1:]))
        for lu, (rows, cols) in zip(lus, blocks, strict=True):
            x[cols] = np.asarray(lu.solve(b[rows])).reshape((cols.size, *b.shape[1:]))
        return x
    return _damped(A, b, A.shape[1])


def _damped(A: np.ndarray, b: np.ndarray, rank: int) -> np.ndarray:
    """Damped minimum-norm least-squares solution of A x = b: the ``rank`` largest
    singular values kept, each direction weighted s / (s^2 + lambda) with lambda =
    (STEP_DAMPING s_1)^2. The norm is the plain one of v (as the proximal solver's
    metric): a singular direction is left where the iteration started."""
    U, s, Vt = np.linalg.svd(A, full_matrices=False)
    k = min(rank, s.size)
    if k == 0 or not s[0] > 0.0:
        return np.zeros((A.shape[1], *b.shape[1:]))
    gain = s[:k] / (s[:k] ** 2 + (STEP_DAMPING * s[0]) ** 2)
    coef = (U[:, :k].T @ b) * (gain if b.ndim == 1 else gain[:, None])
    return Vt[:k].T @ coef


def _unit_columns(J: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """J with unit columns, and the column norms divided out. A column below RANK_TOL of
    the largest is round-off of a zero column (a free base moves both anchors of every
    loop; a hinge that moves neither), left unscaled: scaled to unit norm it would add a
    spurious rank and a spurious direction to every solve."""
    norms = np.sqrt(np.einsum("ij,ij->j", J, J))
    top = float(norms.max()) if norms.size else 0.0
    scale = np.where(norms > RANK_TOL * top, norms, 1.0) if top > 0.0 else np.ones_like(norms)
    return J / scale, scale


def passive_rank(weighted_jacobian: np.ndarray, passive_v: np.ndarray) -> int:
    """Numerical rank of the passive block (unit columns, relative threshold RANK_TOL)."""
    Jp = weighted_jacobian[:, passive_v]
    if Jp.size == 0:
        return 0
    s = np.linalg.svd(_unit_columns(Jp)[0], compute_uv=False)
    return int(np.count_nonzero(s > RANK_TOL * s[0])) if s[0] > 0.0 else 0


def force_basis(weighted_jacobian: np.ndarray) -> np.ndarray:
    """(rows, rank) orthonormal basis of the weighted constraint Jacobian's column space at
    its numerical rank (unit columns, relative threshold RANK_TOL, as [`passive_rank`][]
    over every column): the constraint forces (over the row weights) that do work. A
    redundant row combination left as round-off (a planar loop closed by ball joints) is
    outside it."""
    rows = weighted_jacobian.shape[0]
    if weighted_jacobian.size == 0:
        return np.zeros((rows, 0))
    U, s, _ = np.linalg.svd(_unit_columns(weighted_jacobian)[0], full_matrices=False)
    rank = int(np.count_nonzero(s > RANK_TOL * s[0])) if s[0] > 0.0 else 0
    return U[:, :rank]


@dataclass(frozen=True)
class PassiveAnalysis:
    """Conditioning and closed-loop tangent at one closed configuration.

    Attributes:
        rcond: reciprocal condition of the passive block with unit columns, at its
            generic rank (1 = perfectly conditioned, 0 = forward singularity): the LU's
            1-norm estimate when the block is square, sigma_r / sigma_1 otherwise.
        tangent: dq/d(motors), shape (nv, motors), in Pinocchio's tangent space.
    """

    rcond: float
    tangent: np.ndarray


def analyse_passive(
    structure: PassiveStructure, weighted_jacobian: np.ndarray, nv: int
) -> PassiveAnalysis:
    """rcond and tangent from a constraint Jacobian whose rows are already weighted."""
    motor_v, passive = structure.motor_v, structure.passive_v
    Jp = weighted_jacobian[:, passive]
    Jm = weighted_jacobian[:, motor_v]
    T = np.zeros((nv, motor_v.size))
    T[motor_v, np.arange(motor_v.size)] = 1.0
    if passive.size == 0:
        return PassiveAnalysis(1.0, T)
    Js, scale = _unit_columns(Jp)
    if structure.square and structure.blocks:
        lus, rcond = _factor_blocks(Js, structure.blocks)
        if not rcond > 0.0:
            return PassiveAnalysis(0.0, T)
        for lu, (rows, cols) in zip(lus, structure.blocks, strict=True):
            X = np.asarray(lu.solve(Jm[rows])).reshape(cols.size, Jm.shape[1])
            T[passive[cols], :] = -X / scale[cols, None]
        return PassiveAnalysis(rcond, T)
    if structure.square:
        lu = eigenpy.PartialPivLU(Js)
        rcond = lu_rcond(lu, Js)
        if not rcond > 0.0:  # exactly singular (or NaN)
            return PassiveAnalysis(0.0, T)
        T[passive, :] = -np.asarray(lu.solve(Jm)).reshape(Jm.shape) / scale[:, None]
        return PassiveAnalysis(rcond, T)
    U, s, Vt = np.linalg.svd(Js, full_matrices=False)
    k = structure.rank
    if k == 0 or not s[0] > 0.0:
        return PassiveAnalysis(1.0 if k == 0 else 0.0, T)
    rcond = float(s[k - 1] / s[0])
    if rcond > 0.0:
        V = Vt[:k].T
        X = -(V @ ((U[:, :k].T @ Jm) / s[:k, None])) / scale[:, None]
        T[passive, :] = _least_norm(X, V * scale[:, None])
    return PassiveAnalysis(rcond, T)


def _least_norm(X: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """X projected onto the span of ``rows``' columns: of the solutions J_p X = -J_m that
    differ by idle motions, the least one in the plain norm of v. The rank is decided on
    the unit columns J_p D^-1 = U S V^T, whose solution D^-1 V S^-1 U^T (-J_m) is least
    in |D x| instead: it spun a rod whose ball-joint axis lies nearly along it (a column
    1e-6 of the largest, reachy_mini's) at 1e4 rad/s per rad/s of the motors. The row
    space of J_p at that rank is the span of D V, so ``rows`` = D V."""
    Q, _ = np.linalg.qr(rows)
    return Q @ (Q.T @ X)


def passive_singular_values(mechanism: ModelLike, q: np.ndarray) -> np.ndarray:
    """Singular values (descending) of d(loop and coupling residuals)/d(passive v) at q
    [m/rad for revolute columns, dimensionless for free-flyer translations]."""
    from . import structure  # built on this module

    cl = closed_loop_of(mechanism)
    jacobian = cl.solver.constraint_jacobian(check_configuration(cl, q))
    return np.linalg.svd(jacobian[:, structure.passive(cl).passive_v], compute_uv=False)


def closed_loop_tangent(mechanism: ModelLike, jacobian: np.ndarray) -> np.ndarray:
    """dq/d(motors), (nv, motors), at a closed configuration from its constraint Jacobian
    (loop and coupling rows): dv_p = -pinv(J_p) J_m."""
    from . import structure  # built on this module

    cl = closed_loop_of(mechanism)
    weighted = jacobian * structure.row_weights(cl)[:, None]
    return analyse_passive(structure.passive(cl), weighted, cl.nv).tangent
