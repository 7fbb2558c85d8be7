"""Screw theory and Jacobian-rank analysis of closed-loop mechanisms."""

__all__: list[str] = []
