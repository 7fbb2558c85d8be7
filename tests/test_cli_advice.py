"""A refusal on the command line advises only what the command line (or Python) offers:
the API's ``pass mode='any'``, ``check_singularity=False`` and ``respect_limits=False``
are said as the option that does it, or as open in Python."""

from __future__ import annotations

import argparse

import pytest

from rsrkit.cli import main
from rsrkit.cli.advice import for_command_line

from .conftest import ROOT

API_WORDS = ("pass mode=", "load with respect_limits", "; check_singularity=False")


def _error(capsys, argv: list[str]) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "Traceback" not in err
    return err


def test_a_branch_refusal_names_python_for_the_mode(capsys):
    folder = str(ROOT / "tests" / "data" / "robots" / "5bar_linkage")
    err = _error(capsys, ["fk", "--model", folder, "--motors", "40", "45"])
    assert "branch" in err and not any(w in err for w in API_WORDS)
    assert "in Python, forward_kinematics(..., mode='any')" in err


def test_a_singular_refusal_names_python_for_the_check(capsys):
    err = _error(capsys, ["fk", "--mechanism", "double", "--beta", "0", "0", "0"])
    assert "singular" in err and not any(w in err for w in API_WORDS)
    assert "in Python, forward_kinematics(..., check_singularity=False)" in err


@pytest.mark.parametrize(
    "model, said",
    [("some/folder", "add --ignore-limits"), (None, "in Python, rsrkit.load(..., respect")],
)
def test_the_limits_advice_is_the_option_where_the_command_has_it(model, said):
    message = (
        "x is outside (tolerance 1e-10; load with respect_limits=False to lift the URDF limits)"
    )
    args = argparse.Namespace(model=model, ignore_limits=False)
    assert said in for_command_line(message, args)
    assert (
        "respect_limits=False to lift"
        not in for_command_line(message, args).split("rsrkit.load")[0]
    )
    # a command without --ignore-limits never advises it
    assert "--ignore-limits" not in for_command_line(message, argparse.Namespace())


def test_every_api_advice_of_the_solvers_is_translated():
    """The advice phrases in the solvers' sources are the ones the table rewrites: a new
    phrase fails here until the command line says it too."""
    import re

    sources = "".join(
        (ROOT / "src" / "rsrkit" / "core" / p).read_text()
        for p in ("solve/forward.py", "solve/inverse.py", "mechanism.py")
    )
    joined = re.sub(r'"\s*\n\s*f?"', "", sources)  # implicit string concatenation
    phrases = set(
        re.findall(r"pass mode='any' [^\"]*|check_singularity=False returns[^\"]*", joined)
    )
    assert len(phrases) >= 3, (
        f"the solvers' advice moved: update this test and rsrkit.cli.advice ({phrases})"
    )
    for phrase in phrases:
        said = for_command_line(phrase.replace("{worst.mode}", "mirror"), argparse.Namespace())
        assert "in Python" in said, phrase
