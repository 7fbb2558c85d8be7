"""Screw-theory analysis of the 3-RSR branches, layer by layer (the paper's section III).

One branch (leg) of a layer is R-S-R: the input revolute at A_i (axis t_i), the knee,
a spherical joint at C_i (three rotations through C_i), and the platform revolute at
B_i (axis Rot t_i). Its five unit twists have rank 5, so each branch imposes exactly one
constraint wrench on its platform: the reciprocal of a rotation through C_i is a wrench
whose line passes through C_i, and for the two revolutes its line must meet both axes;
so the constraint is a pure force (pitch 0) through the knee meeting both revolute
axes (parallel to them when they are parallel, as at the level home pose). In the
designed (mirror) mode the two axes are mirror images in the knee plane, so they meet
on it and the three constraint forces lie in the knee plane: the platform (relative to
its base) may rotate about any line in the knee plane and translate along its normal,
a 2R1T system, the intersection of the three branch twist systems.

A stack adds the layers: the top platform's twist is the sum of every layer's relative
twist. Uncoupled, the layer systems simply add (two 3-systems that share the rotation
about the line where the two knee planes meet: dimension 5). Coupled, each upper input
revolute is driven by the platform revolute below it; decomposing a layer's platform
twist on its branches' joint twists gives those rates, which fix the next layer's twist.

The paper's eq. 8 ([`paper_eq8`][]) lists nine screws of one branch of the double
layer, in the branch frame of its Fig. 2: three parallel revolutes on the branch z axis
at z = 0 (the intermediate pivot), +a and -a, and two spherical joints at (b, 0, c) and
(-b, 0, -c). That is the serial chain R-S-R-S-R from the base to the top platform, and
its rank is 6: the chain alone would impose no constraint on the top platform. It does
NOT follow that the top platform has 6 DOF, nor that it has 3: the three chains are not
independent, they share the intermediate platform, so the analysis must be done per
layer (rank 5 per RSR branch, one constraint force each), see docs/errata.md. In rsrkit's
double layer the two knees of a branch are both on the inner side, at (b, 0, +c) and
(b, 0, -c) in that frame (mirror images in the branch xy-plane, not centrally
symmetric as eq. 8 has them); the chain's rank is 6 either way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..core.analysis.screws import (
    RANK_TOL,
    ScrewGeometry,
    ScrewSystem,
    column_basis,
    joint_twists,
    spherical_twists,
)
from ..core.frames import frame_id
from ..errors import ParameterError, SingularityError
from .layout import stack_names
from .stack import Stack

__all__ = [
    "EQ8_FRAME",
    "BranchAnalysis",
    "LayerAnalysis",
    "StackAnalysis",
    "analyse_branch",
    "analyse_layer",
    "analyse_stack",
    "branch_frame",
    "constraint_line",
    "double_branch_twists",
    "paper_eq8",
]


#: Frame label of the paper's eq. 8 coordinates.
EQ8_FRAME = "paper eq. 8 branch frame"


@dataclass(frozen=True, eq=False)
class BranchAnalysis:
    """One R-S-R branch at a configuration.

    Attributes:
        layer, leg: 1-based layer and leg numbers.
        twists: the five unit joint twists (input, knee x, y, z, passive), world frame,
            each oriented from the base toward the platform: a platform twist is their
            sum weighted by the joint velocities (the passive revolute's Jacobian column
            is negated, its parent in the tree being the platform).
        branch_frame: world placement of the branch frame (paper Fig. 2): origin at the
            platform revolute B_i, z along the platform normal, x toward the platform
            centre, y = z x x (along -Rot t_i).
        knee: knee centre C_i [m, world].
        rank: rank of ``twists`` (5 unless singular).
        constraint_wrenches: reciprocal wrench system of ``twists`` (world frame).
        constraints: geometry of each constraint wrench (point closest to the knee).
    """

    layer: int
    leg: int
    twists: ScrewSystem
    branch_frame: pin.SE3
    knee: np.ndarray
    rank: int
    constraint_wrenches: ScrewSystem
    constraints: tuple[ScrewGeometry, ...]

    def twists_in_branch_frame(self) -> ScrewSystem:
        """The five twists in the branch frame (coordinates about its origin)."""
        return self.twists.transformed(self.branch_frame.inverse(), self.frame_label)

    def constraints_in_branch_frame(self) -> ScrewSystem:
        return self.constraint_wrenches.transformed(self.branch_frame.inverse(), self.frame_label)

    @property
    def frame_label(self) -> str:
        return f"branch l{self.layer} leg {self.leg}"


@dataclass(frozen=True, eq=False)
class LayerAnalysis:
    """One layer: its three branches and its platform's motion relative to its base.

    Attributes:
        layer: 1-based layer number.
        branches: the three branch analyses.
        platform_twists: intersection of the branch twist systems (world frame): the
            twists of this layer's platform relative to its base.
        constraint_wrenches: union of the branches' constraint wrenches (world frame).
    """

    layer: int
    branches: tuple[BranchAnalysis, BranchAnalysis, BranchAnalysis]
    platform_twists: ScrewSystem
    constraint_wrenches: ScrewSystem

    @property
    def dof(self) -> int:
        return self.platform_twists.rank()


@dataclass(frozen=True, eq=False)
class StackAnalysis:
    """The screw-theory answer for the whole stack.

    Attributes:
        layers: per-layer analyses, bottom first.
        platform_twists: the top platform's twist system (world frame).
        coupled: whether the upper layers' inputs are driven by the layer below.
    """

    layers: tuple[LayerAnalysis, ...]
    platform_twists: ScrewSystem
    coupled: bool

    @property
    def dof(self) -> int:
        return self.platform_twists.rank()


def _require_stack(mech: Stack) -> None:
    if not isinstance(mech, Stack):
        raise ParameterError(
            f"the branch analysis needs a 3-RSR stack; {mech.name} is not one (use "
            "rsrkit.mobility.mobility for any closed-loop model)"
        )


def _check(mech: Stack, layer: int, leg: int) -> None:
    _require_stack(mech)
    n = len(mech.layers)
    if not (isinstance(layer, int) and 1 <= layer <= n):
        raise ParameterError(f"layer must be 1..{n} for {mech.name}, got {layer!r}")
    if not (isinstance(leg, int) and 1 <= leg <= 3):
        raise ParameterError(f"leg must be 1, 2 or 3, got {leg!r}")


def branch_frame(mech: Stack, q: np.ndarray, layer: int, leg: int) -> pin.SE3:
    """World placement of the paper's branch frame of one leg (see BranchAnalysis)."""
    _check(mech, layer, leg)
    model, data = mech.model, mech.model.createData()
    pin.framesForwardKinematics(model, data, np.asarray(q, dtype=float))
    names = stack_names(len(mech.layers))[layer - 1].legs[leg - 1]
    origin = data.oMi[model.getJointId(names.passive_joint)].translation
    platform = data.oMf[mech.layers[layer - 1].platform_frame]
    z = platform.rotation[:, 2]
    x = platform.translation - origin
    x = x - z * (z @ x)
    x = x / np.linalg.norm(x)
    return pin.SE3(np.column_stack([x, np.cross(z, x), z]), origin.copy())


def analyse_branch(mech: Stack, q: np.ndarray, layer: int, leg: int) -> BranchAnalysis:
    """Twists, rank and constraint wrench(es) of one R-S-R branch at q."""
    _check(mech, layer, leg)
    q = np.asarray(q, dtype=float)
    model, data = mech.model, mech.model.createData()
    pin.framesForwardKinematics(model, data, q)
    names = stack_names(len(mech.layers))[layer - 1].legs[leg - 1]
    knee = data.oMf[frame_id(model, names.frame_a)].translation.copy()
    first = joint_twists(model, data, q, [names.input_joint])
    last = joint_twists(model, data, q, [names.passive_joint])
    last = ScrewSystem(-last.matrix, last.kind, last.frame, last.labels)
    twists = first.union(spherical_twists(knee, "knee")).union(last)
    wrenches = twists.reciprocal()
    return BranchAnalysis(
        layer=layer,
        leg=leg,
        twists=twists,
        branch_frame=branch_frame(mech, q, layer, leg),
        knee=knee,
        rank=twists.rank(),
        constraint_wrenches=wrenches,
        constraints=tuple(wrenches.geometry(reference=knee)),
    )


def analyse_layer(mech: Stack, q: np.ndarray, layer: int) -> LayerAnalysis:
    """The three branches of a layer, their intersection and their constraint union."""
    first, second, third = (analyse_branch(mech, q, layer, leg) for leg in (1, 2, 3))
    branches = (first, second, third)
    twists = branches[0].twists
    wrenches = branches[0].constraint_wrenches
    for b in branches[1:]:
        twists = twists.intersection(b.twists)
        wrenches = wrenches.union(b.constraint_wrenches)
    return LayerAnalysis(layer, branches, twists, wrenches)


def _branch_rates(branch: BranchAnalysis, twist: np.ndarray) -> np.ndarray:
    """Joint rates (input, knee x, y, z, passive) that produce ``twist`` along a branch."""
    T = branch.twists.matrix
    rates, *_ = np.linalg.lstsq(T, twist, rcond=None)
    if np.linalg.norm(T @ rates - twist) > 1e-9 * max(1.0, float(np.linalg.norm(twist))):
        raise ParameterError(
            f"the twist is not in the span of branch l{branch.layer} leg {branch.leg}"
        )
    return rates


def analyse_stack(mech: Stack, q: np.ndarray, tol: float = RANK_TOL) -> StackAnalysis:
    """The top platform's twist system from the branches alone (no constraint Jacobian).

    Uncoupled: the sum of the layers' relative systems. Coupled: for each twist V_1 of
    the bottom platform (a basis of its system), the branch decomposition gives every
    platform-revolute rate, the couplings give the next layer's input rates, and the
    next layer's relative twist is the one of its system with those input rates;
    the top twist is the sum over the layers.
    """
    _require_stack(mech)
    q = np.asarray(q, dtype=float)
    layers = tuple(analyse_layer(mech, q, n) for n in range(1, len(mech.layers) + 1))
    coupled = bool(mech.design.coupled)
    if not coupled or len(layers) == 1:
        union = layers[0].platform_twists
        for la in layers[1:]:
            union = union.union(la.platform_twists)
        return StackAnalysis(layers, union.basis(tol), coupled)
    names = stack_names(len(layers))
    follower = {c.follower: c for c in mech.couplings}
    base = layers[0].platform_twists.basis(tol).matrix
    tops = []
    for k in range(base.shape[1]):
        twist = base[:, k]
        total = twist.copy()
        rates: dict[str, float] = {}
        for n, la in enumerate(layers):
            if n > 0:
                # Input rates of this layer from the couplings, then its twist.
                want = []
                for leg in names[n].legs:
                    c = follower.get(leg.input_joint)
                    if c is None or c.leader not in rates:
                        raise ParameterError(
                            f"{leg.input_joint} is not coupled to a joint of the layers below"
                        )
                    want.append(c.multiplier * rates[c.leader])
                basis = la.platform_twists.basis(tol).matrix
                A = np.array(
                    [
                        [_branch_rates(b, basis[:, j])[0] for j in range(basis.shape[1])]
                        for b in la.branches
                    ]
                )
                y, *_ = np.linalg.lstsq(A, np.array(want), rcond=None)
                if np.linalg.norm(A @ y - want) > 1e-9 * max(1.0, float(np.linalg.norm(want))):
                    raise SingularityError(
                        f"layer {n + 1} cannot follow its coupled inputs here (inverse singular)",
                        float(np.linalg.svd(A, compute_uv=False)[-1]),
                    )
                twist = basis @ y
                total = total + twist
            for b, leg in zip(la.branches, names[n].legs, strict=True):
                r = _branch_rates(b, twist)
                rates[leg.input_joint] = r[0]
                rates[leg.passive_joint] = r[-1]
        tops.append(total)
    system = ScrewSystem(column_basis(np.column_stack(tops), tol), "twist", "world")
    return StackAnalysis(layers, system, coupled)


def double_branch_twists(mech: Stack, q: np.ndarray, leg: int) -> ScrewSystem:
    """The whole branch of a double layer, base to top (R S R R S R: 10 twists), in the
    paper's branch frame at the intermediate pivot (layer 1's B_i)."""
    if len(mech.layers) != 2:
        raise ParameterError(f"{mech.name} is not a double layer (it has {len(mech.layers)})")
    lower, upper = analyse_branch(mech, q, 1, leg), analyse_branch(mech, q, 2, leg)
    whole = lower.twists.union(upper.twists)
    return whole.transformed(lower.branch_frame.inverse(), lower.frame_label)


def paper_eq8(a: float, b: float, c: float) -> ScrewSystem:
    """The nine unit screws of the paper's eq. 8 as printed, in its branch frame.

    The paper writes each screw as (s; s0); they are converted to Pinocchio's [v; w].
    Columns S11..S19: revolutes along y at z = 0, +a, -a; spherical joints (x, y, z
    rotations) at D1 = (b, 0, c) and E1 = (-b, 0, -c).
    """
    for name, v in (("a", a), ("b", b), ("c", c)):
        if not np.isfinite(v):
            raise ParameterError(f"eq. 8 parameter {name} must be finite [m], got {v!r}")
    plucker = np.array(
        [
            [0, 1, 0, 0, 0, 0],
            [0, 1, 0, -a, 0, 0],
            [0, 1, 0, a, 0, 0],
            [1, 0, 0, 0, c, 0],
            [0, 1, 0, -c, 0, b],
            [0, 0, 1, 0, -b, 0],
            [1, 0, 0, 0, -c, 0],
            [0, 1, 0, c, 0, -b],
            [0, 0, 1, 0, b, 0],
        ],
        dtype=float,
    ).T
    labels = tuple(f"S1{k}" for k in range(1, 10))
    return ScrewSystem.from_plucker(plucker, "twist", EQ8_FRAME, labels)


def constraint_line(geometry: ScrewGeometry) -> str:
    """A one-line description of a constraint wrench's line of action."""
    if geometry.point is None:
        return f"couple about {np.round(geometry.direction, 4).tolist()}"
    what = "force" if geometry.pitch == 0.0 else f"wrench of pitch {geometry.pitch:.4g} m"
    return (
        f"{what} along {np.round(geometry.direction, 4).tolist()} through "
        f"{np.round(geometry.point, 6).tolist()} m"
    )
