"""Frame IK meets reachable targets and refuses hostile ones in bounded work.

Targets are made at random inputs by references that share no code with rsrkit's
solvers (tests/rsr_reference.py for 3-RSR stacks, tests/reference/ for a robot of the
public corpus); every answer is re-checked with plain Pinocchio (placements of the
answer's q: loops closed, target met; joint and motor limits; the designed mode). A
refusal of a regular target (the reference's reciprocal condition above its threshold)
counts against the solver: under 1 % may be refused, and none may be wrong.
``benchmarks/reliability.py`` runs the same sweeps at full size.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.solve import inverse
from rsrkit.core.solve.inverse import FrameTarget
from rsrkit.core.solve.reach import frame_reach
from rsrkit.rsr.registry import models_dir

from . import rsr_reference as rr
from .reference import constraint_jacobian, load_reference, loop_residual, motor_values

CORPUS = Path(__file__).resolve().parent / "data" / "robots"


@pytest.fixture(scope="module")
def double():
    return rsrkit.load("rsr_double")


@pytest.fixture(scope="module")
def triple():
    return rsrkit.build(rsrkit.PAPER, layers=3)


# -- reachable targets -----------------------------------------------------------------------
def test_the_reported_full_pose_is_reached(double):
    beta = [2.4730966607120406, 0.04744830372462382, 1.2823903360787803]
    p = double.design.layer
    ref = rr.reference(
        double.model,
        rr.loops_of(double),
        p.base_radius,
        p.link_length,
        np.array(beta),
        2,
        True,
        double.scale,
    )
    ik = double.inverse_kinematics({"l2_platform": ref.top})
    reached = double.frame_placements(ik.q, ["l2_platform"])["l2_platform"]
    assert rr.pose_error(reached, ref.top, double.scale) < 1e-9
    # the answer's inputs (another knee root per leg, nearer home) give the same pose by
    # the reference too: the designed mode
    again = rr.reference(
        double.model,
        rr.loops_of(double),
        p.base_radius,
        p.link_length,
        ik.motors,
        2,
        True,
        double.scale,
    )
    assert rr.pose_error(again.top, ref.top, double.scale) < 1e-9


@pytest.mark.parametrize(
    "layers,full,samples,seed",
    [(2, True, 200, 31), (2, False, 200, 32), (3, True, 150, 33), (3, False, 150, 34)],
    ids=["double-pose", "double-position", "triple-pose", "triple-position"],
)
def test_frame_ik_meets_regular_targets_of_random_inputs(
    double, triple, layers, full, samples, seed
):
    mech = double if layers == 2 else triple
    tally = rr.sweep_frame_ik(mech, mech.design.layer, layers, samples, seed, full=full)
    assert tally.regular >= 0.9 * samples, tally
    assert not tally.wrong, f"{tally}; first wrong: {tally.wrong[0]}"
    assert tally.refusal_rate() < 0.01, f"{tally}: {tally.refused_regular[:1]}"


def test_a_given_start_is_tried_first_so_a_dragged_target_keeps_its_branch(double):
    """With q0, the answer continues from it: a target moved a little from q0's pose is
    met by inputs next to q0's (not by another leg-root combination of the closed form,
    which gives the same pose), as the explorer's drag and frame paths need."""
    rng = np.random.default_rng(37)
    lo, hi, _ = double.motor_limits
    for _ in range(20):
        beta = rng.uniform(lo + 0.05, hi - 0.05)
        here = double.forward_kinematics(beta)
        moved = double.forward_kinematics(beta + 0.01).platforms[-1]
        ik = double.inverse_kinematics({"l2_platform": moved}, q0=here)
        np.testing.assert_allclose(ik.motors, beta + 0.01, atol=1e-7)


def _passive_rcond(ref, q: np.ndarray, rank: int) -> float:
    """Reciprocal condition of the reference's passive block (unit columns) at q, over
    its generic rank (robots with idle freedoms have a lower one than their columns)."""
    J = constraint_jacobian(ref, q)[:, ref.passive_idx_v]
    J = J / np.where((n := np.linalg.norm(J, axis=0)) > 0, n, 1.0)
    s = np.linalg.svd(J, compute_uv=False)
    return float(s[rank - 1] / s[0])


def test_frame_ik_meets_regular_targets_on_a_robot_we_did_not_write():
    """The five-bar's effector at random motor values (the motors are unlimited: within
    half a turn of home); answers re-checked by the corpus reference."""
    folder = CORPUS / "5bar_linkage"
    mech, ref = rsrkit.load(folder), load_reference(folder)
    frame = mech.end_effectors[-1]
    fid = ref.model.getFrameId(frame)
    J0 = constraint_jacobian(ref, mech.q0)[:, ref.passive_idx_v]
    rank = int(np.linalg.matrix_rank(J0, tol=1e-8 * np.linalg.norm(J0, 2)))
    rng = np.random.default_rng(35)
    home = mech.motor_values(mech.q0)
    regular = refused = 0
    for _ in range(45):
        motors = home + rng.uniform(-np.pi, np.pi, home.size)
        try:
            fk = mech.forward_kinematics(motors)
        except rsrkit.RsrkitError:
            continue  # the loops do not close there (on home's branch)
        # the target is a closed configuration by the reference's own measure
        assert np.abs(loop_residual(ref, fk.q)).max() <= 1e-9 * mech.scale
        np.testing.assert_allclose(motor_values(ref, fk.q), motors, atol=1e-10)
        if _passive_rcond(ref, fk.q, rank) < rr.REGULAR_RCOND:
            continue
        regular += 1
        pin.framesForwardKinematics(ref.model, ref.data, fk.q)
        goal = ref.data.oMf[fid].translation.copy()
        try:
            ik = mech.inverse_kinematics({frame: goal})
        except rsrkit.RsrkitError:
            refused += 1
            continue
        assert np.abs(loop_residual(ref, ik.q)).max() <= 1e-9 * mech.scale
        pin.framesForwardKinematics(ref.model, ref.data, ik.q)
        assert np.linalg.norm(ref.data.oMf[fid].translation - goal) <= 1e-8 * mech.scale
        np.testing.assert_allclose(motor_values(ref, ik.q), ik.motors, atol=1e-10)
    assert regular >= 25
    assert refused <= 0.01 * regular, f"refused {refused} of {regular} regular targets"


# -- hostile targets: bounded work -------------------------------------------------------------
@pytest.mark.parametrize("x", [1e308, 1e160, -1e3])
def test_a_target_beyond_the_reach_bound_is_refused_before_any_solve(monkeypatch, x):
    single = rsrkit.load("rsr_single")
    monkeypatch.setattr(inverse, "forward_kinematics", _no_solve)
    with pytest.raises(rsrkit.UnreachableError, match=r"farther than 0\.168\d* m") as err:
        single.inverse_kinematics({"l1_platform": (x, 0.0, 0.06)})
    assert f"{abs(x):.6g} m from the world origin" in str(err.value)
    assert err.value.shortfall > 0


def _no_solve(*args, **kwargs):
    raise AssertionError("a target beyond the reach bound reached a solver")


def test_the_reach_bound_holds_on_random_closed_configurations(triple):
    """frame_reach is an upper bound: every platform of FK at random inputs lies within
    it, and the bound is the sum of the lengths that can line up (not much more)."""
    bound = frame_reach(triple, triple.platform_names)
    rng = np.random.default_rng(36)
    lo, hi, _ = triple.motor_limits
    farthest = dict.fromkeys(bound, 0.0)
    for _ in range(40):
        sol = triple.forward_kinematics(rng.uniform(lo, hi), check_singularity=False)
        for name, pose in zip(triple.platform_names, sol.platforms, strict=True):
            farthest[name] = max(farthest[name], float(np.linalg.norm(pose.translation)))
    for name in bound:
        assert farthest[name] <= bound[name]
        assert bound[name] <= 5.0 * farthest[name]  # a bound of the model's size


@pytest.mark.parametrize("full", [False, True])
def test_an_unreachable_target_within_the_bound_is_refused_in_capped_work(double, full):
    """A target inside the reach bound but outside the workspace: every start runs out
    (at most MAX_STARTS starts of max_iter steps), and the refusal says so."""
    rotation = pin.exp3(np.array([0.0, 1.2, 0.0])) if full else None
    goal = FrameTarget("l2_platform", np.array([0.2, 0.0, 0.05]), rotation)
    with pytest.raises(rsrkit.UnreachableError, match="the closest pose found from") as err:
        double.inverse_kinematics({"l2_platform": goal}, max_iter=40)
    words = str(err.value).split()
    starts = int(words[words.index("starts") - 1])
    steps = int(words[words.index("steps") - 1])
    assert 1 <= starts <= inverse.MAX_STARTS
    assert steps <= starts * 40


def test_the_cli_refuses_a_far_target_in_one_line(capsys):
    model = str(models_dir() / "rsr_single")
    code = main(
        ["ik", "--model", model, "--frame", "l1_platform", "--position", "1e308", "0", "0.06"]
    )
    err = capsys.readouterr().err
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "farther than" in err


@pytest.mark.parametrize("max_iter", [0, 10**6, 2.5, True])
def test_max_iter_outside_its_range_is_refused(double, max_iter):
    with pytest.raises(rsrkit.ParameterError, match="max_iter"):
        double.inverse_kinematics({"l2_platform": (0.0, 0.0, 0.1)}, max_iter=max_iter)


def test_a_frame_target_of_plain_lists_is_met_and_bad_fields_are_named(double):
    """A FrameTarget whose position and rotation are lists of lists (the reference's pose
    of the top at known inputs) is taken as float arrays and met; a rotation that is not
    one, a field of the wrong shape and a frame that is not a name are ParameterErrors
    naming the field, not Boost.Python's ArgumentError downstream."""
    p = double.design.layer
    beta = np.array([0.3, 0.9, 0.6])
    layers = (double.model, rr.loops_of(double), p.base_radius, p.link_length)
    top = rr.reference(*layers, beta, 2, True, double.scale).top
    listed = FrameTarget("l2_platform", top.translation.tolist(), top.rotation.tolist())
    assert listed.rotation.shape == (3, 3) and listed.position.shape == (3,)
    ik = double.inverse_kinematics({"l2_platform": listed})
    reached = rr.reference(*layers, ik.motors, 2, True, double.scale).top
    assert rr.pose_error(reached, top, double.scale) < 1e-9
    R = top.rotation.tolist()
    bad = [
        (
            {"rotation": (2.0 * top.rotation).tolist()},
            r"target rotation of l2_platform must be a rotation matrix",
        ),
        ({"rotation": (-top.rotation).tolist()}, r"det -1"),  # a reflection
        ({"rotation": R[:2]}, r"target rotation of l2_platform must have shape \(3, 3\)"),
        ({"rotation": [["a"] * 3] * 3}, r"target rotation of l2_platform must be numbers"),
        ({"position": [0.0, 0.1]}, r"target position of l2_platform must have 3 entries"),
    ]
    for fields, message in bad:
        with pytest.raises(rsrkit.ParameterError, match=message):
            FrameTarget("l2_platform", **fields)
    with pytest.raises(rsrkit.ParameterError, match="FrameTarget frame must be a frame name"):
        FrameTarget(7, top.translation)  # type: ignore[arg-type]


def test_a_frame_target_of_another_frame_or_not_finite_is_refused(double):
    with pytest.raises(rsrkit.ParameterError, match="FrameTarget of l1_platform"):
        double.inverse_kinematics({"l2_platform": FrameTarget("l1_platform", np.zeros(3))})
    with pytest.raises(rsrkit.ParameterError, match="finite"):
        double.inverse_kinematics(
            {"l2_platform": FrameTarget("l2_platform", np.array([np.nan, 0.0, 0.1]))}
        )
