"""The DOF analysis drawn: free-motion axes and constraint-wrench lines at home."""

from __future__ import annotations

import math

import numpy as np

import rsrkit
from rsrkit.cli import main
from rsrkit.rsr.dof_axes import analysis_axes


def _distance_to_line(point, line_point, direction):
    d = point - line_point
    return np.linalg.norm(d - (d @ direction) * direction)


def test_single_layer_axes_at_home(single):
    p = rsrkit.PAPER
    axes = analysis_axes(single, single.q0)
    twists = [a for a in axes if a.kind == "twist"]
    wrenches = [a for a in axes if a.kind == "wrench"]
    assert len(twists) == 3 and len(wrenches) == 3
    knee_height = p.link_length * math.sin(p.home_input)  # the knee plane at home
    rotations = [a for a in twists if a.pitch == 0.0]
    assert len(rotations) == 2
    for a in rotations:
        assert abs(a.direction[2]) < 1e-9  # horizontal
        assert abs(a.point[2] - knee_height) < 1e-9
    (translation,) = [a for a in twists if math.isinf(a.pitch)]
    np.testing.assert_allclose(np.abs(translation.direction), [0, 0, 1], atol=1e-9)
    # each leg's constraint is a pure force through its knee (eq. 9 at home)
    knees = [
        (p.base_radius - p.link_length * math.cos(p.home_input))
        * np.array([math.cos(a), math.sin(a), 0.0])
        + np.array([0.0, 0.0, knee_height])
        for a in (0.0, 2 * math.pi / 3, 4 * math.pi / 3)
    ]
    for w in wrenches:
        assert w.pitch == 0.0
        assert min(_distance_to_line(k, w.point, w.direction) for k in knees) < 1e-9


def test_export_html_draws_the_analysis(tmp_path):
    """The page with --screws carries the nine extra axes (3 free motions, 6 knee forces)."""
    plain, drawn = tmp_path / "plain.html", tmp_path / "screws.html"
    assert main(["export-html", "--mechanism", "double", "--out", str(plain)]) == 0
    assert main(["export-html", "--mechanism", "double", "--screws", "--out", str(drawn)]) == 0
    extra = drawn.read_text().count("data:application/octet-binary") - plain.read_text().count(
        "data:application/octet-binary"
    )
    assert extra >= 9
