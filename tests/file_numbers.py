"""Compare two generated files by their parsed numbers, so that a stale or CPU-dependent file
says which value moved and by how much (the byte comparison only says that one did)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import yaml


def _floats(text: str) -> list[float] | None:
    try:
        values = [float(t) for t in text.split()]
    except ValueError:
        return None
    return values or None


def _xml_values(text: str) -> dict[str, str]:
    """element path @ attribute -> text, the path naming each element by its name
    attribute or, without one, by its index among same-tag siblings."""
    out: dict[str, str] = {}

    def walk(element: ET.Element, path: str) -> None:
        seen: dict[str, int] = {}
        for child in element:
            name = child.get("name")
            k = seen.get(child.tag, 0)
            seen[child.tag] = k + 1
            label = f"{child.tag}[{name}]" if name is not None else f"{child.tag}[{k}]"
            here = f"{path}/{label}"
            for attribute, value in child.attrib.items():
                out[f"{here}@{attribute}"] = value
            walk(child, here)

    root = ET.fromstring(text.encode("utf-8"))
    for attribute, value in root.attrib.items():
        out[f"/{root.tag}@{attribute}"] = value
    walk(root, f"/{root.tag}")
    return out


def _yaml_values(text: str) -> dict[str, str]:
    out: dict[str, str] = {}

    def walk(value, path: str) -> None:
        if isinstance(value, dict):
            for k, v in value.items():
                walk(v, f"{path}/{k}")
        elif isinstance(value, list):
            for k, v in enumerate(value):
                walk(v, f"{path}[{k}]")
        else:
            out[path] = repr(value) if isinstance(value, float) else str(value)

    walk(yaml.safe_load(text), "")
    return out


def value_changes(expected: str, actual: str, kind: str = "xml") -> list[str]:
    """One line per value that differs between two XML (URDF, MJCF) or YAML texts: numbers
    with the amount they moved, other values, and entries present on one side only."""
    read = _xml_values if kind == "xml" else _yaml_values
    a, b = read(expected), read(actual)
    lines = []
    for key in sorted(set(a) | set(b)):
        if key not in b:
            lines.append(f"{key}: only in the expected file ({a[key]!r})")
        elif key not in a:
            lines.append(f"{key}: only in the new file ({b[key]!r})")
        elif a[key] != b[key]:
            x, y = _floats(a[key]), _floats(b[key])
            if x is not None and y is not None and len(x) == len(y):
                moved = max(abs(p - q) for p, q in zip(x, y, strict=True))
                lines.append(f"{key}: {a[key]!r} -> {b[key]!r} (moved by {moved:.3g})")
            else:
                lines.append(f"{key}: {a[key]!r} -> {b[key]!r}")
    return lines
