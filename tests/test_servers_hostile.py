"""The servers against a hostile page or user, with real requests on loopback: both the
explorer and the meshcat viewer answer only their own loopback addresses (DNS
rebinding: another Host or Origin gets 403, also on the websocket upgrade), a
malformed message is answered with an error and the same socket goes on serving, a
hostile target is refused at once and Ctrl-C stops the explorer promptly, and a bad
``--host`` is one line and exit 2, at once, without a name lookup."""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import re
import selectors
import signal
import socket as socket_module
import subprocess
import sys
import time

import pytest
from tornado.httpclient import AsyncHTTPClient, HTTPClientError, HTTPRequest
from tornado.websocket import websocket_connect

from rsrkit import _hosts
from rsrkit._compat import meshcat as meshcat_compat
from rsrkit.cli import main
from rsrkit.viz.explorer import ExplorerServer, ExplorerSession

TIMEOUT = 20.0
#: Ctrl-C to exit: a request solved at that moment is bounded well below this [s].
SIGINT_EXIT_SECONDS = 5.0


# -- the rule ------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("header", "listen", "allowed"),
    [
        ("127.0.0.1:8000", "127.0.0.1", True),
        ("localhost:8000", "127.0.0.1", True),
        ("LOCALHOST:8000", "127.0.0.1", True),
        ("[::1]:8000", "127.0.0.1", True),
        ("127.0.0.1:8001", "127.0.0.1", False),  # another port
        ("127.0.0.1", "127.0.0.1", False),  # no port: 80
        ("evil.example:8000", "127.0.0.1", False),  # DNS rebinding
        ("localhost.evil.example:8000", "127.0.0.1", False),
        ("127.0.0.1.nip.io:8000", "127.0.0.1", False),
        ("10.1.2.3:8000", "127.0.0.1", False),  # not what it listens on
        ("10.1.2.3:8000", "10.1.2.3", True),  # named on purpose
        ("10.1.2.4:8000", "10.1.2.3", False),
        ("10.1.2.3:8000", "0.0.0.0", True),  # every interface: any address literal
        ("[fe80::1]:8000", "::", True),
        ("evil.example:8000", "0.0.0.0", False),  # but never a name
        ("127.0.0.1:80x", "127.0.0.1", False),
        ("::1:8000", "::1", False),  # an IPv6 literal needs brackets
        ("", "127.0.0.1", False),
        (None, "127.0.0.1", False),
    ],
)
def test_host_rule(header, listen, allowed):
    assert _hosts.host_allowed(header, listen, 8000) is allowed


@pytest.mark.parametrize(
    ("origin", "allowed"),
    [
        (None, True),  # not a browser: the Host decides
        ("http://127.0.0.1:8000", True),
        ("http://localhost:8000", True),
        ("https://[::1]:8000", True),
        ("http://evil.example:8000", False),
        ("http://127.0.0.1:9999", False),
        ("null", False),
        ("file://", False),
        ("http://user@127.0.0.1:8000", False),
    ],
)
def test_origin_rule(origin, allowed):
    assert _hosts.origin_allowed(origin, "127.0.0.1", 8000) is allowed


# -- real requests ---------------------------------------------------------------------------
async def _fetch(port: int, path: str, host: str) -> int:
    client = AsyncHTTPClient(force_instance=True)
    try:
        request = HTTPRequest(
            f"http://127.0.0.1:{port}{path}", headers={"Host": host}, request_timeout=TIMEOUT
        )
        return (await client.fetch(request, raise_error=False)).code
    finally:
        client.close()


async def _connect(port: int, path: str, headers: dict):
    request = HTTPRequest(f"ws://127.0.0.1:{port}{path}", headers=headers, request_timeout=TIMEOUT)
    return await websocket_connect(request)


async def _upgrade_code(port: int, path: str, headers: dict) -> int:
    """101 if the websocket opened, else the HTTP status of the refusal."""
    try:
        socket = await _connect(port, path, headers)
    except HTTPClientError as exc:
        return exc.code
    socket.close()
    return 101


def _assert_loopback_only(port: int, page: str, socket_path: str) -> None:
    good = f"127.0.0.1:{port}"
    codes = {
        host: asyncio.run(_fetch(port, page, host))
        for host in (good, f"localhost:{port}", f"[::1]:{port}", f"evil.example:{port}")
    }
    assert codes == {
        good: 200,
        f"localhost:{port}": 200,
        f"[::1]:{port}": 200,
        f"evil.example:{port}": 403,
    }
    evil = {"Host": f"evil.example:{port}", "Origin": f"http://evil.example:{port}"}
    upgrades = [
        ({"Host": good, "Origin": f"http://{good}"}, 101),
        ({"Host": good}, 101),  # not a browser
        (evil, 403),  # the rebinding page
        ({"Host": good, "Origin": f"http://evil.example:{port}"}, 403),
        ({"Host": f"evil.example:{port}"}, 403),
    ]
    for headers, code in upgrades:
        assert asyncio.run(_upgrade_code(port, socket_path, headers)) == code, headers


@pytest.fixture(scope="module")
def explorer(double):
    with ExplorerServer(double.copy()) as server:
        yield server


def test_explorer_answers_only_its_loopback_addresses(explorer):
    _assert_loopback_only(explorer.port, "/", "/ws")
    assert asyncio.run(_fetch(explorer.port, "/state", f"evil.example:{explorer.port}")) == 403


def test_viewer_answers_only_its_loopback_addresses():
    vis = meshcat_compat.start_visualizer()
    try:
        port = int(re.search(r":(\d+)/", vis.url()).group(1))
        _assert_loopback_only(port, "/static/", "/")
    finally:
        meshcat_compat.stop_server(vis)


def test_explorer_on_every_interface_answers_address_literals_not_names(double):
    with ExplorerServer(double.copy(), host="0.0.0.0") as server:
        port = server.port
        assert asyncio.run(_fetch(port, "/", f"192.0.2.7:{port}")) == 200
        assert asyncio.run(_fetch(port, "/", f"evil.example:{port}")) == 403


# -- malformed messages ----------------------------------------------------------------------
MALFORMED = [
    "not json",
    b"\xff\xfe\x00",  # not UTF-8
    "[" * 100_000,
    "[" * 100_000 + "]" * 100_000,
    '{"op": "task", "z": 1' + "0" * 400 + ', "rx": 0, "ry": 0}',
    '{"op": "motors", "values": [1' + "0" * 400 + ", 0, 0]}",
    '{"op": "task", "z": 1e400, "rx": 0, "ry": 0}',
    '{"op": "task", "z": NaN, "rx": 0, "ry": 0}',
    '{"op": "motors", "values": {"a": 1}}',
    '{"op": "motors", "values": [[1, 2, 3]]}',
    '{"op": "target", "frame": "l2_platform", "position": "up"}',
    '{"op": "toggle", "name": ["screws"], "on": true}',
    '{"op": "toggle", "name": "screws", "on": "yes"}',
    '{"op": "where", "frame": null}',
    '{"op": 5}',
    '{"op": "motors", "id": [1, 2], "values": [0.7, 0.7, 0.7]}',
    "5",
    "null",
]


async def _reply(socket, kinds: tuple[str, ...], ident=None) -> dict:
    """The next JSON message of one of ``kinds`` (with ``ident`` if given)."""
    while True:
        message = await asyncio.wait_for(socket.read_message(), TIMEOUT)
        assert message is not None, "the server dropped the socket"
        if isinstance(message, bytes):  # scene commands
            continue
        data = json.loads(message)
        if data["type"] in kinds and (ident is None or data.get("id") == ident):
            return data


async def _hostile_session(port: int, good_motors: list[float]) -> list[dict]:
    socket = await _connect(port, "/ws", {})
    try:
        replies = []
        for k, message in enumerate(MALFORMED):
            socket.write_message(message, binary=isinstance(message, bytes))
            replies.append(await _reply(socket, ("error",)))
            # The same socket still answers a good request, with its id.
            socket.write_message(json.dumps({"op": "motors", "values": good_motors, "id": k}))
            state = await _reply(socket, ("state",), ident=k)
            assert state["ok"], state["message"]
        return replies
    finally:
        socket.close()


def test_explorer_answers_malformed_messages_and_the_socket_goes_on(explorer, caplog):
    good = list(explorer.session.readout.motors)
    with caplog.at_level(logging.WARNING):
        replies = asyncio.run(_hostile_session(explorer.port, good))
    assert [r["type"] for r in replies] == ["error"] * len(MALFORMED)
    words = [
        "not JSON",
        "not JSON",
        "nested too deeply",
        "nested too deeply",
        "z is too large",
        "values[0] is too large",
        "z must be finite",
        "z must be finite",
        "values must be a list",
        "values[0] must be a number",
        "position must be a list of 3",
        "name must be a name",
        "on must be true or false",
        "frame must be a name",
        "op must be a name",
        "request id must be",
        "requests are JSON objects",
        "requests are JSON objects",
    ]
    for reply, word in zip(replies, words, strict=True):
        assert word in reply["message"], (word, reply)
    assert not [r for r in caplog.records if r.levelno >= logging.WARNING], caplog.text


async def _viewer_session(port: int) -> list[dict]:
    socket = await _connect(port, "/", {})
    try:
        replies = []
        for message in ("[" * 100_000, "not json", '{"data": 1' + "0" * 400 + "}", "{}"):
            socket.write_message(message)
            while True:
                reply = await asyncio.wait_for(socket.read_message(), TIMEOUT)
                assert reply is not None, "the viewer dropped the socket"
                if isinstance(reply, str):
                    replies.append(json.loads(reply))
                    break
        return replies
    finally:
        socket.close()


def test_viewer_answers_malformed_messages_and_the_socket_goes_on():
    vis = meshcat_compat.start_visualizer()
    try:
        port = int(re.search(r":(\d+)/", vis.url()).group(1))
        replies = asyncio.run(_viewer_session(port))
        # A malformed zmq request is answered too, and the next one still works.
        socket = vis.window.zmq_socket
        socket.send_multipart([b"\xff\xfe"])
        assert socket.recv().startswith(b"error: UnicodeDecodeError")
        socket.send_multipart([b"set_transform", b"/a"])  # 2 frames of 3
        assert socket.recv().startswith(b"error")
        socket.send(b"url")
        assert socket.recv().decode() == vis.url()
    finally:
        meshcat_compat.stop_server(vis)
    assert [r["type"] for r in replies] == ["error"] * 4
    assert all("no image was asked for" in r["message"] for r in replies)


async def _capture_session(port: int, zmq_socket) -> tuple[list[dict], bytes]:
    """A page asked for an image (over zmq) answers junk first, then the image."""
    socket = await _connect(port, "/", {})
    try:

        def capture() -> bytes:
            zmq_socket.send_multipart([b"capture_image", b"", b"asked"])
            return zmq_socket.recv()

        image = asyncio.get_running_loop().run_in_executor(None, capture)
        while await asyncio.wait_for(socket.read_message(), TIMEOUT) != b"asked":
            pass  # the scene first
        errors = []
        for junk in ("[" * 100_000, '{"data": "data:image/png;base64,@@"}'):
            socket.write_message(junk)
            errors.append(json.loads(await asyncio.wait_for(socket.read_message(), TIMEOUT)))
        socket.write_message(json.dumps({"data": "data:image/png;base64,aGVsbG8="}))
        return errors, await asyncio.wait_for(image, TIMEOUT)
    finally:
        socket.close()


def test_viewer_forwards_a_capture_after_malformed_replies_on_the_same_socket():
    vis = meshcat_compat.start_visualizer()
    try:
        port = int(re.search(r":(\d+)/", vis.url()).group(1))
        errors, image = asyncio.run(_capture_session(port, vis.window.zmq_socket))
    finally:
        meshcat_compat.stop_server(vis)
    messages = [e["message"] for e in errors]
    assert messages == ["message nested too deeply", '"data" is not valid base64']
    assert image == b"hello"


def test_viewer_capture_reply_is_checked():
    from rsrkit._compat.meshcat_server import _image

    assert _image(json.dumps({"data": "data:image/png;base64,aGVsbG8="})) == b"hello"
    for message, words in (
        ("[" * 100_000, "nested too deeply"),
        ("{", "not JSON"),
        ('{"data": 5}', "JSON object"),
        ('{"data": "nocomma"}', "data URL"),
        ('{"data": "data:image/png;base64,@@@"}', "base64"),
    ):
        with pytest.raises(ValueError, match=words):
            _image(message)


# -- a hostile target, then Ctrl-C ---------------------------------------------------------------
def test_hostile_target_is_refused_at_once(explorer):
    frame = explorer.session.mech.end_effectors[-1]
    for position in ([1e308, 0, 0.06], [1e160, 0, 0.06], [-1e308, 1e308, 1e308]):
        started = time.perf_counter()
        reply = explorer.request({"op": "target", "frame": frame, "position": position})
        assert time.perf_counter() - started < 1.0
        assert not reply["ok"] and "out of reach" in reply["message"], reply


def _start_explorer() -> tuple[subprocess.Popen, int]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "rsrkit", "explore", "--mechanism", "single", "--port", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    selector = selectors.DefaultSelector()
    selector.register(proc.stdout, selectors.EVENT_READ)
    deadline = time.monotonic() + 60.0
    while time.monotonic() < deadline and selector.select(deadline - time.monotonic()):
        match = re.search(r"http://127\.0\.0\.1:(\d+)/", proc.stdout.readline())
        if match:
            return proc, int(match.group(1))
    proc.kill()
    pytest.fail(f"rsrkit explore printed no URL; stderr:\n{proc.communicate(timeout=10)[1]}")


async def _hostile_then_solving(port: int) -> None:
    socket = await _connect(port, "/ws", {})
    for message in MALFORMED[2:6]:
        socket.write_message(message)
        await _reply(socket, ("error",))
    hostile = {"op": "target", "frame": "l1_platform", "position": [1e308, 0, 0.06], "id": 1}
    socket.write_message(json.dumps(hostile))
    assert "out of reach" in (await _reply(socket, ("state",), ident=1))["message"]
    # A far target within reach of the check: the server is solving when Ctrl-C comes.
    far = {"op": "target", "frame": "l1_platform", "position": [5.0, 5.0, 5.0], "id": 2}
    socket.write_message(json.dumps(far))
    await asyncio.sleep(0.02)


def test_ctrl_c_stops_the_explorer_promptly_after_hostile_messages():
    proc, port = _start_explorer()
    try:
        asyncio.run(_hostile_then_solving(port))
        started = time.monotonic()
        proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=30)
        elapsed = time.monotonic() - started
        _, err = proc.communicate(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert code == 130, err
    assert elapsed < SIGINT_EXIT_SECONDS, elapsed
    assert "Traceback" not in err, err


# -- bad --host values ---------------------------------------------------------------------------
@pytest.mark.parametrize("command", ["view", "explore"])
@pytest.mark.parametrize(
    ("host", "words"),
    [
        ("", "host is empty"),
        ("256.1.1.1", "'256.1.1.1' is not an IP address"),
        ("no.such.host.invalid", "'no.such.host.invalid' is not an IP address"),
        ("h" * 300, "(300 characters) is not an IP address"),
        ("10.255.255.1", "cannot listen on host '10.255.255.1'"),
        ("224.0.0.1", "'224.0.0.1' is a multicast address"),
    ],
    ids=["empty", "256.1.1.1", "unknown-name", "300-chars", "not-this-machine", "multicast"],
)
def test_bad_host_is_one_line_exit_2_at_once(command, host, words, capsys):
    started = time.perf_counter()
    assert main([command, "--mechanism", "single", "--host", host]) == 2
    assert time.perf_counter() - started < 2.0
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], lines


def test_view_refuses_ipv6_which_its_meshcat_server_cannot_serve(capsys):
    assert main(["view", "--mechanism", "single", "--host", "::1"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "'::1' is an IPv6 address" in lines[0], lines


def test_api_refuses_a_bad_host_before_starting_anything(double):
    from rsrkit import ParameterError

    for host in ("", "no.such.host.invalid"):
        with pytest.raises(ParameterError, match="host"):
            ExplorerServer(double, host=host)
        with pytest.raises(ParameterError, match="host"):
            meshcat_compat.start_visualizer(host)


def test_every_interface_only_when_named_and_then_warned():
    assert _hosts.exposure_warning("127.0.0.1") is None
    assert _hosts.exposure_warning("localhost") is None
    assert _hosts.exposure_warning("::1") is None
    assert "every interface" in _hosts.exposure_warning("0.0.0.0")
    assert "every interface" in _hosts.exposure_warning("::")


def test_a_signal_during_a_solve_stops_serve_at_once(double, monkeypatch):
    """serve() in the main thread, a request that holds the loop (a solve made to take
    30 s), and SIGINT once it runs: serve raises KeyboardInterrupt at once."""
    import os
    import threading

    server = ExplorerServer(double.copy())
    solving = threading.Event()

    def endless_solve(_session, frame, position):
        solving.set()
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            time.sleep(0.01)
        raise AssertionError("the signal did not interrupt the solve")

    # The page's tab gets its own session: every session's solve is made to hold the loop.
    monkeypatch.setattr(ExplorerSession, "move_target", endless_solve)

    async def ask() -> None:
        socket = await _connect(server.port, "/ws", {})
        socket.write_message(json.dumps({"op": "target", "frame": "x", "position": [0, 0, 0]}))
        await asyncio.sleep(60.0)

    def page() -> None:
        with contextlib.suppress(Exception):
            asyncio.run(ask())

    def interrupt() -> None:
        if solving.wait(TIMEOUT):
            os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=page, daemon=True).start()
    threading.Thread(target=interrupt, daemon=True).start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        server.serve()
    assert solving.is_set()
    assert time.monotonic() - started < SIGINT_EXIT_SECONDS
    server.stop()
    with socket_module.socket() as probe:
        # The port was released: no listener (the closed connection may be in TIME_WAIT).
        probe.setsockopt(socket_module.SOL_SOCKET, socket_module.SO_REUSEADDR, 1)
        probe.bind(("127.0.0.1", server.port))


def test_explore_on_every_interface_only_when_named_and_warned(monkeypatch, capsys):
    """``explore --host 0.0.0.0`` in this process: it listens on 0.0.0.0, warns in one
    line, and SIGTERM ends it with 128 + 15."""
    import os
    import threading

    listening: list[tuple] = []
    serve = ExplorerServer.serve

    def serve_then_terminate(server):
        def terminate() -> None:
            if server._ready.wait(TIMEOUT):
                listening.extend(s.getsockname()[:2] for s in server._sockets)
                os.kill(os.getpid(), signal.SIGTERM)

        threading.Thread(target=terminate, daemon=True).start()
        return serve(server)

    monkeypatch.setattr(ExplorerServer, "serve", serve_then_terminate)
    assert main(["explore", "--mechanism", "single", "--host", "0.0.0.0"]) == 128 + signal.SIGTERM
    assert [address for address, _ in listening] == ["0.0.0.0"]
    err = capsys.readouterr().err.splitlines()
    warnings = [line for line in err if "warning" in line]
    assert warnings == [
        "rsrkit explore: warning: listening on every interface (--host 0.0.0.0): anyone who "
        "can reach this machine on that port can read and drive the server"
    ]


def test_export_html_on_every_interface_warns_like_view_and_explore(monkeypatch, tmp_path, capsys):
    """``export-html --host 0.0.0.0``: the page's meshcat server gets the checked host and
    the command warns in one line, as view and explore do (it said nothing). The page
    builder is replaced here, so that no server listens on every interface."""
    from rsrkit.viz import html_export

    hosts: list[str] = []

    def record(mech, out, *args, host, **kwargs):
        hosts.append(host)
        return out

    monkeypatch.setattr(html_export, "export_html", record)
    out = tmp_path / "page.html"
    assert (
        main(["export-html", "--mechanism", "single", "--out", str(out), "--host", "0.0.0.0"]) == 0
    )
    assert hosts == ["0.0.0.0"]
    warnings = [line for line in capsys.readouterr().err.splitlines() if "warning" in line]
    assert warnings == [
        "rsrkit export-html: warning: listening on every interface (--host 0.0.0.0): anyone "
        "who can reach this machine on that port can read and drive the server"
    ]
