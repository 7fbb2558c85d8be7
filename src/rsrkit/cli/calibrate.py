"""``rsrkit calibrate``: identify a built mechanism's geometry from measurements."""

from __future__ import annotations

import argparse

import numpy as np

from .._canonical import canonical_json
from ..core.calibration import CalibrationOptions, calibrate, read_measurements, write_calibrated
from ..core.calibration.parameters import GENERIC_SETS
from ..errors import ParameterError
from ._robot import mechanism, model_label
from .options import add_mechanism_arguments, add_model_arguments

__all__ = ["HELP", "NAME", "add_arguments", "run"]

NAME = "calibrate"
HELP = (
    "identify motor zero offsets and joint placements (any robot) or a family's design "
    "parameters from measured frame positions or poses"
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_mechanism_arguments(parser)
    add_model_arguments(parser)
    parser.add_argument(
        "--measurements",
        metavar="CSV",
        help="measurement CSV: a column per motor [rad or m], x, y, z [m, base frame] "
        "(optionally rx, ry, rz [rad] and sx, sy, sz [m]); docs/calibration.md",
    )
    parser.add_argument(
        "--parameters",
        default="motors",
        metavar="SET",
        help=f"what to identify: {', '.join(GENERIC_SETS)} (motor zero offsets, joint "
        "placements of --joints or all) or a set of the model's family; join sets with + "
        "(default motors)",
    )
    parser.add_argument(
        "--joints", nargs="+", metavar="J", help="with --parameters joints: the joints to place"
    )
    parser.add_argument(
        "--frame", metavar="NAME", help="the measured frame (default: the platform)"
    )
    parser.add_argument(
        "--project",
        action="store_true",
        help="fit only the combinations the data determine, instead of refusing parameters "
        "they cannot tell apart",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON object")
    parser.add_argument(
        "--out", metavar="FOLDER", help="write the calibrated model folder (URDF + sidecar)"
    )


def run(args: argparse.Namespace) -> int:
    if args.measurements is None:
        raise ParameterError(
            "give the measurements with --measurements CSV (a column per motor, then x, y, z; "
            "docs/calibration.md)"
        )
    mech = mechanism(args)
    data = read_measurements(args.measurements, mech, args.frame)
    options = CalibrationOptions(unidentifiable="project" if args.project else "refuse")
    result = calibrate(mech, data, args.parameters, options, joints=args.joints)
    folder = write_calibrated(result, args.out) if args.out else None
    if args.json:
        print(canonical_json(_json(args, mech, result, folder)))
        return 0
    print(
        f"{mech.name}: {len(result.names)} parameters from {data.poses} poses of "
        f"{data.frame!r}, {result.iterations} iterations"
    )
    width = max(len(n) for n in result.names)
    for name, unit, value, se in zip(
        result.names, result.units, result.values, result.standard_errors, strict=True
    ):
        print(f"  {name:<{width}}  {value: .6e} {unit:<3} +- {se:.2e}")
    print(f"  smallest scaled singular value {result.singular_values.min():.3g}")
    for group in result.unidentifiable:
        print(
            f"  the data cannot tell apart: {', '.join(group)} (fitted only in the "
            "combinations they see; no standard errors)"
        )
    print(
        f"  residual RMS {result.rms_before:.3e} m -> {result.rms_after:.3e} m, "
        f"max {result.max_before:.3e} m -> {result.max_after:.3e} m"
    )
    if folder is not None:
        print(f"  calibrated model written to {folder}")
    return 0


def _json(args: argparse.Namespace, mech, result, folder) -> dict:
    def rows(res: np.ndarray) -> list[float]:
        return [float(v) for v in np.linalg.norm(res[:, :3], axis=1)]

    return {
        "model": model_label(args, mech),
        "frame": result.measurements.frame,
        "poses": int(result.measurements.poses),
        "parameters": [
            {"name": n, "unit": u, "value": float(v), "standard_error": _finite(s)}
            for n, u, v, s in zip(
                result.names, result.units, result.values, result.standard_errors, strict=True
            )
        ],
        "singular_values": [float(v) for v in result.singular_values],
        "unidentifiable": [list(g) for g in result.unidentifiable],
        "rms_before": result.rms_before,
        "rms_after": result.rms_after,
        "max_before": result.max_before,
        "max_after": result.max_after,
        "residuals_before": rows(result.residuals_before),
        "residuals_after": rows(result.residuals_after),
        "iterations": int(result.iterations),
        "out": None if folder is None else str(folder),
    }


def _finite(value: float) -> float | None:
    """A number for JSON (None for NaN: a standard error the data do not give)."""
    return float(value) if np.isfinite(value) else None
