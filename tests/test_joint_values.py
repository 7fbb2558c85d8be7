"""robot.yaml's joint values (home and named configurations) for joints of every kind: a
number for a one-dof joint, the Pinocchio coordinates for the others; checked against
Pinocchio's own coordinates of the same placement."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from rsrkit.core.io.loader import set_joint_value
from rsrkit.core.io.sidecar import parse_sidecar
from rsrkit.errors import ModelFormatError


def _model() -> pin.Model:
    """A free flyer, a spherical joint, a continuous joint and a revolute joint in a chain."""
    model = pin.Model()
    parent = 0
    for name, joint in (
        ("base", pin.JointModelFreeFlyer()),
        ("ball", pin.JointModelSpherical()),
        ("wheel", pin.JointModelRUBZ()),
        ("hinge", pin.JointModelRY()),
    ):
        parent = model.addJoint(parent, joint, pin.SE3.Identity(), name)
    return model


def test_each_kind_of_joint_takes_its_value():
    model = _model()
    q = pin.neutral(model)
    angle = 2.5
    rotation = pin.Quaternion(pin.utils.rpyToMatrix(0.1, -0.4, 0.7))
    xyzw = tuple(rotation.coeffs())
    set_joint_value(model, q, "base", (0.1, -0.2, 0.3, *xyzw), "robot.yaml", "home joint")
    set_joint_value(model, q, "ball", xyzw, "robot.yaml", "home joint")
    set_joint_value(model, q, "wheel", angle, "robot.yaml", "home joint")
    set_joint_value(model, q, "hinge", -0.3, "robot.yaml", "home joint")
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    assert np.allclose(data.oMi[1].translation, [0.1, -0.2, 0.3], atol=1e-15)
    assert np.allclose(data.oMi[1].rotation, rotation.matrix(), atol=1e-15)
    assert np.allclose(data.liMi[2].rotation, rotation.matrix(), atol=1e-15)
    assert np.allclose(data.liMi[3].rotation, pin.utils.rotate("z", angle), atol=1e-15)
    assert np.allclose(data.liMi[4].rotation, pin.utils.rotate("y", -0.3), atol=1e-15)


def test_a_quaternion_rounded_to_the_written_grid_is_normalised():
    model = _model()
    q = pin.neutral(model)
    xyzw = np.round(pin.Quaternion(pin.utils.rpyToMatrix(0.3, 0.2, 0.1)).coeffs(), 12)
    set_joint_value(model, q, "ball", tuple(xyzw), "robot.yaml", "home joint")
    assert math.isclose(np.linalg.norm(q[7:11]), 1.0, abs_tol=1e-15)
    assert np.abs(q[7:11] - xyzw).max() < 1e-12


@pytest.mark.parametrize(
    "name, value, message",
    [
        (
            "ball",
            (0.0, 0.0, 1.0),
            "'ball' is a JointModelSpherical joint of 4 coordinates; it was given 3",
        ),
        ("ball", (0.0, 0.0, 0.5, 0.5), "'ball' = \\[0.0, 0.0, 0.5, 0.5\\] is not a valid"),
        ("ball", 0.3, "'ball' is a JointModelSpherical joint of 4 coordinates; give them"),
        ("moon", 0.3, "'moon' is not a joint of the model; joints: base, ball"),
    ],
)
def test_a_value_that_does_not_fit_its_joint_is_refused_naming_it(name, value, message):
    with pytest.raises(ModelFormatError, match=message):
        set_joint_value(_model(), pin.neutral(_model()), name, value, "robot.yaml", "home joint")


def test_the_sidecar_reads_and_writes_lists_on_the_grid():
    text = (
        "closed_loop: []\ntype: []\nname_mot: []\n"
        "rsrkit:\n  home:\n    hinge: 0.25\n    ball: [0, 0, 0.6, 0.8]\n"
    )
    sidecar = parse_sidecar(text, "robot.yaml")
    assert sidecar.home == {"hinge": 0.25, "ball": (0.0, 0.0, 0.6, 0.8)}
    again = parse_sidecar(sidecar.to_yaml(), "robot.yaml")
    assert again.home == sidecar.home
    with pytest.raises(ModelFormatError, match=r"rsrkit.home\['ball'\] = .* is not a finite"):
        parse_sidecar(text.replace("0.6, 0.8]", "0.6, .nan]"), "robot.yaml")


def test_a_sidecar_s_own_settings_round_trip_and_are_checked():
    """rsrkit.tolerance and rsrkit.singular_rcond: read, written back the same, and held
    to the ranges the loader's arguments have, the key named."""
    text = "closed_loop: []\ntype: []\nname_mot: []\nrsrkit:\n  tolerance: 1.0e-08\n"
    text += "  singular_rcond: 1.0e-08\n"
    sidecar = parse_sidecar(text, "robot.yaml")
    assert (sidecar.tolerance, sidecar.singular_rcond) == (1e-8, 1e-8)
    assert parse_sidecar(sidecar.to_yaml(), "robot.yaml") == sidecar
    assert sidecar.to_yaml() == parse_sidecar(sidecar.to_yaml(), "robot.yaml").to_yaml()
    for bad, key in (
        ("tolerance: 1.0e-08", "tolerance: 0.5"),
        ("singular_rcond: 1.0e-08", "singular_rcond: x"),
    ):
        with pytest.raises(ModelFormatError, match=rf"robot.yaml: rsrkit.{key.split(':')[0]}: "):
            parse_sidecar(text.replace(bad, key), "robot.yaml")
    plain = parse_sidecar("closed_loop: []\ntype: []\nname_mot: []\n", "robot.yaml")
    assert plain.tolerance is None and plain.singular_rcond is None
    assert plain.respect_limits is None and "rsrkit" not in plain.to_yaml()
    lifted = parse_sidecar(text + "  respect_limits: false\n", "robot.yaml")
    assert lifted.respect_limits is False
    assert parse_sidecar(lifted.to_yaml(), "robot.yaml") == lifted
    with pytest.raises(ModelFormatError, match=r"rsrkit.respect_limits must be true or false"):
        parse_sidecar(text + "  respect_limits: 0\n", "robot.yaml")
