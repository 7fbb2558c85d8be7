"""Calibration: identify a built mechanism's geometry from measurements (stub until
calcore's core lands: only the parameter types)."""

from .parameters import Parameter, ParameterSet, PlacementDirection

__all__ = ["Parameter", "ParameterSet", "PlacementDirection"]
