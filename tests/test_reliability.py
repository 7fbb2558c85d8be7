"""Never a silent wrong answer: seeded sweeps against references that share no code with
rsrkit's solvers, and the reproducers of the defects that hostile testing found.

Reference for the 3-RSR stacks: tests/rsr_reference.py (the mirror configuration from
tests/mirror_geometry.py, its regularity by finite differences); for the public corpus:
tests/reference/ (loop residuals from Pinocchio frame placements, scipy least squares).
Every answer rsrkit returns is compared with them; a named error is a refusal, counted,
and refusals of regular inputs must stay rare. RSRKIT_SWEEP_SAMPLES scales the sweeps
(``benchmarks/reliability.py`` runs them at full size).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main

from . import rsr_reference as rr
from .reference import close_loops, load_reference, loop_residual, motor_values
from .robot_corpus import CORPUS_OPTIONS, CORPUS_REFUSED

SAMPLES = int(os.environ.get("RSRKIT_SWEEP_SAMPLES", "30"))
CORPUS = Path(__file__).resolve().parent / "data" / "robots"


# -- the reproducers of the reliability issue ------------------------------------------------
def _reference_top(mech, motors):
    p = mech.design.layer
    ref = rr.reference(
        mech.model,
        rr.loops_of(mech),
        p.base_radius,
        p.link_length,
        np.asarray(motors),
        mech.design.layers,
        mech.design.coupled,
        mech.scale,
    )
    return ref


@pytest.mark.parametrize(
    "case",
    [
        ("rsr_single", None, [0.14581113133268647, 2.774786764001944, 3.0291032233824073]),
        ("rsr_single", None, [0.28058137244394715, 2.6025229714163136, 2.4612583281598606]),
        ("eq9_double", None, [0.4044598249906142, 1.0143430597395557, 0.23891763521930776]),
        ("eq9_double", None, [0.548142, 0.330786, 0.522317]),
        ("rsr_double", None, [0.6814305892548457, 0.4608791089442761, 0.7778802711651162]),
    ],
)
def test_the_reported_fk_inputs_get_the_designed_answer_or_a_named_error(case):
    name, _, beta = case
    mech = rsrkit.build(rsrkit.PAPER_EQ9, layers=2) if name == "eq9_double" else rsrkit.load(name)
    ref = _reference_top(mech, beta)
    try:
        sol = mech.forward_kinematics(beta)
    except rsrkit.RsrkitError:
        assert ref.rcond < rr.REGULAR_RCOND, "a regular input was refused"
        return
    assert sol.converged and sol.mode == "designed"
    np.testing.assert_array_equal(sol.motors, beta)
    assert rr.pose_error(sol.top, ref.top, mech.scale) < 1e-8


def _cli_json(capsys, args):
    code = main(args)
    out = capsys.readouterr()
    return code, (json.loads(out.out) if code == 0 else None), out.err


def test_the_reported_cli_cases_never_exit_0_with_a_wrong_or_unconverged_answer(capsys):
    eq9 = rsrkit.build(rsrkit.PAPER_EQ9, layers=2)
    beta = [0.4044598249906142, 1.0143430597395557, 0.23891763521930776]
    code, out, err = _cli_json(
        capsys,
        [
            "fk",
            "--preset",
            "paper_eq9",
            "--mechanism",
            "double",
            "--beta",
            *map(str, beta),
            "--json",
        ],
    )
    if code == 0:
        assert out["converged"] and out["mode"] == "designed"
        top = np.array(out["platforms"][-1]["position"])
        ref = _reference_top(eq9, beta)
        assert np.linalg.norm(top - ref.top.translation) < 1e-9
    else:
        assert code == 2 and err.count("\n") == 1
    beta = [0.6814305892548457, 0.4608791089442761, 0.7778802711651162]
    code, out, err = _cli_json(
        capsys, ["fk", "--mechanism", "double", "--beta", *map(str, beta), "--json"]
    )
    assert code != 0 or out["converged"]


def test_the_reported_ik_target_is_met_or_refused(capsys):
    """paper_eq9 double at a target whose former answer's FK put the platform 0.23 m off."""
    args = [
        "ik",
        "--preset",
        "paper_eq9",
        "--mechanism",
        "double",
        "--height",
        "0.06779590570032015",
        "--rx=-2.072012244398771",
        "--ry=-1.19125493116111",
        "--json",
    ]
    code, out, err = _cli_json(capsys, args)
    if code == 0:
        eq9 = rsrkit.build(rsrkit.PAPER_EQ9, layers=2)
        ref = _reference_top(eq9, out["beta"])
        r = pin.log3(ref.top.rotation)
        assert abs(ref.top.translation[2] - 0.06779590570032015) < 1e-9
        assert abs(r[0] + 2.072012244398771) < 1e-9 and abs(r[1] + 1.19125493116111) < 1e-9
    else:
        assert code == 2 and "error" in err


def test_ik_reaches_regular_targets_below_the_base_and_near_the_axis():
    double = rsrkit.load("rsr_double")
    ik = double.height_tilt_ik(0.0026015437366343278, 0.0154757978874733, 3.0295704773181136)
    ref = _reference_top(double, ik.beta)
    r = pin.log3(ref.top.rotation)
    assert abs(ref.top.translation[2] - 0.0026015437366343278) < 1e-9
    assert abs(r[0] - 0.0154757978874733) < 1e-9 and abs(r[1] - 3.0295704773181136) < 1e-9
    # a double tilted far enough reaches below the base plane
    beta = np.array([1.2631857959498125, 0.0028896027135477758, 1.320048647343984])  # inward
    eq9 = rsrkit.build(rsrkit.PAPER_EQ9, layers=2)
    target = _reference_top(eq9, beta).top
    assert target.translation[2] < -0.03
    r = pin.log3(target.rotation)
    z = float(target.translation[2])
    ik = eq9.height_tilt_ik(z, float(r[0]), float(r[1]), branch="inward")
    assert rr.pose_error(_reference_top(eq9, ik.beta).top, target, eq9.scale) < 1e-8


def test_a_continuation_that_runs_out_of_halvings_raises_instead_of_returning_its_last_step():
    """FK's internals must never label an intermediate solve with the requested motors:
    with the continuation starved of halvings, an input it cannot reach raises."""
    from rsrkit.core.solve import forward

    mech = rsrkit.build(rsrkit.PAPER_EQ9, layers=2)
    beta = [0.4044598249906142, 1.0143430597395557, 0.23891763521930776]
    saved = forward.MAX_HALVINGS
    forward.MAX_HALVINGS = 0
    try:
        try:
            sol = mech.forward_kinematics(beta, predict=False)
        except rsrkit.RsrkitError:
            return
        np.testing.assert_array_equal(sol.motors, beta)
        assert rr.pose_error(sol.top, _reference_top(mech, beta).top, mech.scale) < 1e-8
    finally:
        forward.MAX_HALVINGS = saved


# -- seeded sweeps: the 3-RSR family ------------------------------------------------------------
_CASES = rr.mechanism_cases()


@pytest.fixture(scope="module")
def stacks():
    return {label: rsrkit.build(p, layers=n, coupled=c) for label, p, n, c in _CASES}


@pytest.mark.parametrize("label,params,layers,coupled", _CASES, ids=[c[0] for c in _CASES])
def test_fk_sweep_has_no_wrong_answer(stacks, label, params, layers, coupled):
    mech = stacks[label]
    for tally in (
        rr.sweep_fk(mech, params, layers, coupled, SAMPLES, seed=1),
        rr.sweep_fk(mech, params, layers, coupled, SAMPLES, seed=2, predict=False),
        rr.sweep_fk(mech, params, layers, coupled, SAMPLES, seed=3, warm_jump=0.5),
    ):
        assert not tally.wrong, f"{label}: {tally}; first wrong: {tally.wrong[0]}"
        assert tally.refusal_rate() <= 0.01, f"{label}: {tally}: {tally.refused_regular[:1]}"


@pytest.mark.parametrize(
    "label,params,layers,coupled",
    [c for c in _CASES if c[3]],
    ids=[c[0] for c in _CASES if c[3]],
)
def test_ik_sweep_has_no_wrong_answer(stacks, label, params, layers, coupled):
    tally = rr.sweep_ik(stacks[label], params, layers, 2 * SAMPLES, seed=4)
    assert tally.total > 0
    assert not tally.wrong, f"{label}: {tally}; first wrong: {tally.wrong[0]}"
    assert tally.refusal_rate() <= 0.01, f"{label}: {tally}: {tally.refused_regular[:1]}"


# -- seeded sweeps: robots rsrkit did not write --------------------------------------------------
def _corpus():
    return sorted(p.name for p in CORPUS.iterdir() if (p / "robot.yaml").is_file())


@pytest.fixture(scope="module")
def corpus_mechs():
    out = {}
    for name in _corpus():
        if name in CORPUS_REFUSED:
            continue
        out[name] = rsrkit.load(CORPUS / name, **CORPUS_OPTIONS.get(name, {}))
    return out


@pytest.mark.parametrize("name", sorted(CORPUS_REFUSED))
def test_corpus_models_that_cannot_load_say_why(name):
    error, text = CORPUS_REFUSED[name]
    with pytest.raises(error, match=text):
        rsrkit.load(CORPUS / name)


def _same_coordinates(ref, mech) -> bool:
    return ref.model.nq == mech.nq and [j.shortname() for j in ref.model.joints] == [
        j.shortname() for j in mech.model.joints
    ]


def test_corpus_fk_near_home_has_no_wrong_answer(corpus_mechs):
    """Random motor offsets within +-0.05 rad (or sizes) of home; every answer re-checked by
    the reference: loops closed from Pinocchio's frame placements, motors as requested; every
    "did not converge" re-checked too: the reference cannot close the loops there either."""
    rng = np.random.default_rng(20261216)
    answered = asked = 0
    refused_reachable: list[tuple[str, float]] = []
    for name, mech in corpus_mechs.items():
        ref = load_reference(CORPUS / name)
        assert _same_coordinates(ref, mech), name
        home = mech.motor_values(mech.q0)
        lo, hi, limited = mech.motor_limits
        for _ in range(max(5, SAMPLES // 3)):
            motors = home + rng.uniform(-0.05, 0.05, home.size) * mech.motor_units
            motors = np.where(limited & mech.respect_limits, np.clip(motors, lo, hi), motors)
            asked += 1
            try:
                sol = mech.forward_kinematics(motors)
            except rsrkit.ConvergenceError:
                # a refusal must be honest: the reference's least squares (8 restarts) finds
                # no closure inside the joint limits at these motors either
                ref_close = close_loops(ref, motors, q0=mech.q0, tol=1e-9 * mech.scale)
                reachable = ref_close.success and (
                    mech.within_limits(ref_close.q) or not mech.respect_limits
                )
                if reachable:
                    refused_reachable.append((name, ref_close.residual))
                continue
            except rsrkit.RsrkitError:
                continue
            answered += 1
            gap = np.abs(loop_residual(ref, sol.q)).max()
            assert gap <= 1e-8 * mech.scale * max(1.0, mech.tolerance / 1e-11), (name, gap)
            np.testing.assert_allclose(motor_values(ref, sol.q), motors, atol=1e-10)
            assert mech.within_limits(sol.q) or not mech.respect_limits
    assert answered >= 0.95 * asked, f"answered {answered} of {asked}"
    assert len(refused_reachable) <= 0.01 * asked, refused_reachable


def test_corpus_ik_round_trips_on_an_end_effector(corpus_mechs):
    """FK at random motors gives an end-effector position; IK to it from home reaches it
    (re-checked on Pinocchio's frame placement and the reference's loop residual)."""
    rng = np.random.default_rng(7)
    for name, mech in corpus_mechs.items():
        ref = load_reference(CORPUS / name)
        frame = mech.end_effectors[-1]
        if not ref.model.existFrame(frame):  # a universal joint's frames: named A/B vs axes
            continue
        home = mech.motor_values(mech.q0)
        lo, hi, limited = mech.motor_limits
        motors = home + rng.uniform(-0.03, 0.03, home.size) * mech.motor_units
        motors = np.where(limited & mech.respect_limits, np.clip(motors, lo, hi), motors)
        try:
            goal = mech.forward_kinematics(motors).frames[frame].translation
        except rsrkit.RsrkitError:
            continue
        try:
            ik = mech.inverse_kinematics({frame: goal})
        except rsrkit.RsrkitError as exc:
            pytest.fail(f"{name}: IK to a reachable position of {frame} refused: {exc}")
        data = ref.model.createData()
        pin.framesForwardKinematics(ref.model, data, ik.q)
        reached = data.oMf[ref.model.getFrameId(frame)].translation
        assert np.linalg.norm(reached - goal) <= 1e-8 * mech.scale, name
        assert np.abs(loop_residual(ref, ik.q)).max() <= 1e-8 * mech.scale * max(
            1.0, mech.tolerance / 1e-11
        ), name
