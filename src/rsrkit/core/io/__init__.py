"""Reading and writing robot descriptions (URDF + loop sidecar, and conversions into them)."""
