"""The 3-RSR family's batch kernels in C++, with the numpy code as the reference.

The extension ``_kernels`` (``stack_kernels.hpp``, built at install time by the
repository's ``CMakeLists.txt``, Eigen and pybind11 only) runs, one sample at a time, the
closed form of a mirror layer ([`rsrkit.rsr.closed_form.layer_pose`][]), the
composition of stacked platforms, the cold-start prediction of a stack
([`prediction`][]: [`rsrkit.rsr.stack.Stack`][], and the native
forward-kinematics engine through ``rsrkit/core/solve/native/predictor.hpp``), the
workspace classification
([`rsrkit.rsr.workspace.classify`][]: knee triangle, leg conditioning, crossed legs,
collisions) and the design measurement of
[`rsrkit.rsr.design.evaluate`][] (closed-loop Jacobian, margin, re-check, torques).
Each kernel is a port of the numpy function it replaces, with the same formulas,
thresholds and order of tests; ``tests/test_rsr_kernels.py`` checks that both give the
same labels and numbers on seeded sweeps. The geometry the kernels need (the legs'
radial and tangent vectors, the thresholds, the collision pair tables) is passed from
the Python modules that define it.

Large batches (from [`PARALLEL_FROM`][] samples) are split over the machine's cores
with one thread each; ``RSRKIT_THREADS=N`` sets the count (1: serial, e.g. inside a
process pool that already fills the cores). ``RSRKIT_NATIVE=0`` turns the kernels off
(as it does the native forward kinematics); [`python_only`][] does so inside a block;
[`kernels_status`][] says which path runs.
"""

from __future__ import annotations

import contextlib
import functools
import importlib
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from ..._native import NativeSwitch, header_abi, load_extension

__all__ = [
    "ABI",
    "PARALLEL_FROM",
    "available",
    "compiled_status",
    "coupled_stack",
    "kernels",
    "kernels_status",
    "prediction",
    "prediction_arguments",
    "python_only",
    "threads_for",
]

_HERE = Path(__file__).resolve().parent
#: Calling convention of the extension this Python code expects (kernels_abi.hpp's number).
ABI = header_abi(_HERE / "kernels_abi.hpp", "RSRKIT_KERNELS_ABI")
#: Batches of at least this many samples run on several threads (:func:`threads_for`).
PARALLEL_FROM = 16_384


def _load(
    environ: dict[str, str] | os._Environ = os.environ,
    importer: Callable[[str], Any] = importlib.import_module,
) -> tuple[Any, str]:
    """(extension module or None, one-line status)."""
    module, why = load_extension(f"{__name__}._kernels", _HERE, ABI, environ, importer)
    return (module, "native C++ 3-RSR kernels") if module is not None else (None, why)


_switch = NativeSwitch(*_load())


def available() -> bool:
    """Whether the kernels are loaded and enabled."""
    return _switch.available()


def kernels() -> Any:
    """The extension module, or None when the numpy path runs."""
    return _switch.module if _switch.enabled else None


def kernels_status() -> str:
    """One line: which path the 3-RSR closed form, workspace and design use, and why."""
    return _switch.line("numpy 3-RSR closed form and workspace", "kernels disabled (python_only)")


def compiled_status() -> str:
    """One line: which compiled code of rsrkit runs (the core's forward kinematics and
    simulation loop, this family's kernels) and, where Python or numpy runs instead, why
    (a reason they share, such as no compiler at install time, said once)."""
    from ...core.dynamics.native import native_status as simulation_status
    from ...core.solve.native import native_status

    lines = [native_status(), simulation_status(), kernels_status()]
    reasons = {line.partition(": ")[2] for line in lines}
    if len(reasons) == 1 and "" not in reasons:
        labels = [line.partition(": ")[0] for line in lines]
        return f"{', '.join(labels[:-1])} and {labels[-1]}: {reasons.pop()}"
    return "; ".join(lines)


def threads_for(samples: int, environ: dict[str, str] | os._Environ = os.environ) -> int:
    """Threads for a batch of ``samples``: 1 below [`PARALLEL_FROM`][], else
    ``RSRKIT_THREADS`` or the number of cores."""
    if samples < PARALLEL_FROM:
        return 1
    text = environ.get("RSRKIT_THREADS", "")
    if text:
        try:
            count = int(text)
        except ValueError:
            count = 0
        if count < 1:
            from ...errors import ParameterError

            raise ParameterError(f"RSRKIT_THREADS must be an integer >= 1, got {text!r}")
        return count
    return os.cpu_count() or 1


def python_only() -> contextlib.AbstractContextManager[None]:
    """Run the numpy reference inside the block (tests, benchmarks; for the whole process:
    other threads too)."""
    return _switch.python_only()


def prediction(stack: Any) -> Any:
    """The kernels' cold-start prediction of ``stack`` (a
    [`Stack`][] with equal radii), or None when the numpy path runs.
    Its ``predict(motors, q_home)`` is the predicted configuration or None (a degenerate
    knee triangle), and ``capsule()`` the native engine's handle on it."""
    return _switch.module.StackPrediction(**prediction_arguments(stack)) if available() else None


def prediction_arguments(stack: Any) -> dict[str, Any]:
    """What the compiled prediction of ``stack`` is built from: the layer dimensions [m],
    the legs' radial unit vectors ``U``, and per layer the q indices of the inputs and
    platform-side revolutes, the platform's floating joint, its parent joint, its first q
    index, the platform frame's placement in it and the joint's placement (4 x 4)."""
    from ..closed_form import KNEE_TRIANGLE_TOLERANCE
    from ..layout import LEGS_PER_LAYER, radial

    model = stack.model
    layers = []
    for layer in stack.layers:
        joint = layer.platform_joint
        layers.append(
            (
                [int(i) for i in layer.input_q],
                [int(i) for i in layer.passive_q],
                int(joint),
                int(model.parents[joint]),
                int(model.joints[joint].idx_q),
                model.frames[layer.platform_frame].placement.homogeneous,
                model.jointPlacements[joint].homogeneous,
            )
        )
    design = stack.design
    return {
        "R": float(design.layer.base_radius),
        "l": float(design.layer.link_length),
        "triangle": float(KNEE_TRIANGLE_TOLERANCE),
        "coupled": bool(design.coupled or design.layers == 1),
        "U": np.array([radial(i) for i in range(LEGS_PER_LAYER)], dtype=float),
        "motors": len(stack.actuation.motors),
        "nq": int(model.nq),
        "layers": layers,
    }


def coupled_stack(params: Any, layers: int) -> Any:
    """The kernels' model of a coupled stack of ``layers`` layers of ``params``
    ([`rsrkit.rsr.parameters.LayerParameters`][]), or None when the numpy path runs."""
    return _coupled_stack(params, layers) if available() else None


@functools.lru_cache(maxsize=64)
def _coupled_stack(params: Any, layers: int) -> Any:
    module = _switch.module
    # imported here: the family's modules import this one
    from .. import closed_form, collisions
    from .. import workspace as ws
    from ..layout import LEGS_PER_LAYER, radial, tangent

    parts = collisions.parts(layers)
    radius, half = collisions.part_sizes(parts, params)
    table = np.array(
        [
            (collisions.KINDS.index(kind), layer, leg, r, s)
            for (kind, layer, leg), r, s in zip(parts, radius, half, strict=True)
        ],
        dtype=float,
    )
    cap_a, cap_b, disc_part, disc_index, ground = collisions.pair_tables(layers)
    return module.CoupledStack(
        R=params.base_radius,
        l=params.link_length,
        h=0.5 * params.platform_thickness,
        layers=layers,
        U=np.array([radial(i) for i in range(LEGS_PER_LAYER)]),
        T=np.array([tangent(i) for i in range(LEGS_PER_LAYER)]),
        thresholds=np.array(
            [closed_form.KNEE_TRIANGLE_TOLERANCE, ws.KNEE_HEIGHT_TOLERANCE, ws.CONDITION_TOLERANCE]
        ),
        parts=table,
        caps=np.column_stack([cap_a, cap_b]).reshape(-1, 2),
        discs=np.column_stack([disc_part, disc_index]).reshape(-1, 2),
        ground=ground,
    )
