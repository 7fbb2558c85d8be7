"""Screw axes listed in a YAML or JSON file (``rsrkit view --screws-file``)."""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from ...errors import ModelFormatError, ParameterError
from ...limits import MAX_SIDECAR_BYTES
from ..analysis.screw_axes import ScrewAxis, screw_axes_from_data
from .files import read_bounded
from .sidecar import safe_yaml

__all__ = ["read_screw_axes"]


def read_screw_axes(path: str | Path) -> list[ScrewAxis]:
    """Screw axes from a YAML or JSON file holding a list of mappings."""
    path = Path(path)
    try:
        # at most the limit is read: a device such as /dev/full (size 0) never ends
        text = read_bounded(path, MAX_SIDECAR_BYTES, "screw file").decode("utf-8")
    except ModelFormatError as exc:
        raise ParameterError(str(exc)) from None
    except UnicodeDecodeError as exc:
        raise ParameterError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    try:
        data = json.loads(text) if path.suffix == ".json" else safe_yaml(text, str(path))
    except RecursionError:
        raise ParameterError(f"{path}: nested too deeply") from None
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        raise ParameterError(
            f"{path}: not valid YAML/JSON: {' '.join(str(exc).split())[:300]}"
        ) from None
    except ModelFormatError as exc:
        raise ParameterError(str(exc)) from None
    return screw_axes_from_data(data, str(path))
