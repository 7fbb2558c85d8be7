"""The 3-RSR calibration parameters move the URDF joints as the generator does.

Claim: regenerating a stack with one dimension changed by h moves every joint placement
by h times that parameter's directions (exactly for the translations, to first order
otherwise), and leaves every other joint where it was, except the platforms' floating
joints (their origin is the home pose, absorbed by the free joint's configuration). The
per-leg parameters have no generator dimension of their own: they are checked against
the anchor geometry the generator places each leg with, and their sum over a layer's
legs is the design parameter.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.calibration.parameters import parameter_set
from rsrkit.rsr.calibration import (
    CALIBRATION_SETS,
    calibration_parameters,
    design_parameters,
    leg_parameters,
)
from rsrkit.rsr.generator import build_robot
from rsrkit.rsr.layout import anchor_placement
from rsrkit.rsr.parameters import PAPER, StackDesign

H = 1e-6


def _placements(design: StackDesign) -> dict[str, pin.SE3]:
    robot, _ = build_robot(design)
    return {j.name: pin.SE3(np.asarray(j.origin)) for j in robot.joints if j.type != "floating"}


def _moved(placements, parameters, steps: dict[str, float]) -> dict[str, pin.SE3]:
    """The placements with every named parameter's directions applied by its step."""
    out = dict(placements)
    for p in parameters.parameters:
        a = steps.get(p.name, 0.0)
        for d in p.directions if a else ():
            motion = pin.exp6(pin.Motion(a * np.asarray(d.twist)))
            M = out[d.joint]
            out[d.joint] = motion * M if d.frame == "parent" else M * motion
    return out


def _gap(a: dict[str, pin.SE3], b: dict[str, pin.SE3]) -> float:
    assert a.keys() == b.keys()
    return max(float(np.abs((a[k].inverse() * b[k]).homogeneous - np.eye(4)).max()) for k in a)


@pytest.mark.parametrize(
    ("layers", "changes", "steps"),
    [
        (1, {"base_radius": H}, {"l1_base_radius": H}),
        (1, {"platform_radius": PAPER.base_radius + H}, {"l1_platform_radius": H}),
        (1, {"link_length": H}, {"l1_link_length": H}),
        (2, {"link_length": H}, {"l1_link_length": H, "l2_link_length": H}),
        # a stack needs equal radii: the middle platform carries layer 1's platform
        # revolutes and layer 2's input revolutes
        (
            2,
            {"base_radius": H, "platform_radius": PAPER.base_radius + H},
            {
                n: H
                for n in (
                    "l1_base_radius",
                    "l1_platform_radius",
                    "l2_base_radius",
                    "l2_platform_radius",
                )
            },
        ),
    ],
)
def test_design_directions_are_what_the_generator_does(layers, changes, steps):
    before = StackDesign(PAPER, layers=layers)
    values = {
        k: (v if k == "platform_radius" else getattr(PAPER, k) + v) for k, v in changes.items()
    }
    after = StackDesign(PAPER.with_(**values), layers=layers)
    predicted = _moved(_placements(before), design_parameters(before, links=True), steps)
    # pure translations (radii along u_i, knees along -x): exact up to rounding
    assert _gap(predicted, _placements(after)) < 1e-15
    # and the step is seen: without it the placements differ by h
    assert _gap(_placements(before), _placements(after)) > 0.5 * H


@pytest.mark.parametrize("layers", [1, 2])
def test_a_design_parameter_is_the_sum_of_its_legs(layers):
    design = StackDesign(PAPER, layers=layers)
    placements = _placements(design)
    for n in range(1, layers + 1):
        for dim, leg_dims in (
            ("base_radius", ("base_radius",)),
            ("platform_radius", ("platform_radius",)),
            ("link_length", ("lower_link", "upper_link")),
        ):
            legs = {f"l{n}_leg{i}_{d}": H for i in (1, 2, 3) for d in leg_dims}
            a = _moved(placements, design_parameters(design, links=True), {f"l{n}_{dim}": H})
            b = _moved(placements, leg_parameters(design, links=True), legs)
            assert _gap(a, b) < 1e-15


def test_leg_radii_and_angle_are_the_anchor_moved():
    """A leg at radius R + h, or at azimuth a_i + h, is where the generator's anchor
    geometry would put it: position r (cos a, sin a, 0), y axis the tangent."""
    design = StackDesign(PAPER, layers=2)
    placements = _placements(design)
    legs = leg_parameters(design)
    R = PAPER.base_radius
    for i in range(3):
        name = f"l2_leg{i + 1}_"
        moved = _moved(placements, legs, {name + "base_radius": H, name + "platform_radius": H})
        expected = anchor_placement(i, R + H)
        for joint in (f"l2_input_{i + 1}", f"l2_passive_{i + 1}"):
            assert np.allclose(moved[joint].homogeneous, expected.homogeneous, rtol=0, atol=1e-16)
        moved = _moved(placements, legs, {name + "base_angle": H})
        a = 2.0 * math.pi * i / 3.0 + H
        c, s = math.cos(a), math.sin(a)
        frame = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        expected = pin.SE3(frame, R * frame[:, 0])
        got = moved[f"l2_input_{i + 1}"]
        assert np.allclose(got.homogeneous, expected.homogeneous, rtol=0, atol=1e-15)
        assert _gap({"x": got}, {"x": placements[f"l2_input_{i + 1}"]}) > 0.5 * H * R


def test_zero_offset_is_the_input_angle_shifted():
    """The input revolute's placement turned by h about its axis (y) at angle q is the
    unturned one at q + h: a zero offset, for a motor and for a coupled input alike."""
    design = StackDesign(PAPER, layers=2)
    placements = _placements(design)
    legs = leg_parameters(design)
    q = 0.7
    for n in (1, 2):
        for i in (1, 2, 3):
            joint = f"l{n}_input_{i}"
            moved = _moved(placements, legs, {f"l{n}_leg{i}_zero": H})
            turned = moved[joint] * pin.exp6(pin.Motion(np.array([0, 0, 0, 0, q, 0.0])))
            shifted = placements[joint] * pin.exp6(pin.Motion(np.array([0, 0, 0, 0, q + H, 0])))
            assert np.allclose(turned.homogeneous, shifted.homogeneous, rtol=0, atol=1e-15)
            others = {k: v for k, v in moved.items() if k != joint}
            assert all(
                np.array_equal(v.homogeneous, placements[k].homogeneous) for k, v in others.items()
            )


def test_sets_name_every_leg_once():
    design = StackDesign(PAPER, layers=2)
    assert CALIBRATION_SETS == ("design", "legs")
    names = [p.name for p in calibration_parameters(design, "legs", links=True).parameters]
    assert len(names) == len(set(names)) == 2 * 3 * 6
    names = [p.name for p in calibration_parameters(design, "design", links=True).parameters]
    assert names == [
        f"l{n}_{d}" for n in (1, 2) for d in ("base_radius", "link_length", "platform_radius")
    ]
    # every direction names a joint of the generated URDF
    joints = set(_placements(design))
    for set_name in CALIBRATION_SETS:
        for p in calibration_parameters(design, set_name, links=True).parameters:
            assert {d.joint for d in p.directions} <= joints
    # the family hands these sets, links included, to the core, and every direction
    # moves a joint or a fixed joint (a knee frame) of the loaded model
    mech = rsrkit.build(PAPER, layers=2)
    for set_name in CALIBRATION_SETS:
        params = parameter_set(mech, set_name)
        assert params.names == calibration_parameters(design, set_name, links=True).names
        assert sum("link" in n for n in params.names) == (12 if set_name == "legs" else 2)
        params.check(mech.model)


def test_an_unknown_set_is_named():
    from rsrkit.errors import UnknownNameError

    with pytest.raises(
        UnknownNameError, match=r"unknown 3-RSR parameter set 'motors'.*design, legs"
    ):
        calibration_parameters(StackDesign(PAPER), "motors")


def test_applied_leg_deviations_are_the_independent_geometry():
    """rsrkit's model with per-leg deviations applied (the core's ``apply``, in the order
    of the set) closes where the independent per-leg reference does: the directions and
    their order are the natural geometry (a leg at radius R + dr and azimuth a_i + da, its
    zero turned, its platform revolute at R_p + dr_p), coupled inputs included."""
    from rsrkit.core.calibration.parameters import apply
    from rsrkit.core.solve.forward import forward_kinematics
    from rsrkit.core.solve.options import FKOptions

    from .rsr_calibration_reference import TrueStack

    mech = rsrkit.build(PAPER, layers=2)
    params = leg_parameters(mech.design)  # the link lengths moved as fixed-joint frames
    rng = np.random.default_rng(7)
    values = {
        p.name: rng.normal(0.0, 5e-4 if p.unit == "m" else math.radians(0.3))
        for p in params.parameters
    }
    cl = apply(mech, params, np.array([values[n] for n in params.names]))
    truth = TrueStack.nominal(PAPER.base_radius, PAPER.link_length, 2).perturbed(values)
    start = cl.q0
    for motors in (np.full(3, PAPER.home_input), np.array([0.9, 0.7, 0.8])):
        sol = forward_kinematics(cl, motors, FKOptions(q0=start, mode="any", tol=1e-13))
        start = sol.q
        platforms = truth.platform_poses(motors)
        for name, (R, p) in zip(("l1_platform", "l2_platform"), platforms, strict=True):
            top = _frame(cl, sol.q, name)
            assert np.abs(top.translation - p).max() < 1e-12
            assert np.abs(top.rotation - R).max() < 1e-11


def _frame(cl, q, name: str) -> pin.SE3:
    data = cl.model.createData()
    pin.framesForwardKinematics(cl.model, data, q)
    return data.oMf[cl.model.getFrameId(name)]
