"""The 3-RSR stack's calibration parameters as directions in its URDF joints' placements.

Two sets (docs/calibration.md), both per layer n (prefix ``l<n>_``, as the joints):

- ``design``: the layer's ``base_radius`` (its three input revolutes, on the base or,
  above layer 1, on the platform below), ``link_length`` (both links of every leg: the
  six knee frames) and ``platform_radius`` (its three platform-side revolutes);
- ``legs``: per leg i its deviations, ``leg<i>_base_radius`` and ``leg<i>_base_angle``
  (the input revolute moved along u_i, and rotated about the layer base's z axis),
  ``leg<i>_lower_link`` and ``leg<i>_upper_link`` (its knee frames),
  ``leg<i>_zero`` (the input's zero offset: the motor's, or above layer 1 in a coupled
  stack the coupling's) and ``leg<i>_platform_radius``.

The link lengths move the knee frames, which hang from fixed URDF joints
(``closedloop<k>_A_fixed``, ``_B_fixed``): Pinocchio makes them frames, and the
calibration core moves such a fixed joint's origin as it does a joint's
([`rsrkit.core.calibration.parameters`][]). ``links=False`` leaves them out.

Every direction is what the generator ([`rsrkit.rsr.generator`][]) does to the joint
placements when that dimension changes (tests/test_calibration_rsr_directions.py checks it
by regenerating): the revolutes sit at ``anchor_placement(i, r)`` (position r u_i, y axis
t_i) and the knees at (-l, 0, 0) in the link's joint frame. A design parameter's
directions are the sum of its legs' directions, so the two sets are never combined.
"""

from __future__ import annotations

import numpy as np

from ..core.calibration.parameters import Parameter, ParameterSet, PlacementDirection
from ..errors import UnknownNameError
from .layout import LayerNames, LegNames, radial, stack_names
from .parameters import StackDesign

__all__ = ["CALIBRATION_SETS", "calibration_parameters", "design_parameters", "leg_parameters"]

#: The parameter sets of a 3-RSR stack, by name.
CALIBRATION_SETS: tuple[str, ...] = ("design", "legs")

_Z = np.array([0.0, 0.0, 1.0])
_ZERO3 = np.zeros(3)


def _translation(joint: str, direction: np.ndarray) -> PlacementDirection:
    """The joint's origin moved along ``direction`` (in its parent's frame)."""
    return PlacementDirection(joint, np.concatenate([direction, _ZERO3]), "parent")


def _base_radius(leg: LegNames, i: int) -> PlacementDirection:
    # anchor_placement(i, R) = (R u_i, [u_i t_i z]): dR moves it along u_i
    return _translation(leg.input_joint, radial(i))


def _platform_radius(leg: LegNames, i: int) -> PlacementDirection:
    return _translation(leg.passive_joint, radial(i))


def _base_angle(leg: LegNames) -> PlacementDirection:
    # a leg at azimuth a_i + da is the anchor rotated by da about the base's z axis
    # (through the base centre, the origin of the parent frame): exact, not first order
    return PlacementDirection(leg.input_joint, np.concatenate([_ZERO3, _Z]), "parent")


def _knee(frame: str) -> PlacementDirection:
    # the knee frame sits at (-l, 0, 0) in the link's joint frame: dl moves it along -x
    return PlacementDirection(f"{frame}_fixed", np.array([-1.0, 0.0, 0.0, 0.0, 0.0, 0.0]), "local")


def _zero(leg: LegNames) -> PlacementDirection:
    # placement exp(a y) R_y(q) = placement R_y(q + a): the revolute's zero moved by a
    return PlacementDirection(leg.input_joint, np.array([0.0, 0.0, 0.0, 0.0, 1.0, 0.0]), "local")


def _layers(design: StackDesign) -> tuple[LayerNames, ...]:
    return stack_names(design.layers)


def design_parameters(design: StackDesign, *, links: bool = True) -> ParameterSet:
    """Per layer: ``base_radius`` [m], ``link_length`` [m] (unless not ``links``) and
    ``platform_radius`` [m]."""
    out: list[Parameter] = []
    for layer in _layers(design):
        p = layer.platform_link.removesuffix("platform")
        legs = list(enumerate(layer.legs))
        knees = [d for _, leg in legs for d in (_knee(leg.frame_a), _knee(leg.frame_b))]
        out.append(
            Parameter(f"{p}base_radius", "m", tuple(_base_radius(leg, i) for i, leg in legs))
        )
        if links:
            out.append(Parameter(f"{p}link_length", "m", tuple(knees)))
        out.append(
            Parameter(
                f"{p}platform_radius", "m", tuple(_platform_radius(leg, i) for i, leg in legs)
            )
        )
    return ParameterSet(tuple(out))


def leg_parameters(design: StackDesign, *, links: bool = True) -> ParameterSet:
    """Per leg of every layer: its base radius and angle, both link lengths (unless not
    ``links``), the input's zero offset and its platform radius [m, rad]."""
    out: list[Parameter] = []
    for layer in _layers(design):
        p = layer.platform_link.removesuffix("platform")
        for i, leg in enumerate(layer.legs):
            q = f"{p}leg{leg.leg}_"
            out += [
                Parameter(f"{q}base_radius", "m", (_base_radius(leg, i),)),
                Parameter(f"{q}base_angle", "rad", (_base_angle(leg),)),
            ]
            if links:
                out += [
                    Parameter(f"{q}lower_link", "m", (_knee(leg.frame_a),)),
                    Parameter(f"{q}upper_link", "m", (_knee(leg.frame_b),)),
                ]
            out += [
                Parameter(f"{q}zero", "rad", (_zero(leg),)),
                Parameter(f"{q}platform_radius", "m", (_platform_radius(leg, i),)),
            ]
    return ParameterSet(tuple(out))


def calibration_parameters(design: StackDesign, name: str, *, links: bool = True) -> ParameterSet:
    """The parameter set ``name`` (one of [`CALIBRATION_SETS`][]) of a stack."""
    if name == "design":
        return design_parameters(design, links=links)
    if name == "legs":
        return leg_parameters(design, links=links)
    raise UnknownNameError(
        f"unknown 3-RSR parameter set {name!r}; valid sets: {', '.join(CALIBRATION_SETS)}"
    )
