"""Design synthesis: the Jacobian and statics against finite differences and Pinocchio, the
design space's rejections, reachability against the workspace module and Pinocchio, the
tilt scan against a full-circle scan, reproducible fronts serially and on Dask (a worker
killed mid-run included), no feasible baseline beating the front (every objective, small
and large budgets), the exported folder, the command line and its limits."""

from __future__ import annotations

import json
import math
import os
import re
import signal
import time

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit._atomic import OutputError
from rsrkit._canonical import canonical_json
from rsrkit.cli import main
from rsrkit.core.dynamics.inverse_dynamics import Payload, gravity_compensation
from rsrkit.errors import ParameterError, RsrkitError, SingularityError, UnknownNameError
from rsrkit.rsr import closed_form
from rsrkit.rsr import workspace as ws
from rsrkit.rsr.closed_form_jacobian import (
    GRAVITY,
    holding_torques,
    stack_jacobian,
    task_jacobian,
)
from rsrkit.rsr.design import search as search_module
from rsrkit.rsr.design.evaluate import (
    EvaluationSettings,
    evaluate,
    monte_carlo_targets,
    reach,
    tilt_cone,
)
from rsrkit.rsr.design.export import export_design
from rsrkit.rsr.design.objectives import OBJECTIVES, parse_objective
from rsrkit.rsr.design.search import dask_client, pareto_front, search
from rsrkit.rsr.design.space import (
    Candidate,
    DesignSpace,
    Envelope,
    check_candidate,
    home_envelope,
)

PAPER, PAPER_EQ9 = rsrkit.PAPER, rsrkit.PAPER_EQ9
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


@pytest.mark.parametrize("name, layers", [("rsr_single", 1), ("rsr_double", 2)])
def test_holding_torques_are_rsrkit_torques_of_the_payload(name, layers):
    """The design's torque objective holds the payload against the gravity of the model
    (``rsrkit torques``: Pinocchio's rnea with ``model.gravity``): gravity compensation
    with the payload minus without it. Standard gravity (9.80665) was 0.034 % off."""
    mech = rsrkit.load(name)
    frame = mech.model.frames[mech.layers[-1].platform_frame].name
    mass, offset = 0.1, (0.01, 0.0, 0.02)
    payload = Payload(frame, mass, offset)
    for beta in np.random.default_rng(11).uniform(0.55, 1.1, (3, 3)):
        q = mech.forward_kinematics(beta).q
        loaded = gravity_compensation(mech, q, payloads=[payload]).torque
        empty = gravity_compensation(mech, q).torque
        ours = holding_torques(stack_jacobian(beta, PAPER, layers), mass, np.array(offset))[0]
        np.testing.assert_allclose(ours, loaded - empty, rtol=1e-9, atol=1e-12)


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
    wide = DesignSpace((0.005, 0.07), (0.005, 0.07), (1, 2), _paper_envelope())
    settings = EvaluationSettings(wide, (parse_objective("volume"),), samples=600)
    assert check_candidate(wide, PAPER_DOUBLE).base_radius == PAPER.base_radius
    cases = [
        (Candidate(0.06, 0.03, 2), "does not fit the envelope"),
        (Candidate(0.02, 0.005, 1), "cannot be built"),  # link thinner than its radius allows
        (Candidate(0.01, 0.008, 1), "home pose is colliding"),  # knee spheres touch
        (Candidate(0.04, 0.03, 3), "space allows [1, 2]"),
        (Candidate(0.04, 0.08, 1), "l = 0.08 m is not in [0.005, 0.07] m"),
        (Candidate(0.004, 0.03, 1), "R = 0.004 m is not in [0.005, 0.07] m"),
    ]
    for candidate, words in cases:
        with pytest.raises(ParameterError, match=re.escape(words)):
            check_candidate(wide, candidate)
        e = evaluate(candidate, settings, seed=0)
        assert not e.feasible and words in e.reason and e.values == {}


def test_encode_is_the_inverse_of_decode_on_the_grid():
    space = _settings(layers=(1, 2, 4)).space
    rng = np.random.default_rng(4)
    for x in rng.uniform(0.0, 1.0, (50, 3)):
        c = space.decode(x)
        assert space.decode(space.encode(c)) == c
    assert space.decode(space.encode(PAPER_DOUBLE)) == PAPER_DOUBLE
    with pytest.raises(ParameterError, match="space allows"):
        space.encode(Candidate(0.04, 0.03, 3))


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
    assert serial_search.baselines == clustered.baselines
    assert any(e.feasible for _, e in clustered.baselines)  # the baselines seeded both runs
    assert clustered.runner.startswith("tcp://127.0.0.1:")


#: Generous limit [s] on waiting for a worker's signal; a hang fails, a slow machine does not.
_PATIENCE = 300.0


def test_the_search_completes_when_a_worker_is_killed_mid_run(
    cluster_client, serial_search, tmp_path, monkeypatch
):
    """The worker that evaluates the paper's double layer signals through a file that it
    has started and waits; the test kills it then. Dask re-runs that run of candidates on
    another worker and the search gives the serial front. Events, not timing, decide
    each step."""
    claim, started, log = tmp_path / "claim", tmp_path / "started", tmp_path / "log"
    real = search_module.evaluate_all
    watched = PAPER_DOUBLE

    def evaluate_all(candidates, settings, seed):  # runs on the workers (cloudpickled)
        if watched in candidates:
            with open(log, "a") as f:
                f.write(f"{os.getpid()}\n")
            try:
                os.close(os.open(claim, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
            except FileExistsError:
                pass  # the re-run after the kill: evaluate
            else:  # the first run: say so, then wait to be killed
                (tmp_path / "started.tmp").write_text(str(os.getpid()))
                os.replace(tmp_path / "started.tmp", started)
                time.sleep(_PATIENCE)
        return real(candidates, settings, seed)

    monkeypatch.setattr(search_module, "evaluate_all", evaluate_all)
    workers = set(cluster_client.run(os.getpid).values())
    killed = []

    def kill_when_started(futures):
        if killed:
            return
        deadline = time.monotonic() + _PATIENCE
        while not started.exists():
            if time.monotonic() > deadline:
                pytest.fail(f"no worker started the run of {watched} in {_PATIENCE} s")
            time.sleep(0.02)
        pid = int(started.read_text())
        assert pid in workers
        os.kill(pid, signal.SIGKILL)
        killed.append(pid)

    clustered = _small_search(cluster_client, on_submit=kill_when_started)
    runs = [int(line) for line in log.read_text().split()]
    assert killed and runs[0] == killed[0]  # killed while evaluating the watched run
    assert len(runs) == 2 and runs[1] != killed[0]  # and evaluated once more, elsewhere
    assert clustered.front == serial_search.front
    assert clustered.evaluations == serial_search.evaluations
    assert clustered.baselines == serial_search.baselines


def test_a_failing_worker_task_is_one_rsrkit_error(cluster_client, monkeypatch):
    def evaluate_all(candidates, settings, seed):  # runs on the workers (cloudpickled)
        raise ModuleNotFoundError("No module named 'rsrkit'")

    monkeypatch.setattr(search_module, "evaluate_all", evaluate_all)
    with pytest.raises(RsrkitError, match="ModuleNotFoundError: No module named 'rsrkit'"):
        _small_search(cluster_client)


# --------------------------------------------------------------------------- the baselines

#: Arguments of the objectives that need them, for the tests of every objective.
_ARGUMENTS = {"tilt": "@0.06", "torque": "@0.5,0.01,0,0.02"}


def _every_objective() -> list[str]:
    keys = []
    for kind in OBJECTIVES.values():
        assert kind.required == 0 or kind.name in _ARGUMENTS, f"give {kind.name} arguments"
        keys.append(kind.name + (_ARGUMENTS.get(kind.name, "") if kind.required else ""))
    return keys


def _assert_baselines_do_not_beat_the_front(result) -> None:
    """Every feasible baseline is on the front or dominated by (or equal to) a design of
    the front, and was measured exactly as a candidate is (same settings and targets)."""
    specs = result.settings.objectives

    def minimised(e):
        return [o.minimised(e.values[o.key]) for o in specs]

    for name, b in result.baselines:
        assert b == evaluate(b.candidate, result.settings, result.seed), name
        if not b.feasible:
            continue
        assert b in result.evaluations
        covered = [
            e
            for e in result.front
            if all(x <= y for x, y in zip(minimised(e), minimised(b), strict=True))
        ]
        assert covered, f"{name} {b.values} beats the front"


@pytest.mark.parametrize("budget", [2, 100, 300])
@pytest.mark.parametrize(
    "objectives", [[k] for k in _every_objective()] + [_every_objective()], ids="+".join
)
def test_no_feasible_baseline_beats_the_front(objectives, budget):
    space = DesignSpace((0.02, 0.08), (0.02, 0.08), (1, 2, 3, 4), _paper_envelope())
    specs = tuple(parse_objective(o) for o in objectives)
    result = search(EvaluationSettings(space, specs, samples=400), budget, seed=budget)
    feasible = {name for name, e in result.baselines if e.feasible}
    # the paper's designs inside its double layer's envelope; eq. (9)'s links do not fit
    assert feasible == {"paper single", "paper double"}
    _assert_baselines_do_not_beat_the_front(result)


def test_baselines_outside_the_space_are_infeasible_with_the_reason():
    envelope = Envelope.of(Candidate(PAPER_EQ9.base_radius, PAPER_EQ9.link_length, 2))
    space = DesignSpace((0.03, 0.08), (0.03, 0.06), (2,), envelope)
    result = search(EvaluationSettings(space, (parse_objective("volume"),), samples=400), 20)
    reasons = {name: e.reason for name, e in result.baselines}
    assert "the space allows [2]" in reasons["paper single"]
    assert "l = 0.07848 m is not in [0.03, 0.06] m" in reasons["paper_eq9 double"]
    assert reasons["paper double"] == ""
    _assert_baselines_do_not_beat_the_front(result)


def test_the_cli_front_is_not_beaten_by_the_baselines_it_prints(capsys):
    """The case of issue 20: the front's best volume was below the paper's double."""
    args = ["design", "--layers", "2", "--objective", "volume", "--budget", "100"]
    assert main([*args, "--samples", "2000", "--serial", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    base = {b["name"]: b for b in out["baselines"]}
    assert base["paper double"]["feasible"]
    assert "does not fit the envelope" in base["paper_eq9 double"]["reason"]
    assert not base["paper single"]["feasible"] and not base["paper_eq9 single"]["feasible"]
    best = max(e["objectives"]["volume"] for e in out["front"])
    assert best >= base["paper double"]["objectives"]["volume"]
    # the printed baseline is the candidate's own evaluation
    space = DesignSpace((0.02, 0.08), (0.02, 0.08), (2,), _paper_envelope())
    own = evaluate(PAPER_DOUBLE, EvaluationSettings(space, (parse_objective("volume"),), 2000), 0)
    # exactly, in the canonical form of --json (12 significant digits of each number)
    assert base["paper double"]["objectives"] == json.loads(canonical_json(own.values))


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


@pytest.mark.parametrize("suffix, magic", [(".svg", b"<?xml"), (".pdf", b"%PDF")])
def test_the_front_is_written_in_the_format_its_name_says(tmp_path, capsys, suffix, magic):
    """--plot front.svg wrote PNG bytes under that name; the same run twice, same bytes."""
    plot = tmp_path / f"front{suffix}"
    args = ["design", "--budget", "4", "--samples", "200", "--serial", "--plot", str(plot)]
    assert main(args) == 0
    first = plot.read_bytes()
    assert first.startswith(magic)
    assert main(args) == 0 and plot.read_bytes() == first
    capsys.readouterr()


def test_an_export_never_replaces_a_folder_holding_other_files(tmp_path, capsys):
    """The export replaces its folder whole (staged, swapped): a folder holding anything
    besides a model's two files is refused before the search runs, the files untouched,
    and rewriting an exported folder is allowed."""
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("precious")
    args = ["design", "--budget", "4", "--samples", "200", "--serial", "--export", str(folder)]
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "holds files besides a model's (notes.txt)" in err[0]
    assert (folder / "notes.txt").read_text() == "precious"
    with pytest.raises(OutputError, match=r"\(notes.txt\); .*would lose them"):
        export_design(Candidate(0.05, 0.035, 2), folder)
    assert sorted(p.name for p in folder.iterdir()) == ["notes.txt"]
    again = export_design(Candidate(0.05, 0.035, 2), tmp_path / "model")
    assert export_design(Candidate(0.06, 0.035, 2), again) == again  # its own files only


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
        (["--objective", "tilt@60"], "no design of this space reaches a height of 60 m"),
        (["--layers", "0..9"], "layer counts"),
        (["--layers", "1..99999999999999999999"], "integers in 1..4"),
        (["--layers", "3..1"], "A <= B"),
        (["--envelope", "0.05", "-1"], "--envelope H -1 m"),
        (["--envelope", "nan", "0.1"], "--envelope R must be a finite number"),
        (["--budget", "1"], "--budget 1 is outside [2, 100000]"),
        (["--budget", "9" * 20], f"--budget {'9' * 20} is outside [2, 100000]"),
        (["--budget", "1e308"], "--budget 1e+308 is outside [2, 100000]"),
        (["--samples", "0"], "--samples 0 is outside [1, 1000000]"),
        (["--samples", "1e7"], "--samples 10000000 is outside [1, 1000000]"),
        (["--budget", "1e5", "--samples", "1e6"], "1e+11 Monte Carlo targets, above the limit"),
        (["--seed", "-1"], "--seed -1 is outside [0, 4294967295]"),
        (["--seed", "1e20"], "is outside [0, 4294967295]"),
        (["--workers", "0"], "--workers 0 is outside [1, 32]"),
        (["--workers", "100000"], "--workers 100000 is outside [1, 32]"),
        (["--margin", "nan"], "--margin nan is outside [0, 1)"),
        (["--margin", "inf"], "--margin inf is outside [0, 1)"),
        (["--margin", "-0.1"], "--margin -0.1 is outside [0, 1)"),
        (["--margin", "1"], "--margin 1.0 is outside [0, 1)"),
        (["--base-radius", "0.02", "1e308"], "--base-radius 1e+308 m is outside (0, 10]"),
        (["--base-radius", "-0", "0.05"], "--base-radius -0 m is outside (0, 10]"),
        (["--link-length", "nan", "0.05"], "--link-length must be a finite number"),
        (["--link-length", "0.05", "0.02"], "lower <= upper"),
        (["--objective", "tilt@1e308"], "height must be in (0, 100] m"),
        (["--objective", "torque@1e308"], "mass must be in (0, 1e+06] kg"),
        (["--objective", "torque@1,1e308"], "within 100 m"),
        (["--objective", "tilt@nan"], "finite"),
        (["--pick", "span"], "--pick"),
        (["--plot", ""], "--plot '': give a file name ending in .png or .svg or .pdf"),
        (["--plot", "front.txt"], "ending in .png or .svg or .pdf"),
        (["--export", ""], "--export '': cannot write it: an empty name"),
        (["--envelope", "1e308", "0.1"], "--envelope R 1e+308"),
    ],
)
def test_cli_errors_are_one_line(extra, words, capsys):
    """Refused before any work (the budget, serial, used to hang): one line, exit 2."""
    tick = time.perf_counter()
    assert main(["design", "--serial", "--budget", "4", "--samples", "10", *extra]) == 2
    assert time.perf_counter() - tick < 30.0  # a hang fails here, a slow machine does not
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and words in err and "Traceback" not in err


@pytest.mark.parametrize("flag, name", [("--plot", "a" * 300 + ".png"), ("--export", "a" * 300)])
def test_cli_an_output_the_system_refuses_is_one_line(flag, name, tmp_path, capsys):
    args = ["design", "--serial", "--budget", "4", "--samples", "200", flag, str(tmp_path / name)]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and f"{flag} " in err and "file systems take at most 255 per name" in err
    assert list(tmp_path.iterdir()) == []


# the module's cluster_client may hold the HTTP port in this process: a second cluster
# takes another one and says so
@pytest.mark.filterwarnings("ignore:Port 8787 is already in use")
def test_the_local_cluster_leaves_no_scratch_behind(tmp_path, monkeypatch):
    """The workers' scratch lives in a folder of the run's, removed after it: Dask's
    default left dask-scratch-space/ (its lock files) in the temporary folder."""
    import tempfile

    monkeypatch.setenv("TMPDIR", str(tmp_path))
    monkeypatch.setattr(tempfile, "tempdir", None)  # read TMPDIR again
    with dask_client(workers=1) as client:
        assert client.submit(sum, [1, 2]).result() == 3
        assert [p.name.startswith("rsrkit-dask-") for p in tmp_path.iterdir()] == [True]
    assert list(tmp_path.iterdir()) == []
