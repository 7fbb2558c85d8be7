"""Loop closures, joint couplings and actuation, and the Pinocchio constraint objects they make.

This is the one module that builds Pinocchio's constraint classes: the 4.1 constraint
models (``pin.ConstraintModel`` around point and frame anchors) that the closure solver
and ``pin.ConstraintCholeskyDecomposition`` use, the legacy ``pin.RigidConstraintModel``
that ``pin.initConstraintDynamics`` / ``pin.constraintDynamics`` consume (each named after
its loop, ``frameA-frameB``), and the couplings as Pinocchio mimic joints
([`mimic_model`][], what ``buildModelFromUrdf(..., mimic=True)`` makes of the URDF's
``<mimic>`` tags). Pinocchio 4.1 has no joint-coupling constraint and its constraint
algorithms refuse mimic joints, so a coupled mechanism is simulated by Pinocchio either
through rsrkit ([`rsrkit.core.dynamics.simulation`][]) or on the mimic model with the
algorithms that accept it. Their quirks are recorded in ``docs/pinocchio_notes.md``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..errors import ModelFormatError, ParameterError
from .frames import frame_id

__all__ = [
    "LOOP_ROWS",
    "Actuation",
    "JointCoupling",
    "LoopClosure",
    "angular_motors",
    "constraint_datas",
    "constraint_models",
    "coupling_matrix",
    "expand_configuration",
    "is_prismatic",
    "make_loop_closures",
    "mimic_model",
    "mimic_unsupported",
    "reduce_configuration",
    "rigid_constraint_models",
]

#: Loop type -> number of scalar equations.
LOOP_ROWS = {"3d": 3, "6d": 6}
_ANCHORS = {"3d": pin.PointAnchorConstraintModel, "6d": pin.FrameAnchorConstraintModel}
_CONTACTS = {"3d": pin.ContactType.CONTACT_3D, "6d": pin.ContactType.CONTACT_6D}


@dataclass(frozen=True)
class LoopClosure:
    """One loop: frame B (on one branch) brought onto frame A (on the other).

    Attributes:
        frame_a, frame_b: frame names in the model.
        type: ``3d`` (the frame origins coincide: a spherical joint) or ``6d`` (the frames
            coincide: a weld).
        joint_a, joint_b: parent joint ids of the frames.
        placement_a, placement_b: frame placements in their parent joint frames.
    """

    frame_a: str
    frame_b: str
    type: str
    joint_a: int
    joint_b: int
    placement_a: pin.SE3
    placement_b: pin.SE3

    @property
    def rows(self) -> int:
        """Number of scalar constraint equations (3 or 6)."""
        return LOOP_ROWS[self.type]

    @property
    def name(self) -> str:
        return f"{self.frame_a}-{self.frame_b}"


@dataclass(frozen=True)
class JointCoupling:
    """A linear joint-space constraint q_follower = multiplier q_leader + offset.

    This is what a URDF ``<mimic>`` tag means. rsrkit keeps it as a constraint row
    rather than a Pinocchio mimic joint, which 4.1's constraint algorithms refuse.
    """

    follower: str
    leader: str
    multiplier: float
    offset: float
    follower_q: int
    follower_v: int
    leader_q: int
    leader_v: int

    def residual(self, q: np.ndarray) -> float:
        """q_f - m q_l - offset [rad or m]."""
        return float(q[self.follower_q] - self.multiplier * q[self.leader_q] - self.offset)


@dataclass(frozen=True)
class Actuation:
    """The actuated joints (``name_mot``), in that order, and where they sit in q and v."""

    motors: tuple[str, ...]
    idx_q: tuple[int, ...]
    idx_v: tuple[int, ...]


def is_prismatic(joint: pin.JointModel) -> bool:
    """A prismatic joint (``PX``, ``PY``, ``PZ``, ``PrismaticUnaligned``): its value is a
    length [m] and its effort a force [N], where a revolute's are an angle and a torque."""
    kind = joint.shortname().removeprefix("JointModel")
    return kind.startswith("P") and not kind.startswith("Planar")


def angular_motors(model: pin.Model, actuation: Actuation) -> np.ndarray:
    """(motors,) True for the angular motors (revolute, continuous), False for the
    prismatic ones, in ``actuation.motors`` order."""
    return np.array(
        [not is_prismatic(model.joints[model.getJointId(n)]) for n in actuation.motors],
        dtype=bool,
    )


def make_loop_closures(
    model: pin.Model, pairs: Sequence[tuple[str, str]], types: Sequence[str], source: str
) -> tuple[LoopClosure, ...]:
    """LoopClosure objects for frame-name pairs; a missing frame raises ModelFormatError."""
    out = []
    for (a, b), kind in zip(pairs, types, strict=True):
        if kind not in LOOP_ROWS:
            raise ModelFormatError(
                f"{source}: loop {a}-{b} has type {kind!r}; valid: {', '.join(LOOP_ROWS)}"
            )
        for name in (a, b):
            if not model.existFrame(name):
                raise ModelFormatError(
                    f"{source}: loop frame {name!r} does not exist in the URDF; frames with "
                    f"'closedloop' in their name: {_similar_frames(model)}"
                )
        fa = model.frames[frame_id(model, a)]
        fb = model.frames[frame_id(model, b)]
        if fa.parentJoint == fb.parentJoint:
            raise ModelFormatError(
                f"{source}: loop {a}-{b} joins two frames of the same body (joint "
                f"{model.names[fa.parentJoint]!r}); a loop must join two branches"
            )
        out.append(
            LoopClosure(
                a, b, kind, fa.parentJoint, fb.parentJoint, fa.placement.copy(), fb.placement.copy()
            )
        )
    return tuple(out)


def _similar_frames(model: pin.Model) -> list[str]:
    names = sorted({f.name for f in model.frames if "closedloop" in f.name.lower()})
    return names[:20] or ["(none)"]


def constraint_models(
    model: pin.Model, closures: Sequence[LoopClosure]
) -> pin.StdVec_ConstraintModel:
    """Pinocchio 4.1 constraint models of the loops (point or frame anchors).

    They come in a ``pin.StdVec_ConstraintModel``: a plain Python list given to
    ``ConstraintCholeskyDecomposition.compute`` aborts the interpreter.
    """
    models = pin.StdVec_ConstraintModel()
    for c in closures:
        anchor = _ANCHORS[c.type](model, c.joint_a, c.placement_a, c.joint_b, c.placement_b)
        anchor.name = c.name
        wrapped = pin.ConstraintModel(anchor)
        wrapped.name = c.name  # the wrapper does not take the anchor's name
        models.append(wrapped)
    return models


def constraint_datas(models: pin.StdVec_ConstraintModel) -> pin.StdVec_ConstraintData:
    """One ``createData()`` per constraint model, in a ``pin.StdVec_ConstraintData``."""
    datas = pin.StdVec_ConstraintData()
    for cm in models:
        datas.append(cm.createData())
    return datas


def rigid_constraint_models(
    model: pin.Model,
    closures: Sequence[LoopClosure],
    baumgarte: tuple[float, float] = (0.0, 0.0),
) -> pin.StdVec_RigidConstraintModel:
    """The loops as legacy ``pin.RigidConstraintModel`` (LOCAL), for ``constraintDynamics``.

    Each is named after its loop (``name``: ``frameA-frameB``). Couplings are not among
    them: 4.1 has no joint-coupling constraint (see [`mimic_model`][]).

    Args:
        model: the kinematic tree (or its [`mimic_model`][]: the joint ids are the same).
        closures: the loops (3d -> CONTACT_3D, 6d -> CONTACT_6D).
        baumgarte: (Kp [1/s^2], Kd [1/s]) of the loop-acceleration correction
            a_loop = -Kp e - Kd de/dt.
    """
    models = pin.StdVec_RigidConstraintModel()
    gains = pin.BaumgarteCorrectorParameters(float(baumgarte[0]), float(baumgarte[1]))
    for c in closures:
        cm = pin.RigidConstraintModel(
            _CONTACTS[c.type],
            model,
            c.joint_a,
            c.placement_a,
            c.joint_b,
            c.placement_b,
            pin.ReferenceFrame.LOCAL,
        )
        cm.name = c.name
        cm.setBaumgarteCorrectorParameters(gains)
        models.append(cm)
    return models


def mimic_model(model: pin.Model, couplings: Sequence[JointCoupling]) -> pin.Model:
    """The tree with each coupling's follower a ``pin.JointModelMimic`` of its leader.

    What ``pin.buildModelFromUrdf(urdf, mimic=True)`` reads from the ``<mimic>`` tags
    (``pin.transformJointIntoMimic`` with the tag's multiplier and offset): joint ids and
    frames are unchanged, the followers' coordinates leave q and v
    ([`reduce_configuration`][], [`expand_configuration`][]). Pinocchio 4.1's
    ``rnea``, ``nle``, ``crba``, kinematics and frame Jacobians accept it and see the
    coupled mechanism; ``aba``, ``initConstraintDynamics`` / ``constraintDynamics``,
    ``getConstraintsJacobian`` and ``ConstraintCholeskyDecomposition`` refuse it
    (``docs/pinocchio_notes.md``).
    """
    unsupported = mimic_unsupported(model, couplings)
    if unsupported:
        pairs = ", ".join(f"{c.follower} <- {c.leader}" for c in unsupported)
        raise ModelFormatError(
            f"{len(unsupported)} of the couplings ({pairs}) have their leader after their "
            "follower in the tree, which Pinocchio 4.1's mimic joints cannot express "
            "(pin.transformJointIntoMimic refuses it): no mimic model of this mechanism; "
            "its couplings are enforced as constraint rows by rsrkit's solvers and simulation"
        )
    out = model
    for c in couplings:
        out = pin.transformJointIntoMimic(
            out,
            out.getJointId(c.leader),
            out.getJointId(c.follower),
            float(c.multiplier),
            float(c.offset),
        )
    return out


def mimic_unsupported(model: pin.Model, couplings: Sequence[JointCoupling]) -> list[JointCoupling]:
    """The couplings whose leader comes after their follower in the tree (a larger joint
    id): Pinocchio 4.1's ``transformJointIntoMimic`` refuses them ("index_mimicking is
    greater than index_mimicked"), so [`mimic_model`][] cannot hold them."""
    return [c for c in couplings if model.getJointId(c.leader) > model.getJointId(c.follower)]


def _kept(size: int, couplings: Sequence[JointCoupling], velocity: bool) -> np.ndarray:
    followers = {c.follower_v if velocity else c.follower_q for c in couplings}
    if followers and max(followers) >= size:
        space = "velocity" if velocity else "configuration"
        raise ParameterError(
            f"a tree {space} vector has at least {max(followers) + 1} entries (the couplings' "
            f"followers sit up to index {max(followers)}), got {size}"
        )
    return np.array([i for i in range(size) if i not in followers], dtype=int)


def reduce_configuration(
    x: np.ndarray, couplings: Sequence[JointCoupling], *, velocity: bool = False
) -> np.ndarray:
    """The [`mimic_model`][] vector of a tree configuration (``velocity``: of a tree
    velocity, acceleration or torque-space vector): the followers' coordinates dropped."""
    x = np.asarray(x, dtype=float)
    return x[_kept(x.size, couplings, velocity)].copy()


def expand_configuration(
    x_mimic: np.ndarray, couplings: Sequence[JointCoupling], *, velocity: bool = False
) -> np.ndarray:
    """The tree vector of a [`mimic_model`][] one: each follower set to multiplier *
    leader + offset [rad or m] (``velocity``: multiplier * leader), so that every
    coupling residual is zero."""
    x_mimic = np.asarray(x_mimic, dtype=float)
    full = np.zeros(x_mimic.size + len(couplings))
    full[_kept(full.size, couplings, velocity)] = x_mimic
    for c in couplings:
        if velocity:
            full[c.follower_v] = c.multiplier * full[c.leader_v]
        else:
            full[c.follower_q] = c.multiplier * full[c.leader_q] + c.offset
    return full


def coupling_matrix(nv: int, couplings: Sequence[JointCoupling]) -> np.ndarray:
    """d(coupling residuals)/dv, shape (couplings, nv): +1 on the follower, -m on the leader."""
    C = np.zeros((len(couplings), nv))
    for k, c in enumerate(couplings):
        C[k, c.follower_v] += 1.0
        C[k, c.leader_v] -= c.multiplier
    return C
