"""``rsrkit export-html`` writes one page that needs nothing but itself."""

from __future__ import annotations

import base64
import re

import umsgpack

from rsrkit.cli import main

# Everything a page could fetch from elsewhere: script/style/image sources, imports,
# fetch() and CSS url() pointing at http(s). (The inlined viewer script mentions
# the XHTML namespace URI, which is a name, not a request.)
EXTERNAL = re.compile(
    r"""(src|href)\s*=\s*["']?\s*(https?:)?//|fetch\(\s*["']https?:|url\(\s*["']?https?:|"""
    r"""import\s*\(\s*["']https?:|@import""",
    re.IGNORECASE,
)
COMMAND = re.compile(r'fetch\("data:application/octet-binary;base64,([A-Za-z0-9+/=]+)"\)')


def _commands(text: str) -> list[dict]:
    """The scene commands embedded in the page, decoded."""
    return [umsgpack.unpackb(base64.b64decode(m)) for m in COMMAND.findall(text)]


def test_animated_page_is_self_contained(tmp_path, capsys):
    out = tmp_path / "double.html"
    assert main(["export-html", "--mechanism", "double", "--out", str(out), "--animate"]) == 0
    assert capsys.readouterr().out.strip() == str(out)
    text = out.read_text()
    assert "<title>rsrkit: rsr_double</title>" in text
    assert EXTERNAL.search(text) is None
    assert "<script src" not in text and "<link" not in text
    commands = _commands(text)
    animations = [c for c in commands if c["type"] == "set_animation"]
    assert len(animations) == 1
    tracks = {a["path"] for a in animations[0]["animations"]}
    assert "/meshcat/rsrkit/visuals/l2_platform_0" in tracks
    assert animations[0]["options"]["repetitions"] == float("inf")  # loops


def test_still_page_at_given_inputs_has_no_animation(tmp_path):
    out = tmp_path / "single.html"
    args = ["export-html", "--mechanism", "single", "--out", str(out), "--beta", "40", "50", "45"]
    assert main([*args, "--deg"]) == 0
    commands = _commands(out.read_text())
    assert not [c for c in commands if c["type"] == "set_animation"]
    objects = {c["path"] for c in commands if c["type"] == "set_object"}
    assert "/meshcat/rsrkit/visuals/l1_platform_0" in objects
    assert "/meshcat/rsrkit/knees/knee1" in objects


def test_export_to_a_folder_is_refused_in_one_line(tmp_path, capsys):
    assert main(["export-html", "--mechanism", "single", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "is a folder" in err[0]
