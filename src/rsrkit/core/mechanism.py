"""The loaded mechanism: a thin facade over its closed-loop model.

[`Mechanism`][] is what users hold: the Pinocchio tree with its geometry, the loops,
couplings and motors, and rsrkit's solvers as methods. What the algorithms need is its
[`closed_loop`][Mechanism], a frozen [`ClosedLoopModel`][model.closed_loop.ClosedLoopModel];
each method hands that (and a [`FKOptions`][]) to a
function of [`rsrkit.core.solve`][], [`rsrkit.core.model`][] or
[`rsrkit.core.analysis`][], and nothing below calls back up. A family plugs in through
a [`Family`][model.family.Family] of plain objects, not by overriding methods.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Generic, TypeVar, overload

import numpy as np
import pinocchio as pin

from ..errors import ParameterError, RsrkitError
from ..limits import LIMIT_TOLERANCE
from .analysis.end_effector import default_end_effectors
from .analysis.mobility import MobilityReport, mobility
from .loops import (
    Actuation,
    JointCoupling,
    LoopClosure,
    mimic_model,
    mimic_unsupported,
    rigid_constraint_models,
)
from .model import (
    GENERIC,
    UNCLASSIFIED,
    ClosedLoopModel,
    Family,
    HasClosedLoop,
    closed_loop_model,
    configuration,
    limits,
    motors,
)
from .model.configuration import check_singular_rcond, relative_tolerance, size_of
from .model.motors import motor_map
from .solve import home, structure
from .solve.batch import ForwardBatch, forward_kinematics_batch
from .solve.closure import LoopSolver
from .solve.forward import SINGULAR_RCOND, ForwardSolution, forward_kinematics
from .solve.inverse import FrameTarget, InverseSolution, inverse_kinematics
from .solve.options import DEFAULT_OPTIONS, FKOptions

if TYPE_CHECKING:  # the loader above this module builds them
    from .io.resources import ResourceRoots
    from .solve.home import HomeChoice

__all__ = [
    "DEFAULT_TOLERANCE",
    "LIMIT_SLACK",
    "UNCLASSIFIED",
    "Mechanism",
    "relative_tolerance",
    "size_of",
]

#: Default closure tolerance, relative to the mechanism's size (1e-12 m at 0.1 m).
DEFAULT_TOLERANCE = 1e-11
#: Joint values this far outside their URDF limits still count as within [rad, or
#: mechanism sizes for prismatic joints]: :data:`rsrkit.limits.LIMIT_TOLERANCE`.
LIMIT_SLACK = LIMIT_TOLERANCE

T = TypeVar("T")


class _FromModel(Generic[T]):
    """A read-only attribute of the facade: ``get`` of its [`Mechanism.closed_loop`][Mechanism]
    (documented by the string that follows it in the class body)."""

    __slots__ = ("get", "name")

    def __init__(self, get: Callable[[ClosedLoopModel], T]) -> None:
        self.get = get
        self.name = ""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    def __set__(self, mech: object, value: object) -> None:
        raise AttributeError(
            f"{self.name} is read from the mechanism's closed-loop model: load or build the "
            "mechanism again to change it"
        )

    @overload
    def __get__(self, mech: None, owner: type | None = None) -> _FromModel[T]: ...
    @overload
    def __get__(self, mech: HasClosedLoop, owner: type | None = None) -> T: ...
    def __get__(self, mech: HasClosedLoop | None, owner: type | None = None) -> T | _FromModel[T]:
        return self if mech is None else self.get(mech.closed_loop)


class Mechanism:
    """A closed-loop mechanism as Pinocchio sees it, with rsrkit's solvers on top.

    What describes the mechanism is read from ``closed_loop``; ``data`` and
    ``solver`` are the calling thread's workspace (each thread has its own, so threads may
    share a mechanism; [`copy`][] gives an independent one).
    ``singular_rcond`` and ``end_effectors`` may be set (the model is rebuilt); better,
    pass them to the constructor.

    Attributes:
        closed_loop: the frozen model the algorithms take
            ([`ClosedLoopModel`][core.model.closed_loop.ClosedLoopModel]).
        visual_model, collision_model: geometry attached to the tree.
        source: folder the model was read from (None when built in memory).
        resources: the folders its meshes and textures may be read from
            ([`ResourceRoots`][], recorded by the loader and
            applied by every command that reads them again); None for a mechanism built
            directly from Pinocchio objects, whose geometry is the caller's own.
        urdf_xml: the URDF text the model was built from.
        home_choice: which start of the home search gave ``q0`` and why
            ([`HomeChoice`][rsrkit.core.solve.home.HomeChoice]; None when the
            mechanism was built with its ``q0``).
        load_notes: lines the loader says about what it decided (e.g. mimic tags
            ignored on motors); commands print them on stderr.
    """

    home_choice: HomeChoice | None = None
    load_notes: tuple[str, ...] = ()

    def __init__(
        self,
        *,
        name: str,
        model: pin.Model,
        visual_model: pin.GeometryModel,
        collision_model: pin.GeometryModel,
        closures: Sequence[LoopClosure],
        couplings: Sequence[JointCoupling],
        actuation: Actuation,
        q0: np.ndarray,
        source: Path | None = None,
        urdf_xml: str = "",
        tolerance: float = DEFAULT_TOLERANCE,
        respect_limits: bool = True,
        end_effectors: Sequence[str] | None = None,
        scale: float | None = None,
        singular_rcond: float = SINGULAR_RCOND,
        resources: ResourceRoots | None = None,
        family: Family = GENERIC,
    ):
        self.visual_model = visual_model
        self.collision_model = collision_model
        self.source = source
        self.resources = resources
        self.urdf_xml = urdf_xml
        solver = LoopSolver(model, closures, couplings, model.createData())
        cl = closed_loop_model(
            name=name,
            model=model,
            closures=closures,
            couplings=couplings,
            actuation=actuation,
            q0=q0,
            scale=size_of(model, np.asarray(q0, dtype=float)) if scale is None else scale,
            solver=solver,
            tolerance=tolerance,
            respect_limits=respect_limits,
            singular_rcond=singular_rcond,
            end_effectors=() if end_effectors is None else end_effectors,
            family=family,
        )
        model.referenceConfigurations["home"] = cl.q0.copy()
        if end_effectors is None:
            cl = replace(cl, end_effectors=default_end_effectors(cl))
        else:
            configuration.check_frames(cl, cl.end_effectors)
        #: the frozen model every algorithm takes
        self.closed_loop = cl

    def __repr__(self) -> str:
        return (
            f"<{type(self).__name__} {self.name!r}: nq={self.nq} nv={self.nv}, "
            f"{len(self.closures)} loops, {len(self.couplings)} couplings, "
            f"{len(self.actuation.motors)} motors>"
        )

    # -- what the closed-loop model holds --------------------------------------------------
    name = _FromModel(lambda cl: cl.name)
    """The mechanism's name."""
    model = _FromModel(lambda cl: cl.model)
    """The kinematic tree (``pin.Model``)."""
    data = _FromModel(lambda cl: cl.data)
    """The ``pin.Data`` the algorithms work in."""
    closures = _FromModel(lambda cl: cl.closures)
    """The loop closures (cut joints)."""
    couplings = _FromModel(lambda cl: cl.couplings)
    """The joint couplings."""
    actuation = _FromModel(lambda cl: cl.actuation)
    """The motors (``name_mot``), in order."""
    q0 = _FromModel(lambda cl: cl.q0)
    """The closed home configuration (read-only)."""
    scale = _FromModel(lambda cl: cl.scale)
    """The mechanism's size [m]."""
    tolerance = _FromModel(lambda cl: cl.tolerance)
    """Closure tolerance relative to [`scale`][]."""
    solver = _FromModel(lambda cl: cl.solver)
    """The loops' residuals, Jacobians and correctors (the workspace)."""
    family = _FromModel(lambda cl: cl.family)
    """The family's plug-ins."""
    nq = _FromModel(lambda cl: cl.model.nq)
    """Configuration size."""
    nv = _FromModel(lambda cl: cl.model.nv)
    """Velocity (tangent) size."""

    @property
    def singular_rcond(self) -> float:
        """Reciprocal condition of the passive block below which an answer is singular
        (default 1e-6; a model whose loops are near-singular by design, such as Cassie's
        knee springs, may give a lower one, and says why)."""
        return self.closed_loop.singular_rcond

    @singular_rcond.setter
    def singular_rcond(self, value: float) -> None:
        self.closed_loop = structure.changed(
            self.closed_loop, singular_rcond=check_singular_rcond(value)
        )

    @property
    def respect_limits(self) -> bool:
        """Whether solutions keep every joint within its URDF limits (settable: the
        model is rebuilt with its motor bounds lifted or restored)."""
        return self.closed_loop.respect_limits

    @respect_limits.setter
    def respect_limits(self, value: bool) -> None:
        cl = self.closed_loop
        respect = bool(value)
        motors = motor_map(cl.model, cl.actuation, cl.scale, respect)
        self.closed_loop = structure.changed(cl, respect_limits=respect, motors=motors)

    @property
    def end_effectors(self) -> tuple[str, ...]:
        """Frames whose placements FK returns by default."""
        return self.closed_loop.end_effectors

    @end_effectors.setter
    def end_effectors(self, frames: Sequence[str]) -> None:
        frames = configuration.check_frames(self.closed_loop, frames)
        self.closed_loop = structure.changed(
            self.closed_loop, end_effectors=frames, end_effectors_given=True
        )

    # -- Pinocchio-style accessors -------------------------------------------------------
    constraint_models = _FromModel(lambda cl: cl.solver.constraint_models)
    """Pinocchio 4.1 constraint models of the loops (point / frame anchors)."""
    constraint_datas = _FromModel(lambda cl: cl.solver.constraint_datas)
    """Their datas, paired with [`data`][]."""

    def rigid_constraint_models(
        self, baumgarte: tuple[float, float] = (0.0, 0.0), *, loops_only: bool = False
    ) -> pin.StdVec_RigidConstraintModel:
        """The loops as ``pin.RigidConstraintModel`` (each named after its loop) for
        ``pin.initConstraintDynamics`` / ``pin.constraintDynamics``, with Baumgarte gains
        (Kp [1/s^2], Kd [1/s]).

        They are the whole mechanism only without couplings: Pinocchio 4.1 has no
        joint-coupling constraint, and its constraint algorithms refuse mimic joints. A
        coupled mechanism raises [`RsrkitError`][] unless
        ``loops_only=True`` says that the caller enforces the couplings itself (as
        [`rsrkit.core.dynamics.simulation`][] does); [`mimic_model`][] is the coupled
        tree for the Pinocchio algorithms that accept mimic joints.
        """
        if self.couplings and not loops_only:
            pairs = ", ".join(f"{c.follower} <- {c.leader}" for c in self.couplings)
            mimic = (
                ""
                if mimic_unsupported(self.model, self.couplings)
                else "or use mech.mimic_model() with pin.crba / pin.nle and frame Jacobians "
                "(docs/usage.md), "
            )
            raise RsrkitError(
                f"{self.name} has {len(self.couplings)} joint couplings ({pairs}) that no "
                "pin.RigidConstraintModel can express, so pin.constraintDynamics with the "
                "loops alone simulates the uncoupled mechanism; simulate it with "
                f"rsrkit.core.dynamics.simulation, {mimic}or pass loops_only=True if you add "
                "the coupling forces yourself"
            )
        return rigid_constraint_models(self.model, self.closures, baumgarte)

    def mimic_model(self) -> pin.Model:
        """The tree with each coupling's follower a ``pin.JointModelMimic`` of its leader.

        The same model as ``pin.buildModelFromUrdf(urdf, mimic=True)``: Pinocchio's
        ``rnea``, ``nle``, ``crba``, kinematics and frame Jacobians on it see the coupled
        mechanism. Its vectors come from the tree's through
        [`rsrkit.core.loops.reduce_configuration`][] / ``expand_configuration``.
        Without couplings it is a copy of [`model`][].
        """
        return mimic_model(self.model, self.couplings) if self.couplings else pin.Model(self.model)

    def robot_wrapper(self) -> pin.RobotWrapper:
        """A ``pin.RobotWrapper`` of the tree and its geometry, ``q0`` the closed home.

        ``display(q)``, ``play(qs, dt)`` and its ``MeshcatVisualizer`` show the loops
        closed at closed configurations (forward-kinematics solutions, simulated states);
        its algorithms know nothing of the loops ([`rigid_constraint_models`][]).
        """
        robot = pin.RobotWrapper(self.model, self.collision_model, self.visual_model)
        robot.q0 = self.q0.copy()
        return robot

    def rehome(
        self, motors: Sequence[float] | np.ndarray | None = None, *, name: str | None = None
    ) -> None:
        """Move the home [`q0`][] to a closed configuration inside the limits with the
        motors at ``motors`` [rad or m, ``name_mot`` order], or to the named
        configuration ``name`` closed (``neutral``, or one of the model's
        ``referenceConfigurations``); [`home_choice`][] says which and whether it is
        regular. See [`rsrkit.core.solve.home`][]."""
        cl = self.closed_loop
        if (motors is None) == (name is None):
            raise ParameterError("rehome takes motor values or a configuration name (one of them)")
        if motors is not None:
            q, choice = home.home_at_motors(cl, self.motor_vector(motors))
        else:
            q, choice = home.home_named(cl, str(name))
        self.closed_loop = home.rehomed(cl, q)
        self.home_choice = choice

    def copy(self) -> Mechanism:
        """The same mechanism with its own ``data`` and solver workspace (for threads)."""
        clone = object.__new__(type(self))
        clone.__dict__.update(self.__dict__)
        clone.closed_loop = structure.own_workspace(self.closed_loop)
        return clone

    # -- the family's plug-ins -------------------------------------------------------------
    designed_mode = _FromModel(lambda cl: cl.family.designed_mode)
    """The assembly mode FK returns by default; None without a mode classifier."""
    assembly_modes = _FromModel(lambda cl: cl.family.assembly_modes)
    """Names [`assembly_mode`][] can return (empty without a classifier)."""
    mode_pairs = _FromModel(lambda cl: cl.family.mode_pairs)
    """The classifier as data, when it is an angle-sum test (the native solver's judge
    uses it); None without a classifier or for one of another kind."""
    native_predictor = _FromModel(lambda cl: cl.family.native_predictor)
    """[`predict`][] compiled, for the native engine: a family's PyCapsule of
    core/solve/native/predictor.hpp, or None: the engine then calls [`predict`][]."""
    platform = _FromModel(lambda cl: cl.family.platform)
    """The frame whose motion the DOF analysis reports by default (None: a rule picks
    one, [`rsrkit.core.analysis.end_effector.choose_platform`][])."""

    def assembly_mode(self, q: np.ndarray) -> str:
        """Assembly mode of a closed configuration (``unclassified`` without a classifier)."""
        return self.family.assembly_mode(q)

    def predict(self, motors: np.ndarray) -> np.ndarray | None:
        """A configuration near the requested mode's closed one (closed form), or None."""
        predict = self.family.predict
        return None if predict is None else predict(motors)

    def predict_many(self, motor_rows: np.ndarray) -> np.ndarray | None:
        """[`predict`][] of each row, (N, nq) with NaN rows where it gives none; None when
        the mechanism has no predictor."""
        return self.family.predictions(motor_rows, self.nq)

    def ik_seeds(self, targets: Sequence[FrameTarget]) -> list[np.ndarray]:
        """Motor values [rad or m] near answers of frame IK to ``targets`` (a family's
        closed form): starts of the IK's multi-start; empty without one."""
        seeds = self.family.ik_seeds
        return [] if seeds is None else seeds(targets)

    def describe_loops(self, loops: Sequence[int]) -> str:
        """How error messages name loops (1-based indices into [`closures`][])."""
        return self.family.describe_loops(loops)

    # -- motors (rsrkit.core.model.motors) -------------------------------------------------
    motor_q = _FromModel(lambda cl: cl.motors.q)
    """q indices of the motors' values (two per continuous motor: cos, sin)."""
    motor_v = _FromModel(lambda cl: cl.motors.v)
    """v indices of the motors (int array)."""
    continuous_motors = _FromModel(lambda cl: cl.motors.continuous)
    """(motors,) True for continuous (unbounded, cos/sin) motors."""
    motor_units = _FromModel(lambda cl: cl.motors.units)
    """(motors,) 1 for rotary motors, [`scale`][] for prismatic ones."""
    velocity_units = _FromModel(lambda cl: cl.velocity_units)
    """(nv,) 1 for rotational velocity coordinates, [`scale`][] for translations."""
    motor_limits = _FromModel(lambda cl: (cl.motors.lower, cl.motors.upper, cl.motors.limited))
    """(lower, upper, limited) of the motors' URDF ranges."""
    motor_bounds = _FromModel(lambda cl: (cl.motors.bound_lower, cl.motors.bound_upper))
    """(lower, upper) that motor values must respect (+-inf where they need not)."""

    def motor_values(self, q: np.ndarray) -> np.ndarray:
        """Motor values [rad or m] at configuration q (angles for continuous motors)."""
        return motors.motor_values(self.closed_loop, q)

    def motor_vector(self, values: object) -> np.ndarray:
        """``values`` as a checked float array in ``name_mot`` order [rad or m]."""
        return motors.motor_vector(self.closed_loop, values)

    # -- limits (rsrkit.core.model.limits) -------------------------------------------------
    joint_limits = _FromModel(
        lambda cl: (cl.joint_limits.q, cl.joint_limits.lower, cl.joint_limits.upper)
    )
    """(idx_q, lower, upper) of the one-dof joints whose URDF gives a finite range that
    limits the pose (not the full turns), and of the balls with a cone (the row of the
    quaternion's w, [cos(theta / 2), 1]): [`rsrkit.core.model.limits`][]."""

    def wrap_velocity(self, dv: np.ndarray) -> np.ndarray:
        """A tangent-space difference with full-turn revolutes' entries in (-pi, pi]."""
        return limits.wrap_velocity(self.closed_loop, dv)

    def wrap(self, q: np.ndarray) -> np.ndarray:
        """q with every full-turn passive revolute brought back into its range."""
        return limits.wrap(self.closed_loop, q)

    def within_limits(self, q: np.ndarray, slack: float = LIMIT_SLACK) -> bool:
        """Every one-dof joint within its URDF range, and every ball with a cone within
        it, up to ``slack`` [rad or m], at q."""
        return limits.within_limits(self.closed_loop, q, slack)

    def limit_violation(self, q: np.ndarray) -> str:
        """The joint furthest outside its limits at q, as text ('' when none is)."""
        return limits.limit_violation(self.closed_loop, q)

    def worst_limit(self, q: np.ndarray) -> tuple[str, float, float, float] | None:
        """(joint, value, lower, upper) of the joint furthest outside its limits, or None."""
        return limits.worst_limit(self.closed_loop, q)

    # -- configurations and frames (rsrkit.core.model.configuration) -----------------------
    def check_configuration(self, q: object, name: str = "q") -> np.ndarray:
        """``q`` as a finite (nq,) array of sane magnitudes; ParameterError otherwise."""
        return configuration.check_configuration(self.closed_loop, q, name)

    def check_tolerance(self, tol: float | None) -> float:
        """A relative closure tolerance (None: [`tolerance`][])."""
        return configuration.check_tolerance(self.closed_loop, tol)

    def check_frames(self, frames: Sequence[str]) -> tuple[str, ...]:
        """Frame names, each checked to exist."""
        return configuration.check_frames(self.closed_loop, frames)

    def frame_placements(
        self, q: np.ndarray, frames: Sequence[str], *, updated: bool = False
    ) -> dict[str, pin.SE3]:
        """World placements of ``frames`` at q (``updated``: ``data`` already holds q's
        forward kinematics)."""
        return configuration.frame_placements(self.closed_loop, q, frames, updated=updated)

    def loop_residual(self, q: object) -> float:
        """Largest loop gap [m], 6d-loop rotation or coupling error [rad] at q."""
        return self.solver.max_error(self.check_configuration(q))

    loop_rows = _FromModel(lambda cl: cl.solver.loop_rows)
    """Number of scalar loop-closure equations."""

    # -- solver structure (rsrkit.core.solve.structure) ------------------------------------
    row_weights = _FromModel(structure.row_weights)
    """(rows,) 1/scale on loop position rows, 1 elsewhere."""
    passive = _FromModel(structure.passive)
    """Generic rank, idle freedoms and redundant rows of the passive block."""
    home_analysis = _FromModel(structure.home_analysis)
    """Conditioning and closed-loop tangent at home (the cold-start predictor)."""

    # -- high-level entry points --------------------------------------------------------------
    def forward_kinematics(
        self,
        motors: Sequence[float] | np.ndarray,
        *,
        q0: np.ndarray | ForwardSolution | None = None,
        frames: Sequence[str] | None = None,
        mode: str | None = None,
        tol: float | None = None,
        max_iter: int = 30,
        raise_on_failure: bool = True,
        check_singularity: bool = True,
        predict: bool = True,
    ) -> ForwardSolution:
        """Close the loops with the motors at ``motors`` [rad or m, ``name_mot`` order].

        See [`rsrkit.core.solve.options.FKOptions`][] for the options and
        [`rsrkit.core.solve.forward.forward_kinematics`][] for the solve.
        """
        # A plain call (every option the default's very value: a loop over poses) takes
        # DEFAULT_OPTIONS instead of building a named tuple, 0.2 us of a 5 us call.
        d = DEFAULT_OPTIONS
        plain = (
            q0 is None
            and frames is None
            and mode is None
            and tol is None
            and max_iter.__class__ is int
            and max_iter == d.max_iter
            and raise_on_failure is d.raise_on_failure
            and check_singularity is d.check_singularity
            and predict is d.predict
        )
        options = (
            DEFAULT_OPTIONS
            if plain
            else FKOptions(
                q0, frames, mode, tol, max_iter, raise_on_failure, check_singularity, predict
            )
        )
        cl = self.closed_loop
        return forward_kinematics(cl, motors, options, cl.family.solution)

    def forward_kinematics_batch(
        self,
        motor_rows: Sequence[Sequence[float]] | np.ndarray,
        *,
        warm: bool | None = None,
        q0: np.ndarray | ForwardSolution | None = None,
        frames: Sequence[str] | None = None,
        mode: str | None = None,
        tol: float | None = None,
        max_iter: int = 30,
        check_singularity: bool = True,
        predict: bool = True,
        threads: int | None = None,
    ) -> ForwardBatch:
        """Forward kinematics of many motor vectors (rows [rad or m]) in one call: a
        trajectory warm-chained (``warm=True``) or independent samples spread over the
        cores (``warm=False``); by default the faster of the two for these rows. See
        [`rsrkit.core.solve.batch.forward_kinematics_batch`][]."""
        options = FKOptions(q0, frames, mode, tol, max_iter, False, check_singularity, predict)
        return forward_kinematics_batch(
            self.closed_loop, motor_rows, options, warm=warm, threads=threads
        )

    def inverse_kinematics(
        self,
        targets: Mapping[str, pin.SE3 | Sequence[float] | FrameTarget],
        *,
        q0: np.ndarray | ForwardSolution | None = None,
        mode: str | None = None,
        tol: float = 1e-10,
        max_iter: int = 100,
    ) -> InverseSolution:
        """Motor values that bring frames to targets: ``{frame: pin.SE3}`` for a full pose,
        ``{frame: (x, y, z)}`` for a position [m, world]. See
        [`rsrkit.core.solve.inverse.inverse_kinematics`][]."""
        return inverse_kinematics(
            self.closed_loop, targets, q0=q0, mode=mode, tol=tol, max_iter=max_iter
        )

    def dof(self, q: np.ndarray | None = None, platform: str | None = None) -> MobilityReport:
        """The DOF analysis (mobility, platform DOF and motion type, actuation, Grübler,
        singularity measures) at closed q (default home)."""
        return mobility(self.closed_loop, q, platform=platform)

    def show(self, q: np.ndarray | None = None, *, open_browser: bool = False):
        """Display q (default home) in meshcat and return Pinocchio's ``MeshcatVisualizer``.

        The meshcat server listens on 127.0.0.1 only; ``viz.viewer.url()`` is its page.
        It exits with this process (however it ends); to stop it sooner:
        ``rsrkit._compat.meshcat.stop_server(viz.viewer)``.
        """
        from .._compat.meshcat import pinocchio_visualizer

        q = self.q0 if q is None else self.check_configuration(q)
        if self.resources is not None:  # the loader's rule (rsrkit.core.io.resources)
            self.resources.check_geometry(self.visual_model, self.collision_model, where=self.name)
        viz = pinocchio_visualizer(self.model, self.collision_model, self.visual_model)
        viz.display(q)
        if open_browser:
            viz.viewer.open()
        return viz
