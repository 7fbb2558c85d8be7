"""A 3-RSR stack as a mechanism: the generic facade plus what the family knows.

[`Stack`][] is a [`Mechanism`][] whose
[`Family`][core.model.family.Family] the 3-RSR family fills ([`rsrkit.rsr.family`][]):
the designed (mirror) assembly mode and its classifier, the closed-form prediction that
seeds a cold forward-kinematics solve, the platforms as end effectors; and it adds the
paper's conveniences (``beta2`` for an uncoupled double, height/tilt IK).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import cast

import numpy as np
import pinocchio as pin

from ..core.mechanism import Mechanism
from ..core.model.motors import motor_vector
from ..core.solve.forward import ForwardSolution
from ..errors import ParameterError
from .family import (
    DESIGNED,
    MODE_TOLERANCE,
    OTHER,
    LayerIndex,
    MirrorStack,
    StackSolution,
    layer_indices,
    stack_family,
)
from .layout import motor_names
from .parameters import StackDesign

__all__ = ["DESIGNED", "MODE_TOLERANCE", "OTHER", "LayerIndex", "Stack", "StackSolution"]


class Stack(Mechanism):
    """A stack of 3-RSR layers (the paper's single and double layer, or N layers).

    Attributes (beyond [`Mechanism`][]'s):
        design: the layer parameters, number of layers and coupling.
        layers: per-layer index of joints and platforms, bottom first.
    """

    def __init__(self, *, design: StackDesign, **kwargs):
        model = kwargs["model"]
        layers = layer_indices(model, design)
        driven = motor_names(design.layers, design.coupled)
        if tuple(kwargs["actuation"].motors) != driven:  # the loader names the record
            raise KeyError(
                f"its motors are {', '.join(kwargs['actuation'].motors) or 'none'}, where the "
                f"design is driven by {', '.join(driven)}"
            )
        kwargs.setdefault("end_effectors", tuple(layer.platform for layer in layers))
        home = np.array(kwargs["q0"], dtype=float)
        home.setflags(write=False)
        self.mirror = MirrorStack(design, layers, model, home, kwargs["actuation"])
        super().__init__(family=stack_family(self.mirror), **kwargs)
        self.design = design
        self.layers = layers
        self.layer_input_q = self.mirror.input_q
        self.layer_passive_q = self.mirror.passive_q
        self._platform_names = tuple(layer.platform for layer in layers)
        #: an uncoupled double, whose motors may be given as beta and beta2
        self._motors = len(self.actuation.motors)
        self._beta2_split = design.layers == 2 and self._motors % 2 == 0

    @property
    def classifiable(self) -> bool:
        """Equal radii: the designed mode is the mirror one and has the joint-space test."""
        return self.mirror.classifiable

    @property
    def platform_names(self) -> tuple[str, ...]:
        """Platform links bottom to top."""
        return self._platform_names

    def platform_poses(self, q: np.ndarray) -> list[pin.SE3]:
        """World poses of the platforms, bottom to top, at configuration q."""
        q = self.check_configuration(q)
        return list(self.frame_placements(q, self.platform_names).values())

    # -- conveniences of the paper ----------------------------------------------------------
    def inputs(self, beta: Sequence[float] | np.ndarray, beta2=None) -> np.ndarray:
        """The motor vector from ``beta`` (and ``beta2``, an uncoupled double's upper layer)."""
        if beta2 is None:
            n = np.size(beta) if isinstance(beta, (list, tuple, np.ndarray)) else 0
            if n * 2 == len(self.actuation.motors) and self.design.layers == 2:
                raise ParameterError(
                    f"{self.name} has {2 * n} motors; got {n} values: give beta2 for the upper "
                    "layer's inputs"
                )
            return motor_vector(self.closed_loop, beta)
        try:
            joined = np.concatenate(
                [
                    np.asarray(beta, dtype=float).reshape(-1),
                    np.asarray(beta2, dtype=float).reshape(-1),
                ]
            )
        except (TypeError, ValueError):
            raise ParameterError(
                f"beta and beta2 must be numbers in rad, got {beta!r}, {beta2!r}"
            ) from None
        return motor_vector(self.closed_loop, joined)

    def forward_kinematics(
        self,
        motors: Sequence[float] | np.ndarray,
        beta2: Sequence[float] | np.ndarray | None = None,
        *,
        q0: np.ndarray | ForwardSolution | None = None,
        frames: Sequence[str] | None = None,
        mode: str | None = None,
        tol: float | None = None,
        max_iter: int = 30,
        raise_on_failure: bool = True,
        check_singularity: bool = True,
        predict: bool = True,
    ) -> StackSolution:
        """Close the loops with the motors at ``motors`` (the paper's beta) [rad];
        ``beta2``: the upper layer's inputs of an uncoupled double. The keyword arguments
        are [`Mechanism.forward_kinematics`][]'s; the answer carries the platforms' poses."""
        if beta2 is not None or (self._beta2_split and self._needs_beta2(motors)):
            motors = self.inputs(motors, beta2)
        # The options by name rather than **options: a warm call along a trajectory spends
        # 0.2-0.4 us less (tests/test_kinematics.py keeps the two signatures equal). The
        # family's answer class (stack_family's ``solution``) makes every answer,
        # converged or not, a StackSolution.
        solution = Mechanism.forward_kinematics(
            self,
            motors,
            q0=q0,
            frames=frames,
            mode=mode,
            tol=tol,
            max_iter=max_iter,
            raise_on_failure=raise_on_failure,
            check_singularity=check_singularity,
            predict=predict,
        )
        return cast(StackSolution, solution)

    def _needs_beta2(self, motors) -> bool:
        """Three values for an uncoupled double: [`inputs`][] explains beta2."""
        if self.design.layers != 2:
            return False
        n = motors.size if isinstance(motors, np.ndarray) else np.size(motors)
        return 2 * n == self._motors

    def height_tilt_ik(
        self, height: float, rx: float, ry: float, branch: str = "inward", **options
    ):
        """Inputs [rad] that put the top platform at (height [m], rx, ry [rad]); see
        [`rsrkit.rsr.kinematics.height_tilt_ik`][]."""
        from .kinematics import height_tilt_ik

        return height_tilt_ik(self, height, rx, ry, branch=branch, **options)
