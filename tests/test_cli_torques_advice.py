"""``rsrkit torques`` says inverse dynamics' advice through ``rsrkit.cli.advice``, the one
place that rewrites the API's advice for the command line: the refusal of Cassie's
ill-conditioned loop forces ends with the API's ``check_singularity=False returns them
unchecked``, which no option of the command offers; the command line says it as Python's.
"""

from __future__ import annotations

import argparse
import re

import numpy as np
import pytest

import rsrkit
from rsrkit.cli import build_parser, main
from rsrkit.cli.advice import for_command_line
from rsrkit.core.dynamics.inverse_dynamics import UNCHECKED, closed_loop_motion, inverse_dynamics

from .conftest import ROOT

SAID = "in Python, inverse_dynamics(..., check_singularity=False) returns them unchecked"


def test_the_unchecked_advice_is_said_as_python_s():
    """for_command_line on the API's words: Python's call, for any command (none has an
    option for the check), and said once (the rewritten words are not rewritten again)."""
    message = f"the loop forces of x are ill-conditioned: ...; {UNCHECKED}"
    for args in (argparse.Namespace(command="torques", mode="designed"), argparse.Namespace()):
        said = for_command_line(message, args)
        assert said == f"the loop forces of x are ill-conditioned: ...; {SAID}"
        assert for_command_line(said, args) == said


def test_every_check_singularity_advice_of_inverse_dynamics_is_translated():
    """The advice phrases in inverse dynamics' source are the ones advice.py rewrites: a new
    phrase fails here until the command line says it too."""
    source = (ROOT / "src" / "rsrkit" / "core" / "dynamics" / "inverse_dynamics.py").read_text()
    phrases = set(re.findall(r"check_singularity=False returns[^\"]*", source))
    assert phrases == {UNCHECKED}, phrases
    for phrase in phrases:
        assert for_command_line(phrase, argparse.Namespace()) == SAID


def test_the_command_line_message_is_the_api_s_said_by_advice(capsys):
    """``rsrkit torques --model cassie --idle free``: exit 2, one line on stderr, nothing on
    stdout, and that line is the API's refusal passed through for_command_line alone."""
    cassie = rsrkit.load("cassie")
    zero = np.zeros(len(cassie.actuation.motors))
    home = closed_loop_motion(cassie, cassie.motor_values(cassie.q0), zero, zero)
    with pytest.raises(rsrkit.SingularityError) as caught:
        inverse_dynamics(cassie, home.q, home.v, home.a, idle="free")
    api = str(caught.value)
    assert api.endswith(f"; {UNCHECKED}") and "\n" not in api
    argv = ["torques", "--model", "cassie", "--idle", "free"]
    assert main(argv) == 2
    captured = capsys.readouterr()
    err = captured.err.strip().splitlines()
    assert captured.out == "" and len(err) == 1, captured
    said = for_command_line(api, build_parser().parse_args(argv))
    assert said.endswith(f"; {SAID}")
    assert err[0] == f"rsrkit torques: error: {said}"
