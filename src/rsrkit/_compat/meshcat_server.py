"""meshcat 0.3.2's zmq/websocket bridge, bound to one address and tied to its parent.

:func:`rsrkit._compat.meshcat.start_visualizer` runs this file as a script (not as
``rsrkit._compat.meshcat_server``: that would import all of rsrkit and Pinocchio first)
with ``--host ADDRESS --parent PID``; it prints ``zmq_url=...`` and ``web_url=...`` as
``meshcat.servers.zmqserver`` does.

Why not meshcat's own server module:

- its bridge calls tornado's ``app.listen(port)`` without an address, so the web and
  websocket server listens on every interface (0.0.0.0 and [::]) while the printed URL
  says 127.0.0.1. Here the application's ``listen`` is given the address;
- it lives in its own session (so that Ctrl-C in a terminal does not reach it) and is
  only killed from an ``atexit`` hook of its parent: when the parent dies of SIGHUP,
  SIGKILL or an unhandled SIGTERM, the server is orphaned and keeps its ports. Here it
  exits as soon as its parent is gone: a timer checks that the parent is still the one
  it was started by, and on Linux, when it was started from the parent's main thread
  (``--pdeathsig``), the kernel also sends it SIGTERM when the parent dies
  (``prctl(PR_SET_PDEATHSIG)``; not from other threads, because the kernel counts the
  death of the starting *thread* as the parent's);
- a ``legend`` command sets an HTML fragment (a colour legend) that is added to the
  page it serves and to the static page it builds.
"""

from __future__ import annotations

import argparse
import ctypes
import os
import signal
import sys

import tornado.ioloop
import tornado.web
from meshcat.servers.zmqserver import (
    VIEWER_HTML,
    VIEWER_ROOT,
    StaticFileHandlerNoCache,
    WebSocketHandler,
    ZMQWebSocketBridge,
)

__all__ = ["LEGEND_MARK", "PARENT_POLL_MS", "main", "with_legend"]

#: How often the server checks that its parent is alive [ms].
PARENT_POLL_MS = 200
#: Where the legend goes in the pages (before the closing body tag).
LEGEND_MARK = "</body>"
_PR_SET_PDEATHSIG = 1


def _die_with_parent(parent: int, pdeathsig: bool) -> None:
    """Ask Linux for SIGTERM when the parent dies; exit now if it already has."""
    if pdeathsig and sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
        except (OSError, AttributeError):  # no prctl: the timer below still works
            pass
    if os.getppid() != parent:
        sys.exit(0)


class _IndexHandler(tornado.web.RequestHandler):
    """meshcat's viewer page with the bridge's current legend added."""

    def initialize(self, bridge: _Bridge) -> None:
        self.bridge = bridge

    def get(self) -> None:
        with open(os.path.join(VIEWER_ROOT, VIEWER_HTML), encoding="utf-8") as f:
            text = f.read()
        self.set_header("Cache-Control", "no-store, no-cache, must-revalidate, max-age=0")
        self.write(with_legend(text, self.bridge.legend))


def with_legend(page: str, legend: str) -> str:
    """``page`` with the HTML fragment ``legend`` added before its closing body tag."""
    return page.replace(LEGEND_MARK, legend + LEGEND_MARK, 1) if legend else page


class _Bridge(ZMQWebSocketBridge):
    """The bridge with its web server bound to ``host`` and a legend in its pages.

    Besides meshcat's commands it answers ``legend`` (second frame: the HTML fragment).
    """

    def __init__(self, host: str):
        self.legend = ""
        super().__init__(host=host)

    def make_app(self) -> tornado.web.Application:
        # meshcat's three routes, with its page served through _IndexHandler.
        app = tornado.web.Application(
            [
                (r"/static/(?:index\.html)?", _IndexHandler, {"bridge": self}),
                (
                    r"/static/(.*)",
                    StaticFileHandlerNoCache,
                    {"path": VIEWER_ROOT, "default_filename": VIEWER_HTML},
                ),
                (r"/", WebSocketHandler, {"bridge": self}),
            ]
        )
        # The upstream bridge calls app.listen(port), which binds every interface.
        listen = app.listen
        app.listen = lambda port, **kwargs: listen(port, address=self.host, **kwargs)
        return app

    def handle_zmq(self, frames) -> None:
        command = bytes(frames[0])
        if command == b"legend":
            self.legend = bytes(frames[1]).decode("utf-8") if len(frames) > 1 else ""
            self.zmq_socket.send(b"ok")
        elif command == b"get_scene" and self.legend:
            # The upstream reply is the static page: send it with the legend added.
            socket, sent = self.zmq_socket, []
            self.zmq_socket = _Capture(sent)
            try:
                super().handle_zmq(frames)
            finally:
                self.zmq_socket = socket
            socket.send(with_legend(sent[0].decode("utf-8"), self.legend).encode("utf-8"))
        else:
            super().handle_zmq(frames)


class _Capture:
    """Stands in for the zmq socket while the upstream handler writes its reply."""

    def __init__(self, sink: list[bytes]):
        self.sink = sink

    def send(self, data: bytes) -> None:
        self.sink.append(data)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on")
    parser.add_argument("--parent", type=int, required=True, help="exit when this pid is gone")
    parser.add_argument(
        "--pdeathsig", action="store_true", help="Linux: SIGTERM when the parent dies"
    )
    args = parser.parse_args(argv)
    _die_with_parent(args.parent, args.pdeathsig)
    bridge = _Bridge(args.host)

    def check_parent() -> None:
        if os.getppid() != args.parent:
            bridge.ioloop.stop()

    tornado.ioloop.PeriodicCallback(check_parent, PARENT_POLL_MS).start()
    print(f"zmq_url={bridge.zmq_url}", flush=True)
    print(f"web_url={bridge.web_url}", flush=True)
    try:
        bridge.run()
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()
