"""Forward kinematics of many motor vectors in one call.

Two uses: a trajectory (``warm=True``: each row starts from the previous row's answer,
with its tangent and second-order predictor, exactly as a loop of single calls with
``q0=previous`` would), and independent samples (``warm=False``: each row starts like a
cold single call, from ``q0`` or home, or from the family's prediction; the rows are
spread over the native engine's threads, the GIL released). By default
(``warm=None``) the batch picks the faster start itself ([`choose_start`][]).

Every row is solved and re-checked like a single [`forward_kinematics`][] call, and a row
that fails is returned with ``converged=False`` and its reason instead of raising, so that
one bad row does not lose the others. A row of an independent batch without ``q0`` that
the native engine refuses after its whole solve (the continuation along the motor path included:
no convergence, another assembly mode, a joint limit, a branch change, a singularity) is
reported from the engine's last attempt; tests/test_batch_refusals.py checks on seeded
sweeps that the Python solver refuses every such row too. The other rows the engine
hands back (a failed re-check, a warm chain's failed row) go through the Python solver.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..._validate import brief, real_array
from ...errors import ParameterError, RsrkitError
from ...limits import LIMIT_TOLERANCE, MAX_MAGNITUDE
from ..frames import frame_id
from ..model.configuration import (
    check_configuration,
    check_frames,
    check_solution,
    check_tolerance,
)
from ..model.family import UNCLASSIFIED
from ..model.motors import motor_vector
from . import native
from .forward import (
    ForwardSolution,
    _cause_of,
    _positive_int,
    _problem_detail,
    _requested_mode,
    forward_kinematics,
    python_forward_kinematics,
)
from .options import DEFAULT_OPTIONS, FKOptions

if TYPE_CHECKING:
    from ..model.closed_loop import ClosedLoopModel


__all__ = ["PATH_STEP", "ForwardBatch", "choose_start", "forward_kinematics_batch"]

#: The largest motor step between consecutive rows [rad, or m per model scale] for which
#: the rows count as a path: a warm start then needs one or two Newton steps, fewer than a
#: cold start from home.
PATH_STEP = 0.05


@dataclass(frozen=True)
class ForwardBatch:
    """Forward kinematics of N motor vectors.

    Attributes:
        motors: (N, motors) the requested motor values [rad or m].
        q: (N, nq) closed configurations (for a failed row: the last iterate).
        residual: (N,) largest loop gap [m], 6d rotation or coupling error [rad].
        iterations: (N,) Newton iterations per row (continuation included).
        converged: (N,) every check passed.
        mode: (N,) index into ``modes`` of each row's assembly mode.
        modes: mode names (``modes[mode[i]]`` is row i's mode).
        within_limits: (N,) every one-dof joint within its URDF limits.
        rcond: (N,) reciprocal condition of the passive block.
        frames: names of the frames whose placements are returned.
        positions: (N, frames, 3) frame origins in the world [m].
        rotations: (N, frames, 3, 3) frame orientations in the world.
        reasons: why each failed row failed, by row index (empty when all converged).
        native_rows: rows the native engine solved (the others ran in Python).
        warm: whether the rows were chained (``True``) or solved independently.
    """

    motors: np.ndarray
    q: np.ndarray
    residual: np.ndarray
    iterations: np.ndarray
    converged: np.ndarray
    mode: np.ndarray
    modes: tuple[str, ...]
    within_limits: np.ndarray
    rcond: np.ndarray
    frames: tuple[str, ...]
    positions: np.ndarray
    rotations: np.ndarray
    reasons: dict[int, str]
    native_rows: int
    warm: bool = False

    def __len__(self) -> int:
        return int(self.q.shape[0])

    def placement(self, row: int, frame: str) -> pin.SE3:
        """World placement of ``frame`` at row ``row``."""
        k = self.frames.index(frame)
        return pin.SE3(self.rotations[row, k], self.positions[row, k])


def forward_kinematics_batch(
    cl: ClosedLoopModel,
    motor_rows: Sequence[Sequence[float]] | np.ndarray,
    options: FKOptions = DEFAULT_OPTIONS,
    *,
    warm: bool | None = None,
    threads: int | None = None,
) -> ForwardBatch:
    """Close the loops for each row of ``motor_rows``.

    Args:
        cl: the closed-loop model.
        motor_rows: (N, motors) motor values [rad or m], ``name_mot`` order.
        options: as in [`forward_kinematics`][]; ``q0`` starts the first row (warm) or
            every row (independent), default home (or the family's prediction);
            ``raise_on_failure`` is not used: a row that fails is reported, not raised.
        warm: chain the rows (a trajectory: row i starts from row i-1's answer, or from
            the last converged one) instead of solving them independently; None (the
            default) lets [`choose_start`][] pick.
        threads: worker threads of an independent batch (default: the CPU count; 1 runs
            in the calling thread). A warm chain is sequential.

    Returns:
        A [`ForwardBatch`][]; rows that fail carry ``converged=False`` and a reason.

    Raises:
        ParameterError: ``motor_rows`` is not an (N, motors) array of finite values within
            the motor limits (the message names the first bad row), or a bad option.
    """
    rows = _rows(cl, motor_rows)
    frames, q0 = options.frames, options.q0
    names = cl.end_effectors if frames is None else check_frames(cl, frames)
    workers = _threads(threads)
    _requested_mode(cl, options.mode)  # bad options raise here, not once per row
    relative = check_tolerance(cl, options.tol)
    _positive_int(options.max_iter, "max_iter")
    if isinstance(q0, ForwardSolution):
        check_solution(cl, q0)
    elif q0 is not None:
        q0 = check_configuration(cl, q0, "q0")
    if warm is None:
        warm = choose_start(cl, rows, options)
    # each row as a single call that reports its failure instead of raising
    single = options._replace(q0=None, frames=names, raise_on_failure=False)
    out = _Out(cl, rows.shape[0], len(names))
    engine = native.engine_of(cl)
    code = None if engine is None else engine.requested.get(options.mode)
    warm_rows = warm or q0 is not None
    warm_predict = (
        engine is not None
        and code is not None
        and native.warm_prediction(cl, engine, code, bool(options.predict))
    )
    if warm_rows and warm_predict is None:
        code = None  # the Python path compares its prediction with each warm start's
    if engine is None or code is None:
        state = q0
        for i, motors in enumerate(rows):
            sol = _python_row(cl, motors, state, single)
            out.put(i, sol)
            if warm and isinstance(sol, ForwardSolution) and sol.converged:
                state = sol
        return out.result(cl, engine, rows, names, native_rows=0, warm=warm)
    call = _Native(
        cl,
        engine,
        rows,
        [frame_id(cl.model, n) for n in names],
        code,
        relative,
        single,
        out,
        warm_prediction=bool(warm_predict),
    )
    if warm:
        solved = _warm_chain(call, q0)
    else:
        solved = _independent(call, q0, workers)
    return out.result(cl, engine, rows, names, native_rows=solved, warm=warm)


def choose_start(
    cl: ClosedLoopModel, rows: np.ndarray, options: FKOptions = DEFAULT_OPTIONS
) -> bool:
    """Whether a batch of ``rows`` ((N, motors) [rad or m]) is solved faster warm-chained.

    A model whose family predicts each row (``options.predict`` and no ``q0``) is solved
    independently: the prediction is closer than the previous row and needs no chain.
    Otherwise the rows are chained when they form a path, every motor moving at most
    [`PATH_STEP`][] (times the motor's unit scale) from one row to the next; scattered
    rows are solved independently, each from ``q0`` or home, over the cores.
    """
    if len(rows) < 2:
        return False
    predicts = cl.family.predict is not None or cl.family.predict_many is not None
    if options.q0 is None and options.predict and predicts:
        return False
    steps = np.abs(np.diff(rows, axis=0)) / cl.motors.units
    return bool(steps.max() <= PATH_STEP)


# -- pieces ---------------------------------------------------------------------------------
def _rows(cl: ClosedLoopModel, motor_rows: object) -> np.ndarray:
    m = len(cl.actuation.motors)
    try:
        rows = np.array(real_array(motor_rows), ndmin=2)
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(
            f"motor_rows must be an (N, {m}) array of motor values, got {brief(motor_rows)}"
        ) from None
    if rows.ndim != 2 or rows.shape[1] != m:
        raise ParameterError(
            f"motor_rows must have shape (N, {m}) for the motors "
            f"{', '.join(cl.actuation.motors)}; got shape {rows.shape}"
        )
    # motor_vector's rules, vectorised (finite, within MAX_MAGNITUDE and, respected, the
    # limits with their slack) as one interval per motor, which NaN is never inside;
    # motor_vector names the first bad row's problem.
    bound = MAX_MAGNITUDE * cl.motors.units
    low, high = -bound, bound
    if cl.respect_limits:
        limited, slack = cl.motors.limited, LIMIT_TOLERANCE * cl.motors.units
        low = np.where(limited, np.maximum(cl.motors.lower - slack, low), low)
        high = np.where(limited, np.minimum(cl.motors.upper + slack, high), high)
    bad = ~((rows >= low) & (rows <= high)).all(axis=1)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        try:
            motor_vector(cl, rows[i])
        except ParameterError as exc:  # the same error (a LimitError keeps its data)
            exc.args = (f"motor_rows[{i}]: {exc}", *exc.args[1:])
            raise exc from None
    return np.ascontiguousarray(rows)


def _threads(threads: object) -> int:
    if threads is None:
        return max(1, os.cpu_count() or 1)
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise ParameterError(f"threads must be a positive integer, got {threads!r}")
    return int(threads)


#: Engine statuses of a row whose whole native solve, its continuations included, ran
#: into one of forward.py's checks: an independent batch reports those from the engine's
#: last attempt.
_REFUSED = native.PROBLEMS

#: Those, and a failed re-check (7): a single call from the same start would repeat it.
_SOLVE_FAILED = (*_REFUSED, 7)


def _python_row(cl, motors, start, single: FKOptions, status: int = 0) -> ForwardSolution | str:
    """One row as a single call from ``start``: native first, then Python, unless the
    batch's engine already failed the same request (``status``, [`_SOLVE_FAILED`][]),
    when the Python solver runs (and reports the failure) alone; a named error becomes
    the row's reason."""
    solve = python_forward_kinematics if status in _SOLVE_FAILED else forward_kinematics
    try:
        return solve(cl, motors, single._replace(q0=start))
    except RsrkitError as exc:
        return f"{type(exc).__name__}: {exc}"


@dataclass
class _Native:
    """One batch's call arguments of the native engine."""

    cl: ClosedLoopModel
    engine: native.Engine
    rows: np.ndarray
    ids: list[int]
    code: int
    relative: float
    options: FKOptions
    out: _Out
    #: a warm-started row may start from the family's closed form (native.warm_prediction)
    warm_prediction: bool = False

    def run(
        self,
        start,
        guesses,
        warm: bool,
        first: int,
        last: int,
        predict: bool = False,
        threads: int = 1,
    ) -> tuple[int, _Chain | None]:
        """engine.solve_batch on rows [first, last) from ``start`` (a ForwardSolution, a
        configuration or None for home), independent rows over ``threads`` native threads:
        (the first row not solved, the last solved row's state when ``warm``, else None)."""
        start_q = tangent = step = correction = None
        sign = 0
        if isinstance(start, ForwardSolution):
            start_q, tangent, sign = start.q, start.tangent, start.sign
            step, correction = start.last_step, start.last_correction
        elif start is not None:
            start_q = start
        return self.engine.core.solve_batch(
            self.rows,
            start_q,
            tangent,
            sign,
            step,
            correction,
            guesses,
            predict,
            warm,
            self.code,
            self.relative * self.cl.scale,
            self.relative,
            self.options.max_iter,
            bool(self.options.check_singularity),
            self.ids,
            *self.out.native_buffers(),
            None,
            first,
            last,
            threads,
        )


def _warm_chain(call: _Native, q0) -> int:
    """Rows in order, each from the previous answer; rows the engine hands back are solved
    by single calls and the chain resumes after them."""
    cl, rows, out = call.cl, call.rows, call.out
    n, i, solved = rows.shape[0], 0, 0
    state = q0
    if not isinstance(q0, ForwardSolution) and n:
        # A chain's first row starts cold (home, the family's prediction or q0): one call.
        sol = _python_row(cl, rows[0], q0, call.options)
        out.put(0, sol)
        if isinstance(sol, ForwardSolution) and sol.converged:
            state = sol
        i = 1
    while i < n:
        stop, chain = call.run(state, None, True, i, n, predict=call.warm_prediction)
        out.native_done(i, stop)
        solved += stop - i
        if chain is not None:
            state = _chain_state(*chain, rows[stop - 1])
        if stop >= n:
            break
        sol = _python_row(cl, rows[stop], state, call.options, int(out.status[stop]))
        out.put(stop, sol)
        if isinstance(sol, ForwardSolution) and sol.converged:
            state = sol
        i = stop + 1
    return solved


#: The engine's state after a warm chain's last solved row: (q, tangent, sign, last step,
#: last correction).
_Chain = tuple[np.ndarray, np.ndarray, int, np.ndarray, np.ndarray]


def _chain_state(
    q: np.ndarray,
    tangent: np.ndarray,
    sign: int,
    step: np.ndarray,
    correction: np.ndarray,
    motors: np.ndarray,
) -> ForwardSolution:
    """What a warm start needs of the last row the engine solved."""
    return ForwardSolution(
        q=q,
        motors=motors,
        frames={},
        residual=0.0,
        iterations=0,
        converged=True,
        mode="",
        within_limits=True,
        rcond=1.0,
        tangent=tangent,
        sign=int(sign),
        last_step=step,
        last_correction=correction,
    )


def _independent(call: _Native, q0, workers: int) -> int:
    """Every row from the same start (or its own prediction), over ``workers`` native
    threads (each takes the next few rows as it finishes, so a slow row holds up one
    thread only); rows the engine hands back are solved by single calls."""
    cl, rows, out = call.cl, call.rows, call.out
    n = rows.shape[0]
    cold = q0 is None and bool(call.options.predict)
    seed = cold and call.engine.native_predictor  # the engine predicts each row itself
    guesses = _predictions(cl, rows) if cold and not seed else None
    predict = seed if q0 is None else call.warm_prediction
    call.run(q0, guesses, False, 0, n, predict=predict, threads=workers)
    done = out.status == 0
    out.converged[done] = True
    # From a given q0 the Python solver has one attempt more than the engine (the family's
    # closed-form prediction, forward.py), so only a cold row's refusal is the engine's.
    trusted = q0 is None
    for i in np.flatnonzero(~done):
        status = int(out.status[i])
        if trusted and status in _REFUSED:
            singular = bool(call.options.check_singularity)
            out.reasons[int(i)] = _refusal(cl, call.engine, out, int(i), status, singular)
        else:
            out.put(int(i), _python_row(cl, rows[i], q0, call.options, status))
    return int(done.sum())


def _refusal(
    cl: ClosedLoopModel, engine, out: _Out, i: int, status: int, check_singularity: bool
) -> str:
    """Why the engine refused row i (status in [`_REFUSED`][]), from its last attempt's
    iterate and checks, in forward.py's words (and its rule: a configuration outside a
    limit that is singular too counts as singular when the singularity check is on)."""
    checked = _REFUSED[status]
    q, rcond = out.q[i], float(out.rcond[i])
    facts = (q, float(out.residual[i]), int(out.iterations[i]), engine.modes[int(out.mode[i])])
    problem = _cause_of(cl, checked, rcond, check_singularity)
    if problem != checked:  # a limit missed at a singular configuration
        detail = (
            f"{_problem_detail(cl, 'singular', *facts, rcond)}, and the configuration found "
            f"misses a joint limit: {_problem_detail(cl, 'limits', *facts, rcond)}"
        )
    elif problem == "branch":  # the engine does not say which of forward.py's two
        detail = "left the start's branch (crossed a singularity, or jumped from its prediction)"
    else:
        detail = _problem_detail(cl, problem, *facts, rcond)
    return f"{problem}: {detail} (the last attempt of the native solve)"


def _predictions(cl: ClosedLoopModel, rows: np.ndarray) -> np.ndarray | None:
    """The family's cold predictions of every row ((N, nq)); None when it has none. A row
    whose prediction fails gets NaN, which makes the engine hand it back."""
    many = cl.family.predictions(rows, cl.nq)
    if many is None:
        return None
    return np.ascontiguousarray(many, dtype=float)


class _Out:
    """The output arrays, filled by the engine (native rows) or by single calls."""

    def __init__(self, cl: ClosedLoopModel, n: int, k: int):
        self.q = np.zeros((n, cl.nq))
        self.residual = np.full(n, np.nan)
        self.iterations = np.zeros(n, dtype=np.int32)
        self.status = np.full(n, -1, dtype=np.int32)
        self.mode = np.zeros(n, dtype=np.int32)
        self.within = np.zeros(n, dtype=bool)
        self.rcond = np.full(n, np.nan)
        self.positions = np.full((n, k, 3), np.nan)
        self.rotations = np.full((n, k, 3, 3), np.nan)
        self.converged = np.zeros(n, dtype=bool)
        self.names: dict[int, str] = {}  # mode names of rows solved by single calls
        self.reasons: dict[int, str] = {}

    def native_buffers(self) -> tuple[np.ndarray, ...]:
        return (
            self.q,
            self.residual,
            self.iterations,
            self.status,
            self.mode,
            self.within,
            self.rcond,
            self.positions,
            self.rotations,
        )

    def native_done(self, first: int, stop: int) -> None:
        self.converged[first:stop] = True

    def put(self, i: int, sol: ForwardSolution | str) -> None:
        """Row i from a single call (or the named error it raised)."""
        self.status[i] = -1
        if isinstance(sol, str):
            self.q[i] = np.nan
            self.converged[i] = False
            self.reasons[i] = sol
            self.names[i] = ""
            return
        self.q[i] = sol.q
        self.residual[i] = sol.residual
        self.iterations[i] = sol.iterations
        self.within[i] = sol.within_limits
        self.rcond[i] = sol.rcond
        self.converged[i] = sol.converged
        self.names[i] = sol.mode
        for f, placement in enumerate(sol.frames.values()):
            self.positions[i, f] = placement.translation
            self.rotations[i, f] = placement.rotation
        if not sol.converged:
            self.reasons[i] = sol.reason

    def result(
        self, cl: ClosedLoopModel, engine, rows, names, native_rows: int, warm: bool
    ) -> ForwardBatch:
        modes = (
            list(engine.modes) if engine is not None else [UNCLASSIFIED, *cl.family.assembly_modes]
        )
        for i, name in self.names.items():
            if name and name not in modes:
                modes.append(name)
            self.mode[i] = modes.index(name) if name else 0
        return ForwardBatch(
            motors=rows,
            q=self.q,
            residual=self.residual,
            iterations=self.iterations.astype(int),
            converged=self.converged,
            mode=self.mode.astype(int),
            modes=tuple(modes),
            within_limits=self.within,
            rcond=self.rcond,
            frames=tuple(names),
            positions=self.positions,
            rotations=self.rotations,
            reasons=dict(sorted(self.reasons.items())),
            native_rows=native_rows,
            warm=warm,
        )
