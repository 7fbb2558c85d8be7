"""``rsrkit export-html`` writes one page that needs nothing but itself, with a legend of
its colours, and animated screw axes that follow the pose."""

from __future__ import annotations

import base64
import re

import numpy as np
import pinocchio as pin
import umsgpack

from rsrkit.cli import main
from rsrkit.core.analysis.screw_axes import ScrewAxis
from rsrkit.rsr.dof_axes import analysis_axes
from rsrkit.rsr.generator import layer_rgba
from rsrkit.rsr.sweep import sweep_inputs
from rsrkit.viz.html_export import export_html
from rsrkit.viz.legend import LEGEND_ID
from rsrkit.viz.markers import AXIS_COLOURS, KNEE_COLOUR, SCREW_COLOURS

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


def _track(animation: dict, path: str, prop: str) -> list:
    """Key-frame values of one property of one node in a decoded set_animation."""
    for entry in animation["animations"]:
        if entry["path"] == path:
            for track in entry["clip"]["tracks"]:
                if track["name"] == f".{prop}":
                    return [key["value"] for key in track["keys"]]
    raise AssertionError(f"no {prop} track for {path}")


def test_animated_screw_axes_follow_the_pose(tmp_path, double):
    frames = sweep_inputs(double, frames=5)
    per_frame = [analysis_axes(double, q) for q in frames]
    out = export_html(
        double, tmp_path / "screws.html", configurations=frames, frame_screws=per_frame
    )
    (animation,) = [c for c in _commands(out.read_text()) if c["type"] == "set_animation"]
    node = "/meshcat/rsrkit/screws/constraint_l1_leg1_0_wrench"
    positions = np.array(_track(animation, node, "position"))
    quaternions = _track(animation, node, "quaternion")  # (x, y, z, w), three.js order
    assert len(positions) == len(frames)
    # Independent of the screw code: leg 1's constraint force passes through its knee,
    # which Pinocchio places at the first loop's frame at every frame of the sweep.
    knee_frame = double.closures[0].frame_a
    for k, q in enumerate(frames):
        knee = double.frame_placements(q, [knee_frame])[knee_frame].translation
        x, y, z, w = quaternions[k]
        direction = pin.Quaternion(w, x, y, z).toRotationMatrix() @ np.array([0.0, 1.0, 0.0])
        offset = knee - positions[k]
        assert np.linalg.norm(offset - (offset @ direction) * direction) < 1e-9
    assert np.linalg.norm(positions[2] - positions[0]) > 1e-3  # it moved with the legs


def test_pages_carry_a_legend_of_their_colours(tmp_path, single):
    still = export_html(single, tmp_path / "still.html").read_text()
    axes = [ScrewAxis([0.0, 0.0, 0.03], [1.0, 0.0, 0.0], "twist", 0.0)]
    with_screws = export_html(single, tmp_path / "screws.html", screws=axes).read_text()
    for text in (still, with_screws):
        legend = re.search(rf'<div id="{LEGEND_ID}".*?</div></div>', text, re.DOTALL).group(0)
        colours = set(re.findall(r'data-colour="(#[0-9a-f]{6})"', legend))
        assert colours >= {f"#{c:06x}" for c in AXIS_COLOURS} | {f"#{KNEE_COLOUR:06x}"}
        link = "#" + "".join(f"{round(255 * c):02x}" for c in layer_rgba(1, "link")[:3])
        assert link in colours
    twist = f"#{SCREW_COLOURS['twist']:06x}"
    assert twist not in still and twist in with_screws


def test_the_same_page_written_twice_has_the_same_bytes(tmp_path):
    """meshcat's UUIDs are uuid1() (time and host): the page built here and the one built
    by another process (other time, other random state) must still be the same bytes."""
    import subprocess
    import sys

    argv = ["export-html", "--mechanism", "double", "--out"]
    here, there = tmp_path / "here.html", tmp_path / "there.html"
    assert main([*argv, str(here)]) == 0
    child = subprocess.run(
        [sys.executable, "-m", "rsrkit", *argv, str(there)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert child.returncode == 0, child.stderr
    assert here.read_bytes() == there.read_bytes()
    uuids = [
        u
        for c in _commands(here.read_text())
        if c["type"] == "set_object"
        for u in re.findall(r"'uuid': '([0-9a-f-]{36})'", str(c["object"]))
    ]
    assert uuids and len(set(uuids)) == len(uuids)  # still one per element


def test_numbered_uuids_are_scoped_to_a_block():
    import uuid

    import meshcat.geometry as mg

    from rsrkit._compat.meshcat import deterministic_uuids

    with deterministic_uuids():
        first = [mg.Box([1, 1, 1]).uuid, mg.MeshLambertMaterial().uuid]
        with deterministic_uuids():
            inner = mg.Box([1, 1, 1]).uuid
        after = mg.Box([1, 1, 1]).uuid
    with deterministic_uuids():
        again = [mg.Box([1, 1, 1]).uuid, mg.MeshLambertMaterial().uuid]
    assert first == again and inner == first[0] and after not in first
    assert all(uuid.UUID(u).version == 5 for u in [*first, after])
    assert uuid.UUID(mg.Box([1, 1, 1]).uuid).version == 1  # outside: meshcat's own


def test_configurations_one_ulp_apart_give_the_same_page(single):
    """The numbers a page embeds (transforms, properties, animation keys) are on a 1e-9
    grid: configurations one ulp apart, as another CPU's code paths may compute them,
    give the same bytes, still and animated (before, every computed float was embedded to
    its last bit). The grid keeps the pose to 1e-9 m, as the decoded transforms show."""
    from rsrkit.viz.html_export import page_html

    frames = [single.forward_kinematics([0.7 + 0.02 * k, 0.8, 0.9]).q for k in range(4)]
    moved = [np.nextafter(q, np.inf) for q in frames]
    assert all((a != b).any() for a, b in zip(frames, moved, strict=True))
    assert page_html(single, frames[0]) == page_html(single, moved[0])
    page = page_html(single, configurations=frames)
    assert page == page_html(single, configurations=moved)
    transforms = [c for c in _commands(page) if c.get("type") == "set_transform"]
    assert transforms and all(abs(x - round(x, 9)) < 1e-15 for c in transforms for x in c["matrix"])


def test_configurations_of_another_code_path_give_the_same_page(single):
    """Configurations 1e-13 rad apart, as the native engine and numpy's path (a machine
    without a compiler) compute them: the same animated page. On the former 1e-12 grid
    the page differed (trajectory --html: 124 of 70 088 keys under RSRKIT_NATIVE=0)."""
    from rsrkit.viz.html_export import page_html

    rng = np.random.default_rng(0)
    frames = [single.forward_kinematics([0.7 + 0.02 * k, 0.8, 0.9]).q for k in range(8)]
    moved = [q + 1e-13 * rng.standard_normal(q.size) for q in frames]
    assert page_html(single, configurations=frames) == page_html(single, configurations=moved)


def test_a_home_whose_geometry_is_one_ulp_off_gives_the_same_page(single, monkeypatch):
    """The markers' sizes (set_object geometries) scale with the home's geometry: placements
    one ulp off, as another CPU's libm computes them, give the same bytes (before, the
    page embedded sizes such as 0.06936717523437501 against 0.069367175234375)."""
    from rsrkit.viz import scene
    from rsrkit.viz.html_export import page_html

    page = page_html(single)
    update = scene.pin.updateGeometryPlacements

    def one_ulp_off(model, data, geometry, gdata, *q):
        update(model, data, geometry, gdata, *q)
        for placement in gdata.oMg:
            placement.translation = placement.translation * (1.0 + 2.0**-52)  # an ulp

    monkeypatch.setattr(scene.pin, "updateGeometryPlacements", one_ulp_off)
    assert page_html(single) == page
