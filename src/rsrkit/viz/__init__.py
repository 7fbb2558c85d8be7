"""Seeing mechanisms: meshcat scenes and viewers, offline pages, plots."""

__all__: list[str] = []
