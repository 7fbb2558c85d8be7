"""Jacobian-rank mobility of a closed-loop mechanism at a closed configuration.

With J the constraint Jacobian (loop rows and coupling rows, ``LoopSolver.
constraint_jacobian``, nv columns) at a closed configuration q:

- mobility = nv - rank J (the dimension of the admissible velocities, null J);
- redundant constraints = rows - rank J (rows that repeat others, e.g. the three
  out-of-plane rows of a planar loop closed by a 6d weld);
- platform DOF = rank of J_e N, N a basis of null J and J_e the platform's Jacobian:
  the dimension of the platform's instantaneous twist system;
- actuation: the motors determine the platform's motion when (a) the motor rates of the
  admissible motions span all motors (independent motors) and (b) holding the motors
  leaves the platform still (J_e vanishes on the motor-locked motions). Motions that move
  neither the motors nor the platform (the spin of a rod between two spherical joints,
  the pin between two coaxial revolutes of a cut loop) are counted as idle motions and
  do not spoil the actuation;
- free motions: a basis of the platform's twist system as screws (rotation axes with a
  point and pitch, translation directions), chosen deterministically (axes aligned with
  the world axes as far as the system allows); motion type "<r>R<t>T" with r the rank of
  the angular parts and t the number of pure translations;
- parasitic motion: how far the platform has moved, since a reference configuration,
  along the directions that were not free there, and the velocity of its origin across
  the free translations per unit free rotation (the free rotation axes need not pass
  through the platform centre);
- the Grübler-Kutzbach count beside it ([`GrublerCount`][]).

Every rank, null space and basis above counts the singular values above one relative
tolerance times the largest: [`rsrkit.core.analysis.singularity.rank_tolerance`][], the
caller's ``tol`` (default 1e-9) raised to the model's closure tolerance when that is
looser. The report records it (``rank_tolerance``) and warns when it raised the caller's.

The platform is chosen by [`rsrkit.core.analysis.end_effector.choose_platform`][].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ...errors import ParameterError
from ..model.closed_loop import ClosedLoopModel, ModelLike, closed_loop_of
from .end_effector import PlatformChoice, choose_platform
from .screws import (
    RANK_TOL,
    ScrewSystem,
    column_basis,
    joint_twists,
    screw_geometry,
    spherical_twists,
)
from .singularity import (
    CLOSED_TOLERANCE,
    MAX_RANK_TOL,
    SingularityMeasures,
    check_closed_configuration,
    platform_jacobian,
    rank_tolerance,
    singularity_measures,
)

__all__ = [
    "CLOSED_TOLERANCE",
    "MAX_RANK_TOL",
    "MOTION_TOL",
    "NEAR_RANK_TOL",
    "FreeMotion",
    "GrublerCount",
    "MobilityReport",
    "NearMobility",
    "ParasiticMotion",
    "free_motions",
    "grubler_count",
    "mobility",
    "near_mobility",
    "parasitic_motion",
    "platform_twist_system",
    "rank_tolerance",
]

#: Relative singular value of the constraint Jacobian below which a constraint direction
#: counts as redundant "within tolerance" (unless the model's closure tolerance, relative
#: to its size, is looser): published models round rpy to 5 digits (1.57075 for pi / 2,
#: 4.6e-5 rad off) and coordinates to 6-8, so a planar loop read as spatial keeps singular
#: values of 1e-5 of the largest that the exact rank (``RANK_TOL`` = 1e-9) counts.
NEAR_RANK_TOL = 1e-4
#: Angular parts of a platform twist basis below this (rad/s per unit twist) count as
#: zero when the free motions are labelled: a twist that rotates by less is reported as
#: a translation. Far above round-off (1e-13 here) and far below any designed rotation.
MOTION_TOL = 1e-6


@dataclass(frozen=True)
class FreeMotion:
    """One free motion of the platform, as a screw in the world frame.

    Attributes:
        kind: ``rotation`` (pitch 0), ``screw`` (finite nonzero pitch) or
            ``translation`` (infinite pitch).
        axis: unit direction (world).
        point: the axis point closest to the platform origin [m, world]; None for a
            translation.
        pitch: [m/rad]; ``math.inf`` for a translation.
    """

    kind: str
    axis: np.ndarray
    point: np.ndarray | None
    pitch: float

    def as_dict(self) -> dict[str, object]:
        """JSON form; a translation has ``point`` and ``pitch`` null (infinite pitch)."""
        return {
            "kind": self.kind,
            "axis": [float(x) for x in self.axis],
            "point": None if self.point is None else [float(x) for x in self.point],
            "pitch": None if math.isinf(self.pitch) else float(self.pitch),
        }


@dataclass(frozen=True)
class GrublerCount:
    """The Grübler-Kutzbach count of the mechanism and why it may differ from the rank.

    Physical counts (free-flyer joints of the tree are virtual and not counted; each 3d
    loop is a spherical joint, each 6d loop welds two bodies into one):

    Attributes:
        bodies: n, rigid bodies including the ground.
        joints: g, physical joints.
        freedoms: sum of the joints' freedoms f.
        couplings: joint couplings (each removes one freedom).
        spatial: 6 (n - g - 1) + sum f - couplings.
        loop_orders: for each loop, the order lambda of the screw system spanned by the
            twists of its joints at the configuration (6 for a spatial loop, 3 for a
            planar one).
        order_count: sum f - sum lambda - couplings, over the model's loops (the
            Kutzbach count with each loop's own order; the tree's free-flyers included).
        mobility: the Jacobian-rank mobility it is compared with.
        reason: why the counts differ (empty when they agree).
    """

    bodies: int
    joints: int
    freedoms: int
    couplings: int
    spatial: int
    loop_orders: tuple[int, ...]
    order_count: int
    mobility: int
    reason: str

    def as_dict(self) -> dict[str, object]:
        return {
            "count": self.spatial,
            "bodies": self.bodies,
            "joints": self.joints,
            "freedoms": self.freedoms,
            "couplings": self.couplings,
            "loop_orders": list(self.loop_orders),
            "order_count": self.order_count,
            "reason": self.reason,
        }


@dataclass(frozen=True)
class ParasiticMotion:
    """Platform motion along directions that are not free.

    Attributes:
        translation: displacement of the platform origin since the reference
            configuration, minus its part along the free translation directions there
            [m, world].
        rotation: rotation vector log3(R R_ref^T) minus its part along the free rotation
            directions there [rad, world].
        rate: largest speed of the platform origin across the free translations per
            unit angular speed of a free rotation, at the configuration [m/rad].
    """

    translation: np.ndarray
    rotation: np.ndarray
    rate: float


@dataclass(frozen=True)
class NearMobility:
    """The mobility within a geometric tolerance: the constraint Jacobian's singular
    values below ``tolerance`` times the largest count as zero.

    Attributes:
        tolerance: that relative tolerance ([`NEAR_RANK_TOL`][], or the model's looser
            closure tolerance).
        mobility: nv - the rank within it (>= the exact mobility).
        singular_values: the relative singular values between the exact rank's tolerance
            and this one (the gap: counted by the exact rank, not within tolerance),
            largest first.
        directions: for each of them, the joints that move most along the
            near-admissible motion (its right singular vector), largest first.
    """

    tolerance: float
    mobility: int
    singular_values: tuple[float, ...]
    directions: tuple[tuple[str, ...], ...]

    def as_dict(self) -> dict[str, object]:
        """The JSON record (``mobility_within_tolerance`` of ``rsrkit dof --json``)."""
        return {
            "tolerance": self.tolerance,
            "mobility": self.mobility,
            "singular_values": list(self.singular_values),
            "directions": [list(d) for d in self.directions],
        }


@dataclass(frozen=True, eq=False)
class MobilityReport:
    """The degree-of-freedom analysis of a mechanism at one closed configuration.

    Attributes:
        name: mechanism name.
        q: the configuration analysed.
        platform: the platform frame and the rule that chose it.
        nv: velocity dimension of the kinematic tree.
        constraint_rows: loop rows + coupling rows.
        constraint_rank: rank of the constraint Jacobian.
        rank_tolerance: the relative singular-value tolerance of every rank of the report
            (dimensionless: a singular value counts when above it times the largest, or
            times 1 if that is smaller): the ``tol`` asked for raised to the model's
            closure tolerance ([`rsrkit.core.analysis.singularity.rank_tolerance`][]).
        redundant_constraints: rows - rank.
        couplings: number of coupling rows.
        mobility: nv - rank.
        platform_dof: dimension of the platform's twist system.
        motion_type: "<r>R<t>T" of the platform's twist system.
        free_motions: a basis of the platform's twist system as screws.
        platform_twists: that twist system (world frame, at the world origin).
        motors: number of motors.
        independent_motors: rank of the motors' rates over the admissible motions.
        motor_locked_dof: platform DOF left with the motors held (0 when determined).
        idle_motions: admissible motions moving neither the motors nor the platform.
        actuation_ok: independent motors and motor_locked_dof == 0.
        grubler: the Grübler-Kutzbach count.
        singularity: forward, inverse and constraint measures.
        parasitic: parasitic motion since the home configuration.
        end_effectors: every end effector of the mechanism (its own or the default rule's).
        near: the mobility within a geometric tolerance ([`NearMobility`][]).
        warnings: one line each: the exact and the tolerance mobility differ; the
            ``tol`` asked for was below the model's closure tolerance and raised to it.
    """

    name: str
    q: np.ndarray
    platform: PlatformChoice
    nv: int
    constraint_rows: int
    constraint_rank: int
    rank_tolerance: float
    redundant_constraints: int
    couplings: int
    mobility: int
    platform_dof: int
    motion_type: str
    free_motions: tuple[FreeMotion, ...]
    platform_twists: ScrewSystem
    motors: int
    independent_motors: int
    motor_locked_dof: int
    idle_motions: int
    actuation_ok: bool
    grubler: GrublerCount
    singularity: SingularityMeasures
    parasitic: ParasiticMotion
    end_effectors: tuple[str, ...] = ()
    near: NearMobility | None = None
    warnings: tuple[str, ...] = ()

    def as_dict(self) -> dict[str, object]:
        """The JSON record of ``rsrkit dof --json`` (exactly these keys).

        ``free_motions``: list of {kind, axis, point, pitch} (point and pitch null for a
        translation); ``grubler``: {count (spatial), bodies, joints, freedoms, couplings,
        loop_orders, order_count, reason}; ``sigma_min``: {constraint, forward, inverse}
        (see [`rsrkit.core.analysis.singularity`][]); ``singular``: the singular kinds, []
        when regular; ``platform``: {name, rule}; ``end_effectors``: every end effector;
        ``mobility_within_tolerance``: [`NearMobility.as_dict`][]; ``warnings``: lines;
        ``rank_tolerance``: the relative tolerance of the ranks (dimensionless).
        """
        near = None if self.near is None else self.near.as_dict()
        return {
            "platform": {"name": self.platform.name, "rule": self.platform.rule},
            "end_effectors": list(self.end_effectors),
            "mobility_within_tolerance": near,
            "warnings": list(self.warnings),
            "nv": self.nv,
            "constraint_rows": self.constraint_rows,
            "constraint_rank": self.constraint_rank,
            "rank_tolerance": self.rank_tolerance,
            "redundant_constraints": self.redundant_constraints,
            "couplings": self.couplings,
            "mobility": self.mobility,
            "platform_dof": self.platform_dof,
            "motion_type": self.motion_type,
            "free_motions": [m.as_dict() for m in self.free_motions],
            "actuation_ok": self.actuation_ok,
            "grubler": self.grubler.as_dict(),
            "sigma_min": {k: _finite(v) for k, v in self.singularity.sigma_min.items()},
            "singular": list(self.singularity.types),
        }


def _finite(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


# -- linear algebra ------------------------------------------------------------------
def _rank(a: np.ndarray, tol: float = RANK_TOL) -> int:
    if a.size == 0:
        return 0
    s = np.linalg.svd(a, compute_uv=False)
    return int(np.count_nonzero(s > tol * max(1.0, float(s[0]))))


def _null(a: np.ndarray, tol: float = RANK_TOL) -> np.ndarray:
    """Orthonormal basis (columns) of the null space of a (m x n)."""
    n = a.shape[1]
    if a.shape[0] == 0:
        return np.eye(n)
    _, s, vt = np.linalg.svd(a, full_matrices=True)
    r = int(np.count_nonzero(s > tol * max(1.0, float(s[0]) if s.size else 1.0)))
    return vt[r:, :].T


def _aligned_basis(span: np.ndarray, tol: float = RANK_TOL) -> np.ndarray:
    """Orthonormal basis of the column space of a 3 x k matrix, its vectors taken one
    by one as the normalised projection of the world axis projecting best (sign: along
    that axis), so that a system containing x, y or z returns those axes."""
    if span.shape[1] == 0:
        return np.zeros((3, 0))
    u, s, _ = np.linalg.svd(span, full_matrices=False)
    q = u[:, : int(np.count_nonzero(s > tol * max(1.0, float(s[0]))))]
    out: list[np.ndarray] = []
    for _ in range(q.shape[1]):
        best, best_norm = np.zeros(3), -1.0  # the first axis replaces it (norm >= 0)
        for e in np.eye(3):
            v = q @ (q.T @ e)
            for u in out:
                v = v - u * (u @ v)
            n = float(np.linalg.norm(v))
            if n > best_norm + 1e-12:
                best, best_norm = v, n
        out.append(best / best_norm)
    return np.column_stack(out) if out else np.zeros((3, 0))


# -- free motions ------------------------------------------------------------------------
def free_motions(
    system: ScrewSystem, reference: np.ndarray, tol: float = MOTION_TOL
) -> tuple[tuple[FreeMotion, ...], str]:
    """A deterministic screw basis of a twist system (world frame) and its motion type.

    Args:
        system: a twist system in the world frame (twists at the world origin).
        reference: the point [m, world] the returned axis points are closest to.
        tol: relative tolerance on the angular parts ([`MOTION_TOL`][]).

    Returns:
        (free motions, motion type "<r>R<t>T"): first the r rotations (or screws) about
        axes along an orthonormal basis of the angular parts, then the t translations.
        Adding a translation of the system to a twist keeps it in the system, so each
        rotation is taken with the smallest pitch the translations allow (zero when
        they have a component along its axis), and among those the axis closest to
        ``reference``.
    """
    if system.kind != "twist":
        raise ParameterError(f"free motions are twists, got a {system.kind} system")
    c = np.asarray(reference, dtype=float)
    # Twists at the reference point (velocity of c; world axes).
    at_c = system.basis().transformed(pin.SE3(np.eye(3), c).inverse(), "at reference")
    P = at_c.matrix
    k = P.shape[1]
    W = P[3:6, :]
    r = _rank(W, tol)
    trans = P @ _null(W, tol) if k else np.zeros((6, 0))
    T = _aligned_basis(trans[0:3, :])
    motions: list[FreeMotion] = []
    for w in _aligned_basis(W, tol).T:
        y = np.linalg.lstsq(W, w, rcond=None)[0]
        twist = P @ y
        v = _least_pitch(twist[0:3], w, T)
        g = screw_geometry(np.concatenate([v, twist[3:6]]), "twist")
        kind = "rotation" if g.pitch == 0.0 else "screw"
        motions.append(FreeMotion(kind, g.direction, c + g.point, g.pitch))
    for d in T.T:
        motions.append(FreeMotion("translation", d, None, math.inf))
    return tuple(motions), f"{r}R{k - r}T"


def _least_pitch(v0: np.ndarray, w: np.ndarray, T: np.ndarray) -> np.ndarray:
    """v = v0 + T a of least |w.v| (zero if T allows), then of least norm (T orthonormal)."""
    if T.shape[1] == 0:
        return v0
    a = -T.T @ v0
    g = T.T @ w
    if float(g @ g) > MOTION_TOL**2:
        a = a + g * (-float(w @ v0) - float(g @ a)) / float(g @ g)
    return v0 + T @ a


# -- the analysis --------------------------------------------------------------------
def platform_twist_system(
    mechanism: ModelLike, q: np.ndarray, platform: str | None = None, tol: float = RANK_TOL
) -> ScrewSystem:
    """The platform's instantaneous twist system at closed q: J_e(world) null(J), ranked
    at [`rsrkit.core.analysis.singularity.rank_tolerance`][] (mechanism, tol)."""
    cl = closed_loop_of(mechanism)
    q = check_closed_configuration(cl, q)
    tol = rank_tolerance(cl, tol)
    choice = choose_platform(cl, platform)
    N = _null(cl.solver.constraint_jacobian(q), tol)
    Je = platform_jacobian(cl, q, choice.frame_id, pin.WORLD)
    return ScrewSystem(column_basis(Je @ N, tol), "twist", "world")


def _loop_path(model: pin.Model, a: int, b: int) -> list[int]:
    """Tree joints on the path between joints a and b (excluding their common part)."""
    sa, sb = set(model.supports[a]), set(model.supports[b])
    return sorted(j for j in sa ^ sb if j != 0)


def grubler_count(
    mechanism: ModelLike, q: np.ndarray, mobility: int, tol: float = RANK_TOL
) -> GrublerCount:
    """The Grübler-Kutzbach count (spatial and with per-loop orders) beside ``mobility``;
    the loop orders ranked at [`rsrkit.core.analysis.singularity.rank_tolerance`][]
    (mechanism, tol)."""
    cl = closed_loop_of(mechanism)
    tol = rank_tolerance(cl, tol)
    model = cl.model
    free_flyers = [
        j for j in range(1, model.njoints) if model.joints[j].shortname() == "JointModelFreeFlyer"
    ]
    n3 = sum(1 for c in cl.closures if c.type == "3d")
    n6 = sum(1 for c in cl.closures if c.type == "6d")
    ncpl = len(cl.couplings)
    bodies = model.njoints - n6
    joints = model.njoints - 1 - len(free_flyers) + n3
    freedoms = model.nv - 6 * len(free_flyers) + 3 * n3
    spatial = 6 * (bodies - joints - 1) + freedoms - ncpl
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    orders = []
    for c in cl.closures:
        path = _loop_path(model, c.joint_a, c.joint_b)
        twists = joint_twists(model, data, q, path)
        if c.type == "3d":
            twists = twists.union(
                spherical_twists((data.oMi[c.joint_a] * c.placement_a).translation)
            )
        orders.append(twists.rank(tol))
    order_count = model.nv + 3 * n3 - sum(orders) - ncpl
    reason = ""
    if spatial != mobility:
        rows = cl.solver.loop_rows + ncpl
        rank = model.nv - mobility
        parts = [
            f"the rank count is {mobility} = nv {model.nv} - rank {rank}, Grübler's {spatial} "
            f"assumes all {rows} constraint rows independent, but {rows - rank} of them "
            "depend on the others"
        ]
        low = [k + 1 for k, lam in enumerate(orders) if lam < 6]
        if low:
            parts.append(
                f"loops {low} move in screw systems of order {[orders[k - 1] for k in low]} "
                f"(planar or spherical): counted with each loop's order, sum f - sum lambda "
                f"= {order_count}" + (" agrees" if order_count == mobility else "")
            )
        if order_count != mobility:
            parts.append("the rest is a special (singular or overconstrained) geometry")
        reason = "; ".join(parts)
    return GrublerCount(
        bodies, joints, freedoms, ncpl, spatial, tuple(orders), order_count, mobility, reason
    )


def parasitic_motion(
    mechanism: ModelLike,
    q: np.ndarray,
    reference_q: np.ndarray | None = None,
    platform: str | None = None,
    tol: float = RANK_TOL,
) -> ParasiticMotion:
    """Displacement along non-free directions since ``reference_q`` (default home); the
    free directions those of [`platform_twist_system`][] (mechanism, q, platform, tol)."""
    cl = closed_loop_of(mechanism)
    q = check_closed_configuration(cl, q)
    ref = check_closed_configuration(cl, reference_q)
    tol = rank_tolerance(cl, tol)
    motion_tol = max(MOTION_TOL, tol)  # no angular part resolved below the rank tolerance
    choice = choose_platform(cl, platform)
    data = cl.model.createData()
    poses = []
    for x in (ref, q):
        pin.framesForwardKinematics(cl.model, data, x)
        poses.append(data.oMf[choice.frame_id].copy())
    ref_pose, pose = poses
    twists = platform_twist_system(cl, ref, platform, tol)
    motions, _ = free_motions(twists, ref_pose.translation, motion_tol)
    rot = np.column_stack([m.axis for m in motions if m.kind != "translation"] or [np.zeros(3)])
    tra = np.column_stack([m.axis for m in motions if m.kind == "translation"] or [np.zeros(3)])
    dp = pose.translation - ref_pose.translation
    rho = pin.log3(pose.rotation @ ref_pose.rotation.T)
    here, _ = free_motions(
        platform_twist_system(cl, q, platform, tol), pose.translation, motion_tol
    )
    t_here = [m.axis for m in here if m.kind == "translation"]
    T = np.column_stack(t_here) if t_here else np.zeros((3, 0))
    rate = 0.0
    for m in here:
        if m.kind == "translation":
            continue
        v = pin.SE3(np.eye(3), m.point - pose.translation).act(pin.Motion(m.pitch * m.axis, m.axis))
        lin = v.linear - T @ (T.T @ v.linear)
        rate = max(rate, float(np.linalg.norm(lin)))
    rate = 0.0 if rate <= tol * max(1.0, float(np.linalg.norm(pose.translation))) else rate
    return ParasiticMotion(
        translation=dp - tra @ (tra.T @ dp),
        rotation=rho - rot @ (rot.T @ rho),
        rate=rate,
    )


def mobility(
    mechanism: ModelLike,
    q: np.ndarray | None = None,
    platform: str | None = None,
    tol: float | None = None,
) -> MobilityReport:
    """The DOF analysis of ``mechanism`` at the closed configuration q (default: home).

    Args:
        mechanism: any loaded mechanism (or its closed-loop model).
        q: a closed configuration (nq); ``mech.forward_kinematics(motors).q`` gives one.
        platform: frame whose motion is "the platform's" (default: see
            [`rsrkit.core.analysis.end_effector`][]).
        tol: relative singular-value tolerance of every rank (default 1e-9, at most
            [`rsrkit.core.analysis.singularity.MAX_RANK_TOL`][]), raised to the model's
            closure tolerance when that is looser
            ([`rsrkit.core.analysis.singularity.rank_tolerance`][]; the report's
            ``rank_tolerance``, and a warning when a ``tol`` given was raised).
    """
    cl = closed_loop_of(mechanism)
    q = check_closed_configuration(cl, q)
    asked = tol
    tol = rank_tolerance(cl, asked)
    model = cl.model
    choice = choose_platform(cl, platform)
    J = cl.solver.constraint_jacobian(q)
    rows = J.shape[0]
    rank = _rank(J, tol)
    N = _null(J, tol)
    mob = N.shape[1]
    Je = platform_jacobian(cl, q, choice.frame_id, pin.WORLD)
    platform_twists = ScrewSystem(column_basis(Je @ N, tol), "twist", "world")
    Sm = N[cl.motors.v, :]
    independent = _rank(Sm, tol)
    locked = N @ _null(Sm, tol) if Sm.size else N
    locked_dof = _rank(Je @ locked, tol)
    idle = _null(np.vstack([Sm, Je @ N]), tol).shape[1] if mob else 0
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    centre = data.oMf[choice.frame_id].translation
    motions, kind = free_motions(platform_twists, centre, max(MOTION_TOL, tol))
    near = near_mobility(cl, J, tol)
    warnings: tuple[str, ...] = ()
    if asked is not None and asked < tol:
        warnings += (
            f"rank tolerance {asked:.3g} asked for, below the model's closure tolerance "
            f"{cl.tolerance:.3g}: the ranks use {tol:.3g}, as a configuration closed to that "
            "relative tolerance gives Jacobians known only to that size",
        )
    if near.mobility != mob:
        warnings += (
            f"mobility {mob} exactly, {near.mobility} within the relative tolerance "
            f"{near.tolerance:.3g}: {len(near.singular_values)} constraint direction(s) "
            f"redundant only within it (singular values "
            f"{', '.join(f'{v:.3g}' for v in near.singular_values)} of the largest; motions of "
            f"{'; '.join(', '.join(d) for d in near.directions)}), as CAD-rounded models give",
        )
    return MobilityReport(
        name=cl.name,
        q=q,
        platform=choice,
        nv=model.nv,
        constraint_rows=rows,
        constraint_rank=rank,
        rank_tolerance=tol,
        redundant_constraints=rows - rank,
        couplings=len(cl.couplings),
        mobility=mob,
        platform_dof=platform_twists.size,
        motion_type=kind,
        free_motions=motions,
        platform_twists=platform_twists,
        motors=len(cl.actuation.motors),
        independent_motors=independent,
        motor_locked_dof=locked_dof,
        idle_motions=idle,
        actuation_ok=independent == len(cl.actuation.motors) and locked_dof == 0,
        grubler=grubler_count(cl, q, mob, tol),
        singularity=singularity_measures(cl, q, platform, tol=tol),
        parasitic=parasitic_motion(cl, q, None, platform, tol),
        end_effectors=tuple(cl.end_effectors),
        near=near,
        warnings=warnings,
    )


def near_mobility(cl: ClosedLoopModel, J: np.ndarray, tol: float = RANK_TOL) -> NearMobility:
    """The mobility of ``cl`` within a geometric tolerance from its constraint Jacobian J
    (rows x nv) at a closed q: the relative tolerance is [`NEAR_RANK_TOL`][] or the
    exact rank's, the looser; the exact rank's is
    [`rsrkit.core.analysis.singularity.rank_tolerance`][] (cl, tol), at least the
    model's closure tolerance."""
    tol = rank_tolerance(cl, tol)
    near_tol = max(NEAR_RANK_TOL, tol)
    nv = J.shape[1]
    if J.shape[0] == 0:
        return NearMobility(near_tol, nv, (), ())
    _, s, vt = np.linalg.svd(J, full_matrices=True)
    top = max(1.0, float(s[0]))
    rel = s / top
    exact = int(np.count_nonzero(rel > tol))
    within = int(np.count_nonzero(rel > near_tol))
    names = list(cl.model.names)
    owner = {}
    for j in range(1, cl.model.njoints):
        joint = cl.model.joints[j]
        for k in range(joint.idx_v, joint.idx_v + joint.nv):
            owner[k] = names[j]
    directions = []
    for k in range(within, exact):
        v = np.abs(vt[k])
        order = [int(i) for i in np.argsort(-v, kind="stable") if v[i] >= 0.25 * v.max()]
        directions.append(tuple(dict.fromkeys(owner[i] for i in order[:4])))
    return NearMobility(
        near_tol,
        nv - within,
        tuple(float(x) for x in rel[within:exact]),
        tuple(directions),
    )
