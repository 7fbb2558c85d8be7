"""Loading rsrkit's compiled modules: one rule for every one of them.

The build (``CMakeLists.txt``, run by scikit-build-core at install time) puts each module
next to its Python package with one line in that folder's ``BUILD_STATUS``: how it was
built, or why not (a pure-Python install without a compiler, ``RSRKIT_BUILD_NATIVE=0``).
A module is used when ``RSRKIT_NATIVE`` is not ``0``, it imports, and its ``ABI``
(calling convention) is the one the Python side expects, and a module linked against
Pinocchio (it says which version in ``PINOCCHIO_VERSION``) was built against the one that
runs; otherwise the caller runs its Python code, and the status line says why. The
expected number is written once, in a header the module is compiled with
(:func:`header_abi`).
"""

from __future__ import annotations

import contextlib
import importlib
import os
import re
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

__all__ = ["NativeSwitch", "header_abi", "load_extension"]


def header_abi(header: Path, macro: str) -> int | None:
    """The number ``#define``-d as ``macro`` in the C++ ``header`` (the calling convention
    its module was compiled with), or None when the header or the line is missing."""
    try:
        text = header.read_text()
    except OSError:
        return None
    found = re.search(rf"^#define\s+{re.escape(macro)}\s+(\d+)\s*$", text, re.MULTILINE)
    return int(found.group(1)) if found else None


def load_extension(
    name: str,
    folder: Path,
    abi: int | None,
    environ: dict[str, str] | os._Environ = os.environ,
    importer: Callable[[str], Any] = importlib.import_module,
) -> tuple[Any, str]:
    """(module, "") when the compiled module ``name`` (a dotted path) loads with calling
    convention ``abi`` (None: its header is missing), else (None, one line saying why not)."""
    if environ.get("RSRKIT_NATIVE", "1") == "0":
        return None, "disabled by RSRKIT_NATIVE=0"
    record = folder / "BUILD_STATUS"
    built = record.read_text().strip() if record.exists() else "no build record"
    try:
        module = importer(name)
    except ImportError as exc:
        if built.startswith("not built"):
            return None, built
        return None, f"the compiled module does not load ({exc}); {built}"
    if abi is None:
        return None, "the calling-convention header is missing: reinstall rsrkit"
    if getattr(module, "ABI", None) != abi:
        return None, "the compiled module is from another rsrkit version: reinstall rsrkit"
    built_with = getattr(module, "PINOCCHIO_VERSION", None)
    if built_with is not None:
        import pinocchio  # loaded already by every caller (the module links its library)

        if built_with != pinocchio.__version__:
            return None, (
                f"built against pinocchio {built_with}, running {pinocchio.__version__}: "
                "reinstall rsrkit to rebuild it"
            )
    return module, ""


class NativeSwitch:
    """A compiled extension as loaded (``module``: None when it did not load, ``status``:
    the one-line reason or its version line) and whether it is in use: the one switch
    of every native path (forward kinematics, the simulation loop, the 3-RSR kernels)."""

    def __init__(self, module: Any, status: str):
        self.module, self.status, self.enabled = module, status, True
        self._off = 0  # python_only blocks open, in any thread
        self._lock = threading.Lock()

    def available(self) -> bool:
        """Whether the extension is loaded and enabled."""
        return self.module is not None and self.enabled

    def line(self, fallback: str, disabled: str) -> str:
        """One line: ``status`` when the extension runs, else ``fallback`` (the Python
        path's name) and why (``disabled``: what ``python_only`` made of it)."""
        if self.module is None:
            return f"{fallback}: {self.status}"
        if not self.enabled:
            return f"{fallback}: {disabled}"
        return self.status

    @contextlib.contextmanager
    def python_only(self) -> Iterator[None]:
        """The extension off inside the block (tests, benchmarks), for the whole process:
        other threads' calls run in Python too while it is open. Blocks may overlap
        (nested, or in several threads): the extension is on again once the last ends
        (each restored the flag it found, and two overlapping blocks left it off)."""
        with self._lock:
            self._off += 1
            self.enabled = False
        try:
            yield
        finally:
            with self._lock:
                self._off -= 1
                self.enabled = self._off == 0
