"""Reading an SDF file: its version, one ``<model>``, and that model's links, joints and
``<frame>`` elements as plain records, with every number parsed by one rule.

The file is read by the one XML rule of [`rsrkit.core.io.xml_input`][] (no DOCTYPE,
bounded size). Every error is a [`ModelFormatError`][] that names the
file and the element and says what would be valid.

Not supported (ModelFormatError naming the element): ``screw`` joints and unknown types,
nested ``<model>`` and ``<include>`` in the model, joints whose parent or child is missing,
unparsable or non-finite numbers or poses.

A one-number element whose number is followed by a mark (``<radius>0.1"</radius>``) is
read as SDFormat reads it: ``std::istringstream >> double`` takes the leading number and
ignores the rest, so Gazebo loads such a model. The value and the ignored text are
collected in [`SdfReader.leading`][] for the conversion's notes. Only marks without
letters, digits or ``_`` are read so: a unit (``0.1mm``), a mark that would change the
number (``1.5e``, ``1.2.3``, ``1_0``) or a second number is still refused.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import overload

import numpy as np

from ....errors import ModelFormatError
from ....limits import MAX_URDF_BYTES
from ..urdf_values import read_number
from ..xml_input import read_xml_file
from .rigid import I4, rpy_matrix, transform

__all__ = [
    "JOINT_TYPES",
    "SdfJoint",
    "SdfModel",
    "SdfReader",
    "canonical_link",
    "collect",
    "describe",
    "link_of",
    "parse_version",
    "read_model",
    "select_model",
]

#: The SDF joint types the conversion knows (``screw`` is not one of them).
JOINT_TYPES = (
    "revolute",
    "prismatic",
    "continuous",
    "fixed",
    "ball",
    "universal",
    "revolute2",
    "gearbox",
)


def describe(elem: ET.Element) -> str:
    """An element as messages name it: ``<joint name='j'>``."""
    name = elem.get("name")
    return f"<{elem.tag} name='{name}'>" if name is not None else f"<{elem.tag}>"


#: A decimal number followed by a mark: no letter, digit or ``_`` (module docstring).
_LEADING = re.compile(r"([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)([^\w\s.+-][^\w\s]*)")


class SdfReader:
    """Number/pose parsing with messages that name the file and the element.

    Attributes:
        leading: ``<tag> of where: 'text' read as value`` for each one-number element read
            as SDFormat reads it, its leading number (module docstring).
    """

    def __init__(self, source: str, version: tuple[int, int]):
        self.source = source
        self.version = version
        self.leading: list[str] = []

    def error(self, where: str, what: str) -> ModelFormatError:
        return ModelFormatError(f"{self.source}: {where}: {what}")

    def floats(self, elem: ET.Element, where: str, count: int, expect: str) -> list[float]:
        read = [read_number(t) for t in (elem.text or "").split()]
        values = [v for v in read if v is not None]
        if len(read) != count or len(values) != count:
            raise self.error(
                where, f"{(elem.text or '').strip()!r} is not valid; expected {expect}"
            )
        return values

    @overload
    def scalar(self, parent: ET.Element, tag: str, where: str, default: float) -> float: ...
    @overload
    def scalar(self, parent: ET.Element, tag: str, where: str, default: None) -> float | None: ...
    def scalar(
        self, parent: ET.Element, tag: str, where: str, default: float | None
    ) -> float | None:
        """The one number in ``<tag>`` of parent, or ``default`` when there is no ``<tag>``."""
        elem = parent.find(tag)
        if elem is None:
            return default
        here = f"<{tag}> of {where}"
        text = (elem.text or "").strip()
        lead = _LEADING.fullmatch(text)
        number = lead.group(1) if lead else ""
        value = read_number(number) if number else None
        if value is None:
            return self.floats(elem, here, 1, "one finite number")[0]
        self.leading.append(f"{here}: {text!r} read as {number}")
        return value

    def pose(self, owner: ET.Element, where: str) -> tuple[np.ndarray, str | None]:
        """The owner's ``<pose>`` as (transform, relative_to or None for the default)."""
        elem = owner.find("pose")
        if elem is None:
            return I4.copy(), None
        here = f"<pose> of {where}"
        rel = elem.get("relative_to")
        frame = elem.get("frame")
        if rel and frame:
            raise self.error(here, "has both relative_to and frame; give relative_to only")
        relative_to = rel or frame or None
        if not (elem.text or "").strip():
            return I4.copy(), relative_to
        fmt = elem.get("rotation_format", "euler_rpy")
        if fmt == "euler_rpy":
            v = self.floats(elem, here, 6, "6 numbers 'x y z roll pitch yaw'")
            degrees = elem.get("degrees", "false").strip().lower()
            if degrees not in ("true", "false", "1", "0"):
                raise self.error(here, f"degrees={degrees!r}; valid: true, false")
            angles = [math.radians(a) for a in v[3:]] if degrees in ("true", "1") else v[3:]
            return transform(rpy_matrix(*angles), v[:3]), relative_to
        if fmt == "quat_xyzw":
            v = self.floats(elem, here, 7, "7 numbers 'x y z qx qy qz qw'")
            q = np.array(v[3:])
            n = np.linalg.norm(q)
            if n < 1e-9:
                raise self.error(here, "the quaternion is zero; give a unit quaternion qx qy qz qw")
            x, y, z, w = q / n
            R = np.array(
                [
                    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
                ]
            )
            return transform(R, v[:3]), relative_to
        raise self.error(here, f"rotation_format={fmt!r}; valid: euler_rpy, quat_xyzw")

    def flag(self, parent: ET.Element, tag: str, where: str) -> bool | None:
        elem = parent.find(tag)
        if elem is None:
            return None
        text = (elem.text or "").strip().lower()
        if text in ("1", "true"):
            return True
        if text in ("0", "false"):
            return False
        raise self.error(
            f"<{tag}> of {where}", f"{text!r} is not a boolean; valid: true, false, 1, 0"
        )


def parse_version(root: ET.Element, source: str) -> tuple[int, int]:
    """(major, minor) of ``<sdf version=...>``: 1.4 or later, major 1."""
    text = root.get("version", "")
    try:
        major, minor = (int(x) for x in text.strip().split(".")[:2])
    except ValueError:
        raise ModelFormatError(
            f"{source}: <sdf version={text!r}> is not a version; expected e.g. version='1.6'"
        ) from None
    if (major, minor) < (1, 4) or major > 1:
        raise ModelFormatError(
            f"{source}: <sdf version='{text}'> is not supported; valid: 1.4 to 1.11"
        )
    return major, minor


# ---------------------------------------------------------------------------------------------
# the model: links, joints, frames and their placements at the reference pose


@dataclass(frozen=True)
class SdfJoint:
    """A ``<joint>``: its ends as written (links, frames or joints), or, once
    [`resolve_ends`][tree.resolve_ends] has read them, the links they name."""

    name: str
    type: str
    parent: str  # a link name or "world"
    child: str
    elem: ET.Element
    child_frame: str = ""  # the <child> as written (a link or, SDF 1.8+, a frame)


@dataclass(frozen=True)
class SdfModel:
    """A ``<model>``: its links, joints and frames by name, in file order."""

    name: str
    elem: ET.Element
    links: dict[str, ET.Element]  # file order
    joints: dict[str, SdfJoint]  # file order
    frames: dict[str, ET.Element]


def select_model(root: ET.Element, model_name: str | None, source: str) -> ET.Element:
    """The ``<model>`` named ``model_name`` (top level or in a ``<world>``), or the only one."""
    candidates = list(root.findall("model"))
    for world in root.findall("world"):
        candidates.extend(world.findall("model"))
    names = [m.get("name", "") for m in candidates]
    if not candidates:
        worlds = root.findall("world")
        if worlds and any(w.find("include") is not None for w in worlds):
            raise ModelFormatError(
                f"{source}: the <world> only <include>s its models; read the model's own SDF "
                "file instead (this reader does not resolve <include>)"
            )
        raise ModelFormatError(f"{source}: no <model> in <sdf> or <world>; nothing to convert")
    if model_name is None:
        if len(candidates) > 1:
            raise ModelFormatError(
                f"{source}: {len(candidates)} models ({', '.join(names)}); pass model_name="
            )
        return candidates[0]
    for m, n in zip(candidates, names, strict=True):
        if n == model_name:
            return m
    raise ModelFormatError(f"{source}: no <model name={model_name!r}>; valid: {', '.join(names)}")


def collect(rd: SdfReader, elem: ET.Element) -> SdfModel:
    """The links, joints and frames of a ``<model>``, names checked unique and not reserved."""
    where_model = describe(elem)
    for tag, instead in (
        ("model", "flatten the nested model's links and joints into this model"),
        ("include", "paste the included model's links and joints into this model"),
    ):
        sub = elem.find(tag)
        if sub is not None:
            raise rd.error(f"{describe(sub)} in {where_model}", f"not supported; {instead}")
    links: dict[str, ET.Element] = {}
    joints: dict[str, SdfJoint] = {}
    frames: dict[str, ET.Element] = {}
    seen: dict[str, str] = {}

    def claim(name: str | None, sub: ET.Element) -> str:
        if not name:
            raise rd.error(f"<{sub.tag}> in {where_model}", "has no name attribute; give it a name")
        if name in ("world", "__model__") or (name.startswith("__") and name.endswith("__")):
            raise rd.error(describe(sub), "this name is reserved by SDF; rename the element")
        if name in seen:
            raise rd.error(
                describe(sub),
                f"the name {name!r} is already used by a {seen[name]}; "
                "names must be unique in a model",
            )
        seen[name] = f"<{sub.tag}>"
        return name

    for sub in elem:
        if sub.tag == "link":
            links[claim(sub.get("name"), sub)] = sub
        elif sub.tag == "frame":
            frames[claim(sub.get("name"), sub)] = sub
    for sub in elem.findall("joint"):
        name = claim(sub.get("name"), sub)
        jtype = (sub.get("type") or "").strip()
        if jtype not in JOINT_TYPES:
            raise rd.error(
                describe(sub),
                f"joint type {jtype!r} is not supported; valid: {', '.join(JOINT_TYPES)}",
            )
        ends = []
        for tag in ("parent", "child"):
            e = sub.find(tag)
            end = (e.text or "").strip() if e is not None else ""
            if not end:
                raise rd.error(describe(sub), f"has no <{tag}>; give the {tag} link's name")
            ends.append(end)
        joints[name] = SdfJoint(name, jtype, ends[0], ends[1], sub, child_frame=ends[1])
    if not links:
        raise rd.error(where_model, "has no <link>; nothing to convert")
    return SdfModel(elem.get("name", "robot"), elem, links, joints, frames)


def link_of(rd: SdfReader, model: SdfModel, name: str, where: str, allow_world: bool) -> str:
    """The link that a joint end names: a link, or (SDF 1.8+) a frame attached to one."""
    seen = []
    cur = name
    while True:
        if cur == "world":
            if allow_world:
                return "world"
            raise rd.error(where, "the child cannot be world; swap parent and child")
        if cur in model.links:
            return cur
        if cur in seen:
            break
        seen.append(cur)
        if cur in model.frames:
            cur = model.frames[cur].get("attached_to") or "__model__"
        elif cur in model.joints:
            cur = model.joints[cur].child
        elif cur == "__model__":
            cur = canonical_link(rd, model)
        else:
            break
    raise rd.error(
        where,
        f"{name!r} is not a link of {describe(model.elem)}; valid: "
        + ", ".join(list(model.links)[:8])
        + (", ..." if len(model.links) > 8 else "")
        + (", world" if allow_world else ""),
    )


def canonical_link(rd: SdfReader, model: SdfModel) -> str:
    """The model's ``canonical_link``, else its first link."""
    name = model.elem.get("canonical_link")
    if name:
        if name not in model.links:
            raise rd.error(describe(model.elem), f"canonical_link={name!r} is not one of its links")
        return name
    return next(iter(model.links))


def read_model(path: Path, model_name: str | None) -> tuple[SdfReader, SdfModel]:
    """(reader, model) of the ``<model>`` ``model_name`` (needed when there are several)
    of the SDF file ``path``, read by the one XML rule."""
    source = path.name
    root = read_xml_file(path, MAX_URDF_BYTES, "SDF file")
    if root.tag != "sdf":
        raise ModelFormatError(
            f"{source}: root element <{root.tag}>; an SDF file starts with <sdf version=...>"
        )
    rd = SdfReader(source, parse_version(root, source))
    return rd, collect(rd, select_model(root, model_name, source))
