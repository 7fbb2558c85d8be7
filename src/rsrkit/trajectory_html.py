"""A self-contained HTML page animating a simulated trajectory (meshcat).

Pinocchio's ``MeshcatVisualizer`` places the geometry; each animation frame is recorded
by handing the visualizer meshcat's ``AnimationFrameVisualizer`` in place of the viewer
while ``display(q)`` runs; ``vis.static_html()`` packs the scene and the animation into
one page (DESIGN.md section 5). meshcat needs its zmq server for that: it is started
here and always stopped before returning.

A stop-gap until the shared viewer/exporter (``rsrkit.viewer``) lands: the lead can
swap :func:`write_trajectory_html` for it.
"""

from __future__ import annotations

import contextlib
import io
import warnings
from pathlib import Path

import numpy as np

from .errors import ParameterError
from .mechanism import Mechanism


def write_trajectory_html(
    mech: Mechanism,
    times: np.ndarray,
    q: np.ndarray,
    path: str | Path,
    *,
    fps: int = 30,
) -> Path:
    """Write an HTML page that plays the configurations ``q`` at their ``times``.

    Args:
        mech: the mechanism (its visual model is drawn).
        times: (n,) sample times [s], increasing.
        q: (n, nq) configurations.
        path: HTML file to write.
        fps: frame rate of the animation; the samples nearest each frame are shown.
    """
    times = np.asarray(times, dtype=float)
    q = np.asarray(q, dtype=float)
    if q.ndim != 2 or q.shape[1] != mech.model.nq or q.shape[0] != times.size:
        raise ParameterError(
            f"q must have shape (len(times), nq = {mech.model.nq}), got {q.shape} for "
            f"{times.size} times"
        )
    if not 1 <= fps <= 120:
        raise ParameterError(f"fps must be in [1, 120], got {fps!r}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # zmq.eventloop.ioloop
        import meshcat
        from meshcat.animation import Animation
        from pinocchio.visualize import MeshcatVisualizer

    frames = max(1, round(float(times[-1] - times[0]) * fps) + 1)
    picks = np.searchsorted(times, times[0] + np.arange(frames) / fps).clip(0, times.size - 1)
    with contextlib.redirect_stdout(io.StringIO()):  # it prints the viewer's URL
        vis = meshcat.Visualizer()
    try:
        viz = MeshcatVisualizer(mech.model, mech.collision_model, mech.visual_model)
        viz.initViewer(viewer=vis)
        viz.loadViewerModel(rootNodeName=mech.name)
        viz.display(q[0])
        animation = Animation(default_framerate=fps)
        for frame, k in enumerate(picks):
            with animation.at_frame(vis, frame) as recorder:
                viz.viewer = recorder
                viz.display(q[k])
        viz.viewer = vis
        vis.set_animation(animation, play=True, repetitions=1000)  # loops
        html = vis.static_html()
    finally:
        _stop_server(vis)
    out = Path(path)
    out.write_text(html, encoding="utf-8")
    return out


def _stop_server(vis) -> None:
    """Stop the zmq server this module started (only that process)."""
    window = getattr(vis, "window", None)
    proc = getattr(window, "server_proc", None)
    if proc is None:
        return
    try:
        window.zmq_socket.close(linger=0)
    except Exception:  # the socket may already be closed
        pass
    proc.terminate()
    try:
        proc.wait(timeout=5)
    except Exception:
        proc.kill()
        proc.wait(timeout=5)
