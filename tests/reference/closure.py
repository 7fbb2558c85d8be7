"""Independent reference for loop closure and mobility of extended-URDF model folders.

This module shares no code with rsrkit: it imports only numpy, scipy, pinocchio, yaml
and the standard library, and it reads the folder (``robot.urdf`` + ``robot.yaml``)
itself.  It is deliberately plain (finite differences, ``scipy.optimize.least_squares``,
an SVD) so that it can be trusted as a second opinion on rsrkit's loader, closure solver
and mobility analysis.

What it does, in order:

* :func:`load_reference` builds the Pinocchio tree with ``pin.buildModelFromUrdf``
  (fixed base unless asked otherwise) and, when the sidecar has ``joint_name`` /
  ``joint_type``, rebuilds the tree with those joints replaced the way Gepetto's loader
  replaces them (docs/extended_urdf.md): ``SPHERICAL`` -> one spherical joint at the
  joint's placement, ``UJOINT_AB`` -> a revolute about the joint frame's A axis at the
  joint's placement followed by a revolute about B at the identity (the child body and
  frames hang on the second; unlike Gepetto's loader, the replaced joint's own frame
  keeps its name, on the second joint), ``FIXED`` -> the joint is locked at its neutral
  value (by name, so it does not matter where UJOINTs added joints).
  Any other type raises :class:`UnsupportedFeature`; a ``joint_name`` that names no
  URDF joint is skipped and listed (Gepetto's loader skips it silently).  Loop frames
  are looked up by name, the link (BODY) frame first, else any frame of that name (a
  joint's or a fixed joint's).  Loop types are ``3d``/``6d`` in either case.
* :func:`loop_residual` evaluates the loops from ``data.oMf``: ``3d`` -> difference of
  the two frame origins in the world frame; ``6d`` -> that difference and
  ``log3(Ra^T Rb)``.
* :func:`close_loops` holds the motors at given values and solves the loops on the
  passive coordinates with ``least_squares``; the unknowns are a tangent vector on the
  passive velocity indices, mapped to a configuration with ``pin.integrate`` from a
  reference configuration (so free-flyer and spherical joints are handled on their Lie
  group); :func:`assemble` does the same with every coordinate free, motors included.
* :func:`mobility` differentiates the residual by central differences through
  ``pin.integrate`` and counts the rank of that Jacobian with an SVD and a relative
  threshold: mobility = nv - rank, idle freedoms = (number of passive velocities) -
  rank of the passive columns (the motion left when the motors are locked).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin
import yaml
from scipy.optimize import least_squares

#: Joint replacement types this reference knows how to apply.
SUPPORTED_JOINT_TYPES = (
    "SPHERICAL",
    "FIXED",
    "UJOINT_XY",
    "UJOINT_YX",
    "UJOINT_XZ",
    "UJOINT_ZX",
    "UJOINT_YZ",
    "UJOINT_ZY",
)

_AXIS_JOINT = {"X": pin.JointModelRX, "Y": pin.JointModelRY, "Z": pin.JointModelRZ}


class UnsupportedFeature(RuntimeError):
    """The folder uses a sidecar feature this reference does not implement."""


@dataclass
class Loop:
    frame_a: str
    frame_b: str
    kind: str  # "3d" or "6d"
    id_a: int
    id_b: int

    @property
    def size(self) -> int:
        return 3 if self.kind == "3d" else 6


@dataclass
class Reference:
    """A model folder as this reference understands it."""

    folder: Path
    model: pin.Model
    data: pin.Data
    loops: list[Loop]
    motors: list[str]
    #: velocity indices of the motor joints, in ``motors`` order
    motor_idx_v: list[int]
    #: velocity indices of every other joint (the unknowns of the closure)
    passive_idx_v: list[int]
    #: joint name -> replacement type actually applied
    replaced: dict[str, str] = field(default_factory=dict)
    #: raw sidecar content
    sidecar: dict = field(default_factory=dict)
    #: URDF mimic tags found (joint -> mimicked joint); the tree treats them as free
    mimic: dict[str, str] = field(default_factory=dict)
    #: joint_name entries that name no joint of the URDF (ignored, as Gepetto's loader
    #: ignores them; load_reference(strict=True) raises instead)
    ignored_joint_names: list[str] = field(default_factory=list)

    @property
    def nq(self) -> int:
        return self.model.nq

    @property
    def nv(self) -> int:
        return self.model.nv

    @property
    def n_constraints(self) -> int:
        return sum(loop.size for loop in self.loops)

    def neutral(self) -> np.ndarray:
        return pin.neutral(self.model)


# --------------------------------------------------------------------------- loading


def _read_sidecar(path: Path) -> dict:
    with open(path, encoding="utf-8") as stream:
        content = yaml.safe_load(stream)
    if not isinstance(content, dict):
        raise ValueError(f"{path}: the sidecar is not a mapping")
    for key in ("closed_loop", "type", "name_mot"):
        if key not in content:
            raise ValueError(f"{path}: the sidecar has no {key!r}")
    if len(content["closed_loop"]) != len(content["type"]):
        raise ValueError(
            f"{path}: {len(content['closed_loop'])} loops but {len(content['type'])} types"
        )
    names = content.get("joint_name", []) or []
    types = content.get("joint_type", []) or []
    if len(names) != len(types):
        raise ValueError(f"{path}: joint_name and joint_type differ in length")
    return content


def _urdf_mimic(path: Path) -> dict[str, str]:
    root = ET.parse(path).getroot()
    out = {}
    for joint in root.iter("joint"):
        mimic = joint.find("mimic")
        if mimic is not None:
            out[joint.get("name")] = mimic.get("joint")
    return out


def _replace_joints(model: pin.Model, replace: dict[str, str]) -> pin.Model:
    """Rebuild ``model`` with the sidecar's joint replacements (see module doc).

    ``replace`` must only name joints of ``model`` (the caller filters the others)."""
    for name, kind in replace.items():
        if kind not in SUPPORTED_JOINT_TYPES:
            raise UnsupportedFeature(f"joint_type {kind!r} (joint {name!r}) is not supported")
    new = pin.Model()
    new.name = model.name
    carrier = {0: 0}  # old joint id -> new joint id that carries its body and frames
    locked_names = []
    extra_frames = []
    for jid in range(1, model.njoints):
        name = model.names[jid]
        parent = carrier[model.parents[jid]]
        placement = model.jointPlacements[jid]
        kind = replace.get(name)
        if kind == "SPHERICAL":
            nid = new.addJoint(parent, pin.JointModelSpherical(), placement, name)
        elif kind is not None and kind.startswith("UJOINT_"):
            first, second = kind[-2], kind[-1]
            mid = new.addJoint(parent, _AXIS_JOINT[first](), placement, f"{name}_{first}")
            nid = new.addJoint(mid, _AXIS_JOINT[second](), pin.SE3.Identity(), f"{name}_{second}")
            extra_frames.append((f"{name}_{first}", mid))
            extra_frames.append((f"{name}_{second}", nid))
        else:
            joint = model.joints[jid]
            nid = new.addJoint(
                parent,
                joint,
                placement,
                name,
                model.effortLimit[joint.idx_v : joint.idx_v + joint.nv],
                model.velocityLimit[joint.idx_v : joint.idx_v + joint.nv],
                model.lowerPositionLimit[joint.idx_q : joint.idx_q + joint.nq],
                model.upperPositionLimit[joint.idx_q : joint.idx_q + joint.nq],
            )
            if kind == "FIXED":
                locked_names.append(name)
        new.appendBodyToJoint(nid, model.inertias[jid], pin.SE3.Identity())
        carrier[jid] = nid
    # Frames, in the same order so that parent-frame indices stay valid.
    for fid in range(1, len(model.frames)):
        frame = model.frames[fid]
        new_parent = carrier[frame.parentJoint]
        new.addFrame(
            pin.Frame(
                frame.name,
                new_parent,
                frame.parentFrame,
                frame.placement,
                frame.type,
                frame.inertia,
            ),
            False,
        )
    for name, jid in extra_frames:
        new.addFrame(pin.Frame(name, jid, 0, pin.SE3.Identity(), pin.FrameType.JOINT), False)
    if locked_names:
        lock = [new.getJointId(n) for n in locked_names]
        new = pin.buildReducedModel(new, lock, pin.neutral(new))
    return new


def _frame_id(model: pin.Model, name: str) -> int:
    if not model.existFrame(name):
        raise ValueError(f"loop frame {name!r} is not a frame of the model")
    if model.existFrame(name, pin.FrameType.BODY):
        return model.getFrameId(name, pin.FrameType.BODY)
    return model.getFrameId(name)


def load_reference(folder: str | Path, free_flyer: bool = False, strict: bool = False) -> Reference:
    """Read ``folder/robot.urdf`` and ``folder/robot.yaml`` into a :class:`Reference`.

    A ``joint_name`` entry naming no URDF joint is skipped (Gepetto's loader skips it
    silently) and listed in ``ignored_joint_names``; with ``strict`` it raises."""
    folder = Path(folder)
    urdf = folder / "robot.urdf"
    sidecar = _read_sidecar(folder / "robot.yaml")
    if free_flyer:
        model = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    else:
        model = pin.buildModelFromUrdf(str(urdf))
    replace = dict(
        zip(
            sidecar.get("joint_name", []) or [],
            [str(t) for t in sidecar.get("joint_type", []) or []],
            strict=True,
        )
    )
    ignored = [n for n in replace if not model.existJointName(n)]
    if ignored and strict:
        raise ValueError(f"joint_name entries {ignored} are not joints of the URDF tree")
    replace = {n: t for n, t in replace.items() if n not in ignored}
    if replace:
        model = _replace_joints(model, replace)
    loops = []
    for pair, kind in zip(sidecar["closed_loop"], sidecar["type"], strict=True):
        if len(pair) != 2:
            raise ValueError(f"loop {pair!r} is not a pair of frames")
        kind = str(kind).lower()
        if kind not in ("3d", "6d"):
            raise UnsupportedFeature(f"loop type {kind!r}")
        loops.append(
            Loop(pair[0], pair[1], kind, _frame_id(model, pair[0]), _frame_id(model, pair[1]))
        )
    motors = [str(m) for m in sidecar["name_mot"]]
    motor_idx_v = []
    for name in motors:
        if not model.existJointName(name):
            raise ValueError(f"motor {name!r} is not a joint of the model")
        joint = model.joints[model.getJointId(name)]
        if joint.nv != 1:
            raise UnsupportedFeature(f"motor {name!r} has {joint.nv} velocities")
        motor_idx_v.append(joint.idx_v)
    passive = [i for i in range(model.nv) if i not in set(motor_idx_v)]
    return Reference(
        folder,
        model,
        model.createData(),
        loops,
        motors,
        motor_idx_v,
        passive,
        replace,
        sidecar,
        _urdf_mimic(urdf),
        ignored,
    )


# --------------------------------------------------------------------------- residuals


def loop_residual(ref: Reference, q: np.ndarray) -> np.ndarray:
    """Stacked loop residuals at ``q`` (3 rows per 3d loop, 6 per 6d loop)."""
    pin.framesForwardKinematics(ref.model, ref.data, q)
    out = []
    for loop in ref.loops:
        a = ref.data.oMf[loop.id_a]
        b = ref.data.oMf[loop.id_b]
        out.append(a.translation - b.translation)
        if loop.kind == "6d":
            out.append(pin.log3(a.rotation.T @ b.rotation))
    return np.concatenate(out) if out else np.zeros(0)


def loop_gaps(ref: Reference, q: np.ndarray) -> list[tuple[float, float]]:
    """Per loop (position gap [m], angle gap [rad]; angle 0 for 3d loops)."""
    r = loop_residual(ref, q)
    gaps, row = [], 0
    for loop in ref.loops:
        pos = float(np.linalg.norm(r[row : row + 3]))
        ang = float(np.linalg.norm(r[row + 3 : row + 6])) if loop.kind == "6d" else 0.0
        gaps.append((pos, ang))
        row += loop.size
    return gaps


def set_motors(ref: Reference, q: np.ndarray, motors) -> np.ndarray:
    """Copy of ``q`` with the motor joints set to ``motors`` (sequence in name_mot order,
    or mapping name -> value).  Continuous (cos, sin) joints take an angle."""
    q = np.array(q, dtype=float)
    if isinstance(motors, dict):
        values = [motors[n] for n in ref.motors]
    else:
        values = list(motors)
        if len(values) != len(ref.motors):
            raise ValueError(f"{len(values)} motor values for {len(ref.motors)} motors")
    for name, value in zip(ref.motors, values, strict=True):
        joint = ref.model.joints[ref.model.getJointId(name)]
        if joint.nq == 1:
            q[joint.idx_q] = value
        elif joint.nq == 2:
            q[joint.idx_q : joint.idx_q + 2] = (math.cos(value), math.sin(value))
        else:
            raise UnsupportedFeature(f"motor {name!r} with nq={joint.nq}")
    return q


def motor_values(ref: Reference, q: np.ndarray) -> np.ndarray:
    """Motor coordinates of ``q`` (angles for continuous joints)."""
    out = []
    for name in ref.motors:
        joint = ref.model.joints[ref.model.getJointId(name)]
        if joint.nq == 1:
            out.append(q[joint.idx_q])
        else:
            out.append(math.atan2(q[joint.idx_q + 1], q[joint.idx_q]))
    return np.array(out)


@dataclass
class Closure:
    q: np.ndarray
    residual: float  # max |residual| at q
    success: bool
    nfev: int


def _solve(
    ref: Reference,
    base: np.ndarray,
    idx: np.ndarray,
    tol: float,
    restarts: int = 8,
    spread: float = 0.3,
) -> Closure:
    """least_squares on the tangent coordinates ``idx`` around ``base``.

    When the start is a stationary point of the residual (e.g. links lying collinear,
    where the first-order motion of the gap is zero) the solve stalls; it is then
    restarted from ``restarts`` seeded random tangent offsets of size ``spread`` and the
    best result is kept."""

    def point(x):
        dv = np.zeros(ref.nv)
        dv[idx] = x
        return pin.integrate(ref.model, base, dv)

    r0 = loop_residual(ref, base)
    if not ref.loops or idx.size == 0 or np.max(np.abs(r0)) < tol:
        res = float(np.max(np.abs(r0))) if r0.size else 0.0
        return Closure(base, res, res < tol, 1)
    rng = np.random.default_rng(0)
    best, nfev = None, 0
    for attempt in range(restarts + 1):
        x0 = np.zeros(idx.size) if attempt == 0 else rng.normal(0.0, spread, idx.size)
        sol = least_squares(
            lambda x: loop_residual(ref, point(x)),
            x0,
            method="trf",
            xtol=1e-15,
            ftol=1e-15,
            gtol=1e-15,
            max_nfev=100 * (idx.size + 1),
        )
        nfev += int(sol.nfev)
        q = point(sol.x)
        res = float(np.max(np.abs(loop_residual(ref, q))))
        if best is None or res < best.residual:
            best = Closure(q, res, res < tol, nfev)
        if res < tol:
            break
    best.nfev = nfev
    return best


def close_loops(
    ref: Reference, motors=None, q0: np.ndarray | None = None, tol: float = 1e-10, restarts: int = 8
) -> Closure:
    """Solve the loops with the motors held at ``motors`` (default: their value in ``q0``).

    ``q0`` (default: neutral) is both the starting guess of the passive joints and the
    point the tangent unknowns are integrated from.  ``success`` is ``max|r| < tol``.
    """
    q0 = ref.neutral() if q0 is None else np.asarray(q0, dtype=float)
    base = q0 if motors is None else set_motors(ref, q0, motors)
    return _solve(ref, base, np.array(ref.passive_idx_v, dtype=int), tol, restarts)


def assemble(
    ref: Reference, q0: np.ndarray | None = None, tol: float = 1e-10, restarts: int = 8
) -> Closure:
    """Solve the loops with every coordinate free, motors included, starting at ``q0``
    (default: neutral): an assembled configuration near ``q0`` when the motors' values
    in ``q0`` admit none."""
    q0 = ref.neutral() if q0 is None else np.asarray(q0, dtype=float)
    return _solve(ref, q0, np.arange(ref.nv), tol, restarts)


# --------------------------------------------------------------------------- mobility


def constraint_jacobian(ref: Reference, q: np.ndarray, eps: float = 1e-6) -> np.ndarray:
    """d(residual)/dv at ``q`` by central differences through ``pin.integrate``."""
    m = ref.n_constraints
    jac = np.zeros((m, ref.nv))
    for i in range(ref.nv):
        dv = np.zeros(ref.nv)
        dv[i] = eps
        plus = loop_residual(ref, pin.integrate(ref.model, q, dv))
        minus = loop_residual(ref, pin.integrate(ref.model, q, -dv))
        jac[:, i] = (plus - minus) / (2 * eps)
    return jac


def _rank(mat: np.ndarray, rtol: float) -> tuple[int, np.ndarray]:
    if mat.size == 0:
        return 0, np.zeros(0)
    s = np.linalg.svd(mat, compute_uv=False)
    if s.size == 0 or s[0] == 0.0:
        return 0, s
    return int(np.sum(s > rtol * s[0])), s


@dataclass
class Mobility:
    nv: int
    constraints: int  # rows of the loop Jacobian
    rank: int
    mobility: int  # nv - rank: freedoms with the motors free
    idle: int  # nullity of the passive columns: freedoms left with the motors locked
    redundant: int  # constraints - rank
    singular_values: np.ndarray
    gap_ratio: float  # s[rank-1] / s[rank] (how clearly the rank is separated)


def mobility(ref: Reference, q: np.ndarray, rtol: float = 1e-7) -> Mobility:
    """Numerical mobility at a closed configuration ``q``."""
    return _mobility_of(constraint_jacobian(ref, q), ref.passive_idx_v, rtol)


def _mobility_of(jac: np.ndarray, passive, rtol: float) -> Mobility:
    """Mobility from a constraint Jacobian (rows x nv) and the passive columns."""
    rank, s = _rank(jac, rtol)
    rank_p, _ = _rank(jac[:, passive], rtol)
    ratio = float(s[rank - 1] / max(s[rank], 1e-300)) if 0 < rank < s.size else math.inf
    nv = jac.shape[1]
    rows = jac.shape[0]
    return Mobility(nv, rows, rank, nv - rank, len(passive) - rank_p, rows - rank, s, ratio)


# --------------------------------------------------------------------------- MJCF (MuJoCo)
#
# MJCF files are read by MuJoCo itself, not by Pinocchio's MJCF parser (which rsrkit
# uses): the loops are MuJoCo's own equality constraints (``connect`` 3 rows, ``weld``
# 6, ``joint`` 1: a coupling), their residual is MuJoCo's ``efc_pos`` and their
# Jacobian MuJoCo's analytic ``efc_J`` rows of type ``mjCNSTR_EQUALITY``. Contacts,
# joint limits and friction loss are disabled so that only equality rows remain.


@dataclass
class MjcfReference:
    """An MJCF file as MuJoCo compiles it (no rsrkit, no Pinocchio)."""

    path: Path
    model: object  # mujoco.MjModel
    data: object  # mujoco.MjData
    #: joints driven by a joint actuator (``trntype == mjTRN_JOINT``), in actuator order
    motors: list[str]
    motor_idx_v: list[int]
    passive_idx_v: list[int]
    #: equality kinds in file order: "connect", "weld" or "joint"
    equalities: list[str]

    @property
    def nq(self) -> int:
        return int(self.model.nq)

    @property
    def nv(self) -> int:
        return int(self.model.nv)

    def neutral(self) -> np.ndarray:
        """MuJoCo's reference configuration ``qpos0``."""
        return np.array(self.model.qpos0, dtype=float)


def load_mjcf_reference(path: str | Path) -> MjcfReference:
    """Compile ``path`` with MuJoCo, contacts, limits and friction loss disabled."""
    import mujoco

    path = Path(path)
    model = mujoco.MjModel.from_xml_path(str(path))
    flags = mujoco.mjtDisableBit
    model.opt.disableflags |= flags.mjDSBL_CONTACT | flags.mjDSBL_LIMIT | flags.mjDSBL_FRICTIONLOSS
    model.opt.jacobian = mujoco.mjtJacobian.mjJAC_DENSE
    kinds = {
        int(mujoco.mjtEq.mjEQ_CONNECT): "connect",
        int(mujoco.mjtEq.mjEQ_WELD): "weld",
        int(mujoco.mjtEq.mjEQ_JOINT): "joint",
    }
    equalities = []
    for k in range(model.neq):
        kind = int(model.eq_type[k])
        if kind not in kinds:
            raise UnsupportedFeature(f"equality {k} of type {kind}")
        if not model.eq_active0[k]:
            raise UnsupportedFeature(f"equality {k} is inactive")
        equalities.append(kinds[kind])
    motors, motor_idx_v = [], []
    for a in range(model.nu):
        if int(model.actuator_trntype[a]) != int(mujoco.mjtTrn.mjTRN_JOINT):
            continue
        joint = int(model.actuator_trnid[a, 0])
        hinge, slide = int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)
        if int(model.jnt_type[joint]) not in (hinge, slide):
            raise UnsupportedFeature(f"actuator {a} drives a multi-dof joint")
        motors.append(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, joint))
        motor_idx_v.append(int(model.jnt_dofadr[joint]))
    passive = [i for i in range(model.nv) if i not in set(motor_idx_v)]
    return MjcfReference(
        path, model, mujoco.MjData(model), motors, motor_idx_v, passive, equalities
    )


def _mj_rows(ref: MjcfReference, qpos: np.ndarray) -> np.ndarray:
    import mujoco

    ref.data.qpos[:] = qpos
    ref.data.qvel[:] = 0.0
    mujoco.mj_forward(ref.model, ref.data)
    rows = np.flatnonzero(
        ref.data.efc_type[: ref.data.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    )
    expected = sum({"connect": 3, "weld": 6, "joint": 1}[k] for k in ref.equalities)
    if rows.size != expected:
        raise UnsupportedFeature(f"{rows.size} equality rows, expected {expected}")
    return rows


def mjcf_residual(ref: MjcfReference, qpos: np.ndarray) -> np.ndarray:
    """MuJoCo's equality residuals (``efc_pos``) at ``qpos`` [m, rad]."""
    rows = _mj_rows(ref, qpos)
    return np.array(ref.data.efc_pos[rows], dtype=float)


def mjcf_jacobian(ref: MjcfReference, qpos: np.ndarray) -> np.ndarray:
    """MuJoCo's analytic equality Jacobian (``efc_J`` rows) at ``qpos``, nv columns."""
    rows = _mj_rows(ref, qpos)
    nv = ref.nv
    return np.array(ref.data.efc_J[: ref.data.nefc * nv]).reshape(-1, nv)[rows].copy()


def _mj_integrate(ref: MjcfReference, qpos: np.ndarray, dv: np.ndarray) -> np.ndarray:
    import mujoco

    out = np.array(qpos, dtype=float)
    mujoco.mj_integratePos(ref.model, out, np.asarray(dv, dtype=float), 1.0)
    return out


def mjcf_close(
    ref: MjcfReference,
    qpos0: np.ndarray | None = None,
    free_motors: bool = False,
    tol: float = 1e-10,
) -> Closure:
    """Close MuJoCo's equalities from ``qpos0`` (default ``qpos0`` of the model), the
    motor joints held (or free with ``free_motors``), by ``least_squares`` on tangent
    offsets integrated with ``mj_integratePos``."""
    base = ref.neutral() if qpos0 is None else np.asarray(qpos0, dtype=float)
    idx = np.arange(ref.nv) if free_motors else np.array(ref.passive_idx_v, dtype=int)

    def point(x):
        dv = np.zeros(ref.nv)
        dv[idx] = x
        return _mj_integrate(ref, base, dv)

    def jac(x):
        return mjcf_jacobian(ref, point(x))[:, idx]

    r0 = mjcf_residual(ref, base)
    if r0.size == 0 or np.max(np.abs(r0)) < tol:
        res = float(np.max(np.abs(r0))) if r0.size else 0.0
        return Closure(base, res, res < tol, 1)
    sol = least_squares(
        lambda x: mjcf_residual(ref, point(x)),
        np.zeros(idx.size),
        jac=jac,
        method="trf",
        xtol=1e-15,
        ftol=1e-15,
        gtol=1e-15,
        max_nfev=100 * (idx.size + 1),
    )
    q = point(sol.x)
    res = float(np.max(np.abs(mjcf_residual(ref, q))))
    return Closure(q, res, res < tol, int(sol.nfev))


def mjcf_mobility(ref: MjcfReference, qpos: np.ndarray, rtol: float = 1e-7) -> Mobility:
    """Numerical mobility at a closed ``qpos`` from MuJoCo's analytic equality Jacobian."""
    return _mobility_of(mjcf_jacobian(ref, qpos), ref.passive_idx_v, rtol)
