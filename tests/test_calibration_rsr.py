"""Calibration of the 3-RSR single and double layer against an independent truth.

Claims (issue 25): a stack built with per-leg deviations like a manufactured one (radii of
0.1-1 mm, angles and motor zeros of 0.1-0.5 deg), measured with 10 um of noise at the top
platform's origin by a truth that shares no code with rsrkit
(tests/rsr_calibration_reference.py: the leg equations in numpy with every leg's own
dimensions, closed by scipy), is calibrated by ``calibrate`` to values within 3 standard
errors of the truth, with an RMS residual within 1.2 times the noise; and the parameters
the data cannot separate (a design parameter next to its legs' deviations, which sum to
it) are named together.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rsrkit
from rsrkit.core.calibration.identify import CalibrationOptions, calibrate
from rsrkit.core.calibration.measurements import from_arrays, read_measurements
from rsrkit.core.calibration.parameters import ParameterSet
from rsrkit.errors import ConvergenceError, UnidentifiableError
from rsrkit.rsr.calibration import design_parameters, leg_parameters

from .rsr_calibration_reference import TrueStack, Unclosed

NOISE = 10e-6  # [m], per coordinate
P = rsrkit.PAPER


def _manufactured(parameters: ParameterSet, rng) -> dict[str, float]:
    """Deviations of 0.1-1 mm and 0.1-0.5 deg, random signs."""
    out = {}
    for p in parameters.parameters:
        sign = rng.choice([-1.0, 1.0])
        if p.unit == "m":
            out[p.name] = sign * rng.uniform(0.1e-3, 1e-3)
        else:
            out[p.name] = sign * math.radians(rng.uniform(0.1, 0.5))
    return out


#: Poses are measured where the nominal model is this far from a forward singularity
#: (reciprocal condition of its passive block), as a plan would choose them.
REGULAR = 1e-2


def _simulate(mech, truth: TrueStack, rows: int, rng) -> tuple[np.ndarray, np.ndarray]:
    """Regular motor readings around home where the truth closes, and the truth's top
    origins with noise."""
    readings, points = [], []
    while len(readings) < rows:
        reading = P.home_input + rng.uniform(-0.4, 0.4, 3)
        nominal = mech.forward_kinematics(reading, raise_on_failure=False)
        if not nominal.converged or nominal.rcond < REGULAR:
            continue
        try:
            points.append(truth.platform_poses(reading)[-1][1])
        except Unclosed:  # outside the built mechanism's workspace: not measured
            continue
        readings.append(reading)
    points = np.array(points)
    return np.array(readings), points + rng.normal(0.0, NOISE, points.shape)


def _check(result, truth_values: dict[str, float]) -> None:
    errors = np.array([result.value(n) - truth_values[n] for n in result.names])
    z = np.abs(errors) / result.standard_errors
    worst = int(np.argmax(z))
    assert z.max() < 3.0, (result.names[worst], errors[worst], result.standard_errors[worst])
    assert result.unidentifiable == ()
    assert result.rms_after < 1.2 * NOISE
    assert result.rms_before > 10 * NOISE  # the deviations were seen


@pytest.mark.parametrize(("layers", "rows", "seed"), [(1, 60, 11), (2, 80, 12)])
def test_per_leg_deviations_are_identified_to_the_noise(layers, rows, seed):
    mech = rsrkit.build(P, layers=layers)
    params = leg_parameters(mech.design)
    rng = np.random.default_rng(seed)
    truth_values = _manufactured(params, rng)
    truth = TrueStack.nominal(P.base_radius, P.link_length, layers).perturbed(truth_values)
    readings, points = _simulate(mech, truth, rows, rng)
    data = from_arrays(mech, readings, points, frame=f"l{layers}_platform")
    _check(calibrate(mech, data, params), truth_values)


def test_design_deviations_are_identified_to_the_noise():
    """Every leg of a layer off by the same amounts: the design set finds them."""
    mech = rsrkit.build(P, layers=2)
    params = design_parameters(mech.design)
    rng = np.random.default_rng(5)
    truth_values = _manufactured(params, rng)
    per_leg = {}
    for name, value in truth_values.items():
        layer, dim = name.split("_", 1)
        dims = ("lower_link", "upper_link") if dim == "link_length" else (dim,)
        per_leg.update({f"{layer}_leg{i}_{d}": value for i in (1, 2, 3) for d in dims})
    truth = TrueStack.nominal(P.base_radius, P.link_length, 2).perturbed(per_leg)
    readings, points = _simulate(mech, truth, 40, rng)
    data = from_arrays(mech, readings, points, frame="l2_platform")
    _check(calibrate(mech, data, params), truth_values)


def test_a_design_parameter_next_to_its_legs_is_named_unidentifiable():
    mech = rsrkit.build(P, layers=1)
    legs = leg_parameters(mech.design)
    design = design_parameters(mech.design)
    rng = np.random.default_rng(3)
    truth = TrueStack.nominal(P.base_radius, P.link_length, 1)
    readings, points = _simulate(mech, truth, 30, rng)
    data = from_arrays(mech, readings, points, frame="l1_platform")
    with pytest.raises(UnidentifiableError) as info:
        calibrate(mech, data, legs + design, CalibrationOptions())
    groups = [set(g) for g in info.value.groups]
    expected = {
        "l1_base_radius",
        "l1_leg1_base_radius",
        "l1_leg2_base_radius",
        "l1_leg3_base_radius",
    }
    assert any(expected <= g for g in groups), groups
    assert "l1_base_radius" in str(info.value)


def test_poses_over_the_full_motor_range_calibrate_in_few_iterations():
    """Readings drawn over the double layer's whole motor range [0, pi]^3 (regular for the
    nominal model, closed by the truth on the nominal's branch): trial models that do not
    close, or close only past a nominal joint limit, do not stall the fit."""
    mech = rsrkit.build(P, layers=2)
    params = leg_parameters(mech.design)
    rng = np.random.default_rng(12)
    truth_values = _manufactured(params, rng)
    truth = TrueStack.nominal(P.base_radius, P.link_length, 2).perturbed(truth_values)
    lower, upper = mech.motor_bounds
    readings, points = [], []
    while len(readings) < 80:
        reading = rng.uniform(lower, upper)
        nominal = mech.forward_kinematics(reading, raise_on_failure=False)
        if not nominal.converged or nominal.rcond < REGULAR:
            continue
        try:
            top = truth.platform_poses(reading)[-1][1]
        except Unclosed:
            continue
        if np.linalg.norm(top - nominal.frames["l2_platform"].translation) > 5e-3:
            continue  # the built mechanism on another branch: not the one measured
        readings.append(reading)
        points.append(top)
    spread = np.ptp(np.array(readings), axis=0)
    assert np.all(spread > 0.8 * (upper - lower))  # the whole range, not a patch near home
    points = np.array(points) + rng.normal(0.0, NOISE, (80, 3))
    data = from_arrays(mech, np.array(readings), points, frame="l2_platform")
    result = calibrate(mech, data, params, CalibrationOptions(max_iter=15))
    _check(result, truth_values)
    assert result.iterations <= 15


def test_a_reading_the_nominal_model_cannot_close_is_named_by_its_row():
    mech = rsrkit.build(P, layers=1)
    rng = np.random.default_rng(4)
    readings = P.home_input + rng.uniform(-0.1, 0.1, (6, 3))
    bad = np.array([0.0, 3.1, 0.0])  # within the motor limits [0, pi]; the legs cannot meet
    assert not mech.forward_kinematics(bad, raise_on_failure=False).converged
    readings[3] = bad
    points = np.zeros((6, 3))
    data = from_arrays(mech, readings, points, frame="l1_platform")
    with pytest.raises(ConvergenceError, match=r"nominal model does not close .* of row 3 \(fo"):
        calibrate(mech, data, leg_parameters(mech.design, links=False))


def test_a_reading_the_nominal_model_cannot_close_is_named_by_its_file_line(tmp_path):
    """Read from a file, the row is named by the line it is on, blank lines and a quoted
    cell's line break counted (row 3 is on line 7 here, not 3 + 2)."""
    mech = rsrkit.build(P, layers=1)
    rng = np.random.default_rng(4)
    readings = P.home_input + rng.uniform(-0.1, 0.1, (6, 3))
    readings[3] = [0.0, 3.1, 0.0]  # within the motor limits [0, pi]; the legs cannot meet
    header = ",".join(mech.actuation.motors) + ',x,y,"z"'
    rows = [",".join(repr(float(v)) for v in r) + ",0,0,0" for r in readings]
    rows[1] = rows[1].replace(",0,0,0", ',0,0,"0\n"')  # a cell that spans two lines
    text = "\n".join([header, rows[0], "", *rows[1:]]) + "\n"
    path = tmp_path / "measured.csv"
    path.write_text(text, encoding="utf-8")
    data = read_measurements(path, mech, frame="l1_platform")
    assert data.lines == (2, 4, 6, 7, 8, 9)
    with pytest.raises(ConvergenceError, match=r"nominal model does not close .* row 3 \(line 7\)"):
        calibrate(mech, data, leg_parameters(mech.design, links=False))
