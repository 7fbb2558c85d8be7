"""Inverse dynamics of a closed chain: the motor torques (and loop forces) behind a motion.

For a motion (q, v, a) that keeps the loops closed, the tree's equations of motion
M(q) a + h(q, v) + D v = S^T tau + J^T lambda + G^T mu, with

- tau_tree = M a + h + D v = ``pin.rnea(q, v, a)`` plus the joints' viscous damping
  (``model.damping``, [`rsrkit.core.dynamics.damping`][]; gravity included, payloads as
  point masses on a copy of the model),
- S the motor selection (tau: motor torques [N m] or forces [N]),
- J the loop constraint Jacobian (Pinocchio 4.1's point / frame anchors: lambda is what the
  loops transmit), G the coupling rows (mu: the couplings' torques),

are solved for x = (tau, lambda, mu) as the linear system [S^T J^T G^T] x = tau_tree. Where
the loops are redundant (a planar loop closed in 6d) the loop forces are statically
indeterminate and the minimum-norm ones are returned (along the Jacobian's column space
at its generic rank, [`force_basis`][rsrkit.core.solve.conditioning.force_basis]: a
redundant row left as round-off carries none; the norm is that of the unknowns each
weighted by its column's norm, so that forces and torques weigh alike, not that of the
plain forces); the motor torques stay unique unless the motors themselves are
redundant (``torque_unique`` False: loop rows that load the motors alone, as
pybullet_minitaur's out-of-plane rows, its legs planar only to 9e-5 rad), when the least
torques |tau| of every balancing solution are returned, and with them the least loop
forces |lambda / w| ([`_least_torques`][], w the row weights: a force counted as its
moment at the mechanism's size). A load the motors and loops cannot balance (gravity on a
freedom no motor drives: a rod spinning about an axis off its centre of mass) leaves a
residual, ``unbalanced``; above the tolerance it raises [`UnderactuatedError`][] naming
the loaded joints.

Every answer is re-checked: the residual of the equations of motion, and, where the torques
are unique and balanced, against the reduced (virtual-work) form tau = T^T tau_tree with
T = dq/d(motors) the closed-loop tangent (J T = 0 and S T = I give T^T S^T tau = tau).
Both rest on the passive block of J, and the loop forces grow as the load over its
reciprocal condition: below [`SINGULAR_RCOND`][rsrkit.core.solve.forward.SINGULAR_RCOND]
(1e-6) they are refused ([`SingularityError`][]) even where a model's own, lower
threshold admits its kinematics (which their closure residual re-checks; forces have no
such check). Example-robot-data's Cassie (threshold 1e-8, reciprocal condition 1.3e-7 at
every pose: its knee-spring loops sit 5 digits from a singular position) gave 1.3e7 N in a
knee-spring loop at home with ``idle="free"``, and its joint placements moved by 1e-10 m
or rad changed its torques by up to 1.5e-4 of their size.

[`closed_loop_motion`][] builds a consistent (q, v, a) from motor values, velocities and
accelerations: q by forward kinematics, v = T dm, and a = T ddm + c where the drift c (with
no motor part) cancels the loops' velocity-product acceleration, J c = -Jdot v (Pinocchio's
``constraint_acceleration_error`` at a = 0).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..._validate import brief, finite_scalar, finite_vector
from ...errors import ParameterError, SingularityError, UnderactuatedError
from ..frames import frame_id
from ..loops import constraint_datas, is_prismatic
from ..model.closed_loop import ClosedLoopModel, ModelLike, closed_loop_of
from ..model.configuration import (
    check_closed,
    check_configuration,
    check_frames,
    joint_of_velocity,
)
from ..solve import structure
from ..solve.conditioning import analyse_passive, force_basis
from ..solve.forward import SINGULAR_RCOND, ForwardSolution, forward_kinematics, singular_loops
from ..solve.options import FKOptions
from .damping import viscous_damping

__all__ = [
    "IDLE",
    "TOLERANCE",
    "UNCHECKED",
    "ClosedChainForces",
    "ClosedLoopMotion",
    "Payload",
    "closed_loop_motion",
    "gravity_compensation",
    "inverse_dynamics",
    "loop_drift",
]

#: Relative tolerance of the checks: consistency of (q, v, a) with the loops, the residual of
#: the equations of motion, and the agreement with the reduced form.
TOLERANCE = 1e-8
#: How idle freedoms are treated (``inverse_dynamics``).
IDLE = ("fixed", "free")
#: The advice of a refusal for ill-conditioned loop forces (``rsrkit.cli.advice`` says
#: it as it applies on the command line).
UNCHECKED = "check_singularity=False returns them unchecked"


@dataclass(frozen=True)
class Payload:
    """A point mass carried by a frame.

    Attributes:
        frame: frame name.
        mass: [kg], > 0.
        offset: centre of mass in the frame's axes, from its origin [m].
    """

    frame: str
    mass: float
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        if not isinstance(self.frame, str) or not self.frame:
            raise ParameterError(f"payload frame must be a frame name, got {self.frame!r}")
        mass = finite_scalar(self.mass, "payload mass", "kg", low=0.0, low_open=True)
        offset = finite_vector(self.offset, "payload offset", 3, "m")
        object.__setattr__(self, "mass", mass)
        object.__setattr__(self, "offset", tuple(float(v) for v in offset))


@dataclass(frozen=True, eq=False)
class ClosedChainForces:
    """Motor torques and constraint forces of a closed chain at one state.

    Attributes:
        torque: (motors,) motor torques [N m] (forces [N] for prismatic motors), in
            ``name_mot`` order.
        loop_forces: per loop, what it transmits: (3,) the force [N] on frame B's body at
            frame B's origin (``3d``), or (6,) force [N] then moment [N m] (``6d``), in frame
            A's axes; frame A's body feels the opposite.
        coupling_forces: (couplings,) torque [N m] (or force [N]) of each coupling on its
            follower joint; its leader feels -multiplier times it.
        tree_torque: (nv,) M a + h + D v: the generalized forces the motion needs [N m or N].
        unbalanced: largest generalized force that neither the motors nor the loops supply
            [N m or N] (zero up to round-off when the motion is feasible).
        balanced: unbalanced is within the tolerance.
        torque_unique: the motor torques are determined (no redundant motors).
        indeterminate: number of independent constraint-force combinations left free
            (redundant loop rows, or redundant motors); the minimum-norm forces are
            returned (with redundant motors, the least torques first: module docstring).
        rcond: reciprocal condition of the passive block (0: forward singularity).
        acceleration: (nv,) the acceleration the forces produce: the given one, plus with
            ``idle="free"`` the idle freedoms' own acceleration.
        idle_acceleration: (idle,) that acceleration along each idle freedom (an
            orthonormal basis of the passive motions the motors do not fix) [rad/s^2 or
            m/s^2]; empty with ``idle="fixed"``.
    """

    torque: np.ndarray
    loop_forces: tuple[np.ndarray, ...]
    coupling_forces: np.ndarray
    tree_torque: np.ndarray
    unbalanced: float
    balanced: bool
    torque_unique: bool
    indeterminate: int
    rcond: float
    acceleration: np.ndarray
    idle_acceleration: np.ndarray


@dataclass(frozen=True, eq=False)
class ClosedLoopMotion:
    """A state on the closed-loop manifold built from motor values and their derivatives.

    Attributes:
        q: (nq,) closed configuration.
        v: (nv,) velocity [rad/s or m/s] tangent to the loops (J v = 0).
        a: (nv,) acceleration [rad/s^2 or m/s^2] that keeps them closed (J a + Jdot v = 0).
        forward: the forward-kinematics solution at q (warm start for the next state).
    """

    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    forward: ForwardSolution


class _Workspace:
    """A model (with the payloads as point masses) and the datas this module works in."""

    def __init__(self, cl: ClosedLoopModel, payloads: Sequence[Payload]):
        self.cl = cl
        self.model = _with_payloads(cl, payloads)
        self.data = self.model.createData()
        self.constraints = cl.solver.constraint_models
        self.datas = constraint_datas(self.constraints)
        self.G = cl.solver.coupling_matrix

    def _calc(self) -> list:
        out = []
        for cm, cd in zip(self.constraints, self.datas, strict=True):
            cm.calc(self.model, self.data, cd)
            out.append(cd.extract())
        return out

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """Loop rows over coupling rows, (rows, nv)."""
        if not len(self.constraints):
            return self.G.copy()
        pin.computeJointJacobians(self.model, self.data, q)
        self._calc()
        J = pin.getConstraintsJacobian(self.model, self.data, self.constraints, self.datas)
        return np.vstack([J, self.G])

    def drift(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Jdot v, (rows,): the loops' acceleration at a = 0 (zero on coupling rows)."""
        rows = [np.zeros(self.G.shape[0])]
        if len(self.constraints):
            pin.forwardKinematics(self.model, self.data, q, v, np.zeros(self.model.nv))
            rows.insert(0, np.concatenate([e.constraint_acceleration_error for e in self._calc()]))
        return np.concatenate(rows)

    @functools.cached_property
    def damping(self) -> np.ndarray:
        """(nv,) the joints' viscous damping, checked where a motion needs it."""
        return viscous_damping(self.cl)

    def tree_torque(self, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        """M a + h + D v (rnea leaves the damping out; at rest it plays no part)."""
        tau = np.array(pin.rnea(self.model, self.data, q, v, a))
        return tau + self.damping * v if v.any() else tau

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        M = np.array(pin.crba(self.model, self.data, q))
        return np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle


def _with_payloads(cl: ClosedLoopModel, payloads: Sequence[Payload]) -> pin.Model:
    if isinstance(payloads, Payload):
        payloads = (payloads,)
    if not isinstance(payloads, (list, tuple)) or not all(isinstance(p, Payload) for p in payloads):
        raise ParameterError(f"payloads must be a list of Payload objects, got {brief(payloads)}")
    if not payloads:
        return cl.model
    model = pin.Model(cl.model)
    for p in payloads:
        (name,) = check_frames(cl, [p.frame])
        frame = model.frames[frame_id(model, name)]
        lever = frame.placement.act(np.asarray(p.offset))
        point = pin.Inertia(p.mass, lever, np.zeros((3, 3)))
        model.inertias[frame.parentJoint] = model.inertias[frame.parentJoint] + point
    return model


def _vector(cl: ClosedLoopModel, value: object, name: str) -> np.ndarray:
    return finite_vector(value, name, cl.nv)


def _check_state(ws: _Workspace, q, v, a, J: np.ndarray, tol: float) -> None:
    """q closed, v tangent, a consistent, all relative to the sizes involved."""
    cl = ws.cl
    w = structure.row_weights(cl)
    check_closed(cl, q, tol)
    Jw = J * w[:, None]
    size = float(np.linalg.norm(Jw, 2)) if Jw.size else 0.0
    vel = float(np.abs(Jw @ v).max(initial=0.0))
    if vel > tol * (size * float(np.abs(v).max(initial=0.0)) + 1e-300):
        raise ParameterError(
            f"v is not tangent to the closed loops of {cl.name}: |J v| = {vel:.3g} (per "
            "unit size); use v = T dm with T the forward solution's tangent"
        )
    gamma = ws.drift(q, v) * w
    acc = float(np.abs(Jw @ a + gamma).max(initial=0.0))
    scale = size * float(np.abs(a).max(initial=0.0)) + float(np.abs(gamma).max(initial=0.0))
    if acc > tol * (scale + 1e-300):
        raise ParameterError(
            f"a does not keep the loops of {cl.name} closed: |J a + Jdot v| = {acc:.3g} (per "
            "unit size); closed_loop_motion builds a consistent one"
        )


def inverse_dynamics(
    mechanism: ModelLike,
    q: object,
    v: object,
    a: object,
    *,
    payloads: Sequence[Payload] = (),
    idle: str = "fixed",
    tol: float = TOLERANCE,
    raise_on_failure: bool = True,
    check_singularity: bool = True,
    _workspace: _Workspace | None = None,
) -> ClosedChainForces:
    """Motor torques and loop forces that produce the motion (q, v, a) (module docstring).

    Args:
        mechanism: any mechanism (or its closed-loop model).
        q: (nq,) a closed configuration (e.g. ``forward_kinematics(...).q``).
        v: (nv,) velocity tangent to the loops [rad/s or m/s, Pinocchio's tangent space].
        a: (nv,) acceleration keeping the loops closed [rad/s^2 or m/s^2].
        payloads: point masses carried by frames (weight and inertia).
        idle: ``fixed``: ``a`` is the motion, idle freedoms included (a load on them that
            no motor balances is an error); ``free``: the idle freedoms (passive motions
            the motors do not fix, such as a rod spinning between two ball joints) take
            the acceleration the dynamics gives them, added to ``a``.
        tol: relative tolerance of the consistency checks and of the balance.
        raise_on_failure: raise UnderactuatedError when the load cannot be balanced
            (else return ``balanced=False``).
        check_singularity: raise SingularityError at a forward singularity, where the
            loop forces are unbounded (the passive block's reciprocal condition below the
            model's ``singular_rcond``), and where they are ill-conditioned (below
            ``SINGULAR_RCOND``, 1e-6, for a model whose own threshold is lower).
    """
    cl = closed_loop_of(mechanism)
    tol = finite_scalar(tol, "tol", low=1e-15, high=1e-2)
    if not isinstance(idle, str) or idle not in IDLE:
        raise ParameterError(f"idle must be one of {', '.join(IDLE)}, got {idle!r}")
    ws = _workspace or _Workspace(cl, payloads)
    q = check_configuration(cl, q)
    v, a = _vector(cl, v, "v"), _vector(cl, a, "a")
    J = ws.jacobian(q)
    _check_state(ws, q, v, a, J, tol)
    b = ws.tree_torque(q, v, a)
    N = structure.idle_basis(cl, J) if idle == "free" else np.zeros((cl.nv, 0))
    MN = ws.mass_matrix(q) @ N if N.size else N
    return _solve(ws, q, a, J, b, MN, N, tol, raise_on_failure, check_singularity)


def gravity_compensation(
    mechanism: ModelLike,
    q: object,
    *,
    payloads: Sequence[Payload] = (),
    tol: float = TOLERANCE,
    raise_on_failure: bool = True,
    check_singularity: bool = True,
) -> ClosedChainForces:
    """Motor torques [N m or N] (and loop forces) that hold the closed configuration q at
    rest against gravity (and the payloads' weight)."""
    cl = closed_loop_of(mechanism)
    zero = np.zeros(cl.nv)
    return inverse_dynamics(
        cl,
        q,
        zero,
        zero,
        payloads=payloads,
        tol=tol,
        raise_on_failure=raise_on_failure,
        check_singularity=check_singularity,
    )


def _solve(ws: _Workspace, q, a, J, b, MN, N, tol, raise_on_failure, check_singularity):
    cl = ws.cl
    block = structure.passive(cl)
    nm, nv = cl.motors.v.size, cl.nv
    S = np.zeros((nm, nv))
    S[np.arange(nm), cl.motors.v] = 1.0
    w = structure.row_weights(cl)
    weighted = J * w[:, None]
    # The loop and coupling forces that do work: a redundant row combination is round-off,
    # not zero (2e-10 of the largest row in cassie_v2's left pitch-rod loop at home), and a
    # force along it, doing no work, carried that round-off's motor part into the torques
    # (2.7e-4 N m there, against torques of 1.8 N m).
    Y = force_basis(weighted)
    # the torques are unique unless some loop rows involve the motors alone (redundant
    # motors): then the whole Jacobian has a higher rank than its passive block
    torque_unique = Y.shape[1] == block.rank
    # unknowns: tau, the loop and coupling forces (lambda, mu) as z along Y, then the idle
    # accelerations alpha: S^T tau + J^T (w Y z) - M N alpha = M a + h
    A = np.hstack([S.T, weighted.T @ Y, -MN])
    norms = np.linalg.norm(A, axis=0)
    # unit columns; a column that is round-off is a zero column, not one to blow up
    scale = np.where(norms > 1e-12 * float(norms.max(initial=0.0)), norms, np.inf)
    U, s, Vt = np.linalg.svd(A / scale, full_matrices=True)
    # rank([S^T J^T]) = motors + rank of the passive block: its generic rank, as in
    # forward kinematics (a relative threshold would keep near-null directions of badly
    # scaled models and add garbage along them)
    rank = min(nm + block.rank + N.shape[1], int(np.count_nonzero(s > 0.0)))
    y = Vt[:rank].T @ ((U[:, :rank].T @ b) / s[:rank]) / scale
    rows, k = J.shape[0], Y.shape[1]
    if not torque_unique:
        y = _least_torques(y, Vt[rank:].T / scale[:, None], nm, k)
    transmitted = w * (Y @ y[nm : nm + k])  # lambda and mu
    x = np.concatenate([y[:nm], transmitted, y[nm + k :]])  # tau, lambda and mu, alpha
    indeterminate = nm + rows + N.shape[1] - rank  # free force combinations
    A = np.hstack([S.T, J.T, -MN])
    supplied = A @ x
    r = supplied - b
    size = max(float(np.abs(b).max(initial=0.0)), float(np.abs(supplied).max(initial=0.0)))
    unbalanced = float(np.abs(r).max(initial=0.0))
    balanced = unbalanced <= tol * max(size, 1e-300) or unbalanced == 0.0
    analysis = analyse_passive(block, weighted, nv)
    if check_singularity and analysis.rcond < cl.singular_rcond and block.passive_v.size:
        raise SingularityError(
            f"{cl.name} is at a forward singularity (reciprocal condition "
            f"{analysis.rcond:.2e} < {cl.singular_rcond:g}): the loop forces are unbounded",
            analysis.rcond,
        )
    if not balanced and raise_on_failure:
        raise UnderactuatedError(
            f"the motors of {cl.name} cannot balance this load: {unbalanced:.3g} N m (or N) "
            f"is left on joints no motor drives ({_loaded(cl, r)}); such a state is not "
            "an equilibrium or a feasible motion of the closed chain",
            unbalanced,
            _loaded_names(cl, r),
        )
    tau = x[:nm]
    alpha = x[nm + rows :]
    if balanced and torque_unique:
        reduced = analysis.tangent.T @ (b + MN @ alpha)
        gap = float(np.abs(reduced - tau).max(initial=0.0))
        if gap > 1e3 * tol * max(size, 1e-300) and gap > 0.0:
            raise SingularityError(
                f"the torques of {cl.name} from the equations of motion and from virtual "
                f"work differ by {gap:.3g} N m (reciprocal condition {analysis.rcond:.2e}): "
                "too close to a singularity to trust",
                analysis.rcond,
            )
    forces, start = [], nm
    for c in cl.closures:
        forces.append(x[start : start + c.rows].copy())
        start += c.rows
    if check_singularity and analysis.rcond < SINGULAR_RCOND and block.passive_v.size:
        raise _ill_conditioned(cl, q, J, analysis.rcond, forces, x[start : nm + rows])
    return ClosedChainForces(
        torque=tau.copy(),
        loop_forces=tuple(forces),
        coupling_forces=x[start : nm + rows].copy(),
        tree_torque=b + MN @ alpha,
        unbalanced=unbalanced,
        balanced=balanced,
        torque_unique=torque_unique,
        indeterminate=int(indeterminate),
        rcond=analysis.rcond,
        acceleration=a + N @ alpha,
        idle_acceleration=alpha.copy(),
    )


def _least_torques(y: np.ndarray, Z: np.ndarray, nm: int, k: int) -> np.ndarray:
    """Of the solutions y + Z c ((tau, z, alpha), Z: the null directions), the one of least
    |tau| [N m, N], then of least |z| (= |lambda / w|, Y orthonormal) among those: with
    redundant motors the least effort, not the least norm of tau and z together, which
    can balance large opposite torques by loop forces (pybullet_minitaur with 2 kg on a
    lower leg: 32.1 and 31.6 N m where 0.60 and 0.026 do)."""
    if not Z.size:
        return y
    Zt = Z[:nm]
    c = -np.linalg.lstsq(Zt, y[:nm], rcond=None)[0]
    _, s, Vt = np.linalg.svd(Zt, full_matrices=True)
    kept = int(np.count_nonzero(s > 1e-12 * float(s.max(initial=0.0))))
    P = Vt[kept:].T  # moves of c that keep tau
    if P.size:
        Zf = Z[nm : nm + k] @ P
        c = c - P @ np.linalg.lstsq(Zf, y[nm : nm + k] + Z[nm : nm + k] @ c, rcond=None)[0]
    return y + Z @ c


def _ill_conditioned(
    cl: ClosedLoopModel, q, J, rcond: float, forces, coupling_forces
) -> SingularityError:
    """The refusal of loop forces solved through a passive block whose reciprocal
    condition ``rcond`` lies between the model's own threshold and SINGULAR_RCOND."""
    loops = singular_loops(cl, J)
    largest = _largest_forces(cl, forces, coupling_forces)
    where = f" (here {largest})" if largest else ""
    return SingularityError(
        f"the loop forces of {cl.name} are ill-conditioned: reciprocal condition {rcond:.2e} < "
        f"{SINGULAR_RCOND:g} (the model's own threshold {cl.singular_rcond:g} admits its "
        f"kinematics, not its forces); they grow as the load over it{where} and the torques "
        f"are solved with them; {cl.family.describe_loops(loops)}; {UNCHECKED}",
        rcond,
        loops,
        q,
    )


def _largest_forces(cl: ClosedLoopModel, forces, coupling_forces) -> str:
    """The largest transmitted loads, each in its unit, as words ("" with none): the
    largest force [N] of a loop (a point loop's three rows, a 6d loop's first three), the
    largest moment [N m] of a 6d loop (its last three rows: a 6d loop transmits a wrench,
    force then moment), and the largest coupling load (the torque [N m] on a revolute
    follower, the force [N] on a prismatic one)."""
    parts = []
    if forces:
        norms = [float(np.linalg.norm(f[:3])) for f in forces]
        k = int(np.argmax(norms))
        force = f"the largest loop force is {norms[k]:.2g} N"
        moments = [
            (float(np.linalg.norm(f[3:6])), j)
            for j, (f, c) in enumerate(zip(forces, cl.closures, strict=True))
            if c.type == "6d"
        ]
        if moments:
            moment, m = max(moments)
            moment_text = f"the largest loop moment {moment:.2g} N m"
            if m == k:
                parts.append(f"{force} and {moment_text}, both at {cl.closures[k].name}")
            else:
                parts.append(
                    f"{force}, at {cl.closures[k].name}, and {moment_text}, at "
                    f"{cl.closures[m].name}"
                )
        else:
            parts.append(f"{force}, at {cl.closures[k].name}")
    if len(coupling_forces):
        i = int(np.argmax(np.abs(coupling_forces)))
        c = cl.solver.couplings[i]
        prismatic = is_prismatic(cl.model.joints[cl.model.getJointId(c.follower)])
        load = "force" if prismatic else "torque"
        parts.append(
            f"the largest coupling {load} {abs(float(coupling_forces[i])):.2g} "
            f"{'N' if prismatic else 'N m'}, on {c.follower}"
        )
    return "; ".join(parts)


def _loaded_names(cl: ClosedLoopModel, r: np.ndarray) -> tuple[str, ...]:
    order = np.argsort(-np.abs(r))
    names = []
    for iv in order[:3]:
        if abs(r[iv]) <= 0.1 * abs(r[order[0]]):
            break
        names.append(joint_of_velocity(cl.model, int(iv)))
    return tuple(names)


def _loaded(cl: ClosedLoopModel, r: np.ndarray) -> str:
    return ", ".join(_loaded_names(cl, r)) or "?"


def loop_drift(mechanism: ModelLike, q: object, v: object) -> np.ndarray:
    """Jdot v at (q, v): the loops' acceleration when a = 0, loop rows then coupling rows
    (zeros) [m/s^2 or rad/s^2]."""
    cl = closed_loop_of(mechanism)
    q = check_configuration(cl, q)
    return _Workspace(cl, ()).drift(q, _vector(cl, v, "v"))


def closed_loop_motion(
    mechanism: ModelLike,
    motors: Sequence[float] | np.ndarray,
    velocity: object,
    acceleration: object,
    *,
    q0: np.ndarray | ForwardSolution | None = None,
) -> ClosedLoopMotion:
    """The closed state with the motors at ``motors`` [rad or m], moving at ``velocity``
    [rad/s or m/s] with ``acceleration`` [rad/s^2 or m/s^2] (``name_mot`` order); idle
    freedoms get no velocity and no acceleration of their own (minimum-norm)."""
    cl = closed_loop_of(mechanism)
    n = len(cl.actuation.motors)
    dm = finite_vector(velocity, "motor velocity", n, "rad/s or m/s")
    ddm = finite_vector(acceleration, "motor acceleration", n, "rad/s^2 or m/s^2")
    fk = forward_kinematics(cl, motors, FKOptions(q0=q0), cl.family.solution)
    T = fk.tangent
    v = T @ dm
    ws = _Workspace(cl, ())
    weights = structure.row_weights(cl)
    gamma = ws.drift(fk.q, v) * weights
    J = ws.jacobian(fk.q) * weights[:, None]
    c = np.zeros(cl.nv)
    passive = structure.passive(cl).passive_v
    if passive.size and gamma.size:
        c[passive] = structure.step_solver(cl)(J[:, passive], -gamma)
    return ClosedLoopMotion(fk.q, v, T @ ddm + c, fk)
