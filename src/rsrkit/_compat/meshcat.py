"""Workarounds for meshcat 0.3.2: the one module that knows where it is broken.

What is broken, and what we do instead (docs/pinocchio_notes.md, "meshcat 0.3.2"):

- meshcat's server listens on every interface (its bridge calls tornado's
  ``app.listen(port)`` without an address) although its URL says 127.0.0.1, and it
  outlives a parent killed by SIGHUP, SIGKILL or an unhandled SIGTERM.
  :func:`start_visualizer` starts the server itself, through
  :mod:`rsrkit._compat.meshcat_server` (meshcat's bridge bound to one address, exiting
  with its parent), and hands its URL to a ``meshcat.Visualizer``.
- ``Visualizer.close()`` calls ``ViewerWindow.close()``, which does not exist. The
  zmq server is a subprocess started in its own session (so Ctrl-C in a terminal does
  not reach it), and meshcat only kills it from an ``atexit`` hook, which does not run
  when the interpreter dies of SIGTERM. :func:`stop_server` terminates it explicitly.
- The server's stdout and stderr are pipes that nobody reads after start-up; it writes
  a line to stderr for every browser connection, so a long session would fill the
  pipe and freeze the server. :func:`start_visualizer` drains both in daemon threads.
- ``ViewerWindow`` prints the URL on stdout when it starts; the CLI prints its own.
- Pinocchio's ``setCameraPosition/Target/Preset`` call ``set_cam_pos``/``set_cam_target``,
  which meshcat 0.3.2's Visualizer does not have, and the viewer JS has no command to
  move the orbit target: the camera always looks at the three.js world origin.
  :func:`set_camera` moves the scene root instead (the scene is translated so that
  the target lands on that origin, the camera rig is moved back onto it) and places
  the camera through ``/Cameras/default/rotated/<object>``'s ``position`` property.
- Every geometry, material and object gets ``str(uuid.uuid1())`` (time and host based)
  when made (``meshcat.geometry.SceneElement.__init__``), and a static page embeds those
  UUIDs, so the same page written twice differed. Inside :func:`deterministic_uuids`
  (which ``rsrkit.viz.html_export.page_html`` uses) the UUIDs are numbered instead,
  from the page's start; elsewhere (the live viewer) meshcat's own are kept.
- The commands a static page embeds carry computed floats to their last bit (a
  transform's matrix, a property, an animation's keys), which another CPU's code paths
  change; inside :func:`canonical_numbers` (also used by ``page_html``) they are written
  on a 1e-9 grid.
"""

from __future__ import annotations

import contextlib
import contextvars
import itertools
import math
import os
import re
import subprocess
import sys
import threading
import uuid
from collections.abc import Iterator
from pathlib import Path

import meshcat
import meshcat.commands
import meshcat.geometry
import meshcat.visualizer
import numpy as np
import pinocchio as pin

from .._canonical import quantize
from .._hosts import DEFAULT_HOST, check_host
from ..errors import ParameterError, RsrkitError

__all__ = [
    "CAMERA_FOV_DEG",
    "CAMERA_NODE",
    "DEFAULT_HOST",
    "PAGE_EXPONENT",
    "SERVER_START_TIMEOUT",
    "UUID_NAMESPACE",
    "canonical_numbers",
    "check_viewer_host",
    "deterministic_uuids",
    "pinocchio_visualizer",
    "server_pid",
    "set_camera",
    "set_legend",
    "start_visualizer",
    "stop_server",
]


#: Node holding the default camera; its parent "rotated" turns z-up into three.js y-up.
CAMERA_NODE = "/Cameras/default/rotated/<object>"
#: Vertical field of view of meshcat's default perspective camera [deg].
CAMERA_FOV_DEG = 75.0

#: How long the server may take to print its URLs [s].
SERVER_START_TIMEOUT = 60.0
_SERVER_SCRIPT = Path(__file__).with_name("meshcat_server.py")
# Run the script by path from -c: as ``-m rsrkit._compat.meshcat_server`` it would import
# rsrkit (and Pinocchio) first; as ``python FILE`` its folder, which holds this module
# (named meshcat), would shadow the meshcat package.
_RUN_SCRIPT = "import runpy, sys; runpy.run_path(sys.argv.pop(1), run_name='__main__')"


def start_visualizer(host: str = DEFAULT_HOST) -> meshcat.Visualizer:
    """A meshcat Visualizer on a fresh server subprocess listening on ``host`` only.

    The server exits with this process (whatever kills it); its stdout and stderr are
    drained so that it never blocks on a full pipe. It answers only requests for its
    own address (:mod:`rsrkit._hosts`).

    Raises:
        ParameterError: ``host`` is refused by :func:`check_viewer_host`.
        RsrkitError: the server did not start (with its last line of output).
    """
    proc = _start_server(check_viewer_host(host))
    try:
        zmq_url, web_url = _read_urls(proc)
        window = _window(zmq_url)
    except BaseException:
        proc.kill()
        proc.wait()
        _close_pipes(proc)
        raise
    window.server_proc = proc
    window.web_url = web_url
    window.rsrkit_drains = [
        threading.Thread(target=_drain, args=(stream,), daemon=True)
        for stream in (proc.stdout, proc.stderr)
    ]
    for drain in window.rsrkit_drains:
        drain.start()
    return meshcat.Visualizer(window=window)


def _window(zmq_url: str) -> meshcat.visualizer.ViewerWindow:
    """``ViewerWindow(zmq_url, start_server=False)`` as meshcat 0.3.2 makes it (ask the
    URL, then connect again), but closing the first socket, which meshcat drops open
    (a ResourceWarning), and without printing the URL."""
    window = meshcat.visualizer.ViewerWindow.__new__(meshcat.visualizer.ViewerWindow)
    window.server_proc = None
    window.zmq_url = zmq_url
    window.connect_zmq()
    try:
        window.web_url = window.request_web_url()
    finally:
        window.zmq_socket.close(linger=0)
    window.connect_zmq()
    return window


def _close_pipes(proc: subprocess.Popen) -> None:
    for stream in (proc.stdout, proc.stderr):
        if stream is not None:
            with contextlib.suppress(OSError, ValueError):
                stream.close()


def check_viewer_host(host: object) -> str:
    """``host`` as the viewer's server listens on it: :func:`rsrkit._hosts.check_host`,
    and IPv4 (meshcat's zmq bridge binds IPv4 only).

    Raises:
        ParameterError: naming ``host``.
    """
    host = check_host(host)
    if ":" in host:
        raise ParameterError(
            f"host {host!r} is an IPv6 address, and meshcat's viewer server listens on IPv4 "
            "only: give 127.0.0.1 (the default), localhost, or 0.0.0.0 (every interface)"
        )
    return host


def _start_server(host: str) -> subprocess.Popen:
    args = [sys.executable, "-u", "-c", _RUN_SCRIPT, str(_SERVER_SCRIPT)]
    args += ["--host", host, "--parent", str(os.getpid())]
    if threading.current_thread() is threading.main_thread():
        args.append("--pdeathsig")
    # Its own session: Ctrl-C in a terminal reaches this process, which stops the server.
    return subprocess.Popen(
        args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True
    )


def _read_urls(proc: subprocess.Popen) -> tuple[str, str]:
    """The server's two start-up lines: zmq_url=..., web_url=..."""
    found: dict[str, str] = {}
    reader = threading.Thread(target=_read_start_lines, args=(proc.stdout, found), daemon=True)
    reader.start()
    reader.join(SERVER_START_TIMEOUT)
    if "web_url" not in found:
        proc.kill()
        _, err = proc.communicate(timeout=10)
        lines = err.decode("utf-8", "replace").strip().splitlines()
        last = lines[-1] if lines else "no output"
        raise RsrkitError(f"the meshcat server did not start: {last}")
    return found["zmq_url"], found["web_url"]


def _read_start_lines(stream, found: dict[str, str]) -> None:
    for raw in iter(stream.readline, b""):
        match = re.match(r"^(zmq_url|web_url)=(.*)$", raw.decode("utf-8", "replace").strip())
        if match:
            found[match.group(1)] = match.group(2)
            if len(found) == 2:
                return


def set_legend(vis: meshcat.Visualizer, legend_html: str) -> None:
    """Show the HTML fragment ``legend_html`` in the server's page and static page."""
    socket = vis.window.zmq_socket
    socket.send_multipart([b"legend", legend_html.encode("utf-8")])
    socket.recv()


def _drain(stream) -> None:
    with contextlib.suppress(OSError, ValueError):
        for _ in iter(lambda: stream.read(4096), b""):
            pass


def server_pid(vis: meshcat.Visualizer) -> int | None:
    """Process id of the zmq server that ``vis`` started (None if it did not start one)."""
    proc = getattr(vis.window, "server_proc", None)
    return None if proc is None else proc.pid


def stop_server(vis: meshcat.Visualizer, timeout: float = 5.0) -> None:
    """Close the zmq socket, stop the server subprocess that ``vis`` started and close
    its output pipes (once its drains have read them to the end)."""
    window = vis.window
    with contextlib.suppress(Exception):
        window.zmq_socket.close(linger=0)
    proc = getattr(window, "server_proc", None)
    if proc is None:
        return
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:  # deaf to SIGTERM: kill it
            proc.kill()
            proc.wait(timeout=timeout)
    drains = getattr(window, "rsrkit_drains", ())
    for drain in drains:
        drain.join(timeout)  # the server is gone: its pipes reach their end
    if not any(drain.is_alive() for drain in drains):  # a reader blocked in read() holds
        _close_pipes(proc)  # the stream's lock, and close() would wait for it


def set_camera(vis: meshcat.Visualizer, eye: np.ndarray, target: np.ndarray) -> None:
    """Look from ``eye`` at ``target`` (world frame, z up) [m]; see the module doc."""
    eye = np.asarray(eye, dtype=float)
    target = np.asarray(target, dtype=float)
    # meshcat's scene root is rotated by -pi/2 about x (three.js is y up); keep that
    # rotation and add the translation that brings `target` to the orbit centre.
    root = pin.SE3(pin.utils.rotate("x", -math.pi / 2), np.zeros(3)) * pin.SE3(np.eye(3), -target)
    vis["/"].set_transform(root.homogeneous)
    # The camera rig hangs below the root: put it back on the target, so that the
    # camera's parent frame is the three.js world frame the orbit controls assume.
    vis["/Cameras/default"].set_transform(pin.SE3(np.eye(3), target).homogeneous)
    # The rig's "rotated" node undoes the root rotation: in the camera's parent frame a
    # world offset (x, y, z) from the target reads (x, z, -y).
    offset = eye - target
    vis[CAMERA_NODE].set_property(
        "position", [float(offset[0]), float(offset[2]), float(-offset[1])]
    )


# ------------------------------------------------------------------------------------------
# Library workaround, meshcat 0.3.2: SceneElement UUIDs are uuid1() (time and host), which
# a static page embeds. Inside deterministic_uuids() they are numbered from the page's start.

#: Namespace of the numbered UUIDs (a fixed, arbitrary UUID).
UUID_NAMESPACE = uuid.UUID("5b1c3c0e-7f3a-4d2e-9a6b-72736b6b6974")
#: The UUIDs of the page being built, in the order its elements are made (None: meshcat's).
_PAGE_UUIDS: contextvars.ContextVar[Iterator[str] | None] = contextvars.ContextVar(
    "rsrkit_page_uuids", default=None
)
_meshcat_element_init = meshcat.geometry.SceneElement.__init__


def _element_init(self, *args, **kwargs) -> None:
    _meshcat_element_init(self, *args, **kwargs)
    numbered = _PAGE_UUIDS.get()
    if numbered is not None:
        self.uuid = next(numbered)


if not getattr(meshcat.geometry.SceneElement.__init__, "_rsrkit", False):  # once (reloads)
    _element_init._rsrkit = True  # type: ignore[attr-defined]
    meshcat.geometry.SceneElement.__init__ = _element_init


@contextlib.contextmanager
def deterministic_uuids(seed: str = "rsrkit page"):
    """Inside the block, every meshcat geometry, material and object made in this thread
    (or asyncio task) gets the UUID ``uuid5(UUID_NAMESPACE, f"{seed}/{n}")``, n = 0, 1,
    ... in the order they are made, instead of meshcat's ``uuid1()`` (time and host): the
    same scene built twice, in any process, embeds the same UUIDs. Unique within the block
    (a page); blocks nest, each numbering from 0."""
    numbered = (str(uuid.uuid5(UUID_NAMESPACE, f"{seed}/{n}")) for n in itertools.count())
    token = _PAGE_UUIDS.set(numbered)
    try:
        yield
    finally:
        _PAGE_UUIDS.reset(token)


# Library workaround, meshcat 0.3.2: the commands a static page embeds carry every computed
# float to its last bit (a transform's matrix, a property, an animation's keys), which
# another CPU's code paths change. Inside canonical_numbers() they are written canonical.
_PAGE_NUMBERS: contextvars.ContextVar[bool] = contextvars.ContextVar(
    "rsrkit_page_numbers", default=False
)


#: The grid of the numbers a static page embeds: 1e-9 (a nanometre of a transform, or of
#: the dimensionless entries of a rotation and a quaternion, far below a pixel), so that a
#: rotation's zero that is 1e-16 on one CPU and -2e-16 on another is 0 on both, and a
#: number computed by another code path (no compiler: numpy's instead of the native
#: engine's, 1e-14 apart) lands on another grid point once in ~1e5 numbers, not ~1e2
#: (1e-12 changed 124 of a trajectory page's 70 088 animation keys).
PAGE_EXPONENT = -9


def _on_grid(value: object) -> object:
    """``value`` with every finite float (in dicts, lists and tuples) on the page grid."""
    if isinstance(value, float):  # numpy.float64 included; bool and int are not floats
        return quantize(value, PAGE_EXPONENT) if math.isfinite(value) else value
    if isinstance(value, dict):
        return {k: _on_grid(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_on_grid(v) for v in value]
    return value


def _canonical_lower(lower):
    def lowered(self):
        out = lower(self)
        return _on_grid(out) if _PAGE_NUMBERS.get() else out

    lowered._rsrkit = True
    return lowered


for _command in (
    meshcat.commands.SetTransform,
    meshcat.commands.SetProperty,
    meshcat.commands.SetAnimation,
):
    if not getattr(_command.lower, "_rsrkit", False):  # once (reloads)
        _command.lower = _canonical_lower(_command.lower)


@contextlib.contextmanager
def canonical_numbers():
    """Inside the block, the transforms, properties and animations sent to meshcat in
    this thread (or asyncio task) carry their floats on the grid of ``PAGE_EXPONENT``
    (``rsrkit._canonical.quantize``): a static page built on another CPU from the same
    configurations has the same bytes. Geometry buffers (typed arrays) are as given."""
    token = _PAGE_NUMBERS.set(True)
    try:
        yield
    finally:
        _PAGE_NUMBERS.reset(token)


def pinocchio_visualizer(model: pin.Model, collision_model, visual_model, host: str = DEFAULT_HOST):
    """Pinocchio's ``MeshcatVisualizer`` of a model, on a viewer of :func:`start_visualizer`,
    with the visual model loaded. Stop its server with ``stop_server(viz.viewer)``."""
    from pinocchio.visualize import MeshcatVisualizer

    vis = start_visualizer(host)
    try:
        viz = MeshcatVisualizer(model, collision_model, visual_model)
        viz.initViewer(viewer=vis)
        viz.loadViewerModel()
    except BaseException:
        stop_server(vis)
        raise
    return viz
