"""What the explorer does, whatever shows it: move motors, tasks or frame targets, keep the
last good pose, and read the mechanism out.

An [`ExplorerSession`][] holds one mechanism, its scene (a
[`MechanismScene`][] on any ``meshcat.Visualizer``) and the last
closed solution. Each request (motor values, a 3-RSR height/tilt task, a frame target)
is solved warm-started from that solution; the answer is shown only when the solver
returned it re-checked (closed loops, assembly mode, limits, away from a singularity),
otherwise the view stays at the last good pose and the readout carries the error's
message. The slower analysis (mobility, motion type, singular values, screw axes) and
the workspace cloud run on a copy of the mechanism in a worker thread
([`analyse`][ExplorerSession.analyse] / [`cloud`][ExplorerSession.cloud] may be called from any
thread), so that the owner thread keeps answering while a slider moves.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import TypeGuard

import meshcat
import meshcat.geometry as mg
import numpy as np
import pinocchio as pin

from ...core.analysis.singularity import KINDS, SingularityMeasures, forward_jacobian
from ...core.loops import is_prismatic
from ...core.mechanism import Mechanism
from ...core.solve import structure
from ...core.solve.forward import ANY, SINGULAR_RCOND, ForwardSolution
from ...errors import ParameterError, RsrkitError, UnknownNameError
from ...rsr.stack import Stack
from ..legend import CLOUD_COLOUR
from ..scene import ROOT, MechanismScene
from .channel import SceneChannel
from .wording import ANY_MODE, LIMITS, SINGULAR_MEANING, for_page, singularity_note

__all__ = [
    "CLOUD_SAMPLES",
    "NEAR_FACTOR",
    "TARGET_REACH",
    "Analysis",
    "ExplorerSession",
    "MotorControl",
    "Readout",
    "TaskControl",
]

#: One rule for the readout's conditioning and the analysis' ratios: below the model's own
#: ``singular_rcond`` a pose is ``singular`` (the solver refuses it), below ``NEAR_FACTOR``
#: times that it is ``near`` a singularity (1e-3 for the default threshold 1e-6).
NEAR_FACTOR = 1e3
#: Samples of the workspace cloud, the largest motor step between two of them [rad, or
#: mechanism sizes for prismatic motors], and the time the walk may take [s] (robots
#: whose solves often fail stop early with fewer points).
CLOUD_SAMPLES = 600
CLOUD_STEP = 0.1
CLOUD_BUDGET = 4.0
#: Motor offset [rad, or mechanism sizes] of the poses the first camera frames.
FRAMING_STEP = 0.3
#: Range [rad] of a slider for a motor without URDF limits, around its home value.
UNLIMITED_RANGE = math.pi
#: A frame target farther than this many mechanism sizes (:attr:`Mechanism.scale`) from
#: the frame's current place is refused before any solve: nothing reaches it, and a
#: solver sent towards it would spend its whole budget first.
TARGET_REACH = 100.0


@dataclass(frozen=True)
class MotorControl:
    """One motor slider: name, range and unit (``rad`` or ``m``)."""

    name: str
    lower: float
    upper: float
    unit: str
    limited: bool


@dataclass(frozen=True)
class TaskControl:
    """One 3-RSR task slider: ``z`` [m], ``rx`` or ``ry`` [rad], with its range."""

    name: str
    lower: float
    upper: float
    unit: str


@dataclass(frozen=True)
class Readout:
    """The state after a request.

    Attributes:
        seq: request number (increases by one per request).
        pose: request number of the pose shown (``seq`` when ok, else an earlier one).
        ok: the request was solved and is shown; False: the view kept the last good pose.
        message: why the request was refused (empty when ok).
        request: ``home``, ``motors``, ``task`` or ``target``.
        motors: motor values of the pose shown [rad or m], ``name_mot`` order.
        q: configuration shown.
        frames: world placement of each end effector at ``q``.
        residual: largest loop gap [m] or coupling / 6d rotation error [rad] at ``q``.
        mode: assembly mode of ``q``.
        rcond: conditioning of the passive block at ``q`` (0 at a forward singularity).
        band: ``singular`` (rcond below the model's ``singular_rcond``), ``near`` (below
            ``NEAR_FACTOR`` times that) or ``regular``.
        task: (z [m], rx, ry [rad]) of a 3-RSR stack's top platform, else None.
        elapsed: time spent on the request (solve, checks, scene commands) [s].
        summary: the refusal in the page's words, and what to do there (empty when ok).
        actions: the page's toggles that would let the refused request through.
    """

    seq: int
    pose: int
    ok: bool
    message: str
    request: str
    motors: np.ndarray
    q: np.ndarray
    frames: dict[str, pin.SE3]
    residual: float
    mode: str
    rcond: float
    band: str
    task: tuple[float, float, float] | None = None
    elapsed: float = 0.0
    summary: str = ""
    actions: tuple[str, ...] = ()

    def as_json(self) -> dict:
        """JSON form (SI units and radians; rotation matrices row by row)."""
        return {
            "seq": self.seq,
            "pose": self.pose,
            "ok": self.ok,
            "message": self.message,
            "request": self.request,
            "motors": [float(v) for v in self.motors],
            "frames": {
                name: {
                    "position": [float(v) for v in pose.translation],
                    "rotation": [[float(v) for v in row] for row in pose.rotation],
                    "rotation_vector": [float(v) for v in pin.log3(pose.rotation)],
                }
                for name, pose in self.frames.items()
            },
            "residual": float(self.residual),
            "mode": self.mode,
            "rcond": float(self.rcond),
            "band": self.band,
            "task": None if self.task is None else [float(v) for v in self.task],
            "elapsed": float(self.elapsed),
            "summary": self.summary,
            "actions": list(self.actions),
        }


@dataclass(frozen=True)
class Analysis:
    """The DOF analysis at the pose of request ``pose``.

    Attributes:
        pose: the request whose pose was analysed ([`Readout.pose`][Readout]).
        mobility: nv - rank of the constraint Jacobian.
        platform: the frame whose motion is analysed (the mechanism's platform, else its
            last end effector).
        platform_dof, motion_type: dimension and type ("2R1T") of its twist system.
        actuation_ok: the motors determine the platform's motion.
        sigma_min: {constraint, forward, inverse}: smallest generic singular value.
        ratio: the same divided by its generic largest one (0 at a singularity).
        singular: the singular kinds here.
        band: ``singular`` (some ratio below ``threshold``), ``near`` (below
            ``NEAR_FACTOR * threshold``) or ``regular``.
        screws: the screw axes drawn when the screw toggle is on (free motions and, for
            3-RSR stacks, the legs' constraint wrenches).
        message: why the analysis failed (empty otherwise).
        end_effectors: {end effector: (DOF, motion type)} of each end effector.
        at_home: the pose analysed is the robot's home (its model's own pose).
        threshold: the model's singularity threshold (its ``singular_rcond``).
        flagged: the kinds whose ratio is ``near`` or ``singular``.
        moving: the joints (motors, for ``inverse``) of the nearly lost motions of the
            flagged kinds, smallest singular value first.
        meaning: what each singular kind means, in the page's words.
        note: the band in the page's words (what it means, whether it is the robot's
            home, what to do); empty when regular.
    """

    pose: int
    mobility: int = 0
    platform: str = ""
    platform_dof: int = 0
    motion_type: str = ""
    actuation_ok: bool = False
    sigma_min: dict[str, float] = field(default_factory=dict)
    ratio: dict[str, float] = field(default_factory=dict)
    singular: tuple[str, ...] = ()
    band: str = "regular"
    screws: tuple = ()
    message: str = ""
    end_effectors: dict[str, tuple[int, str]] = field(default_factory=dict)
    at_home: bool = False
    threshold: float = SINGULAR_RCOND
    flagged: tuple[str, ...] = ()
    moving: tuple[str, ...] = ()

    @property
    def meaning(self) -> dict[str, str]:
        return {k: SINGULAR_MEANING[k] for k in self.singular}

    @property
    def note(self) -> str:
        if not self.flagged:
            return ""
        return singularity_note(
            self.band,
            self.flagged,
            min(self.ratio[k] for k in self.flagged),
            self.threshold,
            at_home=self.at_home,
            near_factor=NEAR_FACTOR,
            moving=self.moving,
        )

    def as_json(self) -> dict:
        def finite(x: float) -> float | None:
            return float(x) if math.isfinite(x) else None

        return {
            "pose": self.pose,
            "mobility": self.mobility,
            "platform": self.platform,
            "platform_dof": self.platform_dof,
            "motion_type": self.motion_type,
            "actuation_ok": self.actuation_ok,
            "sigma_min": {k: finite(v) for k, v in self.sigma_min.items()},
            "ratio": {k: finite(v) for k, v in self.ratio.items()},
            "singular": list(self.singular),
            "band": self.band,
            "screws": len(self.screws),
            "message": self.message,
            "end_effectors": {k: list(v) for k, v in self.end_effectors.items()},
            "at_home": self.at_home,
            "threshold": self.threshold,
            "flagged": list(self.flagged),
            "moving": list(self.moving),
            "meaning": self.meaning,
            "note": self.note,
        }


class ExplorerSession:
    """One mechanism being explored in one scene.

    Requests ([`move_motors`][], [`move_task`][], [`move_target`][], toggles) come
    from one thread at a time; [`analyse`][] and [`cloud`][] work on a copy of the
    mechanism and may run in another. [`fork`][] makes another session of the same
    mechanism in another scene (a browser tab's own), sharing what does not change: the
    home solve, the camera framing, the slider ranges, the worker copy and its clouds.
    """

    def __init__(self, mech: Mechanism, vis: meshcat.Visualizer, *, _base=None):
        self.mech = mech
        self.scene = MechanismScene(mech, vis)
        self.toggles = {
            "screws": False,
            "frames": True,
            "knees": True,
            "workspace": False,
            ANY_MODE: False,
            LIMITS: bool(mech.respect_limits),
        }
        self.cloud_frame = mech.end_effectors[-1]
        self._seq = 0
        self._started = time.perf_counter()
        # the last refused request, re-run when a toggle may let it through
        self._retry: Callable[[], Readout] | None = None
        if _base is None:
            self._worker_mech = mech.copy()
            self._worker_lock = threading.Lock()
            self._clouds: dict[tuple, np.ndarray] = {}
            self._home = mech.forward_kinematics(mech.motor_values(mech.q0), q0=mech.q0)
            self._last = self._home
            self._framing = self._framing_poses()
            self._loaded_limits = bool(mech.respect_limits)
        else:
            shared = ("_worker_mech", "_worker_lock", "_clouds", "_home", "_framing")
            cached = ("motor_controls", "task_controls", "target_frames")
            for name in (*shared, "_loaded_limits", *cached):
                if name in vars(_base):
                    setattr(self, name, getattr(_base, name))
            self._last = self._home
        self.readout = self._accept(self._last, "home")
        self.analysis: Analysis | None = None
        self.scene.frame_camera(self._framing)

    def fork(self, vis: meshcat.Visualizer) -> ExplorerSession:
        """A new session of this mechanism at home in ``vis`` (its own pose, toggles and
        solver state; the same limits setting as the mechanism was loaded with)."""
        mech = self.mech.copy()
        mech.respect_limits = self._loaded_limits
        return ExplorerSession(mech, vis, _base=self)

    @property
    def mode(self) -> str | None:
        """The assembly mode requests follow: None (the designed one, or the start's
        branch) or ``any`` (the ``any_mode`` toggle)."""
        return ANY if self.toggles[ANY_MODE] else None

    def _framing_poses(self) -> list[np.ndarray]:
        """Home and the closed poses one FRAMING_STEP away on each motor: the camera
        frames them, so that moderate moves stay in view."""
        mech, home = self.mech, self._home
        poses = [home.q]
        for k in range(home.motors.size):
            for sign in (-1.0, 1.0):
                motors = home.motors.copy()
                motors[k] += sign * FRAMING_STEP * mech.motor_units[k]
                lo, hi, limited = mech.motor_limits
                if limited[k]:
                    motors[k] = min(max(motors[k], lo[k]), hi[k])
                sol = mech.forward_kinematics(motors, q0=home, raise_on_failure=False)
                if sol.converged:
                    poses.append(sol.q)
        return poses

    # -- what the page shows ----------------------------------------------------------------
    @cached_property
    def motor_controls(self) -> tuple[MotorControl, ...]:
        mech = self.mech
        lo, hi, limited = mech.motor_limits
        home = mech.motor_values(mech.q0)
        out = []
        for k, name in enumerate(mech.actuation.motors):
            unit = "m" if mech.motor_units[k] != 1.0 else "rad"
            span = UNLIMITED_RANGE if unit == "rad" else mech.scale
            low, high = (lo[k], hi[k]) if limited[k] else (home[k] - span, home[k] + span)
            out.append(MotorControl(name, float(low), float(high), unit, bool(limited[k])))
        return tuple(out)

    @cached_property
    def task_controls(self) -> tuple[TaskControl, ...]:
        """Height and tilt sliders of a coupled 3-RSR stack (empty for other robots)."""
        if not _has_task(self.mech):
            return ()
        from .task_range import task_ranges

        (z0, z1), (r0, r1) = task_ranges(self.mech)
        return (
            TaskControl("z", z0, z1, "m"),
            TaskControl("rx", r0, r1, "rad"),
            TaskControl("ry", r0, r1, "rad"),
        )

    @cached_property
    def target_frames(self) -> tuple[str, ...]:
        """Frames a target can be given for: end effectors first, then every body."""
        bodies = [f.name for f in self.mech.model.frames if f.type == pin.FrameType.BODY]
        first = list(reversed(self.mech.end_effectors))  # a stack's top platform first
        return tuple(first + sorted(set(bodies) - set(first)))

    def controls(self) -> dict:
        """JSON description of the page's controls."""
        return {
            "name": self.mech.name,
            "motors": [vars(c) for c in self.motor_controls],
            "task": [vars(c) for c in self.task_controls],
            "frames": list(self.target_frames),
            "end_effectors": list(self.mech.end_effectors),
            "toggles": dict(self.toggles),
            "cloud_frame": self.cloud_frame,
            "scale": self.mech.scale,
        }

    # -- requests --------------------------------------------------------------------------
    def move_motors(self, motors) -> Readout:
        """Show the closed pose at motor values ``motors`` [rad or m], or keep the last."""
        self._started = time.perf_counter()
        self._retry = lambda: self.move_motors(motors)
        try:
            values = self.mech.motor_vector(motors)
            sol = self.mech.forward_kinematics(values, q0=self._last, mode=self.mode)
        except RsrkitError as exc:
            return self._refuse("motors", exc)
        return self._accept(sol, "motors")

    def move_task(self, z: float, rx: float, ry: float) -> Readout:
        """Put a coupled 3-RSR stack's top platform at height z [m], tilt (rx, ry) [rad]."""
        self._started = time.perf_counter()
        self._retry = lambda: self.move_task(z, rx, ry)
        if not _has_task(self.mech):
            return self._refuse(
                "task", ParameterError(f"{self.mech.name} has no height/tilt task sliders")
            )
        try:
            answer = self.mech.height_tilt_ik(z, rx, ry, q0=self._last.q)
        except RsrkitError as exc:
            return self._refuse("task", exc)
        return self._accept(answer.forward, "task")

    def move_target(self, frame: str, position) -> Readout:
        """Bring ``frame``'s origin to ``position`` (x, y, z) [m, world], at most
        [`TARGET_REACH`][] mechanism sizes from where it is."""
        self._started = time.perf_counter()
        self._retry = lambda: self.move_target(frame, position)
        try:
            self.mech.check_frames([frame])
            point = np.asarray(position, dtype=float).reshape(3)
            if not np.all(np.isfinite(point)):
                raise ParameterError(f"target position must be finite, got {point.tolist()}")
            here = self.mech.frame_placements(self._last.q, [frame])[frame].translation
            reach = TARGET_REACH * self.mech.scale
            if math.hypot(*(point - here)) > reach:  # hypot: no overflow at 1e308
                raise ParameterError(
                    f"target position {point.tolist()} m is more than {reach:.3g} m "
                    f"({TARGET_REACH:g} mechanism sizes) from {frame}'s place "
                    f"{np.round(here, 6).tolist()}: out of reach"
                )
        except RsrkitError as exc:
            return self._refuse("target", exc)
        except (TypeError, ValueError, OverflowError):
            return self._refuse(
                "target", ParameterError(f"target position must be 3 numbers, got {position!r}")
            )
        try:
            answer = self.mech.inverse_kinematics({frame: point}, q0=self._last, mode=self.mode)
        except RsrkitError as exc:
            return self._refuse("target", exc)
        return self._accept(answer.forward, "target")

    def toggle(self, name: str, on: bool) -> Readout | None:
        """Show or hide ``screws``, ``frames`` (triads), ``knees`` or ``workspace``; follow
        any assembly mode (``any_mode``) or respect the joint limits (``limits``).

        Returns:
            After ``any_mode`` or ``limits``, when the last request was refused: the
            readout of that request asked again (the toggle may let it through).
        """
        if name not in self.toggles:
            raise UnknownNameError(f"no toggle {name!r}; toggles: {', '.join(self.toggles)}")
        self.toggles[name] = bool(on)
        vis = self.scene.vis
        if name in (ANY_MODE, LIMITS):
            self.mech.respect_limits = self.toggles[LIMITS]
            if not self.readout.ok and self._retry is not None:
                return self._retry()
            return None
        if name == "frames":
            vis[f"{ROOT}/triads"].set_property("visible", bool(on))
        elif name == "knees":
            vis[f"{ROOT}/knees"].set_property("visible", bool(on))
        elif name == "screws":
            if on and self.analysis is not None and self.analysis.pose == self.readout.pose:
                self.scene.show_screws(self.analysis.screws)
            vis[f"{ROOT}/screws"].set_property("visible", bool(on))
        elif name == "workspace":
            vis[f"{ROOT}/workspace"].set_property("visible", bool(on))
        return None

    # -- slow parts, on a copy (any thread) ----------------------------------------------------
    def analyse(self, readout: Readout) -> Analysis:
        """The DOF analysis (and screw axes) at ``readout``'s pose: of the mechanism's
        platform when it names one, else of its last end effector, with the DOF and
        motion type of every end effector beside it."""
        from ...rsr.dof_axes import analysis_axes

        mine = self.mech
        platform = mine.platform if mine.platform is not None else mine.end_effectors[-1]
        with self._worker_lock:
            mech = self._worker_mech
            mech.respect_limits = mine.respect_limits
            try:
                report = mech.dof(readout.q, platform=platform)
                screws = tuple(analysis_axes(mech, readout.q))
                others = {
                    name: mech.dof(readout.q, platform=name)
                    for name in mine.end_effectors
                    if name != report.platform.name
                }
                measures = report.singularity
                threshold = mech.singular_rcond
                ratio = {k: measures[k].ratio for k in KINDS}
                flagged = tuple(k for k in KINDS if _band(ratio[k], threshold) != "regular")
                moving = _nearly_lost(mech, readout.q, report.platform.name, measures, flagged)
            except RsrkitError as exc:
                return Analysis(pose=readout.pose, message=str(exc))
        each = {name: (r.platform_dof, r.motion_type) for name, r in others.items()}
        each[report.platform.name] = (report.platform_dof, report.motion_type)
        at_home = bool(np.array_equal(readout.q, self._home.q))
        return Analysis(
            pose=readout.pose,
            mobility=report.mobility,
            platform=report.platform.name,
            platform_dof=report.platform_dof,
            motion_type=report.motion_type,
            actuation_ok=report.actuation_ok,
            sigma_min=dict(measures.sigma_min),
            ratio=ratio,
            singular=tuple(measures.types),
            band=_band(min(ratio.values()), threshold),
            screws=screws,
            end_effectors={name: each[name] for name in mine.end_effectors if name in each},
            at_home=at_home,
            threshold=threshold,
            flagged=flagged,
            moving=moving,
        )

    def apply_analysis(self, analysis: Analysis) -> bool:
        """Keep ``analysis`` and redraw the screws, if it is of the pose shown now."""
        if analysis.pose != self.readout.pose:
            return False
        self.analysis = analysis
        if self.toggles["screws"]:
            self.scene.show_screws(analysis.screws)
            self.scene.vis[f"{ROOT}/screws"].set_property("visible", True)
        return True

    def cloud(
        self,
        frame: str,
        samples: int = CLOUD_SAMPLES,
        seed: int = 0,
        budget: float = CLOUD_BUDGET,
    ) -> np.ndarray:
        """(n <= samples, 3) positions [m, world] of ``frame`` over a random walk of the
        motors within their slider ranges, each step a warm-started closed solve (failed
        steps are dropped), for at most ``budget`` seconds; cached per frame."""
        self.mech.check_frames([frame])
        key = (frame, self.mech.respect_limits)
        if key in self._clouds:
            return self._clouds[key]
        controls = self.motor_controls
        lo = np.array([c.lower for c in controls])
        hi = np.array([c.upper for c in controls])
        rng = np.random.default_rng(seed)
        with self._worker_lock:
            mech = self._worker_mech
            mech.respect_limits = key[1]
            sol = mech.forward_kinematics(mech.motor_values(mech.q0), q0=mech.q0)
            points = []
            deadline = time.monotonic() + budget
            for _ in range(samples):
                if time.monotonic() > deadline:
                    break
                step = rng.uniform(-CLOUD_STEP, CLOUD_STEP, lo.size) * mech.motor_units
                motors = np.clip(sol.motors + step, lo, hi)
                nxt = mech.forward_kinematics(
                    motors, q0=sol, frames=(frame,), raise_on_failure=False
                )
                if nxt.converged:
                    sol = nxt
                    points.append(nxt.frames[frame].translation.copy())
        cloud = np.array(points).reshape(-1, 3)
        self._clouds[key] = cloud
        return cloud

    def show_cloud(self, frame: str, points: np.ndarray) -> None:
        """Draw ``points`` as the workspace cloud of ``frame``."""
        self.cloud_frame = frame
        size = 0.02 * self.scene.size
        geometry = mg.PointsGeometry(points.T.astype(np.float32))
        material = mg.PointsMaterial(size=size, color=CLOUD_COLOUR)
        self.scene.vis[f"{ROOT}/workspace"].set_object(mg.Points(geometry, material))
        self.scene.vis[f"{ROOT}/workspace"].set_property("visible", self.toggles["workspace"])

    # -- bookkeeping -------------------------------------------------------------------------
    def _accept(self, sol: ForwardSolution, request: str) -> Readout:
        self._seq += 1
        self._last = sol
        self._display(sol.q)
        frames = self.mech.frame_placements(sol.q, self.mech.end_effectors)
        self.readout = Readout(
            seq=self._seq,
            pose=self._seq,
            ok=True,
            message="",
            request=request,
            motors=np.array(sol.motors, dtype=float),
            q=np.array(sol.q),
            frames=frames,
            residual=float(sol.residual),
            mode=sol.mode,
            rcond=float(sol.rcond),
            band=_band(sol.rcond, self.mech.singular_rcond),
            task=_task(self.mech, sol.q),
            elapsed=time.perf_counter() - self._started,
        )
        return self.readout

    def _display(self, q: np.ndarray) -> None:
        window = self.scene.vis.window
        if isinstance(window, SceneChannel):  # every node's pose in one batch
            root = self.scene.vis.path.lower()
            window.set_transforms(
                {f"{root}/{path}": pose for path, pose in self.scene.transforms(q).items()}
            )
        else:
            self.scene.display(q)

    def _refuse(self, request: str, exc: RsrkitError) -> Readout:
        self._seq += 1
        refusal = for_page(
            exc,
            request,
            any_mode=self.toggles[ANY_MODE],
            limits=self.toggles[LIMITS],
            prismatic=self._prismatic,
        )
        self.readout = replace(
            self.readout,
            seq=self._seq,
            ok=False,
            message=refusal.details,
            request=request,
            elapsed=time.perf_counter() - self._started,
            summary=refusal.summary,
            actions=refusal.actions,
        )
        return self.readout

    @cached_property
    def _prismatic(self) -> frozenset[str]:
        model = self.mech.model
        return frozenset(
            name
            for joint, name in zip(model.joints[1:], list(model.names)[1:], strict=True)
            if is_prismatic(joint)
        )


def _band(value: float, threshold: float) -> str:
    """``singular`` below the model's threshold (the solver's own rule), ``near`` below
    ``NEAR_FACTOR`` times it, else ``regular``."""
    if value < threshold:
        return "singular"
    return "near" if value < NEAR_FACTOR * threshold else "regular"


#: The joints named for one nearly lost motion: those moving at least this fraction of
#: its largest joint rate, at most ``MOVING_SHOWN`` in all.
MOVING_SHARE = 0.3
MOVING_SHOWN = 8


def _nearly_lost(
    mech: Mechanism,
    q: np.ndarray,
    platform: str,
    measures: SingularityMeasures,
    kinds: tuple[str, ...],
) -> tuple[str, ...]:
    """The joints of the motions whose singular values of the flagged measures are below
    the near limit: right singular vectors of the constraint Jacobian (``constraint``),
    of its passive columns (``forward``; idle motions are in its null space, so its
    nonzero singular values are the forward measure's) or of the forward velocity map
    (``inverse``, over the motors), smallest singular value first."""
    cl = mech.closed_loop
    model = mech.model
    owner = {
        model.joints[j].idx_v + k: model.names[j]
        for j in range(1, model.njoints)
        for k in range(model.joints[j].nv)
    }
    J = cl.solver.constraint_jacobian(q)
    passive = list(structure.passive(cl).passive_v)
    columns = {
        "constraint": (J, [owner[i] for i in range(model.nv)]),
        "forward": (J[:, passive], [owner[i] for i in passive]),
        "inverse": (forward_jacobian(cl, q, platform), list(cl.actuation.motors)),
    }
    names: list[str] = []
    for kind in kinds:
        matrix, labels = columns[kind]
        measure = measures[kind]
        _, s, vt = np.linalg.svd(matrix)
        limit = NEAR_FACTOR * measure.threshold * measure.scale
        for k in range(min(measure.expected_rank, s.size) - 1, -1, -1):
            if s[k] >= limit:
                break
            v = np.abs(vt[k])
            for i in np.argsort(-v):
                if v[i] < MOVING_SHARE * v.max():
                    break
                if labels[i] not in names:
                    names.append(labels[i])
    return tuple(names[:MOVING_SHOWN])


def _has_task(mech: Mechanism) -> TypeGuard[Stack]:
    """True for a 3-RSR stack whose top platform has the height/tilt task."""
    return isinstance(mech, Stack) and (mech.design.coupled or mech.design.layers == 1)


def _task(mech: Mechanism, q: np.ndarray) -> tuple[float, float, float] | None:
    if not _has_task(mech):
        return None
    from ...rsr.kinematics import top_task

    z, rx, ry = top_task(mech, q)
    return (float(z), float(rx), float(ry))
