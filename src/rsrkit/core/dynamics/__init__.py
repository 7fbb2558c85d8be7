"""Constrained dynamics of closed-loop mechanisms."""

__all__: list[str] = []
