"""Trajectory files: a CSV of time and motor values, or of time and a frame target.

Two layouts, told apart by the header (first line, comma-separated, names exact):

- ``time, <motor 1>, ..., <motor m>``: the motors in the model's ``name_mot`` order
  [rad, or m for prismatic motors];
- ``time, x, y, z`` or ``time, x, y, z, rx, ry, rz``: a target of one frame, its origin
  [m, world] and optionally its rotation vector [rad, world] (``pin.exp3``).

Time is in seconds, strictly increasing, from any start. Every value must be a finite
number. Files hold at most [`MAX_CSV_ROWS`][] rows and
[`MAX_CSV_BYTES`][] bytes. Malformed files raise ModelFormatError naming
the file, the row and the column.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..._validate import brief
from ...errors import ModelFormatError
from ...limits import MAX_CSV_ROWS
from .files import csv_number, read_csv

__all__ = ["FRAME_COLUMNS", "TrajectoryTable", "read_trajectory_csv"]

#: Column names of a frame target (the rotation vector is optional).
FRAME_COLUMNS = ("x", "y", "z", "rx", "ry", "rz")


@dataclass(frozen=True, eq=False)
class TrajectoryTable:
    """A parsed trajectory CSV.

    Attributes:
        source: the file.
        kind: ``motors`` or ``frame``.
        columns: the column names after ``time``.
        time: (n,) [s], strictly increasing.
        values: (n, columns) motor values [rad or m], or x, y, z [m] (+ rx, ry, rz [rad]).
    """

    source: str
    kind: str
    columns: tuple[str, ...]
    time: np.ndarray
    values: np.ndarray


def _header(row: list[str], motors: Sequence[str], source: str) -> tuple[str, tuple[str, ...]]:
    names = tuple(c.strip() for c in row)
    if not names or names[0] != "time":
        raise ModelFormatError(
            f"{source}: the first column must be 'time' [s], got {brief(names[:1])}; "
            f"the header is time, then the motors ({', '.join(motors)}) or x, y, z[, rx, ry, rz]"
        )
    rest = names[1:]
    if rest == tuple(motors):
        return "motors", rest
    if rest in (FRAME_COLUMNS[:3], FRAME_COLUMNS):
        return "frame", rest
    if set(rest) == set(motors) and len(rest) == len(motors):
        raise ModelFormatError(
            f"{source}: the motor columns must follow name_mot order ({', '.join(motors)}), "
            f"got {', '.join(rest)}"
        )
    raise ModelFormatError(
        f"{source}: columns {brief(list(rest))} are neither the motors in name_mot order "
        f"({', '.join(motors)}) nor a frame target (x, y, z or x, y, z, rx, ry, rz)"
    )


def read_trajectory_csv(path: str | Path, motors: Sequence[str]) -> TrajectoryTable:
    """Read and check a trajectory CSV for a mechanism with ``motors`` (module docstring)."""
    path = Path(path)
    source = str(path)
    header, rows = read_csv(path)
    kind, columns = _header(header, motors, source)
    width = len(columns) + 1
    data: list[list[float]] = []
    lines: list[int] = []  # the file line of each data row
    try:
        for line, row in rows:
            if not row or all(not c.strip() for c in row):
                continue
            if len(data) >= MAX_CSV_ROWS:
                raise ModelFormatError(
                    f"{source}: more than {MAX_CSV_ROWS} rows (rsrkit.limits.MAX_CSV_ROWS)"
                )
            if len(row) != width:
                raise ModelFormatError(
                    f"{source}: line {line} has {len(row)} values; the header has {width}"
                )
            values = []
            for name, cell in zip(("time", *columns), row, strict=True):
                try:
                    v = csv_number(cell)
                except ValueError:
                    raise ModelFormatError(
                        f"{source}: line {line}, column {name}: {brief(cell.strip())} is not a "
                        "number (write numbers such as 0.81 or -1.2e-3)"
                    ) from None
                if not math.isfinite(v):
                    raise ModelFormatError(
                        f"{source}: line {line}, column {name}: {cell.strip()} is not finite"
                    )
                values.append(v)
            data.append(values)
            lines.append(line)
    except csv.Error as exc:
        raise ModelFormatError(f"{source}: not CSV: {exc}") from None
    if len(data) < 2:
        raise ModelFormatError(f"{source}: {len(data)} data row(s); a trajectory needs >= 2")
    table = np.array(data)
    time = table[:, 0]
    steps = np.diff(time)
    if np.any(steps <= 0.0):
        k = int(np.flatnonzero(steps <= 0.0)[0])
        raise ModelFormatError(
            f"{source}: time must increase strictly; lines {lines[k]} and {lines[k + 1]} have "
            f"{time[k]:g} s and {time[k + 1]:g} s"
        )
    return TrajectoryTable(source, kind, columns, time, table[:, 1:])
