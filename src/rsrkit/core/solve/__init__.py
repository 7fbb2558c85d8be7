"""Closing the loops: the correctors, forward and inverse kinematics."""

__all__: list[str] = []
