"""The robots the any-robot tests run on, in one list that is easy to extend.

- the three registered 3-RSR models;
- Gepetto's example-parallel-robots (``tests/data/example-parallel-robots/robots/``);
- example-robot-data's Cassie (``cassie_v2.sdf``), converted by :mod:`rsrkit.core.io.sdf`
  with its ten motors into a temporary folder. It closes at the SDF's reference pose only
  with ``respect_limits=False`` (its foot motors and cranks sit at 0, outside [-2.44,
  -0.61]). ``cassie.sdf`` is not in the list: its knee-spring loop is shaky (singular
  value 2.8e-7 of the largest, tests/test_sdf.py), so forward kinematics refuses every
  motor setting as singular (reciprocal condition 1.25e-7 < 1e-6);
- every folder under ``tests/data/robots/`` that holds ``robot.urdf`` and ``robot.yaml``,
  except the ones of :data:`FULL_ONLY`.

:data:`ROBOTS` is the per-commit list the any-robot tests iterate over. :data:`ALL_ROBOTS`
adds the robots of :data:`FULL_ONLY` (folders added after those tests' numbers were set),
the MJCF files of ``tests/data/robots_mjcf/`` (read by rsrkit as published) and the
Gazebo SDF files of :data:`SDF_ROBOTS` (``tests/data/robots_sdf/``, converted by
``rsrkit convert`` with the motors listed there): the benchmarks
(benchmarks/corpus_end_to_end.py, benchmarks/reliability.py) take the full list;
:data:`MJCF_ROBOTS` names every MJCF robot, whether rsrkit loads it or not.

Add a robot by adding a folder there, or a line to :data:`EXTRA`.
"""

from __future__ import annotations

import functools
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pinocchio as pin

import rsrkit

DATA = Path(__file__).resolve().parent / "data"
GEPETTO = DATA / "example-parallel-robots" / "robots"
ROBOTS_DIR = DATA / "robots"
MJCF_DIR = DATA / "robots_mjcf"
SDF_DIR = DATA / "robots_sdf"
CASSIE_DIR = (
    Path(pin.__file__).resolve().parents[4]
    / "share"
    / "example-robot-data"
    / "robots"
    / "cassie_description"
    / "robots"
)
REGISTERED = ("rsr_single", "rsr_double", "rsr_double_uncoupled")
#: Load options the corpus robots need (docs/robot_corpus.md says why).
CORPUS_OPTIONS = {
    "robotiq_2f85": {"tolerance": 1e-9},  # planar loops closed in 3d, rounded at 7e-12 m
    "true_talos_2_legs": {"respect_limits": False, "mimic": False},
}
#: Published models that cannot load, with the error they must give (not in ROBOTS).
CORPUS_REFUSED = {
    "disney_robot": (rsrkit.ModelFormatError, "did you mean"),
    "kangaroo_like": (rsrkit.ConvergenceError, "do not close"),
    "kangaroo_like_2legs": (rsrkit.ConvergenceError, "do not close"),
}
GEPETTO_ROBOTS = ("5bar_linkage", "cassie_like", "digit_like", "robot_delta", "wl16_like")
#: Folders of tests/data/robots/ in ALL_ROBOTS only (not in the per-commit ROBOTS).
#: icube_pantograph: only its two motors carry inertials as published, so the per-commit
#: dynamics tests (MuJoCo settling, gravity compensation, an export needing no mass bound)
#: do not apply; tests/test_corpus_reference.py and the benchmarks take it.
FULL_ONLY = ("pybullet_minitaur", "icube_pantograph")


def _cassie(workdir: Path) -> rsrkit.Mechanism:
    from rsrkit.core.io.known_robots import KNOWN_MOTORS
    from rsrkit.core.io.sdf import read_sdf, with_motors, write_model_folder

    conv = with_motors(read_sdf(CASSIE_DIR / "cassie_v2.sdf"), KNOWN_MOTORS["cassie"])
    folder = write_model_folder(conv, workdir / "cassie")
    return rsrkit.load(folder, respect_limits=False)


#: name -> (SDF file under SDF_DIR, the motors ``rsrkit convert --motors`` is given: the
#: file names none; each SOURCE.md says where they come from).
SDF_ROBOTS: dict[str, tuple[str, tuple[str, ...]]] = {
    "ingram_stewart": (
        "ingram_stewart/stewart/model.sdf",
        tuple(f"piston{k}_prismatic_joint" for k in range(1, 7)),
    ),
    "archirob_delta": (
        "archirob_delta/delta_robot/model.sdf",
        tuple(f"proximal_link_{k}_joint" for k in (1, 3, 5)),
    ),
}


def sdf_file(name: str) -> Path:
    """The SDF file of the SDF corpus robot ``name``."""
    return SDF_DIR / SDF_ROBOTS[name][0]


def convert_sdf(name: str, workdir: Path) -> Path:
    """The model folder of the SDF corpus robot ``name``, converted into ``workdir``."""
    from rsrkit.core.io.sdf import read_sdf, with_motors, write_model_folder

    conv = with_motors(read_sdf(sdf_file(name)), SDF_ROBOTS[name][1])
    return write_model_folder(conv, workdir / name)


#: name -> loader(workdir) for robots that are not plain folders.
EXTRA: dict[str, Callable[[Path], rsrkit.Mechanism]] = {}
if CASSIE_DIR.is_dir():
    EXTRA["cassie"] = _cassie


def _folders() -> dict[str, Path]:
    out = {name: GEPETTO / name for name in GEPETTO_ROBOTS}
    if ROBOTS_DIR.is_dir():
        for folder in sorted(ROBOTS_DIR.iterdir()):
            if folder.name in CORPUS_REFUSED or folder.name in FULL_ONLY:
                continue
            if (folder / "robot.urdf").is_file() and (folder / "robot.yaml").is_file():
                out[folder.name] = folder
    return out


def _mjcf_files() -> dict[str, Path]:
    """name -> the one ``.xml`` of each tests/data/robots_mjcf/<name>/ folder."""
    out = {}
    if MJCF_DIR.is_dir():
        for folder in sorted(MJCF_DIR.iterdir()):
            files = sorted(folder.glob("*.xml")) if folder.is_dir() else []
            if len(files) == 1:
                out[folder.name] = files[0]
    return out


ROBOTS: tuple[str, ...] = (*REGISTERED, *_folders(), *EXTRA)
MJCF_ROBOTS: tuple[str, ...] = tuple(_mjcf_files())
ALL_ROBOTS: tuple[str, ...] = (*ROBOTS, *FULL_ONLY, *MJCF_ROBOTS, *SDF_ROBOTS)


def model_path(name: str) -> Path | None:
    """The file or folder ``rsrkit ... --model`` takes for ``name`` (None: registered
    names and converted models, which have no file of their own)."""
    if name in MJCF_ROBOTS:
        return _mjcf_files()[name]
    if name in FULL_ONLY or name in CORPUS_REFUSED:
        return ROBOTS_DIR / name
    return _folders().get(name)


def load_robot(name: str, workdir: Path) -> rsrkit.Mechanism:
    """The corpus robot ``name`` (``workdir``: where converted models may be written)."""
    if name in REGISTERED:
        return rsrkit.load(name)
    if name in EXTRA:
        return EXTRA[name](workdir)
    if name in SDF_ROBOTS:
        return rsrkit.load(convert_sdf(name, workdir), **CORPUS_OPTIONS.get(name, {}))
    path = model_path(name)
    if path is None:
        raise KeyError(f"{name!r} is not a corpus robot")
    return rsrkit.load(path, **CORPUS_OPTIONS.get(name, {}))


@functools.cache
def corpus() -> dict[str, rsrkit.Mechanism]:
    """Every corpus robot, loaded once per test session (converted models are written to a
    temporary folder removed at exit)."""
    folder = tempfile.TemporaryDirectory(prefix="rsrkit-corpus-")
    _KEEP.append(folder)
    return {name: load_robot(name, Path(folder.name)) for name in ROBOTS}


_KEEP: list[tempfile.TemporaryDirectory] = []


def motor_samples(mech: rsrkit.Mechanism, count: int, amplitude: float = 0.05, seed: int = 0):
    """Home, then ``count`` motor settings within ``amplitude`` [rad, or mechanism sizes
    for prismatic motors] of it (inside the motor limits when the mechanism respects them).

    An offset that would cross a limit is mirrored back inside it, not clipped: the
    grippers' home sits on a limit (0), where clipping would hand back home itself."""
    rng = np.random.default_rng(seed)
    home = mech.motor_values(mech.q0)
    lo, hi, limited = mech.motor_limits
    out = [home]
    for _ in range(count):
        m = home + rng.uniform(-amplitude, amplitude, home.size) * mech.motor_units
        if mech.respect_limits:
            m = np.where(limited & (m < lo), 2.0 * lo - m, m)
            m = np.where(limited & (m > hi), 2.0 * hi - m, m)
            m = np.where(limited, np.clip(m, lo, hi), m)
        out.append(m)
    return out
