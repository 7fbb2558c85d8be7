"""Calibration: identify a built mechanism's joint placements from measurements.

[`parameters`][rsrkit.core.calibration.parameters] says what may change (joint
placements along twists), [`measurements`][rsrkit.core.calibration.measurements] reads
what was measured, [`identify`][rsrkit.core.calibration.identify] fits the one to the
other on the closed-loop forward kinematics and reports how well the data determine it.
"""
