"""The MJCF robots of the corpus (tests/data/robots_mjcf/) against MuJoCo itself.

For every folder: MuJoCo compiles the published file (meshes trimmed, trim.py), its
equality constraints close at MuJoCo's ``qpos0`` with the joint motors held, and the
rank of MuJoCo's analytic equality Jacobian (``efc_J``) gives the mobility of the hand
count in docs/robot_corpus.md; then again at an assembly started from the middle of every
joint range (motors free), where the counts are generic. ``EXPECTED`` is that table; a
test keeps the doc and this dict equal.

No rsrkit code and no Pinocchio here: tests/reference/closure.py's MJCF part uses only
MuJoCo, numpy and scipy, so that rsrkit's own MJCF reader (Pinocchio's parser) is checked
against a parser it does not share.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from tests.reference.closure import (
    load_mjcf_reference,
    mjcf_close,
    mjcf_mobility,
    mjcf_residual,
)

ROOT = Path(__file__).resolve().parents[1]
MJCF = ROOT / "tests" / "data" / "robots_mjcf"
DOC = ROOT / "docs" / "robot_corpus.md"

#: name -> file, nq/nv, equalities (c connect, w weld, j joint), mobility and freedoms
#: with the joint motors locked at qpos0 (``mob``, ``idle``) and at the mid-range assembly
#: (``mid``), and the residual qpos0 closes to (``closes``: 1e-10 unless the published
#: numbers cannot do better, see docs/robot_corpus.md).
EXPECTED = {
    "menagerie_agility_cassie": dict(
        file="cassie.xml", nq=35, nv=32, eq="4c", mob=22, idle=14, mid=(22, 12)
    ),
    "menagerie_robotiq_2f85": dict(file="2f85.xml", nq=8, nv=8, eq="2c+1j", mob=3, idle=3),
    "menagerie_robotiq_2f85_v4": dict(file="2f85.xml", nq=6, nv=6, eq="2c+1j", mob=1, idle=1),
    "menagerie_xarm7_hand": dict(file="hand.xml", nq=6, nv=6, eq="2c+1j", mob=1, idle=1),
    "menagerie_stanford_tidybot": dict(
        file="tidybot.xml", nq=18, nv=18, eq="2c+1j", mob=13, idle=3
    ),
    "menagerie_toddlerbot_2xc": dict(
        file="toddlerbot_2xc.xml", nq=51, nv=50, eq="4c+9j", mob=38, idle=8, closes=2e-8
    ),
    "menagerie_iit_softfoot": dict(file="softfoot.xml", nq=92, nv=92, eq="5c+45j", mob=37, idle=37),
    "menagerie_pal_talos": dict(file="talos.xml", nq=51, nv=50, eq="6j", mob=44, idle=44),
    "menagerie_agilex_piper": dict(file="piper.xml", nq=8, nv=8, eq="1j", mob=7, idle=0),
    "menagerie_franka_hand": dict(file="hand.xml", nq=2, nv=2, eq="1j", mob=1, idle=1),
    "menagerie_aero_hand": dict(file="right_hand.xml", nq=16, nv=16, eq="5j", mob=11, idle=10),
    "menagerie_i2rt_yam": dict(file="yam.xml", nq=8, nv=8, eq="1j", mob=7, idle=0),
    "menagerie_arx_l5": dict(file="arx_l5.xml", nq=8, nv=8, eq="1j", mob=7, idle=0),
}
CLOSED = 1e-10


def _eq_label(ref) -> str:
    parts = [(ref.equalities.count(k), k[0]) for k in ("connect", "weld", "joint")]
    return "+".join(f"{n}{c}" for n, c in parts if n)


def _mid_range(ref) -> np.ndarray:
    """qpos0 with every limited hinge and slide at the middle of its range."""
    model, q = ref.model, ref.neutral()
    for j in range(model.njnt):
        if model.jnt_limited[j] and int(model.jnt_type[j]) in (2, 3):
            q[model.jnt_qposadr[j]] = 0.5 * (model.jnt_range[j, 0] + model.jnt_range[j, 1])
    return q


def test_mjcf_folders_match_expected():
    folders = {p.name for p in MJCF.iterdir() if p.is_dir()}
    assert folders == set(EXPECTED)
    for name, exp in EXPECTED.items():
        for required in (exp["file"], "SOURCE.md", "LICENSE"):
            assert (MJCF / name / required).is_file(), f"{name}/{required}"


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_mjcf_robot(name):
    exp = EXPECTED[name]
    ref = load_mjcf_reference(MJCF / name / exp["file"])
    assert (ref.nq, ref.nv) == (exp["nq"], exp["nv"])
    assert _eq_label(ref) == exp["eq"]
    closes = exp.get("closes", CLOSED)
    home = mjcf_close(ref)
    assert home.residual < closes, f"{name}: qpos0 left open by {home.residual:.3g}"
    if closes > CLOSED:  # the documented floor is real: it does not close any better
        assert home.residual > CLOSED
        assert np.max(np.abs(mjcf_residual(ref, ref.neutral()))) > CLOSED
    mob = mjcf_mobility(ref, home.q)
    assert mob.gap_ratio > 1e4, f"{name}: rank not clearly separated ({mob.gap_ratio:.3g})"
    assert (mob.mobility, mob.idle) == (exp["mob"], exp["idle"])
    mid = mjcf_close(ref, _mid_range(ref), free_motors=True)
    assert mid.residual < closes
    generic = mjcf_mobility(ref, mid.q)
    assert generic.gap_ratio > 1e4
    assert (generic.mobility, generic.idle) == exp.get("mid", (exp["mob"], exp["idle"]))


def _doc_rows() -> dict[str, list[str]]:
    rows = {}
    section = DOC.read_text(encoding="utf-8").split("\n## MJCF robots")[1].split("\n## ")[0]
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) > 7 and cells[0].startswith("`menagerie_"):
            rows[cells[0].strip("`")] = cells
    return rows


def test_doc_mjcf_table_matches_expected():
    """docs/robot_corpus.md's MJCF table: name | source | nq/nv | equalities | motors |
    hand count | mobility | motors locked | ..."""
    rows = _doc_rows()
    assert set(rows) == set(EXPECTED)
    for name, exp in EXPECTED.items():
        cells = rows[name]
        assert cells[2] == f"{exp['nq']}/{exp['nv']}", name
        assert re.sub(r"\s", "", cells[3]) == exp["eq"], name
        assert cells[6] == str(exp["mob"]), name
        locked = str(exp["idle"]) if "mid" not in exp else f"{exp['idle']} ({exp['mid'][1]})"
        assert cells[7] == locked, name
