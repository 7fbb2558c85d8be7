"""The numbers and elements that every URDF rsrkit writes in memory is made of: one
number rule, one ``<origin>``, one ``<inertial>`` (the MJCF and SDF conversions share them).

Numbers are written as their full ``repr`` (no "-0.0"): the exact double computed, so that
a conversion keeps its construction (loops closed to 1e-14 at the reference pose). The
file written to disk rounds them ([`rsrkit._canonical.canonical_urdf`][]).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable

import numpy as np

__all__ = ["matrix_rpy", "num", "vec", "write_inertial", "write_origin"]


def _wrap(a: float) -> float:
    return math.remainder(a, 2 * math.pi)


def matrix_rpy(R: np.ndarray) -> tuple[float, float, float]:
    """URDF/SDF roll-pitch-yaw of R = Rz(yaw) Ry(pitch) Rx(roll), accurate near pitch +-pi/2.

    Near the gimbal lock roll and yaw are separately ill-conditioned (read from entries of
    size cos(pitch)) but R depends there mostly on roll - yaw (pitch > 0) or roll + yaw
    (pitch < 0), which the identities R01 - R12 = (1 + sin p) sin(r - y),
    R02 + R11 = (1 + sin p) cos(r - y) and -R12 - R01 = (1 - sin p) sin(r + y),
    R11 - R02 = (1 - sin p) cos(r + y) give to full precision; that combination is
    corrected. Of the two equivalent angle sets the one with the smaller |roll| + |yaw|
    is returned (``0 1.5708 0`` rather than ``pi 1.5707927 pi``).
    """
    cp = math.hypot(R[0, 0], R[1, 0])
    sp = -R[2, 0]
    pitch = math.atan2(sp, cp)
    roll = math.atan2(R[2, 1], R[2, 2])  # atan2(0, 0) = 0 at the exact lock
    yaw = math.atan2(R[1, 0], R[0, 0])
    if sp >= 0:
        d = math.atan2(R[0, 1] - R[1, 2], R[0, 2] + R[1, 1])
        corr = _wrap(d - (roll - yaw))
        roll, yaw = roll + corr / 2, yaw - corr / 2
    else:
        s = math.atan2(-R[1, 2] - R[0, 1], R[1, 1] - R[0, 2])
        corr = _wrap(s - (roll + yaw))
        roll, yaw = roll + corr / 2, yaw + corr / 2
    other = (_wrap(roll + math.pi), _wrap(math.pi - pitch), _wrap(yaw + math.pi))
    first = (_wrap(roll), pitch, _wrap(yaw))
    if abs(other[0]) + abs(other[2]) < abs(first[0]) + abs(first[2]) - 1e-12:
        return other
    return first


def num(x: float) -> str:
    """One number of an in-memory URDF: its full ``repr``, never "-0.0"."""
    return repr(float(x) + 0.0)


def vec(values: Iterable[float]) -> str:
    """Numbers of an in-memory URDF, each by [`num`][], separated by spaces."""
    return " ".join(num(v) for v in values)


def write_origin(parent: ET.Element, T: np.ndarray) -> None:
    """An ``<origin>`` child of ``parent`` holding the 4x4 transform T (xyz [m], rpy [rad])."""
    ET.SubElement(parent, "origin", xyz=vec(T[:3, 3]), rpy=vec(matrix_rpy(T[:3, :3])))


def write_inertial(parent: ET.Element, T: np.ndarray, mass: float, I: np.ndarray) -> None:
    """An ``<inertial>`` child of ``parent``: the frame T (4x4, in the link), mass [kg] and
    the 3x3 rotational inertia I [kg m^2] about the centre of mass, in that frame."""
    element = ET.SubElement(parent, "inertial")
    write_origin(element, T)
    ET.SubElement(element, "mass", value=num(mass))
    ET.SubElement(
        element,
        "inertia",
        ixx=num(I[0, 0]),
        ixy=num(I[0, 1]),
        ixz=num(I[0, 2]),
        iyy=num(I[1, 1]),
        iyz=num(I[1, 2]),
        izz=num(I[2, 2]),
    )
