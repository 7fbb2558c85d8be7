"""The example scripts run as a newcomer would run them, and print what they claim."""

from __future__ import annotations

import ast
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"

#: Theory vs simulation of the top platform [mm]: the paper's only accuracy figure is
#: 0.1 mm (its MATLAB model vs SolidWorks); a simulation driven by the theory's own inputs
#: must stay two orders below it (the suite's target, tests/test_simulation.py).
TRAJECTORY_POSITION_BOUND_MM = 1e-3
#: Loop closure error before any projection [m]: far below a micrometre.
TRAJECTORY_DRIFT_BOUND = 1e-8
#: The motors' effort limit of the paper's layer (LayerParameters.effort) [N m].
MOTOR_EFFORT = 5.0


def _run(
    name: str, *args: str, cwd: Path, flags: tuple[str, ...] = (), code: int = 0
) -> subprocess.CompletedProcess:
    run = subprocess.run(
        [sys.executable, *flags, str(EXAMPLES / name), *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert run.returncode == code, run.stderr[-3000:]
    assert "Traceback" not in run.stderr
    return run


def _usage(name: str) -> list[str]:
    """The command line of the example's docstring, its optional ``[ARGS]`` left out."""
    doc = ast.get_docstring(ast.parse((EXAMPLES / name).read_text(encoding="utf-8"))) or ""
    (line,) = [s.strip() for s in doc.splitlines() if s.strip().startswith("python examples/")]
    return shlex.split(re.sub(r"\[[^]]*\]", "", line))


def test_every_example_is_tested():
    tested = {"load_and_solve.py", "any_robot.py", "dof_report.py", "view.py", "trajectory.py"}
    assert {p.name for p in EXAMPLES.glob("*.py")} == tested


def test_load_and_solve(tmp_path):
    out = _run("load_and_solve.py", cwd=tmp_path).stdout
    assert "mode designed" in out and "IK inputs [40. 45. 50.] deg" in out


def test_any_robot(tmp_path):
    out = _run("any_robot.py", cwd=tmp_path).stdout
    assert "12 motors" in out and "IK reached it to" in out and "mobility 12" in out


@pytest.mark.parametrize("folder", ["missing", "empty"])
def test_any_robot_refuses_a_bad_folder_in_one_line(tmp_path, folder):
    (tmp_path / "empty").mkdir()
    run = _run("any_robot.py", str(tmp_path / folder), cwd=tmp_path, code=2)
    err = run.stderr.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("any_robot.py: error: "), run.stderr
    assert str(tmp_path / folder) in err[0] and run.stdout == ""


def test_dof_report(tmp_path):
    out = _run("dof_report.py", cwd=tmp_path).stdout
    assert out.count("mobility") >= 3 and "2R1T" in out


@pytest.mark.parametrize("name", ["page.html"])
def test_view_writes_an_offline_page(tmp_path, name):
    out = _run("view.py", name, cwd=tmp_path).stdout
    page = tmp_path / name
    assert page.is_file() and page.stat().st_size > 100_000 and str(name) in out


def test_view_as_documented_writes_into_rsrkit_out(tmp_path):
    """The docstring's line, run from a repository root (examples/ linked into tmp_path):
    the page lands in rsrkit-out/ (git-ignored), nothing else in the folder it runs from."""
    (tmp_path / "examples").symlink_to(EXAMPLES)
    argv = _usage("view.py")
    assert argv == ["python", "examples/view.py"], argv
    run = subprocess.run(
        [sys.executable, *argv[1:]], cwd=tmp_path, capture_output=True, text=True, timeout=600
    )
    assert run.returncode == 0 and "Traceback" not in run.stderr, run.stderr[-3000:]
    page = tmp_path / "rsrkit-out" / "rsr_double.html"
    assert page.is_file() and page.stat().st_size > 100_000
    assert f"wrote {page.relative_to(tmp_path)}" in run.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == ["examples", "rsrkit-out"]
    assert [p.name for p in page.parent.iterdir()] == ["rsr_double.html"]


def test_view_closes_the_viewer_server_pipes_and_socket(tmp_path):
    """With ResourceWarning an error, the server's stdout/stderr pipes and meshcat's zmq
    sockets are all closed: an unclosed one shows as "Exception ignored ... ResourceWarning"."""
    run = _run("view.py", "page.html", cwd=tmp_path, flags=("-W", "error::ResourceWarning"))
    assert "wrote page.html" in run.stdout and "ResourceWarning" not in run.stderr, run.stderr


def test_view_refuses_a_folder_path_in_one_line(tmp_path):
    """A path ending in "/" names a folder, even one that does not exist yet (Path drops
    the slash): refused in one line, and no file named after the folder is written."""
    run = _run("view.py", f"{tmp_path}/x/nodir/", cwd=tmp_path, code=2)
    err = run.stderr.strip().splitlines()
    assert len(err) == 1 and "is a folder" in err[0] and "nodir/" in err[0], run.stderr
    assert not (tmp_path / "x").exists()


def test_export_html_refuses_a_trailing_separator(tmp_path):
    import rsrkit
    from rsrkit.errors import ParameterError
    from rsrkit.viz.html_export import export_html

    single = rsrkit.load("rsr_single")
    for path in (f"{tmp_path}/nodir/", f"{tmp_path}/a/b/", tmp_path):
        shown = repr(str(path))
        with pytest.raises(ParameterError, match=re.escape(f"{shown} is a folder")):
            export_html(single, path)
    assert list(tmp_path.iterdir()) == []


def test_trajectory(tmp_path):
    out = _run("trajectory.py", cwd=tmp_path).stdout
    assert "1000 steps" in out
    found = re.search(
        r"largest \|simulation - theory\| (\S+) mm, loop drift (\S+) m, "
        r"largest motor torque (\S+) mN m",
        out,
    )
    assert found, out
    error_mm, drift, torque_mnm = (float(v) for v in found.groups())
    assert error_mm < TRAJECTORY_POSITION_BOUND_MM and drift < TRAJECTORY_DRIFT_BOUND
    assert 0.0 < torque_mnm * 1e-3 < MOTOR_EFFORT  # it holds and moves the layers, unclipped
