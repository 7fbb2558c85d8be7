"""Workspace slices and the passive block's singular values, checked against the
mirror construction, finite differences and the knee-crossing singularity."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.core.solve.conditioning import passive_singular_values
from rsrkit.errors import ParameterError
from rsrkit.rsr.sweep import closed_configurations, sweep_inputs
from rsrkit.rsr.workspace_slice import workspace_slice

from .mirror_geometry import stack_top_pose

SAMPLES = 9


def _tilt(pose: np.ndarray) -> float:
    return math.acos(max(-1.0, min(1.0, pose[2, 2])))


@pytest.mark.parametrize("name", ["single", "double"])
def test_slice_matches_the_mirror_construction_at_every_closed_point(name, request):
    mech = request.getfixturevalue(name)
    p = mech.design.layer
    ws = workspace_slice(mech, span=math.radians(15.0), samples=SAMPLES)
    mid = SAMPLES // 2
    # Centre: all inputs at home, level platform at n * 2 l sin(home).
    assert ws.height[mid, mid] == pytest.approx(
        len(mech.layers) * 2 * p.link_length * math.sin(p.home_input)
    )
    assert ws.tilt[mid, mid] == pytest.approx(0.0, abs=1e-9)
    assert ws.closed.sum() >= 0.9 * SAMPLES**2
    for j in range(SAMPLES):
        for i in range(SAMPLES):
            if not ws.closed[j, i]:
                assert np.isnan(ws.height[j, i])
                continue
            beta = np.array([ws.beta1[i], ws.beta2[j], p.home_input])
            top = stack_top_pose(p.base_radius, p.link_length, [beta] * len(mech.layers))
            assert ws.height[j, i] == pytest.approx(top[2, 3], abs=1e-9)
            assert ws.tilt[j, i] == pytest.approx(_tilt(top), abs=1e-7)


def test_slice_rejects_bad_arguments(single):
    with pytest.raises(
        ParameterError, match=r"span must be a finite positive number \[rad\], got -0.1"
    ):
        workspace_slice(single, span=-0.1)
    with pytest.raises(ParameterError, match="samples must be an integer >= 2"):
        workspace_slice(single, samples=1)
    with pytest.raises(ParameterError, match="centre must have 3 entries"):
        workspace_slice(single, centre=np.zeros(2))


def _residuals(mech, q):
    return np.concatenate([mech.solver.loop_residual(q), mech.solver.coupling_residual(q)])


@pytest.mark.parametrize("name", ["single", "double", "double_uncoupled"])
def test_passive_singular_values_match_finite_differences(name, request):
    mech = request.getfixturevalue(name)
    q = sweep_inputs(mech, frames=9)[3]
    eps = 1e-6
    columns = []
    for k in mech.passive.passive_v:
        dv = np.zeros(mech.model.nv)
        dv[k] = eps
        plus = _residuals(mech, pin.integrate(mech.model, q, dv))
        minus = _residuals(mech, pin.integrate(mech.model, q, -dv))
        columns.append((plus - minus) / (2 * eps))
    reference = np.linalg.svd(np.array(columns).T, compute_uv=False)
    np.testing.assert_allclose(passive_singular_values(mech, q), reference, rtol=1e-6, atol=1e-9)
    # Square and regular away from singularities: the passive joints are determined.
    assert len(mech.passive.passive_v) == mech.loop_rows + len(mech.couplings)
    assert reference[-1] > 1e-4


def test_sigma_min_vanishes_linearly_at_the_knee_crossing():
    # l > R: the knees meet on the axis at beta* = acos(R / l), a singularity
    # (docs/mechanisms.md); sigma_min must go to zero proportionally to beta - beta*.
    mech = rsrkit.build(rsrkit.PAPER_EQ9)
    p = mech.design.layer
    crossing = math.acos(p.base_radius / p.link_length)
    gaps = np.array([0.04, 0.02, 0.01])
    path = np.linspace(p.home_input, crossing + gaps[-1], 60)
    path = np.sort(np.concatenate([path, crossing + gaps]))[::-1]
    configurations = closed_configurations(mech, np.repeat(path[:, None], 3, axis=1))
    sigma = {
        b: passive_singular_values(mech, q)[-1] for b, q in zip(path, configurations, strict=True)
    }
    home_sigma = passive_singular_values(mech, mech.q0)[-1]
    ratios = np.array([sigma[crossing + g] / g for g in gaps])
    assert sigma[crossing + gaps[-1]] < 0.05 * home_sigma
    np.testing.assert_allclose(ratios, ratios[-1], rtol=0.1)
