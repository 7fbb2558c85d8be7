"""``rsrkit plot`` and the plot functions write real PNGs of the asked size, not blank (the
demo's plots are checked with the same helpers in test_cli)."""

from __future__ import annotations

import struct

import numpy as np
import pytest
from PIL import Image

from rsrkit.cli import main
from rsrkit.errors import ParameterError
from rsrkit.viz.plots import plot_error, save_png

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(path) -> tuple[int, int]:
    """(width, height) from the PNG header, read without an image library."""
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def assert_not_blank(path, least_ink: float = 0.02) -> None:
    pixels = np.asarray(Image.open(path).convert("RGB"), dtype=int)
    ink = (pixels < 200).any(axis=-1).mean()  # lines, text, images
    colours = len(np.unique(pixels.reshape(-1, 3), axis=0))
    assert ink > least_ink and colours > 50, (ink, colours)


@pytest.mark.parametrize(
    ("kind", "extra"),
    [
        ("pose", ["--mechanism", "double", "--frames", "31"]),
        ("singular", ["--mechanism", "single", "--frames", "31"]),
        ("workspace", ["--mechanism", "single", "--samples", "7", "--span", "10", "--deg"]),
    ],
)
def test_plot_command_writes_a_png_of_the_requested_size(kind, extra, tmp_path):
    out = tmp_path / f"{kind}.png"
    assert main(["plot", kind, "--out", str(out), "--width", "640", "--height", "420", *extra]) == 0
    assert png_size(out) == (640, 420)
    assert_not_blank(out)


def test_plot_command_rejects_a_span_outside_the_workspace_plot(tmp_path, capsys):
    assert main(["plot", "pose", "--out", str(tmp_path / "p.png"), "--span", "0.1"]) == 2
    assert "--span applies to the workspace plot only" in capsys.readouterr().err


def test_error_plot_draws_the_absolute_difference(tmp_path):
    x = np.linspace(0.0, 1.0, 20)
    reference = np.column_stack([np.sin(x), np.cos(x)])
    numerical = reference + np.column_stack([1e-9 * x, np.full_like(x, -3e-12)])
    fig = plot_error(x, reference, numerical, labels=["x", "y"])
    lines = fig.axes[0].get_lines()
    floor = 64 * np.finfo(float).eps * 1.0  # round-off of values up to 1 (cos 0)
    np.testing.assert_allclose(lines[0].get_ydata(), np.maximum(1e-9 * x, floor), rtol=1e-6)
    np.testing.assert_allclose(lines[1].get_ydata(), 3e-12, rtol=1e-3)
    out = save_png(fig, tmp_path / "error.png")
    assert png_size(out) == (900, 600)
    assert_not_blank(out)
    with pytest.raises(ParameterError, match="same shape"):
        plot_error(x, reference, numerical[:, :1])
    with pytest.raises(ParameterError, match="width must be a whole number of pixels"):
        plot_error(x, reference, numerical, width=10)


def test_an_error_of_round_off_is_drawn_the_same_on_every_cpu(tmp_path):
    """The demo's error plot: one sample's error 0 on one machine, 1.4e-17 m on another
    (positions of 0.1 m): the same line and title, so the same pixels (2377 differed)."""
    x = np.arange(100.0)
    reference = np.full((100, 3), 0.1)
    numerical = reference + 1e-9 * np.sin(x)[:, None]
    figures = []
    for noise in (0.0, 1.39e-17):
        numerical[60, 2] = reference[60, 2] + noise
        figures.append(plot_error(x, reference, numerical))
    first, second = (f.axes[0] for f in figures)
    for a, b in zip(first.get_lines(), second.get_lines(), strict=True):
        np.testing.assert_array_equal(a.get_ydata(), b.get_ydata())
    assert first.get_title() == second.get_title()
    paths = [save_png(f, tmp_path / f"error{k}.png") for k, f in enumerate(figures)]
    assert paths[0].read_bytes() == paths[1].read_bytes()
    # an error above round-off is drawn and reported as it is
    numerical[60, 2] = reference[60, 2] + 1e-12
    assert "max 1.00e-09" in plot_error(x, reference, numerical).axes[0].get_title()


def test_svg_ids_do_not_carry_the_last_bits_of_the_layout(tmp_path):
    """Matplotlib hashes an SVG clip path's full-precision corners into its id: axes
    1e-13 apart (another CPU's round-off) drew the same numbers but other ids. The ids
    are numbered by rank, so the bytes are the same."""
    import matplotlib.pyplot as plt

    from rsrkit.viz.plots import save_figure

    written = []
    for k, shift in enumerate((0.0, 1e-13)):
        fig = plt.figure(figsize=(4, 3))
        fig.add_axes((0.1 + shift, 0.1, 0.8, 0.8)).plot([0, 1], [0, 1], "o-")
        written.append(save_figure(fig, tmp_path / f"f{k}.svg").read_bytes())
        plt.close(fig)
    assert written[0] == written[1]
    assert b'clip-path="url(#p0)"' in written[0] and b'id="p0"' in written[0]


@pytest.mark.parametrize("suffix", [".svg", ".pdf"])
def test_the_same_figure_written_twice_has_the_same_bytes(suffix, tmp_path, monkeypatch):
    """Two writes at different times (SOURCE_DATE_EPOCH moved, which matplotlib otherwise
    stamps as the file's date) and with SVG ids salted afresh by default: same bytes, no
    date in the file, and the caller's svg.hashsalt is left as it was."""
    import matplotlib

    argv = ["plot", "pose", "--mechanism", "single", "--frames", "11", "--out"]
    written = []
    for k, epoch in enumerate(("0", "1700000000")):
        monkeypatch.setenv("SOURCE_DATE_EPOCH", epoch)
        out = tmp_path / f"pose{k}{suffix}"
        assert main([*argv, str(out)]) == 0
        written.append(out.read_bytes())
    assert written[0] == written[1]
    assert b"<dc:date>" not in written[0] and b"/CreationDate" not in written[0]
    assert b"/ModDate" not in written[0]
    assert matplotlib.rcParams["svg.hashsalt"] is None
