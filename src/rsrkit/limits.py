"""Size limits on what rsrkit reads, builds and computes, in one place.

Past a limit rsrkit raises one :class:`~rsrkit.errors.RsrkitError` that names the value
and the limit, instead of hanging or exhausting memory. Each limit says why it is where
it is.
"""

from __future__ import annotations

__all__ = [
    "LIMIT_TOLERANCE",
    "MAX_CSV_BYTES",
    "MAX_CSV_ROWS",
    "MAX_ERROR_CHARS",
    "MAX_HEIGHT_BANDS",
    "MAX_LAYERS",
    "MAX_LINKS",
    "MAX_MAGNITUDE",
    "MAX_NV",
    "MAX_PLOT_FRAMES",
    "MAX_RESOURCE_BYTES",
    "MAX_SIDECAR_BYTES",
    "MAX_SIMULATION_STEPS",
    "MAX_SLICE_SAMPLES",
    "MAX_SOLVER_ITERATIONS",
    "MAX_URDF_BYTES",
    "MAX_WORKSPACE_SAMPLES",
    "MAX_YAML_DEPTH",
    "MAX_YAML_NODES",
]

#: Largest robot.urdf read [bytes] (the biggest robots of example-robot-data are < 1 MB).
MAX_URDF_BYTES = 32 * 2**20
#: Largest robot.yaml read [bytes].
MAX_SIDECAR_BYTES = 2**20
#: Deepest nesting of lists and mappings in robot.yaml (the format needs 2).
MAX_YAML_DEPTH = 32
#: Most YAML nodes in robot.yaml; aliases are refused outright (an alias bomb).
MAX_YAML_NODES = 100_000
#: Most links (and joints) of a URDF.
MAX_LINKS = 5_000
#: Most velocity coordinates of a model. Pinocchio 4.1's ``Data`` grows as nv^3: 40 to 64
#: nv^3 bytes (measured, benchmarks/hostile_inputs.py: nv 100 -> 37 MiB resident and 68 MB
#: peak, nv 200 -> 0.5 GB peak, nv 600 -> 13 GB), so this keeps one ``Data`` under
#: about 0.5 GB (the 3-RSR stacks: 12 per layer, 1.1 GB at 20 layers, 7 GB at 40).
MAX_NV = 200
#: Most layers of a generated 3-RSR stack (12 velocity coordinates per layer).
MAX_LAYERS = MAX_NV // 12
#: Largest mesh or texture file a model may name [bytes]; meshes end up in pages.
MAX_RESOURCE_BYTES = 256 * 2**20
#: Most samples of a workspace sweep (memory ~0.3 KB per sample).
MAX_WORKSPACE_SAMPLES = 10_000_000
#: Most height bands of a workspace report.
MAX_HEIGHT_BANDS = 100_000
#: Most grid points per axis of a workspace slice (the grid has samples^2 points).
MAX_SLICE_SAMPLES = 1_000
#: Most samples along a plotted sweep.
MAX_PLOT_FRAMES = 100_000
#: Most time steps of a simulated trajectory. Every step is kept (configurations,
#: torques, errors: about 0.8 KB a step for the double layer), so this caps the
#: memory of one run near 1 GB.
MAX_SIMULATION_STEPS = 1_000_000
#: Most rows of a trajectory CSV.
MAX_CSV_ROWS = 1_000_000
#: Largest trajectory CSV [bytes].
MAX_CSV_BYTES = 256 * 2**20
#: Longest error message printed by the command line [characters].
MAX_ERROR_CHARS = 2_000
#: How far a joint or motor value may lie outside its URDF limits and still count as
#: within [rad, or mechanism sizes for prismatic joints]: a motor value up to this far out
#: is taken as on the limit (clamped), further out it is refused; a solution's joints must
#: be within their limits to this tolerance. It equals the tolerance to which a solution's
#: motors match the request (docs/solvers.md), so clamping never moves a motor further.
LIMIT_TOLERANCE = 1e-10
#: Largest magnitude of a joint coordinate or motor value [rad, or mechanism sizes for
#: translations]: 2^10 = 1024 (163 turns). A double's spacing there is 2.3e-13 of a unit,
#: 40 times below the default closure tolerance (1e-11); further out the loops could not
#: be closed to it. Beyond it a warm start's revolutes that wrap (a full-turn range or no
#: limits) are reduced modulo 2 pi; any other value is refused, naming it.
MAX_MAGNITUDE = 1024.0
#: Largest iteration budget of one corrector solve (``max_iter``): the default is 30 and
#: Newton converges in under 10 where it converges at all; a continuation runs at most
#: (motor span / 0.2 rad) steps of this budget each, which this keeps bounded.
MAX_SOLVER_ITERATIONS = 10_000
