"""SDF models with loops, and every robot of example-robot-data by name.

The pip build of Pinocchio has no SDF parser; [`load_sdf`][] converts an SDF model
([`rsrkit.core.io.sdf`][]) to a URDF tree plus loop closures in memory and loads that.
[`load_example_robot`][] does so for the closed-loop models that example-robot-data
ships (its files are found in the installed package), with the motors, load options
and notes each needs (the table [`EXAMPLE_ROBOTS`][]), and loads every other robot of
example-robot-data ([`EXAMPLE_TREES`][]: arms, hands, legged robots) from its URDF as a
closed-loop robot with zero loops, the model example-robot-data's own loader builds:
the root link fixed to the world (no free flyer), ``<mimic>`` tags ignored (as Pinocchio's
URDF reader does by default), and every one-DOF joint a motor, so that the motors are the
tree's degrees of freedom and FK of the motor values is the tree's own kinematics.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from lxml import etree

from ...errors import ModelFormatError, UnknownNameError
from ...limits import MAX_URDF_BYTES
from ..mechanism import DEFAULT_TOLERANCE, Mechanism
from ..solve.forward import SINGULAR_RCOND
from .files import read_bounded
from .known_robots import EXAMPLE_ROBOTS, EXAMPLE_TREES, ExampleRobot, ExampleTree
from .loader import load_text
from .resources import example_robot_data_robots
from .sdf import SdfConversion, read_sdf, with_motors
from .sidecar import LoopSidecar
from .urdf import ONE_DOF_TYPES, decode_urdf, parse_xml, robot_of

__all__ = [
    "EXAMPLE_ROBOTS",
    "EXAMPLE_TREES",
    "ExampleRobot",
    "ExampleTree",
    "example_robot_data_dir",
    "list_example_robots",
    "load_example_robot",
    "load_sdf",
    "read_example_tree",
    "sidecar_of",
    "tree_motors",
    "tree_package_dirs",
    "tree_urdf",
]


def example_robot_data_dir() -> Path:
    """The installed example-robot-data ``robots`` folder (ModelFormatError if absent)."""
    installed = example_robot_data_robots()
    if installed is not None:
        return installed
    env = os.environ.get("EXAMPLE_ROBOT_DATA_MODEL_DIR")
    if env and Path(env).is_dir():
        return Path(env)
    raise ModelFormatError(
        "example-robot-data is not installed: pip install example-robot-data (a dependency "
        "of rsrkit), or set EXAMPLE_ROBOT_DATA_MODEL_DIR to its robots folder"
    )


def list_example_robots() -> list[str]:
    """Names accepted by [`load_example_robot`][]: the closed-loop models and the trees."""
    return sorted({*EXAMPLE_ROBOTS, *EXAMPLE_TREES})


def load_example_robot(
    name: str,
    *,
    tolerance: float | None = None,
    respect_limits: bool | None = None,
    trust: bool = False,
) -> Mechanism:
    """A robot of example-robot-data by its name there, loaded with its loops and motors.

    Args:
        name: one of [`list_example_robots`][] (``"cassie"``, ``"ur5"``, ``"talos"``, ...);
            a tree is loaded with its root fixed and every one-DOF joint a motor
            (the module docstring).
        tolerance, respect_limits: as ``rsrkit.load``; None: what the robot needs (its
            entry in [`rsrkit.core.io.known_robots`][], else the defaults).
        trust: as ``rsrkit.load``.
    """
    known = isinstance(name, str) and (name in EXAMPLE_ROBOTS or name in EXAMPLE_TREES)
    if not known:
        raise UnknownNameError(
            f"unknown example robot {name!r}; valid: {', '.join(list_example_robots())}"
        )
    root = example_robot_data_dir()
    if name in EXAMPLE_TREES:
        text, sidecar, path = read_example_tree(name)
        return load_text(
            text,
            sidecar,
            name=name,
            package_dir=path.parent,
            package_dirs=tree_package_dirs(),
            mimic=False,
            respect_limits=True if respect_limits is None else respect_limits,
            trust=trust,
            tolerance=DEFAULT_TOLERANCE if tolerance is None else tolerance,
        )
    entry = EXAMPLE_ROBOTS[name]
    return load_sdf(
        root / entry.path,
        motors=entry.motors,
        name=name,
        tolerance=entry.tolerance if tolerance is None else tolerance,
        respect_limits=entry.respect_limits if respect_limits is None else respect_limits,
        trust=trust,
        package_dirs=[root],
        singular_rcond=entry.singular_rcond,
        end_effectors=entry.end_effectors or None,
    )


def load_sdf(
    path: str | os.PathLike,
    *,
    motors: Sequence[str] = (),
    model_name: str | None = None,
    name: str | None = None,
    tolerance: float = DEFAULT_TOLERANCE,
    respect_limits: bool = True,
    trust: bool = False,
    package_dirs: Sequence[str | os.PathLike] = (),
    singular_rcond: float = SINGULAR_RCOND,
    end_effectors: Sequence[str] | None = None,
) -> Mechanism:
    """Load an SDF model with its loop joints as a Mechanism (no files written).

    Args:
        path: the ``.sdf`` file.
        motors: the actuated joints (SDF files usually carry none).
        model_name: which ``<model>`` when the file holds several.
        name: the mechanism's name (default: the SDF file's stem).
        tolerance, respect_limits, trust, package_dirs: as ``rsrkit.load``.
        singular_rcond, end_effectors: as [`Mechanism`][]
            (None: the leaf bodies).
    """
    path = Path(path)
    conv = read_sdf(path, model_name, package_dirs=package_dirs, trust=trust)
    if motors:
        conv = with_motors(conv, motors)
    return load_text(
        conv.urdf_xml,
        sidecar_of(conv),
        name=name or path.stem,
        package_dir=path.parent,
        tolerance=tolerance,
        respect_limits=respect_limits,
        trust=trust,
        package_dirs=[str(p) for p in package_dirs],
        extra={"singular_rcond": singular_rcond, "end_effectors": end_effectors},
    )


def sidecar_of(conv: SdfConversion) -> LoopSidecar:
    """The loop sidecar of a conversion (loops, their types, the motors)."""
    return LoopSidecar(
        closed_loop=tuple((a, b) for a, b, _ in conv.loops),
        types=tuple(kind for _, _, kind in conv.loops),
        motors=tuple(conv.motors),
    )


def read_example_tree(name: str) -> tuple[str, LoopSidecar, Path]:
    """(URDF text as loaded by [`tree_urdf`][], a sidecar with no loops and
    [`tree_motors`][], the URDF file) of the tree ``name`` of [`EXAMPLE_TREES`][];
    ModelFormatError for a tree without a moving joint."""
    entry = EXAMPLE_TREES[name]
    path = example_robot_data_dir() / entry.path
    text = tree_urdf(path, entry.cut)
    motors = tree_motors(text, str(path))
    if not motors:  # hector, iris: one rigid body once the free flyer is left out
        raise ModelFormatError(
            f"example robot {name!r} has no moving joint ({entry.path}): with its root fixed "
            "(rsrkit gives no robot a free flyer) it is one rigid body, with nothing to solve"
        )
    return text, LoopSidecar(closed_loop=(), types=(), motors=motors), path


def tree_package_dirs() -> list[Path]:
    """The package root of the trees' ``package://example-robot-data/robots/...`` meshes."""
    return [example_robot_data_dir().parent]


def tree_urdf(path: Path, cut: Sequence[str] = ()) -> str:
    """The URDF text of an example tree as it is loaded: its ``<mimic>`` tags removed (the
    joints they name stay, as independent joints and motors: the way example-robot-data's
    loader and Pinocchio's URDF reader build the model) and an empty package name
    (``package:///example-robot-data/...``, in talos_full) read as the path it spells;
    the joints ``cut`` removed with everything below them; ModelFormatError if the file
    cannot be read."""
    where = str(path)
    if not path.is_file():
        raise ModelFormatError(
            f"{path}: missing from the installed example-robot-data (version 6.0 expected)"
        )
    tree = parse_xml(decode_urdf(read_bounded(path, MAX_URDF_BYTES, "URDF"), where), where)
    for mimic in list(tree.iter("mimic")):
        mimic.getparent().remove(mimic)
    for element in tree.iter("mesh", "texture"):
        name = element.get("filename")
        if name is not None and name.startswith(_EMPTY_PACKAGE):
            element.set("filename", "package://" + name[len(_EMPTY_PACKAGE) :])
    _cut(tree, cut, where)
    return etree.tostring(tree, encoding="unicode")


def _cut(tree, joints: Sequence[str], where: str) -> None:
    """Remove ``joints`` from the URDF ``tree`` with every link and joint below them."""
    if not joints:
        return
    robot = tree.getroot() if hasattr(tree, "getroot") else tree
    by_name = {j.get("name"): j for j in robot.findall("joint")}
    missing = [name for name in joints if name not in by_name]
    if missing:
        raise ModelFormatError(f"{where}: no joint {', '.join(missing)} to cut")
    children: dict[str, list] = {}
    for joint in by_name.values():
        children.setdefault(joint.find("parent").get("link"), []).append(joint)
    doomed = [by_name[name] for name in joints]
    links = set()
    while doomed:
        joint = doomed.pop()
        link = joint.find("child").get("link")
        robot.remove(joint)
        links.add(link)
        doomed += children.get(link, [])
    for link in robot.findall("link"):
        if link.get("name") in links:
            robot.remove(link)


#: A ``package://`` URI whose package name is empty.
_EMPTY_PACKAGE = "package:///"


def tree_motors(urdf_xml: str, where: str) -> tuple[str, ...]:
    """The motors of a tree: every one-DOF joint (revolute, continuous, prismatic), in
    file order."""
    urdf = robot_of(parse_xml(urdf_xml, where), where)
    return tuple(j.name for j in urdf.robot.joints if j.type in ONE_DOF_TYPES)
