"""Identification: the parameter values that bring the model onto the measurements.

The problem (``p`` the parameters, ``q_i`` the closed configuration of pose i):

    min_p  sum_i || W_i (y(q_i, p) - y_i) ||^2   with  c(q_i, p) = 0, motors(q_i) = m_i,

``y`` the measured frame's origin (and rotation, ``log3(R R_measured^T)``) [m, rad,
world], ``c`` the loop closures and couplings, ``W_i`` the row weights (1/sigma when
the file gives sigma; rotation rows count ``rotation_scale`` metres per radian).
Levenberg-Marquardt on ``p``; every evaluation closes the loops by rsrkit's forward
kinematics, warm-started from the pose's previous solution (the first pass pose to
pose), and the identification Jacobian comes from Pinocchio through the implicit
function theorem ([`rsrkit.core.calibration.derivatives`][]), no finite differences.

The report ([`CalibrationResult`][]): values, standard errors (covariance from the
weighted Jacobian and the residual variance, or from sigma), the singular values of the
column-scaled Jacobian and the parameter groups they cannot tell apart (refused with
[`UnidentifiableError`][] unless ``CalibrationOptions(unidentifiable="project")``: the
fit then moves only the combinations the data determine), the residuals before and
after, and the calibrated model.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from ...errors import ConvergenceError, MeasurementError, ParameterError, UnidentifiableError
from ..model.closed_loop import ClosedLoopModel, ModelLike, closed_loop_of
from ..solve.forward import ForwardSolution
from .derivatives import close_poses, layout, pose_jacobian, unclosed_error
from .identifiability import identifiability, refuse
from .measurements import Measurements, read_measurements
from .parameters import ParameterSet, parameter_set, placements, with_tree

__all__ = [
    "DEFAULT_OPTIONS",
    "FIT_LIMIT",
    "UNIDENTIFIABLE_CHOICES",
    "CalibrationOptions",
    "CalibrationResult",
    "calibrate",
]

#: What to do with parameter groups the data cannot tell apart.
UNIDENTIFIABLE_CHOICES = ("refuse", "project")
#: Largest distance between a measured point and where the calibrated model puts it,
#: relative to the mechanism's size: beyond it the row is not a measurement of this
#: frame at this pose in metres (a calibration corrects millimetres on a robot of tens of
#: centimetres), and nothing is returned.
FIT_LIMIT = 0.05


@dataclass(frozen=True)
class CalibrationOptions:
    """How to identify.

    Attributes:
        max_iter: Levenberg-Marquardt iterations at most.
        tol: stop when a step lowers (or would lower, to first order) the cost by less
            than ``tol`` of it.
        rcond: a singular value of the column-scaled identification Jacobian below
            ``rcond`` of the largest marks a combination the data cannot determine.
        unidentifiable: ``refuse`` (raise UnidentifiableError naming the groups) or
            ``project`` (fit only the determined combinations; the others stay at 0 and
            their standard errors are NaN).
        rotation_scale: metres per radian of the rotation rows of full-pose
            measurements (None: the model's size).
    """

    max_iter: int = 50
    tol: float = 1e-9
    rcond: float = 1e-6
    unidentifiable: str = "refuse"
    rotation_scale: float | None = None

    def __post_init__(self) -> None:
        if self.unidentifiable not in UNIDENTIFIABLE_CHOICES:
            raise ParameterError(
                f"unidentifiable={self.unidentifiable!r}; valid: "
                f"{', '.join(UNIDENTIFIABLE_CHOICES)}"
            )
        if not (isinstance(self.max_iter, int) and self.max_iter >= 1):
            raise ParameterError(f"max_iter must be an integer >= 1, got {self.max_iter!r}")
        for name in ("tol", "rcond"):
            value = getattr(self, name)
            if not (np.isfinite(value) and 0.0 < value < 1.0):
                raise ParameterError(f"{name} must lie in (0, 1), got {value!r}")
        scale = self.rotation_scale
        if scale is not None and not (np.isfinite(scale) and scale > 0.0):
            raise ParameterError(f"rotation_scale must be > 0 [m/rad], got {scale!r}")


#: The options of a call that gives none.
DEFAULT_OPTIONS = CalibrationOptions()


@dataclass(frozen=True, eq=False)
class CalibrationResult:
    """What a calibration found (arrays read-only).

    Attributes:
        names, units: the parameters, in order.
        values: identified values [m or rad] (0 = the nominal model).
        standard_errors: one standard deviation of each value [m or rad] (NaN for
            parameters of ``unidentifiable`` groups in a projected fit).
        covariance: (P, P) covariance of the values.
        singular_values: of the column-scaled, weighted identification Jacobian,
            relative to the largest, descending.
        unidentifiable: groups of parameters the data cannot tell apart (empty when all
            are determined).
        residuals_before, residuals_after: (n, 3 or 6) model minus measurement of each
            row: origin [m] (and rotation, log3(R R_measured^T) [rad]).
        rms_before, rms_after: RMS of the origin coordinates [m].
        max_before, max_after: largest origin distance of a row [m].
        iterations: Levenberg-Marquardt iterations spent.
        calibrated: the model with the identified values.
        parameters: the parameter set.
        measurements: the data.
        nominal: the model calibrated, as given (a mechanism facade keeps its URDF text
            and source folder, for
            [`write_calibrated`][rsrkit.core.calibration.output.write_calibrated]).
    """

    names: tuple[str, ...]
    units: tuple[str, ...]
    values: np.ndarray
    standard_errors: np.ndarray
    covariance: np.ndarray
    singular_values: np.ndarray
    unidentifiable: tuple[tuple[str, ...], ...]
    residuals_before: np.ndarray
    residuals_after: np.ndarray
    rms_before: float
    rms_after: float
    max_before: float
    max_after: float
    iterations: int
    calibrated: ClosedLoopModel
    parameters: ParameterSet
    measurements: Measurements
    nominal: object = field(repr=False, default=None)

    def value(self, name: str) -> float:
        """The identified value of parameter ``name`` [m or rad]."""
        return float(self.values[self.names.index(name)])


# -- the fit -----------------------------------------------------------------------------
@dataclass
class _Evaluation:
    values: np.ndarray
    model: ClosedLoopModel
    solutions: list[ForwardSolution]
    residuals: np.ndarray  # (n, 3 or 6) model - measured
    weighted: np.ndarray  # (rows,)
    cost: float
    jacobian: np.ndarray | None = None  # weighted (rows, P)


def _weights(measurements: Measurements, rotation_scale: float) -> np.ndarray:
    """(n, 3 or 6) row weights."""
    n = measurements.poses
    sigma = measurements.sigma
    w = np.ones((n, 3)) if sigma is None else 1.0 / sigma
    if measurements.full_pose:
        rot = rotation_scale * (np.ones((n, 1)) if sigma is None else w.mean(axis=1, keepdims=True))
        w = np.hstack([w, np.repeat(rot, 3, axis=1)])
    return w


def _residuals(sols: list[ForwardSolution], measurements: Measurements) -> np.ndarray:
    frame = measurements.frame
    out = np.zeros(measurements.targets.shape)
    for i, sol in enumerate(sols):
        placement = sol.frames[frame]
        out[i, :3] = placement.translation - measurements.targets[i, :3]
        if measurements.full_pose:
            measured = pin.exp3(measurements.targets[i, 3:])
            out[i, 3:] = pin.log3(placement.rotation @ measured.T)
    return out


@dataclass(frozen=True)
class _Problem:
    """One calibration's least squares: the nominal model, what moves, what was measured
    and how the rows weigh."""

    nominal: ClosedLoopModel
    parameters: ParameterSet
    measurements: Measurements
    weights: np.ndarray  # (n, 3 or 6)

    @property
    def resolution(self) -> float:
        """The cost of residuals at forward kinematics' own resolution (the model's
        tolerance: an angle [rad] for rotation rows, times its scale [m] for positions):
        a fit at or below it is exact, and a step there only moves round-off."""
        cl = self.nominal
        row = np.full(self.weights.shape[1], cl.tolerance)
        row[:3] *= cl.scale
        return float(np.sum((self.weights * row) ** 2))

    def evaluate(self, values: np.ndarray, starts: list | None = None) -> _Evaluation | None:
        """The model at ``values`` closed at every reading and its weighted residuals:
        the nominal model from home, pose to pose (ConvergenceError naming the rows it
        does not close at); a trial model pose by pose from ``starts`` (the poses of the
        current iterate), None when it does not close at some pose (a rejected step).
        Trial models close without the joint limits: a limit bounds the motion, not the
        geometry, and a built mechanism that was measured at a reading reached it."""
        nominal, parameters = self.nominal, self.parameters
        if starts is None:
            model = nominal
        else:
            moved = placements(nominal.model, parameters, values)
            model = with_tree(nominal, moved, respect_limits=False, close_home=False)
        closed = close_poses(
            model,
            self.measurements.readings,
            self.measurements.frame,
            starts,
            stop=starts is not None,
        )
        if closed.failures:
            if starts is None:
                raise unclosed_error(model, closed.failures, self.measurements.lines)
            return None
        sols = [s for s in closed.solutions if s is not None]
        res = _residuals(sols, self.measurements)
        weighted = (res * self.weights).reshape(-1)
        return _Evaluation(values, model, sols, res, weighted, float(weighted @ weighted))

    def jacobian(self, ev: _Evaluation) -> np.ndarray:
        """The weighted identification Jacobian (rows, P) at ``ev``."""
        measurements, weights = self.measurements, self.weights
        where = layout(self.nominal, self.parameters, ev.values, measurements.frame)
        data = ev.model.model.createData()
        blocks = []
        pose = measurements.full_pose
        for i, sol in enumerate(ev.solutions):
            jac, placement = pose_jacobian(ev.model, data, sol.q, where, pose)
            if pose:  # d log3(R R_m^T) = Jlog3(X) X^T omega, X = R R_m^T
                x = placement.rotation @ pin.exp3(measurements.targets[i, 3:]).T
                jac[3:] = pin.Jlog3(x) @ x.T @ jac[3:]
            blocks.append(jac * weights[i][:, None])
        return np.vstack(blocks)


def _step(jac: np.ndarray, r: np.ndarray, lam: float, keep: np.ndarray | None) -> np.ndarray:
    """The Levenberg-Marquardt step (column-scaled), restricted to the span of ``keep``
    (rows of V^T of the scaled Jacobian) when given."""
    norms = np.linalg.norm(jac, axis=0)
    safe = np.where(norms > 0.0, norms, 1.0)
    js = jac / safe
    if keep is not None:
        js = js @ keep.T
    a = js.T @ js
    a[np.diag_indices_from(a)] += lam * np.maximum(np.diag(a), 1e-30)
    step = -np.linalg.solve(a, js.T @ r)
    if keep is not None:
        step = keep.T @ step
    return step / safe


#: Levenberg-Marquardt damping: start, and the largest before a step counts as none.
_DAMPING, _MAX_DAMPING = 1e-3, 1e12


def _levenberg_marquardt(
    problem: _Problem, first: _Evaluation, keep: np.ndarray | None, options: CalibrationOptions
) -> tuple[_Evaluation, int]:
    """(the converged evaluation, iterations) from ``first``, steps within the span of
    ``keep`` (rows of V^T) when given. Converged: the linear model promises less than
    ``tol`` of the cost, a step lowers it by less, or no damped step lowers it at all
    (a minimum to rounding), or the cost is within forward kinematics' resolution
    (exact data: relative tests would then compare round-off with round-off);
    ConvergenceError when ``max_iter`` runs out first."""
    current, lam, refused = first, _DAMPING, False
    resolution = problem.resolution
    for iteration in range(1, options.max_iter + 1):
        if current.cost <= resolution:
            return current, iteration
        jac = current.jacobian
        assert jac is not None  # every accepted evaluation gets its Jacobian
        step = _step(jac, current.weighted, lam, keep)
        predicted = current.weighted + jac @ step
        if current.cost - float(predicted @ predicted) <= options.tol * current.cost:
            return current, iteration
        # a trial model that does not close at some pose is a step too far: damp it
        trial = problem.evaluate(current.values + step, current.solutions)
        if trial is None or trial.cost > current.cost:
            lam *= 10.0
            refused = trial is None
            if lam > _MAX_DAMPING:
                return current, iteration
            continue
        decrease = current.cost - trial.cost
        trial.jacobian = problem.jacobian(trial)
        # after a step that did not close, keep the damping that made one close
        current, lam = trial, lam if refused else max(lam / 10.0, 1e-12)
        refused = False
        if decrease <= options.tol * current.cost:
            return current, iteration
    raise ConvergenceError(
        f"calibration of {problem.nominal.name}: not converged after {options.max_iter} "
        f"iterations (cost {current.cost:.3g}); raise max_iter, or check the data for "
        "outliers",
        float(np.sqrt(current.cost)),
        options.max_iter,
    )


def calibrate(
    model: ModelLike,
    measurements: Measurements | str | os.PathLike,
    parameters: ParameterSet | str = "motors",
    options: CalibrationOptions = DEFAULT_OPTIONS,
    *,
    joints: Sequence[str] | None = None,
    frame: str | None = None,
) -> CalibrationResult:
    """Identify ``parameters`` from ``measurements`` (module docstring).

    Args:
        model: the nominal model (a loaded mechanism, or its closed-loop model).
        measurements: the data, or the path of a measurement CSV
            ([`read_measurements`][rsrkit.core.calibration.measurements.read_measurements],
            ``frame`` the measured frame).
        parameters: a parameter set, or its name
            ([`parameter_set`][rsrkit.core.calibration.parameters.parameter_set]: ``motors``,
            ``joints`` of ``joints``, a family's set, joined by ``+``).
        options: [`CalibrationOptions`][].

    Raises:
        UnidentifiableError: the data cannot tell some parameters apart (named in groups)
            and ``options.unidentifiable`` is ``refuse``.
        MeasurementError: a bad measurement file or row.
        ConvergenceError: the model does not close at a reading.
    """
    cl = closed_loop_of(model)
    if not isinstance(measurements, Measurements):
        measurements = read_measurements(measurements, cl, frame)
    elif frame is not None and frame != measurements.frame:
        raise ParameterError(
            f"frame {frame!r} given, but the measurements are of {measurements.frame!r}"
        )
    if not isinstance(parameters, ParameterSet):
        parameters = parameter_set(model, parameters, joints)
    elif joints is not None:
        raise ParameterError("joints go with a parameter set name (parameters='joints')")
    parameters.check(cl.model)
    if tuple(measurements.motors) != tuple(cl.actuation.motors):
        raise ParameterError(
            f"the measurements are of motors {', '.join(measurements.motors)}; {cl.name} has "
            f"{', '.join(cl.actuation.motors)}"
        )
    rows = measurements.targets.size
    if rows < len(parameters):
        raise UnidentifiableError(
            f"calibration of {cl.name}: {rows} measured coordinates cannot determine "
            f"{len(parameters)} parameters; measure at least {len(parameters)} coordinates",
            (parameters.names,),
        )
    scale = cl.scale if options.rotation_scale is None else options.rotation_scale
    weights = _weights(measurements, scale)
    zero = np.zeros(len(parameters))
    units = np.array([cl.scale if u == "rad" else 1.0 for u in parameters.units])
    problem = _Problem(cl, parameters, measurements, weights)
    first = problem.evaluate(zero)
    assert first is not None  # the nominal model raises where it does not close
    first.jacobian = problem.jacobian(first)
    seen = identifiability(first.jacobian, parameters.names, units, options.rcond)
    relative, groups, vt, null = seen.relative, seen.groups, seen.vt, seen.null
    keep = None
    if groups:
        if options.unidentifiable == "refuse":
            refuse(cl, groups, relative, options.rcond)
        keep = np.delete(vt, null, axis=0)
    current, iterations = _levenberg_marquardt(problem, first, keep, options)
    _check_fit(cl, measurements, current.residuals)
    frozen = groups if keep is not None else ()
    return _result(
        model, cl, parameters, measurements, first, current, iterations, options, units, frozen
    )


def _check_fit(cl: ClosedLoopModel, measurements: Measurements, residuals: np.ndarray) -> None:
    """MeasurementError naming the worst row when the fitted model stays more than
    FIT_LIMIT of the size from a measured point: a calibration that exited 0 and wrote a
    folder for points in millimetres (a fit 345 m off on a 0.1 m robot) or a row 5 m off."""
    gaps = np.linalg.norm(residuals[:, :3], axis=1)
    worst = int(np.argmax(gaps)) if gaps.size else 0
    if gaps.size and gaps[worst] > FIT_LIMIT * cl.scale:
        line = measurements.lines[worst] if measurements.lines else worst + 1
        where = f"line {line}" if measurements.lines else f"row {line}"
        raise MeasurementError(
            f"{where}: the measured point of {measurements.frame} is {gaps[worst]:.3g} m from "
            f"where the calibrated model puts it, {gaps[worst] / cl.scale:.2g} of the size of "
            f"{cl.name} ({cl.scale:.3g} m; at most {FIT_LIMIT:g} of it is a calibration): "
            "the row is not this frame at this pose, or the points are not in metres",
            line,
        )


def _result(
    given, cl, parameters, measurements, first, current, iterations, options, units, frozen=()
):
    """The result at the fit's end. ``frozen``: the groups the projected fit held where
    the nominal model left them; they stay unidentifiable, without standard errors,
    whatever the final Jacobian says (it gave them finite ones, 12 of them off)."""
    jac = current.jacobian
    seen = identifiability(jac, parameters.names, units, options.rcond)
    relative, norms = seen.relative, seen.norms
    groups = tuple(dict.fromkeys((*frozen, *seen.groups)))
    safe = np.where(norms > 0.0, norms, 1.0)
    keep = np.ones(relative.size, dtype=bool)
    keep[seen.null] = False  # the combinations the data do not see (and unseen parameters)
    inv = (seen.vt[keep].T / seen.singular[keep] ** 2) @ seen.vt[keep]
    cov_scaled = inv / np.outer(safe, safe)
    dof = current.weighted.size - int(keep.sum())
    if measurements.sigma is None:
        variance = current.cost / dof if dof > 0 else np.nan
        cov = cov_scaled * variance
    else:
        cov = cov_scaled
    se = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    for g in groups:
        for name in g:
            k = parameters.names.index(name)
            se[k] = np.nan
            cov[k, :] = cov[:, k] = np.nan
    calibrated = with_tree(cl, placements(cl.model, parameters, current.values))
    arrays = [current.values, se, cov, relative, first.residuals, current.residuals]
    for a in arrays:
        a.setflags(write=False)
    return CalibrationResult(
        names=parameters.names,
        units=parameters.units,
        values=arrays[0],
        standard_errors=arrays[1],
        covariance=arrays[2],
        singular_values=arrays[3],
        unidentifiable=groups,
        residuals_before=arrays[4],
        residuals_after=arrays[5],
        rms_before=_rms(first.residuals),
        rms_after=_rms(current.residuals),
        max_before=_max(first.residuals),
        max_after=_max(current.residuals),
        iterations=iterations,
        calibrated=calibrated,
        parameters=parameters,
        measurements=measurements,
        nominal=given,
    )


def _rms(res: np.ndarray) -> float:
    return float(np.sqrt(np.mean(res[:, :3] ** 2)))


def _max(res: np.ndarray) -> float:
    return float(np.linalg.norm(res[:, :3], axis=1).max())
