"""Headless Chromium through Playwright, and what the browser tests measure on a page.

Debian's ``chromium`` renders WebGL through SwiftShader with the flags below
(docs/pinocchio_notes.md); Playwright's own browser download does not work here, so the
tests drive ``/usr/bin/chromium``. Without Chromium or Playwright the browser tests
skip and say which one is missing.
"""

from __future__ import annotations

import colorsys
import io
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
from matplotlib.colors import rgb_to_hsv
from PIL import Image

CHROMIUM = Path("/usr/bin/chromium")
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
VIEWPORT = {"width": 640, "height": 480}
#: How long a page may take to show the mechanism [s].
TIMEOUT = 20.0


def skip_reason() -> str | None:
    """Why the browser tests cannot run here, or None."""
    if not CHROMIUM.exists():
        found = shutil.which("chromium")
        hint = f" (there is {found} on PATH, but the tests use {CHROMIUM})" if found else ""
        return (
            f"no Chromium at {CHROMIUM}{hint}: install Debian's package with "
            "`apt-get install -y chromium`"
        )
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "Playwright for Python is not installed: pip install -e '.[dev]'"
    return None


def launch(tmp_dir: Path):
    """(playwright, context) with a fresh user-data dir; close both when done."""
    from playwright.sync_api import sync_playwright

    pw = sync_playwright().start()
    try:
        context = pw.chromium.launch_persistent_context(
            str(tmp_dir),
            executable_path=str(CHROMIUM),
            args=FLAGS,
            headless=True,
            viewport=VIEWPORT,
        )
    except Exception:
        pw.stop()
        raise
    return pw, context


# JavaScript run in the meshcat page (global `viewer` is the MeshCat.Viewer).
# Lookups walk the scene tree without creating nodes (SceneNode.find would create them).
JS_NODE = """
(path) => {
  let node = viewer.scene_tree;
  for (const name of path) {
    node = node.children[name];
    if (node === undefined) return null;
  }
  return node;
}
"""
JS_COUNT_MESHES = (
    "(path) => { const find = " + JS_NODE + "; const node = find(path); if (node === null) "
    "return 0; let n = 0; node.object.traverse(o => { if (o.isMesh) n++; }); return n; }"
)
#: World pose (z up, meshcat's scene root rotation and shift undone) of a node, as a
#: row-major 4x4 list, or null.
JS_POSE = (
    "(path) => { const find = " + JS_NODE + "; const node = find(path); if (node === null) "
    "return null; viewer.scene.updateMatrixWorld(true); "
    "const m = viewer.scene.matrixWorld.clone().invert().multiply(node.object.matrixWorld); "
    "const e = m.elements; return [0, 1, 2, 3].map(r => [0, 1, 2, 3].map(c => e[4 * c + r])); }"
)
JS_TWO_FRAMES = "() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))"


def wait_for(page, js: str, arg, predicate, timeout: float = TIMEOUT):
    """Poll ``js(arg)`` on the page until ``predicate(value)``; return the value."""
    deadline = time.monotonic() + timeout
    value = None
    while time.monotonic() < deadline:
        value = page.evaluate(js, arg)
        if predicate(value):
            return value
        time.sleep(0.05)
    pytest.fail(f"page never satisfied the condition; last value {value!r}")


def screenshot(page) -> np.ndarray:
    """RGB pixels (h, w, 3) of the page after two rendered frames, floats in [0, 1]."""
    page.evaluate(JS_TWO_FRAMES)
    png = page.screenshot()
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float) / 255.0


def hue_fraction(rgb: np.ndarray, rgba: tuple[float, ...], tol: float = 0.03) -> float:
    """Fraction of pixels whose hue is within ``tol`` of the colour ``rgba``'s hue and
    that are clearly coloured (saturation > 0.25, value > 0.15): lighting changes the
    shade of a body, not its hue."""
    target = colorsys.rgb_to_hsv(*rgba[:3])[0]
    hsv = rgb_to_hsv(rgb)
    distance = np.abs((hsv[..., 0] - target + 0.5) % 1.0 - 0.5)
    mask = (distance < tol) & (hsv[..., 1] > 0.25) & (hsv[..., 2] > 0.15)
    return float(mask.mean())


def coloured_fraction(rgb: np.ndarray) -> float:
    """Fraction of pixels that are not white/grey background (saturation > 0.25)."""
    return float((rgb_to_hsv(rgb)[..., 1] > 0.25).mean())


def changed_fraction(a: np.ndarray, b: np.ndarray, threshold: float = 0.1) -> float:
    """Fraction of pixels whose colour differs by more than ``threshold`` in some channel."""
    return float((np.abs(a - b).max(axis=-1) > threshold).mean())
