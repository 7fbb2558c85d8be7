"""Reading an input file within a size limit, in one place; and a CSV table's header.

At most ``limit + 1`` bytes are read, so a file that grows while it is read, or a
special file whose reported size is 0 (``/proc/self/pagemap`` holds gigabytes), cannot
make rsrkit read without end; a failure is one [`ModelFormatError`][].
"""

from __future__ import annotations

import csv
import io
from collections.abc import Iterator
from pathlib import Path

from ...errors import ModelFormatError, RsrkitError
from ...limits import MAX_CSV_BYTES

__all__ = ["read_bounded", "read_csv"]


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
) -> tuple[list[str], Iterator[list[str]]]:
    """(header, the other rows) of the CSV file ``path``: a file of at most
    ``MAX_CSV_BYTES``, UTF-8 (a byte-order mark allowed), with a header line; anything
    else is one ``error`` naming the file (the trajectory and measurement tables)."""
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
    rows = csv.reader(io.StringIO(text))
    try:
        header = next(rows)
    except StopIteration:
        raise error(f"{source}: empty file; expected a header line") from None
    except csv.Error as exc:
        raise error(f"{source}: not CSV: {exc}") from None
    return header, rows
