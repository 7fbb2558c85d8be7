"""Loop residuals and Jacobians, and the correctors that close the loops.

Two correctors, both Gauss-Newton on the loop and coupling residuals with a
backtracking line search, give the same step where the problem is square and regular:

- [`LoopSolver.solve`][]: Pinocchio's proximal (augmented-Lagrangian) solver. Each
  step factors [[-mu I, J], [J^T, M]] with ``pin.ConstraintCholeskyDecomposition`` for
  a metric M (rho on free joints, a weight 1e12 times larger on held ones, which are
  then reset to their values) and adds the coupling rows exactly by a Schur complement.
  The step is the minimum-norm one, so redundant loop rows (planar loops closed in 6d)
  and idle freedoms (a rod spinning between two ball joints) are handled without
  special cases. Any set of held joints, none included (closing the home pose).
- [`LoopSolver.solve_reduced`][]: the motors held exactly and the Newton step of the
  passive joints solved on the passive block of the Jacobian alone: one LU when that
  block is square and regular, a minimum-norm least-squares solve truncated at its
  generic rank otherwise. This is the fast path of forward kinematics.

Residual units: metres for loop gaps, radians for the rotation of 6d loops and the
errors of revolute couplings. ``ClosureTolerance`` scales the metre part by the
mechanism's size, so that one relative tolerance serves a 1 mm and a 10 m design.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import eigenpy
import numpy as np
import pinocchio as pin

from ..loops import JointCoupling, LoopClosure, constraint_datas, constraint_models, coupling_matrix

__all__ = [
    "STILL_POINT",
    "ClosureResult",
    "ClosureTolerance",
    "HeldJoints",
    "LoopSolver",
]


@dataclass(frozen=True)
class ClosureTolerance:
    """When a configuration counts as closed.

    Attributes:
        length: largest loop gap [m].
        angle: largest rotation error of a 6d loop, and coupling error [rad].
        scale: the mechanism's characteristic length [m]; position rows are divided by
            it in merit functions and least-squares steps.
    """

    length: float
    angle: float
    scale: float

    @classmethod
    def relative(cls, tol: float, scale: float) -> ClosureTolerance:
        """``tol`` relative to the size ``scale`` [m] (gaps) and in radians (angles)."""
        return cls(length=tol * scale, angle=tol, scale=scale)

    def tightened(self, factor: float, floor: float) -> ClosureTolerance:
        """The same tolerance times ``factor`` (0 < factor <= 1), not below ``floor``
        relative to the scale (the floating-point floor of the residuals)."""
        rel = max(self.angle * factor, floor)
        return ClosureTolerance(max(self.length * factor, floor * self.scale), rel, self.scale)


@dataclass(frozen=True)
class HeldJoints:
    """Joints held at fixed values during a closure solve (the motors).

    Attributes:
        idx_q, idx_v: their indices in q and v (int arrays; one-dof joints).
        values: the values they are held at [rad or m].
    """

    idx_q: np.ndarray
    idx_v: np.ndarray
    values: np.ndarray

    @classmethod
    def none(cls) -> HeldJoints:
        """No joint held (every joint free, e.g. to close the home configuration)."""
        empty = np.zeros(0, dtype=int)
        return cls(empty, empty, np.zeros(0))


@dataclass(frozen=True)
class ClosureResult:
    """Outcome of a closure solve.

    Attributes:
        q: configuration (nq) at the end of the solve.
        gap: largest loop gap at q [m].
        angle: largest 6d-loop rotation or coupling error at q [rad].
        iterations: Newton iterations done.
        converged: every gap and error within the tolerance of the solve.
        jacobian: d(loop and coupling residuals)/dv at ``q`` (rows: loops, then couplings).
    """

    q: np.ndarray
    gap: float
    angle: float
    iterations: int
    converged: bool
    jacobian: np.ndarray

    @property
    def residual(self) -> float:
        """Largest loop gap [m], 6d-loop rotation or coupling error [rad]."""
        return max(self.gap, self.angle)

    def closed_under(self, tol: ClosureTolerance) -> bool:
        """Whether q counts as closed under another tolerance."""
        return self.gap <= tol.length and self.angle <= tol.angle


#: A joint moves neither anchor point of a point loop when it moves anchor A's point by at
#: most this, relative to the mechanism's size, per unit of its velocity
#: (LoopSolver._current_step_jacobian).
STILL_POINT = 1e-9


class LoopSolver:
    """Residuals, Jacobians and the correctors of a model's loops and couplings.

    Holds Pinocchio's ``data`` and the constraint datas it works in: one solver per
    thread (``Mechanism.copy()`` gives an independent one).
    """

    #: Proximal solver: metric rho on free joints, weight on held joints, mu.
    RHO = 1e-3
    HELD_WEIGHT = 1e9
    MU = 1e-10
    #: Line search: sufficient decrease, and the smallest step fraction tried.
    ARMIJO = 1e-4
    MIN_STEP = 1e-3

    def __init__(
        self,
        model: pin.Model,
        closures: Sequence[LoopClosure],
        couplings: Sequence[JointCoupling] = (),
        data: pin.Data | None = None,
    ):
        self.model = model
        self.data = model.createData() if data is None else data
        self.closures = tuple(closures)
        self.couplings = tuple(couplings)
        self.constraint_models = constraint_models(model, self.closures)
        self.constraint_datas = constraint_datas(self.constraint_models)
        # Iterating a StdVec builds wrappers each time (5 us per item): keep plain lists
        # of the same C++ objects, and the extracted datas whose error fields stay live.
        self._pairs = list(zip(self.constraint_models, self.constraint_datas, strict=True))
        self._errors = [cd.extract() for cd in self.constraint_datas]
        # their error fields as numpy views on Pinocchio's memory, live across calc calls
        self._error_views = [e.constraint_position_error for e in self._errors]
        self.loop_rows = sum(c.rows for c in self.closures)
        self.rows = self.loop_rows + len(self.couplings)
        self.coupling_matrix = coupling_matrix(model.nv, self.couplings)
        self._follower_q = np.array([c.follower_q for c in self.couplings], dtype=int)
        self._leader_q = np.array([c.leader_q for c in self.couplings], dtype=int)
        self._multiplier = np.array([c.multiplier for c in self.couplings])
        self._offset = np.array([c.offset for c in self.couplings])
        # Row bookkeeping: which 3-row blocks are positions (gaps) and which rotations.
        kinds = []
        for c in self.closures:
            kinds += ["p"] if c.type == "3d" else ["p", "r"]
        self._block_is_position = np.array([k == "p" for k in kinds], dtype=bool)
        self._position_rows = np.repeat(self._block_is_position, 3)
        every = bool(self._block_is_position.all())
        # (position blocks, rotation blocks), or None when every block is a position
        self._split_blocks: tuple[np.ndarray, np.ndarray] | None = (
            None
            if every
            else (
                np.flatnonzero(self._block_is_position),
                np.flatnonzero(~self._block_is_position),
            )
        )
        # 6d loops: (first row, extracted data) for the exact Jacobian of their log6 error;
        # point loops: (first row, extracted data, the v columns that move anchor A but
        # not B) for the Newton step's Jacobian (_current_step_jacobian).
        self._frame_loops = []
        self._turning = []
        row = 0
        moves = model.sparsity_pattern_vector
        for c, e in zip(self.closures, self._errors, strict=True):
            if c.type == "6d":
                self._frame_loops.append((row, e))
            else:
                a, b = np.asarray(moves[c.joint_a]), np.asarray(moves[c.joint_b])
                cols = np.flatnonzero(a & ~b)
                if cols.size:
                    self._turning.append((row, e, cols))
            row += c.rows
        self._metrics: dict[bytes, np.ndarray] = {}
        self._kkt = (
            pin.ConstraintCholeskyDecomposition(
                model, self.data, self.constraint_models, self.constraint_datas
            )
            if self.closures
            else None
        )

    # -- residuals and Jacobians -------------------------------------------------------
    def fresh(self) -> LoopSolver:
        """The same constraint set over a workspace of its own (a new ``pin.Data``)."""
        return LoopSolver(self.model, self.closures, self.couplings, self.model.createData())

    def loop_residual(self, q: np.ndarray) -> np.ndarray:
        """Stacked loop errors at q (frame B seen from frame A), ``loop_rows`` entries."""
        pin.forwardKinematics(self.model, self.data, q)
        return self._loop_errors()

    def _loop_errors(self) -> np.ndarray:
        model, data = self.model, self.data
        for cm, cd in self._pairs:
            cm.calc(model, data, cd)
        if not self._errors:
            return np.zeros(0)
        return np.concatenate(self._error_views)

    def coupling_residual(self, q: np.ndarray) -> np.ndarray:
        """q_f - m q_l - offset for each coupling [rad or m]."""
        return q[self._follower_q] - self._multiplier * q[self._leader_q] - self._offset

    def loop_jacobian(self, q: np.ndarray) -> np.ndarray:
        """d(loop residual)/dv, shape (loop_rows, nv), in Pinocchio's tangent space."""
        pin.computeJointJacobians(self.model, self.data, q)
        self._loop_errors()
        return self._current_loop_jacobian()

    def constraint_jacobian(self, q: np.ndarray) -> np.ndarray:
        """Loop rows stacked over coupling rows: shape (rows, nv)."""
        return np.vstack([self.loop_jacobian(q), self.coupling_matrix])

    def _current_loop_jacobian(self) -> np.ndarray:
        if not self.closures:
            return np.zeros((0, self.model.nv))
        J = pin.getConstraintsJacobian(
            self.model, self.data, self.constraint_models, self.constraint_datas
        )
        # Pinocchio's frame-anchor Jacobian is the relative velocity of the two frames,
        # the derivative of log6(c1M^-1 c2M) only where the loop is closed; the exact one
        # is Jlog6(M) Ad(M^-1) J (checked against finite differences in the tests), which
        # keeps Newton quadratic from open starts.
        for row, e in self._frame_loops:
            M = e.c1Mc2
            J[row : row + 6] = pin.Jlog6(M) @ M.inverse().toActionMatrix() @ J[row : row + 6]
        return J

    def _current_jacobian(self) -> np.ndarray:
        """Constraint Jacobian from the joint Jacobians and loop data already in ``data``."""
        J = self._current_loop_jacobian()
        return np.concatenate((J, self.coupling_matrix)) if self.couplings else J

    def _current_step_jacobian(self, scale: float) -> np.ndarray:
        """The Newton step's Jacobian (as _current_jacobian, from ``data``; ``scale``: the
        mechanism's size [m]): in a point loop's rows, a joint that moves neither anchor
        point (by less than STILL_POINT x scale per unit of its velocity: a pin through the
        anchor, which the loop never sees) has a zero column. The exact derivative of the
        loop's error (frame B's origin seen from frame A) gives such a joint, when it turns
        frame A, the turn of the open gap, R_A^T (w x (p_B - p_A)), along which the
        minimum-norm step moved it (icube_pantograph's tool pin, idle: 6e-5 rad in one cold
        solve); now it stays where the solve started. Zero is that column where the loop is
        closed. The engine's too (fk_engine.hpp)."""
        J = self._current_jacobian()
        for row, e, cols in self._turning:
            twists = self.data.J[:, cols]
            moved = twists[:3] + np.cross(twists[3:].T, e.oMc1.translation).T
            still = cols[np.sqrt(np.einsum("ij,ij->j", moved, moved)) <= STILL_POINT * scale]
            J[row : row + 3, still] = 0.0
        return J

    def linearize(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(loop errors, coupling residuals, constraint Jacobian (rows, nv)) at q, from one
        pass of Pinocchio's joint Jacobians."""
        e, c = self._evaluate(q)
        return e, c, self._current_jacobian()

    def _evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Loop and coupling residuals at q, with the joint Jacobians left in ``data``."""
        pin.computeJointJacobians(self.model, self.data, q)
        return self._loop_errors(), self.coupling_residual(q)

    def errors(self, e: np.ndarray, c: np.ndarray) -> tuple[float, float]:
        """(largest loop gap [m], largest 6d rotation or coupling error [rad])."""
        gap = angle = 0.0
        if e.size:
            # the ufuncs' own reductions (the ndarray methods add a few us of wrappers);
            # the sqrt of the largest square is the largest norm, exactly
            b = e.reshape(-1, 3)
            squares = np.add.reduce(b * b, axis=1)
            if self._split_blocks is None:
                gap = math.sqrt(np.maximum.reduce(squares))
            else:
                position, rotation = self._split_blocks
                if position.size:
                    gap = math.sqrt(np.maximum.reduce(squares[position]))
                if rotation.size:
                    angle = math.sqrt(np.maximum.reduce(squares[rotation]))
        if c.size:
            angle = max(angle, float(np.maximum.reduce(np.abs(c))))
        return gap, angle

    def worst(self, e: np.ndarray, c: np.ndarray) -> float:
        """Largest loop gap [m], 6d rotation error or coupling error [rad]."""
        return max(self.errors(e, c))

    def max_error(self, q: np.ndarray) -> float:
        """[`worst`][] at q."""
        return self.worst(self.loop_residual(q), self.coupling_residual(q))

    def is_closed(self, e: np.ndarray, c: np.ndarray, tol: ClosureTolerance) -> bool:
        gap, angle = self.errors(e, c)
        return gap <= tol.length and angle <= tol.angle

    def row_weights(self, scale: float) -> np.ndarray:
        """(rows,) 1/scale on loop position rows, 1 on rotation and coupling rows."""
        w = np.ones(self.rows)
        w[: self.loop_rows][self._position_rows] = 1.0 / scale
        return w

    def _merit(self, e: np.ndarray, c: np.ndarray, scale: float) -> float:
        """Squared residual norm with the position rows in units of the mechanism size."""
        s = e / np.where(self._position_rows, scale, 1.0) if e.size else e
        return float(s @ s + c @ c)

    # -- the reduced Newton corrector ----------------------------------------------------
    def solve_reduced(
        self,
        q0: np.ndarray,
        held: HeldJoints,
        passive_v: np.ndarray,
        step_solver,
        tol: ClosureTolerance,
        max_iter: int = 30,
    ) -> ClosureResult:
        """Close the loops from q0 with the ``held`` joints exactly at their values.

        Args:
            q0: starting configuration (nq).
            held: joints that must not move (the motors).
            passive_v: v indices of every other joint.
            step_solver: ``step_solver(J_passive, r) -> dv_passive`` solving
                J_passive dv = r (the passive structure's LU or minimum-norm solve).
            tol: when the loops count as closed.
            max_iter: iteration budget.
        """
        model = self.model
        q = np.array(q0, dtype=float, copy=True)
        q[held.idx_q] = held.values
        scale = tol.scale
        # Position rows in units of the mechanism's size: the least-squares step of a
        # non-square block then weighs gaps and angles alike (a square step is unchanged).
        weight = self.row_weights(scale)[:, None]
        e, c = self._evaluate(q)
        merit = self._merit(e, c, scale)
        dv = np.zeros(model.nv)
        it = 0
        while not self.is_closed(e, c, tol) and it < max_iter:
            it += 1
            J = self._current_step_jacobian(scale)
            r = np.concatenate([e, c]) if c.size else e
            dv[passive_v] = -step_solver(weight * J[:, passive_v], weight[:, 0] * r)
            q_try, e_try, c_try, merit_try = self._line_search(q, dv, held, merit, scale)
            if not merit_try < merit and not self.is_closed(e_try, c_try, tol):
                break  # no progress: at the floating-point floor or stuck
            q, e, c, merit = q_try, e_try, c_try, merit_try
        return self._result(q, e, c, it, tol)

    # -- the proximal corrector ----------------------------------------------------------
    def solve(
        self,
        q0: np.ndarray,
        held: HeldJoints,
        tol: ClosureTolerance,
        max_iter: int = 50,
    ) -> ClosureResult:
        """Close the loops from q0 by Pinocchio's proximal solver, ``held`` joints kept.

        Args:
            q0: starting configuration (nq).
            held: joints that must not move (``HeldJoints.none()`` for none).
            tol: when the loops count as closed.
            max_iter: iteration budget.
        """
        model, data, kkt = self.model, self.data, self._kkt
        idx_q, values = held.idx_q, held.values
        q = np.array(q0, dtype=float, copy=True)
        q[idx_q] = values
        data.M = self._metric(held.idx_v)  # read by the decomposition, never overwritten
        nc, nv = self.loop_rows, model.nv
        ncpl = len(self.couplings)
        C = self.coupling_matrix
        # Column 0: the step; columns 1..: the coupling forces -C^T (Schur complement).
        rhs = np.zeros((nc + nv, 1 + ncpl))
        rhs[nc:, 1:] = -C.T
        mu = self.MU
        y = np.zeros(nc)
        scale = tol.scale
        e, c = self._evaluate(q)
        merit = self._merit(e, c, scale)
        it = 0
        while not self.is_closed(e, c, tol) and it < max_iter:
            it += 1
            if kkt is not None:
                kkt.compute(model, data, self.constraint_models, self.constraint_datas, mu)
                rhs[:nc, 0] = -e - mu * y
                z = _kkt_solve(kkt, rhs)
                step, forces = z[:, 0], z[:, 1:]
            else:  # couplings only: the metric alone is the KKT matrix
                step = np.zeros(nv)
                forces = rhs[:, 1:] / np.diag(data.M)[:, None]
            if ncpl:
                S = C @ forces[nc:, :]
                nu = np.asarray(eigenpy.PartialPivLU(S).solve(-c - C @ step[nc:]))
                step = step + forces @ nu.reshape(-1)
            # held joints moved by ~1e-12 of the step: the line search puts them back
            q, e, c, merit = self._line_search(q, step[nc:], held, merit, scale)
            y = step[:nc]
        return self._result(q, e, c, it, tol)

    def _line_search(self, q, dv, held: HeldJoints, merit: float, scale: float):
        """Backtracking on the merit from q along dv (Armijo, halving down to MIN_STEP),
        the held joints reset at every trial: (q, loop errors, couplings, merit)."""
        alpha = 1.0
        while True:
            q_try = pin.integrate(self.model, q, dv if alpha == 1.0 else alpha * dv)
            q_try[held.idx_q] = held.values
            e_try, c_try = self._evaluate(q_try)
            merit_try = self._merit(e_try, c_try, scale)
            if (
                merit_try < merit * (1.0 - self.ARMIJO * alpha)
                or merit_try == 0.0
                or alpha < self.MIN_STEP
            ):
                return q_try, e_try, c_try, merit_try
            alpha *= 0.5

    def _result(self, q, e, c, iterations: int, tol: ClosureTolerance) -> ClosureResult:
        gap, angle = self.errors(e, c)
        converged = gap <= tol.length and angle <= tol.angle
        return ClosureResult(q, gap, angle, iterations, converged, self._current_jacobian())

    def _metric(self, held_v: np.ndarray) -> np.ndarray:
        """diag(rho on free joints, HELD_WEIGHT on held ones), cached per held set."""
        key = held_v.tobytes()
        M = self._metrics.get(key)
        if M is None:
            diag = np.full(self.model.nv, self.RHO)
            diag[held_v] = self.HELD_WEIGHT
            M = self._metrics[key] = np.diag(diag)
        return M


def _kkt_solve(chol: pin.ConstraintCholeskyDecomposition, B: np.ndarray) -> np.ndarray:
    """K^-1 B on a ConstraintCholeskyDecomposition, with B's shape: the binding hands a
    one-column B back as a 1-d array (the proximal step of loops without couplings; one
    motor or one coupling in the simulation's responses), which column slicing would not
    take."""
    return np.asarray(chol.solve(B)).reshape(B.shape)
