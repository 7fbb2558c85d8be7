"""Calibration: identify a built mechanism's joint placements from measurements.

[`parameters`][rsrkit.core.calibration.parameters] says what may change (joint
placements along twists), [`measurements`][rsrkit.core.calibration.measurements] reads
what was measured, [`identify`][rsrkit.core.calibration.identify] fits the one to the
other on the closed-loop forward kinematics (derivatives:
[`derivatives`][rsrkit.core.calibration.derivatives]) and reports how well the data
determine it ([`identifiability`][rsrkit.core.calibration.identifiability]);
[`output`][rsrkit.core.calibration.output] writes the calibrated model folder;
[`plan`][rsrkit.core.calibration.plan] proposes where to measure.
"""

from .derivatives import identification_jacobian
from .identify import CalibrationOptions, CalibrationResult, calibrate
from .measurements import Measurements, from_arrays, read_measurements
from .output import write_calibrated
from .parameters import (
    Parameter,
    ParameterSet,
    PlacementDirection,
    apply,
    joint_placements,
    motor_offsets,
    parameter_set,
)
from .plan import CalibrationPlan, calibration_plan, observability

__all__ = [
    "CalibrationOptions",
    "CalibrationPlan",
    "CalibrationResult",
    "Measurements",
    "Parameter",
    "ParameterSet",
    "PlacementDirection",
    "apply",
    "calibrate",
    "calibration_plan",
    "from_arrays",
    "identification_jacobian",
    "joint_placements",
    "motor_offsets",
    "observability",
    "parameter_set",
    "read_measurements",
    "write_calibrated",
]
