"""The loaded mechanism: a Pinocchio kinematic tree plus its loops, motors and couplings."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..errors import ParameterError
from ..rsr.parameters import StackDesign
from .solve.closure import JointCoupling, LoopClosure, LoopSolver

if TYPE_CHECKING:
    from .solve.forward import ForwardSolution, InverseSolution


@dataclass(frozen=True)
class Actuation:
    """The actuated joints (``name_mot``) and where they sit in q and v."""

    motors: tuple[str, ...]
    idx_q: tuple[int, ...]
    idx_v: tuple[int, ...]


@dataclass(frozen=True)
class LayerIndex:
    """Where one 3-RSR layer's joints and platform sit in the model.

    Attributes:
        layer: 1-based layer number, bottom first.
        input_q: q indices of the three input revolutes (motor or coupled).
        passive_q: q indices of the three platform-side revolutes.
        platform: name of the platform link (its frame is the platform frame O_n).
        platform_frame: frame id of ``platform``.
    """

    layer: int
    input_q: tuple[int, int, int]
    passive_q: tuple[int, int, int]
    platform: str
    platform_frame: int


@dataclass(frozen=True, eq=False)
class Mechanism:
    """A closed-loop mechanism as Pinocchio sees it.

    Attributes:
        name: model name (folder name for loaded folders).
        model: the kinematic tree (loaded with ``mimic=False``).
        visual_model, collision_model: geometry attached to the tree.
        closures: the loop closures (cut joints), one per ``closed_loop`` entry.
        actuation: the motors.
        couplings: joint couplings read from the URDF mimic tags.
        q_home: the designed home configuration, every loop closed.
        design: the rsrkit design when the model is a 3-RSR stack, else None.
        layers: per-layer index of a 3-RSR stack (empty for other robots).
        source: folder the model was read from, None when built in memory.
        urdf_xml: the URDF text the model was built from.
    """

    name: str
    model: pin.Model
    visual_model: pin.GeometryModel
    collision_model: pin.GeometryModel
    closures: tuple[LoopClosure, ...]
    actuation: Actuation
    couplings: tuple[JointCoupling, ...]
    q_home: np.ndarray
    design: StackDesign | None = None
    layers: tuple[LayerIndex, ...] = ()
    source: Path | None = None
    urdf_xml: str = field(default="", repr=False)

    @cached_property
    def solver(self) -> LoopSolver:
        """The closure solver (workspace reused across calls)."""
        return LoopSolver(self.model, self.closures, self.couplings)

    @cached_property
    def motor_q(self) -> np.ndarray:
        """q indices of the motors (int array)."""
        return np.asarray(self.actuation.idx_q, dtype=int)

    @cached_property
    def motor_v(self) -> np.ndarray:
        """v indices of the motors (int array)."""
        return np.asarray(self.actuation.idx_v, dtype=int)

    @cached_property
    def motor_limits(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(lower, upper, limited) of the motors [rad]; URDF joints without lower/upper
        read as [0, 0] in Pinocchio and count as unlimited."""
        lo = self.model.lowerPositionLimit[self.motor_q].copy()
        hi = self.model.upperPositionLimit[self.motor_q].copy()
        return lo, hi, lo < hi

    @cached_property
    def home_tangent(self) -> np.ndarray:
        """dq/d(motors) at the home configuration (nv x motors): the first-order predictor
        of a cold forward-kinematics solve."""
        from .solve.forward import closed_loop_tangent

        return closed_loop_tangent(self, self.solver.constraint_jacobian(self.q_home))

    @cached_property
    def joint_limits(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(idx_q, lower, upper) of the one-dof joints whose URDF gives a range."""
        idx, lo, hi = [], [], []
        for joint in self.model.joints[1:]:
            if joint.nq == 1:
                a = self.model.lowerPositionLimit[joint.idx_q]
                b = self.model.upperPositionLimit[joint.idx_q]
                if a < b:
                    idx.append(joint.idx_q)
                    lo.append(a)
                    hi.append(b)
        return np.array(idx, dtype=int), np.array(lo), np.array(hi)

    def within_limits(self, q: np.ndarray, margin: float = 1e-9) -> bool:
        """Every one-dof joint within its URDF range (up to ``margin``) at q."""
        idx, lo, hi = self.joint_limits
        values = q[idx]
        return bool((values >= lo - margin).all() and (values <= hi + margin).all())

    @cached_property
    def tangent_template(self) -> np.ndarray:
        """(nv, motors) zeros with the identity in the motor rows (dq/dmotors of motors)."""
        T = np.zeros((self.model.nv, self.motor_v.size))
        T[self.motor_v, np.arange(self.motor_v.size)] = 1.0
        return T

    @cached_property
    def passive_v(self) -> np.ndarray:
        """v indices of every joint that is not a motor (int array, increasing)."""
        return np.setdiff1d(np.arange(self.model.nv), self.motor_v)

    @cached_property
    def layer_input_q(self) -> np.ndarray:
        """q indices of every layer's input revolutes, shape (layers, 3)."""
        return np.array([layer.input_q for layer in self.layers], dtype=int).reshape(-1, 3)

    @cached_property
    def layer_passive_q(self) -> np.ndarray:
        """q indices of every layer's platform-side revolutes, shape (layers, 3)."""
        return np.array([layer.passive_q for layer in self.layers], dtype=int).reshape(-1, 3)

    @property
    def constraint_models(self) -> pin.StdVec_ConstraintModel:
        """Pinocchio 4.1 constraint models of the loops (point / frame anchors)."""
        return self.solver.constraint_models

    @property
    def loop_rows(self) -> int:
        """Number of scalar loop-closure equations."""
        return self.solver.loop_rows

    @property
    def platform_names(self) -> tuple[str, ...]:
        """Platform links bottom to top (3-RSR stacks only)."""
        return tuple(layer.platform for layer in self.layers)

    def check_configuration(self, q, name: str = "q") -> np.ndarray:
        """``q`` as a finite float array of shape (nq,); ParameterError otherwise."""
        try:
            out = np.asarray(q, dtype=float)
        except (TypeError, ValueError):
            raise ParameterError(
                f"{name} must be {self.model.nq} numbers (a configuration of {self.name}), "
                f"got {type(q).__name__}"
            ) from None
        if out.shape != (self.model.nq,):
            raise ParameterError(
                f"{name} must have nq = {self.model.nq} entries, got shape {out.shape}"
            )
        if not np.all(np.isfinite(out)):
            raise ParameterError(f"{name} must be finite, got {out.tolist()}")
        return out

    def loop_residual(self, q: np.ndarray) -> float:
        """Largest loop or coupling error at q [m]."""
        return self.solver.max_error(self.check_configuration(q))

    def platform_poses(self, q: np.ndarray) -> list[pin.SE3]:
        """World poses of the platforms, bottom to top, at configuration q."""
        return self._platform_poses(self.check_configuration(q))

    def _platform_poses(self, q: np.ndarray) -> list[pin.SE3]:
        """platform_poses for a q already known to be a valid configuration."""
        data = self.solver.data
        pin.forwardKinematics(self.model, data, q)
        return [
            pin.updateFramePlacement(self.model, data, layer.platform_frame).copy()
            for layer in self.layers
        ]

    def forward_kinematics(
        self,
        beta: np.ndarray,
        beta2: np.ndarray | None = None,
        q0: np.ndarray | None = None,
        **options,
    ) -> ForwardSolution:
        """Close the loops with the motors at ``beta`` [rad]; see kinematics.forward_kinematics."""
        from .solve.forward import forward_kinematics

        return forward_kinematics(self, beta, beta2=beta2, q0=q0, **options)

    def inverse_kinematics(
        self, height: float, rx: float, ry: float, branch: str = "inward", **options
    ) -> InverseSolution:
        """Inputs that put the top platform at (height [m], rx, ry [rad]); see rsrkit.kinematics."""
        from .solve.forward import inverse_kinematics

        return inverse_kinematics(self, height, rx, ry, branch=branch, **options)
