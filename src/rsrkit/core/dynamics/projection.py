"""The per-step projection of a simulated state onto the closed loops, motors held.

After each integration step the simulation closes the loops with the motors at their
values and sets the passive velocities from the motors' through the closed-loop tangent
dv_p = -J_p^-1 J_m dv_m. Two paths give the same state to round-off:

- ``full``: the proximal closure solve (``LoopSolver.solve``) and
  [`analyse_passive`][]; any mechanism.
- ``light``: for a square passive block only, reduced Newton on the passive joints from
  the (nearly closed) state, one LU of the passive block per iterate, the last one
  reused for the velocity. It returns only what it has checked: loops closed within the
  projection tolerance after at most [`LIGHT_ITERATIONS`][] steps, each correction
  small ([`LIGHT_MAX_STEP`][]: the state was nearly closed) and the final LU well
  conditioned ([`LU_RCOND_FLOOR`][]). Otherwise the
  full path runs from the same state, and raises a ConvergenceError or
  SingularityError naming the time when it fails too.
"""

from __future__ import annotations

from dataclasses import dataclass

import eigenpy
import numpy as np
import pinocchio as pin

from ...errors import ConvergenceError, ParameterError, SingularityError
from ..model.closed_loop import ModelLike, closed_loop_of
from ..model.motors import motor_values
from ..solve import structure
from ..solve.closure import ClosureTolerance
from ..solve.conditioning import LU_RCOND_FLOOR, analyse_passive, lu_rcond

__all__ = [
    "FULL_ITERATIONS",
    "LIGHT_ITERATIONS",
    "LIGHT_MAX_STEP",
    "PROJECTION_PATHS",
    "ProjectedState",
    "StateProjection",
]

PROJECTION_PATHS = ("light", "full")
#: Newton steps the light path may take before it gives way to the full path (one is
#: enough from the ~1e-10 m drift of a 1 ms step).
LIGHT_ITERATIONS = 3
#: Iteration budget of the full path's closure solve.
FULL_ITERATIONS = 10
#: Largest correction of one light step, in radians and in units of the mechanism's size
#: for translations: beyond it the state was not nearly closed and the full path runs.
LIGHT_MAX_STEP = 1e-4


@dataclass(frozen=True, eq=False)
class ProjectedState:
    """A state closed by the projection.

    Attributes:
        q: closed configuration (nq), motors at their values.
        v: velocity (nv): the motors' unchanged, the passive joints' from the tangent.
        drift: largest loop gap [m], 6d-loop rotation or coupling error [rad] before.
        residual: the same after.
        iterations: Newton iterations done.
        path: ``light`` or ``full`` (the one that produced the state).
    """

    q: np.ndarray
    v: np.ndarray
    drift: float
    residual: float
    iterations: int
    path: str


class StateProjection:
    """Closes (q, v) onto the loops with the motors held (module docstring).

    Args:
        mechanism: the simulated mechanism or its closed-loop model (its solver's data is
            used: one per thread).
        tolerance: closure tolerance of the projection.
        accept: largest residual [m or rad] accepted when the full solve stops at its
            floating-point floor short of ``tolerance``.
        path: ``light`` (full path as fallback) or ``full`` only.

    Attributes:
        block: the passive structure of the mechanism.
        max_step: (passive,) the light path's largest correction per passive velocity
            coordinate ([`LIGHT_MAX_STEP`][] in radians or the mechanism's size).
        fallbacks: steps where the light path gave way to the full one.
    """

    def __init__(
        self, mechanism: ModelLike, tolerance: ClosureTolerance, accept: float, path: str = "light"
    ):
        cl = closed_loop_of(mechanism)
        if path not in PROJECTION_PATHS:
            raise ParameterError(
                f"projection path {path!r} is not one of {', '.join(PROJECTION_PATHS)}"
            )
        self.cl = cl
        self.tolerance = tolerance
        self.accept = accept
        block = self.block = structure.passive(cl)
        self.uses_light = path == "light" and block.square and block.passive_v.size > 0
        self._passive, self._motors = _columns(block.passive_v), _columns(block.motor_v)
        self._size = block.passive_v.size
        # one-dof motors keep their q entries exactly through a step with zero motor
        # velocity; continuous ones (cos, sin) are reset to the held values at every step
        self._continuous = bool(cl.motors.continuous.any())
        self._weights = structure.row_weights(cl)[:, None]
        # step limit per velocity coordinate: radians, or the mechanism's size
        self.max_step = LIGHT_MAX_STEP * cl.velocity_units[block.passive_v]
        self.fallbacks = 0

    def project(self, q: np.ndarray, v_motors: np.ndarray, time: float) -> ProjectedState:
        """Close the integrated state (q, motor velocities v_motors) reached at ``time`` [s]
        (named in errors): the light path when it applies and succeeds, else the full."""
        if self.uses_light:
            state = self.light(q, v_motors)
            if state is not None:
                return state
            self.fallbacks += 1
        return self.full(q, v_motors, time)

    def light(self, q: np.ndarray, v_motors: np.ndarray) -> ProjectedState | None:
        """The light path, or None where it cannot vouch for its answer."""
        cl, solver = self.cl, self.cl.solver
        passive, motors, w, size = self._passive, self._motors, self._weights, self._size
        length, angle = self.tolerance.length, self.tolerance.angle
        held = structure.held(cl, motor_values(cl, q)) if self._continuous else None
        if held is not None:
            q = np.array(q, dtype=float, copy=True)
            q[held.idx_q] = held.values
        e, c, J = solver.linearize(q)
        gap, rot = solver.errors(e, c)
        drift = max(gap, rot)
        dv = np.zeros(cl.nv)
        it = 0
        while True:
            block = J[:, passive] * w
            lu = eigenpy.PartialPivLU(block)
            if gap <= length and rot <= angle:
                break
            if it == LIGHT_ITERATIONS:
                return None
            it += 1
            r = np.concatenate((e, c)) if c.size else e
            step = np.asarray(lu.solve(w[:, 0] * r)).reshape(size)
            if not (np.abs(step) <= self.max_step).all():  # also catches NaN
                return None
            dv[passive] = -step
            q = pin.integrate(cl.model, q, dv)
            if held is not None:
                q[held.idx_q] = held.values
            e, c, J = solver.linearize(q)
            gap, rot = solver.errors(e, c)
        if not lu_rcond(lu, block) > LU_RCOND_FLOOR:
            return None
        v = np.zeros(cl.nv)
        v[motors] = v_motors
        v[passive] = -np.asarray(lu.solve((J[:, motors] * w) @ v_motors)).reshape(size)
        return ProjectedState(q, v, drift, max(gap, rot), it, "light")

    def full(self, q: np.ndarray, v_motors: np.ndarray, time: float) -> ProjectedState:
        """The proximal closure solve and the conditioned tangent (any mechanism)."""
        cl, solver = self.cl, self.cl.solver
        drift = solver.max_error(q)
        held = structure.held(cl, motor_values(cl, q))
        closed = solver.solve(q, held, self.tolerance, max_iter=FULL_ITERATIONS)
        weighted = closed.jacobian * self._weights
        analysis = analyse_passive(self.block, weighted, cl.nv)
        if not closed.converged and closed.residual > self.accept:
            # the cause, where it is one: near a singularity of the passive joints the
            # loops cannot be closed with the motors held (forward kinematics refuses
            # those motors too, by the same threshold)
            if analysis.rcond < cl.singular_rcond:
                raise SingularityError(
                    f"the passive joints of {cl.name} are singular at t = {time:.4f} s "
                    f"(reciprocal condition {analysis.rcond:.2g}, below the model's "
                    f"{cl.singular_rcond:.2g}): the motors no longer fix them and the loops "
                    f"cannot be closed there (residual {closed.residual:.3g}); the motor "
                    "path leads into a singular configuration",
                    analysis.rcond,
                    q=closed.q,
                )
            raise ConvergenceError(
                f"the projection of {cl.name} onto the closed loops failed at t = "
                f"{time:.4f} s (residual {closed.residual:.3g}, reciprocal condition of the "
                f"passive joints {analysis.rcond:.2g})",
                closed.residual,
                closed.iterations,
            )
        if not analysis.rcond > 0.0:
            raise SingularityError(
                f"the passive joints of {cl.name} are singular at t = {time:.4f} s (the "
                "motors no longer fix them: the simulation cannot go on)",
                analysis.rcond,
            )
        v = analysis.tangent @ v_motors
        return ProjectedState(closed.q, v, drift, closed.residual, closed.iterations, "full")


def _columns(index: np.ndarray) -> slice | np.ndarray:
    """A run of consecutive indices as a slice (a view, no copy), else the indices."""
    if index.size and np.array_equal(index, np.arange(index[0], index[0] + index.size)):
        return slice(int(index[0]), int(index[0]) + index.size)
    return index
