"""Every robot-taking command has the same robot options, and each reaches the model.

The commands are read from the parser itself (every subcommand with ``--model``), not
from a hand list; each is run through ``rsrkit.cli.main`` up to the point where its
mechanism is ready (``_robot.apply_settings``), which is then inspected.
"""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from rsrkit.cli import _robot, build_parser, main
from rsrkit.cli.options import ROBOT_FLAGS

from .singular_five_bar import write_five_bar

#: The six options the issue names, and --ignore-limits, as typed.
FLAGS = ("--mode", "--tolerance", "--home", "--platform", "--no-mimic", "--trust-resources")


def _subcommands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(sub.choices)


def _robot_commands() -> dict[str, argparse.ArgumentParser]:
    return {
        name: p
        for name, p in _subcommands().items()
        if any("--model" in a.option_strings for a in p._actions)
    }


def test_every_robot_command_has_every_robot_option():
    commands = _robot_commands()
    # the commands that take a robot today: a parser change that drops one fails here
    assert {"dof", "fk", "ik", "explore", "view", "export-mjcf", "torques"} <= set(commands)
    assert len(commands) >= 11
    for name, parser in commands.items():
        options = {o for a in parser._actions for o in a.option_strings}
        missing = [f for f in (*FLAGS, "--ignore-limits") if f not in options]
        assert not missing, f"rsrkit {name} lacks {missing}"
        dests = {a.dest for a in parser._actions}
        assert set(ROBOT_FLAGS) <= dests


class _Ready(BaseException):
    """Raised where a command's mechanism is ready (a BaseException: main lets it pass)."""


def _stop_once_settled(monkeypatch) -> list:
    """The settled mechanisms of a command, which stops (_Ready) as soon as the robot
    options are applied: the list fills as the command runs."""
    seen = []
    settle = _robot.apply_settings

    def ready(args, mech):
        seen.append(settle(args, mech))
        raise _Ready

    monkeypatch.setattr(_robot, "apply_settings", ready)
    return seen


@pytest.fixture(scope="module")
def five_bar(tmp_path_factory):
    return write_five_bar(tmp_path_factory.mktemp("flags") / "five_bar_flat")


#: File names the output checks accept, where a command writes one.
_OUT = {"export-html": "out.html", "export-mjcf": "out.xml", "plot": "out.png"}
#: What a command asks for before it loads the robot (a target, an input file).
_BEFORE = {
    "ik": ["--frame", "end_l", "--position", "0", "0.2", "0"],
    "trajectory": ["--csv", "{csv}"],
    "calibrate": ["--measurements", "{csv}"],  # read once the robot is ready
    "calibrate-plan": ["--poses", "3"],
}


def _required(parser: argparse.ArgumentParser, command: str, tmp_path) -> list[str]:
    """Values for a command's required arguments (an output path, a first choice)."""
    values = []
    for action in parser._actions:
        if action.dest == "help" or (action.option_strings and not action.required):
            continue
        out = tmp_path / _OUT.get(command, "out")
        value = next(iter(action.choices)) if action.choices else out
        values += [*action.option_strings[:1], str(value)]
    return values


@pytest.mark.parametrize("command", sorted(_robot_commands()))
def test_each_option_reaches_the_model(command, five_bar, tmp_path, monkeypatch):
    seen = _stop_once_settled(monkeypatch)
    parser = _robot_commands()[command]
    csv = tmp_path / "motors.csv"
    csv.write_text("t,mot_l,mot_r\n0,0.8,-0.7\n1,0.81,-0.7\n")
    argv = [
        command,
        *(a.format(csv=csv) for a in _BEFORE.get(command, [])),
        *_required(parser, command, tmp_path),
        *("--model", str(five_bar), "--tolerance", "1e-9", "--platform", "end_l"),
        *("--home", "0.8", "-0.7", "--mode", "any", "--no-mimic", "--trust-resources"),
        "--ignore-limits",
    ]
    with pytest.raises(_Ready):
        main(argv)
    (mech,) = seen
    assert mech.tolerance == 1e-9
    assert mech.end_effectors == ("end_l",)
    np.testing.assert_allclose(mech.motor_values(mech.q0), [0.8, -0.7], atol=1e-12)
    assert mech.designed_mode == "any"
    assert mech.resources.trust and not mech.respect_limits


def test_no_mimic_reaches_dof(five_bar, tmp_path, capsys):
    """dof counts the URDF's coupling, and none with --no-mimic (a mimic tag on a joint
    that is no motor: a toe following its knee)."""
    folder = write_five_bar(tmp_path / "toe")
    toe = (
        '<link name="toe"/><joint name="toe_l" type="revolute"><parent link="shin_l"/>'
        '<child link="toe"/><axis xyz="0 0 1"/><mimic joint="knee_l"/>'
        '<limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint></robot>'
    )
    urdf = (folder / "robot.urdf").read_text().replace("</robot>", toe)
    (folder / "robot.urdf").write_text(urdf)
    counts = []
    for extra in ([], ["--no-mimic"]):
        assert main(["dof", "--model", str(folder), "--json", *extra]) == 0
        counts.append(json.loads(capsys.readouterr().out)["couplings"])
    assert counts == [1, 0]


def test_robot_options_of_a_model_only_are_refused_without_one(capsys):
    for flag in ("--no-mimic", "--trust-resources", "--ignore-limits"):
        assert main(["dof", flag]) == 2
        err = capsys.readouterr().err
        assert f"{flag} goes with --model FOLDER" in err and err.count("\n") == 1


def test_mode_is_checked_and_reaches_a_3rsr_stack(capsys):
    assert main(["dof", "--mode", "sideways"]) == 2
    err = capsys.readouterr().err
    assert "--mode 'sideways' is not an assembly mode" in err and err.count("\n") == 1


@pytest.mark.parametrize("command", [["dof"], ["fk", "--beta", "1", "1", "1"], ["view"]])
def test_home_platform_and_mode_reach_a_3rsr_stack(command, monkeypatch):
    seen = _stop_once_settled(monkeypatch)
    home = ["--home", "1.2", "1.25", "1.3", "--platform", "l1_platform", "--mode", "any"]
    with pytest.raises(_Ready):
        main([*command, *home])
    (mech,) = seen
    np.testing.assert_allclose(mech.motor_values(mech.q0), [1.2, 1.25, 1.3], atol=1e-12)
    assert mech.loop_residual(mech.q0) < 1e-12
    assert mech.end_effectors == ("l1_platform",) and mech.designed_mode == "any"
