"""``rsrkit torques``: motor torques of any closed chain, holding a pose or along a motion."""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from .._canonical import canonical_json
from .._progress import bar
from ..core.dynamics.inverse_dynamics import (
    IDLE,
    Payload,
    closed_loop_motion,
    inverse_dynamics,
)
from ..core.mechanism import Mechanism
from ..errors import ParameterError
from ..reports import torques_report
from ._robot import add_robot_arguments, robot
from .motors import typed_motors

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


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_robot_arguments(parser)
    poses = parser.add_mutually_exclusive_group()
    poses.add_argument(
        "--motors",
        type=float,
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
    parser.add_argument("--payload", type=float, metavar="KG", help="a point mass carried ...")
    parser.add_argument("--frame", metavar="NAME", help="... by this frame (with --payload)")
    parser.add_argument(
        "--offset",
        type=float,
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
    mech.check_frames([args.frame])
    x, y, z = args.offset or (0.0, 0.0, 0.0)  # nargs=3
    return (Payload(args.frame, args.payload, (x, y, z)),)


def _angular(mech: Mechanism, values: np.ndarray, degrees: bool) -> np.ndarray:
    """Degrees to radians on rotary motors (prismatic motors keep metres)."""
    if not degrees:
        return values
    rotary = mech.motor_units == 1.0
    return np.where(rotary, np.radians(values), values)


def read_pose_file(path: str | Path, mech: Mechanism, degrees: bool = False):
    """(motors, velocities, accelerations), each (rows, motors), from a pose CSV."""
    path = Path(path)
    names = list(mech.actuation.motors)
    try:
        size = path.stat().st_size
        if size > MAX_BYTES:
            raise ParameterError(f"{path}: {size} bytes, more than the {MAX_BYTES} read")
        with path.open(newline="", encoding="utf-8") as handle:
            rows = list(csv.reader(handle))
    except OSError as exc:
        raise ParameterError(f"cannot read the pose file {path}: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise ParameterError(f"{path}: not UTF-8 text") from None
    rows = [r for r in rows if r and any(c.strip() for c in r)]
    if not rows:
        raise ParameterError(f"{path}: empty; expected a header with {', '.join(names)}")
    header = [c.strip() for c in rows[0]]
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
    table = np.zeros((len(body), len(header)))
    for i, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise ParameterError(
                f"{path}: line {i} has {len(row)} values, the header {len(header)}"
            )
        try:
            table[i - 2] = [float(c) for c in row]
        except ValueError:
            raise ParameterError(f"{path}: line {i} holds a value that is not a number") from None
        if not np.all(np.isfinite(table[i - 2])):
            raise ParameterError(f"{path}: line {i} holds a NaN or infinite value")

    def columns(prefix: str) -> np.ndarray:
        out = np.zeros((len(body), len(names)))
        for k, n in enumerate(names):
            if prefix + n in header:
                out[:, k] = table[:, header.index(prefix + n)]
        return np.array([_angular(mech, r, degrees) for r in out])

    return columns(""), columns(VELOCITY), columns(ACCELERATION)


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
        forces.append(
            inverse_dynamics(mech, state.q, state.v, state.a, payloads=payloads, idle=idle)
        )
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
    "MAX_BYTES",
    "MAX_ROWS",
    "NAME",
    "VELOCITY",
    "add_arguments",
    "read_pose_file",
    "run",
]
