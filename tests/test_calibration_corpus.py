"""Calibration of robots we did not write: the issue's acceptance on the corpus.

Each robot is perturbed like a manufactured one by editing its URDF text (motor zeros
and joint origins, tests/reference/calibration.py), measured at seeded motor readings
by the independent closure reference with 10 um of Gaussian noise, then calibrated by
rsrkit from the nominal model. The identified values lie within 3 standard errors of
the truth, and the RMS residual after is within 1.2x the noise.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.calibration.identify import calibrate
from rsrkit.core.calibration.measurements import read_measurements
from rsrkit.core.calibration.output import write_calibrated
from rsrkit.core.calibration.parameters import ParameterSet, joint_placements, motor_offsets
from rsrkit.core.solve.forward import forward_kinematics
from rsrkit.core.solve.options import FKOptions

from .reference.calibration import Perturbation, perturb_urdf, simulate, write_csv
from .robot_corpus import ROBOTS_DIR

NOISE = 1e-5  # 10 um
AXES = ("x", "y", "z", "rx", "ry", "rz")

#: robot -> (joints with their calibrated axes, motor spread [rad], poses)
CASES = {
    "5bar_linkage_iso3d": ({"free2": AXES[:5]}, 0.3, 16),
    "cassie_like": ({"free_knee": ("x", "rx", "ry"), "motor_knee": ("x", "rx", "ry")}, 0.2, 12),
    # its three 6d loops are overconstrained: a moved joint origin would not assemble; at
    # 0.1 rad its path crosses a singularity between poses 3 and 4 (the passive block's
    # reciprocal condition falls through 0), where forward kinematics rightly stops
    "robot_delta": ({}, 0.05, 10),
}


def _parameters(mech, joints: dict[str, tuple[str, ...]]) -> ParameterSet:
    if not joints:
        return motor_offsets(mech)
    chosen = tuple(
        p
        for p in joint_placements(mech, list(joints)).parameters
        if p.name.split(".")[-1] in joints[p.name.rsplit(".", 1)[0]]
    )
    return motor_offsets(mech) + ParameterSet(chosen)


def _joint_origin_is_placement(mech, joint: str) -> None:
    """The URDF origin of ``joint`` is its Pinocchio placement (no fixed joint between it
    and its parent joint), so xyz + d is the parameter translation d."""
    model = mech.model
    parent = model.parents[model.getJointId(joint)]
    bodies = [f for f in model.frames if f.type == pin.FrameType.BODY and f.parentJoint == parent]
    assert any(f.placement.isIdentity() for f in bodies) or parent == 0


def _path(mech, spread: float, poses: int, rng) -> np.ndarray:
    """Motor readings along a closed Lissajous path about home (amplitude ``spread``
    [rad]): consecutive poses are near, so that both the reference and rsrkit follow the
    home's branch of the closure from pose to pose."""
    home = mech.motor_values(mech.q0)
    t = np.arange(poses)[:, None] / poses
    freq = rng.integers(1, 3, home.size)
    phase = rng.uniform(0.0, 2 * np.pi, home.size)
    lower, upper = mech.motor_bounds
    return np.clip(home + spread * np.sin(2 * np.pi * freq * t + phase), lower, upper)


@pytest.mark.parametrize("name", sorted(CASES))
def test_calibration_recovers_a_perturbed_corpus_robot(name, tmp_path):
    joints, spread, poses = CASES[name]
    mech = rsrkit.load(ROBOTS_DIR / name)
    for joint in joints:
        _joint_origin_is_placement(mech, joint)
    _recovers(name, joints, spread, poses, tmp_path)


def test_fixed_joint_origins_are_recovered(tmp_path):
    """Fixed URDF joints are frames in Pinocchio: the five-bar's measured frame
    ``effector`` hangs from ``effector_frame``, one side of its loop from
    ``closedloop3D_1B_frame``; their origins (xyz + d in the parent link's axes, as the
    reference edits them) come back within 3 standard errors."""
    joints = {"effector_frame": AXES[:3], "closedloop3D_1B_frame": ("y",)}
    mech = rsrkit.load(ROBOTS_DIR / "5bar_linkage_iso3d")
    assert all(not mech.model.existJointName(j) for j in joints)  # frames, not joints
    result = _recovers("5bar_linkage_iso3d", joints, 0.3, 16, tmp_path)
    assert set(result.names) >= {"effector_frame.z", "closedloop3D_1B_frame.y"}
    # the written folder carries the moved fixed-joint origins: it loads as the calibrated model
    written = rsrkit.load(write_calibrated(result, tmp_path / "calibrated"))
    for frame in ("effector", "closedloop3D_1B"):
        got = written.model.frames[written.model.getFrameId(frame)].placement
        want = result.calibrated.model.frames[result.calibrated.model.getFrameId(frame)].placement
        assert np.abs(got.homogeneous - want.homogeneous).max() < 1e-11
        nominal = mech.model.frames[mech.model.getFrameId(frame)].placement
        assert np.abs(got.translation - nominal.translation).max() > 1e-5


def _recovers(name, joints, spread, poses, tmp_path):
    """Perturb robot ``name`` (its motors' zeros, the axes ``joints`` of those joints),
    measure it with the reference, calibrate and check the truth and the residual."""
    folder = ROBOTS_DIR / name
    mech = rsrkit.load(folder)
    rng = np.random.default_rng(7)
    truth: dict[str, float] = {}
    perturbations = []
    for motor in mech.actuation.motors:
        offset = float(rng.choice([-1.0, 1.0]) * rng.uniform(0.005, 0.015))
        perturbations.append(Perturbation(motor, offset=offset))
        truth[f"{motor}.offset"] = offset
    for joint, axes in joints.items():
        move = rng.normal(0.0, 5e-4, 3) * [a in axes for a in AXES[:3]]
        turn = rng.normal(0.0, 5e-3, 3) * [a in axes for a in AXES[3:]]
        # turns about x, then y, then z (the parameters' order), as one rotation vector
        w = pin.log3(
            pin.exp3(turn * [1, 0, 0]) @ pin.exp3(turn * [0, 1, 0]) @ pin.exp3(turn * [0, 0, 1])
        )
        perturbations.append(Perturbation(joint, tuple(move), tuple(w)))
        truth.update({f"{joint}.{a}": float(v) for a, v in zip(AXES, [*move, *turn], strict=True)})
    readings = _path(mech, spread, poses, rng)
    frame = mech.end_effectors[0]
    urdf = (folder / "robot.urdf").read_text(encoding="utf-8")
    sidecar = (folder / "robot.yaml").read_text(encoding="utf-8")
    sim = simulate(perturb_urdf(urdf, perturbations), sidecar, readings, frame, mech.q0, NOISE, 3)
    data = read_measurements(write_csv(tmp_path / "data.csv", sim), mech)
    parameters = _parameters(mech, joints)

    result = calibrate(mech, data, parameters)

    expected = np.array([truth[n] for n in result.names])
    z = (result.values - expected) / result.standard_errors
    shown = {n: round(float(v), 2) for n, v in zip(result.names, z, strict=True)}
    assert np.all(np.abs(z) < 3.0), shown
    assert result.rms_after < 1.2 * NOISE
    assert result.rms_before > 10 * NOISE  # the perturbation was visible
    assert not result.unidentifiable
    # the calibrated model is the perturbed one: it reproduces the noiseless points
    start, after = result.calibrated.q0, []
    for reading in readings:
        start = forward_kinematics(result.calibrated, reading, FKOptions(q0=start, frames=(frame,)))
        after.append(start.frames[frame].translation)
    assert np.abs(np.array(after) - sim.exact).max() < 5 * NOISE
    return result


def test_a_parameter_the_measured_frame_does_not_see_is_named(tmp_path):
    """drake_four_bar's frame A is the origin of the motor's own body: the motor's zero
    offset turns it in place, so no position measurement of A can see the offset."""
    mech = rsrkit.load(ROBOTS_DIR / "drake_four_bar")
    home = mech.motor_values(mech.q0)
    readings = home + np.linspace(-0.3, 0.3, 8)[:, None]
    urdf = (ROBOTS_DIR / "drake_four_bar" / "robot.urdf").read_text(encoding="utf-8")
    sidecar = (ROBOTS_DIR / "drake_four_bar" / "robot.yaml").read_text(encoding="utf-8")
    sim = simulate(urdf, sidecar, readings, "A", mech.q0, NOISE, 1)
    data = read_measurements(write_csv(tmp_path / "data.csv", sim), mech, frame="A")
    with pytest.raises(rsrkit.UnidentifiableError) as caught:
        calibrate(mech, data, motor_offsets(mech))
    assert caught.value.groups == (("joint_WA.offset",),)
    assert "joint_WA.offset" in str(caught.value)


def test_placements_of_a_joint_deep_in_a_loop_are_named_together(tmp_path):
    """5bar_linkage_iso3d's freeortho sits between the loop's two branches: a shift
    along its axis and its parent's are taken up by the passive joints, so the
    measurements cannot tell four of its placement coordinates apart."""
    name = "5bar_linkage_iso3d"
    mech = rsrkit.load(ROBOTS_DIR / name)
    home = mech.motor_values(mech.q0)
    rng = np.random.default_rng(2)
    readings = home + rng.uniform(-0.3, 0.3, (12, 2))
    text = Path(ROBOTS_DIR / name / "robot.urdf").read_text(encoding="utf-8")
    sidecar = (ROBOTS_DIR / name / "robot.yaml").read_text(encoding="utf-8")
    sim = simulate(text, sidecar, readings, "effector", mech.q0, NOISE, 1)
    data = read_measurements(write_csv(tmp_path / "data.csv", sim), mech)
    with pytest.raises(rsrkit.UnidentifiableError) as caught:
        calibrate(mech, data, joint_placements(mech, ["freeortho"]))
    assert caught.value.groups == (
        ("freeortho.x", "freeortho.y", "freeortho.z", "freeortho.rx"),
        ("freeortho.rz",),  # about its own axis: the joint's angle absorbs it
    )
