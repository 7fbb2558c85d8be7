"""Timing helpers shared by the benchmark scripts (run as ``python benchmarks/NAME.py``,
which puts this folder on ``sys.path``)."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Iterable

__all__ = ["median_us"]


def median_us(fn: Callable, items: Iterable) -> float:
    """Median wall-clock time of ``fn(item)`` over ``items`` [us]."""
    times = []
    for item in items:
        start = time.perf_counter()
        fn(item)
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e6
