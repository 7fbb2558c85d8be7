"""Position-servo gains, motor armature and joint damping for an MJCF export.

Each motor's servo is a critically damped second-order system about the inertia the motor
drives through the closed chain, the reflected inertia I_i = (T^T M T)_ii at home (M the
tree's joint-space inertia, T = dq/d(motors) the closed-loop tangent), plus the motor's
armature a_i (its rotor inertia): kp_i = omega^2 (I_i + a_i), kv_i = 2 zeta omega (I_i + a_i).
The same natural frequency omega then holds for every motor of every robot, whatever its
size.

The armature is not optional in practice: MuJoCo's loop constraints are soft, so at high
frequency a servo sees only its own joint's inertia (M_ii + a_i), not the whole chain; with
a light first link (the 3-RSR's 7 g input links: M_ii ~ 2e-6 kg m^2 against I_i ~ 6e-3) the
explicit position feedback then oscillates at sqrt(kp / M_ii) ~ 1/dt and diverges. The
default armature is the matched rotor, a_i = I_i (the gearing that minimises the motor's
torque for a given acceleration), which keeps that local frequency below sqrt(2) omega.

Joint damping is the robot's own viscous damping, ``model.damping`` (URDF ``<dynamics
damping>``, SDF ``<damping>``, MJCF ``damping``: the damping rsrkit's simulation applies,
checked by [`viscous_damping`][rsrkit.core.dynamics.damping.viscous_damping]), plus a
numerical aid that only makes the motion die out (it does no work at rest): ``rate * M_jj``
per degree of freedom (the inertia of the subtree about that joint), or a fixed value
instead of ``rate * M_jj`` when one is asked for. The fixed value replaces the aid only,
never the robot's own damping; ``rate = 0`` (or a fixed 0) writes exactly the robot's own.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..core.dynamics.damping import viscous_damping

if TYPE_CHECKING:
    from ..core.mechanism import Mechanism

__all__ = ["ServoGains", "joint_damping", "reflected_inertia", "servo_gains"]

#: Floor of a reflected inertia, relative to the largest motor's (a motor that drives
#: nothing still gets a stiff-enough servo).
_INERTIA_FLOOR = 1e-6
#: Absolute floor [kg m^2 or kg] when every motor drives a massless chain.
_INERTIA_MIN = 1e-9


@dataclass(frozen=True)
class ServoGains:
    """Per-motor servo gains, in ``name_mot`` order.

    Attributes:
        inertia: reflected inertia at home [kg m^2, or kg for prismatic motors].
        armature: rotor inertia written on each motor joint [kg m^2 or kg].
        kp: stiffness [N m/rad or N/m].
        kv: damping [N m s/rad or N s/m].
    """

    inertia: np.ndarray
    armature: np.ndarray
    kp: np.ndarray
    kv: np.ndarray


def _mass_matrix(mech: Mechanism, q: np.ndarray) -> np.ndarray:
    data = mech.model.createData()
    M = np.array(pin.crba(mech.model, data, q))
    return np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle


def reflected_inertia(mech: Mechanism) -> np.ndarray:
    """(motors,) diagonal of T^T M T at home [kg m^2 or kg]."""
    T = mech.home_analysis.tangent
    M = _mass_matrix(mech, mech.q0)
    return np.einsum("vi,vw,wi->i", T, M, T)


def servo_gains(
    mech: Mechanism,
    frequency: float,
    damping_ratio: float,
    armature: float | None = None,
    kp: float | None = None,
    kv: float | None = None,
) -> ServoGains:
    """Gains of each motor's position servo (module docstring). ``armature`` None: the
    matched rotor a_i = I_i; a number: that rotor inertia on every motor. A given ``kp`` /
    ``kv`` replaces the derived value on every motor."""
    inertia = reflected_inertia(mech)
    floor = max(_INERTIA_MIN, _INERTIA_FLOOR * float(inertia.max(initial=0.0)))
    inertia = np.maximum(inertia, floor)
    rotor = inertia.copy() if armature is None else np.full(inertia.size, float(armature))
    moved = inertia + rotor
    stiffness = frequency**2 * moved if kp is None else np.full(inertia.size, float(kp))
    if kv is not None:
        damping = np.full(inertia.size, float(kv))
    elif kp is None:
        damping = 2.0 * damping_ratio * frequency * moved
    else:  # critical damping of the given stiffness on the same inertia
        damping = 2.0 * damping_ratio * np.sqrt(stiffness * moved)
    return ServoGains(inertia, rotor, stiffness, damping)


def joint_damping(mech: Mechanism, rate: float, fixed: float | None = None) -> np.ndarray:
    """(nv,) viscous damping per degree of freedom [N m s/rad or N s/m]: the robot's own
    ``model.damping`` plus the aid, ``rate * M_jj`` at home or, ``fixed`` given, that value
    on every degree of freedom (module docstring).

    Raises ParameterError for a negative or non-finite ``model.damping`` entry, naming its
    joint.
    """
    own = viscous_damping(mech)
    if fixed is not None:
        aid = np.full(mech.nv, float(fixed))
    else:
        aid = rate * np.diag(_mass_matrix(mech, mech.q0))
    return own + aid if own.any() else aid  # undamped: the aid's very bits (-0.0 kept)
