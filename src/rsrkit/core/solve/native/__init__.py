"""Forward kinematics at C++ speed: the compiled happy path, with Python as the reference.

The extension ``_fk_engine`` (``fk_engine.hpp``, built at install time by the repository's
``CMakeLists.txt``) runs one whole forward-kinematics call of
[`rsrkit.core.solve.forward.forward_kinematics`][] when nothing unusual happens: the
prediction, the reduced Newton corrector, the checks (mode, limits, branch, singularity),
the continuation along the motor path when the first solve fails them, the polish, the
re-check from scratch, the conditioning and tangent, and the frame placements. A call
that fails hands back its failed attempts, which the Python path words into the error it
would raise (``forward.py``'s ``_failure``); on anything else (bad input, a failure of a
path the engine does not follow) it hands the call back and the Python solver runs
exactly as it would have, so results and errors are the Python ones.
``tests/test_native.py`` checks that both give the same answers.

The engine lives with the closed-loop model (one per
[`ClosedLoopModel`][], kept while it lives; ``Mechanism.copy()``
gives a model over a new workspace, hence a new engine); single calls share its
workspace under a lock, batches get their own, and solves release the GIL.
``RSRKIT_NATIVE=0`` turns it off; when it cannot be loaded, rsrkit says so once on stderr
(the command line after a command that succeeded, [`held_notice`][]) and runs the Python
path ([`native_status`][]).
"""

from __future__ import annotations

import contextlib
import enum
import importlib
import os
import sys
import weakref
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio  # noqa: F401  (first: loads libpinocchio_default, which the extension links)

from ...._native import NativeSwitch, header_abi, load_extension
from ...._validate import real_array
from ....errors import ParameterError
from ....limits import LIMIT_TOLERANCE, MAX_MAGNITUDE, MAX_SOLVER_ITERATIONS
from ...frames import frame_id
from ...model.closed_loop import ClosedLoopModel
from ...model.configuration import check_configuration, check_frames, check_tolerance
from ...model.family import ModePairs
from ...model.motors import motor_vector
from .. import structure
from ..options import FKOptions

if TYPE_CHECKING:
    from ..forward import ForwardSolution

__all__ = [
    "ABI",
    "PROBLEMS",
    "Engine",
    "ModePairs",
    "available",
    "closed_form_mode",
    "engine_of",
    "held_notice",
    "native_status",
    "python_only",
    "solve",
    "warm_prediction",
]

_HERE = Path(__file__).resolve().parent
#: Calling convention of the extension this Python code expects (engine_abi.hpp's number).
ABI = header_abi(_HERE / "engine_abi.hpp", "RSRKIT_FK_ENGINE_ABI")
_FLOAT64 = np.dtype(np.float64)
_REQUESTED = {None: -1}  # see _requested
#: Engine statuses (fk_engine.hpp's Status) of a call that ran into one of forward.py's
#: checks, each named as forward.py names the problem.
PROBLEMS = {2: "converge", 3: "mode", 4: "limits", 5: "branch", 6: "singular"}


def _load(
    environ: dict[str, str] | os._Environ = os.environ,
    importer: Callable[[str], Any] = importlib.import_module,
) -> tuple[Any, str]:
    """(extension module or None, one-line status)."""
    module, why = load_extension(f"{__name__}._fk_engine", _HERE, ABI, environ, importer)
    if module is None:
        return None, why
    return module, f"native C++ forward kinematics (pinocchio {module.PINOCCHIO_VERSION})"


_switch = NativeSwitch(*_load())
_told = False
_held: list[str] | None = None  # held_notice's list while one is open


def available() -> bool:
    """Whether the native engine is loaded and enabled."""
    return _switch.available()


def native_status() -> str:
    """One line: which forward-kinematics path runs, and why."""
    return _switch.line("pure-Python forward kinematics", "native engine disabled (python_only)")


def _tell_once() -> None:
    global _told
    if not _told and _switch.module is None and not _switch.status.startswith("disabled"):
        _told = True
        line = f"rsrkit: {native_status()}"
        if _held is not None:
            _held.append(line)
        else:
            print(line, file=sys.stderr)


@contextlib.contextmanager
def held_notice() -> Iterator[list[str]]:
    """Inside the block the once-per-process notice that the engine is not there is kept in
    the list yielded instead of printed: the command line prints it when the command
    succeeds, so that an error stays one line."""
    global _held
    before, _held = _held, []
    try:
        yield _held
    finally:
        _held = before


def python_only() -> contextlib.AbstractContextManager[None]:
    """Run forward kinematics on the pure-Python path inside the block (tests, benchmarks;
    for the whole process: other threads too)."""
    return _switch.python_only()


# -- the engine of a mechanism ------------------------------------------------------------
@dataclass(frozen=True)
class Engine:
    """The compiled engine of one model (``core``) and what the Python side needs around
    it ([`engine_of`][])."""

    core: Any
    motors: int
    nq: int
    nv: int
    modes: tuple[str, ...]  # mode code -> name (0: unclassified)
    requested: dict  # requested mode name or None -> code
    default_frames: tuple[str, ...]
    default_ids: list[int]
    native_predictor: bool  # the family's prediction runs in the engine
    idle: int
    frame_ids: dict  # frames tuple -> (names, ids) (checked names)
    result: tuple  # (ForwardSolution, ()): the class of answers and its extra fields


class _Unbuilt(enum.Enum):
    """The marker of a model whose engine is not built yet (None: it has none)."""

    UNBUILT = enum.auto()


_UNBUILT = _Unbuilt.UNBUILT
_ENGINES: weakref.WeakKeyDictionary[ClosedLoopModel, Engine | None] = weakref.WeakKeyDictionary()
# The model of the last solve() and its engine, the model held weakly. A trajectory's calls
# find their engine here in ~0.05 us, where the WeakKeyDictionary takes ~0.2 us (it makes
# and hashes a weak reference per call); one tuple, replaced whole (threads read either).
_LAST: tuple[Callable[[], object], Engine | None] = (lambda: None, None)


def engine_of(cl: ClosedLoopModel | Any) -> Engine | None:
    """The model's engine (built on first use, kept as long as the model lives), or None
    when the native path is off or the model has a mode classifier the engine cannot
    express. ``cl``: a ClosedLoopModel, or a mechanism (its ``closed_loop``)."""
    if not available():
        _tell_once()
        return None
    cl = getattr(cl, "closed_loop", cl)
    engine = _ENGINES.get(cl, _UNBUILT)
    if engine is _UNBUILT:
        engine = _ENGINES[cl] = _build(cl)
    return engine


def _spec(cl: ClosedLoopModel | Any) -> Any:
    """Everything the engine holds fixed for one model: an ``EngineSpec``
    (fk_engine.hpp's Spec, typed field by field)."""
    cl = getattr(cl, "closed_loop", cl)
    family = cl.family
    pairs = family.mode_pairs
    passive = structure.passive(cl)
    m = cl.motors
    lo, hi, limited = m.lower, m.upper, m.limited
    turns = cl.full_turns
    limits = cl.joint_limits
    return _switch.module.EngineSpec(
        loops=[
            (
                c.joint_a,
                c.placement_a.homogeneous,
                c.joint_b,
                c.placement_b.homogeneous,
                c.rows == 6,
            )
            for c in cl.closures
        ],
        couplings=[
            (c.follower_q, c.follower_v, c.leader_q, c.leader_v, c.multiplier, c.offset)
            for c in cl.couplings
        ],
        motor_q=[int(i) for i in m.q],
        motor_v=[int(i) for i in m.v],
        motor_continuous=[bool(c) for c in m.continuous],
        motor_units=np.asarray(m.units, dtype=float),
        motor_lo=np.where(limited, lo, -np.inf),
        motor_hi=np.where(limited, hi, np.inf),
        motor_limited=[bool(x) and cl.respect_limits for x in limited],
        motor_bound=MAX_MAGNITUDE * np.asarray(m.units, dtype=float),
        limit_slack=float(LIMIT_TOLERANCE),
        passive_v=[int(i) for i in passive.passive_v],
        blocks=[([int(i) for i in r], [int(j) for j in c]) for r, c in passive.blocks],
        square=bool(passive.square),
        rank=int(passive.rank),
        scale=float(cl.scale),
        wrap_q=[int(i) for i in turns.q],
        wrap_v=[int(i) for i in turns.v],
        wrap_lo=np.asarray(turns.lower, dtype=float),
        singular_rcond=float(cl.singular_rcond),
        limit_q=[int(i) for i in limits.q],
        limit_lo=np.asarray(limits.lower, dtype=float),
        limit_hi=np.asarray(limits.upper, dtype=float),
        respect_limits=bool(cl.respect_limits),
        velocity_units=np.asarray(cl.velocity_units, dtype=float),
        has_mode_test=pairs is not None,
        mode_a=[] if pairs is None else [int(i) for i in pairs.first],
        mode_b=[] if pairs is None else [int(i) for i in pairs.second],
        mode_cos=1.0 if pairs is None else float(np.cos(pairs.tolerance)),
        branch_sign=family.designed_mode is None,
        q_home=np.asarray(cl.q0, dtype=float),
        home_tangent=np.ascontiguousarray(structure.home_analysis(cl).tangent),
        home_sign=int(structure.home_sign(cl)),
        **_orientation(cl),
        predictor=family.native_predictor,
    )


def _orientation(cl: ClosedLoopModel) -> dict[str, np.ndarray]:
    """EngineSpec's orientation_ut and orientation_v: structure.orientation_basis, or empty
    matrices (0 x rows, passive x 0) without one."""
    basis = structure.orientation_basis(cl)
    if basis is None:
        passive_count = structure.passive(cl).passive_v.size
        basis = np.zeros((0, cl.solver.rows)), np.zeros((passive_count, 0))
    return {"orientation_ut": basis[0], "orientation_v": basis[1]}


def _build(cl: ClosedLoopModel) -> Engine | None:
    family = cl.family
    pairs = family.mode_pairs
    if family.designed_mode is not None and pairs is None:
        return None  # a classifier that is not given as data
    passive = structure.passive(cl)
    if passive.passive_v.size == 0 or cl.solver.rows == 0:
        return None
    unclassified = family.assembly_mode(cl.q0) if pairs is None else "unclassified"
    if pairs is None:
        modes: tuple[str, ...] = (unclassified,)
        requested = {None: -1, "any": 0}
    else:
        modes = (unclassified, pairs.inside, pairs.outside)  # code 0: never returned
        requested = {None: 1, "any": 0, pairs.inside: 1, pairs.outside: 2}
        if family.designed_mode not in (pairs.inside, pairs.outside):
            return None  # the designed mode is not one the test names
        requested[None] = 1 if family.designed_mode == pairs.inside else 2
    names = tuple(cl.end_effectors)
    ids = [frame_id(cl.model, n) for n in names]
    core = _switch.module.Engine(cl.model, _spec(cl), modes, int(passive.idle), names, ids)
    return Engine(
        core=core,
        motors=len(cl.actuation.motors),
        nq=cl.nq,
        nv=cl.nv,
        modes=modes,
        requested=requested,
        default_frames=names,
        default_ids=ids,
        native_predictor=family.native_predictor is not None,
        idle=int(passive.idle),
        frame_ids={},
        result=(_forward_module().ForwardSolution, ()),
    )


# -- one call -----------------------------------------------------------------------------
def _frames(cl: ClosedLoopModel, engine: Engine, frames) -> tuple[tuple[str, ...], list[int]]:
    key = frames if isinstance(frames, (tuple, str)) else tuple(frames)
    ids = engine.frame_ids.get(key)
    if ids is None:
        names = tuple(check_frames(cl, frames))  # raises the Python path's error
        ids = engine.frame_ids[key] = (names, [frame_id(cl.model, n) for n in names])
    return ids


def solve(
    cl: ClosedLoopModel,
    motors: object,
    options: FKOptions,
    result: tuple | None = None,
    *,
    refusals: bool = True,
) -> ForwardSolution | None:
    """forward_kinematics on the native path, or None to run the Python path (which then
    raises the errors of bad arguments). Same arguments as ``forward_kinematics``:
    ``result`` is (class, ((field, frame ids), ...)), a ForwardSolution subclass to return
    and its extra fields holding tuples of frame placements (e.g. a family's platforms);
    default a plain ForwardSolution. A call the engine refuses raises the Python path's
    error, worded from the engine's attempts, or with ``refusals=False`` returns None (a
    caller that only needs to know: inverse kinematics' trial solves)."""
    if _switch.module is None or not _switch.enabled:
        _tell_once()
        return None
    global _LAST
    last, engine = _LAST
    if last() is not cl:
        engine = engine_of(cl)
        _LAST = (weakref.ref(cl), engine)
    max_iter = options.max_iter
    if engine is None or max_iter.__class__ is not int or max_iter > MAX_SOLVER_ITERATIONS:
        return None  # the Python path names a bad budget
    try:
        code = engine.requested[options.mode]
    except (KeyError, TypeError):
        return None
    if motors.__class__ is not np.ndarray or (
        motors.dtype is not _FLOAT64 and motors.dtype != _FLOAT64
    ):
        if isinstance(motors, (str, bytes)) or hasattr(motors, "keys"):
            return None
        try:  # the conversion motor_vector makes
            motors = real_array(motors)
        except (TypeError, ValueError, OverflowError):
            return None
    tol = options.tol
    tol_angle = cl.tolerance if tol is None else check_tolerance(cl, tol)
    frames = options.frames
    framing = None if frames is None else _frames(cl, engine, frames)
    guess, seed, kind = None, False, 0
    q0 = options.q0
    if q0 is None:
        if options.predict:
            if engine.native_predictor:
                seed = True
            elif (predict := cl.family.predict) is not None:
                motors = motor_vector(cl, motors)  # the Python path's checks come first
                guess = predict(motors)
    else:
        kind = 2 if isinstance(q0, (_forward or _forward_module()).ForwardSolution) else 1
        if kind == 1:  # a raw configuration: the Python path's magnitude rules first
            try:
                q0 = check_configuration(cl, q0, "q0")
            except ParameterError:
                return None  # the Python path raises it
        warm = warm_prediction(cl, engine, code, bool(options.predict))
        if warm is None:
            return None  # the Python path compares its prediction with the warm start's
        seed = warm
    try:
        out = engine.core.solve(
            motors,
            q0,
            kind,
            guess,
            seed,
            code,
            tol_angle,
            max_iter,
            bool(options.check_singularity),
            framing,
            engine.result if result is None else result,
        )
    except (TypeError, ValueError):  # e.g. q0 not numbers: the Python path says what is wrong
        return None
    if out.__class__ is int:  # a status: the Python path takes over
        return None
    if out.__class__ is tuple:  # a refusal, worded by the Python path from its attempts
        if not refusals:
            return None
        return (_forward or _forward_module())._engine_refusal(cl, motors, options, out, result)
    # ``out`` is a ForwardSolution (or ``result``'s class) whose __dict__ the engine filled
    # with every field: tests/test_native.py checks that it is complete.
    return out


def closed_form_mode(engine: Engine, code: int) -> bool:
    """forward.py's ``_closed_form_mode`` on the engine's codes: whether the family's closed
    form may start a warm-started solve in the requested mode (``code``: ANY, or the
    designed mode, which a request of None stands for)."""
    return code == 0 or code == engine.requested[None]


def warm_prediction(cl: ClosedLoopModel, engine: Engine, code: int, predict: bool) -> bool | None:
    """Whether the engine lets the family's closed form start a warm-started solve where it
    agrees with the start's first-order prediction (forward.py's rule): True or False, or
    None when only Python can (the family's prediction is not compiled)."""
    if not (predict and closed_form_mode(engine, code)):
        return False
    if engine.native_predictor:
        return True
    return None if cl.family.predict is not None else False


_forward = None


def _forward_module():
    global _forward
    if _forward is None:
        from .. import forward as _f

        _forward = _f
    return _forward
