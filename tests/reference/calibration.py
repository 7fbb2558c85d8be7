"""Independent reference for calibration: a perturbed robot and its simulated measurements.

Shares no code with rsrkit (numpy, scipy, pinocchio, the standard library and
:mod:`tests.reference.closure`, which shares none either). It

* perturbs a robot the way a workshop would, by editing the URDF text: a joint's
  ``<origin>`` moved along the parent link's axes (``xyz`` + d), turned about its own
  axes (R(rpy) exp(w)), or a motor's zero shifted (R(rpy) exp(offset axis), ``axis`` the
  joint's ``<axis>``): :func:`perturb_urdf`;
* closes that robot's loops with the motors held at the readings
  (``tests.reference.closure.close_loops``: ``pin.buildModelFromUrdf`` and
  ``scipy.optimize.least_squares`` on the loop residuals), pose to pose from a start on
  the wanted branch, and returns the frame's origin with Gaussian noise, seeded:
  :func:`simulate`;
* writes the measurement CSV of docs/calibration.md with the csv module:
  :func:`write_csv`.

Input: the URDF text and the sidecar text (``robot.yaml``); they are written to a
temporary folder for the closure reference to read.
"""

from __future__ import annotations

import csv
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin

from .closure import close_loops, load_reference, set_motors

__all__ = ["Perturbation", "Simulated", "perturb_urdf", "simulate", "write_csv"]


@dataclass(frozen=True)
class Perturbation:
    """Changes of one URDF joint's origin.

    Attributes:
        joint: the URDF joint's name.
        translation: (3,) added to ``xyz`` [m, parent link's axes].
        rotation: (3,) rotation vector w: R <- R exp(w) [rad, the joint's own axes].
        offset: motor zero offset: R <- R exp(offset axis) [rad].
    """

    joint: str
    translation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    offset: float = 0.0


def _numbers(text: str | None, count: int) -> np.ndarray:
    if not text:
        return np.zeros(count)
    values = np.array([float(v) for v in text.split()])
    assert values.shape == (count,), text
    return values


def _rpy_matrix(rpy: np.ndarray) -> np.ndarray:
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _matrix_rpy(m: np.ndarray) -> np.ndarray:
    pitch = np.arctan2(-m[2, 0], np.hypot(m[0, 0], m[1, 0]))
    roll = np.arctan2(m[2, 1], m[2, 2])
    yaw = np.arctan2(m[1, 0], m[0, 0])
    return np.array([roll, pitch, yaw])


def _rotation(w: np.ndarray) -> np.ndarray:
    angle = float(np.linalg.norm(w))
    if angle == 0.0:
        return np.eye(3)
    k = np.array(w) / angle
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx


def perturb_urdf(urdf_xml: str, perturbations: list[Perturbation]) -> str:
    """The URDF text with each perturbation applied to its joint's ``<origin>``."""
    root = ET.fromstring(urdf_xml)
    joints = {j.get("name"): j for j in root.iter("joint")}
    for p in perturbations:
        joint = joints[p.joint]
        origin = joint.find("origin")
        if origin is None:
            origin = ET.SubElement(joint, "origin")
        xyz = _numbers(origin.get("xyz"), 3) + np.array(p.translation)
        rot = _rpy_matrix(_numbers(origin.get("rpy"), 3)) @ _rotation(np.array(p.rotation))
        if p.offset:
            axis_element = joint.find("axis")
            axis = _numbers(None if axis_element is None else axis_element.get("xyz"), 3)
            if not axis.any():
                axis = np.array([1.0, 0.0, 0.0])  # URDF's default axis
            rot = rot @ _rotation(p.offset * axis / np.linalg.norm(axis))
        origin.set("xyz", " ".join(repr(float(v)) for v in xyz))
        origin.set("rpy", " ".join(repr(float(v)) for v in _matrix_rpy(rot)))
    return ET.tostring(root, encoding="unicode")


@dataclass
class Simulated:
    """Simulated measurements: readings (n, motors) [rad], points (n, 3) [m, world]
    with noise, exact (n, 3) without, the reference configurations (n, nq), and the
    frame's rotation vectors (n, 3) [rad, world] with noise (``rotation_noise``)."""

    motors: list[str]
    readings: np.ndarray
    points: np.ndarray
    exact: np.ndarray
    q: np.ndarray = field(repr=False)
    rotations: np.ndarray | None = None


def simulate(
    urdf_xml: str,
    sidecar_yaml: str,
    readings: np.ndarray,
    frame: str,
    start: np.ndarray,
    noise: float,
    seed: int,
    rotation_noise: float = 0.0,
) -> Simulated:
    """The frame's origin at each motor reading of the robot ``urdf_xml`` + ``sidecar_yaml``
    (loops closed by the closure reference, pose to pose from ``start``, a configuration
    near the wanted branch), plus N(0, noise^2) per coordinate [m] (``seed``)."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "robot.urdf").write_text(urdf_xml, encoding="utf-8")
        (folder / "robot.yaml").write_text(sidecar_yaml, encoding="utf-8")
        ref = load_reference(folder)
    fid = ref.model.getFrameId(frame)
    q = np.array(start, dtype=float)
    points, configurations, rotations = [], [], []
    for motors in readings:
        closure = close_loops(ref, motors, q0=set_motors(ref, q, motors), tol=1e-11)
        assert closure.success, f"the reference does not close at {motors}: {closure.residual}"
        q = closure.q
        pin.framesForwardKinematics(ref.model, ref.data, q)
        points.append(ref.data.oMf[fid].translation.copy())
        rotations.append(ref.data.oMf[fid].rotation.copy())
        configurations.append(q.copy())
    exact = np.array(points)
    rng = np.random.default_rng(seed)
    noisy = exact + rng.normal(0.0, noise, exact.shape)
    turned = [pin.log3(r @ _rotation(rng.normal(0.0, rotation_noise, 3))) for r in rotations]
    readings = np.array(readings, dtype=float)
    return Simulated(
        list(ref.motors), readings, noisy, exact, np.array(configurations), np.array(turned)
    )


def write_csv(path: Path, sim: Simulated, sigma: float | None = None, pose: bool = False) -> Path:
    """The measurement CSV: motor columns, x, y, z (``pose``: and rx, ry, rz), and
    sx, sy, sz = ``sigma``."""
    with open(path, "w", newline="", encoding="utf-8") as stream:
        out = csv.writer(stream)
        header = sim.motors + ["x", "y", "z"] + (["rx", "ry", "rz"] if pose else [])
        out.writerow(header + (["sx", "sy", "sz"] if sigma else []))
        for k, (reading, point) in enumerate(zip(sim.readings, sim.points, strict=True)):
            row = [repr(float(v)) for v in reading] + [repr(float(v)) for v in point]
            if pose:
                assert sim.rotations is not None
                row += [repr(float(v)) for v in sim.rotations[k]]
            out.writerow(row + ([repr(sigma)] * 3 if sigma else []))
    return path
