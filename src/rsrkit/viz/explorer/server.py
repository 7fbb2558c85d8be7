"""The explorer's web server: one page with the controls beside meshcat's 3D view.

One tornado server in this process, bound to one address (127.0.0.1 by default; any
request whose Host or Origin is not that address gets 403, see ``rsrkit._hosts``), serves
the page, meshcat's viewer JavaScript (from the meshcat package) and one websocket per
page. Each page (``/``) is a tab with a session of its own (its solver state, pose,
toggles and scene), at most [`MAX_TABS`][] at once, ended when its socket closes;
``/view?mirror=N`` shows tab N's scene, and ``/view`` alone tab 0, the session of the
Python caller ([`ExplorerServer.request`][], the notebook widget). Over the websocket
the page sends requests as JSON (motor values, a task, a frame target, toggles) and
receives the readouts as JSON and the scene as meshcat's own binary commands, which
its ``MeshCat.Viewer`` draws (``handle_command_bytearray``): no meshcat server process,
nothing left behind when the server stops.

Requests are answered in order on the server's loop; a page sends its next request only
when the previous one is answered, the latest slider value winning, so a fast slider
never builds a backlog. The DOF analysis runs in a worker thread once the pose has
settled for [`ANALYSIS_DELAY`][] seconds.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import re
import signal
import threading
from concurrent.futures import Future, ThreadPoolExecutor
from importlib import resources

import tornado.escape
import tornado.httpserver
import tornado.netutil
import tornado.web
import tornado.websocket
from meshcat.servers.zmqserver import VIEWER_ROOT
from tornado.log import app_log

from ..._hosts import DEFAULT_HOST, GuardedApplication, check_host
from ...core.mechanism import Mechanism
from ...errors import ParameterError, RsrkitError
from ..legend import legend_entries, legend_html
from . import requests
from .channel import SceneChannel, visualizer
from .session import ExplorerSession

__all__ = ["ANALYSIS_DELAY", "MAX_TABS", "ExplorerServer"]

#: Quiet time [s] after the last accepted pose before the analysis runs.
ANALYSIS_DELAY = 0.15
#: Most browser tabs served at once, each with its own session (besides tab 0).
MAX_TABS = 8
#: A tab number in a request (``?tab=N``, ``?mirror=N``): ASCII digits, a few of them
#: (str.isdigit takes "²", and int() refuses it; a 5 000-digit one passes int's limit).
_TAB_NUMBER = re.compile(r"[0-9]{1,6}")
#: Signals that stop :meth:`ExplorerServer.serve` (run from the main thread).
_STOP_SIGNALS = tuple(
    getattr(signal, n) for n in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, n)
)


def _asset(name: str) -> str:
    return resources.files(__package__).joinpath("static", name).read_text(encoding="utf-8")


class ExplorerServer:
    """An explorer of ``mech`` served on ``http://host:port/``.

    Use [`serve`][] to run it in the calling thread until interrupted, or
    [`start`][] / [`stop`][] to run it in a background thread (notebooks, tests).

    Attributes:
        session: the explorer state (mechanism, scene, last good pose).
        url: the explorer page; ``url + "view"`` is the 3D view alone.
    """

    def __init__(self, mech: Mechanism, host: str = DEFAULT_HOST, port: int = 0):
        if isinstance(port, bool) or not isinstance(port, int) or not 0 <= port <= 65535:
            raise ParameterError(f"port must be an integer in [0, 65535], got {port!r}")
        host = check_host(host)
        channel = SceneChannel()
        #: The open tabs by number; tab 0 is the Python caller's and lives as long as the server.
        self.tabs: dict[int, _Tab] = {}
        self.tabs[0] = _Tab(self, 0, ExplorerSession(mech, visualizer(channel)), channel)
        self._tab_count = 0
        try:
            self._sockets = tornado.netutil.bind_sockets(port, address=host)
        except OSError as exc:
            raise ParameterError(f"cannot listen on {host}:{port}: {exc.strerror}") from None
        self.host = host
        self.port = int(self._sockets[0].getsockname()[1])
        shown = f"[{host}]" if ":" in host else host
        self.url = f"http://{shown}:{self.port}/"
        #: Callables given every message sent to tab 0's pages (on the server's thread).
        self.listeners: list = []
        self._executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix="rsrkit-explorer")
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stopped: asyncio.Event | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self._answering = False  # a request is being answered (solved) on the loop
        self._signalled: list[int] = []

    # -- running ------------------------------------------------------------------------------
    def serve(self) -> int | None:
        """Serve in this thread until [`stop`][] or a signal.

        From the main thread, SIGINT (Ctrl-C), SIGTERM and SIGHUP stop the server at once,
        also in the middle of a request (which is abandoned), and release the port; then
        Ctrl-C raises KeyboardInterrupt and the others are returned.

        Returns:
            The number of the signal that stopped the server, None after [`stop`][].
        """
        caught: list[int] = []

        def on_signal(signum: int, _frame) -> None:
            caught.append(signum)
            self._call(self._stop_serving)
            if self._answering:  # a solve holds the loop: abandon it
                raise KeyboardInterrupt

        main = threading.current_thread() is threading.main_thread()
        previous = {s: signal.signal(s, on_signal) for s in _STOP_SIGNALS} if main else {}
        self._signalled = caught
        try:
            asyncio.run(self._main())
        finally:
            for signum, handler in previous.items():
                signal.signal(signum, handler)
            self._close_sockets()
        if caught and caught[0] == signal.SIGINT:
            raise KeyboardInterrupt
        return caught[0] if caught else None

    def _stop_serving(self) -> None:
        if self._stopped is not None:
            self._stopped.set()

    def start(self) -> ExplorerServer:
        """Serve from a background (daemon) thread; returns once the server listens."""
        self._thread = threading.Thread(target=self.serve, name="rsrkit-explorer", daemon=True)
        self._thread.start()
        self._ready.wait(30.0)
        return self

    def stop(self, timeout: float = 10.0) -> None:
        """Stop serving and release the port (idempotent); waits up to ``timeout`` [s] for
        the server's thread."""
        loop, stopped = self._loop, self._stopped
        if loop is not None and stopped is not None and not loop.is_closed():
            with contextlib.suppress(RuntimeError):
                loop.call_soon_threadsafe(stopped.set)
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join(timeout)
        self._close_sockets()
        self._executor.shutdown(wait=False, cancel_futures=True)

    def __enter__(self) -> ExplorerServer:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    async def _main(self) -> None:
        self._loop = asyncio.get_running_loop()
        self._stopped = asyncio.Event()
        if self._signalled:  # a signal came before the loop ran
            self._stopped.set()
        app = GuardedApplication(
            [
                (r"/", _Page, {"server": self, "page": "explorer.html"}),
                (r"/view", _Page, {"server": self, "page": "view.html"}),
                (r"/explorer\.js", _Script, {"name": "explorer.js"}),
                (r"/meshcat/(main\.min\.js)", tornado.web.StaticFileHandler, {"path": VIEWER_ROOT}),
                (r"/state", _State, {"server": self}),
                (r"/ws", _Socket, {"server": self}),
            ],
            listen=self.host,
            port=self.port,
            websocket_max_message_size=1 << 20,
        )
        http = tornado.httpserver.HTTPServer(app)
        http.add_sockets(self._sockets)
        self._ready.set()
        self.tabs[0].schedule_analysis(0.0)
        try:
            await self._stopped.wait()
        finally:
            http.stop()
            for tab in list(self.tabs.values()):
                for client in list(tab.clients):
                    client.close()
            with contextlib.suppress(Exception):
                await asyncio.wait_for(http.close_all_connections(), 2.0)

    def _close_sockets(self) -> None:
        for sock in self._sockets:
            with contextlib.suppress(OSError):
                sock.close()

    # -- tabs ------------------------------------------------------------------------------
    @property
    def session(self) -> ExplorerSession:
        """Tab 0's session: the one [`request`][] drives and ``/view`` shows."""
        return self.tabs[0].session

    def _open_tab(self) -> _Tab:
        """A new tab: a session of its own, at home, in a scene of its own."""
        if len(self.tabs) > MAX_TABS:  # tab 0 does not count
            raise ParameterError(
                f"this explorer already serves {MAX_TABS} tabs, the most it keeps; close one "
                "(its session ends with it) and reload this page"
            )
        channel = SceneChannel()
        session = self.session.fork(visualizer(channel))
        self._tab_count += 1
        tab = _Tab(self, self._tab_count, session, channel)
        self.tabs[tab.number] = tab
        return tab

    def _close_tab(self, tab: _Tab) -> None:
        if tab.number == 0 or self.tabs.get(tab.number) is not tab:
            return
        del self.tabs[tab.number]
        tab.close()

    def hello(self, client: _Socket, mirror: str | None) -> None:
        """A new page: its own tab (``mirror`` None), or a view of tab ``mirror``; then its
        controls, the scene so far, the state and the last analysis."""
        try:
            if mirror is None:
                tab = self._open_tab()
                tab.driver = client
            else:
                mirrored = self.tabs.get(int(mirror)) if _TAB_NUMBER.fullmatch(mirror) else None
                if mirrored is None:
                    raise ParameterError(
                        f"no tab {mirror!r} to mirror (tabs open: "
                        f"{', '.join(map(str, self.tabs))}); open / for a tab of your own"
                    )
                tab = mirrored
        except ParameterError as exc:
            client.end({"type": "closed", "message": str(exc)})
            return
        client.tab = tab
        tab.clients.add(client)
        session = tab.session
        client.send_json(
            {"type": "controls", **session.controls(), "tab": tab.number, "drives": mirror is None}
        )
        tab.channel.subscribe(client.send_scene)
        client.send_json({"type": "state", **session.readout.as_json(), "id": None})
        if session.analysis is not None and session.analysis.pose == session.readout.pose:
            client.send_json({"type": "analysis", **session.analysis.as_json()})
        if tab.analysis_timer is None and session.analysis is None:
            tab.schedule_analysis(0.0)

    def goodbye(self, client: _Socket) -> None:
        tab = client.tab
        if tab is None:
            return
        tab.clients.discard(client)
        tab.channel.unsubscribe(client.send_scene)
        if client is tab.driver:  # the tab is gone: so is its session
            self._close_tab(tab)

    # -- requests (on the loop) ------------------------------------------------------------
    def handle(self, client: _Socket, message: dict) -> None:
        """Answer one page's request (on the loop), in its tab."""
        tab = client.tab
        if tab is None:
            return
        try:
            reply = self._answer(tab, message)
        except KeyboardInterrupt:  # a signal stopped the server during the solve
            return
        if reply["type"] == "state":
            tab.broadcast_state(reply, client)
        elif reply["type"] != "none":
            client.send_json(reply)

    def request(self, message: dict, timeout: float = 60.0) -> dict:
        """Answer a request from another thread (a notebook widget) in tab 0: the reply
        as JSON, waited for up to ``timeout`` [s]. The pages that view tab 0 see the
        result as if one of them had asked.
        """
        done: Future = Future()

        def run() -> None:
            tab = self.tabs[0]
            try:
                reply = self._answer(tab, message)
                if reply["type"] == "state":
                    tab.broadcast_state(reply, None)
                done.set_result(reply)
            except BaseException as exc:  # handed to the calling thread
                done.set_exception(exc)

        self._call(run)
        return done.result(timeout)

    def _answer(self, tab: _Tab, message: dict) -> dict:
        self._answering = True
        try:
            return tab.reply(message)
        finally:
            self._answering = False

    def _call(self, fn, *args) -> None:
        """Run ``fn(*args)`` on the loop (from any thread)."""
        loop = self._loop
        if loop is not None and not loop.is_closed():
            with contextlib.suppress(RuntimeError):
                loop.call_soon_threadsafe(fn, *args)

    def _notify(self, message: dict) -> None:
        for listener in list(self.listeners):
            listener(message)

    def legend(self) -> str:
        entries = legend_entries(self.session.mech, screws=True, cloud=True)
        return legend_html(entries)


class _Tab:
    """One session in its own scene, and the pages that show it: the page that opened it
    (its driver; the tab ends when that page's socket closes) and any ``/view`` mirrors.
    Tab 0 is the Python caller's ([`ExplorerServer.request`][], the notebook widget).
    """

    def __init__(
        self, server: ExplorerServer, number: int, session: ExplorerSession, channel: SceneChannel
    ):
        self.server = server
        self.number = number
        self.session = session
        self.channel = channel
        self.clients: set[_Socket] = set()
        self.driver: _Socket | None = None
        self.analysis_timer: asyncio.TimerHandle | None = None
        self._analysis_running = False
        self._analysis_dirty = False
        self.closed = False

    def close(self) -> None:
        """End the tab: no more analyses, and its mirrors are told and closed."""
        self.closed = True
        if self.analysis_timer is not None:
            self.analysis_timer.cancel()
            self.analysis_timer = None
        for client in list(self.clients):
            self.channel.unsubscribe(client.send_scene)
            client.end(
                {"type": "closed", "message": f"tab {self.number} was closed; its session ended"}
            )
        self.clients.clear()

    # -- requests ------------------------------------------------------------------------
    def reply(self, message: dict) -> dict:
        op = message.get("op")
        session = self.session
        reply_to = message.get("id")
        moved = op != "toggle"  # a new pose (a toggle moves only when it re-asks a request)
        try:
            if op == "motors":
                readout = session.move_motors(requests.numbers(message, "values"))
            elif op == "task":
                z, rx, ry = (requests.number(message, key) for key in ("z", "rx", "ry"))
                readout = session.move_task(z, rx, ry)
            elif op == "target":
                frame = requests.name(message, "frame")
                readout = session.move_target(frame, requests.numbers(message, "position", 3))
            elif op == "toggle":
                retried = self._toggle(requests.name(message, "name"), requests.flag(message, "on"))
                readout = session.readout if retried is None else retried
                moved = retried is not None
            elif op == "cloud_frame":
                frame = requests.name(message, "frame")
                session.cloud_frame = session.mech.check_frames([frame])[0]
                return {"type": "none"}
            elif op == "where":
                frame = session.mech.check_frames([requests.name(message, "frame")])[0]
                place = session.mech.frame_placements(session.readout.q, [frame])[frame]
                return {"type": "where", "frame": frame, "position": place.translation.tolist()}
            else:
                raise ParameterError(
                    f"unknown request {requests.name(message, 'op')!r}; requests: motors, "
                    "task, target, toggle, cloud_frame, where"
                )
        except RsrkitError as exc:
            return _error(exc, reply_to)
        if readout.ok and moved:
            self.schedule_analysis(ANALYSIS_DELAY)
        return {"type": "state", **readout.as_json(), "id": reply_to}

    def _toggle(self, name: str, on: bool):
        session = self.session
        retried = session.toggle(name, on)
        if name == "workspace" and on:
            frame = session.cloud_frame
            self.broadcast({"type": "cloud", "frame": frame, "points": None})
            future = self.server._executor.submit(session.cloud, frame)
            future.add_done_callback(lambda f: self.server._call(self._cloud_done, frame, f))
        return retried

    def _cloud_done(self, frame: str, future: Future) -> None:
        if self.closed:
            return
        try:
            points = future.result()
        except RsrkitError as exc:
            self.broadcast({"type": "error", "id": None, "message": str(exc)})
            return
        self.session.show_cloud(frame, points)
        self.broadcast({"type": "cloud", "frame": frame, "points": len(points)})

    # -- the analysis (worker thread) ------------------------------------------------------
    def schedule_analysis(self, delay: float) -> None:
        loop = self.server._loop
        assert loop is not None  # scheduled from the serving loop only (after _main set it)
        if self.analysis_timer is not None:
            self.analysis_timer.cancel()
        self.analysis_timer = loop.call_later(delay, self._start_analysis)

    def _start_analysis(self) -> None:
        self.analysis_timer = None
        if self.closed:
            return
        if self._analysis_running:
            self._analysis_dirty = True
            return
        self._analysis_running = True
        future = self.server._executor.submit(self.session.analyse, self.session.readout)
        future.add_done_callback(lambda f: self.server._call(self._analysis_done, f))

    def _analysis_done(self, future: Future) -> None:
        self._analysis_running = False
        if future.cancelled() or self.closed:
            return
        analysis = future.result()
        if self.session.apply_analysis(analysis):
            self.broadcast({"type": "analysis", **analysis.as_json()})
        if self._analysis_dirty or analysis.pose != self.session.readout.pose:
            self._analysis_dirty = False
            self._start_analysis()

    # -- its pages -------------------------------------------------------------------------
    def broadcast_state(self, state: dict, requester) -> None:
        """``state`` to the tab's pages; only the requester's copy keeps the request's id."""
        for client in list(self.clients):
            client.send_json(state if client is requester else {**state, "id": None})
        if self.number == 0:
            self.server._notify(state)

    def broadcast(self, message: dict) -> None:
        for client in list(self.clients):
            client.send_json(message)
        if self.number == 0:
            self.server._notify(message)


def _error(exc: BaseException | str, reply_to=None) -> dict:
    return {"type": "error", "id": reply_to, "message": str(exc)}


class _Page(tornado.web.RequestHandler):
    def initialize(self, server: ExplorerServer, page: str) -> None:
        self.server, self.page = server, page

    def get(self) -> None:
        text = _asset(self.page)
        text = text.replace("{{title}}", tornado.escape.xhtml_escape(self.server.session.mech.name))
        text = text.replace("{{legend}}", self.server.legend())
        self.set_header("Cache-Control", "no-store")
        self.write(text)


class _Script(tornado.web.RequestHandler):
    def initialize(self, name: str) -> None:
        self.name = name

    def get(self) -> None:
        self.set_header("Content-Type", "application/javascript; charset=utf-8")
        self.set_header("Cache-Control", "no-store")
        self.write(_asset(self.name))


class _State(tornado.web.RequestHandler):
    def initialize(self, server: ExplorerServer) -> None:
        self.server = server

    def get(self) -> None:
        """``/state``: tab 0's readout; ``/state?tab=N``: tab N's."""
        number = self.get_query_argument("tab", "0")
        tab = self.server.tabs.get(int(number)) if _TAB_NUMBER.fullmatch(number) else None
        if tab is None:
            raise tornado.web.HTTPError(404, f"no tab {number!r}")
        self.set_header("Cache-Control", "no-store")
        self.write(tab.session.readout.as_json())


class _Socket(tornado.websocket.WebSocketHandler):
    """One page. Scene commands are batched into one binary frame per turn of the loop:
    each command as a 4-byte big-endian length and its msgpack bytes."""

    def initialize(self, server: ExplorerServer) -> None:
        self.server = server
        self.tab: _Tab | None = None
        self.loop = asyncio.get_running_loop()
        self._outbox: list[bytes] = []
        self._outbox_lock = threading.Lock()

    def open(self) -> None:
        self.set_nodelay(True)  # small frames go out at once, not after a delayed ACK
        self.server.hello(self, self.get_query_argument("mirror", None))

    def on_message(self, message) -> None:
        """Answer one request; whatever it holds, the socket goes on serving."""
        request = None
        try:
            request = requests.parse_request(message)
            self.server.handle(self, request)
        except RsrkitError as exc:  # a malformed request
            self.send_json(_error(exc, None if request is None else request.get("id")))
        except Exception as exc:  # a bug: logged once, answered, and the page goes on
            app_log.error("explorer request failed: %.200r", message, exc_info=True)
            reply_to = None if request is None else request.get("id")
            self.send_json(_error(f"internal error: {type(exc).__name__}: {exc}", reply_to))

    def on_close(self) -> None:
        self.server.goodbye(self)

    def send_json(self, message: dict) -> None:
        with contextlib.suppress(RuntimeError):  # the loop is closed: the page is gone
            self.loop.call_soon_threadsafe(self._write_json, json.dumps(message))

    def end(self, message: dict) -> None:
        """Send ``message`` (why), then close the socket."""
        with contextlib.suppress(RuntimeError):
            self.loop.call_soon_threadsafe(self._end, json.dumps(message))

    def _end(self, text: str) -> None:
        self._write_json(text)
        self.close()

    def send_scene(self, packed: bytes) -> None:
        """Channel subscriber: called from any thread, written on the loop, in order."""
        with self._outbox_lock:
            first = not self._outbox
            self._outbox.append(len(packed).to_bytes(4, "big") + packed)
        if first:
            with contextlib.suppress(RuntimeError):
                self.loop.call_soon_threadsafe(self._flush)

    def _flush(self) -> None:
        with self._outbox_lock:
            batch, self._outbox = self._outbox, []
        if batch:
            with contextlib.suppress(tornado.websocket.WebSocketClosedError):
                self.write_message(b"".join(batch), binary=True)

    def _write_json(self, text: str) -> None:
        self._flush()  # the scene commands sent before this message arrive first
        with contextlib.suppress(tornado.websocket.WebSocketClosedError):
            self.write_message(text)
