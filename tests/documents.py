"""The fenced code blocks of the repository's Markdown documents (README.md, docs/), for
the tests that run or use what the documents show (test_documented_lines.py and the tests
that load a documented file as written)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ["DOCUMENTS", "ROOT", "Block", "block_of", "blocks"]

ROOT = Path(__file__).resolve().parents[1]
DOCUMENTS = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
_FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})\s*([\w+-]*)")


@dataclass(frozen=True)
class Block:
    """One fenced code block: its document (relative), number, info string and lines."""

    doc: str
    number: int
    info: str
    start: int  # line number of its first content line
    lines: tuple[str, ...]

    @property
    def is_python(self) -> bool:
        return self.info.lower() in ("python", "py", "python3")

    @property
    def text(self) -> str:
        return "".join(line + "\n" for line in self.lines)


def blocks(path: Path) -> list[Block]:
    """The fenced code blocks of a Markdown file, in order."""
    doc = str(path.relative_to(ROOT))
    out, current, fence = [], None, ""
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        m = _FENCE.match(line)
        if current is None and m:
            current, fence = (m.group(3), number + 1, []), m.group(2)
        elif current is not None and line.strip().startswith(fence[0] * len(fence)):
            info, start, lines = current
            out.append(Block(doc, len(out) + 1, info, start, tuple(lines)))
            current = None
        elif current is not None:
            current[2].append(line)
    assert current is None, f"{doc}: a code block opened at line {current[1] - 1} never closes"
    return out


def block_of(doc: str, info: str, containing: str) -> Block:
    """The one block of ``doc`` (relative path) with info string ``info`` whose text
    contains ``containing``."""
    found = [b for b in blocks(ROOT / doc) if b.info == info and containing in b.text]
    assert len(found) == 1, f"{doc}: {len(found)} {info} blocks contain {containing!r}"
    return found[0]
