"""Run code in a fresh interpreter with NumPy's dispatched SIMD targets and glibc's
FMA/AVX2 libm variants off: the way the same-bytes tests make another CPU's code paths
(on an AMD EPYC, 316 of 600 000 random sin, cos, atan2 values differ by one ulp between
them; other C libraries ignore the glibc switch)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from .conftest import ROOT

#: glibc's libm variants turned off beside NumPy's SIMD.
GLIBC_TUNABLES = "glibc.cpu.hwcaps=-AVX2,-FMA,-AVX,-FMA4"


def simd_features() -> list[str]:
    """NumPy's dispatched SIMD targets that this CPU runs (numpy.show_runtime: "found")."""
    try:
        from numpy._core import _multiarray_umath as umath
    except ImportError:  # NumPy 1.x
        from numpy.core import _multiarray_umath as umath  # type: ignore[no-redef]
    return [f for f in umath.__cpu_dispatch__ if umath.__cpu_features__.get(f)]


def run_simd_off(code: str, *argv: str) -> subprocess.CompletedProcess:
    """``python -c code *argv`` from the repository root with those paths off (the code
    first checks they are); skips the test on a CPU that runs NumPy's baseline only.
    Asserts the exit code is 0."""
    features = simd_features()
    if not features:
        pytest.skip("this CPU runs NumPy's baseline code only: there is no other path to force")
    env = {
        **os.environ,
        "NPY_DISABLE_CPU_FEATURES": " ".join(features),
        "GLIBC_TUNABLES": GLIBC_TUNABLES,
    }
    prelude = (
        "from tests.simd_off import simd_features\nassert not simd_features(), 'SIMD still on'\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", prelude + code, *argv],
        env=env,
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr
    return result
