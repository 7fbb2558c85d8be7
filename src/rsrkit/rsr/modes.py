"""Assembly modes of a 3-RSR stack: which one a configuration is in.

One set of inputs beta admits several closed configurations. The designed mode is the
mirror one (DESIGN.md section 1): each platform is the mirror image of its base in the
knee plane, which for equal radii is exactly "every platform-side revolute of a leg is
at minus that leg's input". Since three non-collinear knees fix a rigid platform, that
joint-space test identifies the mode.
"""

from __future__ import annotations

import numpy as np

from ..core.mechanism import Mechanism

DESIGNED = "designed"
OTHER = "other"
UNCLASSIFIED = "unclassified"

#: Largest |passive + input| [rad] still counted as the designed mode.
MODE_TOLERANCE = 1e-6


def classifiable(mech: Mechanism) -> bool:
    """True for rsrkit stacks with equal radii, whose designed mode has the mirror test."""
    return bool(mech.layers) and mech.design is not None and mech.design.layer.equal_radii


_COS_TOLERANCE = float(np.cos(MODE_TOLERANCE))


def assembly_mode(mech: Mechanism, q: np.ndarray) -> str:
    """``designed``, ``other``, or ``unclassified`` (robots without the mirror test)."""
    if not classifiable(mech):
        return UNCLASSIFIED
    # cos(passive + input) >= cos(tol): |passive + input| <= tol modulo 2 pi.
    aligned = np.cos(q[mech.layer_passive_q] + q[mech.layer_input_q]).min() >= _COS_TOLERANCE
    return DESIGNED if aligned else OTHER
