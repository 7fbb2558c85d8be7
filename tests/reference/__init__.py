"""Independent reference implementation of extended-URDF loop closure (no rsrkit code).

See :mod:`tests.reference.closure`.
"""

from .closure import (
    Closure,
    Loop,
    Mobility,
    Reference,
    UnsupportedFeature,
    assemble,
    close_loops,
    constraint_jacobian,
    load_reference,
    loop_gaps,
    loop_residual,
    mobility,
    motor_values,
    set_motors,
)

__all__ = [
    "Closure",
    "Loop",
    "Mobility",
    "Reference",
    "UnsupportedFeature",
    "assemble",
    "close_loops",
    "constraint_jacobian",
    "load_reference",
    "loop_gaps",
    "loop_residual",
    "mobility",
    "motor_values",
    "set_motors",
]
