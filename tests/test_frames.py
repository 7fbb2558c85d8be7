"""The one frame-naming rule (rsrkit.core.frames.frame_id) against Pinocchio's own lookup."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from rsrkit.core.frames import frame_id
from rsrkit.errors import ParameterError, UnknownNameError


def _model_with(name: str, placement: pin.SE3) -> tuple[pin.Model, int, int]:
    """Pinocchio's sample manipulator with a FIXED_JOINT frame and a BODY frame both named
    ``name`` on its last joint: the first at identity, the second at ``placement``."""
    model = pin.buildSampleModelManipulator()
    joint = model.njoints - 1
    parent = model.getFrameId(model.names[joint], pin.FrameType.JOINT)
    fixed = model.addFrame(pin.Frame(name, joint, parent, pin.SE3.Identity(), pin.FIXED_JOINT))
    body = model.addFrame(pin.Frame(name, joint, fixed, placement, pin.BODY))
    return model, fixed, body


def test_a_unique_name_is_pinocchios_own_answer():
    model = pin.buildSampleModelManipulator()
    for frame in model.frames:
        if sum(f.name == frame.name for f in model.frames) == 1:
            assert frame_id(model, frame.name) == model.getFrameId(frame.name)


def test_coincident_frames_of_one_name_give_the_body_frame():
    model, _, body = _model_with("tool", pin.SE3.Identity())
    with pytest.raises(ValueError):  # the premise: Pinocchio's lookup cannot choose
        model.getFrameId("tool")
    assert frame_id(model, "tool") == body
    assert model.frames[body].type == pin.FrameType.BODY


def test_frames_of_one_name_at_different_places_are_refused():
    offset = pin.SE3(np.eye(3), np.array([0.0, 0.0, 1e-6]))
    model, _, _ = _model_with("tool", offset)
    with pytest.raises(ParameterError, match=r"2 frames named 'tool' .* at different places"):
        frame_id(model, "tool", "arm")


def test_an_unknown_name_is_refused_with_the_names_there_are():
    model = pin.buildSampleModelManipulator()
    with pytest.raises(UnknownNameError, match="arm has no frame 'moon'; frames: "):
        frame_id(model, "moon", "arm")
    with pytest.raises(UnknownNameError, match="has no frame"):
        frame_id(model, 3, "arm")  # type: ignore[arg-type]
