"""The mechanism as a person sees it: exported pages and the live viewer in headless
Chromium. Poses read back from three.js are checked against Pinocchio's frame
placements, colours against the URDF materials, framing and motion on screenshots."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.colors import rgb_to_hsv

import rsrkit
from rsrkit.core.analysis.screw_axes import ScrewAxis
from rsrkit.rsr.generator import layer_rgba
from rsrkit.rsr.sweep import sweep_inputs
from rsrkit.viz.animation import FPS
from rsrkit.viz.html_export import export_html
from rsrkit.viz.markers import SCREW_COLOURS
from rsrkit.viz.viewer import show

from . import headless

REASON = headless.skip_reason()
pytestmark = pytest.mark.skipif(REASON is not None, reason=REASON or "")

VISUALS = ["meshcat", "rsrkit", "visuals"]
SWEEP_FRAMES = 41


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    pw, context = headless.launch(tmp_path_factory.mktemp("chromium-profile"))
    yield context
    context.close()
    pw.stop()


@pytest.fixture
def page(browser):
    page = browser.new_page()
    page.requested = []  # every URL the page asks for
    page.on("request", lambda request: page.requested.append(request.url))
    yield page
    page.close()


@pytest.fixture(scope="module")
def double_sweep(double):
    return sweep_inputs(double, frames=SWEEP_FRAMES)


@pytest.fixture(scope="module")
def animated_page(tmp_path_factory, double, double_sweep):
    return export_html(
        double, tmp_path_factory.mktemp("pages") / "double.html", configurations=double_sweep
    )


def _open(page, url: str, mech: rsrkit.Mechanism) -> None:
    """Load the page and wait until every body of ``mech`` is a mesh in the scene."""
    page.goto(url)
    bodies = len(mech.visual_model.geometryObjects)
    headless.wait_for(page, headless.JS_COUNT_MESHES, VISUALS, lambda n: n == bodies)


def _node_pose(page, geometry: str) -> np.ndarray | None:
    pose = page.evaluate(headless.JS_POSE, [*VISUALS, geometry])
    return None if pose is None else np.array(pose)


def _assert_framed(rgb: np.ndarray) -> None:
    """The coloured bodies fill a good part of the view and do not touch its border."""
    rows, cols = np.nonzero(rgb_to_hsv(rgb)[..., 1] > 0.25)
    h, w = rgb.shape[:2]
    assert rows.min() > 0.02 * h and rows.max() < 0.98 * h
    assert cols.min() > 0.02 * w and cols.max() < 0.98 * w
    assert rows.max() - rows.min() > 0.35 * h


def test_exported_page_is_offline_and_shows_both_layers_in_their_colours(
    page, animated_page, double
):
    _open(page, animated_page.resolve().as_uri(), double)
    schemes = {url.split(":", 1)[0] for url in page.requested}
    assert schemes <= {"file", "data"}, page.requested
    rgb = headless.screenshot(page)
    for layer in (1, 2):
        assert headless.hue_fraction(rgb, layer_rgba(layer, "link")) > 0.005
    assert headless.coloured_fraction(rgb) > 0.03
    _assert_framed(rgb)


def test_exported_animation_moves_the_platform_along_pinocchio_poses(
    page, animated_page, double, double_sweep
):
    _open(page, animated_page.resolve().as_uri(), double)
    duration = page.evaluate("() => viewer.animator.duration")
    assert duration == pytest.approx((SWEEP_FRAMES - 1) / FPS)
    # It plays by itself: the clock moves.
    headless.wait_for(page, "() => viewer.animator.time", None, lambda t: t > 0.1)
    page.evaluate("() => viewer.animator.pause()")
    pictures = []
    for k in (0, SWEEP_FRAMES // 4):
        page.evaluate("(t) => viewer.animator.seek(t)", k / FPS)
        pose = _node_pose(page, "l2_platform_0")
        expected = double.platform_poses(double_sweep[k])[-1].homogeneous
        np.testing.assert_allclose(pose, expected, atol=1e-6)
        pictures.append(headless.screenshot(page))
    assert headless.changed_fraction(*pictures) > 0.01


def test_single_layer_page_has_no_second_layer_colour_and_draws_screws(page, tmp_path, single):
    screws = [
        ScrewAxis([0.0, 0.0, 0.03], [1.0, 0.0, 0.0], "twist", 0.0),
        ScrewAxis([0.0, 0.0, 0.03], [0.0, 1.0, 0.0], "wrench", 0.01),
    ]
    path = export_html(single, tmp_path / "single.html", screws=screws)
    _open(page, path.resolve().as_uri(), single)
    parts = page.evaluate(headless.JS_COUNT_MESHES, ["meshcat", "rsrkit", "screws"])
    assert parts == 2 * len(screws)  # rod and arrowhead each
    rgb = headless.screenshot(page)
    assert headless.hue_fraction(rgb, layer_rgba(1, "link")) > 0.005
    assert headless.hue_fraction(rgb, layer_rgba(2, "link")) < 0.0005
    for kind in ("twist", "wrench"):
        colour = SCREW_COLOURS[kind]
        rgba = ((colour >> 16) / 255, ((colour >> 8) & 255) / 255, (colour & 255) / 255)
        assert headless.hue_fraction(rgb, rgba) > 0.0005, kind


def test_live_viewer_shows_the_mechanism_and_follows_display(page, double, double_sweep):
    with show(double) as viewer:
        _open(page, viewer.url, double)
        np.testing.assert_allclose(
            _node_pose(page, "l2_platform_0"),
            double.platform_poses(double.q0)[-1].homogeneous,
            atol=1e-9,
        )
        before = headless.screenshot(page)
        for layer in (1, 2):
            assert headless.hue_fraction(before, layer_rgba(layer, "link")) > 0.005
        _assert_framed(before)
        q = double_sweep[SWEEP_FRAMES // 4]
        viewer.display(q)
        expected = double.platform_poses(q)[-1].homogeneous
        headless.wait_for(
            page,
            headless.JS_POSE,
            [*VISUALS, "l2_platform_0"],
            lambda pose: pose is not None and np.allclose(pose, expected, atol=1e-9),
        )
        after = headless.screenshot(page)
        assert headless.changed_fraction(before, after) > 0.01
