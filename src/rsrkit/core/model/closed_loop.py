"""The closed-loop model: the plain, frozen data every solver and analysis takes."""

from __future__ import annotations

import threading
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Protocol

import numpy as np
import pinocchio as pin

from ...errors import ModelFormatError
from ..loops import Actuation, JointCoupling, LoopClosure
from .configuration import (
    Coordinates,
    check_singular_rcond,
    coordinates,
    relative_tolerance,
    velocity_units,
)
from .family import GENERIC, Family
from .limits import FullTurns, JointLimits, full_turns, joint_limits, wrap
from .motors import MotorMap, motor_map

if TYPE_CHECKING:
    from ..solve.closure import LoopSolver

__all__ = ["ClosedLoopModel", "HasClosedLoop", "ModelLike", "closed_loop_model", "closed_loop_of"]


@dataclass(frozen=True, eq=False)
class ClosedLoopModel:
    """A closed-loop mechanism as its algorithms see it (frozen; compared by identity).

    The solvers ([`rsrkit.core.solve`][]) take this and options, never the
    [`Mechanism`][] facade; what is expensive to derive (the
    passive structure, the home analysis, the native engine) is built once per model by
    cached builders keyed by it ([`rsrkit.core.solve.structure.structure_of`][]).

    Attributes:
        name: the mechanism's name (error messages use it).
        model: the kinematic tree (``pin.Model``, loaded with ``mimic=False``).
        closures: the loop closures (cut joints).
        couplings: joint couplings (URDF ``<mimic>`` tags) as constraint rows.
        actuation: the motors (``name_mot``), in order.
        q0: a closed home configuration (read-only).
        scale: the mechanism's size [m] (span of its joint origins at home).
        tolerance: closure tolerance relative to ``scale``.
        respect_limits: whether solutions must keep every joint within its URDF limits.
        singular_rcond: reciprocal condition of the passive block below which an answer
            is singular.
        end_effectors: frames whose placements FK returns by default.
        end_effectors_given: whether the model's author named ``end_effectors`` (False:
            the default rule found them,
            [`default_end_effectors`][rsrkit.core.analysis.end_effector.default_end_effectors]);
            the platform rule takes given ones.
        family: the family's plug-ins (modes, predictor, seeds; [`Family`][]).
        solver: the constraint set and its workspace ([`LoopSolver`][]: constraint
            models and datas over ``data``) of the calling thread: the model's own in the
            thread that built it, one of its own in any other (built on first use), so
            that threads sharing a mechanism never share a workspace.
        data: the ``pin.Data`` the calling thread's solver works in.
        motors: the motor map (indices, units, limits, bounds).
        joint_limits: the finite ranges of the one-dof joints.
        full_turns: the passive revolutes that wrap modulo 2 pi.
        coordinates: how magnitudes of q are checked.
        velocity_units: (nv,) 1 for rotations, ``scale`` for translations.
    """

    name: str
    model: pin.Model
    closures: tuple[LoopClosure, ...]
    couplings: tuple[JointCoupling, ...]
    actuation: Actuation
    q0: np.ndarray
    scale: float
    tolerance: float
    respect_limits: bool
    singular_rcond: float
    end_effectors: tuple[str, ...]
    family: Family
    own_solver: LoopSolver
    motors: MotorMap
    joint_limits: JointLimits
    full_turns: FullTurns
    coordinates: Coordinates
    velocity_units: np.ndarray
    end_effectors_given: bool = False
    # the thread that built the model (it uses ``own_solver``) and the other threads'
    # workspaces: Python-side solves on a mechanism shared by threads gave wrong answers
    _owner: int = field(default_factory=threading.get_ident, init=False, repr=False)
    _threads: threading.local = field(default_factory=threading.local, init=False, repr=False)

    @property
    def solver(self) -> LoopSolver:
        """The calling thread's loop solver and workspace (Attributes)."""
        if threading.get_ident() == self._owner:
            return self.own_solver
        solver = getattr(self._threads, "solver", None)
        if solver is None:
            solver = self._threads.solver = self.own_solver.fresh()
        return solver

    @property
    def data(self) -> pin.Data:
        """The ``pin.Data`` of the calling thread's solver."""
        return self.solver.data

    @property
    def nq(self) -> int:
        return self.model.nq

    @property
    def nv(self) -> int:
        return self.model.nv

    @property
    def platform(self) -> str | None:
        """The family's platform frame (None: a rule picks one)."""
        return self.family.platform

    @property
    def designed_mode(self) -> str | None:
        """The assembly mode FK returns by default (None without a classifier)."""
        return self.family.designed_mode

    def with_workspace(self, solver: LoopSolver) -> ClosedLoopModel:
        """The same model over another workspace (``solver`` and its ``data``): for
        another thread."""
        return replace(self, own_solver=solver)


def closed_loop_model(
    *,
    name: str,
    model: pin.Model,
    closures: Sequence[LoopClosure],
    couplings: Sequence[JointCoupling],
    actuation: Actuation,
    q0: np.ndarray,
    scale: float,
    solver: LoopSolver,
    tolerance: float,
    respect_limits: bool,
    singular_rcond: float,
    end_effectors: Sequence[str],
    family: Family = GENERIC,
) -> ClosedLoopModel:
    """A checked [`ClosedLoopModel`][] with its cheap derived data (motor map, limits,
    wrap data, coordinate bounds); ``end_effectors`` empty: none given (the caller fills
    in the default rule's)."""
    if model.nv == 0:  # the solvers and analyses assume one moving joint at least
        raise ModelFormatError(
            f"{name} has no moving joint (nv = 0): it is one rigid body, with nothing to "
            "solve or analyse"
        )
    respect = bool(respect_limits)
    scale = float(scale)
    turns = full_turns(model, actuation, couplings)
    cl = ClosedLoopModel(
        name=name,
        model=model,
        closures=tuple(closures),
        couplings=tuple(couplings),
        actuation=actuation,
        q0=np.array(q0, dtype=float),
        scale=scale,
        tolerance=relative_tolerance(tolerance),
        respect_limits=respect,
        singular_rcond=check_singular_rcond(singular_rcond),
        end_effectors=tuple(end_effectors),
        end_effectors_given=bool(end_effectors),
        family=family,
        own_solver=solver,
        motors=motor_map(model, actuation, scale, respect),
        joint_limits=joint_limits(model, turns),
        full_turns=turns,
        coordinates=coordinates(model, scale),
        velocity_units=velocity_units(model, scale),
    )
    home = np.array(wrap(cl, cl.q0), dtype=float)  # the home's representative
    home.setflags(write=False)
    return replace(cl, q0=home)


class HasClosedLoop(Protocol):
    """Anything that holds a closed-loop model (the ``Mechanism`` facade)."""

    @property
    def closed_loop(self) -> ClosedLoopModel: ...


#: What the analysis and dynamics functions take: a model, or a facade holding one.
ModelLike = ClosedLoopModel | HasClosedLoop


def closed_loop_of(mechanism: ModelLike) -> ClosedLoopModel:
    """The closed-loop model of ``mechanism`` (a facade's ``closed_loop``, or the model
    itself): the one place where functions below the facade accept a facade."""
    return mechanism if isinstance(mechanism, ClosedLoopModel) else mechanism.closed_loop
