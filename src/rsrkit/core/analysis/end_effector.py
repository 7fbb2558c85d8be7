"""Which body of a closed-loop model is "the platform" whose motion the analysis reports.

The rule, in order (one place: [`choose_platform`][]; every report says which rule chose):
1. the frame named by the caller (``platform=``, ``--platform``);
2. the mechanism's own platform (its family's ``platform`` frame);
3. the mechanism's last end effector, when its author named them
   (``ClosedLoopModel.end_effectors_given``: Cassie's feet, the right foot); the report
   takes one platform, and the last is the one the explorer's analysis shows. End effectors
   found by [`default_end_effectors`][] do not count: they come from the rules below;
4. the first frame whose name is in [`END_EFFECTOR_NAMES`][] (the names used by
   Gepetto's example-parallel-robots and most URDFs: effector, end_effector, ee, tool,
   tcp, platform, foot), in that order of the names;
5. the first body frame whose name starts or ends with one of those names joined by ``_``
   or ``-`` (``foot_left``, ``left-foot``, ``hand_r``, ``tool0``, ``panto_tool0``), off
   the loop-cut bodies: an author's name says more than the structure (a legged robot's
   loops meet in its shins, and its feet are what it moves); on a robot of one loop, a
   loop-cut body so named when no other is (a five-bar's tool point, where its arms meet);
6. the body the loops meet: the deepest body-carrying joint, not a motor, that lies on
   the cycles of the most loop closures, when two or more share it (a Stewart platform's six legs, a
   delta's three arms, the ankle loops of a foot), and its body (the one named like an
   end effector when several links are welded to that joint);
7. otherwise the body of the deepest joint of the tree (most joints between it and
   the root) that carries a link and no loop-closure frame, the last such joint in the
   model's order on ties. The loop frames sit on the bodies where a loop is cut (the halves of
   a rod, the pin of a welded pair), which spin freely and are not end effectors.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import pinocchio as pin

from ..frames import frame_id
from ..model.closed_loop import ModelLike, closed_loop_of

__all__ = [
    "END_EFFECTOR_NAMES",
    "PlatformChoice",
    "choose_platform",
    "default_end_effectors",
    "named_like_end_effector",
]


#: Frame names taken as the end effector when the caller names none (rules 4 and 5).
END_EFFECTOR_NAMES = ("effector", "end_effector", "ee", "tool", "tcp", "platform", "foot", "hand")
#: Rule 5's words that say which one of several, or what kind of frame: left out of a name
#: before it is compared with the end-effector names (``left-foot``, ``tool0_link``).
_NEUTRAL = frozenset(
    "left right l r front rear back hind fl fr rl rr hl hr lf rf lh rh link frame".split()
)


def named_like_end_effector(name: str) -> bool:
    """Rule 5: ``name``, split at ``_`` and ``-`` and without side and kind words
    (left/right/front/hind/fl/.../link/frame), is one end-effector name, digits allowed,
    or two words ending with one (a robot's prefix: ``panto_tool0``, ``panda_hand``):
    ``foot_left``, ``left-foot``, ``hand_r``, ``tool0``, ``ee_link``; ``right-foot-crank``
    and ``foot_part_int1`` are not."""
    words = [w for w in re.split(r"[_-]+", name.lower()) if w and w not in _NEUTRAL]
    words = [w for w in words if not w.isdigit()]
    return 1 <= len(words) <= 2 and re.sub(r"\d+$", "", words[-1]) in END_EFFECTOR_NAMES


@dataclass(frozen=True)
class PlatformChoice:
    """The frame whose twist is "the platform's".

    Attributes:
        frame_id: Pinocchio frame id.
        name: frame name.
        rule: which rule chose it (human-readable).
    """

    frame_id: int
    name: str
    rule: str


def choose_platform(mechanism: ModelLike, platform: str | None = None) -> PlatformChoice:
    """The platform frame of ``mechanism`` (a model or its facade) by the module's rule
    (``platform``: a frame name)."""
    cl = closed_loop_of(mechanism)
    model = cl.model
    if platform is not None:
        return PlatformChoice(
            frame_id(model, platform, cl.name), platform, "frame named by the caller"
        )
    if cl.platform is not None:
        name = cl.platform
        return PlatformChoice(frame_id(model, name), name, "the mechanism's platform")
    if cl.end_effectors_given and cl.end_effectors:
        name = cl.end_effectors[-1]
        return PlatformChoice(frame_id(model, name), name, "the mechanism's last end effector")
    for name in END_EFFECTOR_NAMES:
        if model.existFrame(name):
            return PlatformChoice(
                frame_id(model, name), name, f"frame named {name!r} (end-effector names)"
            )
    loop_joints = {c.joint_a for c in cl.closures} | {c.joint_b for c in cl.closures}
    named = [
        fid
        for fid, frame in enumerate(model.frames)
        if frame.type == pin.FrameType.BODY and named_like_end_effector(frame.name)
    ]
    for fid in named:
        if model.frames[fid].parentJoint not in loop_joints:
            return PlatformChoice(
                fid, model.frames[fid].name, "first body named like an end effector"
            )
    if named and len(cl.closures) == 1:
        # One loop cut at a body its author named like an end effector: the tool point of
        # a five-bar (a haptic pantograph's tool0), where the two arms meet.
        fid = named[0]
        return PlatformChoice(
            fid, model.frames[fid].name, "the body named like an end effector where the loop is cut"
        )
    # Joints that carry a body (a link of the URDF), not the massless first revolute of a
    # universal joint that a sidecar replacement inserted.
    carries_body = {f.parentJoint for f in model.frames if f.type == pin.FrameType.BODY}
    met = _loops_meet(cl, carries_body)
    if met is not None:
        joint, loops = met
        anchors = [c.frame_a for c in cl.closures] + [c.frame_b for c in cl.closures]
        fid = _body_frame(model, joint, anchors)
        return PlatformChoice(
            fid,
            model.frames[fid].name,
            f"the body where {loops} of the {len(cl.closures)} loops meet",
        )
    depth = [0] * model.njoints
    best, best_depth = 0, -1
    for j in range(1, model.njoints):
        depth[j] = depth[model.parents[j]] + 1
        if j not in loop_joints and j in carries_body and depth[j] >= best_depth:
            best, best_depth = j, depth[j]
    fid = _body_frame(model, best)
    if model.frames[fid].type == pin.FrameType.BODY:
        return PlatformChoice(
            fid, model.frames[fid].name, "body of the deepest joint without a loop-closure frame"
        )
    return PlatformChoice(
        fid, model.frames[fid].name, "frame of the deepest joint without a loop-closure frame"
    )


def _body_frame(model: pin.Model, joint: int, anchors: Sequence[str] = ()) -> int:
    """The body frame on ``joint`` named like an end effector; else the one most of the
    loop frames ``anchors`` hang from (a platform welded to its joint's link, the anchors
    welded to it); else its first (the joint's child link); else the joint's own frame."""
    bodies = [
        fid
        for fid, frame in enumerate(model.frames)
        if frame.type == pin.FrameType.BODY and frame.parentJoint == joint
    ]
    for fid in bodies:
        name = model.frames[fid].name.lower()
        if name in END_EFFECTOR_NAMES or named_like_end_effector(name):
            return fid
    if not bodies:
        return model.getFrameId(model.names[joint], pin.FrameType.JOINT)
    held = dict.fromkeys(bodies, 0)
    for name in anchors:
        fid = frame_id(model, name)
        if model.frames[fid].parentJoint != joint:
            continue
        for _ in range(model.nframes):  # up the welded frames to the nearest other body
            parent = model.frames[fid].parentFrame
            if parent == fid or model.frames[parent].parentJoint != joint:
                break
            fid = parent
            if fid in held:
                held[fid] += 1
                break
    return max(bodies, key=lambda fid: (held[fid], -fid))


def _loops_meet(cl, carries_body: set[int]) -> tuple[int, int] | None:
    """(joint, loops): the deepest body-carrying joint that no motor drives on the cycles
    of the most loop closures, when at least two share it (rule 5), else None (a motor's
    link, such as a crank all the legs hang from, is an input, not the platform). A
    loop's cycle is the tree path between its two joints: the joints above one of them
    and not the other."""
    model = cl.model

    def chain(j: int) -> set[int]:
        out = set()
        while j > 0:
            out.add(j)
            j = model.parents[j]
        return out

    count: dict[int, int] = {}
    for c in cl.closures:
        for j in chain(c.joint_a) ^ chain(c.joint_b):
            count[j] = count.get(j, 0) + 1
    motor_v = set(cl.actuation.idx_v)
    driven = {j for j in range(1, model.njoints) if model.joints[j].idx_v in motor_v}
    shared = {j: n for j, n in count.items() if j in carries_body and j not in driven}
    if not shared or max(shared.values()) < 2:
        return None
    top = max(shared.values())
    joint = max((j for j, n in shared.items() if n == top), key=lambda j: (len(chain(j)), j))
    return joint, top


def default_end_effectors(mechanism: ModelLike) -> tuple[str, ...]:
    """The frames forward kinematics reports when a model names none: the bodies of the
    tree's leaf joints that carry no loop frame (the feet of a legged robot's legs, a
    gripper's fingers); else the platform rule's frame ([`choose_platform`][])."""
    cl = closed_loop_of(mechanism)
    model = cl.model
    loop_joints = {c.joint_a for c in cl.closures} | {c.joint_b for c in cl.closures}
    leaves = [j for j in range(1, model.njoints) if not list(model.children[j])]
    out = []
    for j in leaves:
        if j in loop_joints:
            continue
        for frame in model.frames:
            if frame.type == pin.FrameType.BODY and frame.parentJoint == j:
                out.append(frame.name)
                break
    return tuple(out) if out else (choose_platform(cl).name,)
