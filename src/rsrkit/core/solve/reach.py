"""How far from the world origin a frame can be in any closed configuration: a bound.

Each joint's origin is at most its placement's length (plus a prismatic joint's stroke)
from its parent's, and a loop holds its two frames together, so the frames' parent joints
are at most the two frame offsets apart. The shortest path from the world through these
edges bounds each joint's distance from the origin (the triangle inequality along the
path); a frame adds its placement's length. A joint that can translate without limit (a
free-flyer, planar or translation joint, an unlimited prismatic joint) is an edge of
infinite length, so a floating platform is bounded through its loops only, and a
floating base not at all (the bound is then ``inf``).
"""

from __future__ import annotations

import heapq
import math
from typing import TYPE_CHECKING

import numpy as np

from ..frames import frame_id

if TYPE_CHECKING:
    from ..model.closed_loop import ClosedLoopModel

__all__ = ["frame_reach", "joint_reach"]

#: Joint kinds that only rotate: the child's origin is the placement's end.
_ROTATIONAL = ("JointModelR", "JointModelSpherical", "JointModelUniversal")


def _stroke(cl: ClosedLoopModel, joint) -> float:
    """Largest translation [m] a joint adds to its placement (inf when unbounded)."""
    kind = joint.shortname()
    if kind.startswith(_ROTATIONAL):
        return 0.0
    if (kind.startswith("JointModelP") and "Planar" not in kind) and joint.nq == 1:
        if not cl.respect_limits:
            return math.inf
        lo = float(cl.model.lowerPositionLimit[joint.idx_q])
        hi = float(cl.model.upperPositionLimit[joint.idx_q])
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            return math.inf
        return max(abs(lo), abs(hi))
    return math.inf  # free-flyer, planar, translation, helical, composite, ...


def joint_reach(cl: ClosedLoopModel) -> np.ndarray:
    """(njoints,) upper bound of |origin of joint j| [m, world] over closed configurations
    (within the joint limits when the model respects them); ``inf`` where none holds.
    ``cl``: a closed-loop model (or a mechanism: only its tree, loops and
    ``respect_limits`` are read)."""
    model = cl.model
    edges: list[list[tuple[int, float]]] = [[] for _ in range(model.njoints)]
    for j in range(1, model.njoints):
        length = float(np.linalg.norm(model.jointPlacements[j].translation))
        length += _stroke(cl, model.joints[j])
        if math.isfinite(length):
            parent = int(model.parents[j])
            edges[j].append((parent, length))
            edges[parent].append((j, length))
    for c in cl.closures:
        length = float(np.linalg.norm(c.placement_a.translation)) + float(
            np.linalg.norm(c.placement_b.translation)
        )
        edges[c.joint_a].append((c.joint_b, length))
        edges[c.joint_b].append((c.joint_a, length))
    reach = np.full(model.njoints, math.inf)
    reach[0] = 0.0
    heap = [(0.0, 0)]
    while heap:
        d, j = heapq.heappop(heap)
        if d > reach[j]:
            continue
        for k, length in edges[j]:
            if d + length < reach[k]:
                reach[k] = d + length
                heapq.heappush(heap, (d + length, k))
    return reach


def frame_reach(cl: ClosedLoopModel, frames: list[str] | tuple[str, ...]) -> dict[str, float]:
    """Upper bound of each frame's distance from the world origin [m] (``inf``: none)."""
    reach = joint_reach(cl)
    out = {}
    for name in frames:
        frame = cl.model.frames[frame_id(cl.model, name)]
        out[name] = float(reach[frame.parentJoint]) + float(
            np.linalg.norm(frame.placement.translation)
        )
    return out
