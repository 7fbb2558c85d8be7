"""Screw axes from twists and wrenches, checked against axes transported with SE3."""

from __future__ import annotations

import json
import math

import numpy as np
import pinocchio as pin
import pytest

from rsrkit.core.analysis.screw_axes import ScrewAxis
from rsrkit.core.io.screw_file import read_screw_axes
from rsrkit.errors import ParameterError


def _placement(seed: int) -> pin.SE3:
    rng = np.random.default_rng(seed)
    return pin.SE3(pin.exp3(rng.normal(size=3)), rng.normal(size=3) * 0.1)


def _on_line(point, origin, direction) -> bool:
    offset = np.asarray(point) - origin
    return np.linalg.norm(offset - (offset @ direction) * direction) < 1e-12


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("pitch", [0.0, 0.02, -0.05])
def test_twist_axis_is_the_transported_z_axis(seed, pitch):
    # A screw about z through the origin, moved by M: its axis is M's z axis.
    M = _placement(seed)
    twist = M.act(pin.Motion(np.array([0.0, 0.0, pitch]), np.array([0.0, 0.0, 1.0])))
    axis = ScrewAxis.from_motion(twist)
    np.testing.assert_allclose(axis.direction, M.rotation[:, 2], atol=1e-12)
    assert axis.pitch == pytest.approx(pitch, abs=1e-12)
    assert _on_line(axis.point, M.translation, M.rotation[:, 2])
    assert abs(axis.point @ axis.direction) < 1e-12  # the point nearest the origin
    assert axis.kind == "twist"


@pytest.mark.parametrize("seed", range(4))
def test_wrench_axis_is_the_line_of_the_force(seed):
    # A pure force along z applied at the origin of M: its line is M's z axis.
    M = _placement(seed)
    wrench = M.act(pin.Force(np.array([0.0, 0.0, 2.5]), np.zeros(3)))
    axis = ScrewAxis.from_force(wrench)
    np.testing.assert_allclose(axis.direction, M.rotation[:, 2], atol=1e-12)
    assert axis.pitch == pytest.approx(0.0, abs=1e-12)
    assert _on_line(axis.point, M.translation, M.rotation[:, 2])
    assert axis.kind == "wrench"


def test_translations_and_couples_have_infinite_pitch():
    axis = ScrewAxis.from_motion(pin.Motion(np.array([0.0, 3.0, 4.0]), np.zeros(3)))
    assert axis.infinite_pitch and axis.pitch == math.inf
    np.testing.assert_allclose(axis.direction, [0.0, 0.6, 0.8])
    couple = ScrewAxis.from_force(pin.Force(np.zeros(3), np.array([0.0, 0.0, -2.0])))
    assert couple.infinite_pitch
    np.testing.assert_allclose(couple.direction, [0.0, 0.0, -1.0])
    with pytest.raises(ParameterError, match="zero twist has no axis"):
        ScrewAxis.from_motion(pin.Motion.Zero())


def test_bad_axes_are_refused_with_the_valid_values():
    with pytest.raises(ParameterError, match="kind must be one of twist, wrench"):
        ScrewAxis([0, 0, 0], [1, 0, 0], "force")
    with pytest.raises(ParameterError, match="non-zero"):
        ScrewAxis([0, 0, 0], [0, 0, 0])
    with pytest.raises(ParameterError, match=r"point \(x, y, z\) must have 3 entries"):
        ScrewAxis([0, 0], [1, 0, 0])
    with pytest.raises(ParameterError, match="pitch must be a number"):
        ScrewAxis([0, 0, 0], [1, 0, 0], pitch="steep")


def test_axes_are_read_from_yaml_and_json(tmp_path):
    yaml_file = tmp_path / "axes.yaml"
    yaml_file.write_text(
        "- {point: [0, 0, 0.05], direction: [2, 0, 0], kind: twist}\n"
        "- {point: [0.01, 0, 0], direction: [0, 0, 1], kind: wrench, pitch: .inf, name: couple}\n"
    )
    axes = read_screw_axes(yaml_file)
    np.testing.assert_allclose(axes[0].direction, [1.0, 0.0, 0.0])
    assert axes[1].infinite_pitch and axes[1].name == "couple"
    json_file = tmp_path / "axes.json"
    json_file.write_text(json.dumps([{"point": [0, 0, 0], "direction": [0, 1, 0], "pitch": 0.1}]))
    assert read_screw_axes(json_file)[0].pitch == 0.1
    bad = tmp_path / "bad.yaml"
    bad.write_text("- {point: [0, 0, 0], dir: [1, 0, 0]}\n")
    with pytest.raises(ParameterError, match=r"entry 0 has unknown keys \['dir'\]"):
        read_screw_axes(bad)
    with pytest.raises(ParameterError, match="cannot read the screw file: No such file"):
        read_screw_axes(tmp_path / "missing.yaml")
