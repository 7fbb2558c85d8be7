"""The notebooks run top to bottom headless, as a reader would run them; they open with
the README's line, write only into their output folder and stay small."""

from __future__ import annotations

import html.parser
import math
import os
import re
import shlex
import shutil
import subprocess
import sys
import tomllib
from importlib import metadata
from pathlib import Path

import pytest

from .conftest import ROOT

nbformat = pytest.importorskip("nbformat", reason="nbformat comes with the dev extra")
nbclient = pytest.importorskip("nbclient", reason="nbclient comes with the dev extra")

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
#: The folder each notebook writes into, next to itself (``OUT`` of its first cell).
OUTPUT_FOLDER = "rsrkit-out"
#: Largest size of a run notebook [bytes]: its plots (tens of kB each), no embedded page
#: (an embedded meshcat page is about 1 MB).
MAX_RUN_NOTEBOOK_BYTES = 500_000


def test_there_are_notebooks_and_they_are_committed_without_outputs():
    assert [p.name[:2] for p in NOTEBOOKS] == ["01", "02", "03", "04", "05", "06"][: len(NOTEBOOKS)]
    assert len(NOTEBOOKS) >= 2
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            if cell.cell_type == "code":
                assert cell.outputs == [] and cell.execution_count is None, path.name


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_executes(path, tmp_path):
    listed = _listing(ROOT / "notebooks")
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(
        nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    )
    client.execute()
    errors = [
        output
        for cell in nb.cells
        if cell.cell_type == "code"
        for output in cell.outputs
        if output.output_type == "error"
    ]
    assert errors == []
    # each notebook shows the mechanism: meshcat's static page in a frame, by a path
    # relative to the notebook's folder (where JupyterLab serves it) inside its output folder
    frames = [
        src
        for cell in nb.cells
        if cell.cell_type == "code"
        for output in cell.outputs
        for src in _iframe_sources(output.get("data", {}).get("text/html", ""))
    ]
    assert frames, "each notebook shows the mechanism (meshcat's static page, framed)"
    for src in frames:
        assert src.startswith(f"{OUTPUT_FOLDER}/") and ".." not in src, src
        page = tmp_path / src
        assert page.is_file() and "MeshCat" in page.read_text(encoding="utf-8")[:5000], src
    # everything it wrote is in its output folder; nothing landed in the repository
    assert {p.name for p in tmp_path.iterdir()} <= {OUTPUT_FOLDER}, list(tmp_path.iterdir())
    assert _listing(ROOT / "notebooks") == listed, "a notebook wrote into notebooks/"
    # the run notebook keeps the pages' addresses, not the pages (about 1 MB each)
    size = len(nbformat.writes(nb).encode())
    assert size < MAX_RUN_NOTEBOOK_BYTES, f"{path.name} run: {size} bytes"
    # and it prints what its prose says, within bounds that follow from outside facts
    RESULTS[path.stem](_printed(nb))


def _printed(nb) -> str:
    """Everything the run notebook's code cells printed on stdout, in order."""
    return "".join(
        output.text
        for cell in nb.cells
        if cell.cell_type == "code"
        for output in cell.outputs
        if output.output_type == "stream" and output.name == "stdout"
    )


_NUMBER = r"([-+]?\d+(?:\.\d*)?(?:e[-+]?\d+)?)"


def _numbers(pattern: str, text: str) -> list[tuple[float, ...]]:
    """The numbers each match of ``pattern`` captures (``{}`` stands for a number); at
    least one match, or the notebook no longer prints the line the check reads."""
    found = re.findall(pattern.replace("{}", _NUMBER), text)
    assert found, f"the notebook no longer prints {pattern!r}"
    return [tuple(float(v) for v in (m if isinstance(m, tuple) else (m,))) for m in found]


def _number(pattern: str, text: str) -> float:
    (values,) = _numbers(pattern, text)
    (value,) = values
    return value


#: The paper's layer (PAPER, PAPER_EQ9): base radius R and link lengths l [mm]; the knees
#: of eq. 9's links meet on the axis at beta* = acos(R / l).
R_MM, L_PAPER_MM, L_EQ9_MM = 44.97, 39.24, 78.48
KNEE_CROSSING = math.acos(R_MM / L_EQ9_MM)
#: The simulated laser tracker's noise in notebook 06, per coordinate [m].
TRACKER_NOISE = 10e-6
#: The paper's one accuracy figure: theory vs its simulation within 0.1 mm [mm].
PAPER_ACCURACY_MM = 0.1


def _check_01(text: str) -> None:
    assert "tree problems: none" in text
    assert "yourdfpy reads back the generated tree: True" in text
    assert _number(r"origins within {} m", text) < 1e-12  # the canonical numbers' grid
    assert "committed file == generator output: True" in text
    # urdfdom sees each upper input revolute as a mimic of the lower output, factor -1
    mimics = re.search(r"mimic joints seen by urdfdom: (.*)", text).group(1)
    assert mimics.count("-1.0") == 3 and mimics.count("l2_input_") == 3, mimics
    crossing = _number(r"paper_eq9 .* knee crossing {} deg", text)
    assert abs(crossing - math.degrees(KNEE_CROSSING)) < 0.01
    # each knee is a 3-D point constraint: 3 rows a leg, 3 legs a layer
    for name, rows, motors in (("rsr_single", 9, 3), ("rsr_double", 18, 3)):
        found = _number(rf"{name} +nq +\d+, nv +\d+, loop rows +{{}}, motors {motors}\b", text)
        assert found == rows, name
    for (residual,) in _numbers(r"home residual {} m", text):
        assert residual < 1e-10
    # Gepetto's 5-bar: one 6-D loop closed at home
    assert _number(r"\['6d'\] \('mot1', 'mot2'\) {}", text) < 1e-10


def _check_02(text: str) -> None:
    assert _number(r"(?m)^designed \d+ {} m", text) < 1e-10  # closed at the inputs
    position, rotation = _numbers(r"over 200 inputs: {} m, {} rad", text)[0]
    assert position < 1e-9 and rotation < 1e-8  # FK closes to 1e-11 relative
    # the mirror property: T_top = T_mid T_mid, no vertical rotation
    assert abs(_number(r"T_top - T_mid T_mid: {}", text)) < 1e-12
    assert abs(_number(r"vertical rotation component of the top: {}", text)) < 1e-12
    # IK by Newton from a start, against the closed form: the same inputs on both branches
    newton = re.findall(rf"(\w+) +Newton from .* in (\d+) steps, .*differs by {_NUMBER} rad", text)
    assert sorted(b for b, _, _ in newton) == ["inward", "outward"], newton
    for _, steps, difference in newton:
        assert int(steps) >= 1 and float(difference) < 1e-9  # Newton ran, and agrees
    # along a trajectory: the closed-form seed is exact, the tangent one first order
    mean, most = _numbers(
        r"closed-form prediction: {} iterations per step on average, at most {}", text
    )[0]
    assert mean == 0 and most == 0
    mean, most = _numbers(
        r"tangent prediction: {} iterations per step on average, at most {}", text
    )[0]
    assert 1 <= mean <= 2 and most <= 3  # "one or two iterations"
    # eq. 9's links: FK refuses beta*, and all three legs meet there
    assert abs(_number(r"beta\* = {} rad", text) - KNEE_CROSSING) < 1e-5
    assert "is singular" in text and "legs (loops) involved: [1, 2, 3]" in text


def _check_03(text: str) -> None:
    # the errata: eq. 8's screws span 6 (no constraint), one leg's 5 (one wrench each)
    assert _numbers(r"rank of eq\. 8: {} +reciprocal \(constraint\) system: {}", text) == [(6, 0)]
    assert _numbers(r"leg \d: rank {}, {} constraint wrench", text) == [(5, 1)] * 3
    # the paper's result: the coupled single and double layers have 3 DOF, 2R1T
    mobility = _numbers(r"mobility {}, platform DOF {} \(2R1T\)", text)
    assert mobility[:2] == [(3, 3), (3, 3)], mobility
    assert text.count("(agrees)") >= 2  # Gruebler-Kutzbach
    assert _number(r"eq\. 4 vs SE3 composition M2 \* M1: {}", text) < 1e-12
    assert abs(_number(r"beta\* = acos\(R/l\) = {} deg", text) - math.degrees(KNEE_CROSSING)) < 1e-3


def _check_04(text: str) -> None:
    # eq. 41 (errata): the height ramps from 95 to 115 mm over 0-5 s
    assert "height 95 -> 115 mm over 0-5 s" in text
    (discrete,), (continuous,) = _numbers(r"(?:discrete|continuous) +position error {} mm", text)
    assert discrete < 1e-3 and continuous < PAPER_ACCURACY_MM
    for (drift,) in _numbers(r"loop drift {} m", text):
        assert drift < 1e-8
    # T_top = T_mid T_mid: the double's tilt range is twice the single's
    tilts = dict(re.findall(r"^(rsr_\w+) .* (\d+\.\d+)deg", text, re.M))
    assert abs(float(tilts["rsr_double"]) / float(tilts["rsr_single"]) - 2.0) < 0.05, tilts
    # coupled stacks keep 3 DOF at any height; uncoupled ones gain 3 motors a layer
    for layers, coupling, mobility, grubler in re.findall(
        r"^ +(\d) +(coupled|uncoupled) +(\d+) +\d +\w+ +(\d+)$", text, re.M
    ):
        expected = 3 if coupling == "coupled" else 3 * int(layers)
        assert int(mobility) == expected == int(grubler), (layers, coupling)
    assert len(re.findall(r"^ +\d +(?:un)?coupled", text, re.M)) == 7


def _check_05(text: str) -> None:
    # the envelope: the paper's double at home, R plus the 3 mm link radius
    assert abs(_number(r"the paper's double at home: radius {} mm", text) - (R_MM + 3.0)) < 0.01
    assert _number(r"Pareto front \({} designs\)", text) >= 1
    # eq. 9's links (2 x 78.48 mm a layer) stand far taller than the envelope
    assert text.count("does not fit the envelope") == 2
    confirmed = re.findall(r"Pinocchio confirmed (\d+)/(\d+) and (\d+)/(\d+)", text)
    assert confirmed and all(a == b and c == d for a, b, c, d in confirmed), confirmed
    x, y, _ = _numbers(r"top platform at \[ *{} +{} +{}\] mm", text)[0]
    assert x == 0 and y == 0  # the design is symmetric: home on the axis


def _check_06(text: str) -> None:
    noise_um = TRACKER_NOISE * 1e6
    before, after = _numbers(r"RMS residual {} um before, {} um after", text)[0]
    # least squares leaves the noise: sigma sqrt(1 - p / n) per coordinate, p = 36 of n = 360
    assert 0.8 * noise_um < after < 1.25 * noise_um and before > 10 * noise_um
    assert _number(r"largest \|identified - truth\|: {} standard errors", text) < 4.0
    uncalibrated, calibrated = _numbers(r"{} mm uncalibrated, {} um calibrated", text)[0]
    assert uncalibrated > 1.0  # "millimetres"; well beyond the paper's 0.1 mm
    assert calibrated < 5 * noise_um  # "a few times the measurement noise"


RESULTS = {
    "01_build_and_inspect": _check_01,
    "02_kinematics": _check_02,
    "03_dof_analysis": _check_03,
    "04_single_vs_double": _check_04,
    "05_design": _check_05,
    "06_calibration": _check_06,
}


def _listing(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


class _Frames(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.sources: list[str] = []

    def handle_starttag(self, tag, attrs):
        if tag == "iframe":
            self.sources += [value for name, value in attrs if name == "src" and value]


def _iframe_sources(text: str) -> list[str]:
    parser = _Frames()
    parser.feed(text)
    return parser.sources


def _readme_notebook_block() -> list[str]:
    """The README's code block holding ``jupyter lab``, its lines."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"^```[^\n]*\n(.*?)^```", text, re.S | re.M)
    found = [b for b in blocks if "jupyter lab" in b]
    assert len(found) == 1, "the README has one block that opens the notebooks"
    return [line.strip() for line in found[0].splitlines() if line.strip()]


def test_the_readme_line_installs_and_opens_the_notebooks():
    """The README's install line names an extra that brings JupyterLab and nbconvert (and
    the dev extra includes it), and its ``jupyter lab`` line opens the notebooks' folder."""
    install, open_ = _readme_notebook_block()
    extra = re.fullmatch(r'python -m pip install -e "\.\[(\w+)\]"', install)
    assert extra, install
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"
    ]
    names = {re.split(r"[<>=\[ ;]", r, maxsplit=1)[0] for r in extras[extra.group(1)]}
    assert {"jupyterlab", "nbconvert", "ipykernel"} <= names, names
    assert f"rsrkit[{extra.group(1)}]" in extras["dev"]
    assert open_ == "jupyter lab notebooks/" and NOTEBOOKS[0].parent == ROOT / "notebooks"


def test_the_installed_front_end_has_its_commands():
    """With the extra installed in this environment, ``jupyter lab`` and ``jupyter
    nbconvert`` are commands (the issue's "command not found"), of the versions it asks."""
    try:
        versions = {name: metadata.version(name) for name in ("jupyterlab", "nbconvert")}
    except metadata.PackageNotFoundError:
        pytest.skip("the notebooks extra is not installed: pip install -e '.[notebooks]'")
    assert int(versions["jupyterlab"].split(".")[0]) >= 4, versions
    assert int(versions["nbconvert"].split(".")[0]) >= 7, versions
    scripts = Path(sys.executable).parent
    for command in ("jupyter-lab", "jupyter-nbconvert"):
        assert (scripts / command).exists() or shutil.which(command), command


def test_the_readme_headless_line_runs_as_written(tmp_path):
    """The README's ``jupyter nbconvert ... --execute`` sentence, run as written from a
    repository root (a copy of the notebook's folder, so that its output folder lands in
    tmp_path): it exits 0 and leaves the run notebook where it says, without errors.

    The line names ``--output-dir /tmp``, outside tmp_path: the run notebook it writes
    there is removed afterwards, and a file of that name found there is put back."""
    if shutil.which("jupyter", path=f"{Path(sys.executable).parent}:") is None:
        pytest.skip("the notebooks extra is not installed: pip install -e '.[notebooks]'")
    text = " ".join((ROOT / "README.md").read_text(encoding="utf-8").split())
    found = re.findall(r"`(jupyter nbconvert [^`]*)`", text)
    assert len(found) == 1, found
    argv = shlex.split(found[0])
    notebook = Path(argv[argv.index("--execute") + 1])
    out_dir = tmp_path / argv[argv.index("--output-dir") + 1]  # relative: from tmp_path
    (tmp_path / notebook.parent).mkdir(parents=True)
    shutil.copy(ROOT / notebook, tmp_path / notebook)
    written = out_dir / notebook.name
    kept = tmp_path / "kept" / notebook.name  # a file already there, put back after
    if written.exists():
        kept.parent.mkdir()
        shutil.move(written, kept)
    scripts = str(Path(sys.executable).parent)
    env = {**os.environ, "PATH": f"{scripts}{os.pathsep}{os.environ.get('PATH', '')}"}
    try:
        done = subprocess.run(
            argv, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600
        )
        assert done.returncode == 0, done.stderr[-2000:]
        nb = nbformat.read(written, as_version=4)
    finally:
        written.unlink(missing_ok=True)
        if kept.exists():
            shutil.move(kept, written)
    errors = [
        o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"
    ]
    assert errors == [] and any(c.get("outputs") for c in nb.cells if c.cell_type == "code")
    RESULTS[notebook.stem](_printed(nb))  # the same results as the notebook's own test
    assert (tmp_path / notebook.parent / OUTPUT_FOLDER).is_dir()
