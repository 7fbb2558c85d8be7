"""What a closed-loop model's solvers derive once: the passive structure, the step solve
of the reduced Newton corrector, and the conditioning and tangent at home.

[`structure_of`][] builds it on first use and keeps it as long as the model lives
(keyed by the model object); a copy of a model over another workspace starts from what
it derived already ([`share_structure`][]), which does not depend on the workspace.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Iterator
from dataclasses import replace
from typing import Any

import eigenpy
import numpy as np

from ..model.closed_loop import ClosedLoopModel
from ..model.motors import held_values, motor_values
from .closure import ClosureTolerance, HeldJoints
from .conditioning import (
    PassiveAnalysis,
    PassiveStructure,
    analyse_passive,
    passive_blocks,
    passive_rank,
)

__all__ = [
    "Structure",
    "changed",
    "held",
    "home_analysis",
    "home_sign",
    "idle_basis",
    "orientation_basis",
    "own_workspace",
    "passive",
    "passive_sign",
    "row_weights",
    "share_structure",
    "step_solver",
    "structure_of",
    "weighted_jacobian",
]

#: Motor offsets [rad or sizes] of the closed samples that fix the generic rank.
_GENERIC_STEP = 0.05
#: Motor offsets [rad or sizes] of the closed samples that test whether a passive block
#: that is not square keeps its row and column spaces (orientation_basis).
_ORIENTATION_STEP = 0.2
#: How far (relative to its largest singular value) a sample's block may leave home's
#: row and column spaces for them to count as the same.
_SAME_SPACES = 1e-8

_STRUCTURES: weakref.WeakKeyDictionary[ClosedLoopModel, Structure] = weakref.WeakKeyDictionary()


def structure_of(cl: ClosedLoopModel) -> Structure:
    """The model's [`Structure`][] (built on first use, then kept with the model)."""
    found = _STRUCTURES.get(cl)
    if found is None:
        found = _STRUCTURES[cl] = Structure()
    return found


def share_structure(new: ClosedLoopModel, old: ClosedLoopModel) -> None:
    """Let ``new`` (``old`` over another workspace, or with other end effectors or
    threshold) use what ``old`` derived already."""
    found = _STRUCTURES.get(old)
    if found is not None and (new.model is old.model and new.respect_limits == old.respect_limits):
        copied = _STRUCTURES[new] = Structure()
        for name in Structure.__slots__:
            setattr(copied, name, getattr(found, name))


def own_workspace(cl: ClosedLoopModel) -> ClosedLoopModel:
    """The same model over a workspace of its own (a new ``LoopSolver`` and ``pin.Data``,
    for another thread), keeping what ``cl`` derived."""
    new = cl.with_workspace(cl.own_solver.fresh())
    share_structure(new, cl)
    return new


def changed(cl: ClosedLoopModel, **settings: Any) -> ClosedLoopModel:
    """The same model with other settings (``singular_rcond``, ``end_effectors``,
    ``respect_limits`` with its ``motors`` map: what the derived data does not depend on),
    keeping what ``cl`` derived."""
    new = replace(cl, **settings)
    share_structure(new, cl)
    return new


def held(cl: ClosedLoopModel, motors: np.ndarray) -> HeldJoints:
    """The motors held at ``motors`` [rad or m] (q-level values: cos, sin for continuous
    ones)."""
    return HeldJoints(cl.motors.q, cl.motors.v, held_values(cl, motors))


def passive_sign(cl: ClosedLoopModel, weighted: np.ndarray) -> int:
    """Orientation of the passive block of ``weighted`` (a row-weighted constraint
    Jacobian): the sign of its determinant when it is square; else the sign of the
    determinant of its projection U^T Jp V on home's r singular directions
    ([`orientation_basis`][]), +1 at home, which changes sign only where the projected
    block is singular (planar loops closed in 6d: exactly where the loops are); 0 for a
    passive block of rank 0."""
    structure = passive(cl)
    if structure.passive_v.size == 0:
        return 0
    Jp = weighted[:, structure.passive_v]
    if not structure.square:
        basis = orientation_basis(cl)
        if basis is None:
            return 0
        ut, v = basis
        Jp = ut @ Jp @ v
    det = float(eigenpy.PartialPivLU(Jp).determinant())
    return int(np.sign(det))


def orientation_basis(cl: ClosedLoopModel) -> tuple[np.ndarray, np.ndarray] | None:
    """(U_r^T, V_r): the passive block's first r = rank left and right singular vectors
    at home (row-weighted; r x rows and passive x r), on which [`passive_sign`][] projects
    a block that is not square; None when it is square, of rank 0, or when its row and
    column spaces move with the configuration (closed samples within _ORIENTATION_STEP of
    home leave them). Only fixed spaces make the projection's determinant vanish exactly
    where the block loses rank: planar loops closed in 6d (whose out-of-plane rows are
    zero) and idle freedoms along fixed directions keep them; Cassie's springs do not
    (its projection changed sign 0.016 rad from home, away from any singularity)."""
    s = structure_of(cl)
    if s.orientation is None:
        structure = passive(cl)
        r = int(structure.rank)
        if structure.square or r == 0 or structure.passive_v.size == 0:
            s.orientation = ()
        else:
            Jp = weighted_jacobian(cl, cl.q0)[:, structure.passive_v]
            u, values, vt = np.linalg.svd(Jp, full_matrices=False)
            ut, v = np.ascontiguousarray(u[:, :r].T), np.ascontiguousarray(vt[:r].T)
            s.orientation = (ut, v) if _same_spaces(cl, ut, v, values[0]) else ()
    return s.orientation or None


class Structure:
    """What the solvers derive once for one model (each part None until first asked,
    through the functions of this module, which compute it in the asking model's own
    workspace).

    Attributes:
        row_weights: (rows,) 1/scale on loop position rows, 1 elsewhere.
        passive: generic rank, idle freedoms and redundant rows of the passive block.
        step_solver: the passive block's solve used by the reduced Newton corrector.
        home_analysis: conditioning and closed-loop tangent at home (the cold start).
        home_sign: orientation of the passive block at home ([`passive_sign`][]).
        orientation: home's singular directions a block that is not square is projected
            on for its orientation, () when there are none ([`orientation_basis`][]).
    """

    __slots__ = (
        "home_analysis",
        "home_sign",
        "orientation",
        "passive",
        "row_weights",
        "step_solver",
    )

    def __init__(self) -> None:
        self.row_weights: np.ndarray | None = None
        self.passive: PassiveStructure | None = None
        self.step_solver: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None
        self.home_analysis: PassiveAnalysis | None = None
        self.home_sign: int | None = None
        self.orientation: tuple[np.ndarray, np.ndarray] | tuple[()] | None = None


def row_weights(cl: ClosedLoopModel) -> np.ndarray:
    """(rows,) 1/scale on loop position rows, 1 elsewhere."""
    s = structure_of(cl)
    if s.row_weights is None:
        s.row_weights = cl.solver.row_weights(cl.scale)
    return s.row_weights


def weighted_jacobian(cl: ClosedLoopModel, q: np.ndarray) -> np.ndarray:
    """The constraint Jacobian at q with [`row_weights`][] applied."""
    return cl.solver.constraint_jacobian(q) * row_weights(cl)[:, None]


def idle_basis(cl: ClosedLoopModel, jacobian: np.ndarray) -> np.ndarray:
    """(nv, idle) orthonormal idle motions at a configuration whose constraint Jacobian
    (rows, nv, unweighted) is ``jacobian``: the null space of the weighted passive block
    beyond its generic rank (passive motions the motors do not fix), zero on the motors."""
    block = passive(cl)
    out = np.zeros((cl.nv, block.idle))
    if not out.size:
        return out
    Jp = (jacobian * row_weights(cl)[:, None])[:, block.passive_v]
    _, _, Vt = np.linalg.svd(Jp, full_matrices=True)
    out[block.passive_v] = Vt[block.rank :].T
    return out


def passive(cl: ClosedLoopModel) -> PassiveStructure:
    """Generic rank, idle freedoms and redundant rows of the passive block."""
    s = structure_of(cl)
    if s.passive is None:
        s.passive = _passive(cl)
    return s.passive


def step_solver(cl: ClosedLoopModel) -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
    """The passive block's solve used by the reduced Newton corrector."""
    s = structure_of(cl)
    if s.step_solver is None:
        s.step_solver = passive(cl).step_solver()
    return s.step_solver


def home_analysis(cl: ClosedLoopModel) -> PassiveAnalysis:
    """Conditioning and closed-loop tangent at home (the cold-start predictor)."""
    s = structure_of(cl)
    if s.home_analysis is None:
        s.home_analysis = analyse_passive(passive(cl), weighted_jacobian(cl, cl.q0), cl.nv)
    return s.home_analysis


def home_sign(cl: ClosedLoopModel) -> int:
    """Orientation of the passive block at home ([`passive_sign`][]; +1 for a block that is
    not square, by construction)."""
    s = structure_of(cl)
    if s.home_sign is None:
        s.home_sign = passive_sign(cl, weighted_jacobian(cl, cl.q0))
    return s.home_sign


def _same_spaces(cl: ClosedLoopModel, ut: np.ndarray, v: np.ndarray, largest: float) -> bool:
    """Whether the passive block keeps home's column space (``ut``'s rows) and row space
    (``v``'s columns) at three closed samples within _ORIENTATION_STEP of home (seeded);
    False when none closes."""
    structure = passive(cl)
    closed = 0
    for q in _closed_samples(cl, _ORIENTATION_STEP, 20261224):
        closed += 1
        Jp = weighted_jacobian(cl, q)[:, structure.passive_v]
        off_columns = Jp - ut.T @ (ut @ Jp)
        off_rows = Jp - (Jp @ v) @ v.T
        if max(np.abs(off_columns).max(), np.abs(off_rows).max()) > _SAME_SPACES * largest:
            return False
    return closed > 0


def _closed_samples(cl: ClosedLoopModel, spread: float, seed: int) -> Iterator[np.ndarray]:
    """The closed configurations of three seeded motor settings within ``spread`` [rad, or
    sizes] of home (clipped to the motors' bounds), closed from home; those that do not
    close are left out."""
    rng = np.random.default_rng(seed)
    lo, hi = cl.motors.bound_lower, cl.motors.bound_upper
    home = motor_values(cl, cl.q0)
    tol = ClosureTolerance.relative(1e-10, cl.scale)
    for _ in range(3):
        step = rng.uniform(-spread, spread, home.size) * cl.motors.units
        closed = cl.solver.solve(cl.q0, held(cl, np.clip(home + step, lo, hi)), tol, max_iter=50)
        if closed.converged:
            yield closed.q


def _passive(cl: ClosedLoopModel) -> PassiveStructure:
    motor_v = cl.motors.v
    passive_v = np.setdiff1d(np.arange(cl.nv), motor_v)
    rows = cl.solver.rows
    rank = passive_rank(weighted_jacobian(cl, cl.q0), passive_v)
    # The rank is lower semicontinuous: its maximum over nearby closed samples is
    # its value almost everywhere (home itself may be special).
    pattern = _structural_pattern(cl)
    covered = _within_pattern(weighted_jacobian(cl, cl.q0), pattern)
    for q in _closed_samples(cl, _GENERIC_STEP, 20260101):
        weighted = weighted_jacobian(cl, q)
        rank = max(rank, passive_rank(weighted, passive_v))
        covered = covered and _within_pattern(weighted, pattern)
    square = rows == passive_v.size == rank
    # The blocks come from the structure; the sampled Jacobians only confirm it.
    blocks = passive_blocks(pattern[:, passive_v]) if square and covered else ()
    return PassiveStructure(motor_v, passive_v, rows, rank, blocks)


def _structural_pattern(cl: ClosedLoopModel) -> np.ndarray:
    """(rows, nv) bool: the constraint Jacobian entries that can be nonzero: a loop row
    depends on the joints that move one anchor but not the other (a joint moving both
    moves the loop rigidly, which leaves its gap unchanged), a coupling row on its two
    joints."""
    pattern = np.zeros((cl.solver.rows, cl.nv), dtype=bool)
    moves = cl.model.sparsity_pattern_vector
    row = 0
    for c in cl.closures:
        a, b = np.asarray(moves[c.joint_a], bool), np.asarray(moves[c.joint_b], bool)
        pattern[row : row + c.rows] = a ^ b
        row += c.rows
    for k in cl.couplings:
        pattern[row, [k.follower_v, k.leader_v]] = True
        row += 1
    return pattern


def _within_pattern(jacobian: np.ndarray, pattern: np.ndarray) -> bool:
    """Whether a Jacobian has nothing but round-off outside a structural pattern."""
    outside = np.abs(jacobian[~pattern])
    return not outside.size or float(outside.max()) <= 1e-12 * float(np.abs(jacobian).max())
