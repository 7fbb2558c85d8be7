"""``rsrkit explore`` as a person uses it, in headless Chromium: drag a motor slider with
the mouse and the mechanism follows; the pose the page reports is the forward kinematics
of the slider values (solved again here, cold, in this process); an unreachable input is
refused with its reason and the view keeps the last good pose; a 3-RSR task slider moves
the top platform to the requested height; Ctrl-C stops the server and frees its port."""

from __future__ import annotations

import re
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.rsr.kinematics import top_task

from . import headless
from .conftest import EXTERNAL_DIR

REASON = headless.skip_reason()
pytestmark = pytest.mark.skipif(REASON is not None, reason=REASON or "")

URL = re.compile(r"(http://127\.0\.0\.1:\d+/)")
START_TIMEOUT = 60.0
VIEWPORT = {"width": 800, "height": 480}
VISUALS = ["meshcat", "rsrkit", "visuals"]
#: Poses read back from the page (JSON of float64) against a cold solve here [m, rad]:
#: both close the loops to ~1e-13 m; the solve tolerance, not round-off, sets this.
POSE_TOL = 1e-9


class Explorer:
    """An ``rsrkit explore`` subprocess; :attr:`url` waits until it serves."""

    def __init__(self, *args: str):
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "rsrkit", "explore", "--port", "0", *args],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        self._url: str | None = None

    @property
    def url(self) -> str:
        if self._url is None:
            line = ""
            deadline = time.monotonic() + START_TIMEOUT
            while time.monotonic() < deadline and not URL.search(line):
                line = self.proc.stdout.readline()
                if not line:
                    break
            match = URL.search(line)
            if match is None:
                self.kill()
                pytest.fail(f"rsrkit explore printed no URL; stderr:\n{self.proc.stderr.read()}")
            self._url = match.group(1)
        return self._url

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self.proc.stdout.close()
        self.proc.stderr.close()


def _refused(url: str) -> bool:
    try:
        urllib.request.urlopen(url, timeout=5).close()
    except (urllib.error.URLError, ConnectionError, OSError):
        return True
    return False


def _stop_and_check_gone(explorer: Explorer, signum: int, exit_code: int) -> None:
    explorer.proc.send_signal(signum)
    assert explorer.proc.wait(timeout=20) == exit_code
    assert _refused(explorer.url)
    assert _refused(explorer.url + "state")


@pytest.fixture(scope="module")
def explorers():
    """Both servers, started at once (they start while the browser does)."""
    started = {
        "double": Explorer("--mechanism", "double"),
        "5bar": Explorer("--model", str(EXTERNAL_DIR / "5bar_linkage")),
    }
    yield started
    for explorer in started.values():
        explorer.kill()


@pytest.fixture(scope="module")
def double_explorer(explorers):
    return explorers["double"]


@pytest.fixture(scope="module")
def browser(tmp_path_factory, explorers):
    pw, context = headless.launch(tmp_path_factory.mktemp("chromium-profile"))
    yield context
    context.close()
    pw.stop()


@pytest.fixture
def page(browser):
    page = browser.new_page()
    page.set_viewport_size(VIEWPORT)
    yield page
    page.close()


def _open(page, url: str, mech: rsrkit.Mechanism) -> None:
    """Load the explorer and wait until every body is a mesh and the analysis is shown."""
    page.goto(url)
    bodies = len(mech.visual_model.geometryObjects)
    headless.wait_for(page, headless.JS_COUNT_MESHES, VISUALS, lambda n: n == bodies)
    headless.wait_for(page, "() => explorer.analysis !== null", None, bool)


def _state(page) -> dict:
    return page.evaluate("() => explorer.state")


def _settled(page, after_seq: int) -> dict:
    """The state once the page has a reply newer than ``after_seq`` and nothing pending."""
    js = (
        "(seq) => explorer.state.seq > seq && explorer.inflight === null && "
        "explorer.pending === null"
    )
    headless.wait_for(page, js, after_seq, bool)
    return _state(page)


def _node_pose(page, geometry: str) -> np.ndarray:
    return np.array(page.evaluate(headless.JS_POSE, [*VISUALS, geometry]))


def _slider_values(page, count: int) -> np.ndarray:
    """Motor slider values as the page shows them [deg], converted to rad."""
    shown = [float(page.input_value(f"#motor-{k}")) for k in range(count)]
    return np.radians(shown)


def _drag(page, selector: str, start: float, end: float) -> None:
    """Press the mouse at fraction ``start`` of the slider's track and drag to ``end``."""
    box = page.locator(selector).bounding_box()
    y = box["y"] + box["height"] / 2
    page.mouse.move(box["x"] + start * box["width"], y)
    page.mouse.down()
    page.mouse.move(box["x"] + end * box["width"], y, steps=5)
    page.mouse.up()


def _assert_reported_pose_is_fk(state: dict, mech: rsrkit.Mechanism, motors: np.ndarray):
    reference = mech.forward_kinematics(motors)  # cold, in this process
    for name, frame in state["frames"].items():
        expected = reference.frames[name]
        np.testing.assert_allclose(frame["position"], expected.translation, atol=POSE_TOL)
        np.testing.assert_allclose(frame["rotation"], expected.rotation, atol=POSE_TOL)
    return reference


def test_dragging_a_motor_slider_moves_the_double_layer_and_its_readouts(
    page, double_explorer, double
):
    _open(page, double_explorer.url, double)
    before = _state(page)
    readout_before = page.inner_text("#poses")
    picture_before = headless.screenshot(page)
    _drag(page, "#motor-0", 0.2, 0.4)
    after = _settled(page, before["seq"])
    assert after["ok"] and after["request"] == "motors"
    # The sliders show the motors the page asked for, and the page reports their FK.
    sliders = _slider_values(page, 3)
    np.testing.assert_allclose(after["motors"], sliders, atol=1e-12)
    assert abs(after["motors"][0] - before["motors"][0]) > np.radians(5.0)
    reference = _assert_reported_pose_is_fk(after, double, sliders)
    # The 3D view draws that pose, and its pixels moved.
    top = double.platform_names[-1]
    np.testing.assert_allclose(
        _node_pose(page, f"{top}_0"), reference.frames[top].homogeneous, atol=1e-6
    )
    assert headless.changed_fraction(picture_before, headless.screenshot(page)) > 0.01
    # The readouts changed, and they show the reported pose (mm, 3 decimals).
    readout = page.inner_text("#poses")
    assert readout != readout_before
    shown = ", ".join(f"{1e3 * v:.3f}" for v in after["frames"][top]["position"])
    assert shown in readout
    assert page.inner_text("#mode") == "designed"
    # The analysis of the new pose arrives: mobility and motion type of the paper's stack.
    headless.wait_for(page, "(pose) => explorer.analysis.pose === pose", after["pose"], bool)
    assert page.inner_text("#motion-type").startswith("2R1T")
    assert page.inner_text("#mobility").startswith("3")


def test_unreachable_input_is_refused_with_its_reason_and_the_last_pose_stays(
    page, double_explorer, double
):
    _open(page, double_explorer.url, double)
    good = _state(page)
    assert good["ok"]
    # Motors 1 and 2 set to 0 without a request, then 0 typed for motor 3: the page asks
    # for all three legs flat on the base, where the loops do not close in the designed
    # mode (a singular, folded pose).
    page.evaluate(
        "() => [0, 1].forEach(k => { document.getElementById(`motor-${k}`).value = 0; "
        "document.getElementById(`motor-${k}-value`).value = 0; })"
    )
    top = f"{double.platform_names[-1]}_0"
    pose_before = _node_pose(page, top)
    page.fill("#motor-2-value", "0")
    page.press("#motor-2-value", "Enter")
    refused = _settled(page, good["seq"])
    assert not refused["ok"]
    assert re.match(r"(AssemblyModeError|SingularityError|ConvergenceError): ", refused["message"])
    message = page.locator("#message")
    assert "error" in message.get_attribute("class")
    # In the page's words, with the solver's full text behind "details" (closed at first).
    summary = message.locator(".summary").inner_text()
    assert summary.startswith(refused["summary"]) and "keeps the last good pose" in summary
    assert "=False" not in summary and "mode='any'" not in summary
    details = message.locator("details")
    assert details.get_attribute("open") is None
    assert not message.locator("pre.details").is_visible()
    details.locator("summary").click()
    assert message.locator("pre.details").inner_text() == refused["message"]
    # Same pose reported and drawn; the sliders went back to the pose shown.
    assert refused["motors"] == good["motors"] and refused["frames"] == good["frames"]
    np.testing.assert_allclose(_node_pose(page, top), pose_before, atol=1e-12)
    np.testing.assert_allclose(_slider_values(page, 3), good["motors"], atol=1e-5)


def test_task_slider_moves_the_top_platform_to_the_requested_height(page, double_explorer, double):
    _open(page, double_explorer.url, double)
    top = f"{double.platform_names[-1]}_0"
    pose_before = _node_pose(page, top)
    start = _state(page)
    height = round(1e3 * start["task"][0]) - 15.0  # [mm] 15 mm below the current pose
    page.fill("#task-z-value", str(height))
    page.press("#task-z-value", "Enter")
    state = _settled(page, start["seq"])
    assert state["ok"] and state["request"] == "task", state["message"]
    # Independent check: FK of the motors the IK chose, solved here, puts the top at the
    # slider's height and tilt.
    rx, ry = np.radians([float(page.input_value(f"#task-{a}")) for a in ("rx", "ry")])
    reference = _assert_reported_pose_is_fk(state, double, np.array(state["motors"]))
    np.testing.assert_allclose(top_task(double, reference.q), [height / 1e3, rx, ry], atol=1e-9)
    pose_after = _node_pose(page, top)
    np.testing.assert_allclose(pose_after, reference.frames[double.platform].homogeneous, atol=1e-6)
    assert pose_after[2, 3] == pytest.approx(pose_before[2, 3] - 0.015, abs=0.001)


def test_a_typed_value_beyond_a_limit_is_clamped_and_said_and_each_tab_is_its_own(
    page, browser, double_explorer, double
):
    _open(page, double_explorer.url, double)
    start = _state(page)
    assert page.locator("#clamped").is_hidden()
    page.fill("#motor-0-value", "-170")
    page.press("#motor-0-value", "Enter")
    state = _settled(page, start["seq"])
    # Solved at the limit, and the page says that it clamped the value typed.
    assert state["ok"] and state["motors"][0] == 0.0, state["summary"]
    note = page.inner_text("#clamped")
    assert "-170.00° is outside its limits [0.00, 180.00]°" in note
    assert "clamped to the limit 0.00°" in note
    assert page.input_value("#motor-0-value") == "0.00"
    # The rates: this solve counted in its second (the peak: on a loaded machine the page
    # may be looked at after that second), then no more.
    rates = headless.wait_for(
        page, "() => explorer.rates", None, lambda r: r and r["peak"]["solves"] >= 1
    )
    shown = page.inner_text("#rates")
    assert re.match(r"\d+ solves/s; view \d+ updates/s, \d+ frames/s", shown), shown
    assert rates["peak"]["updates"] >= 1  # the scene commands of that pose
    headless.wait_for(page, "() => explorer.rates.solves", None, lambda n: n == 0)
    assert page.inner_text("#rates").startswith("0 solves/s")
    # A second tab: a session of its own, at home, not this tab's pose.
    other = browser.new_page()
    try:
        other.set_viewport_size(VIEWPORT)
        _open(other, double_explorer.url, double)
        fresh = _state(other)
        assert fresh["motors"] == start["motors"] != state["motors"]
        assert other.inner_text("#tab") != page.inner_text("#tab")
        assert other.inner_text("#tab").startswith("tab ")
    finally:
        other.close()


@pytest.mark.parametrize("typed", ["", "1e999"])
def test_a_typed_entry_that_is_no_number_is_put_back_and_not_sent(
    page, double_explorer, double, typed
):
    """Emptying a motor's box (a word typed there reads as empty), or typing 1e999, puts
    its value back and sends nothing: Number("") is 0, and the page had moved that motor
    to 0."""
    _open(page, double_explorer.url, double)
    start = _state(page)
    shown = page.input_value("#motor-1-value")
    page.fill("#motor-1-value", typed)
    page.press("#motor-1-value", "Tab")
    assert page.input_value("#motor-1-value") == shown
    page.wait_for_timeout(300)  # a request would have been answered by now
    after = _state(page)
    assert after["seq"] == start["seq"] and after["motors"] == start["motors"]
    assert page.evaluate("() => explorer.inflight === null && explorer.pending === null")


def test_ctrl_c_stops_the_explorer_and_frees_its_port(double_explorer):
    _stop_and_check_gone(double_explorer, signal.SIGINT, 130)


def test_a_corpus_robot_follows_its_motor_slider(page, explorers):
    mech = rsrkit.load(EXTERNAL_DIR / "5bar_linkage")
    explorer = explorers["5bar"]
    _open(page, explorer.url, mech)
    assert page.locator("#task-section").is_hidden()  # no 3-RSR task for a 5-bar
    # Each motor's whole name, on a row of its own as wide as the panel (robots name their
    # legs at either end: digit_like_2legs' motor_hip_x and motor_hip_x_left).
    names = page.locator("#motors .name")
    for k, name in enumerate(mech.actuation.motors):
        assert names.nth(k).inner_text() == name
        assert names.nth(k).evaluate("n => n.scrollWidth <= n.clientWidth && n.clientWidth > 250")
    before = _state(page)
    rod = mech.visual_model.geometryObjects[-1].name
    rod_before = _node_pose(page, rod)
    _drag(page, "#motor-0", 0.45, 0.6)
    after = _settled(page, before["seq"])
    assert after["ok"], after["message"]
    sliders = _slider_values(page, len(mech.actuation.motors))
    np.testing.assert_allclose(after["motors"], sliders, atol=1e-12)
    assert abs(after["motors"][0] - before["motors"][0]) > np.radians(5.0)
    reference = _assert_reported_pose_is_fk(after, mech, sliders)
    # The drawn bodies sit where Pinocchio puts their geometry at the new pose.
    placements = mech.visual_model.createData()
    pin.updateGeometryPlacements(
        mech.model, mech.model.createData(), mech.visual_model, placements, reference.q
    )
    rod_after = _node_pose(page, rod)
    np.testing.assert_allclose(rod_after, placements.oMg[-1].homogeneous, atol=1e-6)
    assert not np.allclose(rod_after, rod_before, atol=1e-3)
    _stop_and_check_gone(explorer, signal.SIGTERM, 128 + signal.SIGTERM)
