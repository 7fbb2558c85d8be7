"""A self-contained HTML page of a mechanism, still or animated, that works offline.

meshcat builds the page from its server's scene (``static_html``): the viewer's
JavaScript is inlined and every scene command is embedded as a base64 ``data:`` URL,
so opening the file from disk needs no server and makes no network request. The
page's animation (if any) starts on load and loops.
"""

from __future__ import annotations

import html
import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .._atomic import OutputError, write_text
from .._compat.meshcat import DEFAULT_HOST, canonical_numbers, deterministic_uuids
from ..core.analysis.screw_axes import ScrewAxis
from ..core.mechanism import Mechanism
from ..errors import ParameterError
from .animation import FPS
from .viewer import MechanismViewer

__all__ = [
    "export_html",
    "export_trajectory_html",
    "notebook_view",
    "page_html",
]


def page_html(
    mech: Mechanism,
    q: np.ndarray | None = None,
    configurations: Sequence[np.ndarray] | None = None,
    *,
    screws: Sequence[ScrewAxis] = (),
    fps: int = FPS,
    title: str | None = None,
    host: str = DEFAULT_HOST,
    frame_screws: Sequence[Sequence[ScrewAxis]] | None = None,
) -> str:
    """The page's HTML text (see [`export_html`][] for the arguments)."""
    frames = list(configurations) if configurations is not None else []
    if q is None:
        q = frames[0] if frames else mech.q0
    # meshcat's UUIDs are time-based and its numbers carry their last bits: numbered and
    # canonical per page, the same page has the same bytes on every CPU
    with deterministic_uuids(), canonical_numbers(), MechanismViewer(mech, host=host) as viewer:
        viewer.display(q)
        viewer.frame(frames or [q])
        if screws:
            viewer.show_screws(screws)
        if frames:
            viewer.play(frames, fps=fps, screws=frame_screws)
        text = viewer.static_html()
    heading = html.escape(title if title is not None else f"rsrkit: {mech.name}")
    return text.replace("<title>MeshCat</title>", f"<title>{heading}</title>", 1)


def export_html(
    mech: Mechanism,
    path: str | Path,
    q: np.ndarray | None = None,
    configurations: Sequence[np.ndarray] | None = None,
    *,
    screws: Sequence[ScrewAxis] = (),
    fps: int = FPS,
    title: str | None = None,
    host: str = DEFAULT_HOST,
    frame_screws: Sequence[Sequence[ScrewAxis]] | None = None,
) -> Path:
    """Write one offline HTML page showing ``mech``.

    Args:
        mech: the mechanism.
        path: output file (``.html``); its folder is created if needed.
        q: configuration shown when there is no animation (default: the first of
            ``configurations``, else the home configuration).
        configurations: a trajectory to animate (one key frame each), or None.
        screws: screw axes to draw (world frame).
        fps: key frames per second of the animation.
        title: page title (default ``rsrkit: <name>``).
        host: address of the meshcat server that builds the page, while it runs.
        frame_screws: with ``configurations``, the screw axes at each of them (world
            frame): the animation moves them with the pose.

    Returns:
        The path written.
    """
    raw = os.fspath(path)
    path = Path(path)
    # the raw argument: Path("out/new/") drops the slash that says "a folder"
    if path.is_dir() or raw.endswith(("/", os.sep)):
        raise ParameterError(f"{raw!r} is a folder; give a file name such as page.html")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror}") from None
    if not os.access(path.parent, os.W_OK):  # before the slow page build
        raise OutputError(f"cannot write {path}: the folder {path.parent} is not writable")
    text = page_html(
        mech,
        q,
        configurations,
        screws=screws,
        fps=fps,
        title=title,
        host=host,
        frame_screws=frame_screws,
    )
    return write_text(path, text)


def notebook_view(
    mech: Mechanism,
    q: np.ndarray | None = None,
    configurations: Sequence[np.ndarray] | None = None,
    *,
    screws: Sequence[ScrewAxis] = (),
    height: int = 420,
):
    """The page as an inline notebook output (an iframe holding the static page).

    The output is plain HTML saved in the notebook, so it still shows the mechanism
    after the kernel is gone (meshcat's own ``jupyter_cell`` needs a live server).
    """
    from IPython.display import HTML

    text = page_html(mech, q, configurations, screws=screws)
    # Wrapped in a div: IPython warns about HTML outputs that start with <iframe.
    return HTML(
        f'<div><iframe srcdoc="{html.escape(text, quote=True)}" style="width: 100%; '
        f'height: {int(height)}px; border: none"></iframe></div>'
    )


def export_trajectory_html(
    mech: Mechanism,
    times: np.ndarray,
    configurations: np.ndarray,
    path: str | Path,
    *,
    fps: int = FPS,
    title: str | None = None,
) -> Path:
    """Write an offline page that plays timed configurations in real time.

    Args:
        mech: the mechanism.
        times: (n,) sample times [s], increasing.
        configurations: (n, nq) configurations at those times.
        path: output file.
        fps: frame rate of the page; each frame shows the sample nearest its time.
    """
    times = np.asarray(times, dtype=float)
    q = np.asarray(configurations, dtype=float)
    if q.ndim != 2 or q.shape[1] != mech.model.nq or q.shape[0] != times.size or times.size < 2:
        raise ParameterError(
            f"configurations must have shape (len(times) >= 2, nq = {mech.model.nq}), got "
            f"{q.shape} for {times.size} times"
        )
    if np.any(np.diff(times) <= 0.0):
        raise ParameterError("times must increase strictly")
    frames = max(2, round(float(times[-1] - times[0]) * fps) + 1)
    picks = np.searchsorted(times, times[0] + np.arange(frames) / fps).clip(0, times.size - 1)
    return export_html(mech, path, configurations=list(q[picks]), fps=fps, title=title)
