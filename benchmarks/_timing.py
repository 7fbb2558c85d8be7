"""Timing helpers shared by the benchmark scripts (run as ``python benchmarks/NAME.py``,
which puts this folder on ``sys.path``)."""

from __future__ import annotations

import os
import platform
import statistics
import time
from collections.abc import Callable, Iterable

__all__ = ["fk_engine_header", "median_us"]


def median_us(fn: Callable, items: Iterable) -> float:
    """Median wall-clock time of ``fn(item)`` over ``items`` [us]."""
    times = []
    for item in items:
        start = time.perf_counter()
        fn(item)
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e6


def fk_engine_header(nothing_to: str) -> bool:
    """Print the machine line (rsrkit, Python, CPU, cores, load) and which forward
    kinematics runs; whether the native engine does (else say there is ``nothing_to``
    do: "measure", "compare")."""
    import rsrkit
    from rsrkit.core.solve import native

    print(
        f"rsrkit {rsrkit.__version__}, Python {platform.python_version()}, {platform.machine()}, "
        f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at start"
    )
    print(native.native_status())
    if not native.available():
        print(f"the native engine is not available: nothing to {nothing_to}")
    return native.available()
