"""Reading, checking and writing model files: URDF, the loop sidecar, model folders."""

__all__: list[str] = []
