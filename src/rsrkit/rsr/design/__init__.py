"""Design synthesis of coupled 3-RSR stacks: choose R, l and the layer count for a task.

``space`` (bounds, envelope, candidate checks), ``objectives`` (what is measured, units),
``evaluate`` (one candidate: what a Dask worker runs), ``search`` (NSGA-II on Dask),
``export`` (a chosen design as a model folder).
"""

__all__: list[str] = []
