"""Loop closures on Pinocchio 4.1's constraint API, and the proximal closure solver.

This is the one module that talks to Pinocchio's constraint classes; the rest of
rsrkit sees :class:`LoopClosure`, :class:`JointCoupling` and :class:`LoopSolver`.

Pinocchio 4.1 quirks absorbed here (DESIGN.md section 3):
- constraint models are wrapped in ``pin.ConstraintModel`` and passed as
  ``pin.StdVec_ConstraintModel`` / ``StdVec_ConstraintData`` (a plain list given to
  ``ConstraintCholeskyDecomposition.compute`` aborts the interpreter);
- the residual of a loop is ``constraint_position_error`` of the extracted data (frame
  B seen from frame A: 3 rows for a point anchor, 6 for a frame anchor) after
  ``calc``, and ``jacobian`` is + d residual / dq;
- mimic joints cannot be used with constraints, so couplings are linear joint-space
  rows handled here (:class:`JointCoupling`), with the model loaded ``mimic=False``.

The solver is the proximal (augmented-Lagrangian) iteration of Carpentier et al.
(RSS 2021) used by Pinocchio for inverse geometry: at each step
``ConstraintCholeskyDecomposition`` factors [[-mu I, J], [J^T, M]] with a metric M
(rho on free joints, a weight 1e12 times larger on held joints, which then absorb a
negligible part of each step and are reset to their values) and solves for the step
and the multipliers. Coupling rows are enforced exactly through a Schur complement on
the same factorisation: one solve with a few extra right-hand sides and a small dense
system.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import eigenpy
import numpy as np
import pinocchio as pin

from ...errors import ModelFormatError

#: Loop type -> Pinocchio 4.1 constraint class.
CONSTRAINT_CLASSES = {
    "3d": pin.PointAnchorConstraintModel,
    "6d": pin.FrameAnchorConstraintModel,
}
ROWS = {"3d": 3, "6d": 6}


@dataclass(frozen=True)
class LoopClosure:
    """One loop: frame B (on one branch) brought onto frame A (on the other).

    Attributes:
        frame_a, frame_b: frame names in the model.
        type: "3d" (the frame origins coincide: a spherical joint) or "6d" (the frames
            coincide: a rigid weld).
        joint_a, joint_b: parent joint ids of the frames.
        placement_a, placement_b: frame placements in their parent joint frames.
    """

    frame_a: str
    frame_b: str
    type: str
    joint_a: int
    joint_b: int
    placement_a: pin.SE3
    placement_b: pin.SE3

    @property
    def rows(self) -> int:
        """Number of scalar constraint equations (3 or 6)."""
        return ROWS[self.type]

    @property
    def name(self) -> str:
        return f"{self.frame_a}-{self.frame_b}"


@dataclass(frozen=True)
class JointCoupling:
    """A linear joint-space constraint q_follower = multiplier q_leader + offset.

    This is what a URDF ``<mimic>`` tag means; rsrkit keeps it as a constraint row
    rather than a Pinocchio mimic joint (unusable with constraints in 4.1).
    """

    follower: str
    leader: str
    multiplier: float
    offset: float
    follower_q: int
    follower_v: int
    leader_q: int
    leader_v: int

    def residual(self, q: np.ndarray) -> float:
        """q_f - m q_l - offset [rad or m]."""
        return float(q[self.follower_q] - self.multiplier * q[self.leader_q] - self.offset)


def make_loop_closures(
    model: pin.Model, pairs: Sequence[tuple[str, str]], types: Sequence[str], source: str
) -> tuple[LoopClosure, ...]:
    """LoopClosure objects for frame-name pairs; a missing frame raises ModelFormatError."""
    out = []
    for (a, b), kind in zip(pairs, types, strict=True):
        if kind not in CONSTRAINT_CLASSES:
            raise ModelFormatError(
                f"{source}: loop {a}-{b} has type {kind!r}; valid: {', '.join(CONSTRAINT_CLASSES)}"
            )
        for name in (a, b):
            if not model.existFrame(name):
                raise ModelFormatError(
                    f"{source}: loop frame {name!r} does not exist in the URDF; frames with "
                    f"'closedloop' in their name: {_similar_frames(model)}"
                )
        fa = model.frames[model.getFrameId(a)]
        fb = model.frames[model.getFrameId(b)]
        if fa.parentJoint == fb.parentJoint:
            raise ModelFormatError(
                f"{source}: loop {a}-{b} joins two frames of the same body (joint "
                f"{model.names[fa.parentJoint]!r}); a loop must join two branches"
            )
        out.append(
            LoopClosure(
                a, b, kind, fa.parentJoint, fb.parentJoint, fa.placement.copy(), fb.placement.copy()
            )
        )
    return tuple(out)


def _similar_frames(model: pin.Model) -> list[str]:
    names = sorted({f.name for f in model.frames if "closedloop" in f.name})
    return names or ["(none)"]


def constraint_models(
    model: pin.Model, closures: Sequence[LoopClosure]
) -> pin.StdVec_ConstraintModel:
    """The Pinocchio 4.1 constraint models of the loops (point or frame anchors)."""
    models = pin.StdVec_ConstraintModel()
    for c in closures:
        cls = CONSTRAINT_CLASSES[c.type]
        cm = pin.ConstraintModel(cls(model, c.joint_a, c.placement_a, c.joint_b, c.placement_b))
        models.append(cm)
    return models


@dataclass(frozen=True)
class HeldJoints:
    """One-dof joints held at fixed values during a closure solve (the motors).

    Attributes:
        idx_q, idx_v: their indices in q and v (int arrays).
        values: the values they are held at [rad or m].
    """

    idx_q: np.ndarray
    idx_v: np.ndarray
    values: np.ndarray

    @classmethod
    def from_triples(cls, held: Sequence[tuple[int, int, float]]) -> HeldJoints:
        """From (idx_q, idx_v, value) triples."""
        return cls(
            np.array([h[0] for h in held], dtype=int),
            np.array([h[1] for h in held], dtype=int),
            np.array([h[2] for h in held], dtype=float),
        )


@dataclass(frozen=True)
class ClosureResult:
    """Outcome of a closure solve.

    Attributes:
        q: configuration (nq) at the end of the solve.
        residual: largest loop error (distance between the frame origins [m]; for 6d
            loops also the rotation angle between the frames [rad]) or coupling error.
        iterations: Newton (proximal) iterations done.
        converged: residual <= the requested tolerance.
        jacobian: d(loop and coupling residuals)/dq at ``q`` (rows: loops then couplings).
    """

    q: np.ndarray
    residual: float
    iterations: int
    converged: bool
    jacobian: np.ndarray


class LoopSolver:
    """Residuals, Jacobians and the proximal solve of a model's loops and couplings.

    Holds Pinocchio's data and constraint workspaces for one model; not thread-safe.
    """

    #: Metric rho on free joints, weight on held joints, proximal parameter (module doc).
    #: At a weight ratio of 1e12 a held joint absorbs ~1e-12 of a step (then reset): the
    #: iteration stays quadratic down to the floating-point floor.
    RHO = 1e-3
    HELD_WEIGHT = 1e9
    MU = 1e-10

    def __init__(
        self,
        model: pin.Model,
        closures: Sequence[LoopClosure],
        couplings: Sequence[JointCoupling] = (),
    ):
        self.model = model
        self.data = model.createData()
        self.closures = tuple(closures)
        self.couplings = tuple(couplings)
        self.constraint_models = constraint_models(model, self.closures)
        self.constraint_datas = pin.StdVec_ConstraintData()
        for cm in self.constraint_models:
            self.constraint_datas.append(cm.createData())
        # Iterating a StdVec creates wrappers each time (5 us per item): keep plain lists
        # of the same C++ objects, and the extracted data whose error fields stay live.
        self._pairs = list(zip(self.constraint_models, self.constraint_datas, strict=True))
        self._errors = [cd.extract() for cd in self.constraint_datas]
        self.loop_rows = sum(c.rows for c in self.closures)
        self._metrics: dict[bytes, np.ndarray] = {}
        self._kkt = (
            pin.ConstraintCholeskyDecomposition(
                model, self.data, self.constraint_models, self.constraint_datas
            )
            if self.closures
            else None
        )
        nv = model.nv
        self.coupling_matrix = np.zeros((len(self.couplings), nv))
        for k, c in enumerate(self.couplings):
            self.coupling_matrix[k, c.follower_v] += 1.0
            self.coupling_matrix[k, c.leader_v] -= c.multiplier
        self._follower_q = np.array([c.follower_q for c in self.couplings], dtype=int)
        self._leader_q = np.array([c.leader_q for c in self.couplings], dtype=int)
        self._multiplier = np.array([c.multiplier for c in self.couplings])
        self._offset = np.array([c.offset for c in self.couplings])

    # -- residuals and Jacobians -------------------------------------------------------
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
        return np.concatenate([e.constraint_position_error for e in self._errors])

    def coupling_residual(self, q: np.ndarray) -> np.ndarray:
        """q_f - m q_l - offset for each coupling."""
        return q[self._follower_q] - self._multiplier * q[self._leader_q] - self._offset

    def loop_jacobian(self, q: np.ndarray) -> np.ndarray:
        """d(loop residual)/dq, shape (loop_rows, nv), with dq in Pinocchio's tangent space."""
        pin.computeJointJacobians(self.model, self.data, q)
        self._loop_errors()
        if not self.closures:
            return np.zeros((0, self.model.nv))
        return pin.getConstraintsJacobian(
            self.model, self.data, self.constraint_models, self.constraint_datas
        )

    def constraint_jacobian(self, q: np.ndarray) -> np.ndarray:
        """Loop rows stacked over coupling rows: shape (loop_rows + couplings, nv)."""
        return np.vstack([self.loop_jacobian(q), self.coupling_matrix])

    def max_error(self, q: np.ndarray) -> float:
        """Largest loop error (gap [m], or rotation [rad] of a 6d loop) or coupling error."""
        return _worst(self.loop_residual(q), self.coupling_residual(q))

    # -- the solve ------------------------------------------------------------------
    def solve(
        self,
        q0: np.ndarray,
        held: HeldJoints | Sequence[tuple[int, int, float]] = (),
        tol: float = 1e-12,
        max_iter: int = 50,
    ) -> ClosureResult:
        """Close the loops from q0, keeping ``held`` joints at their values.

        Args:
            q0: starting configuration (nq).
            held: joints that must not move (motors): a HeldJoints, or
                (idx_q, idx_v, value) triples of one-dof joints.
            tol: largest accepted loop/coupling error [m, rad].
            max_iter: iteration budget.

        Returns:
            The configuration reached; ``converged`` says whether ``tol`` was met.
        """
        model, data, kkt = self.model, self.data, self._kkt
        held = held if isinstance(held, HeldJoints) else HeldJoints.from_triples(held)
        idx_q, values = held.idx_q, held.values
        q = np.array(q0, dtype=float, copy=True)
        q[idx_q] = values
        data.M = self._metric(held.idx_v)  # read by the decomposition, never overwritten
        nc, nv = self.loop_rows, model.nv
        ncpl = len(self.couplings)
        C = self.coupling_matrix
        # Column 0: the step; columns 1..: the coupling forces -C^T (Schur complement).
        rhs = np.zeros((nc + nv, 1 + ncpl)) if ncpl else np.zeros(nc + nv)
        if ncpl:
            rhs[nc:, 1:] = -C.T
        mu = self.MU
        y = np.zeros(nc)
        e, c = self._residuals_with_jacobians(q)
        merit = float(e @ e + c @ c)
        tol2 = tol * tol
        it = 0
        while True:
            # ||(e, c)|| <= tol implies every loop gap and coupling error is; the exact
            # largest one is only needed for the report (and when the norm is not enough).
            if merit <= tol2 or it >= max_iter or (merit <= 9.0 * tol2 and _worst(e, c) <= tol):
                worst = _worst(e, c)
                return ClosureResult(q, worst, it, worst <= tol, self._current_jacobian())
            it += 1
            if kkt is not None:
                kkt.compute(model, data, self.constraint_models, self.constraint_datas, mu)
                if ncpl:
                    rhs[:nc, 0] = -e - mu * y
                    z = kkt.solve(rhs).reshape(nc + nv, 1 + ncpl)
                    step, forces = z[:, 0], z[:, 1:]
                else:
                    rhs[:nc] = -e - mu * y
                    step = kkt.solve(rhs)
            else:  # couplings only: the metric alone is the KKT matrix
                step = np.zeros(nv)
                forces = rhs[:, 1:] / np.diag(data.M)[:, None]
            if ncpl:
                # eigenpy returns a 1 x 1 system's solution as a (1, 1) matrix: flatten it.
                nu = eigenpy.PartialPivLU(C @ forces[nc:, :]).solve(-c - C @ step[nc:])
                step = step + forces @ nu.reshape(-1)
            dq = step[nc:]
            alpha = 1.0
            while True:
                q_try = pin.integrate(model, q, dq if alpha == 1.0 else alpha * dq)
                q_try[idx_q] = values  # held joints moved by ~1e-12 of the step: back
                e_try, c_try = self._residuals_with_jacobians(q_try)
                merit_try = float(e_try @ e_try + c_try @ c_try)
                if merit_try < merit * (1.0 - 1e-4 * alpha) or alpha < 1e-3 or merit_try == 0.0:
                    break
                alpha *= 0.5
            q, e, c, merit = q_try, e_try, c_try, merit_try
            y = step[:nc]

    def _metric(self, held_v: np.ndarray) -> np.ndarray:
        """diag(rho on free joints, HELD_WEIGHT on held ones), cached per held set."""
        key = held_v.tobytes()
        M = self._metrics.get(key)
        if M is None:
            diag = np.full(self.model.nv, self.RHO)
            diag[held_v] = self.HELD_WEIGHT
            M = self._metrics[key] = np.diag(diag)
        return M

    def _current_jacobian(self) -> np.ndarray:
        """Constraint Jacobian from the joint Jacobians and loop data already in ``data``."""
        if not self.closures:
            return self.coupling_matrix.copy()
        J = pin.getConstraintsJacobian(
            self.model, self.data, self.constraint_models, self.constraint_datas
        )
        return np.vstack([J, self.coupling_matrix]) if self.couplings else J

    def _residuals_with_jacobians(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Loop and coupling residuals at q, with the joint Jacobians left in data."""
        pin.computeJointJacobians(self.model, self.data, q)
        return self._loop_errors(), self.coupling_residual(q)


def _worst(e: np.ndarray, c: np.ndarray) -> float:
    """Largest loop error (Euclidean norm of each 3-row block: the gap of a 3d loop, or
    the position and the rotation error of a 6d loop) or coupling error."""
    m = float(np.sqrt((e.reshape(-1, 3) ** 2).sum(axis=1).max())) if e.size else 0.0
    if c.size:
        m = max(m, float(np.abs(c).max()))
    return m
