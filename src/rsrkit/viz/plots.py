"""Figures as PNG files (matplotlib, no GUI backend): poses, singular values,
workspace slices and numerical-vs-reference errors.

Each ``plot_*`` function takes plain arrays or rsrkit results and returns a
``matplotlib.figure.Figure`` of ``width`` x ``height`` pixels; [`save_png`][] writes
it at exactly that size. Angles are shown in degrees and lengths in millimetres;
every input is in SI units and radians.
"""

from __future__ import annotations

import io
import re
from collections.abc import Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .._atomic import OutputError, atomic_output
from ..errors import ParameterError
from ..rsr.platform_pose import PoseSeries
from ..rsr.workspace_slice import WorkspaceSlice

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "DPI",
    "ERROR_FLOOR",
    "FIGURE_FORMATS",
    "HEIGHT",
    "ROUNDOFF_ULPS",
    "WIDTH",
    "figure_format",
    "plot_error",
    "plot_pose",
    "plot_singular_values",
    "plot_workspace",
    "save_figure",
    "save_png",
]


#: Resolution of every figure [dots per inch]; sizes are given in pixels.
DPI = 100
WIDTH = 900
HEIGHT = 600
#: Smallest error drawn on a log axis (exact zeros are drawn here).
ERROR_FLOOR = 1e-18
#: Errors below this many ulps of the compared values' scale are round-off, which
#: another CPU's code paths change (0 here, 1.4e-17 there): drawn at that floor.
ROUNDOFF_ULPS = 64


def _figure(width: int, height: int) -> Figure:
    from matplotlib.figure import Figure  # imported on use: the CLI starts faster

    for name, value in (("width", width), ("height", height)):
        if isinstance(value, bool) or not isinstance(value, int) or not 100 <= value <= 10000:
            raise ParameterError(
                f"{name} must be a whole number of pixels in [100, 10000], got {value!r}"
            )
    return Figure(figsize=(width / DPI, height / DPI), dpi=DPI, layout="constrained")


#: File formats a figure is written in, by the output's extension.
FIGURE_FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}


def figure_format(path: str | Path) -> str:
    """The format named by ``path``'s extension (png, svg or pdf), or ParameterError."""
    path = Path(path)
    fmt = FIGURE_FORMATS.get(path.suffix.lower())
    if path.is_dir() or str(path).endswith("/"):
        raise ParameterError(f"{str(path)!r} is a folder; give a file name such as plot.png")
    if fmt is None:
        raise ParameterError(
            f"{str(path)!r}: the file name must end in {', '.join(FIGURE_FORMATS)} (the format "
            "written is the one the extension names)"
        )
    return fmt


def save_figure(fig, path: str | Path, dpi: int = DPI) -> Path:
    """Write ``fig`` atomically in the format its extension names (png, svg, pdf)."""
    path = Path(path)
    fmt = figure_format(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror}") from None
    with atomic_output(path, "wb") as handle, _reproducible(fmt) as metadata:
        if fmt == "svg":
            text = io.BytesIO()
            fig.savefig(text, format=fmt, dpi=dpi, metadata=metadata)
            handle.write(_numbered_ids(text.getvalue()))
        else:
            fig.savefig(handle, format=fmt, dpi=dpi, metadata=metadata)
    return path


#: An id matplotlib's SVG writer makes: a letter (p: clip path, m: marker, h: hatch) and
#: ten hex digits of a hash of the salt and the element's content.
_SVG_ID = re.compile(rb'id="([a-z])([0-9a-f]{10})"')


def _numbered_ids(svg: bytes) -> bytes:
    """Library workaround, matplotlib: an SVG id hashes its element's content, floats to
    their last bit (a clip rectangle's corners), so another CPU's round-off changes the
    id while the file's drawn numbers (to 6 digits) stay: each id is renamed to its letter
    and its rank in the file (p0, p1, m0, ...), every reference with it."""
    names: dict[bytes, bytes] = {}
    counts: dict[bytes, int] = {}
    for match in _SVG_ID.finditer(svg):
        old = match.group(1) + match.group(2)
        if old not in names:
            counts[match.group(1)] = counts.get(match.group(1), -1) + 1
            names[old] = match.group(1) + str(counts[match.group(1)]).encode()
    if not names:
        return svg
    pattern = re.compile(rb'(?<=[#"])(' + b"|".join(map(re.escape, names)) + rb')(?=[")])')
    return pattern.sub(lambda m: names[m.group(1)], svg)


#: Fixed salt of the SVG element ids (``svg.hashsalt``); any constant will do.
_SVG_HASHSALT = "rsrkit"


@contextmanager
def _reproducible(fmt: str):
    """Library workaround, matplotlib: the same figure written twice gives the same bytes.

    Matplotlib stamps SVG and PDF files with the time they were written (SVG
    ``<dc:date>``, PDF ``/CreationDate``; the environment's ``SOURCE_DATE_EPOCH``, if
    set, instead) and, with the rcParam ``svg.hashsalt`` unset, salts every SVG id
    (clip paths, markers, hatches) with a fresh ``uuid4``. Its documented means are
    used: the date metadata set to None (not written at all) and a fixed salt, for this
    call only (the caller's rcParams are left as they are). PNG has no date. Every
    SVG and PDF rsrkit writes goes through ``save_figure`` (``design_plots.plot_front``
    writes PNG only). Yields the ``metadata`` for ``savefig``."""
    import matplotlib

    metadata = {"svg": {"Date": None}, "pdf": {"CreationDate": None, "ModDate": None}}
    with matplotlib.rc_context({"svg.hashsalt": _SVG_HASHSALT}):
        yield metadata.get(fmt)


def save_png(fig: Figure, path: str | Path) -> Path:
    """Write ``fig`` at its pixel size, atomically, in the format its extension names
    (PNG for ``.png``; ``.svg`` and ``.pdf`` too); the folder is created if needed."""
    return save_figure(fig, path, DPI)


def plot_pose(
    s: np.ndarray,
    inputs: np.ndarray,
    series: Sequence[PoseSeries],
    *,
    motors: Sequence[str] = (),
    xlabel: str = "path parameter",
    title: str = "Platform pose along the path",
    width: int = WIDTH,
    height: int = HEIGHT,
) -> Figure:
    """Inputs, then each platform's height, tilt and horizontal offset, against ``s``.

    Args:
        s: path parameter (samples,), e.g. time [s] or sweep phase [rad].
        inputs: motor values (samples, motors) [rad].
        series: pose series of the platforms (bottom to top).
        motors: names of the motors, for the legend.
    """
    s = np.asarray(s, dtype=float)
    inputs = np.asarray(inputs, dtype=float).reshape(len(s), -1)
    fig = _figure(width, height)
    axes = fig.subplots(2, 2, sharex=True)
    (ax_in, ax_h), (ax_t, ax_xy) = axes
    for k in range(inputs.shape[1]):
        label = motors[k] if k < len(motors) else f"motor {k + 1}"
        ax_in.plot(s, np.degrees(inputs[:, k]), label=label)
    ax_in.set_ylabel("input [deg]")
    ax_in.legend(fontsize="small", ncol=2)
    for p in series:
        ax_h.plot(s, 1e3 * p.height, label=p.platform)
        ax_t.plot(s, np.degrees(p.tilt), label=p.platform)
        ax_xy.plot(s, 1e3 * p.position[:, 0], label=f"{p.platform} x")
        ax_xy.plot(s, 1e3 * p.position[:, 1], "--", label=f"{p.platform} y")
    ax_h.set_ylabel("height z [mm]")
    ax_t.set_ylabel("tilt theta [deg]")
    ax_xy.set_ylabel("centre x, y [mm]")
    for ax in (ax_h, ax_t, ax_xy):
        ax.legend(fontsize="small")
    for ax in axes[1]:
        ax.set_xlabel(xlabel)
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    fig.suptitle(title)
    return fig


def plot_singular_values(
    s: np.ndarray,
    sigma: np.ndarray,
    *,
    xlabel: str = "path parameter",
    title: str = "Singular values of the passive constraint block",
    width: int = WIDTH,
    height: int = HEIGHT,
) -> Figure:
    """All singular values (thin) and sigma_min (bold) against ``s``, log scale.

    Args:
        s: path parameter (samples,).
        sigma: singular values, shape (samples, k), descending in each row.
    """
    s = np.asarray(s, dtype=float)
    sigma = np.asarray(sigma, dtype=float).reshape(len(s), -1)
    fig = _figure(width, height)
    ax = fig.subplots()
    for k in range(sigma.shape[1] - 1):
        ax.semilogy(s, np.maximum(sigma[:, k], ERROR_FLOOR), color="0.7", lw=0.8)
    ax.semilogy(s, np.maximum(sigma[:, -1], ERROR_FLOOR), color="C3", lw=2.0, label="sigma_min")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("singular value")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title(title)
    return fig


def plot_workspace(
    ws: WorkspaceSlice,
    *,
    title: str = "Workspace slice (top platform)",
    width: int = WIDTH,
    height: int = HEIGHT,
) -> Figure:
    """Height [mm] and tilt [deg] of the top platform over the two inputs [deg]."""
    fig = _figure(width, height)
    axes = fig.subplots(1, 2)
    extent = np.degrees([ws.beta1[0], ws.beta1[-1], ws.beta2[0], ws.beta2[-1]])
    for ax, values, label in (
        (axes[0], 1e3 * ws.height, "height z [mm]"),
        (axes[1], np.degrees(ws.tilt), "tilt theta [deg]"),
    ):
        image = ax.imshow(values, origin="lower", extent=extent, aspect="auto", cmap="viridis")
        fig.colorbar(image, ax=ax, label=label)
        ax.set_xlabel("beta 1 [deg]")
        ax.set_ylabel("beta 2 [deg]")
        ax.plot(*np.degrees(ws.centre[:2]), "w+", ms=10)
    fig.suptitle(title)
    return fig


def plot_error(
    x: np.ndarray,
    reference: np.ndarray,
    numerical: np.ndarray,
    *,
    labels: Sequence[str] = (),
    unit: str = "m",
    xlabel: str = "sample",
    title: str = "Numerical vs closed-form",
    width: int = WIDTH,
    height: int = HEIGHT,
) -> Figure:
    """|numerical - reference| per component against ``x``, log scale; an error below
    round-off (``ROUNDOFF_ULPS`` ulps of the reference's largest value) is drawn at that
    floor, so that the plot is the same on every CPU.

    Args:
        x: abscissa (samples,).
        reference: reference values (samples,) or (samples, components), e.g. from a
            closed form.
        numerical: the same quantities computed numerically, same shape.
        labels: component names for the legend.
        unit: unit of the quantities, for the axis label.
    """
    x = np.asarray(x, dtype=float)
    reference = np.asarray(reference, dtype=float).reshape(len(x), -1)
    numerical = np.asarray(numerical, dtype=float).reshape(len(x), -1)
    if reference.shape != numerical.shape:
        raise ParameterError(
            f"reference and numerical must have the same shape, got {reference.shape} and "
            f"{numerical.shape}"
        )
    error = np.abs(numerical - reference)
    finite = np.abs(reference[np.isfinite(reference)])
    scale = float(finite.max()) if finite.size else 0.0
    floor = max(ERROR_FLOOR, ROUNDOFF_ULPS * float(np.finfo(float).eps) * scale)
    fig = _figure(width, height)
    ax = fig.subplots()
    for k in range(error.shape[1]):
        label = labels[k] if k < len(labels) else f"component {k + 1}"
        ax.semilogy(x, np.maximum(error[:, k], floor), label=label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(f"|numerical - reference| [{unit}]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small")
    largest = float(np.nanmax(error))
    shown = f"max {largest:.2e}" if largest > floor else f"round-off, below {floor:.0e}"
    ax.set_title(f"{title} ({shown} {unit})")
    return fig
