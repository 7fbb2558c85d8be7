"""Update rate of ``rsrkit explore``, measured side by side in one run (not a test).

Run: python benchmarks/explorer.py [--updates N] [--no-browser]

Starts ``rsrkit explore --mechanism double`` (a subprocess, as a user would) and moves
its three motors along a smooth path of N samples, each request sent when the previous
one is answered (as the page does), and prints updates per second measured
- in this process: the session alone (warm-started FK + scene commands, no network);
- through the websocket from a Python client (no rendering);
- in headless Chromium: the explorer page itself sends the requests and applies every
  answer to its scene, and the frames its viewer rendered meanwhile are counted
  (SwiftShader, software WebGL, renders frames at its own, slower, pace here);
with their ratios to the issue's target of 30 updates per second.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import rsrkit
from rsrkit.viz.explorer.channel import SceneChannel, visualizer
from rsrkit.viz.explorer.session import ExplorerSession

TARGET = 30.0  # updates per second (issue 14)
URL = re.compile(r"(http://127\.0\.0\.1:\d+/)")


def path(home: np.ndarray, n: int) -> np.ndarray:
    """A smooth closed loop of amplitude 0.25 rad around the home motors."""
    t = np.linspace(0.0, 2.0 * np.pi, n)[:, None]
    return home + 0.25 * np.sin(t + np.array([0.0, 2.1, 4.2]))


def session_rate(samples: np.ndarray) -> float:
    session = ExplorerSession(rsrkit.load("rsr_double"), visualizer(SceneChannel()))
    start = time.perf_counter()
    for motors in samples:
        assert session.move_motors(motors).ok
    return len(samples) / (time.perf_counter() - start)


async def _websocket_rate(url: str, samples: np.ndarray) -> float:
    import tornado.websocket

    ws = await tornado.websocket.websocket_connect(url.replace("http", "ws") + "ws")
    ws.protocol.set_nodelay(True)

    async def reply(request_id):
        while True:
            msg = await ws.read_message()
            if isinstance(msg, str):
                data = json.loads(msg)
                if data.get("id") == request_id and data["type"] == "state":
                    return data

    start = time.perf_counter()
    served = []
    for k, motors in enumerate(samples):
        ws.write_message(json.dumps({"op": "motors", "values": motors.tolist(), "id": k}))
        state = await reply(k)
        assert state["ok"]
        served.append(state["elapsed"])
    rate = len(samples) / (time.perf_counter() - start)
    ws.close()
    print(
        f"  (server: {1e3 * np.median(served):.2f} ms median per request in the explorer "
        f"process, i.e. {1 / np.median(served):.0f} requests/s of server time)"
    )
    return rate


# In the page: send each sample when the previous answer has arrived (its scene commands
# applied to the three.js objects); count the frames the viewer renders meanwhile.
_PAGE_LOOP = """
async (samples) => {
  const ex = window.explorer;
  let frames = 0, counting = true;
  const tick = () => { frames += 1; if (counting) requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
  const start = performance.now();
  for (const values of samples) {
    const seen = ex.states;
    await new Promise((resolve) => {
      const check = () => (ex.states > seen && ex.inflight === null) ? resolve()
        : setTimeout(check, 0);
      request(ex, { op: "motors", values: values });
      check();
    });
    if (!ex.state.ok) throw new Error(ex.state.message);
  }
  const seconds = (performance.now() - start) / 1000;
  counting = false;
  return [samples.length / seconds, frames / seconds, ex.applyMs / ex.batches];
}
"""


def browser_rate(url: str, samples: np.ndarray) -> float:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from tests import headless

    pw, context = headless.launch(Path(tempfile.mkdtemp()))
    try:
        page = context.new_page()
        page.goto(url)
        page.wait_for_function("() => window.explorer && window.explorer.state !== null")
        updates, frames, apply_ms = page.evaluate(_PAGE_LOOP, samples.tolist())
        print(f"  (page: {apply_ms:.2f} ms to apply one update's scene commands)")
        return float(updates), float(frames)
    finally:
        context.close()
        pw.stop()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--updates", type=int, default=300, help="requests per measurement")
    parser.add_argument("--no-browser", action="store_true", help="skip the Chromium one")
    args = parser.parse_args()
    home = np.full(3, np.pi / 4)
    samples = path(home, args.updates)
    print(f"rsr_double, {args.updates} updates along a smooth motor path; {platform.processor()}")
    rates = {"session alone (this process)": session_rate(samples)}
    proc = subprocess.Popen(
        [sys.executable, "-m", "rsrkit", "explore", "--mechanism", "double", "--port", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    )
    try:
        url = URL.search(proc.stdout.readline()).group(1)
        rates["websocket, Python client"] = asyncio.run(_websocket_rate(url, samples))
        frames = None
        if not args.no_browser:
            updates, frames = browser_rate(url, samples)
            rates["headless Chromium page (scene updated)"] = updates
    finally:
        proc.terminate()
        proc.wait()
    for name, rate in rates.items():
        print(f"  {name:40s} {rate:7.1f} updates/s  = {rate / TARGET:5.2f} x target {TARGET:g}")
    if frames is not None:
        print(
            f"  meanwhile the page rendered {frames:.1f} frames/s (software WebGL here: "
            "the frame rate is the renderer's, not the explorer's)"
        )


if __name__ == "__main__":
    main()
