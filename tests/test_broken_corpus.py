"""Every broken model folder gives a clear rsrkit error, and loading writes nothing.

The corpus (tests/data/broken/, see its README) breaks one thing at a time in a valid
parallelogram four-bar. Each folder's ``expected.txt`` names the file the message must
name, the exception class and fragments of the message.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import rsrkit
from rsrkit import errors
from rsrkit.core.io.loader import load_folder

from .conftest import DATA

CORPUS = DATA / "broken"
CASES = sorted(p.name for p in CORPUS.iterdir() if p.is_dir() and p.name != "valid")


def _expected(folder: Path) -> tuple[str, type, list[str]]:
    file, error, fragments = None, None, []
    for line in (folder / "expected.txt").read_text(encoding="utf-8").splitlines():
        key, _, value = line.partition(": ")
        if key == "file":
            file = value
        elif key == "error":
            error = getattr(errors, value)
        elif key == "message":
            fragments.append(value)
    assert file and error and fragments, f"{folder}/expected.txt is incomplete"
    return file, error, fragments


def _snapshot(folder: Path) -> dict[str, tuple[bytes, int]]:
    """Every entry under the folder with its bytes and modification time [ns]."""
    out = {}
    for path in sorted(folder.rglob("*")):
        stat = path.stat()
        out[str(path.relative_to(folder))] = (
            path.read_bytes() if path.is_file() else b"<dir>",
            stat.st_mtime_ns,
        )
    return out


def test_the_corpus_covers_the_issue_list():
    wanted = {
        "missing_frame",
        "cycle",
        "mimic_missing_joint",
        "nan_origin",
        "unknown_loop_type",
        "empty_urdf",
        "empty_yaml",
        "non_utf8_urdf",
        "non_utf8_yaml",
        "missing_urdf",
        "wrong_root_tag",
        "duplicate_link",
        "loops_types_mismatch",
        "missing_child_link",
    }
    assert wanted <= set(CASES)


def test_the_unbroken_four_bar_loads_and_moves_like_a_parallelogram():
    """The base every case breaks is valid: it loads, and FK gives the parallelogram's
    closed form (rocker angle = crank angle, coupler counter-rotates by the same)."""
    mech = load_folder(CORPUS / "valid")
    assert mech.loop_rows == 3 and mech.actuation.motors == ("crank_joint",)
    q_of = {n: mech.model.joints[mech.model.getJointId(n)].idx_q for n in mech.model.names[1:]}
    previous = None
    for crank in (0.3, -0.5, 0.0, 0.45, 0.9, 1.2):  # warm-started: the parallelogram branch
        fk = mech.forward_kinematics([crank], q0=previous)
        assert fk.converged
        assert fk.q[q_of["rocker_joint"]] == pytest.approx(crank, abs=1e-12)
        assert fk.q[q_of["coupler_joint"]] == pytest.approx(-crank, abs=1e-12)
        previous = fk


@pytest.mark.parametrize("case", CASES)
def test_broken_folder_gives_its_error_and_changes_nothing(case):
    folder = CORPUS / case
    file, error, fragments = _expected(folder)
    before = _snapshot(folder)
    with pytest.raises(error) as info:
        load_folder(folder)
    message = str(info.value)
    assert isinstance(info.value, rsrkit.RsrkitError)
    assert str(folder / file) in message, message
    for fragment in fragments:
        assert fragment in message, message
    assert "\n" not in message.strip(), "one line, as the CLI prints it"
    assert _snapshot(folder) == before
    # the same through the registry entry point
    with pytest.raises(error):
        rsrkit.load(folder)
    assert _snapshot(folder) == before


def test_cold_fk_of_the_four_bar_stays_within_its_joint_limits():
    """From home, without a warm start, FK must not jump to the crossed four-bar (its
    rocker would leave the URDF range [-1.5, 1.5] rad): the parallelogram is found."""
    mech = load_folder(CORPUS / "valid")
    q_of = {n: mech.model.joints[mech.model.getJointId(n)].idx_q for n in mech.model.names[1:]}
    for crank in (0.6, 0.9, 1.2, -0.9, -1.3):
        fk = mech.forward_kinematics([crank])
        assert fk.converged and fk.within_limits
        assert fk.q[q_of["rocker_joint"]] == pytest.approx(crank, abs=1e-12)
        assert fk.q[q_of["coupler_joint"]] == pytest.approx(-crank, abs=1e-12)
