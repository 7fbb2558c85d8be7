"""rsrkit: closed-loop mechanisms on Pinocchio, with the 3-RSR stacks of the paper as flagship.

Layers (``docs/architecture.md``): [`rsrkit.core`][] works on any closed-loop robot
(URDF + loop sidecar), [`rsrkit.rsr`][] is the 3-RSR family on top of it, then
[`rsrkit.viz`][] and [`rsrkit.interop`][], the reports and the command line. Units are
SI and radians throughout.

Examples:
    The paper's double layer: forward kinematics (checked here against the paper's closed
    form) and its degrees of freedom.

    >>> import numpy as np
    >>> import rsrkit
    >>> from rsrkit.rsr.closed_form import design_poses
    >>> double = rsrkit.load("rsr_double")
    >>> motors = np.radians([40, 45, 50])
    >>> sol = double.forward_kinematics(motors)  # loops closed, re-checked
    >>> sol.mode
    'designed'
    >>> paper = design_poses(double.design, motors).top.position[0]  # [m, world]
    >>> bool(np.allclose(sol.top.translation, paper, atol=1e-9))
    True
    >>> double.dof().motion_type  # two rotations, one translation (section III)
    '2R1T'
"""

from .core.calibration import calibrate, calibration_plan
from .core.io.example_robots import list_example_robots, load_example_robot, load_sdf
from .core.mechanism import Mechanism
from .core.solve.forward import ForwardSolution
from .core.solve.inverse import FrameTarget, InverseSolution
from .core.solve.native import native_status
from .errors import (
    AssemblyModeError,
    ConvergenceError,
    ModelFormatError,
    ParameterError,
    RsrkitError,
    SingularityError,
    UnderactuatedError,
    UnidentifiableError,
    UnknownNameError,
    UnreachableError,
)
from .rsr.native import compiled_status
from .rsr.parameters import PAPER, PAPER_EQ9, PRESETS, LayerParameters, StackDesign, preset
from .rsr.registry import build, list_models, load, models_dir
from .rsr.stack import Stack, StackSolution

__version__ = "0.2.0"

__all__ = [
    "PAPER",
    "PAPER_EQ9",
    "PRESETS",
    "AssemblyModeError",
    "ConvergenceError",
    "ForwardSolution",
    "FrameTarget",
    "InverseSolution",
    "LayerParameters",
    "Mechanism",
    "ModelFormatError",
    "ParameterError",
    "RsrkitError",
    "SingularityError",
    "Stack",
    "StackDesign",
    "StackSolution",
    "UnderactuatedError",
    "UnidentifiableError",
    "UnknownNameError",
    "UnreachableError",
    "build",
    "calibrate",
    "calibration_plan",
    "compiled_status",
    "list_example_robots",
    "list_models",
    "load",
    "load_example_robot",
    "load_sdf",
    "models_dir",
    "native_status",
    "preset",
]
