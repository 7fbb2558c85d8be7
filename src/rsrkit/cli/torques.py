"""``rsrkit torques``: motor torques of any closed chain, holding a pose or along a motion."""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from .._canonical import canonical_json
from .._progress import bar
from .._validate import brief
from ..core.dynamics.inverse_dynamics import (
    IDLE,
    Payload,
    closed_loop_motion,
    inverse_dynamics,
)
from ..core.io.files import csv_number, read_csv
from ..core.mechanism import Mechanism
from ..errors import ParameterError, RsrkitError, UnderactuatedError
from ..limits import MAX_MAGNITUDE
from ..reports import torques_report
from ._robot import add_robot_arguments, robot
from .motors import check_motor_limits, motor_kinds, typed_motors
from .options import check_number, number

NAME = "torques"
HELP = (
    "motor torques and loop forces of a closed chain: gravity compensation at given motor "
    "values, or inverse dynamics along poses with velocities and accelerations"
)

#: Largest pose file read [rows] and [bytes].
MAX_ROWS = 100_000
MAX_BYTES = 50_000_000
#: Pose-file column prefixes of the motor velocities and accelerations.
VELOCITY, ACCELERATION = "v:", "a:"
#: Largest motor velocity [rad/s or m/s] and acceleration [rad/s^2 or m/s^2] of a pose
#: file: about 95 000 rpm and 10^4 times that per second, beyond any motor; past them the
#: velocity products of the dynamics lose their digits (1e160 overflows to NaN).
MAX_SPEED = 1e4
MAX_ACCELERATION = 1e8
#: Largest --payload [kg] and |--offset| component [m].
MAX_PAYLOAD = 1e6
MAX_OFFSET = 100.0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_robot_arguments(parser)
    poses = parser.add_mutually_exclusive_group()
    poses.add_argument(
        "--motors",
        type=number,
        nargs="+",
        metavar="V",
        help="motor values in name_mot order [rad or m; deg with --deg]; default: home",
    )
    poses.add_argument(
        "--pose-file",
        metavar="CSV",
        help="one pose per row; header: the motor names, and optionally v:NAME and a:NAME "
        "columns for their velocities [rad/s] and accelerations [rad/s^2] (default 0)",
    )
    parser.add_argument(
        "--deg",
        action="store_true",
        help="angles in degrees (deg/s, deg/s^2 in the pose file; prismatic motors stay in m)",
    )
    parser.add_argument("--payload", type=number, metavar="KG", help="a point mass carried ...")
    parser.add_argument("--frame", metavar="NAME", help="... by this frame (with --payload)")
    parser.add_argument(
        "--offset",
        type=number,
        nargs=3,
        metavar=("X", "Y", "Z"),
        help="the payload's centre in the frame's axes [m] (default 0 0 0)",
    )
    parser.add_argument(
        "--idle",
        choices=IDLE,
        help="freedoms no motor fixes: 'fixed' must not accelerate (a load on them is an "
        "error; the default for poses at rest, where the motors must hold an equilibrium), "
        "'free' take the acceleration the dynamics gives them (the default along a motion)",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def _payloads(args: argparse.Namespace, mech: Mechanism) -> tuple[Payload, ...]:
    if args.payload is None:
        if args.frame is not None or args.offset is not None:
            raise ParameterError("--frame and --offset go with --payload KG")
        return ()
    if args.frame is None:
        raise ParameterError(
            f"--payload needs --frame NAME (for example one of {', '.join(mech.end_effectors)})"
        )
    if not 0.0 < args.payload <= MAX_PAYLOAD:  # NaN too
        raise ParameterError(
            f"--payload {args.payload:g} kg: the payload mass must be in (0, {MAX_PAYLOAD:g}] kg"
        )
    for axis, value in zip("XYZ", args.offset or (), strict=False):
        check_number(value, f"--offset {axis}", "m", low=-MAX_OFFSET, high=MAX_OFFSET)
    mech.check_frames([args.frame])
    x, y, z = args.offset or (0.0, 0.0, 0.0)  # nargs=3
    return (Payload(args.frame, args.payload, (x, y, z)),)


def _angular(mech: Mechanism, values: np.ndarray, degrees: bool) -> np.ndarray:
    """Degrees to radians on rotary motors (prismatic motors keep metres)."""
    if not degrees:
        return values
    return np.where(motor_kinds(mech), np.radians(values), values)


def read_pose_file(path: str | Path, mech: Mechanism, degrees: bool = False):
    """(motors, velocities, accelerations), each (rows, motors) in SI, from a pose CSV:
    every cell a plain number (``0.8_1`` is refused, not read as 0.81), lines ended by LF,
    CR LF or CR; each value checked where it stands (file, line, column), in the units
    typed: motors within their limits and ``rsrkit.limits.MAX_MAGNITUDE``, velocities
    within [`MAX_SPEED`][], accelerations within [`MAX_ACCELERATION`][]."""
    path = Path(path)
    names = list(mech.actuation.motors)
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise ParameterError(f"cannot read the pose file {path}: {exc.strerror}") from None
    if size > MAX_BYTES:
        raise ParameterError(f"{path}: {size} bytes, more than the {MAX_BYTES} read")
    first, rest = read_csv(path, ParameterError)
    try:  # (line, cells) of the lines that hold something
        rows = [
            (line, row) for line, row in [(1, first), *rest] if row and any(c.strip() for c in row)
        ]
    except csv.Error as exc:
        raise ParameterError(f"{path}: not CSV: {exc}") from None
    if not rows:
        raise ParameterError(f"{path}: empty; expected a header with {', '.join(names)}")
    header = [c.strip() for c in rows[0][1]]
    known = set(names) | {VELOCITY + n for n in names} | {ACCELERATION + n for n in names}
    unknown = [c for c in header if c not in known]
    missing = [n for n in names if n not in header]
    if unknown or missing or len(set(header)) != len(header):
        raise ParameterError(
            f"{path}: header {header} must name every motor ({', '.join(names)}) once, "
            f"optionally with v:NAME and a:NAME columns"
            + (f"; unknown: {unknown}" if unknown else "")
            + (f"; missing: {missing}" if missing else "")
        )
    body = rows[1:]
    if not body:
        raise ParameterError(f"{path}: a header but no pose")
    if len(body) > MAX_ROWS:
        raise ParameterError(f"{path}: {len(body)} poses, more than the {MAX_ROWS} read")
    lines = [line for line, _ in body]
    table = np.zeros((len(body), len(header)))
    for i, (line, row) in enumerate(body):
        if len(row) != len(header):
            raise ParameterError(
                f"{path}: line {line} has {len(row)} values, the header {len(header)}"
            )
        for j, cell in enumerate(row):
            try:
                table[i, j] = csv_number(cell)
            except ValueError:
                raise ParameterError(
                    f"{path}: line {line}, column {header[j]}: {brief(cell.strip())} is not a "
                    "number (write numbers such as 0.81 or -1.2e-3)"
                ) from None
            if not np.isfinite(table[i, j]):
                raise ParameterError(
                    f"{path}: line {line}, column {header[j]} holds a NaN or infinite value"
                )

    def columns(prefix: str) -> np.ndarray:
        out = np.zeros((len(body), len(names)))
        for k, n in enumerate(names):
            if prefix + n in header:
                out[:, k] = table[:, header.index(prefix + n)]
        return np.array([_angular(mech, r, degrees) for r in out])

    motors, velocity, acceleration = columns(""), columns(VELOCITY), columns(ACCELERATION)
    for i, row in enumerate(motors):
        where = f"{path}: line {lines[i]}"
        for k, v in enumerate(row):
            if abs(v) > MAX_MAGNITUDE:
                unit, scale = _unit(mech, k, degrees)
                raise ParameterError(
                    f"{where}, column {names[k]}: {v / scale:g} {unit} is outside "
                    f"[-{MAX_MAGNITUDE / scale:g}, {MAX_MAGNITUDE / scale:g}] {unit} "
                    "(rsrkit.limits.MAX_MAGNITUDE)"
                )
        check_motor_limits(mech, row, degrees, where)
    _check_rates(path, lines, mech, velocity, VELOCITY, MAX_SPEED, degrees, "/s")
    _check_rates(path, lines, mech, acceleration, ACCELERATION, MAX_ACCELERATION, degrees, "/s^2")
    return motors, velocity, acceleration


def _unit(mech: Mechanism, k: int, degrees: bool) -> tuple[str, float]:
    """(the unit motor ``k``'s values were typed in, SI per typed unit)."""
    if not motor_kinds(mech)[k]:
        return "m", 1.0
    return ("deg", np.pi / 180.0) if degrees else ("rad", 1.0)


def _check_rates(path, lines, mech, values, prefix, limit, degrees, per) -> None:
    """Velocities or accelerations within +-``limit`` [SI], refused naming the line."""
    outside = np.abs(values) > limit
    if not outside.any():
        return
    i, k = (int(a[0]) for a in np.nonzero(outside))
    unit, scale = _unit(mech, k, degrees)
    name = prefix + mech.actuation.motors[k]
    raise ParameterError(
        f"{path}: line {lines[i]}, column {name}: {values[i, k] / scale:g} {unit}{per} is "
        f"outside [-{limit / scale:g}, {limit / scale:g}] {unit}{per}"
    )


def _idle_free_hint(mech: Mechanism, state, payloads) -> str:
    """The advice of a load on idle freedoms at rest: --idle free, said only where it gives
    torques (Cassie's are refused there too: its loop forces are ill-conditioned)."""
    try:
        inverse_dynamics(mech, state.q, state.v, state.a, payloads=payloads, idle="free")
    except RsrkitError:
        return ""
    return (
        "; --idle free lets those freedoms move instead (the torques while they accelerate "
        "as the dynamics gives)"
    )


def _progress(items, total: int):
    return bar(items, long=total >= 200, total=total, desc="torques", unit="pose")


def run(args: argparse.Namespace) -> int:
    mech = robot(args)
    payloads = _payloads(args, mech)
    if args.pose_file is not None:
        motors, velocity, acceleration = read_pose_file(args.pose_file, mech, args.deg)
    else:
        home = mech.motor_values(mech.q0)
        given = (
            home if args.motors is None else typed_motors(mech, args.motors, args.deg, "--motors")
        )
        motors = given.reshape(1, -1)
        velocity = acceleration = np.zeros_like(motors)
    if motors.shape[1] != len(mech.actuation.motors):
        names = mech.actuation.motors
        raise ParameterError(
            f"{mech.name} has {len(names)} motors ({', '.join(names)}); got {motors.shape[1]} "
            "value(s)"
        )
    moving = bool(np.any(velocity) or np.any(acceleration))
    idle = args.idle or ("free" if moving else "fixed")
    forces, previous = [], None
    for m, dm, ddm in _progress(zip(motors, velocity, acceleration, strict=True), len(motors)):
        state = closed_loop_motion(mech, m, dm, ddm, q0=previous)
        previous = state.forward
        try:
            forces.append(
                inverse_dynamics(mech, state.q, state.v, state.a, payloads=payloads, idle=idle)
            )
        except UnderactuatedError as exc:
            if args.idle is not None or idle != "fixed":  # asked, or moving: no hint
                raise
            hint = _idle_free_hint(mech, state, payloads)
            raise UnderactuatedError(f"{exc}{hint}", exc.residual, exc.joints) from None
    if args.json:
        out = _json(mech, motors, velocity, acceleration, forces, payloads, args, idle)
        print(canonical_json(out))
        return 0
    label = ""
    if payloads:
        p = payloads[0]
        label = f"{p.mass:g} kg at {p.frame}"
    print(torques_report(mech, list(motors), forces, moving=moving, payload=label))
    return 0


def _json(mech, motors, velocity, acceleration, forces, payloads, args, idle) -> dict:
    def floats(values) -> list[float]:
        return [float(v) for v in values]

    return {
        "model": mech.name,
        "motor_names": list(mech.actuation.motors),
        "gravity": floats(mech.model.gravity.linear),
        "payload": (
            {
                "mass": payloads[0].mass,
                "frame": payloads[0].frame,
                "offset": list(payloads[0].offset),
            }
            if payloads
            else None
        ),
        "idle": idle,
        "poses": [
            {
                "motors": floats(m),
                "velocity": floats(dm),
                "acceleration": floats(ddm),
                "torque": floats(f.torque),
                "loop_forces": {
                    c.name: floats(v) for c, v in zip(mech.closures, f.loop_forces, strict=True)
                },
                "coupling_forces": {
                    c.follower: float(v)
                    for c, v in zip(mech.couplings, f.coupling_forces, strict=True)
                },
                "unbalanced": f.unbalanced,
                "torque_unique": f.torque_unique,
                "idle_acceleration": floats(f.idle_acceleration),
            }
            for m, dm, ddm, f in zip(motors, velocity, acceleration, forces, strict=True)
        ],
        "units": "SI: rad or m, rad/s, rad/s^2, N m or N",
        "angles_in": "deg" if args.deg else "rad",
    }


__all__ = [
    "ACCELERATION",
    "HELP",
    "MAX_ACCELERATION",
    "MAX_BYTES",
    "MAX_OFFSET",
    "MAX_PAYLOAD",
    "MAX_ROWS",
    "MAX_SPEED",
    "NAME",
    "VELOCITY",
    "add_arguments",
    "read_pose_file",
    "run",
]
