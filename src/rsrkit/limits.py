"""Size limits on what rsrkit reads, builds and computes, in one place.

Past a limit rsrkit raises one [`RsrkitError`][] that names the value
and the limit, instead of hanging or exhausting memory. Each limit says why it is where
it is.
"""

from __future__ import annotations

__all__ = [
    "FULL_TURN_TOLERANCE",
    "LIMIT_TOLERANCE",
    "MAX_CSV_BYTES",
    "MAX_CSV_ROWS",
    "MAX_ERROR_CHARS",
    "MAX_HEIGHT_BANDS",
    "MAX_LAYERS",
    "MAX_LINKS",
    "MAX_MAGNITUDE",
    "MAX_MODEL_MESH_BYTES",
    "MAX_NV",
    "MAX_PLOT_FRAMES",
    "MAX_RESOURCE_BYTES",
    "MAX_SIDECAR_BYTES",
    "MAX_SIMULATION_STEPS",
    "MAX_SLICE_SAMPLES",
    "MAX_SOLVER_ITERATIONS",
    "MAX_TREE_DEPTH",
    "MAX_URDF_BYTES",
    "MAX_WORKSPACE_SAMPLES",
    "MAX_XML_ATTRIBUTES",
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
#: Deepest kinematic tree of a URDF (joints from the root to a leaf). Pinocchio 4.1's URDF
#: parser recurses once per level, about 2.2 KB of C stack each (measured: a chain of 3 700
#: links overflows the 8 MiB main-thread stack with a segmentation fault, 1 000 a 2 MiB
#: one, 500 a 1 MiB one); 500 levels take about 1.1 MB. Real robots need well under 100
#: (a 16-layer 3-RSR stack: 18).
MAX_TREE_DEPTH = 500
#: Most attributes of one XML element (URDF, SDF, Collada). URDF elements have at most
#: 7; Pinocchio's parser is quadratic in them (20 000 take 1.2 s, 200 000 minutes).
MAX_XML_ATTRIBUTES = 256
#: Most velocity coordinates of a model. Pinocchio 4.1's ``Data`` grows as nv^3: 40 to 64
#: nv^3 bytes (measured, benchmarks/hostile_inputs.py: nv 100 -> 37 MiB resident and 68 MB
#: peak, nv 200 -> 0.5 GB peak, nv 600 -> 13 GB), so this keeps one ``Data`` under
#: about 0.5 GB (the 3-RSR stacks: 12 per layer, 1.1 GB at 20 layers, 7 GB at 40).
MAX_NV = 200
#: Most layers of a generated 3-RSR stack (12 velocity coordinates per layer).
MAX_LAYERS = MAX_NV // 12
#: Largest mesh or texture file a model may name [bytes]. Pinocchio loads every mesh
#: into coal with an OBBRSS tree, about 15 bytes of memory per byte of a binary STL
#: (measured: a 20 MB STL sphere adds 308 MB and 8 s to a load, a 50 MB one 0.8-1.1 GB
#: and 40 s), and pages embed the bytes; example-robot-data's largest mesh is 28.8 MB
#: (go1's trunk.dae, a text format: fewer triangles per byte). So one mesh costs at most
#: about 0.5 GB.
MAX_RESOURCE_BYTES = 32 * 2**20
#: Most bytes of all the distinct mesh files of one model together (the same cost, summed:
#: about 2 GB of memory at the limit for binary STL). example-robot-data's largest total
#: is 64 MB (b1-z1, Collada).
MAX_MODEL_MESH_BYTES = 128 * 2**20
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
#: How far short of 2 pi a revolute's range may span and still be a full turn [rad]: CAD
#: exports write pi with 4 to 6 digits (+-3.14159 spans 2 pi - 5.3e-6, +-3.1415 spans
#: 2 pi - 1.9e-4), and no designed stop leaves a gap of 0.06 degrees. A full turn's angle
#: only matters modulo 2 pi: its range is no limit, it only chooses the representative
#: ([`rsrkit.core.model.limits.wrap`][]).
FULL_TURN_TOLERANCE = 1e-3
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
