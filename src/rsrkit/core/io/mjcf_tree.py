"""An MJCF file's body tree as MuJoCo and Pinocchio's parser read it, and its joints
matched to the joints of the model that parser builds, by their place in the tree.

MuJoCo compiles the joints body by body, depth first in the file's order (a body's
``<joint>`` and ``<freejoint>`` elements in their order, then its children's), and
Pinocchio 4.1's MJCF parser adds them to its model in the same order (the tests check
it against MuJoCo's compiled joints: hinge, slide, ball and free joints, several to a
body too). The MJCF loader mends what that parser misreads (limits, damping, dry friction,
the home configuration) on the joint [`match_joints`][] pairs each element with, so that
a joint without a ``name`` (legal in MJCF) is mended like a named one.

Pinocchio's parser names a ``<joint>`` without a name ``<body>Joint_<k>`` (``k``: its
place among its body's joints), a ``<freejoint>`` without one ``<body>_free``, and a body
without a name ``<parent body>Bis`` ([`MjcfJoint`][]'s ``name``). The order is checked,
not assumed: each joint of the model must have the kind and name of the file's joint at
its place, and a file whose joints cannot be matched so is refused, naming the joint.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from typing import NamedTuple

import pinocchio as pin
from lxml import etree

from ...errors import ModelFormatError

__all__ = [
    "XML_BASE",
    "MjcfJoint",
    "class_values",
    "composite_names",
    "element_source",
    "match_joints",
    "mjcf_joints",
    "with_classes",
]

#: xml:base, the attribute that marks an inlined element with the file it came from (as
#: XInclude does); [`element_source`][] reads it for messages.
XML_BASE = "{http://www.w3.org/XML/1998/namespace}base"


def element_source(element: etree._Element, where: str) -> str:
    """``FILE: line N`` of ``element``: the included file it came from, else ``where``."""
    node: etree._Element | None = element
    while node is not None:
        base = node.get(XML_BASE)
        if base is not None:
            return f"{base}: line {element.sourceline}"
        node = node.getparent()
    return f"{where}: line {element.sourceline}"


def class_values(root: etree._Element, attribute: str, tag: str = "joint") -> dict[str, str | None]:
    """The ``attribute`` each ``<default>`` class of ``root`` gives its ``tag`` elements (a
    nested class inherits its parent's), by class name (``main`` for the top one)."""
    given: dict[str, str | None] = {}

    def classes(default: etree._Element, inherited: str | None) -> None:
        element = default.find(tag)
        own = element.get(attribute) if element is not None else None
        value = own if own is not None else inherited
        given[default.get("class", "main")] = value
        for child in default.iterfind("default"):
            classes(child, value)

    for top in root.iterfind("default"):
        classes(top, None)
    return given


def with_classes(root: etree._Element, *tags: str) -> Iterator[tuple[etree._Element, str]]:
    """Every element of ``tags`` (default ``joint``) of the worldbody and its bodies, in
    MuJoCo's order (body by body in the file's order: a body's elements, then its
    children), and its class by MuJoCo's rule: the element's ``class``, else the nearest
    enclosing body's ``childclass``, else ``main``."""
    wanted = tags or ("joint",)

    def bodies(body: etree._Element, childclass: str | None):
        childclass = body.get("childclass", childclass)
        for element in body:
            if element.tag in wanted:
                yield element, element.get("class", childclass or "main")
        for child in body.iterfind("body"):
            yield from bodies(child, childclass)

    for world in root.iterfind("worldbody"):
        yield from bodies(world, None)


#: Coordinates of a MuJoCo joint in qpos, by type (hinge and slide: 1).
_QPOS_SIZES = {"free": 7, "ball": 4}

#: The MuJoCo type of each joint model Pinocchio 4.1's MJCF parser makes.
_KINDS = {
    "JointModelRX": "hinge",
    "JointModelRY": "hinge",
    "JointModelRZ": "hinge",
    "JointModelRevoluteUnaligned": "hinge",
    "JointModelPX": "slide",
    "JointModelPY": "slide",
    "JointModelPZ": "slide",
    "JointModelPrismaticUnaligned": "slide",
    "JointModelSpherical": "ball",
    "JointModelFreeFlyer": "free",
}


class MjcfJoint(NamedTuple):
    """One joint of an MJCF file, as MuJoCo and Pinocchio's parser read it.

    Attributes:
        element: its ``<joint>`` or ``<freejoint>`` element.
        cls: its ``<default>`` class by MuJoCo's rule ([`with_classes`][]); None for a
            ``<freejoint>``, which takes no class.
        kind: MuJoCo's type: ``hinge``, ``slide``, ``ball`` or ``free``.
        name: its name in Pinocchio's model: the file's, else the one the parser makes up.
        body: the ``<body>`` element it belongs to.
    """

    element: etree._Element
    cls: str | None
    kind: str
    name: str
    body: etree._Element

    @property
    def nq(self) -> int:
        """Its coordinates in MuJoCo's qpos (and Pinocchio's q)."""
        return _QPOS_SIZES.get(self.kind, 1)

    def value(self, attribute: str, classes: Mapping[str, str | None]) -> str | None:
        """``attribute`` as MuJoCo resolves it: the element's own, else its class's
        (``classes``: [`class_values`][] of ``attribute``); None for a ``<freejoint>``,
        which has no such attribute."""
        if self.cls is None:
            return None
        return self.element.get(attribute, classes.get(self.cls))


def _describe(element: etree._Element, where: str) -> str:
    name = element.get("name")
    label = f"<{element.tag} name={name!r}>" if name else f"<{element.tag}> without a name"
    return f"{element_source(element, where)}: {label}"


def mjcf_joints(root: etree._Element, where: str, top: str = "") -> list[MjcfJoint]:
    """Every joint of ``root``'s worldbody in MuJoCo's order, named as Pinocchio's parser
    names it (``top``: the name of the body Pinocchio reads as the top-level bodies'
    parent, empty when none).

    Refused, naming the element, as joints Pinocchio's model could not be matched by
    (raises ModelFormatError): a body with no attribute at all (the parser reads a body
    from its attributes and drops one without, with its joints), two bodies the parser
    names alike (it reads the first one for both: unnamed siblings are both
    ``<parent>Bis``), two joints it names alike (a joint named as the parser names an
    unnamed one), and a joint outside the bodies' tree (in a ``<frame>``: the parser
    does not read it).
    """
    kinds = class_values(root, "type")
    out: list[MjcfJoint] = []
    bodies: dict[str, etree._Element] = {}
    names: dict[str, etree._Element] = {}

    def visit(body: etree._Element, parent: str, childclass: str | None) -> None:
        line = _describe(body, where)
        if not any(key != XML_BASE for key in body.attrib):
            raise ModelFormatError(
                f"{line} has no attribute: Pinocchio's MJCF parser drops it with its "
                "joints; give it a name"
            )
        name = body.get("name") or f"{parent}Bis"
        if name in bodies:
            raise ModelFormatError(
                f"{line} is named {name!r} by Pinocchio's MJCF parser, as the body at "
                f"{element_source(bodies[name], where)}, and it would read one of them for "
                "both; name them"
            )
        bodies[name] = body
        childclass = body.get("childclass", childclass)
        k = 0  # the body's joints so far: Pinocchio's k of <body>Joint_<k>
        for element in body:
            if element.tag == "joint":
                cls: str | None = element.get("class", childclass or "main")
                kind = element.get("type", kinds.get(cls or "main")) or "hinge"
                suffix = f"Joint_{k}"
            elif element.tag == "freejoint":
                cls, kind, suffix = None, "free", "_free"
            else:
                continue
            k += 1
            joint = MjcfJoint(element, cls, kind, element.get("name") or name + suffix, body)
            if (other := names.get(joint.name)) is not None:
                how = "is named so" if other.get("name") else "has no name, so Pinocchio names it"
                raise ModelFormatError(
                    f"{_describe(element, where)} would be joint {joint.name!r} of Pinocchio's "
                    f"model, and the <{other.tag}> at {element_source(other, where)} {how} "
                    "too; name them apart"
                )
            names[joint.name] = element
            out.append(joint)
        for child in body.iterfind("body"):
            visit(child, name, childclass)

    for world in root.iterfind("worldbody"):
        for body in world.iterfind("body"):
            visit(body, top, None)
    seen = {joint.element for joint in out}
    for world in root.iterfind("worldbody"):
        for element in world.iter("joint", "freejoint"):
            if element not in seen:
                node = element.getparent()
                while node is not None and node.tag == "body":
                    node = node.getparent()
                inside = node.tag if node is not None else "worldbody"
                raise ModelFormatError(
                    f"{_describe(element, where)} is inside a <{inside}>, which Pinocchio's "
                    "MJCF parser does not read (the joint would be lost); move its body out"
                )
    return out


def composite_names(joints: Sequence[MjcfJoint]) -> dict[str, list[str]]:
    """The names of the joints of each body with several (``joints``: [`mjcf_joints`][]),
    by the name Pinocchio's parser gives the one composite joint it makes of them
    (``Composite_<first joint>``), in the file's order."""
    by_body: dict[etree._Element, list[MjcfJoint]] = {}
    for joint in joints:
        by_body.setdefault(joint.body, []).append(joint)
    return {
        f"Composite_{parts[0].name}": [j.name for j in parts]
        for parts in by_body.values()
        if len(parts) > 1
    }


def match_joints(
    joints: Sequence[MjcfJoint], model: pin.Model, where: str
) -> tuple[tuple[MjcfJoint, int], ...]:
    """Each joint of the file (``joints``: [`mjcf_joints`][]) with the id of its joint in
    ``model`` (Pinocchio's, its composite joints split into their parts, by
    [`composite_names`][]): the k-th joint of the file is joint k of the model, which must
    have its kind and name. Raises ModelFormatError naming the first joint where they
    differ (Pinocchio's parser read the tree otherwise), or the first one left over."""
    count = model.njoints - 1
    for k in range(max(len(joints), count)):
        if k >= len(joints):
            raise ModelFormatError(
                f"{where}: Pinocchio's model has joint {model.names[k + 1]!r}, which no joint "
                f"of the file is: the file has {len(joints)} joints, the model {count}"
            )
        joint = joints[k]
        line = f"{_describe(joint.element, where)} ({joint.kind} {joint.name!r})"
        if k >= count:
            raise ModelFormatError(
                f"{line} is not in Pinocchio's model: the file has {len(joints)} joints, "
                f"the model {count}"
            )
        theirs = model.joints[k + 1].shortname()
        if _KINDS.get(theirs) != joint.kind or model.names[k + 1] != joint.name:
            raise ModelFormatError(
                f"{line} cannot be matched to Pinocchio's model: at its place in the tree "
                f"the model has the {_KINDS.get(theirs, theirs)} joint {model.names[k + 1]!r}"
            )
    return tuple((joint, k + 1) for k, joint in enumerate(joints))
