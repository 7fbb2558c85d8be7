"""The exceptions rsrkit raises.

Every error is an [`RsrkitError`][]; the subclasses say what went wrong. Messages
name the bad value and what would have been valid.
"""

from __future__ import annotations

__all__ = [
    "AssemblyModeError",
    "ConvergenceError",
    "JointLimitError",
    "LimitError",
    "MeasurementError",
    "ModelFormatError",
    "ParameterError",
    "RsrkitError",
    "SingularityError",
    "UnderactuatedError",
    "UnidentifiableError",
    "UnknownNameError",
    "UnreachableError",
]


class RsrkitError(Exception):
    """Base class of every error raised by rsrkit."""


class ParameterError(RsrkitError, ValueError):
    """A dimension, limit or option is impossible (zero, negative, NaN, out of range)."""


class LimitError(ParameterError):
    """A motor value outside its URDF limits (beyond the tolerance
    [`rsrkit.limits.LIMIT_TOLERANCE`][]).

    Attributes:
        joint: the motor joint's name.
        index: its position in ``name_mot``.
        value: the value given [rad or m].
        lower, upper: its limits [rad or m].
        excess: how far outside them the value lies [rad or m].
    """

    def __init__(
        self, message: str, joint: str, index: int, value: float, lower: float, upper: float
    ):
        super().__init__(message)
        self.joint = joint
        self.index = index
        self.value = value
        self.lower = lower
        self.upper = upper
        self.excess = max(lower - value, value - upper, 0.0)


class UnknownNameError(RsrkitError, LookupError):
    """A preset, model, joint or frame name that does not exist."""

    def __str__(self) -> str:  # LookupError would quote the message
        return str(self.args[0]) if self.args else ""


class MeasurementError(ParameterError):
    """A calibration measurement file or row that cannot be used (the message names the
    file, the row and the column).

    Attributes:
        row: the file's line number (1 = the header), 0 when the file as a whole is bad.
    """

    def __init__(self, message: str, row: int = 0):
        super().__init__(message)
        self.row = row


class UnidentifiableError(RsrkitError):
    """Calibration parameters that the measurements cannot tell apart.

    Attributes:
        groups: each a tuple of parameter names whose combination the data do not see.
        singular_values: the scaled identification Jacobian's singular values, relative
            to the largest.
    """

    def __init__(self, message: str, groups: tuple[tuple[str, ...], ...], singular_values=()):
        super().__init__(message)
        self.groups = groups
        self.singular_values = singular_values


class ModelFormatError(RsrkitError):
    """A URDF or loop-sidecar YAML that is malformed or inconsistent."""


class ConvergenceError(RsrkitError):
    """An iterative solve stopped before meeting its tolerance.

    Attributes:
        residual: largest remaining error when the solver stopped [m or rad].
        iterations: number of iterations done.
    """

    def __init__(self, message: str, residual: float, iterations: int):
        super().__init__(message)
        self.residual = residual
        self.iterations = iterations


class SingularityError(RsrkitError):
    """The configuration is singular or too close to a singularity to trust.

    Attributes:
        measure: the smallest singular value (or distance) that triggered the error.
        legs: the legs (1-based, bottom layer first) involved, when known.
        q: the configuration (nq) the measure was taken at, when known.
    """

    def __init__(self, message: str, measure: float, legs: tuple[int, ...] = (), q: object = None):
        super().__init__(message)
        self.measure = measure
        self.legs = legs
        self.q = q


class UnderactuatedError(RsrkitError):
    """A load (or a motion) that the motors cannot balance: part of it acts on freedoms no
    motor drives, so the state is not an equilibrium (or not a feasible motion).

    Attributes:
        residual: the largest unbalanced generalized force [N m or N].
        joints: the joints that carry it, largest first.
    """

    def __init__(self, message: str, residual: float, joints: tuple[str, ...] = ()):
        super().__init__(message)
        self.residual = residual
        self.joints = joints


class UnreachableError(RsrkitError):
    """A target pose or input that the mechanism cannot reach.

    Attributes:
        shortfall: by how much the target is missed [m or rad].
        legs: the legs (1-based) that cannot reach, when known.
    """

    def __init__(self, message: str, shortfall: float, legs: tuple[int, ...] = ()):
        super().__init__(message)
        self.shortfall = shortfall
        self.legs = legs


class AssemblyModeError(RsrkitError):
    """The loops close at the inputs, but not in the requested assembly mode (or not
    within the joint limits), and no singularity-free path to it was found.

    Attributes:
        requested: the mode asked for (a mode name such as ``designed``, ``any``, or
            ``branch`` for robots without a mode classifier: the start's branch).
        reached: the mode of the closed configuration that was found.
        q: that configuration (nq), when known.
    """

    def __init__(self, message: str, requested: str, reached: str, q: object = None):
        super().__init__(message)
        self.requested = requested
        self.reached = reached
        self.q = q


class JointLimitError(AssemblyModeError):
    """The loops close at the inputs (in the requested mode), but only with a joint
    outside its URDF limits, and no path within them was found.

    Attributes (besides ``requested``, ``reached`` and ``q``, the configuration found):
        joint: the joint furthest outside its limits at ``q``.
        value: its value there [rad or m].
        lower, upper: its limits [rad or m].
        excess: how far outside them it lies [rad or m].
    """

    def __init__(
        self,
        message: str,
        requested: str,
        reached: str,
        joint: str,
        value: float,
        lower: float,
        upper: float,
        q: object = None,
    ):
        super().__init__(message, requested, reached, q)
        self.joint = joint
        self.value = value
        self.lower = lower
        self.upper = upper
        self.excess = max(lower - value, value - upper, 0.0)
