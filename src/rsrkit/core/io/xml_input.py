"""Every XML file rsrkit reads (URDF, SDF, Collada) is read and parsed here, by one rule.

- The file is read up to a size limit (a larger file, or a special file such as
  ``/proc/self/pagemap`` whose size says 0, is refused without reading it all).
- Entities are neither expanded nor fetched, and any ``<!DOCTYPE>`` is refused: the URDF
  parsers disagree on entities (urdfdom does not expand them, so an inertial written
  ``&m;`` is silently dropped by Pinocchio), external entities would read other files,
  and nested ones are a size bomb. Nothing is read from the network.
- Elements nest at most 256 deep (libxml2's limit) and carry at most
  :data:`~rsrkit.limits.MAX_XML_ATTRIBUTES` attributes each (Pinocchio's URDF parser is
  quadratic in the attributes of an element: 200 000 of them take minutes).
- Comments and processing instructions are dropped.

Every failure is one :class:`~rsrkit.errors.ModelFormatError` naming the file, the line
and what is wrong.
"""

from __future__ import annotations

import re
from pathlib import Path

from lxml import etree

from ...errors import ModelFormatError
from ...limits import MAX_XML_ATTRIBUTES

__all__ = ["parse_xml_bytes", "read_bounded", "read_xml_file"]

#: lxml appends "(<string>, line N)" or "(file, line N)" to its messages.
_LXML_TAIL = re.compile(r"\s*\([^()]*, line \d+\)\s*$")


def read_bounded(path: Path, limit: int, what: str = "file") -> bytes:
    """The bytes of ``path``, refused (ModelFormatError) above ``limit`` bytes.

    Reads at most ``limit + 1`` bytes, so a file that grows, or a special file whose
    reported size is 0, cannot make it read without end.
    """
    try:
        with open(path, "rb") as f:
            raw = f.read(limit + 1)
    except OSError as exc:
        shown = f" (a symbolic link to {_target(path)})" if path.is_symlink() else ""
        raise ModelFormatError(f"{path}{shown}: cannot read the {what}: {exc.strerror}") from None
    if len(raw) > limit:
        raise ModelFormatError(
            f"{path}: more than {limit} bytes, above the limit for a {what} (rsrkit.limits)"
        )
    return raw


def _target(path: Path) -> str:
    try:
        return str(path.resolve())
    except (OSError, RuntimeError):
        return "a path that does not resolve"


def parse_xml_bytes(raw: bytes, source: str, *, huge_text: bool = False) -> etree._Element:
    """Parse XML bytes by the rule of this module; returns the root element (lxml).

    Args:
        raw: the document.
        source: the file name used in messages.
        huge_text: allow text nodes above libxml2's 10 MB (large Collada meshes hold
            their vertices in one text node).
    """
    parser = etree.XMLParser(
        resolve_entities=False,
        no_network=True,
        load_dtd=False,
        remove_comments=True,
        remove_pis=True,
        remove_blank_text=True,
        huge_tree=huge_text,
    )
    try:
        root = etree.fromstring(raw, parser=parser)
    except etree.XMLSyntaxError as exc:
        where = f"line {exc.lineno}: " if exc.lineno else ""
        what = _LXML_TAIL.sub("", str(exc.msg or exc))
        raise ModelFormatError(f"{source}: {where}not well-formed XML: {_brief(what)}") from None
    except ValueError as exc:  # lxml: e.g. bytes that are not a document at all
        raise ModelFormatError(f"{source}: not an XML document: {_brief(str(exc))}") from None
    if root is None:
        raise ModelFormatError(f"{source}: an empty XML document")
    docinfo = root.getroottree().docinfo
    if docinfo.internalDTD is not None or docinfo.doctype or docinfo.system_url:
        raise ModelFormatError(
            f"{source}: has a <!DOCTYPE> (entity declarations); XML parsers disagree on "
            "entities (urdfdom does not expand them), so write the values out instead"
        )
    for element in root.iter():
        if isinstance(element, etree._Entity):
            raise ModelFormatError(
                f"{source}: line {element.sourceline}: uses the XML entity reference "
                f"{_brief(element.text or '')}; write the value out"
            )
        if len(element.attrib) > MAX_XML_ATTRIBUTES:
            raise ModelFormatError(
                f"{source}: line {element.sourceline}: <{_brief(str(element.tag), 60)}> has "
                f"{len(element.attrib)} attributes, above the limit of {MAX_XML_ATTRIBUTES} "
                "(rsrkit.limits.MAX_XML_ATTRIBUTES)"
            )
    return root


def read_xml_file(
    path: Path, limit: int, what: str = "XML file", *, huge_text: bool = False
) -> etree._Element:
    """:func:`read_bounded` then :func:`parse_xml_bytes`; messages name ``path``."""
    return parse_xml_bytes(read_bounded(path, limit, what), str(path), huge_text=huge_text)


def _brief(text: str, limit: int = 300) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."
