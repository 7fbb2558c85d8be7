"""How far a closed configuration is from a forward-kinematic singularity.

With the motors held, the loops (and couplings) fix the passive joints when the
constraint Jacobian restricted to the passive velocity columns has full column
rank; its smallest singular value sigma_min drops to zero at a singularity, where
the platform gains a motion the motors do not control.
"""

from __future__ import annotations

import numpy as np

from ..mechanism import Mechanism


def passive_singular_values(mech: Mechanism, q: np.ndarray) -> np.ndarray:
    """Singular values (descending) of d(loop and coupling residuals)/d(passive v) at q
    [m/rad for revolute columns, dimensionless for the floating bases' translations]."""
    jacobian = mech.solver.constraint_jacobian(mech.check_configuration(q))
    return np.linalg.svd(jacobian[:, mech.passive_v], compute_uv=False)
