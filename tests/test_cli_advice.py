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


def test_a_branch_refusal_names_the_mode_option(capsys):
    """fk has --mode: the advice is the option, which then does what it says."""
    folder = str(ROOT / "tests" / "data" / "robots" / "5bar_linkage")
    argv = ["fk", "--model", folder, "--motors", "40", "45"]
    err = _error(capsys, argv)
    assert "branch" in err and not any(w in err for w in API_WORDS)
    assert "--mode any accepts any closed configuration" in err
    assert "forward_kinematics(..., mode=" not in err
    assert main([*argv, "--mode", "any"]) == 0


def test_a_mode_refusal_names_the_mode_option(capsys):
    """``fk --mode other`` on a single layer: advised --mode any (no Python call, no q0
    advice said as if the command line had a q0), and --mode any closes it."""
    err = _error(capsys, ["fk", "--model", "rsr_single", "--mode", "other"])
    assert "the command line asks for that mode; --mode any accepts the designed one" in err
    assert "forward_kinematics(" not in err and "pass mode=" not in err
    assert "(a q0 in" not in err and "in Python, a q0 in the other mode gives one" in err
    assert main(["fk", "--model", "rsr_single", "--mode", "any"]) == 0


@pytest.mark.parametrize(
    "argv",
    [
        ["workspace", "--model", "rsr_single"],
        ["trajectory", "--model", "rsr_single", "--csv", "{csv}"],
        ["calibrate-plan", "--model", "rsr_single", "--poses", "5"],
        ["export-mjcf", "--model", "rsr_single", "--out", "{out}"],
        ["ik", "--model", "rsr_single", "--frame", "l1_platform", "--position", "0", "0", "0.05"],
    ],
)
def test_degrees_are_advised_only_where_the_command_takes_them(argv, tmp_path, capsys):
    """--home 45 45 45 in a command without --deg (or, for ik, without one that applies
    with --model): the radians to type, never "add --deg"."""
    csv = tmp_path / "t.csv"
    csv.write_text("time,l1_input_1,l1_input_2,l1_input_3\n0,0.7,0.7,0.7\n1,0.8,0.7,0.7\n")
    argv = [a.format(csv=csv, out=tmp_path / "m.xml") for a in argv]
    err = _error(capsys, [*argv, "--home", "45", "45", "45"])
    assert "--home" in err and "45 rad is outside its limits" in err
    assert "add --deg" not in err
    assert "give them in radians (0.785398 0.785398 0.785398 rad)" in err
    try:  # the command has no --deg (a usage error), or refuses it with --model (ik)
        code = main([*argv, "--home", "45", "45", "45", "--deg"])
    except SystemExit as exc:
        code = exc.code
    assert code == 2 and "--deg" in capsys.readouterr().err


def test_degrees_are_advised_where_the_command_takes_them(capsys):
    for argv in (["fk", "--model", "rsr_single"], ["ik", "--height", "0.05"]):
        err = _error(capsys, [*argv, "--home", "45", "45", "45"])
        assert err.endswith("(= 0.785398 0.785398 0.785398 rad): add --deg"), err
        assert main([*argv, "--home", "45", "45", "45", "--deg"]) == 0
        capsys.readouterr()


@pytest.mark.parametrize("command", [["ik", "--height", "0.05"], ["trajectory"], ["workspace"]])
def test_uncoupled_is_refused_without_advising_a_mechanism_the_command_lacks(command, capsys):
    err = _error(capsys, [*command, "--mechanism", "double", "--uncoupled"])
    assert "drop --uncoupled" in err and "double-uncoupled" not in err


@pytest.mark.parametrize(
    "dimensions, said",
    [
        (["0.006", "0.005"], "--link-length 0.005 m is outside (0.006, 10] m (the links are 3 mm"),
        (["0.05", "0.006"], "--link-length 0.006 m is outside (0.006, 10] m"),
        (["0", "0.05"], "--base-radius 0 m is outside (0, 10] m"),
        (["nan", "0.05"], "--base-radius must be a finite number in (0, 10] m, got nan"),
        (["1e-5", "0.05"], "--base-radius 1e-05 m is too small for --link-length 0.05 m"),
    ],
)
def test_dimensions_are_named_as_the_flags(dimensions, said, tmp_path, capsys):
    """The layer's own checks name link_radius, knee_radius, base_radius and home_input,
    which no command has: the command line names --base-radius and --link-length."""
    argv = ["generate", "--out", str(tmp_path)]
    err = _error(capsys, [*argv, "--base-radius", dimensions[0], "--link-length", dimensions[1]])
    assert said in err
    for name in ("link_radius", "knee_radius", "base_radius", "home_input", "link_length"):
        assert name not in err
    assert list(tmp_path.iterdir()) == []


def test_the_smallest_base_radius_advised_is_accepted(tmp_path, capsys):
    err = _error(capsys, ["dof", "--base-radius", "1e-5", "--link-length", "0.05"])
    least = err.rsplit("give at least ", 1)[1].removesuffix(" m")
    assert main(["dof", "--base-radius", least, "--link-length", "0.05", "--json"]) == 0
    capsys.readouterr()


def test_ik_reports_the_tilt_in_the_units_typed(capsys):
    err = _error(capsys, ["ik", "--height", "0.05", "--rx", "400", "--deg"])
    assert "400 deg must be below 180 deg" in err and "rad" not in err
    err = _error(capsys, ["ik", "--height", "0.05", "--rx", "40"])
    assert "40 rad must be below 3.14159 rad" in err and "add --deg" in err
    err = _error(capsys, ["ik", "--height", "0.05", "--rx", "80", "--deg"])  # out of reach
    assert "(--rx --ry 80 0 deg = [1.39626, 0] rad)" in err


def test_trajectory_advice_is_the_command_lines(capsys):
    err = _error(capsys, ["trajectory", "--blend", "100"])
    assert "--blend 100 s is outside [0.001, 5) s" in err and "--reading literal" in err
    assert "None" not in err
    err = _error(capsys, ["trajectory", "--mechanism", "double", "--stop", "0.5", "--dt", "0.02"])
    assert "--dt 0.02 s is outside (0, 0.01) s" in err
    assert "bandwidth" not in err and "baumgarte (" not in err


def test_the_dt_range_is_the_simulators():
    """The --dt range the command line states is the one SimulationSettings takes."""
    from rsrkit.core.dynamics.simulation import SimulationSettings
    from rsrkit.errors import ParameterError

    SimulationSettings(dt=0.0099)
    with pytest.raises(ParameterError):
        SimulationSettings(dt=0.01)


def test_design_help_and_error_agree_on_tilt(capsys):
    from rsrkit.cli import build_parser

    (sub,) = [a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction)]
    (objective,) = [a for a in sub.choices["design"]._actions if "--objective" in a.option_strings]
    assert "tilt@HEIGHT_M [rad] (max)" in objective.help
    assert "; tilt [rad]" not in objective.help
    err = _error(capsys, ["design", "--serial", "--objective", "tilt"])
    assert "--objective 'tilt' needs its height [m]: write tilt@HEIGHT_M" in err
    assert "tilt@0.05" in err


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
