"""The generic layer: any closed-loop mechanism given as a URDF tree plus loop closures.

- :mod:`~rsrkit.core.loops`: loop closures, couplings, actuation, Pinocchio constraints.
- :mod:`~rsrkit.core.mechanism`: the :class:`Mechanism` users hold.
- :mod:`~rsrkit.core.io`: reading and checking URDF, sidecars and model folders.
- :mod:`~rsrkit.core.solve`: loop closure, forward and inverse kinematics.
- :mod:`~rsrkit.core.analysis`: screws, mobility, singularities.
- :mod:`~rsrkit.core.dynamics`: constrained dynamics.

Nothing here imports the 3-RSR family (:mod:`rsrkit.rsr`).
"""

from .mechanism import Mechanism

__all__ = ["Mechanism"]
