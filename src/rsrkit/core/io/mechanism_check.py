"""Is a written model folder the mechanism it was written from?

[`check_same_mechanism`][] compares a mechanism with the one loaded from the folder that
[`rsrkit.core.io.urdf_writer`][] wrote of it: the same motors, loops and couplings, and at
the source's closed configurations (home and seeded motor settings near it, mapped joint
by joint into the written model) every BODY and OP_FRAME frame of the source is a BODY
frame of the written model at the same world placement, to [`SAME_TOLERANCE`][] = 1e-9
of the scale (and rad), its loops as open as the source's there (to the same 1e-9: a
CAD-rounded source, such as Menagerie's ToddlerBot, whose published digits leave its neck
3.6e-8 m open, is written as open as it is) and its own FK solving there. ``rsrkit
convert`` runs it before it writes an MJCF file's folder; anything else that writes a
mechanism (calibration) can run it the same way.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pinocchio as pin

from ...errors import ModelFormatError, RsrkitError
from ..mechanism import Mechanism

__all__ = [
    "CHECK_SETTINGS",
    "CHECK_STEP",
    "SAME_TOLERANCE",
    "check_same_mechanism",
    "mapped_configuration",
]

#: Largest difference of a frame's world placement between a mechanism and its written
#: folder, relative to the mechanism's scale (positions) or in rad (rotation matrices).
SAME_TOLERANCE = 1e-9
#: The frame types compared (each must be a BODY frame of the written model).
_KEPT_FRAMES = (pin.FrameType.BODY, pin.FrameType.OP_FRAME)

#: Seeded motor settings checked besides the home.
CHECK_SETTINGS = 3
#: Each seeded setting moves the motors from home by up to this [rad, or times the scale in m].
CHECK_STEP = 0.05


def _frames_compared(mech: Mechanism) -> list[str]:
    return [f.name for f in mech.model.frames if f.type in _KEPT_FRAMES]


def mapped_configuration(
    source_q: np.ndarray, written: pin.Model, q_slices: Mapping[str, tuple[int, int]]
) -> np.ndarray:
    """The written model's configuration of a source configuration: each joint's values
    by its name in ``q_slices``
    ([`WrittenMechanism`][rsrkit.core.io.urdf_writer.WrittenMechanism])."""
    q = pin.neutral(written)
    for j in range(1, written.njoints):
        start, nq = q_slices[written.names[j]]
        joint = written.joints[j]
        q[joint.idx_q : joint.idx_q + joint.nq] = source_q[start : start + nq]
    return q


def _written_frame(model: pin.Model, name: str) -> int | None:
    """The frame of the written model that stands for the source's frame ``name``."""
    if model.existFrame(name, pin.FrameType.BODY):
        return model.getFrameId(name, pin.FrameType.BODY)
    if model.existFrame(name, pin.FrameType.JOINT):
        joint = model.frames[model.getFrameId(name, pin.FrameType.JOINT)].parentJoint
        if model.joints[joint].shortname() == "JointModelSpherical":
            return model.getFrameId(name, pin.FrameType.JOINT)
    return None


def check_same_mechanism(
    source: Mechanism,
    written: Mechanism,
    q_slices: Mapping[str, tuple[int, int]],
    where: str,
    seed: int = 0,
) -> int:
    """Raise ModelFormatError unless ``written`` (loaded from the folder written from
    ``source``) has the same motors, loops and couplings, and at the source's closed
    configuration for its home motors and for ``CHECK_SETTINGS`` seeded motor settings
    near them (moved by up to ``CHECK_STEP`` rad, or that times the scale for a slide),
    mapped joint by joint (``q_slices``): every BODY and OP_FRAME frame of ``source`` is a
    BODY frame of ``written`` at the same world placement to [`SAME_TOLERANCE`][] (of
    the scale, and in rad), the written loops are open by what the source's are there
    (to ``SAME_TOLERANCE``: the source's own closure, within its tolerance, is the
    reference, not zero), and ``written``'s own FK from there closes. Settings where the
    source's FK fails are skipped; returns how many were compared (at least one, else an
    error)."""
    if tuple(written.actuation.motors) != tuple(source.actuation.motors):
        raise ModelFormatError(
            f"{where}: the written folder's motors {list(written.actuation.motors)} are not "
            f"the source's {list(source.actuation.motors)}"
        )
    loops = [(c.frame_a, c.frame_b, c.type) for c in source.closures]
    if [(c.frame_a, c.frame_b, c.type) for c in written.closures] != loops:
        raise ModelFormatError(f"{where}: the written folder's loops are not the source's")
    couplings = sorted((c.follower, c.leader, c.multiplier, c.offset) for c in source.couplings)
    again = sorted((c.follower, c.leader, c.multiplier, c.offset) for c in written.couplings)
    if len(again) != len(couplings) or any(
        a[:2] != b[:2] or abs(a[2] - b[2]) > 1e-12 or abs(a[3] - b[3]) > 1e-12
        for a, b in zip(couplings, again, strict=True)
    ):
        raise ModelFormatError(f"{where}: the written folder's couplings are not the source's")
    names = _frames_compared(source)
    model = written.model
    # a BODY frame, or the JOINT frame of a ball written in place of its body's link
    # (urdf_writer: a body named like a ball joint)
    ids_b = [_written_frame(model, n) for n in names]
    missing = [n for n, i in zip(names, ids_b, strict=True) if i is None]
    if missing:
        raise ModelFormatError(f"{where}: the written folder has no frame {', '.join(missing[:5])}")
    ids_a = [
        next(i for i, f in enumerate(source.model.frames) if f.name == n and f.type in _KEPT_FRAMES)
        for n in names
    ]
    rng = np.random.default_rng(seed)
    home = source.motor_values(source.q0)
    kinds = [
        source.model.joints[source.model.getJointId(m)].shortname() for m in source.actuation.motors
    ]
    step = CHECK_STEP * np.where([k.startswith("JointModelP") for k in kinds], source.scale, 1.0)
    settings = [home] + [
        home + step * rng.uniform(-1.0, 1.0, home.size) for _ in range(CHECK_SETTINGS)
    ]
    da, db = source.model.createData(), model.createData()
    compared = 0
    for motors in settings:
        shown = np.round(motors, 6).tolist()
        try:
            solved = source.forward_kinematics(motors)
        except RsrkitError:
            continue  # not a setting of the source: nothing to compare
        q = mapped_configuration(solved.q, model, q_slices)
        pin.framesForwardKinematics(source.model, da, solved.q)
        pin.framesForwardKinematics(model, db, q)
        for n, ia, ib in zip(names, ids_a, ids_b, strict=True):
            pa, pb = da.oMf[ia], db.oMf[ib]
            gap = np.abs(pa.translation - pb.translation).max() / source.scale
            turn = np.abs(pa.rotation - pb.rotation).max()
            if not (gap <= SAME_TOLERANCE and turn <= SAME_TOLERANCE):
                raise ModelFormatError(
                    f"{where}: frame {n} of the written folder is {gap:.3g} of the scale and "
                    f"{turn:.3g} rad from the source's at motors {shown}; nothing written"
                )
        # the source's loops close to its tolerance only (a CAD-rounded model's never
        # better than its published digits): each written loop must be as open as the
        # source's in its place, no more and no less (their largest alone would let one
        # written wrongly hide under another's gap)
        gaps, own = _loop_gaps(written, q), _loop_gaps(source, solved.q)
        # in the source's order (the loops' frames and types were compared in it above)
        labels = [c.name for c in source.closures] + ["couplings"]
        for loop, gap, reference in zip(labels, gaps, own, strict=True):
            if not abs(gap - reference) <= SAME_TOLERANCE * max(source.scale, 1.0):  # m, rad
                raise ModelFormatError(
                    f"{where}: the written folder's loop {loop} is {gap:.3g} open at the "
                    f"source's configuration for motors {shown}, where the source's is "
                    f"{reference:.3g}; nothing written"
                )
        try:
            written.forward_kinematics(motors, q0=q)
        except RsrkitError as exc:
            raise ModelFormatError(
                f"{where}: the written folder's FK fails at motors {shown}, where the "
                f"source's closes ({exc}); nothing written"
            ) from None
        compared += 1
    if compared == 0:
        raise ModelFormatError(f"{where}: the source's FK closes at none of the checked motors")
    return compared


def _loop_gaps(mech: Mechanism, q: np.ndarray) -> list[float]:
    """Each loop's gap [m] or 6d-loop rotation error [rad] at q, the larger (the norms of
    its rows' 3-vectors, as ``loop_residual`` measures them), in the mechanism's order,
    then the couplings' largest error [rad or m]."""
    # Not LoopSolver.errors: that is the largest gap and the largest angle over all the
    # loops together (the closure test), where the check compares each loop with the
    # source's own; their largest is the same number, LoopSolver.max_error (tested).
    cl = mech.closed_loop
    rows = cl.solver.loop_residual(q)
    gaps, start = [], 0
    for closure in cl.closures:
        block = rows[start : start + closure.rows].reshape(-1, 3)
        gaps.append(float(np.sqrt((block * block).sum(axis=1)).max(initial=0.0)))
        start += closure.rows
    gaps.append(float(np.abs(cl.solver.coupling_residual(q)).max(initial=0.0)))
    return gaps
