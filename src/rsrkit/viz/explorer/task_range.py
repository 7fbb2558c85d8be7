"""Slider ranges of a coupled 3-RSR stack's task (z, rx, ry), from the closed form."""

from __future__ import annotations

import numpy as np

from ...rsr.stack import Stack
from ...rsr.workspace import CLOSED, classify

__all__ = ["TASK_GRID", "task_ranges"]

#: Inputs per motor of the grid the ranges are read from (the three motors alike).
TASK_GRID = 13


def task_ranges(stack: Stack) -> tuple[tuple[float, float], tuple[float, float]]:
    """((z_min, z_max) [m], (-r, r) [rad]) over the closed, collision-free designed-mode
    poses of a grid of inputs within the motor limits; r is the largest tilt reached.

    A grid pose is only a sample: a slider value inside these ranges may still be out of
    reach (the explorer says so and keeps the last pose).
    """
    lo, hi, limited = stack.motor_limits
    low = float(lo[0]) if limited[0] else 0.0
    high = float(hi[0]) if limited[0] else float(np.pi)
    axis = np.linspace(low, high, TASK_GRID)
    beta = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    samples = classify(beta, stack.design.layer, layers=stack.design.layers)
    task = samples.task[samples.label == CLOSED]
    z = task[:, 0]
    tilt = float(np.max(np.hypot(task[:, 1], task[:, 2])))
    return (float(z.min()), float(z.max())), (-tilt, tilt)
