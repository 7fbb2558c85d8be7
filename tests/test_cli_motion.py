"""``rsrkit trajectory`` and ``rsrkit workspace``: JSON schema, files, one-line errors."""

from __future__ import annotations

import base64
import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest
import umsgpack

import rsrkit
from rsrkit.cli import main
from rsrkit.cli.trajectory import JSON_KEYS as TRAJECTORY_KEYS
from rsrkit.cli.workspace import JSON_KEYS as WORKSPACE_KEYS


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "rsrkit", *args], capture_output=True, text=True, timeout=300
    )


def test_trajectory_json_schema(capsys):
    code = main(
        ["trajectory", "--mechanism", "double", "--start", "4.8", "--stop", "5.2", "--json"]
    )
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    assert tuple(out) == TRAJECTORY_KEYS
    for key in ("max_position_error", "max_tilt_error", "max_loop_drift", "duration"):
        assert isinstance(out[key], float)
    assert out["mechanism"] == "double" and out["reading"] == "smoothed"
    assert out["steps"] == 400 and out["duration"] == pytest.approx(0.4)
    assert out["max_position_error"] < 1e-6 and out["max_tilt_error"] < 1e-6
    assert len(out["max_torque"]) == 3


def test_trajectory_writes_the_plot_and_the_animation(tmp_path, capsys):
    png, html = tmp_path / "t.png", tmp_path / "t.html"
    args = ["trajectory", "--layers", "1", "--start", "5.0", "--stop", "5.3"]
    assert main([*args, "--plot", str(png), "--html", str(html)]) == 0
    text = capsys.readouterr().out
    assert "theory vs simulation" in text and str(png) in text
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    page = html.read_text()
    assert page.lstrip().startswith("<!DOCTYPE html>")
    # the scene is a list of base64 msgpack meshcat commands: decode them
    commands = [
        umsgpack.unpackb(base64.b64decode(m))
        for m in re.findall(r'base64,([A-Za-z0-9+/=]+)"', page)
    ]
    (animation,) = [c for c in commands if c["type"] == "set_animation"]
    tracks = {a["path"]: a["clip"]["tracks"] for a in animation["animations"]}
    (platform,) = [t for path, t in tracks.items() if path.endswith("/visuals/l1_platform_0")]
    assert {t["name"] for t in platform} == {".position", ".quaternion"}
    assert all(len(t["keys"]) == 10 for t in platform)  # 0.3 s at 30 frames/s
    position = next(t for t in platform if t["name"] == ".position")
    quaternion = next(t for t in platform if t["name"] == ".quaternion")
    heights = [k["value"][2] for k in position["keys"]]
    assert max(heights) - min(heights) < 1e-5  # the height is held after 5 s ...
    turn = np.array(quaternion["keys"][-1]["value"]) - np.array(quaternion["keys"][0]["value"])
    assert np.abs(turn).max() > 1e-3  # ... while the tilt starts


def test_workspace_json_schema(capsys):
    code = main(
        ["workspace", "--mechanism", "double", "--samples", "3000", "--volume-points", "2000",
         "--json"]
    )  # fmt: skip
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    assert tuple(out) == WORKSPACE_KEYS
    assert out["samples"] == 3000 and out["layers"] == 2
    assert out["reachable_fraction"] == pytest.approx(out["counts"]["closed"] / 3000)
    lo, hi = out["height_range"]
    assert 0.0 < lo < hi <= 4 * rsrkit.PAPER.link_length
    assert 0.0 < out["max_tilt"] < math.pi and out["volume"] > 0.0
    bands = out["max_tilt_by_height"]
    assert all(set(b) == {"height", "max_tilt"} and len(b["height"]) == 2 for b in bands)
    assert max(b["max_tilt"] for b in bands) == out["max_tilt"]
    assert bands[0]["height"][0] <= lo and bands[-1]["height"][1] >= hi
    assert np.all(np.diff([b["height"][0] for b in bands]) > 0)


def test_workspace_plot(tmp_path, capsys):
    png = tmp_path / "w.png"
    args = ["workspace", "--mechanism", "single", "--samples", "2000", "--volume-points", "500"]
    assert main([*args, "--plot", str(png)]) == 0
    assert "rsr_single" in capsys.readouterr().out
    assert png.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    "args, words",
    [
        (("trajectory", "--layers", "4", "--start", "8.7", "--stop", "8.9"), ("t = 8.7", "leg")),
        (("trajectory", "--layers", "2", "--uncoupled", "--stop", "0.1"), ("coupled",)),
        (("trajectory", "--mechanism", "double", "--blend", "7"), ("blend",)),
        (("workspace", "--mechanism", "single", "--samples", "0"), ("--samples",)),
    ],
)
def test_errors_are_one_line(args, words):
    result = run(*args)
    assert result.returncode == 2, result.stdout
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    for word in words:
        assert word in lines[0]
