"""The explorer as several users see it, without a browser: each websocket (a browser tab)
gets a session of its own, bounded in number and ended with its socket; a refusal is said
in the page's words with the full error as details, and the page's toggle that the advice
names lets the request through."""

from __future__ import annotations

import asyncio
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from tornado.httpclient import HTTPRequest
from tornado.websocket import websocket_connect

import rsrkit
from rsrkit.errors import AssemblyModeError
from rsrkit.viz.explorer import ExplorerServer
from rsrkit.viz.explorer import server as explorer_server
from rsrkit.viz.explorer.channel import SceneChannel, visualizer
from rsrkit.viz.explorer.session import ExplorerSession

TIMEOUT = 20.0
ROBOTS = Path(__file__).resolve().parent / "data" / "robots"


async def _connect(port: int, path: str = "/ws"):
    request = HTTPRequest(f"ws://127.0.0.1:{port}{path}", request_timeout=TIMEOUT)
    return await websocket_connect(request)


async def _next(socket, kind: str, ident=None) -> dict:
    """The next JSON message of type ``kind`` (with ``ident``, if given)."""
    while True:
        message = await asyncio.wait_for(socket.read_message(), TIMEOUT)
        assert message is not None, "the server closed the socket"
        if isinstance(message, bytes):
            continue
        data = json.loads(message)
        if data["type"] == kind and (ident is None or data.get("id") == ident):
            return data


async def _quiet(socket, seconds: float) -> list[dict]:
    """The JSON messages that arrive within ``seconds``."""
    out = []
    try:
        while True:
            message = await asyncio.wait_for(socket.read_message(), seconds)
            if message is None:
                break
            if not isinstance(message, bytes):
                out.append(json.loads(message))
    except TimeoutError:
        pass
    return out


def test_two_tabs_have_sessions_of_their_own(double):
    moved = np.radians([40.0, 45.0, 50.0]).tolist()

    async def two_tabs(server: ExplorerServer) -> None:
        a, b = await _connect(server.port), await _connect(server.port)
        tab_a, tab_b = await _next(a, "controls"), await _next(b, "controls")
        assert tab_a["drives"] and tab_b["drives"] and tab_a["tab"] != tab_b["tab"]
        home_b = await _next(b, "state")
        await _next(a, "state")
        # Tab a is refused (every leg flat: singular), then moves; tab b sees neither.
        a.write_message(json.dumps({"op": "motors", "values": [0.0, 0.0, 0.0], "id": 1}))
        assert not (await _next(a, "state", 1))["ok"]
        a.write_message(json.dumps({"op": "motors", "values": moved, "id": 2}))
        state_a = await _next(a, "state", 2)
        assert state_a["ok"]
        assert [m for m in await _quiet(b, 0.3) if m["type"] == "state"] == []
        sessions = {n: t.session for n, t in server.tabs.items()}
        assert len(sessions) == 3 and len({id(s) for s in sessions.values()}) == 3
        np.testing.assert_allclose(sessions[tab_a["tab"]].readout.motors, moved, atol=1e-12)
        assert sessions[tab_b["tab"]].readout.motors.tolist() == home_b["motors"]
        # Each tab has its own scene: b's platform is still drawn at home.
        top = "/meshcat/rsrkit/visuals/l2_platform_0"
        drawn_b = server.tabs[tab_b["tab"]].channel.transform(top)
        np.testing.assert_allclose(
            drawn_b,
            double.forward_kinematics(home_b["motors"]).frames["l2_platform"].homogeneous,
            atol=1e-9,
        )
        # A view of tab a mirrors it, and says so.
        view = await _connect(server.port, f"/ws?mirror={tab_a['tab']}")
        mirrored = await _next(view, "controls")
        assert (mirrored["tab"], mirrored["drives"]) == (tab_a["tab"], False)
        assert (await _next(view, "state"))["motors"] == state_a["motors"]
        # Tab a closes: its session ends, and its view is told why.
        a.close()
        closed = await _next(view, "closed")
        assert f"tab {tab_a['tab']} was closed" in closed["message"]
        assert sorted(server.tabs) == [0, tab_b["tab"]]
        b.close()

    with ExplorerServer(double.copy()) as server:
        asyncio.run(two_tabs(server))


def test_tabs_beyond_the_bound_are_refused_with_the_reason(double, monkeypatch):
    monkeypatch.setattr(explorer_server, "MAX_TABS", 1)

    async def three_tabs(server: ExplorerServer) -> None:
        first = await _connect(server.port)
        await _next(first, "controls")
        second = await _connect(server.port)
        refused = await _next(second, "closed")
        assert "already serves 1 tabs" in refused["message"]
        assert await asyncio.wait_for(second.read_message(), TIMEOUT) is None  # closed
        first.close()
        for _ in range(100):  # the server sees the close
            if len(server.tabs) == 1:
                break
            await asyncio.sleep(0.02)
        third = await _connect(server.port)  # a place is free again
        assert (await _next(third, "controls"))["drives"]
        third.close()

    with ExplorerServer(double.copy()) as server:
        asyncio.run(three_tabs(server))


def test_a_limit_refusal_says_what_to_untick_and_unticking_it_goes_there(double):
    session = ExplorerSession(double.copy(), visualizer(SceneChannel()))
    tab = session.fork(visualizer(SceneChannel()))
    refused = tab.move_motors([4.0, 0.5, 0.5])
    assert not refused.ok and refused.actions == ("limits",)
    assert refused.summary.startswith("Motor l1_input_1 at 229.18° is outside its limits")
    assert "Untick \u201crespect joint limits\u201d" in refused.summary
    assert "respect_limits=False" not in refused.summary  # the API's words stay in details
    assert refused.message.startswith("LimitError: ") and "respect_limits=False" in refused.message
    lifted = tab.toggle("limits", False)  # the refused request is asked again
    assert lifted is not None and lifted.ok and lifted.request == "motors"
    np.testing.assert_allclose(lifted.motors, [4.0, 0.5, 0.5], atol=1e-12)
    free = rsrkit.load("rsr_double", respect_limits=False)
    reference = free.forward_kinematics([4.0, 0.5, 0.5], q0=free.q0)
    assert free.loop_residual(lifted.q) < 1e-9
    np.testing.assert_allclose(lifted.motors, reference.motors, atol=1e-12)
    # The other session (the one it was forked from) still respects the limits.
    assert session.mech.respect_limits and not session.move_motors([4.0, 0.5, 0.5]).ok


def test_a_branch_refusal_offers_the_mode_toggle_which_follows_it():
    """5bar_linkage_iso3d at (-2.074, -2.146) closes only across a singularity from home
    (tests/test_refusals.py); the page says so and "assembly mode: any" goes there."""
    mech = rsrkit.load(ROBOTS / "5bar_linkage_iso3d")
    motors = [-2.074310087827426, -2.1459648271553395]
    with pytest.raises(AssemblyModeError):
        mech.forward_kinematics(motors)
    session = ExplorerSession(mech.copy(), visualizer(SceneChannel()))
    refused = session.move_motors(motors)
    assert not refused.ok and refused.actions == ("any_mode",)
    assert "another branch" in refused.summary and "assembly mode: any" in refused.summary
    assert "mode='any'" not in refused.summary and "mode='any'" in refused.message
    followed = session.toggle("any_mode", True)
    assert followed is not None and followed.ok
    assert mech.loop_residual(followed.q) < 1e-9
    np.testing.assert_allclose(followed.motors, motors, atol=1e-12)


def test_the_analysis_reports_every_end_effector_and_what_a_flag_means(double):
    session = ExplorerSession(double.copy(), visualizer(SceneChannel()))
    home = session.analyse(session.readout)
    assert home.at_home and home.platform == double.platform
    # Each layer's platform moves with 3 DOF, two rotations and a translation (the paper).
    assert home.end_effectors == {name: (3, "2R1T") for name in double.end_effectors}
    assert home.singular == () and home.meaning == {}
    moved = session.analyse(session.move_motors(np.radians([40.0, 45.0, 50.0])))
    assert not moved.at_home
    flagged = replace(moved, singular=("constraint", "forward"))
    assert list(flagged.meaning) == ["constraint", "forward"]
    assert "loops' Jacobian loses rank" in flagged.as_json()["meaning"]["constraint"]


@pytest.mark.parametrize("number", ["\u00b2", "1" * 5000, "-1", " 1"])
def test_a_tab_number_that_is_no_plain_number_is_no_tab(double, number):
    """``/state?tab=`` and ``/ws?mirror=`` with a superscript digit (str.isdigit accepts
    it, int() does not) or 5 000 digits (past int's limit): 404 and the page's "no tab"
    closing message, where the server answered 500 with a traceback."""
    from urllib.parse import quote

    from tornado.httpclient import AsyncHTTPClient, HTTPClientError

    async def ask(server: ExplorerServer) -> None:
        with pytest.raises(HTTPClientError) as caught:
            await AsyncHTTPClient().fetch(
                f"http://127.0.0.1:{server.port}/state?tab={quote(number)}",
                request_timeout=TIMEOUT,
            )
        assert caught.value.code == 404
        socket = await _connect(server.port, f"/ws?mirror={quote(number)}")
        closed = await _next(socket, "closed")
        assert "no tab" in closed["message"]

    with ExplorerServer(double.copy()) as server:
        asyncio.run(ask(server))
