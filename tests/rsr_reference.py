"""An independent reference for 3-RSR stacks, and the seeded sweeps that use it.

Shares no code with rsrkit's solvers: the designed (mirror) configuration comes from
tests/mirror_geometry.py (knees from eq. 9 corrected, the platform as the mirror image
of the base in the knee plane), is written into the model's joint coordinates with
Pinocchio's own placements, and its regularity is measured by finite differences of
the loop frames' world positions (``data.oMf``) through ``pin.integrate``. A sweep
feeds random inputs (and random targets) to rsrkit and classifies every outcome:

- ``right``: an answer equal to the reference (pose, motors, closed loops, mode);
- ``wrong``: an answer that differs (the defect this exists to catch);
- ``refused``: a named RsrkitError. Refusals of regular inputs (reference rcond above
  REGULAR_RCOND) are counted separately: they must stay rare.

``benchmarks/reliability.py`` runs the same sweeps at full size.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from . import mirror_geometry as mg

#: A configuration whose passive block (unit columns, gaps in units of the size) has a
#: reciprocal condition above this is regular beyond doubt; the solvers' own singular
#: threshold is 1e-6.
REGULAR_RCOND = 1e-4
#: An answer counts as right when its top pose is within POSE_TOL / rcond of the
#: reference (relative to the size for positions, rad for rotations), at most MAX_TOL.
#: The solvers close the loops to 1e-11 of the size, so the pose is known to about
#: 1e-11 / rcond; POSE_TOL allows 100 times that. A wrong answer (another assembly
#: mode, other motors, an intermediate continuation step) is off by 1e-3 or more.
POSE_TOL = 1e-9
MAX_TOL = 1e-6


@dataclass(frozen=True)
class Reference:
    """The designed configuration of a stack at given inputs, built independently."""

    q: np.ndarray
    top: pin.SE3
    rcond: float
    gap: float  # largest loop gap of q [m] (the reference's own consistency)


def _joint_ids(model: pin.Model, layers: int):
    width = len(str(layers))
    out = []
    for n in range(1, layers + 1):
        p = f"l{n:0{width}d}_"
        out.append(
            {
                "inputs": [model.getJointId(f"{p}input_{i}") for i in (1, 2, 3)],
                "passives": [model.getJointId(f"{p}passive_{i}") for i in (1, 2, 3)],
                "platform": model.getJointId(f"{p}platform_joint"),
                "frame": model.getFrameId(f"{p}platform", pin.FrameType.BODY),
            }
        )
    return out


def layer_inputs(motors: np.ndarray, layers: int, coupled: bool) -> list[np.ndarray]:
    """The inputs each layer sees: coupled stacks repeat the bottom layer's."""
    if coupled:
        return [np.asarray(motors[:3])] * layers
    return [np.asarray(motors[3 * k : 3 * k + 3]) for k in range(layers)]


def reference(
    model: pin.Model, loops, R: float, l: float, motors, layers: int, coupled: bool, scale: float
) -> Reference:
    """The mirror configuration at ``motors`` in ``model``'s coordinates, with its rcond."""
    ids = _joint_ids(model, layers)
    q = pin.neutral(model)
    world = {0: pin.SE3.Identity()}
    pose = pin.SE3.Identity()
    for layer, betas in zip(ids, layer_inputs(np.asarray(motors), layers, coupled), strict=True):
        for j, b in zip(layer["inputs"], betas, strict=True):
            q[model.joints[j].idx_q] = b
        for j, b in zip(layer["passives"], betas, strict=True):
            q[model.joints[j].idx_q] = -b
        pose = pose * mg.mirror_platform(R, l, betas)
        joint = layer["platform"]
        frame = model.frames[layer["frame"]]
        world[joint] = pose * frame.placement.inverse()
        local = (world[model.parents[joint]] * model.jointPlacements[joint]).inverse() * world[
            joint
        ]
        iq = model.joints[joint].idx_q
        q[iq : iq + 7] = pin.SE3ToXYZQUAT(local)
    data = model.createData()
    gaps = _gaps(model, data, q, loops)
    return Reference(q, pose, _rcond(model, data, q, loops, ids, scale), float(gaps.max()))


def _gaps(model, data, q, loops) -> np.ndarray:
    pin.framesForwardKinematics(model, data, q)
    return np.array(
        [np.linalg.norm(data.oMf[a].translation - data.oMf[b].translation) for a, b in loops]
    )


def central_differences(model, q: np.ndarray, residual, columns, h: float = 1e-6) -> np.ndarray:
    """d residual / d v[columns] at q by central differences taken with pin.integrate."""
    cols = []
    for k in columns:
        dv = np.zeros(model.nv)
        dv[k] = h
        cols.append(
            (residual(pin.integrate(model, q, dv)) - residual(pin.integrate(model, q, -dv)))
            / (2 * h)
        )
    return np.column_stack(cols)


def _rcond(model, data, q, loops, ids, scale: float) -> float:
    """Reciprocal condition of d(loop gap vectors)/d(passive v), unit columns, by central
    finite differences of the world positions of the loop frames."""
    motors_v = [model.joints[j].idx_v for layer in ids for j in layer["inputs"]]
    passive = [k for k in range(model.nv) if k not in motors_v]

    def residual(x):
        pin.framesForwardKinematics(model, data, x)
        return np.concatenate(
            [(data.oMf[a].translation - data.oMf[b].translation) / scale for a, b in loops]
        )

    J = central_differences(model, q, residual, passive)
    norms = np.linalg.norm(J, axis=0)
    s = np.linalg.svd(J / np.where(norms > 0, norms, 1.0), compute_uv=False)
    return float(s[-1] / s[0])


@dataclass
class Tally:
    """Outcomes of a sweep."""

    counts: Counter = field(default_factory=Counter)
    wrong: list = field(default_factory=list)
    refused_regular: list = field(default_factory=list)

    def add(self, kind: str, case=None) -> None:
        self.counts[kind] += 1
        if kind == "wrong":
            self.wrong.append(case)
        elif kind == "refused_regular":
            self.refused_regular.append(case)

    @property
    def total(self) -> int:
        return sum(self.counts.values())

    @property
    def regular(self) -> int:
        return self.counts["right_regular"] + self.counts["refused_regular"]

    def refusal_rate(self) -> float:
        """Refusals among regular inputs."""
        return self.counts["refused_regular"] / self.regular if self.regular else 0.0

    def __str__(self) -> str:
        c = self.counts
        return (
            f"{self.total} cases: right {c['right_regular'] + c['right_near']} "
            f"(regular {c['right_regular']}), wrong {c['wrong']}, refused regular "
            f"{c['refused_regular']} ({100 * self.refusal_rate():.2f} %), refused near-singular "
            f"{c['refused_near']}"
        )


def _top_of(sol) -> pin.SE3:
    return sol.platforms[-1]


def pose_error(a: pin.SE3, b: pin.SE3, scale: float) -> float:
    """max(|position difference| / scale, rotation angle)."""
    dp = float(np.linalg.norm(a.translation - b.translation)) / scale
    dr = float(np.linalg.norm(pin.log3(a.rotation.T @ b.rotation)))
    return max(dp, dr)


def judge_fk(mech, motors, ref: Reference, call) -> tuple[str, object]:
    """Run ``call()`` (an FK) and classify its outcome against the reference."""
    import rsrkit

    regular = ref.rcond >= REGULAR_RCOND
    try:
        sol = call()
    except rsrkit.RsrkitError as exc:
        return ("refused_regular" if regular else "refused_near"), (list(motors), repr(exc))
    err = pose_error(_top_of(sol), ref.top, mech.scale)
    motors_off = float(np.abs(sol.motors - np.asarray(motors)).max())
    tol = min(POSE_TOL / max(min(ref.rcond, 1.0), 1e-12), MAX_TOL)
    ok = sol.converged and err <= tol and motors_off <= 1e-10 and sol.mode == "designed"
    if not ok:
        return "wrong", (list(motors), err, motors_off, sol.mode, sol.converged, ref.rcond)
    return ("right_regular" if regular else "right_near"), None


def mechanism_cases():
    """(label, params, layers, coupled) of the swept mechanisms: presets, sizes 1 mm to
    10 m, 1 to 4 layers, coupled and uncoupled."""
    import rsrkit

    def scaled(p, factor):
        return p.with_(
            base_radius=p.base_radius * factor,
            platform_radius=p.base_radius * factor,
            link_length=p.link_length * factor,
            link_radius=p.link_radius * factor,
            knee_radius=p.knee_radius * factor,
            platform_thickness=p.platform_thickness * factor,
        )

    paper, eq9 = rsrkit.PAPER, rsrkit.PAPER_EQ9
    return [
        ("paper-1", paper, 1, True),
        ("paper-2", paper, 2, True),
        ("paper-2-uncoupled", paper, 2, False),
        ("paper-3", paper, 3, True),
        ("paper-4", paper, 4, True),
        ("eq9-1", eq9, 1, True),
        ("eq9-2", eq9, 2, True),
        ("1mm-1", scaled(paper, 0.001 / paper.base_radius), 1, True),
        ("1mm-2", scaled(paper, 0.001 / paper.base_radius), 2, True),
        ("10m-1", scaled(paper, 10.0 / paper.base_radius), 1, True),
        ("10m-2", scaled(paper, 10.0 / paper.base_radius), 2, True),
    ]


def loops_of(mech) -> list[tuple[int, int]]:
    return [
        (mech.model.getFrameId(c.frame_a), mech.model.getFrameId(c.frame_b)) for c in mech.closures
    ]


def sweep_fk(
    mech,
    params,
    layers: int,
    coupled: bool,
    samples: int,
    seed: int,
    predict: bool = True,
    warm_jump: float | None = None,
) -> Tally:
    """Random inputs within the motor limits; cold solves, or a warm chain whose steps
    jump by up to ``warm_jump`` rad per motor."""
    rng = np.random.default_rng(seed)
    lo, hi, _ = mech.motor_limits
    loops = loops_of(mech)
    R, l = params.base_radius, params.link_length
    tally = Tally()
    previous = None
    motors = rng.uniform(lo, hi)
    for _ in range(samples):
        if warm_jump is None:
            motors = rng.uniform(lo, hi)
        else:
            motors = np.clip(motors + rng.uniform(-warm_jump, warm_jump, motors.size), lo, hi)
        ref = reference(mech.model, loops, R, l, motors, layers, coupled, mech.scale)

        def call(m=motors, prev=previous):
            return mech.forward_kinematics(m, q0=prev, predict=predict)

        kind, case = judge_fk(mech, motors, ref, call)
        tally.add(kind, case)
        if warm_jump is not None:
            if kind.startswith("right"):
                previous = mech.forward_kinematics(motors, q0=previous, predict=predict)
            else:
                previous = None
    return tally


def knee_branch(R: float, l: float, beta: float, leg: int, normal: np.ndarray) -> str:
    """inward / outward: whether the knee is the root of its leg equation nearer the
    axis. Knee i on its lower link's circle and in the plane n . x = d: a cos b + c sin b
    = e with a = -l n.u_i, c = l n_z; the other root is 2 atan2(c, a) - b."""
    u = mg.radial(leg)
    a, c = -l * float(normal @ u), l * float(normal[2])
    other = 2.0 * math.atan2(c, a) - beta
    return "inward" if math.cos(beta) >= math.cos(other) else "outward"


def sweep_ik(mech, params, layers: int, samples: int, seed: int) -> Tally:
    """Targets (z, rx, ry) of random designed configurations; IK on each's branch."""
    import rsrkit

    rng = np.random.default_rng(seed)
    lo, hi, _ = mech.motor_limits
    loops = loops_of(mech)
    R, l = params.base_radius, params.link_length
    tally = Tally()
    for _ in range(samples):
        beta = rng.uniform(lo[:3], hi[:3])
        ref = reference(mech.model, loops, R, l, beta, layers, True, mech.scale)
        plane = mg.knee_plane(R, l, beta)
        branches = {knee_branch(R, l, b, i, plane.normal) for i, b in enumerate(beta)}
        if len(branches) != 1:
            continue  # mixed knees: the IK's branches are all-inward or all-outward
        branch = branches.pop()
        r = pin.log3(ref.top.rotation)
        z, rx, ry = float(ref.top.translation[2]), float(r[0]), float(r[1])
        regular = ref.rcond >= REGULAR_RCOND
        try:
            ik = mech.height_tilt_ik(z, rx, ry, branch=branch)
        except rsrkit.RsrkitError as exc:
            tally.add("refused_regular" if regular else "refused_near", (list(beta), repr(exc)))
            continue
        got = reference(mech.model, loops, R, l, ik.beta, layers, True, mech.scale)
        gr = pin.log3(got.top.rotation)
        task = np.array([got.top.translation[2] - z, gr[0] - rx, gr[1] - ry])
        err = max(abs(task[0]) / mech.scale, abs(task[1]), abs(task[2]))
        reached = {
            knee_branch(R, l, b, i, mg.knee_plane(R, l, ik.beta).normal)
            for i, b in enumerate(ik.beta)
        }
        tol = min(POSE_TOL / max(min(ref.rcond, 1.0), 1e-12), MAX_TOL)
        if err > tol or reached != {branch} or ik.forward.mode != "designed":
            tally.add("wrong", (list(beta), err, reached, ik.forward.mode, ref.rcond))
        else:
            tally.add("right_regular" if regular else "right_near")
    return tally


def sweep_frame_ik(mech, params, layers: int, samples: int, seed: int, *, full: bool) -> Tally:
    """Frame IK of the top platform, from home, to targets made by the reference at random
    inputs within the motor limits: the full pose (``full``) or its position. Each answer
    is re-checked here: Pinocchio placements of its q (loops closed, target met), its
    inputs in q and within the motor limits, every one-dof joint within its limits, and
    the designed (mirror) configuration at its inputs (the requested mode)."""
    import rsrkit

    rng = np.random.default_rng(seed)
    model = mech.model
    data = model.createData()
    lo, hi, _ = mech.motor_limits
    loops = loops_of(mech)
    R, l = params.base_radius, params.link_length
    frame = mech.platform
    fid = model.getFrameId(frame)
    ids = _joint_ids(model, layers)
    inputs = [model.joints[j].idx_q for layer in ids for j in layer["inputs"]]
    one_dof = [j for j in model.joints[1:] if j.nq == 1]
    q_lo = np.array([model.lowerPositionLimit[j.idx_q] for j in one_dof])
    q_hi = np.array([model.upperPositionLimit[j.idx_q] for j in one_dof])

    def placement(q) -> pin.SE3:
        pin.framesForwardKinematics(model, data, q)
        return data.oMf[fid].copy()

    def within(q) -> bool:
        values = np.array([q[j.idx_q] for j in one_dof])
        return bool(np.all(values >= q_lo - 1e-9) and np.all(values <= q_hi + 1e-9))

    tally = Tally()
    for _ in range(samples):
        motors = rng.uniform(lo, hi)
        ref = reference(model, loops, R, l, motors, layers, True, mech.scale)
        if not within(ref.q):
            continue  # the designed configuration leaves a joint's limits: not a target
        goal = placement(ref.q)
        regular = ref.rcond >= REGULAR_RCOND
        try:
            ik = mech.inverse_kinematics({frame: goal if full else goal.translation.copy()})
        except rsrkit.RsrkitError as exc:
            tally.add("refused_regular" if regular else "refused_near", (list(motors), repr(exc)))
            continue
        reached = placement(ik.q)
        gap = float(_gaps(model, data, ik.q, loops).max())
        missed = float(np.linalg.norm(reached.translation - goal.translation)) / mech.scale
        if full:
            missed = max(
                missed, float(np.linalg.norm(pin.log3(reached.rotation.T @ goal.rotation)))
            )
        mirror = reference(model, loops, R, l, ik.motors, layers, True, mech.scale)
        mode_off = pose_error(reached, placement(mirror.q), mech.scale)
        tol = min(POSE_TOL / max(min(mirror.rcond, 1.0), 1e-12), MAX_TOL)
        ok = (
            gap <= 1e-9 * mech.scale
            and missed <= 1e-8
            and mode_off <= tol
            and np.allclose(ik.q[inputs], np.tile(ik.motors, layers), atol=1e-12)
            and np.all(ik.motors >= lo - 1e-10)
            and np.all(ik.motors <= hi + 1e-10)
            and within(ik.q)
        )
        if ok:
            tally.add("right_regular" if regular else "right_near")
        else:
            tally.add("wrong", (list(motors), gap, missed, mode_off, ref.rcond))
    return tally
