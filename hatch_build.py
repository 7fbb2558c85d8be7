"""Hatch build hook: compile rsrkit's native forward-kinematics engine, or fall back.

hatchling runs it for ``pip install .`` and ``pip install -e .`` (the wheel target). It
compiles ``src/rsrkit/core/solve/native/fk_module.cpp`` with one ``g++`` command against
the pip wheels' Pinocchio (headers and ``libpinocchio_default``), Boost.Python, Eigen
(``cmeel-eigen``) and pybind11, and puts the module next to its source. It never fails
the install: on any error it prints one line and records the reason in
``native/BUILD_STATUS``, and rsrkit runs its pure-Python solver and says so
(``rsrkit.native_status()``). ``RSRKIT_BUILD_NATIVE=0`` skips the build.

Run it by hand (``python hatch_build.py``) to rebuild the module in place for the
interpreter that runs it, e.g. after editing the C++ in an editable install.
"""

from __future__ import annotations

import os
import shlex
import shutil
import subprocess
import sys
import sysconfig
import time
from pathlib import Path

NATIVE = Path("src") / "rsrkit" / "core" / "solve" / "native"
#: The 3-RSR family's C++ (its cold-start prediction), compiled into the same module.
FAMILY = Path("src") / "rsrkit" / "rsr" / "native"
SOURCE = "fk_module.cpp"
MODULE = "_fk_engine"
STATUS = "BUILD_STATUS"
#: The compile definitions of the wheel's CMake targets (pinocchioTargets.cmake), which
#: fix the layout of Pinocchio's types; no -march: the library is baseline x86-64, and
#: Eigen's alignment must match it.
DEFINES = (
    "-DNDEBUG",
    "-DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION",
    "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
    "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
    "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
    "-DBOOST_FUSION_INVOKE_MAX_ARITY=12",
)


def _prefixes() -> list[Path]:
    """cmeel prefixes to search, the target environment's first (the libraries that will
    run), then every other one on sys.path (pip's isolated build environment)."""
    seen: list[Path] = []
    for base in [sysconfig.get_paths()["platlib"], *sys.path]:
        prefix = Path(base) / "cmeel.prefix"
        if prefix.is_dir() and prefix not in seen:
            seen.append(prefix)
    return seen


def _find(prefixes: list[Path], relative: str) -> Path:
    for prefix in prefixes:
        if (prefix / relative).exists():
            return prefix
    names = ", ".join(str(p) for p in prefixes) or "none found"
    raise RuntimeError(f"{relative} not found under any cmeel prefix ({names})")


def _pinocchio_version(include: Path) -> str:
    for line in (include / "pinocchio" / "config.hpp").read_text().splitlines():
        parts = line.replace("#", " ").split()
        if len(parts) >= 3 and parts[:2] == ["define", "PINOCCHIO_VERSION"]:
            return parts[2].strip('"')
    return "unknown"


def compile_command(output: Path) -> tuple[list[str], str]:
    """The g++ command that builds the module at ``output``, and the Pinocchio version
    it builds against."""
    compiler = os.environ.get("CXX", "g++")
    if shutil.which(compiler) is None:
        raise RuntimeError(f"no C++ compiler ({compiler!r} is not on PATH)")
    try:
        import pybind11
    except ImportError as exc:
        raise RuntimeError("pybind11 is not installed in the build environment") from exc
    prefixes = _prefixes()
    pin_prefix = _find(prefixes, "include/pinocchio/config.hpp")
    eigen_prefix = _find(prefixes, "include/eigen3/Eigen/Core")
    boost_prefix = _find(prefixes, "include/boost/python.hpp")
    lib = pin_prefix / "lib"
    boost_python = f"boost_python{sys.version_info.major}{sys.version_info.minor}"
    if not (lib / "libpinocchio_default.so").exists():
        raise RuntimeError(f"libpinocchio_default.so not found in {lib}")
    # Where the libraries are at run time: the target environment's cmeel prefix (an
    # editable install runs from the source tree), and the one beside site-packages.
    runtime = Path(sysconfig.get_paths()["platlib"]) / "cmeel.prefix" / "lib"
    rpath = f"$ORIGIN/../../../../cmeel.prefix/lib:{runtime}"
    includes = [pin_prefix / "include", eigen_prefix / "include" / "eigen3"]
    if boost_prefix != pin_prefix:
        includes.append(boost_prefix / "include")
    command = [
        compiler,
        "-std=c++17",
        "-O2",
        "-fPIC",
        "-shared",
        "-fvisibility=hidden",
        *DEFINES,
        *[f"-isystem{p}" for p in includes],
        f"-I{output.parent}",
        f"-I{output.parent.parents[2] / 'rsr' / 'native'}",
        f"-isystem{pybind11.get_include()}",
        f"-isystem{sysconfig.get_paths()['include']}",
        str(output.parent / SOURCE),
        "-o",
        str(output),
        f"-L{lib}",
        f"-L{boost_prefix / 'lib'}",
        f"-Wl,-rpath,{rpath}",
        "-lpinocchio_default",
        f"-l{boost_python}",
    ]
    return command, _pinocchio_version(pin_prefix / "include")


def build(native_dir: Path) -> str:
    """Compile the module into ``native_dir``; return the status line (never raises)."""
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    output = native_dir / f"{MODULE}{suffix}"
    for old in native_dir.glob(f"{MODULE}*.so"):
        old.unlink()
    log = native_dir / "BUILD_LOG"
    if os.environ.get("RSRKIT_BUILD_NATIVE", "1") == "0":
        status = "not built: RSRKIT_BUILD_NATIVE=0 at install time"
    else:
        start = time.monotonic()
        try:
            command, version = compile_command(output)
            done = subprocess.run(command, capture_output=True, text=True, check=False)
            log.write_text(shlex.join(command) + "\n" + done.stdout + done.stderr)
            if done.returncode != 0:
                first = next(
                    (ln for ln in done.stderr.splitlines() if "error" in ln.lower()),
                    done.stderr.strip()[:200],
                )
                why = f"{command[0]} exited with {done.returncode}: {first.strip()[:200]}"
                raise RuntimeError(f"{why} (log: {log})")
            status = f"built against pinocchio {version} in {time.monotonic() - start:.0f} s"
        except (RuntimeError, OSError) as exc:
            status = f"not built: {exc}"
    (native_dir / STATUS).write_text(status + "\n")
    return status


try:
    from hatchling.builders.hooks.plugin.interface import BuildHookInterface
except ImportError:  # run by hand without hatchling
    BuildHookInterface = object  # type: ignore[assignment,misc]


class NativeBuildHook(BuildHookInterface):  # type: ignore[misc,valid-type]
    """Build the engine for wheels and editable installs; never fail the install."""

    PLUGIN_NAME = "custom"

    def initialize(self, version: str, build_data: dict) -> None:
        if self.target_name != "wheel":
            return
        status = build(Path(self.root) / NATIVE)
        print(f"rsrkit: native forward kinematics {status}", file=sys.stderr)
        if status.startswith("built"):
            build_data["pure_python"] = False
            build_data["infer_tag"] = True


if __name__ == "__main__":
    print(build(Path(__file__).resolve().parent / NATIVE))
