"""Calibration measurements: motor readings and what an instrument measured there.

The CSV format (header row, comma-separated, names exact, columns in any order):

- one column per motor, named as the model's motors (``name_mot``) [rad, or m for a
  prismatic motor];
- ``x, y, z``: the measured origin of the frame [m, base (world) frame], or
  ``x, y, z, rx, ry, rz``: its full pose, the rotation as a rotation vector [rad]
  (``pin.exp3``);
- optionally ``sx, sy, sz``: each row's standard deviation of x, y, z [m].

Every value must be a finite number and every motor reading within the motor's limits
(when the model respects them); anything else raises [`MeasurementError`][] naming the
file, its line (1 = the header) and the column; measurements given as arrays are named
by row (``readings[i]``: row i).
"""

from __future__ import annotations

import csv
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..._validate import brief
from ...errors import MeasurementError
from ...limits import LIMIT_TOLERANCE, MAX_CSV_ROWS
from ..analysis.end_effector import choose_platform
from ..io.files import csv_number, read_csv
from ..model.closed_loop import ModelLike, closed_loop_of
from ..model.configuration import check_frames

__all__ = [
    "POINT_COLUMNS",
    "ROTATION_COLUMNS",
    "SIGMA_COLUMNS",
    "Measurements",
    "from_arrays",
    "read_measurements",
]

POINT_COLUMNS = ("x", "y", "z")
ROTATION_COLUMNS = ("rx", "ry", "rz")
SIGMA_COLUMNS = ("sx", "sy", "sz")


@dataclass(frozen=True, eq=False)
class Measurements:
    """What was measured (arrays read-only).

    Attributes:
        motors: the motor names, the columns of ``readings`` (``name_mot`` order).
        readings: (n, motors) motor readings [rad or m].
        targets: (n, 3) measured frame origins [m, world], or (n, 6) poses (origin [m],
            rotation vector [rad]).
        sigma: (n, 3) standard deviations of the origins [m], or None.
        frame: the measured frame's name.
        source: where they came from (a file name, for messages).
        lines: the file line of each row (1 = the header), or () when they were not read
            from a file.
    """

    motors: tuple[str, ...]
    readings: np.ndarray
    targets: np.ndarray
    sigma: np.ndarray | None
    frame: str
    source: str = "<measurements>"
    lines: tuple[int, ...] = ()

    @property
    def poses(self) -> int:
        return len(self.readings)

    @property
    def full_pose(self) -> bool:
        """Whether the rotation was measured too."""
        return self.targets.shape[1] == 6


def _default_frame(cl) -> str:
    if cl.family.platform is not None:
        return cl.family.platform
    if cl.end_effectors:
        return cl.end_effectors[0]
    return choose_platform(cl).name


def from_arrays(
    model: ModelLike,
    readings: object,
    targets: object,
    *,
    sigma: object | None = None,
    frame: str | None = None,
    source: str = "<measurements>",
) -> Measurements:
    """Checked [`Measurements`][] from arrays (readings in ``name_mot`` order; ``frame``
    None: the platform, else the model's first end effector)."""
    cl = closed_loop_of(model)
    frame = _default_frame(cl) if frame is None else check_frames(cl, [frame])[0]
    r = np.array(readings, dtype=float)
    t = np.array(targets, dtype=float)
    m = len(cl.actuation.motors)
    if r.ndim != 2 or r.shape[1] != m or len(r) == 0:
        raise MeasurementError(f"{source}: readings must be (n, {m}) motor values, got {r.shape}")
    if t.shape not in ((len(r), 3), (len(r), 6)):
        raise MeasurementError(
            f"{source}: targets must be ({len(r)}, 3) points or ({len(r)}, 6) poses, got {t.shape}"
        )
    s = None if sigma is None else np.array(sigma, dtype=float)
    if s is not None and s.shape != (len(r), 3):
        raise MeasurementError(f"{source}: sigma must be ({len(r)}, 3), got {s.shape}")
    for i in range(len(r)):  # MeasurementError.row: i + 2, as line i + 2 of a file
        _check_row(cl, r[i], t[i], None if s is None else s[i], f"{source}: row {i}", i + 2)
    for a in (r, t) + (() if s is None else (s,)):
        a.setflags(write=False)
    return Measurements(tuple(cl.actuation.motors), r, t, s, frame, source)


def _check_row(cl, reading, target, sigma, where: str, row: int) -> None:
    """Refuse a reading or target that is not finite, a sigma that is not positive, a
    reading outside its motor's limits; ``where``: the row as messages name it ("FILE: line
    N" or "SOURCE: row i"), ``row``: MeasurementError's row."""
    names = cl.actuation.motors
    for name, v in zip(names, reading, strict=True):
        if not math.isfinite(v):
            raise MeasurementError(f"{where}, column {name}: {v} is not finite", row)
    for name, v in zip(POINT_COLUMNS + ROTATION_COLUMNS, target, strict=False):
        if not math.isfinite(v):
            raise MeasurementError(f"{where}, column {name}: {v} is not finite", row)
    if sigma is not None:
        for name, v in zip(SIGMA_COLUMNS, sigma, strict=True):
            if not (math.isfinite(v) and v > 0.0):
                raise MeasurementError(
                    f"{where}, column {name}: {v} is not a positive standard deviation [m]",
                    row,
                )
    lo, hi = cl.motors.bound_lower, cl.motors.bound_upper
    slack = LIMIT_TOLERANCE * np.maximum(1.0, cl.motors.units)
    for k, (name, v) in enumerate(zip(names, reading, strict=True)):
        if v < lo[k] - slack[k] or v > hi[k] + slack[k]:
            raise MeasurementError(
                f"{where}, column {name}: reading {v:.6g} is outside the motor's "
                f"limits [{lo[k]:.6g}, {hi[k]:.6g}]",
                row,
            )


def _columns(header: list[str], motors: tuple[str, ...], source: str) -> dict[str, int]:
    names = [c.strip() for c in header]
    known = set(motors) | set(POINT_COLUMNS + ROTATION_COLUMNS + SIGMA_COLUMNS)
    for name in names:
        if name not in known:
            raise MeasurementError(
                f"{source}: column {brief(name)} is neither a motor ({', '.join(motors)}) nor "
                "one of x, y, z, rx, ry, rz, sx, sy, sz",
                1,
            )
    doubled = sorted({n for n in names if names.count(n) > 1})
    if doubled:
        raise MeasurementError(f"{source}: columns given twice: {', '.join(doubled)}", 1)
    missing = [m for m in motors if m not in names] + [c for c in POINT_COLUMNS if c not in names]
    if missing:
        raise MeasurementError(
            f"{source}: columns missing: {', '.join(missing)} (the header names every motor, "
            "then x, y, z[, rx, ry, rz][, sx, sy, sz])",
            1,
        )
    for group in (ROTATION_COLUMNS, SIGMA_COLUMNS):
        given = [c for c in group if c in names]
        if given and len(given) != 3:
            raise MeasurementError(
                f"{source}: columns {', '.join(group)} go together; the header has only "
                f"{', '.join(given)}",
                1,
            )
    return {name: i for i, name in enumerate(names)}


def read_measurements(
    path: str | os.PathLike, model: ModelLike, frame: str | None = None
) -> Measurements:
    """Read and check a measurement CSV for ``model`` (the module docstring gives the
    format); ``frame`` is the measured frame (None: the platform, else the model's first
    end effector)."""
    cl = closed_loop_of(model)
    path = Path(path)
    source = str(path)
    header, rows = read_csv(path, MeasurementError)
    motors = tuple(cl.actuation.motors)
    where = _columns(header, motors, source)
    pose = "rx" in where
    order = list(motors) + list(POINT_COLUMNS) + (list(ROTATION_COLUMNS) if pose else [])
    with_sigma = "sx" in where
    order += list(SIGMA_COLUMNS) if with_sigma else []
    table: list[list[float]] = []
    lines: list[int] = []
    try:
        for line, row in rows:
            if not row or all(not c.strip() for c in row):
                continue
            if len(table) >= MAX_CSV_ROWS:
                raise MeasurementError(
                    f"{source}: more than {MAX_CSV_ROWS} rows (rsrkit.limits.MAX_CSV_ROWS)"
                )
            if len(row) != len(where):
                raise MeasurementError(
                    f"{source}: line {line} has {len(row)} values; the header has {len(where)}",
                    line,
                )
            values = []
            for name in order:
                cell = row[where[name]]
                try:
                    v = csv_number(cell)
                except ValueError:
                    raise MeasurementError(
                        f"{source}: line {line}, column {name}: {brief(cell.strip())} is not a "
                        "number (write numbers such as 0.81 or -1.2e-3)",
                        line,
                    ) from None
                if not math.isfinite(v):
                    raise MeasurementError(
                        f"{source}: line {line}, column {name}: {cell.strip()} is not finite", line
                    )
                values.append(v)
            table.append(values)
            lines.append(line)
    except csv.Error as exc:
        raise MeasurementError(f"{source}: not CSV: {exc}") from None
    if not table:
        raise MeasurementError(f"{source}: no data rows after the header")
    data = np.array(table)
    m = len(motors)
    width = 6 if pose else 3
    readings, targets = data[:, :m], data[:, m : m + width]
    sigma = data[:, m + width :] if with_sigma else None
    for i, line in enumerate(lines):
        _check_row(
            cl,
            readings[i],
            targets[i],
            None if sigma is None else sigma[i],
            f"{source}: line {line}",
            line,
        )
    frame = _default_frame(cl) if frame is None else check_frames(cl, [frame])[0]
    for a in (readings, targets) + (() if sigma is None else (sigma,)):
        a.setflags(write=False)
    return Measurements(motors, readings, targets, sigma, frame, source, tuple(lines))
