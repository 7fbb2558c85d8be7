"""The one rule by which rsrkit finds a frame of a Pinocchio model by its name.

Pinocchio's ``getFrameId(name)`` raises as soon as two frames share a name, which URDF
allows and conversions produce (a joint and its child link named alike, a fixed joint and
its link): those are one place under two kinds of frame, and rsrkit takes the BODY one.
Frames of one name at different places are refused.
"""

from __future__ import annotations

import pinocchio as pin

from .._validate import brief
from ..errors import ParameterError, UnknownNameError

__all__ = ["frame_id"]


def frame_id(model: pin.Model, name: str, owner: str = "the model") -> int:
    """The id of the frame named ``name``, by the one naming rule of rsrkit: the only frame
    of that name; when several share it and all sit at one place on one joint (a URDF
    joint and its child link, a fixed joint and its link: one frame under two kinds), the
    BODY one. Pinocchio's ``getFrameId(name)`` raises for any shared name.

    Raises UnknownNameError when no frame has that name and ParameterError when frames at
    different places share it; ``owner`` names the model in the message."""
    if isinstance(name, str):
        try:
            fid = int(model.getFrameId(name))
        except ValueError:  # several frames of that name: decided below
            fid = model.nframes + 1
        if fid < model.nframes:
            return fid
    if not isinstance(name, str) or not model.existFrame(name):
        known = sorted({f.name for f in model.frames})
        shown = ", ".join(known[:40]) + (", ..." if len(known) > 40 else "")
        raise UnknownNameError(f"{owner} has no frame {brief(name)}; frames: {shown}")
    ids = [i for i, f in enumerate(model.frames) if f.name == name]
    first = model.frames[ids[0]]
    for i in ids[1:]:
        f = model.frames[i]
        if f.parentJoint != first.parentJoint or not f.placement.isApprox(first.placement, 1e-12):
            kinds = [str(model.frames[j].type).rsplit(".", 1)[-1] for j in ids]
            raise ParameterError(
                f"{owner} has {len(ids)} frames named {name!r} ({', '.join(kinds)}) at "
                "different places: a frame must be named by a unique name; name another "
                "frame of that body"
            )
    body = [i for i in ids if model.frames[i].type == pin.FrameType.BODY]
    return body[0] if body else ids[0]
