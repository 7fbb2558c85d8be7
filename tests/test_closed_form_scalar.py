"""The math-module single-pose path agrees with the vectorised closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

import rsrkit
from rsrkit.errors import ParameterError, SingularityError
from rsrkit.rsr import closed_form
from rsrkit.rsr.closed_form_scalar import design_pose, stack_pose
from rsrkit.rsr.parameters import StackDesign


@pytest.mark.parametrize("params", [rsrkit.PAPER, rsrkit.PAPER_EQ9], ids=["paper", "eq9"])
@pytest.mark.parametrize(
    "layers, coupled", [(1, True), (2, True), (3, True), (2, False), (4, False)]
)
def test_scalar_path_agrees_with_the_vectorised_one(params, layers, coupled):
    rng = np.random.default_rng(layers + 10 * coupled)
    count = 3 if coupled else 3 * layers
    for _ in range(60):
        beta = rng.uniform(0.1, math.pi - 0.1, count)
        try:
            batch = closed_form.stack_poses(
                beta if coupled else beta.reshape(layers, 3), params, layers, coupled
            )
        except SingularityError:
            with pytest.raises(SingularityError):
                stack_pose(beta, params, layers, coupled)
            continue
        one = stack_pose(list(beta), params, layers, coupled)
        assert len(one) == layers
        for pose, ref in zip(one, batch.platforms, strict=True):
            np.testing.assert_allclose(pose.position, ref.position[0], rtol=0, atol=1e-15)
            np.testing.assert_allclose(pose.rotation, ref.rotation[0], rtol=0, atol=1e-14)
            se3 = pose.se3()
            np.testing.assert_allclose(se3.rotation, ref.rotation[0], rtol=0, atol=1e-14)


def test_design_pose_reads_the_motor_vector_like_design_poses():
    design = StackDesign(rsrkit.PAPER, layers=2, coupled=False)
    motors = np.array([0.6, 0.7, 0.8, 0.9, 0.75, 0.65])
    ref = closed_form.design_poses(design, motors).top
    np.testing.assert_allclose(
        design_pose(design, motors)[-1].position, ref.position[0], atol=1e-15
    )


def test_degenerate_and_bad_inputs_raise_the_vectorised_errors():
    star = math.acos(rsrkit.PAPER_EQ9.base_radius / rsrkit.PAPER_EQ9.link_length)
    with pytest.raises(SingularityError, match="knees coincide"):
        stack_pose([star] * 3, rsrkit.PAPER_EQ9)
    with pytest.raises(ParameterError, match="finite"):
        stack_pose([0.5, math.nan, 0.5], rsrkit.PAPER)
    with pytest.raises(ParameterError, match="shape"):
        stack_pose([0.5, 0.5], rsrkit.PAPER)
    with pytest.raises(ParameterError, match="layers"):
        stack_pose([0.5] * 3, rsrkit.PAPER, layers=0)
    with pytest.raises(ParameterError, match="platform_radius"):
        stack_pose([0.5] * 3, rsrkit.PAPER.with_(platform_radius=0.03))
