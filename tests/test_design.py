"""Design synthesis: the Jacobian and statics against finite differences and Pinocchio, the
design space's rejections, reachability against the workspace module and Pinocchio, the
tilt scan against a full-circle scan, reproducible fronts serially and on Dask (a worker
killed mid-run included), the exported folder, the command line."""

from __future__ import annotations

import json
import math
import os
import signal

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.errors import ParameterError, SingularityError, UnknownNameError
from rsrkit.rsr import closed_form
from rsrkit.rsr import workspace as ws
from rsrkit.rsr.closed_form_jacobian import (
    GRAVITY,
    holding_torques,
    stack_jacobian,
    task_jacobian,
)
from rsrkit.rsr.design.evaluate import (
    EvaluationSettings,
    evaluate,
    monte_carlo_targets,
    reach,
    tilt_cone,
)
from rsrkit.rsr.design.export import export_design
from rsrkit.rsr.design.objectives import parse_objective
from rsrkit.rsr.design.search import dask_client, pareto_front, search
from rsrkit.rsr.design.space import (
    Candidate,
    DesignSpace,
    Envelope,
    check_candidate,
    home_envelope,
)

PAPER = rsrkit.PAPER
PAPER_DOUBLE = Candidate(PAPER.base_radius, PAPER.link_length, 2)


def _paper_envelope() -> Envelope:
    return Envelope(*home_envelope(PAPER_DOUBLE, PAPER_DOUBLE.parameters()))


def _settings(objectives=("volume", "tilt@0.06"), samples=600, layers=(1, 2), **kw):
    space = DesignSpace((0.02, 0.07), (0.02, 0.07), layers, _paper_envelope())
    specs = tuple(parse_objective(o) for o in objectives)
    return EvaluationSettings(space, specs, samples=samples, **kw)


def _fd(f, beta, h=1e-6):
    """Central differences of f: (n, 3) -> (n, k), column per input."""
    cols = []
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        cols.append((f(beta + e) - f(beta - e)) / (2 * h))
    return np.stack(cols, axis=-1)


# --------------------------------------------------------------------------- Jacobian, statics


@pytest.mark.parametrize("layers", [1, 2, 3])
def test_closed_form_jacobian_is_the_derivative_of_the_closed_form(layers):
    beta = np.random.default_rng(layers).uniform(0.5, 1.2, (40, 3))
    jac = stack_jacobian(beta, PAPER, layers)

    def top(b):
        return closed_form.stack_poses(b, PAPER, layers).top

    linear = _fd(lambda b: top(b).position, beta)
    rates = _fd(lambda b: top(b).rotation.reshape(-1, 9), beta).reshape(-1, 3, 3, 3)
    spin = np.einsum("nijk,nlj->nilk", rates, jac.rotation)  # dR R^T per input
    angular = np.stack([spin[:, 2, 1], spin[:, 0, 2], spin[:, 1, 0]], axis=1)
    np.testing.assert_allclose(jac.linear, linear, atol=1e-9)
    np.testing.assert_allclose(jac.angular, angular, atol=1e-8)

    def task(b):
        t = top(b)
        r = np.array([pin.log3(R) for R in t.rotation])
        return np.column_stack([t.position[:, 2], r[:, :2]])

    # log3 loses digits near a tilt of pi (three layers get there): keep tilts below 3 rad
    fine = np.linalg.norm(task(beta)[:, 1:], axis=1) < 3.0
    assert fine.sum() > 20
    np.testing.assert_allclose(task_jacobian(jac)[fine], _fd(task, beta)[fine], atol=1e-8)


@pytest.mark.parametrize("name, layers", [("rsr_single", 1), ("rsr_double", 2)])
def test_jacobian_and_holding_torques_agree_with_pinocchio(name, layers):
    """tau = T^T J_frame^T w with T the numerical FK's tangent (dq/dbeta) and J_frame the
    top platform's frame Jacobian: a second computation sharing nothing with the closed form."""
    mech = rsrkit.load(name)
    frame = mech.layers[-1].platform_frame
    mass, offset = 0.7, np.array([0.01, -0.004, 0.02])
    for beta in np.random.default_rng(7).uniform(0.55, 1.1, (4, 3)):
        sol = mech.forward_kinematics(beta)
        J = pin.computeFrameJacobian(
            mech.model, mech.model.createData(), sol.q, frame, pin.LOCAL_WORLD_ALIGNED
        )
        twist = J @ sol.tangent  # (6, 3): top centre velocity, angular velocity
        jac = stack_jacobian(beta, PAPER, layers)
        np.testing.assert_allclose(jac.linear[0], twist[:3], atol=1e-8)
        np.testing.assert_allclose(jac.angular[0], twist[3:], atol=1e-8)
        force = np.array([0.0, 0.0, -mass * GRAVITY])
        lever = sol.top.rotation @ offset
        wrench = np.concatenate([force, np.cross(lever, force)])
        np.testing.assert_allclose(
            holding_torques(jac, mass, offset)[0], -(twist.T @ wrench), atol=1e-8
        )


def test_holding_torques_are_the_virtual_work_of_the_payload():
    """tau . dbeta = dU, U = m g z of the payload's centre: finite differences of U."""
    mass, offset = 0.5, np.array([0.012, 0.0, 0.025])
    for layers in (1, 2):
        beta = np.random.default_rng(3).uniform(0.5, 1.2, (30, 3))

        def energy(b, layers=layers):
            t = closed_form.stack_poses(b, PAPER, layers).top
            return (mass * GRAVITY * (t.position[:, 2] + (t.rotation @ offset)[:, 2]))[:, None]

        tau = holding_torques(stack_jacobian(beta, PAPER, layers), mass, offset)
        np.testing.assert_allclose(tau, _fd(energy, beta)[:, 0], atol=1e-8)


# --------------------------------------------------------------------------- the space


def test_candidates_are_rejected_with_the_reason():
    space = _settings().space
    assert check_candidate(space, PAPER_DOUBLE).base_radius == PAPER.base_radius
    cases = [
        (Candidate(0.06, 0.03, 2), "does not fit the envelope"),
        (Candidate(0.02, 0.005, 1), "cannot be built"),  # link thinner than its radius allows
        (Candidate(0.01, 0.008, 1), "home pose is colliding"),  # knee spheres touch
        (Candidate(0.04, 0.03, 3), "space allows"),
    ]
    for candidate, words in cases:
        with pytest.raises(ParameterError, match=words):
            check_candidate(space, candidate)
        e = evaluate(candidate, _settings(), seed=0)
        assert not e.feasible and words in e.reason and e.values == {}


@pytest.mark.parametrize(
    "make, error",
    [
        (lambda: parse_objective("speed"), UnknownNameError),
        (lambda: parse_objective("tilt"), ParameterError),
        (lambda: parse_objective("tilt@-1"), ParameterError),
        (lambda: parse_objective("torque@x"), ParameterError),
        (lambda: DesignSpace((0.05, 0.02), (0.02, 0.07), (1,), _paper_envelope()), ParameterError),
        (lambda: DesignSpace((0.02, 0.05), (0.02, 0.07), (5,), _paper_envelope()), ParameterError),
        (lambda: Envelope(0.05, math.nan), ParameterError),
        (lambda: _settings(objectives=()), ParameterError),
        (lambda: _settings(margin=1.5), ParameterError),
        (lambda: search(_settings(), 1), ParameterError),
    ],
)
def test_bad_input_is_one_rsrkit_error(make, error):
    with pytest.raises(error):
        make()


# --------------------------------------------------------------------------- reachability


@pytest.mark.parametrize("layers", [1, 2])
def test_reach_without_margin_is_the_workspace_modules_reachable_set(layers):
    rng = np.random.default_rng(5)
    top = 2 * layers * PAPER.link_length  # the highest level pose
    targets = np.column_stack(
        [rng.uniform(0.0, top, 4000), rng.uniform(-1.2 * layers, 1.2 * layers, (4000, 2))]
    )
    mine = reach(targets, PAPER, layers, margin=0.0).reached
    inside = np.hypot(targets[:, 1], targets[:, 2]) < math.pi
    theirs = np.zeros(len(targets), dtype=bool)
    theirs[inside] = ws.reachable_targets(targets[inside], PAPER, layers)
    assert theirs.sum() > 50
    np.testing.assert_array_equal(mine, theirs)
    # the margin only removes targets
    assert not np.any(reach(targets, PAPER, layers, margin=0.1).reached & ~theirs)


def test_reached_targets_are_reached_by_pinocchios_fk():
    """The inputs reach() returns put Pinocchio's closure solve on the target."""
    mech = rsrkit.load("rsr_double")
    targets = monte_carlo_targets(_settings(samples=3000), seed=2)
    result = reach(targets, PAPER, 2, margin=0.1)
    goal = targets[result.reached]
    pick = np.random.default_rng(0).choice(len(goal), size=12, replace=False)
    cold = 0
    for k in pick:
        try:  # from home, without the closed-form seed: shares nothing with reach()
            sol = mech.forward_kinematics(result.beta[k], predict=False)
            cold += 1
        except SingularityError:  # the path from home crosses a singularity: seeded solve
            sol = mech.forward_kinematics(result.beta[k])
        assert sol.converged and sol.within_limits and sol.mode == "designed"
        rv = pin.log3(sol.top.rotation)
        assert abs(sol.top.translation[2] - goal[k, 0]) < 1e-9
        assert np.abs(rv[:2] - goal[k, 1:]).max() < 1e-8 and abs(rv[2]) < 1e-8
    assert cold >= len(pick) // 2


def test_tilt_cone_equals_a_full_circle_scan():
    """The scan of axes 30-90 deg (symmetry) with coarse-then-fine steps gives the tilt
    of a fine scan of 36 axes around the whole circle."""
    settings = _settings(objectives=("tilt@0.06",), layers=(1, 2, 3))
    steps = np.arange(0.0, math.pi, settings.tilt_step)
    az = np.radians(np.arange(0, 360, 10))
    theta, alpha = np.repeat(steps, az.size), np.tile(az, steps.size)
    for candidate, height in [(PAPER_DOUBLE, 0.06), (Candidate(0.037, 0.055, 1), 0.06)]:
        params = candidate.parameters()
        task = np.column_stack(
            [np.full(theta.size, height), theta * np.cos(alpha), theta * np.sin(alpha)]
        )
        ok = reach(task, params, candidate.layers, settings.margin).reached
        run = np.argmin(
            np.vstack([ok.reshape(steps.size, -1), np.zeros((1, az.size), bool)]), axis=0
        )
        reference = 0.0 if run.min() == 0 else steps[run.min() - 1]
        assert reference > 0.1
        assert tilt_cone(params, candidate.layers, height, settings) == pytest.approx(
            reference, abs=1e-12
        )


# --------------------------------------------------------------------------- the search


def test_evaluation_is_a_pure_function():
    settings = _settings(objectives=("volume", "dexterity", "torque@0.5", "span", "size"))
    a, b = evaluate(PAPER_DOUBLE, settings, 3), evaluate(PAPER_DOUBLE, settings, 3)
    assert a == b and a.feasible and a.reachable > 0
    other = evaluate(PAPER_DOUBLE, settings, 4)
    assert other.values["volume"] != a.values["volume"]  # the seed draws the targets
    # the volume estimate is within a few standard errors between seeds
    assert abs(other.values["volume"] - a.values["volume"]) < 4 * (
        a.errors["volume"] + other.errors["volume"]
    )


def test_pareto_front_keeps_exactly_the_non_dominated_designs():
    settings = _settings(samples=300)
    result = search(settings, 24, seed=1, population=8, baselines=False)
    assert pareto_front(result.evaluations, settings) == result.front and result.front
    vectors = {tuple(-e.values[k] for k in result.keys) for e in result.evaluations if e.feasible}
    kept = [tuple(-e.values[k] for k in result.keys) for e in result.front]
    assert len(set(kept)) == len(kept)  # equal objectives count once
    for f in vectors:
        dominated = any(all(a <= b for a, b in zip(g, f, strict=True)) and g != f for g in vectors)
        assert dominated == (f not in kept)


@pytest.fixture(scope="module")
def cluster_client():
    with dask_client(workers=2) as client:
        yield client


def _small_search(client=None, on_submit=None):
    return search(
        _settings(objectives=("volume", "dexterity"), samples=300),
        32,
        seed=11,
        population=8,
        client=client,
        baselines=False,
        on_submit=on_submit,
    )


@pytest.fixture(scope="module")
def serial_search():
    return _small_search()


def test_same_seed_same_front_serially_and_on_a_local_cluster(cluster_client, serial_search):
    assert len(cluster_client.scheduler_info()["workers"]) == 2
    clustered = _small_search(cluster_client)
    assert serial_search.front and serial_search.front == clustered.front
    assert serial_search.evaluations == clustered.evaluations
    assert clustered.runner.startswith("tcp://127.0.0.1:")


def test_the_search_completes_when_a_worker_is_killed_mid_run(cluster_client, serial_search):
    before = cluster_client.run(os.getpid)
    killed = []

    def kill_one(futures):
        if len(killed) == 0 and len(futures) >= 4:  # a batch in flight, not the last
            pid = sorted(before.values())[0]
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    clustered = _small_search(cluster_client, on_submit=kill_one)
    assert killed, "a worker was killed while a batch was in flight"
    after = cluster_client.run(os.getpid)
    assert killed[0] not in after.values()
    assert clustered.front == serial_search.front
    assert clustered.evaluations == serial_search.evaluations


# --------------------------------------------------------------------------- export, CLI


def test_an_exported_design_loads_as_a_stack(tmp_path):
    candidate = Candidate(0.05, 0.035, 3)
    folder = export_design(candidate, tmp_path / "chosen")
    assert sorted(p.name for p in folder.iterdir()) == ["robot.urdf", "robot.yaml"]
    mech = rsrkit.load(folder)
    assert mech.design == candidate.design()
    beta = np.array([0.8, 0.9, 1.0])
    sol = mech.forward_kinematics(beta, predict=False)
    expected = closed_form.stack_poses(beta, candidate.parameters(), 3).top
    np.testing.assert_allclose(sol.top.translation, expected.position[0], atol=1e-10)


def test_cli_json_plot_and_export(tmp_path, capsys):
    png, folder = tmp_path / "front.png", tmp_path / "best"
    args = ["design", "--layers", "1..2", "--objective", "volume", "--objective", "tilt@0.06"]
    args += ["--budget", "16", "--samples", "300", "--serial", "--json"]
    assert main([*args, "--plot", str(png), "--export", str(folder)]) == 0
    out = json.loads(capsys.readouterr().out)
    from rsrkit.cli.design import JSON_KEYS

    assert list(out) == list(JSON_KEYS)
    assert out["front"] and [o["key"] for o in out["objectives"]] == ["volume", "tilt@0.06"]
    assert {b["name"] for b in out["baselines"]} >= {"paper single", "paper double"}
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"
    best = max(out["front"], key=lambda e: e["objectives"]["volume"])
    assert rsrkit.load(out["exported"]).design.layer.base_radius == best["base_radius"]
    assert folder.is_dir()


@pytest.mark.parametrize(
    "extra, words",
    [
        (["--objective", "speed"], "unknown objective"),
        (["--layers", "0..9"], "layer counts"),
        (["--envelope", "0.05", "-1"], "envelope height"),
        (["--budget", "1"], "budget"),
        (["--pick", "span"], "--pick"),
    ],
)
def test_cli_errors_are_one_line(extra, words, capsys):
    assert main(["design", "--serial", "--budget", "4", "--samples", "10", *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and words in err and "Traceback" not in err
