"""The notebooks run top to bottom headless, as a reader would run them; they open with
the README's line, write only into their output folder and stay small."""

from __future__ import annotations

import html.parser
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
    tmp_path): it exits 0 and leaves the run notebook where it says, without errors."""
    if shutil.which("jupyter", path=f"{Path(sys.executable).parent}:") is None:
        pytest.skip("the notebooks extra is not installed: pip install -e '.[notebooks]'")
    text = " ".join((ROOT / "README.md").read_text(encoding="utf-8").split())
    found = re.findall(r"`(jupyter nbconvert [^`]*)`", text)
    assert len(found) == 1, found
    argv = shlex.split(found[0])
    notebook = Path(argv[argv.index("--execute") + 1])
    out_dir = Path(argv[argv.index("--output-dir") + 1])
    (tmp_path / notebook.parent).mkdir(parents=True)
    shutil.copy(ROOT / notebook, tmp_path / notebook)
    written = out_dir / notebook.name
    written.unlink(missing_ok=True)
    scripts = str(Path(sys.executable).parent)
    env = {**os.environ, "PATH": f"{scripts}{os.pathsep}{os.environ.get('PATH', '')}"}
    done = subprocess.run(argv, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    nb = nbformat.read(written, as_version=4)
    errors = [
        o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"
    ]
    assert errors == [] and any(c.get("outputs") for c in nb.cells if c.cell_type == "code")
    assert (tmp_path / notebook.parent / OUTPUT_FOLDER).is_dir()
