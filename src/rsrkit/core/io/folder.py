"""Write generated models to disk as ``<out>/<name>/robot.urdf`` + ``robot.yaml``.

Writing is all-or-nothing: every model is first written into a temporary folder beside
the target, then moved into place, so an interrupted ``rsrkit generate`` never leaves
a half-written model folder.
"""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Sequence
from pathlib import Path

from ...errors import RsrkitError
from ...rsr.generator import GeneratedModel
from .loader import SIDECAR_FILE, URDF_FILE

__all__ = [
    "write_models",
]


def write_models(models: Sequence[GeneratedModel], out: str | Path) -> list[Path]:
    """Write each model to ``out/<name>/``, replacing what was there; returns the folders."""
    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(prefix=".rsrkit-generate-", dir=out))
    except OSError as exc:
        raise RsrkitError(f"cannot write into {out}: {exc.strerror}") from None
    try:
        for m in models:
            folder = staging / m.name
            folder.mkdir()
            (folder / URDF_FILE).write_text(m.urdf_xml, encoding="utf-8")
            (folder / SIDECAR_FILE).write_text(m.sidecar.to_yaml(), encoding="utf-8")
        written = []
        for m in models:
            target = out / m.name
            old = None
            if target.exists():
                old = staging / f".old-{m.name}"
                target.rename(old)
            (staging / m.name).rename(target)
            written.append(target)
        return written
    except OSError as exc:
        raise RsrkitError(f"cannot write the models into {out}: {exc}") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)
