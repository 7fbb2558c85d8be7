"""The command line: generate, demo, and one-line errors."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import rsrkit
from rsrkit.cli import main

from .conftest import ROOT
from .file_numbers import value_changes
from .test_plots import assert_not_blank, png_size


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "rsrkit", *args], capture_output=True, text=True, timeout=300
    )


def test_generate_reproduces_the_committed_folders(tmp_path):
    assert main(["generate", "--out", str(tmp_path)]) == 0
    for name in ("rsr_single", "rsr_double", "rsr_double_uncoupled"):
        for f, kind in (("robot.urdf", "xml"), ("robot.yaml", "yaml")):
            new, committed = tmp_path / name / f, ROOT / "urdf" / name / f
            assert value_changes(committed.read_text(), new.read_text(), kind) == [], f"{name}/{f}"
            assert new.read_bytes() == committed.read_bytes()


def test_generate_with_custom_dimensions(tmp_path):
    assert (
        main(["generate", "--out", str(tmp_path), "--base-radius", "0.05", "--link-length", "0.03"])
        == 0
    )
    text = (tmp_path / "rsr_single" / "robot.yaml").read_text()
    assert "base_radius: 0.05" in text and "link_length: 0.03" in text


def test_bad_dimension_is_one_line_on_stderr(tmp_path):
    result = run("generate", "--out", str(tmp_path), "--base-radius", "-1", "--link-length", "0.03")
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    # named as the flag typed (the layer's own check names its parameter, base_radius)
    assert len(lines) == 1 and "--base-radius -1 m is outside (0, 10] m" in lines[0]


def test_demo_reports_the_three_models(tmp_path):
    result = run("demo", "--out", str(tmp_path))
    assert result.returncode == 0, result.stderr
    for name in ("rsr_single", "rsr_double", "rsr_double_uncoupled"):
        assert name in result.stdout
    assert "nv 12, loop rows 9" in result.stdout
    assert "nv 24, loop rows 18" in result.stdout
    written = [line.strip() for line in result.stdout.splitlines() if str(tmp_path) in line]
    paths = [tmp_path / p.rsplit("/", 1)[-1] for p in written if p.endswith((".html", ".png"))]
    assert [p.name for p in paths] == [
        "rsr_double.html",
        *(f"rsr_double_{kind}.png" for kind in ("pose", "singular", "workspace", "error")),
    ]
    assert "new MeshCat.Viewer" in paths[0].read_text()
    for png in paths[1:]:  # the demo's plots are the real thing: full size, not blank
        assert png_size(png) == (900, 600)
        # the error plot: Pinocchio's solve is the closed form to round-off, so its three
        # lines lie flat on the round-off floor (plot_error), with less ink than a curve
        assert_not_blank(png, least_ink=0.01 if png.name.endswith("_error.png") else 0.02)
    # and it says so, as the figure the demo draws shows
    from rsrkit.demo_outputs import error_figure

    double = rsrkit.load("rsr_double")
    beta = np.radians([[40.0, 45.0, 50.0], [35.0, 55.0, 45.0], [50.0, 40.0, 45.0]])
    solved = [double.forward_kinematics(b).q for b in beta]
    title = error_figure(double, beta, solved, np.arange(3), "sample").axes[0].get_title()
    assert "round-off, below" in title, title


def test_fk_json_schema():
    result = run("fk", "--mechanism", "double", "--beta", "40", "45", "50", "--deg", "--json")
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert set(out) == {
        "mechanism",
        "beta",
        "platforms",
        "residual",
        "iterations",
        "converged",
        "mode",
    }
    assert out["mechanism"] == "double" and out["mode"] == "designed" and out["converged"]
    assert out["beta"] == pytest.approx([math.radians(v) for v in (40, 45, 50)])
    assert [p["name"] for p in out["platforms"]] == ["l1_platform", "l2_platform"]
    for p in out["platforms"]:
        assert len(p["position"]) == 3 and np.array(p["rotation"]).shape == (3, 3)
    assert out["residual"] < 1e-12
    # the same numbers as the Python API
    sol = rsrkit.load("rsr_double").forward_kinematics(np.radians([40, 45, 50]))
    np.testing.assert_allclose(out["platforms"][1]["position"], sol.top.translation, atol=1e-12)


def test_fk_uncoupled_needs_beta2_and_beta2_needs_uncoupled():
    ok = run(
        "fk",
        "--mechanism",
        "double-uncoupled",
        "--beta",
        "0.7",
        "0.8",
        "0.9",
        "--beta2",
        "0.8",
        "0.8",
        "0.8",
        "--json",
    )
    assert ok.returncode == 0, ok.stderr
    assert len(json.loads(ok.stdout)["beta"]) == 6
    for args in (
        ("--mechanism", "double-uncoupled", "--beta", "0.7", "0.8", "0.9"),
        ("--mechanism", "single", "--beta", "0.7", "0.8", "0.9", "--beta2", "1", "1", "1"),
    ):
        bad = run("fk", *args)
        assert bad.returncode == 2 and "beta2" in bad.stderr and "Traceback" not in bad.stderr


def test_ik_json_round_trips_through_fk():
    result = run(
        "ik",
        "--mechanism",
        "double",
        "--height",
        "0.1",
        "--rx",
        "10",
        "--ry",
        "5",
        "--deg",
        "--json",
    )
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert set(out) == {"mechanism", "beta", "platforms", "residual"}
    top = out["platforms"][-1]
    assert top["position"][2] == pytest.approx(0.1, abs=1e-12)
    fk = rsrkit.load("rsr_double").forward_kinematics(out["beta"])
    np.testing.assert_allclose(fk.top.translation, top["position"], atol=1e-12)


@pytest.mark.parametrize(
    "args",
    [
        ("ik", "--mechanism", "single", "--height", "0.5"),  # out of reach
        ("fk", "--mechanism", "single", "--beta", "0.7", "0.8"),  # two inputs
        ("fk", "--mechanism", "single", "--beta", "0.7", "0.8", "9"),  # past the limit
        ("fk", "--preset", "paper_eq9", "--beta", "55.0397", "55.0397", "55.0397", "--deg"),
        ("fk", "--base-radius", "0.04", "--beta", "0.7", "0.8", "0.9"),  # half the dimensions
    ],
)
def test_bad_kinematics_input_is_one_line(args):
    result = run(*args)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_the_3rsr_options_refuse_a_model_that_is_not_a_stack(single):
    from rsrkit.cli._robot import as_stack
    from rsrkit.errors import ParameterError

    from .conftest import EXTERNAL_DIR

    assert as_stack(single) is single
    generic = rsrkit.load(EXTERNAL_DIR / "5bar_linkage")
    with pytest.raises(ParameterError) as info:
        as_stack(generic)
    assert str(info.value) == (
        f"{generic.name!r} is not a 3-RSR stack (its robot.yaml has no rsrkit.design record); "
        "the 3-RSR options need one"
    )
