"""rsrkit on the corpus robots added for issue 22 (Minitaur, the Menagerie MJCF files).

Each one either loads and rsrkit's own mobility analysis gives the hand count of
docs/robot_corpus.md (confirmed there by the independent references), or its load is
refused by a named rsrkit error in one line that names the file: never another exception,
never a wrong mobility. Which ones are refused today, and why, is the end-to-end table of
docs/robot_corpus.md (benchmarks/corpus_end_to_end.py); this test does not pin that list,
so that a fix to a refusal class needs no edit here.
"""

from __future__ import annotations

import pytest

import rsrkit
from rsrkit.core.analysis.mobility import mobility
from rsrkit.errors import RsrkitError

from .robot_corpus import FULL_ONLY, MJCF_ROBOTS, model_path
from .test_corpus_mjcf import EXPECTED as MJCF_EXPECTED
from .test_corpus_reference import EXPECTED as URDF_EXPECTED

#: Loaded by rsrkit today, with the mobility it must report (a regression guard).
LOADS_TODAY = (
    "pybullet_minitaur",
    "menagerie_agility_cassie",
    "menagerie_agilex_piper",
    "menagerie_pal_talos",
)


def _hand_count(name: str) -> int:
    exp = URDF_EXPECTED.get(name) or MJCF_EXPECTED[name]
    return exp["mob"]


@pytest.mark.parametrize("name", [*FULL_ONLY, *MJCF_ROBOTS])
def test_new_corpus_robot_loads_right_or_refuses_in_one_line(name):
    path = model_path(name)
    try:
        mech = rsrkit.load(path)
    except RsrkitError as exc:
        assert name not in LOADS_TODAY, f"{name} no longer loads: {exc}"
        text = str(exc)
        assert "\n" not in text.strip(), text
        assert path.name in text, text
        return
    assert mobility(mech).mobility == _hand_count(name)
