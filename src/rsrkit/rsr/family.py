"""The 3-RSR family's plug-ins for the generic core: its assembly modes and their
classifier, the closed-form prediction of cold forward-kinematics starts (numpy, and as
a compiled capsule for the native engine), the IK seeds, how its loops are named and its answers'
class ([`StackSolution`][], platforms included).

[`stack_family`][] builds the [`Family`][core.model.family.Family] of one loaded stack
from its design and model; the core's solvers call its plain functions and never the
[`Stack`][] facade.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pinocchio as pin

from ..core.frames import frame_id
from ..core.loops import Actuation
from ..core.model import Family, ModePairs
from ..core.model.motors import motor_map
from ..core.solve.forward import ForwardSolution
from ..core.solve.inverse import FrameTarget
from ..errors import RsrkitError
from . import native as kernels
from .calibration import CALIBRATION_SETS, calibration_parameters
from .closed_form import design_poses
from .layout import stack_names
from .parameters import StackDesign

__all__ = [
    "DESIGNED",
    "MODE_TOLERANCE",
    "OTHER",
    "LayerIndex",
    "MirrorStack",
    "StackSolution",
    "layer_indices",
    "stack_family",
]

DESIGNED = "designed"
OTHER = "other"
#: Largest |passive + input| [rad] still counted as the designed mode.
MODE_TOLERANCE = 1e-6
_COS_TOLERANCE = float(np.cos(MODE_TOLERANCE))


@dataclass(frozen=True)
class LayerIndex:
    """Where one 3-RSR layer's joints and platform sit in the model.

    Attributes:
        layer: 1-based layer number, bottom first.
        input_q: q indices of the three input revolutes (motor or coupled).
        passive_q: q indices of the three platform-side revolutes.
        platform: name of the platform link (its frame is the platform frame O_n).
        platform_frame: frame id of ``platform``.
        platform_joint: joint id of the platform's floating joint.
    """

    layer: int
    input_q: tuple[int, int, int]
    passive_q: tuple[int, int, int]
    platform: str
    platform_frame: int
    platform_joint: int


@dataclass(frozen=True)
class StackSolution(ForwardSolution):
    """A forward-kinematics solution of a 3-RSR stack.

    Attributes:
        platforms: world pose of every platform, bottom to top.
    """

    platforms: tuple[pin.SE3, ...] = ()

    @property
    def beta(self) -> np.ndarray:
        """The motor inputs [rad] (the paper's beta)."""
        return self.motors

    @property
    def top(self) -> pin.SE3:
        """Pose of the top platform in the world frame."""
        return self.platforms[-1]


def layer_indices(model: pin.Model, design: StackDesign) -> tuple[LayerIndex, ...]:
    """Where each layer of ``design`` sits in ``model`` (KeyError/RuntimeError when the
    model lacks its names)."""

    def q_of(name: str) -> int:
        return model.joints[model.getJointId(name)].idx_q

    out = []
    for layer in stack_names(design.layers):
        first, second, third = layer.legs
        out.append(
            LayerIndex(
                layer=layer.layer,
                input_q=(
                    q_of(first.input_joint),
                    q_of(second.input_joint),
                    q_of(third.input_joint),
                ),
                passive_q=(
                    q_of(first.passive_joint),
                    q_of(second.passive_joint),
                    q_of(third.passive_joint),
                ),
                platform=layer.platform_link,
                platform_frame=model.getFrameId(layer.platform_link, pin.FrameType.BODY),
                platform_joint=model.getJointId(layer.platform_joint),
            )
        )
    return tuple(out)


@dataclass(frozen=True, eq=False)
class MirrorStack:
    """What the 3-RSR family knows of one loaded stack: its design, where its layers sit,
    and the home configuration its predictions start from.

    Attributes:
        design: the layer parameters, number of layers and coupling.
        layers: per-layer index of joints and platforms, bottom first.
        model: the kinematic tree.
        q0: the closed home configuration.
        actuation: the motors.
    """

    design: StackDesign
    layers: tuple[LayerIndex, ...]
    model: pin.Model
    q0: np.ndarray
    actuation: Actuation

    @cached_property
    def motor_limits(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(lower, upper, limited) of the motors' URDF ranges (for the IK seeds)."""
        m = motor_map(self.model, self.actuation, 1.0, True)
        return m.lower, m.upper, m.limited

    @property
    def classifiable(self) -> bool:
        """Equal radii: the designed mode is the mirror one and has the joint-space test."""
        return self.design.layer.equal_radii

    @cached_property
    def input_q(self) -> np.ndarray:
        """(layers, 3) q indices of the input revolutes."""
        return np.array([la.input_q for la in self.layers], dtype=int).reshape(-1, 3)

    @cached_property
    def passive_q(self) -> np.ndarray:
        """(layers, 3) q indices of the platform-side revolutes."""
        return np.array([la.passive_q for la in self.layers], dtype=int).reshape(-1, 3)

    def assembly_mode(self, q: np.ndarray) -> str:
        """``designed`` when every platform-side revolute is at minus its leg's input
        (modulo 2 pi): each platform is the mirror of its base in the knee plane."""
        aligned = np.cos(q[self.passive_q] + q[self.input_q]).min() >= _COS_TOLERANCE
        return DESIGNED if aligned else OTHER

    def predict(self, motors: np.ndarray) -> np.ndarray | None:
        """The designed-mode configuration from the closed form (equal radii only): the
        compiled prediction ([`rsrkit.rsr.native.prediction`][]), else numpy's."""
        if not self.classifiable:
            return None
        if kernels.available():
            return self._compiled.predict(motors, self.q0)
        motors = np.atleast_2d(np.asarray(motors, dtype=float))
        try:
            return self._configurations(motors, design_poses(self.design, motors))[0]
        except RsrkitError:  # a degenerate knee triangle: no prediction
            return None

    def native_predictor(self) -> object | None:
        """[`predict`][] for the native engine: the capsule of the compiled prediction
        (rsrkit/rsr/native/stack_kernels.hpp), or None (unequal radii, no kernels)."""
        if not self.classifiable or not kernels.available():
            return None
        return self._compiled.capsule()

    @cached_property
    def _compiled(self):
        """The kernels' prediction of this stack (built once; the kernels are available)."""
        return kernels.prediction(self)

    def predict_many(self, motor_rows: np.ndarray) -> np.ndarray | None:
        """[`predict`][] of every row at once, (N, nq): the closed form vectorised over
        the batch (rows without a prediction, a degenerate knee triangle, are NaN)."""
        if not self.classifiable:
            return None
        motors = np.atleast_2d(np.asarray(motor_rows, dtype=float))
        try:
            poses = design_poses(self.design, motors)
        except RsrkitError:  # some row is degenerate: row by row
            return self._row_by_row(motors)
        return self._configurations(motors, poses)

    def _configurations(self, motors: np.ndarray, poses) -> np.ndarray:
        """The designed-mode configurations, (N, nq), that put the platforms at ``poses``
        (closed_form.StackPoses of the (N, motors) rows ``motors``)."""
        model = self.model
        q = np.tile(np.asarray(self.q0, dtype=float), (len(motors), 1))
        eye = np.broadcast_to(np.eye(3), (len(motors), 3, 3))
        world = {0: (eye, np.zeros((len(motors), 3)))}  # joint id -> world (R, p)
        for k, layer in enumerate(self.layers):
            beta = motors[:, :3] if self.design.coupled else motors[:, 3 * k : 3 * (k + 1)]
            q[:, list(layer.input_q)] = beta
            q[:, list(layer.passive_q)] = -beta
            frame = model.frames[layer.platform_frame].placement
            platform = poses.platforms[k]
            R = platform.rotation @ frame.rotation.T
            p = platform.position - R @ frame.translation
            joint = layer.platform_joint
            world[joint] = (R, p)
            parent_R, parent_p = world[model.parents[joint]]
            placement = model.jointPlacements[joint]
            M_R = parent_R @ placement.rotation
            M_p = parent_p + parent_R @ placement.translation
            local_R = np.swapaxes(M_R, 1, 2) @ R
            local_p = np.einsum("nji,nj->ni", M_R, p - M_p)
            idx = model.joints[joint].idx_q
            q[:, idx : idx + 3] = local_p
            q[:, idx + 3 : idx + 7] = _quaternions(local_R)
        return q

    def _row_by_row(self, motors: np.ndarray) -> np.ndarray:
        out = np.full((len(motors), self.model.nq), np.nan)
        for i, row in enumerate(motors):
            guess = self.predict(np.asarray(row, dtype=float))
            if guess is not None:
                out[i] = guess
        return out

    @cached_property
    def home_platforms(self) -> tuple[pin.SE3, ...]:
        """World poses of the platforms at home, bottom to top."""
        data = self.model.createData()
        pin.forwardKinematics(self.model, data, self.q0)
        return tuple(
            pin.updateFramePlacement(self.model, data, layer.platform_frame).copy()
            for layer in self.layers
        )

    def ik_seeds(self, targets: Sequence[FrameTarget]) -> list[np.ndarray]:
        """Inputs [rad] from the height/tilt closed form for targets on platforms (equal
        radii, coupled); see [`rsrkit.rsr.kinematics.frame_ik_seeds`][]."""
        from .kinematics import frame_ik_seeds

        return frame_ik_seeds(self, targets)


def _describe_legs(loops: Sequence[int]) -> str:
    """Loop k of a stack is leg ((k - 1) mod 3) + 1 of layer ((k - 1) // 3) + 1."""
    return f"legs (loops) involved: {list(loops)}"


def stack_family(stack: MirrorStack) -> Family:
    """The core's plug-ins of one 3-RSR stack."""
    classifiable = stack.classifiable
    pairs = None
    if classifiable:
        pairs = ModePairs(
            stack.passive_q.reshape(-1),
            stack.input_q.reshape(-1),
            MODE_TOLERANCE,
            DESIGNED,
            OTHER,
        )
    platform_ids = [frame_id(stack.model, layer.platform) for layer in stack.layers]
    return Family(
        name="rsr",
        designed_mode=DESIGNED if classifiable else None,
        assembly_modes=(DESIGNED, OTHER) if classifiable else (),
        classify=stack.assembly_mode if classifiable else None,
        mode_pairs=pairs,
        # a predictor even without equal radii (it then predicts nothing): the engine
        # asks it, as it always has
        predict=stack.predict,
        predict_many=stack.predict_many,
        native_predictor=stack.native_predictor() if classifiable else None,
        ik_seeds=stack.ik_seeds,
        describe_loops=_describe_legs,
        platform=stack.layers[-1].platform,
        solution=(StackSolution, (("platforms", platform_ids),)),
        calibration_sets=CALIBRATION_SETS,
        calibration_parameters=lambda _model, name: calibration_parameters(stack.design, name),
        outside_workspace=_outside_workspace(stack.design) if classifiable else None,
    )


def _outside_workspace(design: StackDesign) -> Callable[[np.ndarray], np.ndarray] | None:
    """Family.outside_workspace of a coupled stack with equal radii: the rows that
    [`rsrkit.rsr.workspace.classify`][] does not label ``closed`` (its collision test, the
    crossed legs and the leg conditioning); None for an uncoupled stack, which it does
    not classify."""
    if not design.coupled:
        return None

    def outside(motor_rows: np.ndarray) -> np.ndarray:
        from . import workspace

        rows = np.atleast_2d(np.asarray(motor_rows, dtype=float))
        labels = workspace.classify(rows[:, :3], design.layer, design.layers).label
        return labels != workspace.CLOSED

    return outside


def _quaternions(R: np.ndarray) -> np.ndarray:
    """(N, 4) unit quaternions (x, y, z, w) of (N, 3, 3) rotations, by Eigen's algorithm
    (the one behind ``pin.SE3ToXYZQUAT``, so that the signs agree)."""
    out = np.empty((R.shape[0], 4))
    trace = R[:, 0, 0] + R[:, 1, 1] + R[:, 2, 2]
    pos = trace > 0.0
    t = np.sqrt(trace[pos] + 1.0)
    out[pos, 3] = 0.5 * t
    t = 0.5 / t
    Rp = R[pos]
    out[pos, 0] = (Rp[:, 2, 1] - Rp[:, 1, 2]) * t
    out[pos, 1] = (Rp[:, 0, 2] - Rp[:, 2, 0]) * t
    out[pos, 2] = (Rp[:, 1, 0] - Rp[:, 0, 1]) * t
    for n in np.flatnonzero(~pos):
        m = R[n]
        i = 0
        if m[1, 1] > m[0, 0]:
            i = 1
        if m[2, 2] > m[i, i]:
            i = 2
        j, k = (i + 1) % 3, (i + 2) % 3
        t = np.sqrt(m[i, i] - m[j, j] - m[k, k] + 1.0)
        out[n, i] = 0.5 * t
        t = 0.5 / t
        out[n, 3] = (m[k, j] - m[j, k]) * t
        out[n, j] = (m[j, i] + m[i, j]) * t
        out[n, k] = (m[k, i] + m[i, k]) * t
    return out
