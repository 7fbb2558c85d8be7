"""``rsrkit export-mjcf``: write any robot (or a 3-RSR stack) as a MuJoCo MJCF file."""

from __future__ import annotations

import argparse

from .._canonical import canonical_json
from ..interop.mjcf import MjcfSettings, check_export, export_mjcf, mesh_folder, write_export
from ..interop.mjcf_meshes import MESH_MODES
from ..interop.mjcf_validation import ExportCheck, mujoco_module
from ._robot import add_robot_arguments, robot

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "export-mjcf"
HELP = (
    "write a robot as MuJoCo MJCF (loops as connect/weld equalities, couplings as joint "
    "equalities, motors as position servos, meshes copied beside the file), once MuJoCo "
    "has loaded it, stepped it and held its loops"
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_robot_arguments(parser)
    parser.add_argument("--out", required=True, metavar="FILE.xml", help="MJCF file to write")
    parser.add_argument(
        "--no-gravity",
        action="store_true",
        help="write zero gravity (the scene whose settled pose is purely kinematic)",
    )
    parser.add_argument(
        "--meshes",
        choices=MESH_MODES,
        default="copy",
        help="copy the referenced mesh files into FILE_meshes/ (default; a subfolder named "
        "after their bytes, replaced together with the file), reference them by absolute "
        "path, or leave them out",
    )
    parser.add_argument(
        "--resource-root",
        action="append",
        default=[],
        metavar="DIR",
        help="a folder besides the model's own whose meshes may be copied (repeatable)",
    )
    parser.add_argument(
        "--no-force-limits",
        action="store_true",
        help="do not limit the servo forces to the URDF efforts",
    )
    parser.add_argument(
        "--no-check",
        action="store_true",
        help="write the file without loading it in MuJoCo first (by default MuJoCo must load "
        "it, step it from home and hold its loops, or nothing is written)",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def run(args: argparse.Namespace) -> int:
    mech = robot(args)
    settings = MjcfSettings(gravity=not args.no_gravity, force_limits=not args.no_force_limits)
    export = export_mjcf(
        mech,
        settings,
        meshes=args.meshes,
        mesh_dir=mesh_folder(args.out),
        resource_roots=args.resource_root,
    )
    check = None
    if not args.no_check:
        mujoco_module(", or write the file unchecked with --no-check")
        check = check_export(export)
    path = write_export(export, args.out, check=False)
    notes = list(export.notes)
    if check is None:
        notes.append("not checked in MuJoCo (--no-check)")
    if args.json:
        print(
            canonical_json(
                {
                    "model": mech.name,
                    "path": str(path),
                    "meshes": [a.file for a in export.meshes],
                    "motors": list(mech.actuation.motors),
                    "kp": [float(v) for v in export.gains.kp],
                    "kv": [float(v) for v in export.gains.kv],
                    "notes": notes,
                    "check": None if check is None else _check_json(check),
                }
            )
        )
        return 0
    print(path)
    for note in notes:
        print(f"note: {note}")
    return 0


def _check_json(check: ExportCheck) -> dict[str, float | int]:
    """What MuJoCo made of the file (``--json``)."""
    return {
        "steps": check.steps,
        "time": check.time,
        "equalities": check.equalities,
        "initial_violation": check.initial_violation,
        "violation": check.violation,
        "tolerance": check.tolerance,
    }
