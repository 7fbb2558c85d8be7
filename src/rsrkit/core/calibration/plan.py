"""Experiment design: where to measure so that a calibration determines its parameters.

[`calibration_plan`][] draws reachable, regular motor settings (inside the motor limits,
forward kinematics closes, the passive block's reciprocal condition at least
``min_rcond``, and inside the workspace by the family's test when it has one,
``Family.outside_workspace``, such as a collision test; other robots' poses are not
checked for collisions, which the plan says), computes each one's identification
Jacobian (d measured frame / d parameters, columns scaled to unit norm over all
candidates and restricted to the parameter combinations the candidates determine at
all), and picks ``poses`` of them by a greedy D-optimal choice followed by exchange
passes (Fedorov's), maximising

    O1 = (s_1 s_2 ... s_r)^(1/r) / sqrt(m)

of the chosen rows' stacked Jacobian (singular values s, m rows; Borm and Menq 1991,
Sun and Hollerbach 2008). The plan reports its O1 next to that of as many random
candidates (same seed), so a lab sees what the design gains.

The Jacobian is the calibration's own
([`identification_jacobian`][rsrkit.core.calibration.derivatives.identification_jacobian]:
Pinocchio's derivatives through the closed loops), at the nominal model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..._validate import integer, positive
from ...errors import ParameterError
from ..model.closed_loop import ClosedLoopModel, ModelLike, closed_loop_of
from ..model.motors import motor_map
from ..solve.batch import forward_kinematics_batch
from ..solve.options import FKOptions
from .derivatives import identification_jacobian
from .parameters import ParameterSet, parameter_set

__all__ = ["CalibrationPlan", "calibration_plan", "observability"]

#: Poses closer to a forward singularity than this (reciprocal condition of the passive
#: block) are not proposed.
MIN_RCOND = 1e-3
#: Largest seed (numpy's generators take any non-negative integer; this keeps it a uint64).
_MAX_SEED = 2**64 - 1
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
        workspace_checked: True when the family's workspace test (collisions) kept only
            settings inside the workspace; False when the model has none, and the poses
            are not checked for collisions.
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
    workspace_checked: bool = False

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
            "workspace_checked": self.workspace_checked,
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


def _candidates(
    cl: ClosedLoopModel, count: int, rng, frame: str, min_rcond: float, spread: float | None
):
    """(motors, rcond) of reachable, regular random settings (within ``spread`` of the
    home motors when given) inside the workspace by the family's test, if it has one."""
    m = motor_map(cl.model, cl.actuation, 1.0, True)
    lo = np.where(m.limited, m.lower, -np.pi)
    hi = np.where(m.limited, m.upper, np.pi)
    if spread is not None:
        home = cl.q0[list(cl.actuation.idx_q)]
        lo, hi = np.maximum(lo, home - spread), np.minimum(hi, home + spread)
    rows = lo + (hi - lo) * rng.random((count, len(lo)))
    batch = forward_kinematics_batch(cl, rows, FKOptions(frames=[frame]), warm=False)
    ok = batch.converged & batch.within_limits & (batch.rcond >= min_rcond)
    outside = cl.family.outside_workspace
    if outside is not None and ok.any():
        ok[ok] = ~outside(rows[ok])
    return rows[ok], batch.rcond[ok]


def _greedy(blocks: np.ndarray, k: int) -> list[int]:
    """Indices of k blocks (each (m, r)) maximising log det of their information matrix:
    greedy from a small ridge, then exchange passes (each slot swapped for the best
    candidate) until none improves."""
    count, _, r = blocks.shape
    info = np.einsum("nmi,nmj->nij", blocks, blocks)
    M = 1e-9 * np.trace(info.sum(axis=0)) / max(count, 1) * np.eye(r)

    def best(base: np.ndarray, taken: list[int]) -> tuple[int, float]:
        sign, value = np.linalg.slogdet(base[None] + info)
        value = np.where(sign > 0, value, -np.inf)
        value[taken] = -np.inf
        i = int(np.argmax(value))
        return i, float(value[i])

    chosen: list[int] = []
    for _ in range(k):
        i, _value = best(M, chosen)
        chosen.append(i)
        M = M + info[i]
    current = float(np.linalg.slogdet(M)[1])
    for _ in range(10):
        improved = False
        for slot in range(k):
            without = M - info[chosen[slot]]
            i, value = best(without, chosen)
            if value > current + 1e-12:
                chosen[slot], M, current, improved = i, without + info[i], value, True
        if not improved:
            break
    return chosen


def calibration_plan(
    model: ModelLike,
    poses: int,
    parameters: ParameterSet | str = "motors",
    *,
    frame: str | None = None,
    full_pose: bool = False,
    seed: int = 0,
    candidates: int | None = None,
    min_rcond: float = MIN_RCOND,
    spread: float | None = None,
) -> CalibrationPlan:
    """``poses`` reachable, regular motor settings that maximise the O1 observability of
    ``parameters`` (a set, or its name as
    [`parameter_set`][rsrkit.core.calibration.parameters.parameter_set] takes it;
    default: the motors' zero offsets) measured at ``frame`` (default:
    the family's platform, else the first end effector), points or (``full_pose``) poses.

    ``candidates`` random settings are drawn (default 10 poses, at least 100), seeded,
    within the motor limits or (``spread`` [rad or m]) within that much of the home
    motors: where the built mechanism surely moves (its workspace is not the drawing's).
    """
    cl = closed_loop_of(model)
    poses = integer(poses, "poses", low=1)
    seed = integer(seed, "seed", low=0, high=_MAX_SEED)
    params = parameter_set(cl, parameters) if isinstance(parameters, str) else parameters
    params.check(cl.model)
    name = _frame(cl, frame)
    per_pose = 6 if full_pose else 3
    if poses * per_pose < len(params):
        need = -(-len(params) // per_pose)
        raise ParameterError(
            f"{poses} poses give {poses * per_pose} measured coordinates for "
            f"{len(params)} parameters: plan at least {need} poses"
        )
    draw = max(10 * poses, 100) if candidates is None else integer(candidates, "candidates", low=1)
    rng = np.random.default_rng(seed)
    if spread is not None:
        spread = positive(spread, "spread", "rad or m")
    motors, rcond = _candidates(cl, draw, rng, name, min_rcond, spread)
    checked = cl.family.outside_workspace is not None
    if len(motors) < poses:
        inside = " inside the workspace" if checked else ""
        raise ParameterError(
            f"only {len(motors)} of {draw} random motor settings of {cl.name} close{inside} "
            f"with a reciprocal condition >= {min_rcond:g}; ask for at most {len(motors)} "
            "poses or draw more candidates"
        )
    J = identification_jacobian(cl, params, motors, name, pose=full_pose)
    scale = np.linalg.norm(J, axis=0)
    scale[scale == 0.0] = 1.0
    Js = J / scale
    _, s, Vt = np.linalg.svd(Js, full_matrices=False)
    rank = int(np.sum(s > _RANK_TOL * s[0])) if s.size and s[0] > 0 else 0
    if rank == 0:  # nothing to plan for: the frame does not move with these parameters
        raise ParameterError(
            f"frame {name} of {cl.name} does not move with any of the {len(params)} "
            f"parameters ({', '.join(params.names[:4])}{', ...' if len(params) > 4 else ''}) "
            "at the candidate poses: measure a frame they move (frame=..., --frame)"
        )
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
        workspace_checked=checked,
    )
