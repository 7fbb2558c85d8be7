"""Calibration parameters: every one is a change of URDF joint origins.

A parameter moves one or more placements along fixed twists: a joint's (Pinocchio's
``model.jointPlacements``) or a fixed URDF joint's, which Pinocchio makes a frame
(``FrameType.FIXED_JOINT``: its origin, and with it every frame and joint that hangs
from it, such as a loop's frame or the measured one). With value ``a``, each of its
[`PlacementDirection`][] does

- ``frame="parent"``: placement <- exp6(a twist) placement (the twist in the parent
  joint's frame, for a fixed joint in its parent link's frame: a translation along the
  parent's axes moves the URDF origin's ``xyz``);
- ``frame="local"``: placement <- placement exp6(a twist) (the twist in the joint's own
  frame, about its origin).

A motor's zero offset is a local rotation about the motor's axis (placement R(offset)
R(q) = placement R(q + offset)), so a calibrated model is again a tree of joint
placements: a URDF with other joint origins. Directions are applied in the order of the
parameters, then of their directions ([`apply`][] and the derivatives of
[`rsrkit.core.calibration.identify`][] use the same order).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from ...errors import ParameterError, UnknownNameError
from ..frames import frame_id
from ..loops import LoopClosure
from ..model.closed_loop import ClosedLoopModel, ModelLike, closed_loop_model, closed_loop_of
from ..model.motors import motor_values
from ..solve.closure import LoopSolver
from ..solve.forward import forward_kinematics
from ..solve.options import FKOptions

__all__ = [
    "FRAMES",
    "GENERIC_SETS",
    "UNITS",
    "Parameter",
    "ParameterSet",
    "PlacementDirection",
    "PlacementStep",
    "Placements",
    "apply",
    "joint_placements",
    "motor_offsets",
    "parameter_set",
    "placement_steps",
    "placements",
    "with_tree",
]

#: How a direction's twist acts on a placement.
FRAMES = ("parent", "local")
#: Units a parameter's value may have.
UNITS = ("m", "rad")
#: Joint placement coordinates of [`joint_placements`][]: translations along the parent
#: joint's axes, rotations about the joint's own origin and axes.
_PLACEMENT_AXES = (
    ("x", "parent", (1, 0, 0, 0, 0, 0), "m"),
    ("y", "parent", (0, 1, 0, 0, 0, 0), "m"),
    ("z", "parent", (0, 0, 1, 0, 0, 0), "m"),
    ("rx", "local", (0, 0, 0, 1, 0, 0), "rad"),
    ("ry", "local", (0, 0, 0, 0, 1, 0), "rad"),
    ("rz", "local", (0, 0, 0, 0, 0, 1), "rad"),
)


@dataclass(frozen=True)
class PlacementDirection:
    """One joint placement moved along a twist per unit of the parameter.

    Attributes:
        joint: the joint's name in the model, or a fixed URDF joint's (a frame of type
            ``FIXED_JOINT``).
        twist: (6,) twist (linear [m per unit], angular [rad per unit]), Pinocchio's
            order; read-only.
        frame: ``parent`` (exp6(a twist) placement) or ``local`` (placement exp6(a twist)).
    """

    joint: str
    twist: np.ndarray
    frame: str = "local"

    def __post_init__(self) -> None:
        twist = np.array(self.twist, dtype=float).reshape(-1)
        if twist.shape != (6,) or not np.all(np.isfinite(twist)) or not twist.any():
            raise ParameterError(
                f"the twist of a placement direction of {self.joint!r} must be 6 finite "
                f"numbers, not all zero (linear, angular); got {self.twist!r}"
            )
        if self.frame not in FRAMES:
            raise ParameterError(
                f"placement direction frame {self.frame!r}; valid: {', '.join(FRAMES)}"
            )
        twist.setflags(write=False)
        object.__setattr__(self, "twist", twist)


@dataclass(frozen=True)
class Parameter:
    """One calibration parameter (its value is 0 at the nominal model).

    Attributes:
        name: unique within its set (``<joint>.x``, ``<motor>.offset``, ...).
        unit: ``m`` or ``rad``.
        directions: the placements it moves, per unit of its value.
    """

    name: str
    unit: str
    directions: tuple[PlacementDirection, ...]

    def __post_init__(self) -> None:
        if self.unit not in UNITS:
            raise ParameterError(f"parameter {self.name!r}: unit {self.unit!r}; valid: m, rad")
        if not self.directions:
            raise ParameterError(f"parameter {self.name!r} moves no joint placement")
        object.__setattr__(self, "directions", tuple(self.directions))


@dataclass(frozen=True)
class ParameterSet:
    """The parameters one calibration identifies, in order (names unique)."""

    parameters: tuple[Parameter, ...]

    def __post_init__(self) -> None:
        params = tuple(self.parameters)
        if not params:
            raise ParameterError("the parameter set is empty: nothing to identify")
        names = [p.name for p in params]
        doubled = sorted({n for n in names if names.count(n) > 1})
        if doubled:
            raise ParameterError(f"parameter names appear twice: {', '.join(doubled)}")
        object.__setattr__(self, "parameters", params)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    @property
    def units(self) -> tuple[str, ...]:
        return tuple(p.unit for p in self.parameters)

    def __len__(self) -> int:
        return len(self.parameters)

    def __add__(self, other: ParameterSet) -> ParameterSet:
        return ParameterSet(self.parameters + other.parameters)

    def check(self, model: pin.Model) -> None:
        """Every direction names a joint or a fixed joint of ``model`` (UnknownNameError
        otherwise)."""
        for p in self.parameters:
            for d in p.directions:
                if _target(model, d.joint) is None:
                    raise UnknownNameError(
                        f"parameter {p.name!r} moves joint {d.joint!r}, which is neither a "
                        "joint nor a fixed joint of the model; joints: "
                        f"{', '.join(list(model.names)[1:][:20])}"
                    )


def _target(model: pin.Model, name: str) -> tuple[str, int] | None:
    """("joint", id) or ("frame", id) of the joint or fixed joint ``name``; None if neither."""
    if model.existJointName(name) and model.getJointId(name) != 0:
        return "joint", int(model.getJointId(name))
    if model.existFrame(name, pin.FrameType.FIXED_JOINT):
        fid = int(model.getFrameId(name, pin.FrameType.FIXED_JOINT))
        if fid != 0:
            return "frame", fid
    return None


def _hangs_from(model: pin.Model, fid: int) -> tuple[frozenset[int], frozenset[int]]:
    """(frames, joints) whose placement the fixed-joint frame ``fid`` carries: the frames
    of its parent joint below it (itself included), and the joints whose URDF parent link
    is one of them."""
    joint = model.frames[fid].parentJoint
    frames, joints = {fid}, set()
    for x, f in enumerate(model.frames):
        cur = f.parentFrame if f.type == pin.FrameType.JOINT else x
        seen = 0
        while cur != 0 and model.frames[cur].parentJoint == joint and seen < len(model.frames):
            if cur == fid:
                if f.type == pin.FrameType.JOINT:
                    joints.add(int(f.parentJoint))
                else:
                    frames.add(x)
                break
            cur, seen = model.frames[cur].parentFrame, seen + 1
    return frozenset(frames), frozenset(joints)


def _joint_subspace(model: pin.Model, jid: int) -> np.ndarray:
    """(6,) motion subspace of a one-dof joint, in its own frame."""
    joint = model.joints[jid]
    jdata = joint.createData()
    joint.calc(jdata, pin.neutral(model)[joint.idx_q : joint.idx_q + joint.nq])
    return np.array(jdata.S, dtype=float).reshape(6, -1)[:, 0]


def motor_offsets(model: ModelLike) -> ParameterSet:
    """The motors' zero offsets: ``<motor>.offset``, a local rotation about (translation
    along, for a prismatic motor) the motor's axis [rad or m]."""
    cl = _closed_loop(model)
    out = []
    for name in cl.actuation.motors:
        jid = cl.model.getJointId(name)
        s = _joint_subspace(cl.model, jid)
        unit = "rad" if np.linalg.norm(s[3:]) > 0 else "m"
        out.append(Parameter(f"{name}.offset", unit, (PlacementDirection(name, s, "local"),)))
    return ParameterSet(tuple(out))


def joint_placements(model: ModelLike, joints: Sequence[str] | None = None) -> ParameterSet:
    """Six parameters per joint (default: every joint of the tree; a fixed URDF joint, a
    frame of Pinocchio's, when named): ``<joint>.x/.y/.z`` translate its origin along
    the parent's axes [m], ``<joint>.rx/.ry/.rz`` rotate it about its own axes [rad]."""
    cl = _closed_loop(model)
    names = list(cl.model.names)[1:] if joints is None else list(joints)
    if not names:
        raise ParameterError("no joint named for the joint placement parameters")
    for name in names:
        if _target(cl.model, name) is None:
            fixed = [f.name for f in cl.model.frames[1:] if f.type == pin.FrameType.FIXED_JOINT]
            raise UnknownNameError(
                f"--joints {name!r} is not a joint of {cl.name}; joints: "
                f"{', '.join(list(cl.model.names)[1:][:20])}; fixed joints: "
                f"{', '.join(fixed[:20]) or '(none)'}"
            )
    out = [
        Parameter(f"{name}.{axis}", unit, (PlacementDirection(name, np.array(tw), frame),))
        for name in dict.fromkeys(names)
        for axis, frame, tw, unit in _PLACEMENT_AXES
    ]
    return ParameterSet(tuple(out))


@dataclass(frozen=True)
class PlacementStep:
    """Where one direction acts, for its derivative: d/da of everything it moves is the
    twist acting at ``prefix`` (a placement in joint ``base``'s frame), i.e. the world
    twist Ad(oMi[base] prefix) twist.

    Attributes:
        parameter: index of the parameter in its set.
        base: the joint whose frame ``prefix`` is given in (a moved joint's parent, a
            moved fixed joint's parent joint).
        twist: the direction's twist.
        prefix: placement (in joint ``base``'s frame) the twist is expressed in.
        joints: the joints whose subtrees it moves.
        frames: the frames it moves on their joint (a fixed joint's frames; empty for a
            joint's direction, whose frames move with the joint).
    """

    parameter: int
    base: int
    twist: np.ndarray
    prefix: pin.SE3
    joints: frozenset[int]
    frames: frozenset[int] = frozenset()

    def moves(self, model: pin.Model, frame: int) -> bool:
        """Whether the step moves frame ``frame`` (an id of ``model``)."""
        if frame in self.frames:
            return True
        support = model.supports[model.frames[frame].parentJoint]
        return any(j in self.joints for j in support)


class Placements(NamedTuple):
    """A model's placements at some parameter values ([`placement_steps`][])."""

    joints: list[pin.SE3]  # every joint placement (model.jointPlacements)
    frames: list[pin.SE3]  # every frame placement (model.frames[k].placement)
    steps: list[PlacementStep]  # one per direction, in order


def _product(factors: Sequence[pin.SE3], left: bool) -> pin.SE3:
    """f_n ... f_1 (``left``: each later factor on the left) or f_1 ... f_n."""
    out = pin.SE3.Identity()
    for f in factors:
        out = f * out if left else out * f
    return out


def placement_steps(model: pin.Model, parameters: ParameterSet, values: np.ndarray) -> Placements:
    """The placements of ``parameters`` at ``values`` applied to ``model``, and one
    [`PlacementStep`][] per direction (in the order of the module docstring; a fixed
    joint's frames before the joints, ancestors first)."""
    parameters.check(model)
    values = _values(parameters, values)
    left: dict[tuple[str, int], list[pin.SE3]] = {}  # target -> parent-frame factors
    right: dict[tuple[str, int], list[pin.SE3]] = {}  # target -> local factors
    order: list[tuple[int, tuple[str, int], PlacementDirection, int]] = []
    for k, (p, a) in enumerate(zip(parameters.parameters, values, strict=True)):
        for d in p.directions:
            target = _target(model, d.joint)
            assert target is not None  # checked above
            side = left if d.frame == "parent" else right
            side.setdefault(target, []).append(pin.exp6(pin.Motion(a * d.twist)))
            order.append((k, target, d, len(side[target]) - 1))
    joints = [pin.SE3(m) for m in model.jointPlacements]
    frames = [pin.SE3(f.placement) for f in model.frames]
    carried = [pin.SE3.Identity() for _ in joints]  # what moved fixed joints did to a joint
    frame_base: dict[int, pin.SE3] = {}  # moved fixed joint -> its parent frame's placement
    hangs: dict[int, tuple[frozenset[int], frozenset[int]]] = {}
    for kind, fid in sorted(t for t in set(left) | set(right) if t[0] == "frame"):
        parent = model.frames[fid].parentFrame
        origin = model.frames[parent].placement.inverse() * model.frames[fid].placement
        frame_base[fid] = pin.SE3(frames[parent])
        target = (kind, fid)
        moved = frames[parent] * _product(left.get(target, []), True) * origin
        moved = moved * _product(right.get(target, []), False)
        delta = moved * frames[fid].inverse()
        hangs[fid] = _hangs_from(model, fid)
        for x in hangs[fid][0]:
            frames[x] = delta * frames[x]
        for j in hangs[fid][1]:
            carried[j] = delta * carried[j]
    for kind, jid in set(left) | set(right):
        if kind == "joint":
            target = (kind, jid)
            lhs = _product(left.get(target, []), True)
            joints[jid] = lhs * model.jointPlacements[jid] * _product(right.get(target, []), False)
    for jid in range(1, model.njoints):
        joints[jid] = carried[jid] * joints[jid]
    steps = []
    for k, (kind, tid), d, slot in order:
        lefts = left.get((kind, tid), [])
        rights = right.get((kind, tid), [])
        if kind == "frame":
            parent = model.frames[tid].parentFrame
            base = frame_base[tid]
            nominal = model.frames[parent].placement.inverse() * model.frames[tid].placement
            owner = int(model.frames[tid].parentJoint)
            moved_frames, moved_joints = hangs[tid]
        else:
            base = carried[tid]
            nominal = model.jointPlacements[tid]
            owner = int(model.parents[tid])
            moved_frames, moved_joints = frozenset(), frozenset({tid})
        if d.frame == "parent":
            prefix = base * _product(lefts[slot + 1 :], True)
        else:
            prefix = base * _product(lefts, True) * nominal * _product(rights[: slot + 1], False)
        steps.append(PlacementStep(k, owner, d.twist, prefix, moved_joints, moved_frames))
    return Placements(joints, frames, steps)


def placements(model: pin.Model, parameters: ParameterSet, values: np.ndarray) -> pin.Model:
    """A copy of ``model`` with the joint and frame placements of ``parameters`` at
    ``values``."""
    new = pin.Model(model)
    moved = placement_steps(model, parameters, values)
    for jid, placement in enumerate(moved.joints):
        new.jointPlacements[jid] = placement
    for fid, placement in enumerate(moved.frames):
        if not placement.isApprox(model.frames[fid].placement, 0.0):
            new.frames[fid].placement = placement
    return new


#: The parameter sets of any robot (a family may add its own, ``Family.calibration_sets``).
GENERIC_SETS = ("motors", "joints")


def parameter_set(
    model: ModelLike, name: str = "motors", joints: Sequence[str] | None = None
) -> ParameterSet:
    """The parameter set called ``name``: ``motors`` ([`motor_offsets`][]), ``joints``
    ([`joint_placements`][] of ``joints``, default all), a set of the model's family
    (``Family.calibration_sets``), or several joined by ``+`` (``motors+joints``)."""
    cl = _closed_loop(model)
    family = cl.family
    valid = GENERIC_SETS + tuple(family.calibration_sets)
    parts = [part.strip() for part in str(name).split("+")]
    if joints is not None and "joints" not in parts:
        raise ParameterError("--joints goes with the parameter set 'joints'")
    found = []
    for part in parts:
        if part == "motors":
            found.append(motor_offsets(cl))
        elif part == "joints":
            found.append(joint_placements(cl, joints))
        elif part in family.calibration_sets and family.calibration_parameters is not None:
            found.append(family.calibration_parameters(model, part))
        else:
            raise UnknownNameError(
                f"parameters {part!r}: not a parameter set of {cl.name}; valid: "
                f"{', '.join(valid)} (join several with +)"
            )
    return ParameterSet(tuple(p for s in found for p in s.parameters))


def apply(model: ModelLike, parameters: ParameterSet, values: np.ndarray) -> ClosedLoopModel:
    """A new closed-loop model with ``parameters`` at ``values`` (``model`` is not
    changed): its home is the closed configuration at the nominal home's motor values,
    found by forward kinematics from the nominal home."""
    cl = _closed_loop(model)
    tree = placements(cl.model, parameters, values)
    return with_tree(cl, tree)


def with_tree(
    cl: ClosedLoopModel,
    tree: pin.Model,
    *,
    respect_limits: bool | None = None,
    close_home: bool = True,
) -> ClosedLoopModel:
    """``cl`` over ``tree`` (``cl.model`` with other joint and frame placements): a new
    model, its home re-closed by forward kinematics from ``cl``'s home at the same motor
    values (not ``close_home``: ``cl``'s home kept, for a model only solved from given
    starts), its family's plug-ins those the family gives for the new placements
    (``Family.for_placements``: by default none of those made for the nominal geometry,
    such as an assembly-mode classifier); ``respect_limits`` None: ``cl``'s."""
    closures = tuple(_anchored(c, tree) for c in cl.closures)
    solver = LoopSolver(tree, closures, cl.couplings, tree.createData())
    first = closed_loop_model(
        name=cl.name,
        model=tree,
        closures=closures,
        couplings=cl.couplings,
        actuation=cl.actuation,
        q0=cl.q0,
        scale=cl.scale,
        solver=solver,
        tolerance=cl.tolerance,
        respect_limits=cl.respect_limits if respect_limits is None else respect_limits,
        singular_rcond=cl.singular_rcond,
        end_effectors=cl.end_effectors,
        family=cl.family.for_placements(tree),
    )
    if not close_home:
        return replace(first, end_effectors_given=cl.end_effectors_given)
    sol = forward_kinematics(first, motor_values(cl, cl.q0), FKOptions(q0=cl.q0, mode="any"))
    home = np.array(sol.q, dtype=float)
    home.setflags(write=False)
    tree.referenceConfigurations["home"] = home.copy()
    return replace(first, q0=home, end_effectors_given=cl.end_effectors_given)


def _anchored(closure: LoopClosure, tree: pin.Model) -> LoopClosure:
    """``closure`` with its frames' placements read from ``tree`` (a moved fixed joint
    moves them)."""
    a = tree.frames[frame_id(tree, closure.frame_a)].placement
    b = tree.frames[frame_id(tree, closure.frame_b)].placement
    if a.isApprox(closure.placement_a, 0.0) and b.isApprox(closure.placement_b, 0.0):
        return closure
    return replace(closure, placement_a=a.copy(), placement_b=b.copy())


def _values(parameters: ParameterSet, values: object) -> np.ndarray:
    arr = np.array(values, dtype=float).reshape(-1)
    if arr.shape != (len(parameters),) or not np.all(np.isfinite(arr)):
        raise ParameterError(
            f"{len(parameters)} finite parameter values expected ({', '.join(parameters.names)}); "
            f"got {arr.size} (or a value that is not finite)"
        )
    return arr


def _closed_loop(model: ModelLike) -> ClosedLoopModel:
    return closed_loop_of(model)
