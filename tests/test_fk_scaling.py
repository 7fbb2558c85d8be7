"""The native engine's sparse factorisations of square passive blocks (fk_engine.hpp:
block_triangular.hpp, banded_lu.hpp) and its piece-by-piece SVD of blocks that are not
square give the dense answers and refusals.

An N-layer stack's passive block is one connected sparse block (each layer's loops touch
its own joints, the couplings the layer below): by default the engine factorises it in
block lower-triangular form (each layer's 9 x 9 loops and its couplings' 1 x 1 rows, in
order); a square piece that does not split is ordered into a narrow band.
``RSRKIT_NATIVE_BAND=always`` forces the band, ``never`` the dense LU. On seeded random
motors of 1- to 8-layer stacks, cold and warm, the triangular and the band engines must
return the pure-Python (dense) path's configuration, iterations, conditioning, tangent
and frames (tests/test_native.py's comparison), refuse exactly where it refuses, and
agree with the dense engine."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.solve import native
from tests.test_native import ROBOTS, _exact_rcond, _native, _python, _same, needs_native

LAYERS = (1, 2, 3, 5, 8)


@pytest.fixture(scope="module")
def stacks():
    return {}


def _engine(stacks, layers: int, choice: str, monkeypatch, params=rsrkit.PAPER):
    """The ``layers``-layer stack over a workspace of its own whose engine was built with
    RSRKIT_NATIVE_BAND=choice (unset for "default")."""
    key = (layers, params)
    if key not in stacks:
        stacks[key] = rsrkit.build(params, layers=layers)
    monkeypatch.delenv("RSRKIT_NATIVE_BAND", raising=False)
    if choice != "default":
        monkeypatch.setenv("RSRKIT_NATIVE_BAND", choice)
    copy = stacks[key].copy()
    engine = native.engine_of(copy)
    monkeypatch.delenv("RSRKIT_NATIVE_BAND", raising=False)
    assert engine is not None
    return copy


def _outcome(mech, motors, **options):
    """The public call's answer, or the type of the error it raises."""
    try:
        return mech.forward_kinematics(motors, **options)
    except rsrkit.RsrkitError as exc:
        return type(exc)


@needs_native
@pytest.mark.parametrize("layers", LAYERS)
@pytest.mark.parametrize(("choice", "kind"), [("always", "band"), ("default", "triangular")])
def test_the_sparse_engines_return_the_dense_answers_and_refusals(
    stacks, layers, choice, kind, monkeypatch
):
    band = _engine(stacks, layers, choice, monkeypatch)
    dense = _engine(stacks, layers, "never", monkeypatch)
    pieces = native.engine_of(band).core.factorisation
    if layers == 1 and kind == "triangular":  # one layer's 9 x 9 loops do not split
        kind = "band"
    assert pieces.startswith(kind), pieces
    assert native.engine_of(dense).core.factorisation == "dense"
    rng = np.random.default_rng(layers)
    home = band.motor_values(band.q0)
    lo, hi = band.motor_bounds
    finished = 0
    samples = 8 if layers < 8 else 4  # the Python reference costs ~10 ms a call at 8 layers
    for k, motors in enumerate(
        np.clip(home + rng.uniform(-0.4, 0.4, (samples, home.size)), lo, hi)
    ):
        for options in ({}, {"predict": False}):
            where = f"{layers} layers #{k} {options}"
            fast = _native(band, motors, **options)
            if fast is not None:
                finished += 1
                _same(band, fast, _python(band, motors, **options), where)
            _same_outcome(band, dense, motors, where, **options)
    assert finished >= samples, f"{layers} layers: the band engine finished {finished} calls"
    # warm along a path, from the Python path's previous solutions
    previous = _python(band, home)
    direction = rng.normal(size=home.size)
    direction *= 0.01 / np.linalg.norm(direction)
    for k in range(6):
        motors = np.clip(previous.motors + direction * (1 + 0.2 * k), lo, hi)
        slow = _python(band, motors, q0=previous)
        fast = _native(band, motors, q0=previous)
        assert fast is not None, f"{layers} layers warm step {k}: handed back"
        _same(band, fast, slow, f"{layers} layers warm step {k}")
        previous = slow


def _same_outcome(band, dense, motors, where, **options) -> bool:
    """The public call refuses exactly where the dense engine does, with its error, and
    otherwise returns its configuration; True when both refused."""
    got, want = _outcome(band, motors, **options), _outcome(dense, motors, **options)
    if isinstance(want, type):
        assert got is want, f"{where}: {got} where the dense engine raised {want.__name__}"
        return True
    assert not isinstance(got, type), f"{where}: raised {got.__name__}, the dense engine solved"
    dq = np.max(np.abs(got.q - want.q))
    assert dq <= 1e-12, f"{where}: q differs from the dense engine by {dq:.3g}"
    if abs(got.rcond - want.rcond) > 1e-9 * want.rcond:
        # Eigen's rcond estimate may take another path at a symmetric pose (equal entries
        # of A^-1 ones, whose signs round-off picks): both must be valid estimates of the
        # exact 1-norm rcond (never below it, within 3x), as in tests/test_native.py.
        exact = _exact_rcond(dense, want.q)
        for rcond in (got.rcond, want.rcond):
            assert exact * (1 - 1e-9) <= rcond <= 3 * exact, f"{where}: rcond {rcond} vs {exact}"
    return False


@needs_native
@pytest.mark.parametrize("layers", (1, 2, 3))
def test_the_band_engine_refuses_where_the_dense_one_does(stacks, layers, monkeypatch):
    """Around paper_eq9's knee singularity (every layer's knees cross at beta* = 55.04 deg
    with equal motors): refused at beta*, solved away from it, the same on both sides of
    the threshold on both engines."""
    params = rsrkit.PAPER_EQ9
    band = _engine(stacks, layers, "always", monkeypatch, params)
    dense = _engine(stacks, layers, "never", monkeypatch, params)
    star = float(np.arccos(params.base_radius / params.link_length))
    refused = solved = 0
    for offset in (0.0, 1e-7, -1e-6, 1e-3, -0.05):
        both = _same_outcome(band, dense, np.full(3, star + offset), f"{layers} layers {offset}")
        refused += both
        solved += not both
    assert refused >= 1 and solved >= 1, (refused, solved)


@needs_native
def test_a_stack_splits_into_its_layers_and_the_band_is_narrow(stacks, monkeypatch):
    """By default an N-layer stack's (12 N - 3)-square block is factorised as N 9 x 9 blocks
    (each layer's loops) and 3 (N - 1) 1 x 1 (the couplings), in solve order: linear in N.
    Forced to a band, an 8-layer stack's 93 x 93 block has a band of two layers' worth of
    columns at most, the same as a 2-layer's."""
    for layers in (2, 8):
        default = _engine(stacks, layers, "default", monkeypatch)
        pieces = native.engine_of(default).core.factorisation
        sizes = ", ".join(["9"] + ["1, 1, 1, 9"] * (layers - 1))
        assert pieces == f"triangular {12 * layers - 3} ({sizes})", pieces
        band = _engine(stacks, layers, "always", monkeypatch)
        pieces = native.engine_of(band).core.factorisation.split()
        assert pieces[:2] == ["band", str(12 * layers - 3)], pieces
        kl, ku = int(pieces[3]), int(pieces[5])
        assert kl + ku <= 24, pieces


def _close(mech, fast, slow, where: str) -> None:
    """tests/test_native.py's comparison, the configuration and tangent to what the
    conditioning determines: a block with reciprocal condition rcond fixes the passive
    joints only to about round-off / rcond (Cassie's knee springs: rcond 1.2e-7, where two
    valid solves differ by up to 6e-12, the dense engine's as much as the pieces')."""
    if slow.rcond >= 1e-4:
        _same(mech, fast, slow, where)
        return
    assert not isinstance(slow, type), f"{where}: Python refused ({slow.__name__}), native solved"
    dq = np.max(np.abs(pin.difference(mech.model, slow.q, fast.q) / mech.velocity_units))
    assert dq <= 1e-15 / slow.rcond, f"{where}: q differs by {dq:.3g} (rcond {slow.rcond:.3g})"
    assert fast.iterations == slow.iterations and fast.mode == slow.mode, where
    assert abs(fast.rcond - slow.rcond) <= 1e-6 * slow.rcond, where  # at q known to 1e-15 / rcond
    dt = np.max(np.abs(fast.tangent - slow.tangent))
    assert dt <= 1e-15 / slow.rcond**2, f"{where}: tangent differs by {dt:.3g}"
    assert fast.residual <= mech.tolerance * mech.scale, where


@needs_native
@pytest.mark.parametrize("name", ["cassie", "old_digit_like_2legs", "drake_strandbeest"])
def test_a_block_that_is_not_square_is_decomposed_piece_by_piece(name, monkeypatch):
    """Cassie's 30 x 32 passive block (idle springs, redundant rows) splits into its legs'
    loops and ten empty columns: the engine takes the SVD of each piece, the union of
    theirs being the whole block's, and must return the Python path's (one SVD's)
    answers, conditioning and tangents, cold and warm."""
    if name == "cassie":
        mech = rsrkit.load("cassie")
    else:
        mech = rsrkit.load(ROBOTS / name)
    monkeypatch.delenv("RSRKIT_NATIVE_BAND", raising=False)
    pieces = native.engine_of(mech).core.factorisation
    assert pieces.startswith("svd of"), pieces
    rng = np.random.default_rng(5)
    home = mech.motor_values(mech.q0)
    lo, hi = mech.motor_bounds
    finished = 0
    for k, motors in enumerate(np.clip(home + rng.uniform(-0.05, 0.05, (5, home.size)), lo, hi)):
        fast = _native(mech, motors, predict=False)
        if fast is not None:
            finished += 1
            _close(mech, fast, _python(mech, motors, predict=False), f"{name} cold #{k}")
    assert finished >= 4, f"{name}: the engine finished {finished} of 5 calls"
    previous = _python(mech, home)
    direction = rng.normal(size=home.size)
    direction *= 0.01 / np.linalg.norm(direction)
    for k in range(4):
        motors = np.clip(previous.motors + direction, lo, hi)
        slow = _python(mech, motors, q0=previous)
        fast = _native(mech, motors, q0=previous)
        assert fast is not None, f"{name} warm step {k}: handed back"
        _close(mech, fast, slow, f"{name} warm step {k}")
        previous = slow
