"""A CAD-rounded model whose loops close from no start at the default tolerance is loaded
at a tolerance a decade above its residual floor, and says so (issue 22, item 3): here
Menagerie's ToddlerBot, whose over-constrained parallelogram neck closes only to 1.2e-8 m
(MuJoCo's own floor on the same file, tests/test_corpus_mjcf.py). Its answers are
re-checked by MuJoCo's equality residuals on the source file."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.solve.home import CAD_FLOOR
from rsrkit.errors import ConvergenceError

from .reference.closure import load_mjcf_reference, mjcf_residual
from .test_free_base_tangent import _qpos

mujoco = pytest.importorskip("mujoco")

TODDLERBOT = (
    Path(__file__).parent
    / "data"
    / "robots_mjcf"
    / "menagerie_toddlerbot_2xc"
    / "toddlerbot_2xc.xml"
)


@pytest.fixture(scope="module")
def toddlerbot():
    return rsrkit.load(TODDLERBOT)


def test_the_tolerance_is_a_decade_above_the_floor_and_said(toddlerbot):
    choice = toddlerbot.home_choice
    assert toddlerbot.tolerance == pytest.approx(1e-6)
    found = re.search(r"close only to (\S+) m from every start", choice.loosened)
    assert not choice.default and found
    assert "closure tolerance 1e-06 of the size used" in choice.line(toddlerbot.name)
    gap = float(found.group(1))
    assert 1e-8 < gap < 2e-8  # MuJoCo's own floor on the file (tests/test_corpus_mjcf.py)
    floor = gap / toddlerbot.scale
    assert floor < toddlerbot.tolerance <= 100 * floor and floor <= CAD_FLOOR


def test_its_answers_hold_mujocos_equalities_to_that_tolerance(toddlerbot):
    ref = load_mjcf_reference(TODDLERBOT)
    bound = toddlerbot.tolerance * toddlerbot.scale
    home = np.abs(mjcf_residual(ref, _qpos(ref, toddlerbot, toddlerbot.q0))).max()
    assert home < bound
    home = toddlerbot.motor_values(toddlerbot.q0)
    _, hi = toddlerbot.motor_bounds
    motors = home + np.where(home + 0.02 > hi, -0.02, 0.02)  # inward from a limit
    sol = toddlerbot.forward_kinematics(motors)
    assert np.abs(mjcf_residual(ref, _qpos(ref, toddlerbot, sol.q))).max() < bound
    assert np.abs(toddlerbot.motor_values(sol.q) - motors).max() < 1e-12


def test_a_tolerance_asked_for_is_kept_and_the_refusal_says_what_loads_it():
    with pytest.raises(ConvergenceError, match="CAD-rounded models may need 1e-6"):
        rsrkit.load(TODDLERBOT, tolerance=1e-10)


def test_an_open_loop_is_refused_as_no_rounding():
    """Gepetto's kangaroo_like: its loops miss by 8 cm, no tolerance helps."""
    folder = Path(__file__).parent / "data" / "robots" / "kangaroo_like"
    with pytest.raises(ConvergenceError, match="is no rounding: the loop's frames do not meet"):
        rsrkit.load(folder)


def test_the_command_line_says_it_in_one_line(capsys):
    assert main(["dof", "--model", str(TODDLERBOT)]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "(CAD-rounded coordinates)" in err[0]
