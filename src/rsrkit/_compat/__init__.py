"""Workarounds for the libraries rsrkit stands on, one module per library."""

__all__: list[str] = []
