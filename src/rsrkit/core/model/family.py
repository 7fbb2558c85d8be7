"""A mechanism family's plug-ins: what the generic solvers ask of a family, as plain data.

The core knows no family. A family (a package of its own above the core, or a test's
small linkage) hands the model a [`Family`][]: its assembly modes and their classifier,
a closed-form predictor for cold forward-kinematics starts, seeds for inverse
kinematics, how error messages name its loops, its platform frame and the class of its
forward-kinematics answers. Every field has a neutral default: a robot without a family
(``GENERIC``) has no classifier, no predictor and no seeds.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

__all__ = ["GENERIC", "UNCLASSIFIED", "Family", "ModePairs"]

#: Mode of every configuration of a mechanism without a mode classifier.
UNCLASSIFIED = "unclassified"


@dataclass(frozen=True)
class ModePairs:
    """A family's mode test as data, for the native judge: a configuration is in the
    ``inside`` mode when cos(q[first[k]] + q[second[k]]) >= cos(tolerance) for every k
    (e.g. each output-side revolute of a loop at minus its input), else
    in the ``outside`` mode.

    Attributes:
        first, second: q indices (int arrays of equal length).
        tolerance: largest |q[first] + q[second]| (mod 2 pi) still inside [rad].
        inside, outside: the two mode names.
    """

    first: np.ndarray
    second: np.ndarray
    tolerance: float
    inside: str
    outside: str

    def mode(self, q: np.ndarray) -> str:
        """The mode of q by this test."""
        aligned = np.cos(q[self.first] + q[self.second]).min() >= np.cos(self.tolerance)
        return self.inside if aligned else self.outside


def _loops(loops: Sequence[int]) -> str:
    return f"loops involved: {list(loops)}"


@dataclass(frozen=True)
class Family:
    """The plug-ins of one mechanism family (all optional).

    Attributes:
        name: the family's name (its key in the family registry; ``generic`` for none).
        designed_mode: the assembly mode FK returns by default; None without a classifier.
        assembly_modes: the names ``classify`` can return.
        classify: q -> assembly mode of a closed configuration (None: ``unclassified``).
        mode_pairs: ``classify`` as data when it is an angle-sum test (the native judge
            uses it); None otherwise.
        predict: motors [rad or m] -> a configuration near the designed mode's closed one
            (closed form), or None where it gives none.
        predict_many: (N, motors) -> (N, nq) predictions (NaN rows where none); None:
            ``predict`` row by row.
        native_predictor: ``predict`` compiled, for the native engine: a PyCapsule of
            core/solve/native/predictor.hpp, or None.
        ik_seeds: frame targets -> motor vectors near IK answers (multi-start seeds).
        describe_loops: 1-based loop indices -> how error messages name them.
        platform: the frame the DOF analysis reports by default (None: a rule picks one).
        solution: (ForwardSolution subclass, ((field, frame ids), ...)): the class of the
            family's forward-kinematics answers and its extra fields, tuples of frame
            placements (e.g. a family's platforms); None: a plain ForwardSolution.
        calibration_sets: names of the family's calibration parameter sets (beside the
            generic ``motors`` and ``joints``).
        calibration_parameters: (model, set name) -> the ``ParameterSet`` of that name
            ([`rsrkit.core.calibration.parameters`][]); None without family sets.
        recalibrated: (family, pin.Model with other joint placements) -> the family of
            that model; None: [`without_geometry`][Family.without_geometry] (a classifier,
            predictor or seeds made for the nominal geometry would be wrong for it).
        outside_workspace: (N, motors) motor rows [rad or m] -> (N,) True where the
            family's workspace test says the built mechanism cannot take the setting
            although its loops may close there (parts colliding, legs crossed, a
            singular leg); None: the family has no such test (nothing is known to be
            outside).
    """

    name: str = "generic"
    designed_mode: str | None = None
    assembly_modes: tuple[str, ...] = ()
    classify: Callable[[np.ndarray], str] | None = None
    mode_pairs: ModePairs | None = None
    predict: Callable[[np.ndarray], np.ndarray | None] | None = None
    predict_many: Callable[[np.ndarray], np.ndarray | None] | None = None
    native_predictor: object | None = None
    ik_seeds: Callable[[Sequence[Any]], list[np.ndarray]] | None = None
    describe_loops: Callable[[Sequence[int]], str] = _loops
    platform: str | None = None
    solution: tuple | None = None
    calibration_sets: tuple[str, ...] = ()
    calibration_parameters: Callable[[Any, str], Any] | None = None
    recalibrated: Callable[[Family, Any], Family] | None = None
    outside_workspace: Callable[[np.ndarray], np.ndarray] | None = None

    def without_geometry(self) -> Family:
        """This family without the plug-ins made for its nominal geometry (the mode
        classifier, the predictors, the IK seeds, the workspace test): what a model with
        other joint placements can still use (its forward kinematics stays on the
        start's branch)."""
        return replace(
            self,
            designed_mode=None,
            assembly_modes=(),
            classify=None,
            mode_pairs=None,
            predict=None,
            predict_many=None,
            native_predictor=None,
            ik_seeds=None,
            outside_workspace=None,
        )

    def for_placements(self, model: Any) -> Family:
        """The family of ``model``, this family's tree with other joint placements
        (``recalibrated``, else [`without_geometry`][Family.without_geometry])."""
        if self.recalibrated is not None:
            return self.recalibrated(self, model)
        return self.without_geometry()

    def assembly_mode(self, q: np.ndarray) -> str:
        """Assembly mode of a closed configuration (``unclassified`` without a classifier)."""
        return UNCLASSIFIED if self.classify is None else self.classify(q)

    def predictions(self, motor_rows: np.ndarray, nq: int) -> np.ndarray | None:
        """``predict`` of each row, (N, nq) with NaN rows where it gives none; None when the
        family has no predictor."""
        if self.predict_many is not None:
            return self.predict_many(motor_rows)
        if self.predict is None:
            return None
        out = np.full((len(motor_rows), nq), np.nan)
        for i, motors in enumerate(motor_rows):
            guess = self.predict(np.asarray(motors, dtype=float))
            if guess is not None:
                out[i] = guess
        return out


#: The plug-ins of a robot without a family.
GENERIC = Family()
