"""Strict reading and checking of URDF text, before Pinocchio sees it.

yourdfpy's ``validate()`` only checks that fields are present (a joint naming a
missing child passes) and urdfdom's messages are terse, so the tree is checked here:
one root link, every joint's parent and child exist, no link has two parents, no
cycle, a tree at most [`MAX_TREE_DEPTH`][] deep (Pinocchio's parser
recurses per level and crashes past a few thousand), numbers that urdfdom reads as rsrkit
does ([`rsrkit.core.io.urdf_values`][]: where it cannot read one it silently drops the
element), physical inertias and limits in order, known joint types, and mimic tags that
name an existing one-degree-of-freedom joint other than their own. Problems are collected
and reported together, each naming the element at fault.
"""

from __future__ import annotations

import io
import math
from collections.abc import Iterable
from typing import TYPE_CHECKING

import numpy as np
from lxml import etree

from ..._validate import clip
from ...errors import ModelFormatError
from ...limits import MAX_LINKS, MAX_TREE_DEPTH, MAX_URDF_BYTES
from .urdf_values import inertia_problem, largest_moment, limits_problem, number_problems
from .xml_input import parse_xml_bytes

if TYPE_CHECKING:
    import yourdfpy

__all__ = [
    "JOINT_TYPES",
    "ONE_DOF_TYPES",
    "check_urdf",
    "decode_urdf",
    "parse_urdf",
    "parse_xml",
    "robot_of",
    "tree_problems",
]


JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
ONE_DOF_TYPES = ("revolute", "continuous", "prismatic")
#: Problems listed in one error message (the rest are counted).
_SHOWN_PROBLEMS = 10


def _usable_axis(axis: np.ndarray) -> bool:
    """Whether an axis has a direction: finite entries whose squared length neither
    overflows nor underflows (Pinocchio normalizes it through that length)."""
    with np.errstate(over="ignore", under="ignore"):
        return bool(np.all(np.isfinite(axis)) and 0.0 < float(axis @ axis) < np.inf)


def decode_urdf(raw: bytes, source: str) -> str:
    """URDF bytes -> text; empty, oversized or non-UTF-8 files raise ModelFormatError."""
    if len(raw) > MAX_URDF_BYTES:
        raise ModelFormatError(
            f"{source}: {len(raw)} bytes, above the limit of {MAX_URDF_BYTES} "
            "(rsrkit.limits.MAX_URDF_BYTES)"
        )
    if not raw.strip():
        raise ModelFormatError(f"{source}: empty file; expected a URDF <robot> document")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ModelFormatError(
            f"{source}: not UTF-8 text (bad byte at offset {exc.start}); URDF must be UTF-8"
        ) from None


def parse_xml(text: str, source: str):
    """Parse URDF text strictly into an lxml element (the ``<robot>`` root).

    The XML rule of [`rsrkit.core.io.xml_input`][] (no DOCTYPE or entities, bounded
    attributes), then refused: a root other than ``<robot>``, more than
    [`MAX_LINKS`][] links or joints, and any number that urdfdom would
    read differently from rsrkit or drop ([`number_problems`][]).
    """
    raw = text.encode("utf-8")
    if len(raw) > MAX_URDF_BYTES:
        raise ModelFormatError(
            f"{source}: {len(raw)} bytes, above the limit of {MAX_URDF_BYTES} "
            "(rsrkit.limits.MAX_URDF_BYTES)"
        )
    root = parse_xml_bytes(raw, source)
    if root.tag != "robot":
        raise ModelFormatError(
            f"{source}: the root element is <{clip(str(root.tag), 300)}>, expected <robot>"
        )
    for tag in ("link", "joint"):
        count = sum(1 for _ in root.iter(tag))
        if count > MAX_LINKS:
            raise ModelFormatError(
                f"{source}: {count} <{tag}> elements, above the limit of {MAX_LINKS} "
                "(rsrkit.limits.MAX_LINKS)"
            )
    _raise_problems(_missing_names(root) + number_problems(root), source)
    return root


def _missing_names(root) -> list[str]:
    """Attributes without which urdfdom refuses the file (and yourdfpy raises a KeyError)."""
    problems = [] if root.get("name") else ["<robot> has no name= (URDF requires one)"]
    for kind, required in (("link", ("name",)), ("joint", ("name", "type"))):
        for k, element in enumerate(root.iterchildren(kind)):
            for attribute in required:
                if element.get(attribute) is None:
                    who = element.get("name")
                    shown = f"{kind} {who!r}" if who else f"<{kind}> number {k + 1}"
                    problems.append(f"{shown} (line {element.sourceline}) has no {attribute}=")
    for joint in root.iterchildren("joint"):
        for end in ("parent", "child"):
            element = joint.find(end)
            if element is None or element.get("link") is None:
                problems.append(f"joint {joint.get('name')!r} has no <{end} link=...>")
    return problems


def robot_of(root, source: str) -> yourdfpy.URDF:
    """yourdfpy's data model of a URDF tree parsed by [`parse_xml`][]."""
    import yourdfpy  # imported on use: it imports trimesh and scipy (~0.7 s)

    raw = etree.tostring(root)
    try:
        urdf = yourdfpy.URDF.load(io.BytesIO(raw), build_scene_graph=False, load_meshes=False)
    except Exception as exc:  # yourdfpy raises bare ValueError/TypeError on bad numbers
        raise ModelFormatError(f"{source}: cannot parse the URDF: {clip(str(exc), 300)}") from None
    return urdf


def parse_urdf(text: str, source: str) -> yourdfpy.URDF:
    """Parse URDF text strictly (XML errors are errors) into yourdfpy's data model."""
    return robot_of(parse_xml(text, source), source)


def tree_problems(robot: yourdfpy.Robot) -> list[str]:
    """Everything wrong with a robot's structure (empty list when it is a valid tree)."""
    problems: list[str] = []
    links = [link.name for link in robot.links]
    joints = [joint.name for joint in robot.joints]
    problems += [f"link {n!r} is defined twice" for n in _duplicates(links)]
    problems += [f"joint {n!r} is defined twice" for n in _duplicates(joints)]
    link_set = set(links)
    parent_of: dict[str, str] = {}
    joint_by_name = {j.name: j for j in robot.joints}
    for j in robot.joints:
        if j.type not in JOINT_TYPES:
            problems.append(
                f"joint {j.name!r} has type {j.type!r}; valid: {', '.join(JOINT_TYPES)}"
            )
        for role, link in (("parent", j.parent), ("child", j.child)):
            if link not in link_set:
                problems.append(
                    f"joint {j.name!r} names {role} link {link!r}, which does not exist"
                )
        if j.child in parent_of:
            problems.append(
                f"link {j.child!r} is the child of two joints ({parent_of[j.child]!r} and "
                f"{j.name!r}); a URDF must be a tree: close loops in robot.yaml instead"
            )
        else:
            parent_of[j.child] = j.name
        if j.origin is not None and not np.all(np.isfinite(j.origin)):
            problems.append(f"joint {j.name!r} has a non-finite origin (NaN or inf in xyz or rpy)")
        moving = j.type in (*ONE_DOF_TYPES, "planar")
        # the axis is normalized through its squared length: one that overflows (1e200)
        # or underflows (1e-200) to 0 or inf has no direction Pinocchio can use
        if moving and j.axis is not None and not _usable_axis(np.asarray(j.axis, dtype=float)):
            problems.append(
                f"joint {j.name!r} has an invalid axis {[float(a) for a in j.axis]}: give a "
                "direction of finite, nonzero length such as 0 0 1"
            )
        if j.limit is not None:
            for attr in ("lower", "upper", "effort", "velocity"):
                v = getattr(j.limit, attr)
                if v is not None and not math.isfinite(v):
                    problems.append(f"joint {j.name!r} has a non-finite limit {attr}={v!r}")
            if j.type in ("revolute", "prismatic"):
                problem = limits_problem(j.limit.lower, j.limit.upper)
                if problem:
                    problems.append(f"joint {j.name!r}: {problem}")
        if j.mimic is not None:
            leader = joint_by_name.get(j.mimic.joint)
            if leader is None:
                problems.append(
                    f"joint {j.name!r} mimics {j.mimic.joint!r}, which is not a joint of the robot"
                )
            elif leader.name == j.name:
                problems.append(f"joint {j.name!r} mimics itself")
            elif leader.type not in ONE_DOF_TYPES or j.type not in ONE_DOF_TYPES:
                problems.append(
                    f"mimic {j.name!r} -> {leader.name!r}: both joints must be one of "
                    f"{', '.join(ONE_DOF_TYPES)}"
                )
            elif leader.mimic is not None:
                problems.append(
                    f"joint {j.name!r} mimics {leader.name!r}, which is itself a mimic joint"
                )
            for attr in ("multiplier", "offset"):
                v = getattr(j.mimic, attr)
                if v is not None and not math.isfinite(v):
                    problems.append(f"joint {j.name!r} has a non-finite mimic {attr}={v!r}")
    scale = max(
        (largest_moment(link.inertial.inertia) for link in robot.links if _has_inertia(link)),
        default=0.0,
    )
    for link in robot.links:
        for kind, items in (("visual", link.visuals), ("collision", link.collisions)):
            for item in items:
                if item.origin is not None and not np.all(np.isfinite(item.origin)):
                    problems.append(f"link {link.name!r} has a {kind} with a non-finite origin")
                problems += [
                    f"link {link.name!r} has a {kind} {text}" for text in _shape_problems(item)
                ]
        if link.inertial is not None:
            inertial = link.inertial
            mass = 0.0 if inertial.mass is None else inertial.mass
            inertia = np.zeros((3, 3)) if inertial.inertia is None else inertial.inertia
            problem = inertia_problem(mass, inertia, scale)
            if problem:
                problems.append(f"link {link.name!r} has {problem}")
            if inertial.origin is not None and not np.all(np.isfinite(inertial.origin)):
                problems.append(f"link {link.name!r} has a non-finite inertial origin")
    roots = [n for n in links if n not in parent_of]
    if link_set and not roots:
        problems.append("no root link: every link is a child, so the joints form a cycle")
    elif len(roots) > 1:
        problems.append(
            f"{len(roots)} root links {sorted(roots)}; a URDF tree has exactly one (join the "
            "others with a joint)"
        )
    cycles = _cycle_problems(robot, parent_of, joint_by_name)
    problems += cycles
    if not cycles:
        depth, leaf = _deepest(parent_of, joint_by_name)
        if depth > MAX_TREE_DEPTH:
            problems.append(
                f"the tree is {depth} joints deep (root to link {leaf!r}), above the limit of "
                f"{MAX_TREE_DEPTH} (rsrkit.limits.MAX_TREE_DEPTH: Pinocchio's parser would "
                "overflow its stack)"
            )
    return problems


def _deepest(parent_of, joint_by_name) -> tuple[int, str | None]:
    """(joints from the root to the deepest link, that link) of a tree without cycles;
    linear in the links (each link's depth is found once)."""
    depth: dict[str, int] = {}
    best, leaf = 0, None
    for start in parent_of:
        path: list[str] = []
        link = start
        while link in parent_of and link not in depth:
            path.append(link)
            link = joint_by_name[parent_of[link]].parent
        d = depth.get(link, 0)
        for walked in reversed(path):
            d += 1
            depth[walked] = d
        if path and depth[start] > best:
            best, leaf = depth[start], start
    return best, leaf


def _has_inertia(link) -> bool:
    return link.inertial is not None and link.inertial.inertia is not None


def _shape_problems(item) -> list[str]:
    """NaN, infinite or negative sizes of a visual/collision shape (urdfdom drops such
    shapes without a word)."""
    geometry = getattr(item, "geometry", None)
    if geometry is None:
        return []
    out = []
    fields = {
        "box": ("size",),
        "cylinder": ("radius", "length"),
        "sphere": ("radius",),
        "mesh": ("scale",),
    }
    for shape, attrs in fields.items():
        value = getattr(geometry, shape, None)
        if value is None:
            continue
        for attr in attrs:
            v = getattr(value, attr, None)
            if v is None:
                if shape != "mesh":
                    out.append(f"{shape} without its {attr}")
                continue
            try:
                x = np.asarray(v, dtype=float)
            except (TypeError, ValueError):
                out.append(f"{shape} {attr} {v!r} is not a number")
                continue
            shown = [float(a) for a in np.atleast_1d(x)][:3]
            if shape == "mesh" and attr == "scale":
                # A negative scale reflects the mesh (left/right parts): valid; zero or
                # non-finite would flatten or break it.
                if not np.all(np.isfinite(x)) or np.any(x == 0):
                    out.append(f"mesh scale {shown}: factors must be finite and non-zero")
            elif not np.all(np.isfinite(x)) or np.any(x < 0):
                out.append(f"{shape} {attr} {shown}: sizes must be finite and >= 0")
    return out


def _duplicates(names: Iterable[str]) -> list[str]:
    seen, dup = set(), []
    for n in names:
        if n in seen and n not in dup:
            dup.append(n)
        seen.add(n)
    return dup


def _cycle_problems(robot, parent_of, joint_by_name) -> list[str]:
    """Cycles of the child -> parent map, each reported once; linear in the links (every
    link is walked once: a walk stops at a link an earlier walk already settled)."""
    problems = []
    settled: set[str] = set()
    for start in parent_of:
        if start in settled:
            continue
        path: list[str] = []
        on_path: set[str] = set()
        link = start
        while link in parent_of and link not in settled and link not in on_path:
            path.append(link)
            on_path.add(link)
            link = joint_by_name[parent_of[link]].parent
        if link in on_path:
            cycle = path[path.index(link) :]
            shown = cycle if len(cycle) <= 20 else [*cycle[:20], f"... ({len(cycle)} links)"]
            problems.append(f"the joints form a cycle through links {shown}")
        settled.update(path)
    return problems


def check_urdf(urdf: yourdfpy.URDF, source: str) -> None:
    """Raise ModelFormatError listing every structural problem of the parsed URDF."""
    _raise_problems(tree_problems(urdf.robot), source)


def _raise_problems(problems: list[str], source: str) -> None:
    if problems:
        shown = problems[:_SHOWN_PROBLEMS]
        more = len(problems) - len(shown)
        tail = f"; and {more} more problem(s)" if more else ""
        raise ModelFormatError(f"{source}: " + "; ".join(shown) + tail)
