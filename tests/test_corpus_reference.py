"""The public closed-loop corpus (tests/data/robots/) against the independent reference.

For every robot folder: it parses, the reference closes its loops at home (or the test
expects the documented failure, with its gap), and the numerical mobility equals the
hand count of docs/robot_corpus.md.  ``EXPECTED`` below is that table; a last test
checks that the table in the doc and this dict agree, so neither can drift.

No rsrkit code is used here: tests/reference/ imports only numpy, scipy, pinocchio and
yaml.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from tests.reference import (
    assemble,
    close_loops,
    load_reference,
    loop_gaps,
    mobility,
)

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "data" / "robots"
DOC = ROOT / "docs" / "robot_corpus.md"

#: How home closes (docs/robot_corpus.md, column "home"):
#:   "neutral"  - the loops already close at the neutral configuration (to 1e-10);
#:   "held"     - they close with the motors held at their neutral values, the passive
#:                joints moving (the neutral configuration is not assembled, or is
#:                assembled only to CAD rounding);
#:   "free"     - they cannot close with the motors held at neutral (the test checks
#:                the gap) but close when the motors move too;
#:   "none"     - they cannot close at all: one loop cannot close even alone, with
#:                every joint of the tree free (the test checks that loop's gap).
#: ``seed`` names the starting configuration when neutral is not a usable start
#: (see _seed); ``gap`` is the smallest residual the failing step reaches.
EXPECTED = {
    "5bar_linkage": dict(nq=6, nv=6, loops="1x6d", mob=3, idle=1, home="held"),
    "5bar_linkage_iso3d": dict(nq=5, nv=5, loops="1x3d", mob=2, idle=0, home="held"),
    "5bar_linkage_iso6d": dict(nq=8, nv=8, loops="1x6d", mob=2, idle=0, home="held"),
    "battobot_6d": dict(nq=54, nv=48, loops="6x6d", mob=12, idle=0, home="held"),
    "cassie_like": dict(nq=19, nv=19, loops="2x6d", mob=7, idle=2, home="held"),
    "digit_like": dict(nq=27, nv=27, loops="3x6d", mob=9, idle=3, home="held"),
    "digit_like_2legs": dict(nq=54, nv=48, loops="6x6d", mob=12, idle=0, home="held"),
    "digit_like_2legs_6D": dict(nq=48, nv=48, loops="6x6d", mob=12, idle=0, home="held"),
    "digit_like_2legs_old": dict(nq=54, nv=48, loops="6x6d", mob=12, idle=0, home="held"),
    "old_digit_like_2legs": dict(nq=54, nv=54, loops="6x6d", mob=18, idle=6, home="held"),
    "disney_like": dict(nq=27, nv=27, loops="3x6d", mob=9, idle=3, home="held"),
    "disney_robot": dict(nq=59, nv=50, loops="6x6d", mob=14, idle=4, home="free", gap=3e-3),
    "kangaroo_like": dict(
        nq=63,
        nv=63,
        loops="11x6d",
        mob=None,
        idle=None,
        home="none",
        bad_loop="closedloop7_B",
        gap=2e-2,
    ),
    "kangaroo_like_2legs": dict(
        nq=78,
        nv=78,
        loops="18x3d+6x6d",
        mob=None,
        idle=None,
        home="none",
        bad_loop="closedloop9_A_3D",
        gap=4e-2,
    ),
    "robot_delta": dict(nq=14, nv=14, loops="3x6d", mob=5, idle=3, home="held"),
    "talos_like": dict(nq=13, nv=13, loops="1x6d", mob=7, idle=1, home="held"),
    "true_talos_2_legs": dict(nq=52, nv=52, loops="2x3d", mob=46, idle=2, home="free", gap=0.1),
    "wl16_like": dict(
        nq=42, nv=42, loops="5x6d", mob=12, idle=6, home="free", gap=1e-2, seed="wl16_flip"
    ),
    "robotiq_2f85": dict(nq=8, nv=8, loops="2x3d", mob=4, idle=2, home="neutral"),
    "xarm7_gripper": dict(nq=6, nv=6, loops="2x3d", mob=2, idle=0, home="neutral"),
    "drake_four_bar": dict(nq=6, nv=3, loops="1x3d", mob=1, idle=0, home="held"),
    "drake_strandbeest": dict(
        nq=86, nv=73, loops="36x3d", mob=1, idle=0, home="held", seed="mid_limits"
    ),
    "reachy_mini": dict(nq=30, nv=30, loops="5x3d", mob=15, idle=6, home="held"),
    "icube_pantograph": dict(nq=5, nv=5, loops="1x3d", mob=3, idle=1, home="held"),
    # CAD-rounded rpy (1.57075 for pi/2): the five-bar legs are planar only to 9e-5 rad,
    # so the exact rank reads them as spatial (4); within a relative tolerance of 1e-3
    # (singular values 5e-5 of the largest) they are planar again (8).
    "pybullet_minitaur": dict(
        nq=24, nv=16, loops="4x3d", mob=4, idle=0, home="free", gap=5e-6, mob_tol=(1e-3, 8)
    ),
}

CLOSED = 1e-10  # max |residual| [m, rad] that counts as closed


def _loops_label(ref) -> str:
    kinds = [loop.kind for loop in ref.loops]
    parts = [f"{kinds.count(k)}x{k}" for k in ("3d", "6d") if kinds.count(k)]
    return "+".join(parts)


def _seed(ref, name: str | None) -> np.ndarray:
    """The starting configuration: neutral, or a documented seed."""
    q = ref.neutral()
    model = ref.model
    if name == "mid_limits":  # the middle of every bounded joint's range
        for jid in range(1, model.njoints):
            joint = model.joints[jid]
            if joint.nq == 1:
                lo = model.lowerPositionLimit[joint.idx_q]
                hi = model.upperPositionLimit[joint.idx_q]
                q[joint.idx_q] = 0.5 * (lo + hi)
    elif name == "wl16_flip":  # the platform-side ball joints of the legs turned by pi
        for jid in range(1, model.njoints):
            joint_name = model.names[jid]
            if joint_name.startswith("foot_part_axis") and joint_name.endswith("_rev0"):
                q[model.joints[jid].idx_q] = math.pi
    else:
        assert name is None, name
    return q


def test_corpus_folders_match_expected():
    folders = {p.name for p in CORPUS.iterdir() if p.is_dir()}
    assert folders == set(EXPECTED)
    for name in folders:
        for required in ("robot.urdf", "robot.yaml", "SOURCE.md", "LICENSE"):
            assert (CORPUS / name / required).is_file(), f"{name}/{required}"


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_corpus_robot(name):
    exp = EXPECTED[name]
    ref = load_reference(CORPUS / name)
    assert (ref.nq, ref.nv) == (exp["nq"], exp["nv"])
    assert _loops_label(ref) == exp["loops"]
    q0 = _seed(ref, exp.get("seed"))
    home = exp["home"]

    if home == "none":
        # One loop alone, every tree joint free, already cannot close.
        bad = [loop for loop in ref.loops if exp["bad_loop"] in (loop.frame_a, loop.frame_b)]
        assert len(bad) == 1
        ref.loops = bad
        attempt = assemble(ref, q0, restarts=0)
        assert not attempt.success
        assert attempt.residual > 0.2 * exp["gap"]
        return

    if home == "neutral":
        assert max(max(g) for g in loop_gaps(ref, ref.neutral())) < CLOSED
    if home == "free":
        held = close_loops(ref, None, q0, restarts=0)
        assert not held.success
        assert held.residual > 0.2 * exp["gap"]
        closure = assemble(ref, q0)
    else:
        closure = close_loops(ref, None, q0)
    assert closure.success, f"{name}: loops left open by {closure.residual:.3g}"

    mob = mobility(ref, closure.q)
    assert mob.gap_ratio > 1e4, f"{name}: rank not clearly separated ({mob.gap_ratio:.3g})"
    assert (mob.mobility, mob.idle) == (exp["mob"], exp["idle"])
    if "mob_tol" in exp:  # the mobility within a geometric tolerance (CAD rounding)
        rtol, expected = exp["mob_tol"]
        assert mobility(ref, closure.q, rtol=rtol).mobility == expected


def _doc_table() -> dict[str, list[str]]:
    rows = {}
    text = DOC.read_text(encoding="utf-8").split("\n## MJCF robots")[0]  # the first table
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) > 8 and cells[0].startswith("`") and cells[0].endswith("`"):
            rows[cells[0].strip("`")] = cells
    return rows


def test_doc_table_matches_expected():
    """docs/robot_corpus.md's table: name | source | nq/nv | loops | motors | hand count
    | mobility (motors free) | idle (motors locked) | home | ..."""
    rows = _doc_table()
    assert set(rows) == set(EXPECTED)
    for name, exp in EXPECTED.items():
        cells = rows[name]
        assert cells[2] == f"{exp['nq']}/{exp['nv']}", name
        assert re.sub(r"\s", "", cells[3]).startswith(exp["loops"]), name
        free = "—" if exp["mob"] is None else str(exp["mob"])
        locked = "—" if exp["idle"] is None else str(exp["idle"])
        assert cells[6] == free, name
        assert cells[7] == locked, name
        assert cells[8].startswith(exp["home"]), name
