"""``rsrkit view`` serves the viewer on its URL and stops cleanly on Ctrl-C or SIGTERM,
leaving no meshcat server behind; the server listens on 127.0.0.1 only and dies with its
parent however the parent dies (SIGHUP, kill -9)."""

from __future__ import annotations

import contextlib
import os
import re
import selectors
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

import rsrkit
from rsrkit._compat import meshcat as meshcat_compat
from rsrkit.viz.viewer import MechanismViewer

URL = re.compile(r"(http://127\.0\.0\.1:\d+/static/)")
START_TIMEOUT = 60.0


def _children(pid: int) -> set[int]:
    """Process ids whose parent is ``pid`` (from /proc)."""
    out = set()
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        # Fields after the command name (which may contain spaces) in parentheses.
        fields = stat.rsplit(")", 1)[1].split()
        if int(fields[1]) == pid:
            out.add(int(entry.name))
    return out


def _alive(pid: int) -> bool:
    """True if ``pid`` runs (a zombie, dead but not reaped, does not count)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def _started(pid: int) -> float:
    """When ``pid`` started [s since boot] (/proc/PID/stat field 22, in clock ticks)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return int(fields[19]) / os.sysconf("SC_CLK_TCK")


def _uptime() -> float:
    """Now [s since boot], on _started's clock."""
    return float(Path("/proc/uptime").read_text().split()[0])


def _get(url: str) -> tuple[int, str]:
    with urllib.request.urlopen(url, timeout=5) as response:
        return response.status, response.read().decode("utf-8", "replace")


def _refused(url: str) -> bool:
    try:
        _get(url)
    except (urllib.error.URLError, ConnectionError, OSError):
        return True
    return False


def _nothing_left_on(url: str, since: float) -> bool:
    """No process started before ``since`` (_uptime()) answers at ``url``. The suite runs
    on every core: once a server is gone another test's new meshcat server may take the
    freed port, and only a listener older than the stop can be the one left behind."""
    if _refused(url):
        return True
    port = int(url.rsplit(":", 1)[1].split("/")[0])
    started = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            with contextlib.suppress(OSError):  # a process that ended meanwhile
                if any(p == port for _, p in _listening(int(entry.name))):
                    started.append(_started(int(entry.name)))
    if not started:  # the listener ended meanwhile
        return _refused(url)
    return all(t >= since for t in started)


def _start_view(*args: str) -> tuple[subprocess.Popen, str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "rsrkit", "view", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    selector = selectors.DefaultSelector()
    selector.register(proc.stdout, selectors.EVENT_READ)
    deadline = time.monotonic() + START_TIMEOUT
    while time.monotonic() < deadline:
        if not selector.select(timeout=max(0.0, deadline - time.monotonic())):
            break
        line = proc.stdout.readline()
        if not line:  # exited before printing its URL
            break
        match = URL.search(line)
        if match:
            return proc, match.group(1)
    proc.kill()
    _, err = proc.communicate(timeout=10)
    pytest.fail(f"rsrkit view printed no URL within {START_TIMEOUT} s; stderr:\n{err}")


@pytest.mark.parametrize(
    ("signum", "exit_code"),
    [(signal.SIGINT, 130), (signal.SIGTERM, 128 + signal.SIGTERM)],
)
def test_view_answers_on_its_url_and_stops_without_leaving_a_server(signum, exit_code):
    proc, url = _start_view("--mechanism", "single", "--animate")
    try:
        status, body = _get(url)
        assert status == 200 and "MeshCat" in body
        servers = _children(proc.pid)
        assert servers, "the meshcat server should be a child of rsrkit view"
        stopped = _uptime()
        proc.send_signal(signum)
        assert proc.wait(timeout=20) == exit_code
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()
        proc.stderr.close()
    deadline = time.monotonic() + 10.0
    while any(_alive(pid) for pid in servers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(_alive(pid) for pid in servers)
    assert _nothing_left_on(url, stopped)


def test_view_rejects_bad_inputs_in_one_line():
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "rsrkit",
            "view",
            "--mechanism",
            "double-uncoupled",
            "--beta",
            "0.7",
            "0.7",
            "0.7",
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "beta2" in lines[0] and "6 motors" in lines[0]


def test_viewer_close_stops_its_server():
    viewer = MechanismViewer(rsrkit.load("rsr_single"))
    pid = viewer.server_pid
    assert pid is not None and _alive(pid)
    status, _ = _get(viewer.url)
    assert status == 200
    viewer.close()
    viewer.close()  # idempotent
    assert not _alive(pid)
    assert _refused(viewer.url)


def test_stop_server_kills_a_server_deaf_to_sigterm(monkeypatch):
    vis = meshcat_compat.start_visualizer()
    pid = meshcat_compat.server_pid(vis)
    # A server that ignores SIGTERM: terminate() sends nothing.
    monkeypatch.setattr(vis.window.server_proc, "terminate", lambda: None)
    meshcat_compat.stop_server(vis, timeout=0.5)
    assert not _alive(pid)


def _listening(pid: int) -> list[tuple[str, int]]:
    """(address, port) of the TCP sockets ``pid`` listens on, read from /proc/net/tcp{,6}."""
    inodes = set()
    for fd in Path(f"/proc/{pid}/fd").iterdir():
        with contextlib.suppress(OSError):
            target = os.readlink(fd)
            if target.startswith("socket:["):
                inodes.add(target[8:-1])
    out = []
    for table, size in (("tcp", 4), ("tcp6", 16)):
        for line in Path(f"/proc/net/{table}").read_text().splitlines()[1:]:
            fields = line.split()
            local, state, inode = fields[1], fields[3], fields[9]
            if state != "0A" or inode not in inodes:  # 0A: LISTEN
                continue
            address, port = local.split(":")
            raw = bytes.fromhex(address)
            # /proc prints each 32-bit word in host (little-endian) order.
            words = b"".join(raw[i : i + 4][::-1] for i in range(0, size, 4))
            family = socket.AF_INET if size == 4 else socket.AF_INET6
            out.append((socket.inet_ntop(family, words), int(port, 16)))
    return out


def test_server_listens_on_loopback_only():
    vis = meshcat_compat.start_visualizer()
    try:
        pid = meshcat_compat.server_pid(vis)
        sockets = _listening(pid)
        web_port = int(vis.url().rsplit(":", 1)[1].split("/")[0])
        zmq_port = int(vis.window.zmq_url.rsplit(":", 1)[1])
        assert {port for _, port in sockets} == {web_port, zmq_port}
        assert {address for address, _ in sockets} == {"127.0.0.1"}, sockets
    finally:
        meshcat_compat.stop_server(vis)


def test_mechanism_show_hands_back_pinocchio_s_visualizer_on_loopback(single):
    from pinocchio.visualize import MeshcatVisualizer

    viz = single.show()
    try:
        assert isinstance(viz, MeshcatVisualizer)
        assert _get(viz.viewer.url())[0] == 200
        pid = meshcat_compat.server_pid(viz.viewer)
        assert {address for address, _ in _listening(pid)} == {"127.0.0.1"}
    finally:
        meshcat_compat.stop_server(viz.viewer)
    assert not _alive(pid)


_PARENT = (
    "from rsrkit._compat import meshcat as mc; vis = mc.start_visualizer(); "
    "print(mc.server_pid(vis), vis.url(), flush=True); import time; time.sleep(120)"
)


@pytest.mark.parametrize("signum", [signal.SIGHUP, signal.SIGKILL], ids=["SIGHUP", "SIGKILL"])
def test_server_dies_with_its_parent(signum):
    parent = subprocess.Popen(
        [sys.executable, "-c", _PARENT], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    try:
        line = parent.stdout.readline().split()
        assert line, parent.stderr.read()
        server, url = int(line[0]), line[1]
        assert _alive(server) and _get(url)[0] == 200
        stopped = _uptime()
        parent.send_signal(signum)  # neither signal lets the parent run any cleanup
        parent.wait(timeout=20)
    finally:
        if parent.poll() is None:
            parent.kill()
            parent.wait()
        parent.stdout.close()
        parent.stderr.close()
    deadline = time.monotonic() + 10.0
    while _alive(server) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not _alive(server)
    assert _nothing_left_on(url, stopped)
