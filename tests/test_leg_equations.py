"""The reference leg equations and their least-squares solve.

References: the equations written out here per leg (test_closed_form._leg_errors), the
closed form (an independent derivation: the mirror construction), and the URDF model.
"""

from __future__ import annotations

import builtins
import math

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.errors import ConvergenceError, ParameterError, RsrkitError
from rsrkit.rsr import closed_form as cf
from rsrkit.rsr.leg_equations import leg_residuals, solve_legs_least_squares

from .test_closed_form import AZIMUTHS

PAPER = rsrkit.PAPER


def _by_hand(position, rotation_vector, beta, params) -> np.ndarray:
    R, l = params.base_radius, params.link_length
    rot = pin.exp3(np.asarray(rotation_vector))
    lengths, planes = [], []
    for a, b in zip(AZIMUTHS, beta, strict=True):
        u = np.array([math.cos(a), math.sin(a), 0.0])
        t = np.array([-math.sin(a), math.cos(a), 0.0])
        knee = (R - l * math.cos(b)) * u + np.array([0.0, 0.0, l * math.sin(b)])
        link = position + rot @ (R * u) - knee
        lengths.append(np.linalg.norm(link) - l)
        planes.append(link @ (rot @ t))
    return np.array(lengths + planes)


def test_residuals_match_the_equations_written_out():
    rng = np.random.default_rng(11)
    position = rng.normal(0.0, 0.01, (6, 3)) + np.array([0.0, 0.0, 0.05])
    rotation_vector = rng.normal(0.0, 0.2, (6, 3))
    beta = rng.uniform(0.3, 1.5, (6, 3))
    got = leg_residuals(position, rotation_vector, beta, PAPER)
    assert got.shape == (6, 6)
    for n in range(6):
        expected = _by_hand(position[n], rotation_vector[n], beta[n], PAPER)
        np.testing.assert_allclose(got[n], expected, atol=1e-16)
    assert np.abs(got).max() > 1e-3  # random poses do not close the legs
    # one sample as (3,) arrays
    np.testing.assert_allclose(
        leg_residuals(position[0], rotation_vector[0], beta[0], PAPER)[0], got[0], atol=0
    )


def test_closed_form_pose_zeroes_the_residuals():
    beta = np.random.default_rng(12).uniform(0.45, 1.0, (20, 3))
    pose = cf.layer_pose(beta, PAPER)
    rv = np.array([pin.log3(r) for r in pose.rotation])
    assert np.abs(leg_residuals(pose.position, rv, beta, PAPER)).max() < 1e-15


@pytest.mark.parametrize("params", [rsrkit.PAPER, rsrkit.PAPER_EQ9], ids=["paper", "paper_eq9"])
def test_least_squares_from_nearby_finds_the_closed_form(params):
    rng = np.random.default_rng(13)
    lo = 0.45 if params is PAPER else 1.2
    for beta in rng.uniform(lo, lo + 0.5, (5, 3)):
        pose = cf.layer_pose(beta, params)
        x0 = np.concatenate(
            [pose.position[0] + rng.normal(0, 1e-3, 3), pin.log3(pose.rotation[0]) + 0.02]
        )
        sol = solve_legs_least_squares(beta, params, x0=x0)
        np.testing.assert_allclose(sol.position, pose.position[0], atol=1e-9)
        np.testing.assert_allclose(sol.rotation, pose.rotation[0], atol=1e-9)
        assert sol.residual < 1e-12
        assert sol.se3.isApprox(pose.se3(0), 1e-9)


def test_least_squares_default_start_is_the_home_pose():
    sol = solve_legs_least_squares([0.7, 0.8, 0.9], PAPER)
    pose = cf.layer_pose([0.7, 0.8, 0.9], PAPER)
    np.testing.assert_allclose(sol.position, pose.position[0], atol=1e-9)


def test_least_squares_reports_failure(monkeypatch):
    # started nearly upside down, the solve stalls far from any closed pose
    x0 = [0.0, 0.0, 0.05, 3.0, 0.0, 0.0]
    with pytest.raises(ConvergenceError, match="leg residual") as info:
        solve_legs_least_squares([0.7, 0.8, 0.9], PAPER, x0=x0)
    assert info.value.residual > 1e-3
    with pytest.raises(ParameterError, match="x0"):
        solve_legs_least_squares([0.7, 0.8, 0.9], PAPER, x0=[0.0, 0.0])
    with pytest.raises(ParameterError, match=r"shape \(3,\)"):
        solve_legs_least_squares(np.zeros((2, 3)), PAPER)
    real_import = builtins.__import__

    def no_scipy(name, *args, **kwargs):
        if name.startswith("scipy"):
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_scipy)
    with pytest.raises(RsrkitError, match=r"pip install 'rsrkit\[dev\]'"):
        solve_legs_least_squares([0.7, 0.8, 0.9], PAPER)


def test_bad_residual_inputs():
    with pytest.raises(ParameterError, match="finite"):
        leg_residuals([0, 0, math.nan], [0, 0, 0], [0.7] * 3, PAPER)
    with pytest.raises(ParameterError, match="same batch size"):
        leg_residuals(np.zeros((2, 3)), np.zeros((3, 3)), [0.7] * 3, PAPER)
    with pytest.raises(ParameterError, match="LayerParameters"):
        leg_residuals([0, 0, 0.05], [0, 0, 0], [0.7] * 3, None)
