"""Calibration parameters: every one is a change of joint placements.

A parameter moves one or more joint placements (Pinocchio's ``model.jointPlacements``,
the URDF's joint origins) along fixed twists: with value ``a``, each of its
[`PlacementDirection`][] does

- ``frame="parent"``: placement <- exp6(a twist) placement (the twist in the parent
  joint's frame: a translation along the parent's axes moves the URDF origin's ``xyz``);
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

import numpy as np
import pinocchio as pin

from ...errors import ParameterError, UnknownNameError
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
        joint: the joint's name in the model.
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
        """Every direction names a joint of ``model`` (UnknownNameError otherwise)."""
        for p in self.parameters:
            for d in p.directions:
                if not model.existJointName(d.joint) or model.getJointId(d.joint) == 0:
                    raise UnknownNameError(
                        f"parameter {p.name!r} moves joint {d.joint!r}, which is not a joint "
                        f"of the model; joints: {', '.join(list(model.names)[1:][:20])}"
                    )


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
    """Six parameters per joint (default: every joint of the tree): ``<joint>.x/.y/.z``
    translate its origin along the parent's axes [m], ``<joint>.rx/.ry/.rz`` rotate it
    about its own axes [rad]."""
    cl = _closed_loop(model)
    names = list(cl.model.names)[1:] if joints is None else list(joints)
    if not names:
        raise ParameterError("no joint named for the joint placement parameters")
    for name in names:
        if not cl.model.existJointName(name) or cl.model.getJointId(name) == 0:
            raise UnknownNameError(
                f"--joints {name!r} is not a joint of {cl.name}; joints: "
                f"{', '.join(list(cl.model.names)[1:][:20])}"
            )
    out = [
        Parameter(f"{name}.{axis}", unit, (PlacementDirection(name, np.array(tw), frame),))
        for name in dict.fromkeys(names)
        for axis, frame, tw, unit in _PLACEMENT_AXES
    ]
    return ParameterSet(tuple(out))


@dataclass(frozen=True)
class PlacementStep:
    """Where one direction acts, for its derivative: d placement_j / d a = the twist
    acting at ``prefix`` (a placement in the parent joint's frame), i.e. the world twist
    Ad(oMi[parent] prefix) twist moves every body of the joint's subtree.

    Attributes:
        parameter: index of the parameter in its set.
        joint: joint id.
        twist: the direction's twist.
        prefix: placement (in the parent joint's frame) the twist is expressed in.
    """

    parameter: int
    joint: int
    twist: np.ndarray
    prefix: pin.SE3


def placement_steps(
    model: pin.Model, parameters: ParameterSet, values: np.ndarray
) -> tuple[list[pin.SE3], list[PlacementStep]]:
    """(new joint placements, one [`PlacementStep`][] per direction) of ``parameters`` at
    ``values`` applied to ``model``'s placements (in the order of the module docstring)."""
    parameters.check(model)
    values = _values(parameters, values)
    left: dict[int, list[pin.SE3]] = {}  # joint -> parent-frame factors, in order
    right: dict[int, list[pin.SE3]] = {}  # joint -> local factors, in order
    order: list[tuple[int, int, PlacementDirection, int]] = []  # (param, joint, dir, slot)
    for k, (p, a) in enumerate(zip(parameters.parameters, values, strict=True)):
        for d in p.directions:
            jid = model.getJointId(d.joint)
            factor = pin.exp6(pin.Motion(a * d.twist))
            side = left if d.frame == "parent" else right
            side.setdefault(jid, []).append(factor)
            order.append((k, jid, d, len(side[jid]) - 1))
    placements = [pin.SE3(m) for m in model.jointPlacements]
    for jid in set(left) | set(right):
        lhs = pin.SE3.Identity()
        for f in left.get(jid, []):
            lhs = f * lhs
        rhs = pin.SE3.Identity()
        for f in right.get(jid, []):
            rhs = rhs * f
        placements[jid] = lhs * model.jointPlacements[jid] * rhs
    steps = []
    for k, jid, d, slot in order:
        if d.frame == "parent":
            prefix = pin.SE3.Identity()
            for f in left[jid][slot + 1 :]:
                prefix = f * prefix
        else:
            lhs = pin.SE3.Identity()
            for f in left.get(jid, []):
                lhs = f * lhs
            prefix = lhs * model.jointPlacements[jid]
            for f in right[jid][: slot + 1]:
                prefix = prefix * f
        steps.append(PlacementStep(k, jid, d.twist, prefix))
    return placements, steps


def placements(model: pin.Model, parameters: ParameterSet, values: np.ndarray) -> pin.Model:
    """A copy of ``model`` with the joint placements of ``parameters`` at ``values``."""
    new = pin.Model(model)
    for jid, placement in enumerate(placement_steps(model, parameters, values)[0]):
        new.jointPlacements[jid] = placement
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


def with_tree(cl: ClosedLoopModel, tree: pin.Model) -> ClosedLoopModel:
    """``cl`` over ``tree`` (``cl.model`` with other joint placements): a new model, its
    home re-closed by forward kinematics from ``cl``'s home at the same motor values,
    its family's plug-ins those the family gives for the new placements
    (``Family.for_placements``: by default none of those made for the nominal geometry,
    such as an assembly-mode classifier)."""
    solver = LoopSolver(tree, cl.closures, cl.couplings, tree.createData())
    first = closed_loop_model(
        name=cl.name,
        model=tree,
        closures=cl.closures,
        couplings=cl.couplings,
        actuation=cl.actuation,
        q0=cl.q0,
        scale=cl.scale,
        solver=solver,
        tolerance=cl.tolerance,
        respect_limits=cl.respect_limits,
        singular_rcond=cl.singular_rcond,
        end_effectors=cl.end_effectors,
        family=cl.family.for_placements(tree),
    )
    sol = forward_kinematics(first, motor_values(cl, cl.q0), FKOptions(q0=cl.q0, mode="any"))
    home = np.array(sol.q, dtype=float)
    home.setflags(write=False)
    tree.referenceConfigurations["home"] = home.copy()
    return replace(first, q0=home, end_effectors_given=cl.end_effectors_given)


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
