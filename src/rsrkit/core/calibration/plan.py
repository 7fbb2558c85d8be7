"""Experiment design: where to measure so that a calibration determines its parameters.

[`calibration_plan`][] draws reachable, regular motor settings (inside the motor limits,
forward kinematics closes, the passive block's reciprocal condition at least
``min_rcond``), computes each one's identification Jacobian (d measured frame / d
parameters, columns scaled to unit norm over all candidates and restricted to the
parameter combinations the candidates determine at all), and picks ``poses`` of them by
a greedy D-optimal choice followed by exchange passes (Fedorov's), maximising

    O1 = (s_1 s_2 ... s_r)^(1/r) / sqrt(m)

of the chosen rows' stacked Jacobian (singular values s, m rows; Borm and Menq 1991,
Sun and Hollerbach 2008). The plan reports its O1 next to that of as many random
candidates (same seed), so a lab sees what the design gains.

The Jacobian is taken by central differences of the closed-loop forward kinematics of
[`apply`][rsrkit.core.calibration.parameters.apply]'s models (a one-off design
computation, each perturbed model closed from the nominal configuration).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..._validate import integer
from ...errors import ParameterError
from ..model.closed_loop import ClosedLoopModel, ModelLike, closed_loop_of
from ..model.motors import motor_map
from ..solve.batch import forward_kinematics_batch
from ..solve.forward import forward_kinematics
from ..solve.options import FKOptions
from .parameters import ParameterSet, apply, motor_offsets

__all__ = ["CalibrationPlan", "calibration_plan", "observability"]

#: Poses closer to a forward singularity than this (reciprocal condition of the passive
#: block) are not proposed.
MIN_RCOND = 1e-3
#: Largest seed (numpy's generators take any non-negative integer; this keeps it a uint64).
_MAX_SEED = 2**64 - 1
#: Central-difference step of the identification Jacobian [m or rad of a parameter].
_STEP = 1e-6
#: A combination of parameters whose singular value (scaled columns) is below this
#: fraction of the largest is one no candidate determines: left out of the index.
_RANK_TOL = 1e-7


@dataclass(frozen=True)
class CalibrationPlan:
    """Motor settings to measure at, and how well they determine the parameters.

    Attributes:
        motor_names: the motors, as the measurements' columns name them.
        motors: (poses, motors) settings [rad or m].
        index: O1 observability index of the plan (scaled Jacobian; larger is better).
        random_index: O1 of as many random reachable poses drawn with the same seed.
        candidates: how many reachable, regular candidates the plan chose from.
        parameters: the parameters' names.
        undetermined: how many parameter combinations no candidate determines (left out
            of both indices; a calibration must not ask for them).
        rcond: (poses,) reciprocal condition of each pose's passive block.
        frame: the measured frame.
        full_pose: True when the rows are poses (6 per pose), False for points (3).
    """

    motor_names: tuple[str, ...]
    motors: np.ndarray
    index: float
    random_index: float
    candidates: int
    parameters: tuple[str, ...]
    undetermined: int
    rcond: np.ndarray
    frame: str
    full_pose: bool

    def as_dict(self) -> dict[str, object]:
        """Plain values for ``--json``."""
        return {
            "motors": list(self.motor_names),
            "poses": self.motors.tolist(),
            "index": self.index,
            "random_index": self.random_index,
            "candidates": self.candidates,
            "parameters": list(self.parameters),
            "undetermined": self.undetermined,
            "rcond": self.rcond.tolist(),
            "frame": self.frame,
            "full_pose": self.full_pose,
        }


def observability(jacobian: np.ndarray) -> float:
    """O1 = (product of the singular values)^(1/n) / sqrt(m) of an (m, n) Jacobian."""
    m, n = jacobian.shape
    s = np.linalg.svd(jacobian, compute_uv=False)
    if m < n or s[-1] <= 0.0:
        return 0.0
    return float(np.exp(np.mean(np.log(s))) / np.sqrt(m))


def _frame(cl: ClosedLoopModel, frame: str | None) -> str:
    if frame is None:
        if cl.family.platform is not None:
            return cl.family.platform
        return cl.end_effectors[0]
    if not cl.model.existFrame(frame):
        raise ParameterError(f"frame {frame!r} is not a frame of {cl.name}")
    return frame


def _candidates(cl: ClosedLoopModel, count: int, rng, frame: str, min_rcond: float):
    """(motors, q, rcond) of reachable, regular random settings."""
    m = motor_map(cl.model, cl.actuation, 1.0, True)
    lo = np.where(m.limited, m.lower, -np.pi)
    hi = np.where(m.limited, m.upper, np.pi)
    rows = lo + (hi - lo) * rng.random((count, len(lo)))
    batch = forward_kinematics_batch(cl, rows, FKOptions(frames=[frame]), warm=False)
    ok = batch.converged & batch.within_limits & (batch.rcond >= min_rcond)
    return rows[ok], batch.q[ok], batch.rcond[ok]


def _measure(cl: ClosedLoopModel, motors, q, frame: str, full_pose: bool) -> np.ndarray:
    """(rows * 3 or 6,) the frame's origins (and rotation vectors) at each setting."""
    import pinocchio as pin

    out = []
    for row, start in zip(motors, q, strict=True):
        opts = FKOptions(q0=start, frames=[frame], mode="any", predict=False)
        M = forward_kinematics(cl, row, opts).frames[frame]
        out.append(
            np.concatenate([M.translation, pin.log3(M.rotation)]) if full_pose else M.translation
        )
    return np.concatenate(out)


def _jacobian(cl, parameters: ParameterSet, motors, q, frame: str, full_pose: bool) -> np.ndarray:
    """(rows * 3 or 6, parameters) identification Jacobian by central differences."""
    n = len(parameters)
    columns = []
    for j in range(n):
        step = np.zeros(n)
        step[j] = _STEP
        plus = _measure(apply(cl, parameters, step), motors, q, frame, full_pose)
        minus = _measure(apply(cl, parameters, -step), motors, q, frame, full_pose)
        columns.append((plus - minus) / (2.0 * _STEP))
    return np.column_stack(columns)


def _greedy(blocks: np.ndarray, k: int) -> list[int]:
    """Indices of k blocks (each (m, r)) maximising log det of their information matrix:
    greedy from a small ridge, then exchange passes until none improves."""
    count, _, r = blocks.shape
    info = [b.T @ b for b in blocks]
    ridge = 1e-9 * np.trace(sum(info)) / max(count, 1) * np.eye(r)

    def logdet(chosen):
        sign, value = np.linalg.slogdet(ridge + sum((info[i] for i in chosen), np.zeros((r, r))))
        return value if sign > 0 else -np.inf

    chosen: list[int] = []
    for _ in range(k):
        rest = [i for i in range(count) if i not in chosen]
        chosen.append(max(rest, key=lambda i: logdet([*chosen, i])))
    for _ in range(5):
        best, improved = logdet(chosen), False
        for slot in range(k):
            for i in range(count):
                if i in chosen:
                    continue
                trial = [*chosen[:slot], i, *chosen[slot + 1 :]]
                value = logdet(trial)
                if value > best + 1e-12:
                    chosen, best, improved = trial, value, True
        if not improved:
            break
    return chosen


def calibration_plan(
    model: ModelLike,
    poses: int,
    parameters: ParameterSet | None = None,
    *,
    frame: str | None = None,
    full_pose: bool = False,
    seed: int = 0,
    candidates: int | None = None,
    min_rcond: float = MIN_RCOND,
) -> CalibrationPlan:
    """``poses`` reachable, regular motor settings that maximise the O1 observability of
    ``parameters`` (default: the motors' zero offsets) measured at ``frame`` (default:
    the family's platform, else the first end effector), points or (``full_pose``) poses.

    ``candidates`` random settings are drawn (default 10 poses, at least 100), seeded.
    """
    cl = closed_loop_of(model)
    poses = integer(poses, "poses", low=1)
    seed = integer(seed, "seed", low=0, high=_MAX_SEED)
    params = motor_offsets(cl) if parameters is None else parameters
    params.check(cl.model)
    name = _frame(cl, frame)
    draw = max(10 * poses, 100) if candidates is None else integer(candidates, "candidates", low=1)
    rng = np.random.default_rng(seed)
    motors, q, rcond = _candidates(cl, draw, rng, name, min_rcond)
    if len(motors) < poses:
        raise ParameterError(
            f"only {len(motors)} of {draw} random motor settings of {cl.name} close with "
            f"a reciprocal condition >= {min_rcond:g}; ask for at most {len(motors)} poses "
            "or draw more candidates"
        )
    J = _jacobian(cl, params, motors, q, name, full_pose)
    scale = np.linalg.norm(J, axis=0)
    scale[scale == 0.0] = 1.0
    Js = J / scale
    _, s, Vt = np.linalg.svd(Js, full_matrices=False)
    rank = int(np.sum(s > _RANK_TOL * s[0])) if s.size and s[0] > 0 else 0
    blocks = (Js @ Vt[:rank].T).reshape(len(motors), -1, rank)
    chosen = _greedy(blocks, int(poses))
    random = rng.choice(len(motors), size=int(poses), replace=False)

    def index(rows) -> float:
        return observability(blocks[list(rows)].reshape(-1, rank))

    return CalibrationPlan(
        motor_names=tuple(cl.actuation.motors),
        motors=motors[chosen],
        index=index(chosen),
        random_index=index(random),
        candidates=len(motors),
        parameters=params.names,
        undetermined=len(params) - rank,
        rcond=rcond[chosen],
        frame=name,
        full_pose=bool(full_pose),
    )
