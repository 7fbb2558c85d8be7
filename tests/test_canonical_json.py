"""The JSON the command line prints (``--json``) holds its numbers in the canonical form of
rsrkit._canonical (every float to 12 significant digits of itself), so the same command
prints the same bytes on every CPU: tested by moving every number a command computed by
one ulp, and by comparing what real commands print with the canonical form of the
Python API's own values."""

from __future__ import annotations

import contextlib
import io
import json
import math
import re
from decimal import Decimal
from unittest import mock

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rsrkit
import rsrkit.cli.dof as dof_cli
import rsrkit.cli.fk as fk_cli
import rsrkit.cli.ik as ik_cli
import rsrkit.cli.torques as torques_cli
from rsrkit._canonical import SIGNIFICANT_DIGITS, canonical_json, canonical_number
from rsrkit.cli import main
from rsrkit.core.analysis.mobility import mobility
from rsrkit.core.dynamics.inverse_dynamics import closed_loop_motion, inverse_dynamics

from .simd_off import run_simd_off, simd_features

FK = ("fk", "--mechanism", "double", "--beta", "40", "45", "50", "--deg", "--json")
IK = ("ik", "--mechanism", "double", "--height", "0.1", "--rx", "10", "--ry", "5", "--deg")
TORQUES = ("torques", "--mechanism", "double", "--motors", "40", "45", "50", "--deg", "--json")
DOF = ("dof", "--mechanism", "double", "--beta", "40", "50", "45", "--deg", "--json")
COMMANDS = {
    "fk": (fk_cli, FK),
    "ik": (ik_cli, (*IK, "--json")),
    "torques": (torques_cli, TORQUES),
    "dof": (dof_cli, DOF),
}


def _computed(module, argv) -> object:
    """The JSON value a command hands to canonical_json: the API's numbers, unrounded."""
    seen = []

    def record(value, **options):
        seen.append(value)
        return canonical_json(value, **options)

    with mock.patch.object(module, "canonical_json", record):
        assert main(list(argv)) == 0
    (value,) = seen
    return value


def _floats(value) -> list[float]:
    if isinstance(value, float):
        return [value]
    if isinstance(value, dict):
        return [f for v in value.values() for f in _floats(v)]
    if isinstance(value, (list, tuple)):
        return [f for v in value for f in _floats(v)]
    return []


def _moved(value, direction: float):
    """``value`` with every finite nonzero float one ulp toward ``direction``. An exact
    zero (a velocity of 0.0) stays: one ulp from it is 5e-324, a value at the level of
    rounding noise, which 12 digits of itself do not make portable (the documented limit)."""
    if isinstance(value, float):
        if value == 0.0 or not math.isfinite(value):
            return value
        return float(np.nextafter(value, direction))
    if isinstance(value, dict):
        return {k: _moved(v, direction) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_moved(v, direction) for v in value]
    return value


def _canonical(value):
    """What the command line should print for an API value, parsed back."""
    return json.loads(canonical_json(value))


def _significant_digits(text: str) -> int:
    return len(Decimal(text).normalize().as_tuple().digits)


_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def _printed_numbers(text: str) -> list[str]:
    """The float tokens of a JSON text (integers are exact and left aside)."""
    strings = re.sub(r'"(?:[^"\\]|\\.)*"', '""', text)
    return [t for t in _NUMBER.findall(strings) if any(c in t for c in ".eE")]


# ------------------------------------------------------------------------------------------
# the form


def test_each_number_keeps_12_digits_of_itself():
    """Not of its array: a rotation entry of -5.4e-12 next to 1.0 keeps its digits."""
    value = {"rotation": [[1.0, -5.4123456789012345e-12], [-0.0, 0.7853981633974483]]}
    assert canonical_json(value) == (
        '{"rotation": [[1.0, -5.4123456789e-12], [0.0, 0.785398163397]]}'
    )
    assert canonical_json([0.09999999999999999, 1e22, 123456789012345.67]) == (
        "[0.1, 1e+22, 123456789012000.0]"
    )


def test_integers_booleans_strings_and_null_are_written_as_given():
    value = {"n": 12, "ok": True, "mode": "designed", "point": None, "big": 2**70, "1.5": "x"}
    assert canonical_json(value) == json.dumps(value)
    assert canonical_json(value, indent=2) == json.dumps(value, indent=2)


def test_nan_and_infinity_are_left_to_json():
    """json's own handling: NaN and Infinity, or its ValueError with allow_nan=False."""
    assert canonical_json([math.nan, -math.inf, 1.0]) == "[NaN, -Infinity, 1.0]"
    with pytest.raises(ValueError):
        canonical_json([math.nan], allow_nan=False)


@settings(max_examples=400, deadline=None)
@given(st.floats(allow_nan=False, allow_infinity=False))
def test_the_text_reads_back_within_5e_12_of_the_value(x):
    (text,) = _printed_numbers(canonical_json([x])) or ["0"]
    back = float(text)
    assert back == canonical_number(x)  # the text is the rounded value, exactly
    assert abs(back - x) <= 5e-12 * abs(x) * (1 + 1e-6) or abs(x) < 1e-300
    assert not text.startswith("-0.0") or back != 0.0
    assert _significant_digits(text) <= SIGNIFICANT_DIGITS
    assert canonical_number(back) == back  # rounding twice changes nothing


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_one_ulp_on_every_number_of_a_command_leaves_its_text(name):
    module, argv = COMMANDS[name]
    value = _computed(module, argv)
    reference = canonical_json(value)
    assert len(_floats(value)) >= 10
    for direction in (math.inf, -math.inf):
        moved = _moved(value, direction)
        assert json.dumps(moved) != json.dumps(value)  # the move reaches the numbers
        assert canonical_json(moved) == reference, direction


# ------------------------------------------------------------------------------------------
# what the commands print


def _printed(capsys, argv) -> tuple[dict, str]:
    assert main(list(argv)) == 0
    text = capsys.readouterr().out
    for token in _printed_numbers(text):  # every printed float is its own canonical form
        assert repr(canonical_number(float(token))) == token, token
        assert _significant_digits(token) <= SIGNIFICANT_DIGITS, token
    return json.loads(text), text


def test_fk_prints_the_canonical_form_of_the_api_values(capsys):
    out, _ = _printed(capsys, FK)
    sol = rsrkit.load("rsr_double").forward_kinematics([math.radians(v) for v in (40, 45, 50)])
    assert out["beta"] == _canonical(list(sol.beta))
    assert out["residual"] == _canonical(sol.residual)
    for printed, pose in zip(out["platforms"], sol.platforms, strict=True):
        assert printed["position"] == _canonical(pose.translation.tolist())
        assert printed["rotation"] == _canonical(pose.rotation.tolist())


def test_torques_prints_the_canonical_form_of_the_api_values(capsys):
    out, _ = _printed(capsys, TORQUES)
    mech = rsrkit.load("rsr_double")
    motors = np.radians([40.0, 45.0, 50.0])
    state = closed_loop_motion(mech, motors, np.zeros(3), np.zeros(3))
    forces = inverse_dynamics(mech, state.q, state.v, state.a, idle="fixed")
    (pose,) = out["poses"]
    assert pose["motors"] == _canonical(motors.tolist())
    assert pose["torque"] == _canonical(forces.torque.tolist())
    assert pose["loop_forces"] == _canonical(
        {c.name: v.tolist() for c, v in zip(mech.closures, forces.loop_forces, strict=True)}
    )
    assert out["gravity"] == _canonical(mech.model.gravity.linear.tolist())


def test_dof_prints_the_canonical_form_of_the_api_values(capsys):
    out, text = _printed(capsys, DOF)
    mech = rsrkit.load("rsr_double")
    motors = mech.inputs([math.radians(v) for v in (40, 50, 45)])
    q = mech.forward_kinematics(motors, check_singularity=False).q
    expected = mobility(mech, q).as_dict()
    assert out == _canonical(expected)
    assert text == canonical_json(expected, indent=2) + "\n"


def test_numpys_simd_paths_off_print_the_same_bytes(capsys):
    """The way it fails: the same commands with NumPy's SIMD targets and glibc's FMA/AVX2
    libm variants off (as tests/test_canonical_numbers.py does for the generator)."""
    if not simd_features():  # before the commands run here
        pytest.skip("this CPU runs NumPy's baseline code only: there is no other path to force")
    expected = {}
    for name, (_, argv) in sorted(COMMANDS.items()):
        assert main(list(argv)) == 0
        expected[name] = capsys.readouterr().out
    code = (
        "import json\n"
        "from tests.test_canonical_json import COMMANDS, _command_output\n"
        "print(json.dumps({n: _command_output(a) for n, (_, a) in COMMANDS.items()}))\n"
    )
    result = run_simd_off(code)
    printed = json.loads(result.stdout.splitlines()[-1])
    for name in sorted(COMMANDS):
        assert printed[name] == expected[name], name


def _command_output(argv) -> str:
    """What a command prints (for the subprocess of the test above)."""
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        assert main(list(argv)) == 0
    return buffer.getvalue()
