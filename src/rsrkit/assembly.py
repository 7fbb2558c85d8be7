"""Assembly modes of a 3-RSR stack: which one a configuration is in, and a seed for it.

One set of inputs beta admits several closed configurations. The designed mode is the
mirror one (DESIGN.md section 1): each platform is the mirror image of its base in the
knee plane, which for equal radii is exactly "every platform-side revolute of a leg is
at minus that leg's input". Since three non-collinear knees fix a rigid platform, that
joint-space test identifies the mode.
"""

from __future__ import annotations

import numpy as np

from .mechanism import Mechanism

DESIGNED = "designed"
OTHER = "other"
UNCLASSIFIED = "unclassified"

#: Largest |passive + input| [rad] still counted as the designed mode.
MODE_TOLERANCE = 1e-6


def classifiable(mech: Mechanism) -> bool:
    """True for rsrkit stacks with equal radii, whose designed mode has the mirror test."""
    return bool(mech.layers) and mech.design is not None and mech.design.layer.equal_radii


def _wrap(angle: np.ndarray) -> np.ndarray:
    return (angle + np.pi) % (2.0 * np.pi) - np.pi


def mode_deviation(mech: Mechanism, q: np.ndarray) -> float:
    """Largest |passive_i + input_i| over all legs [rad] (0 in the designed mode)."""
    if not mech.layers:
        return 0.0
    return float(np.abs(_wrap(q[mech.layer_passive_q] + q[mech.layer_input_q])).max())


_COS_TOLERANCE = float(np.cos(MODE_TOLERANCE))


def assembly_mode(mech: Mechanism, q: np.ndarray) -> str:
    """``designed``, ``other``, or ``unclassified`` (robots without the mirror test)."""
    if not classifiable(mech):
        return UNCLASSIFIED
    # cos(passive + input) >= cos(tol): |passive + input| <= tol modulo 2 pi.
    aligned = np.cos(q[mech.layer_passive_q] + q[mech.layer_input_q]).min() >= _COS_TOLERANCE
    return DESIGNED if aligned else OTHER


def layer_inputs(mech: Mechanism, motors: np.ndarray) -> list[np.ndarray]:
    """Input angles of every layer in the designed mode, from the motor values [rad].

    In a coupled stack each layer above the first repeats the first layer's inputs
    (beta'_i = beta_i); an uncoupled stack takes three motors per layer.
    """
    n = len(mech.layers)
    if mech.design is not None and mech.design.coupled:
        return [motors[:3]] * n
    return [motors[3 * k : 3 * k + 3] for k in range(n)]


def seed_designed_mode(mech: Mechanism, q: np.ndarray, motors: np.ndarray) -> np.ndarray:
    """q with every input and passive revolute set to its designed-mode value.

    Platforms keep their pose from q; the closure solve then only has to move them.
    """
    q = q.copy()
    for layer, beta in zip(mech.layers, layer_inputs(mech, motors), strict=True):
        q[list(layer.input_q)] = beta
        q[list(layer.passive_q)] = -beta
    return q
