"""Reading an input file within a size limit, in one place; a CSV table's header; and
the numbers of its cells.

At most ``limit + 1`` bytes are read, so a file that grows while it is read, or a
special file whose reported size is 0 (``/proc/self/pagemap`` holds gigabytes), cannot
make rsrkit read without end; a failure is one [`ModelFormatError`][]. A CSV line ends at
LF or CR LF, or at CR in a file of CR line ends; a CR inside a line of an LF file is
refused, naming the line. A cell is a number only as a table writes one
([`csv_number`][]): Python's ``float`` also takes ``0.8_1`` (as 0.81) and digits of other
scripts, which no table means.
"""

from __future__ import annotations

import csv
import io
import re
from collections.abc import Iterator
from pathlib import Path

from ...errors import ModelFormatError, RsrkitError
from ...limits import MAX_CSV_BYTES

__all__ = ["csv_number", "read_bounded", "read_csv"]

#: A number as a table writes it: a sign, ASCII digits with one decimal point, an exponent;
#: or nan / inf / infinity (which the readers refuse as not finite, by name).
_NUMBER = re.compile(
    r"[+-]?(?:(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|inf|infinity|nan)", re.I
)


#: A carriage return that does not start a CR LF.
_LONE_CR = re.compile(r"\r(?!\n)")


def csv_number(cell: str) -> float:
    """The number a CSV cell holds (spaces around it allowed): ``-1.5``, ``2e-3``, ``.5``;
    ValueError for anything else, such as ``0.8_1`` (which ``float`` reads as 0.81) or
    ``0x10``. ``nan`` and ``inf`` are returned as such (the readers refuse them as not
    finite)."""
    text = cell.strip()
    if _NUMBER.fullmatch(text) is None:
        raise ValueError(f"not a number: {cell!r}")
    return float(text)


def read_bounded(path: Path, limit: int, what: str = "file") -> bytes:
    """The bytes of ``path``, refused (ModelFormatError) above ``limit`` bytes."""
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


def read_csv(
    path: Path, error: type[RsrkitError] = ModelFormatError
) -> tuple[list[str], Iterator[tuple[int, list[str]]]]:
    """(header, (line, cells) of the other rows) of the CSV file ``path``: a file of at
    most ``MAX_CSV_BYTES``, UTF-8 (a byte-order mark allowed), with a header line, its
    lines ended by LF or CR LF (or all by CR); anything else is one ``error`` naming the
    file (the trajectory, measurement and pose tables). ``line`` is the file's line where
    the row starts (1: the header), the number every reader's messages give ("line N")."""
    source = str(path)
    try:
        if not path.is_file():
            raise error(f"{source}: not a file")
        size = path.stat().st_size
        if size > MAX_CSV_BYTES:
            raise error(
                f"{source}: {size} bytes, above the limit of {MAX_CSV_BYTES} "
                "(rsrkit.limits.MAX_CSV_BYTES)"
            )
        raw = path.read_bytes()
    except OSError as exc:
        raise error(f"{source}: cannot read: {exc.strerror}") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"{source}: not UTF-8 text (byte {exc.start})") from None
    stray = _LONE_CR.search(text)
    if stray is not None and "\n" in text:
        line = text.count("\n", 0, stray.start()) + 1
        raise error(
            f"{source}: line {line} holds a carriage return (CR) inside it, while the other "
            "lines end with LF: end every line with LF or CR LF"
        )
    # newline=None: CR LF, and a lone CR in a file of CR line ends, end a line as LF does
    # (csv would refuse a CR as a "new-line character seen in unquoted field")
    rows = csv.reader(io.StringIO(text, newline=None))
    try:
        header = next(rows)
    except StopIteration:
        raise error(f"{source}: empty file; expected a header line") from None
    except csv.Error as exc:
        raise error(f"{source}: not CSV: {exc}") from None
    return header, _numbered(rows)


def _numbered(rows) -> Iterator[tuple[int, list[str]]]:
    """(line where it starts, cells) of each row of a csv reader: its line_num counts the
    lines read, a quoted cell's line breaks included, where enumerate would count rows."""
    start = rows.line_num + 1
    for row in rows:
        yield start, row
        start = rows.line_num + 1
