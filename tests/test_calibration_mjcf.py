"""A robot read from MJCF, calibrated, and written as a model folder that every command
loads (the folder written whole by the generic writer, reloaded and checked): the written
folder reproduces measurements made by MuJoCo alone on the manufactured robot."""

from __future__ import annotations

import mujoco
import numpy as np

import rsrkit
from rsrkit.core.calibration import calibrate, write_calibrated
from rsrkit.core.calibration.measurements import from_arrays

from .reference.closure import load_mjcf_reference, mjcf_close
from .test_mjcf_in import FOUR_BAR

OFFSET = 0.02  # the built crank's zero, off the drawing by 20 mrad


def _measured(path, readings):
    """MuJoCo alone: the crank at reading + OFFSET, the loop closed by the reference, the
    coupler body's world position."""
    ref = load_mjcf_reference(path)
    crank = ref.model.jnt_qposadr[
        mujoco.mj_name2id(ref.model, mujoco.mjtObj.mjOBJ_JOINT, "crank_joint")
    ]
    body = mujoco.mj_name2id(ref.model, mujoco.mjtObj.mjOBJ_BODY, "coupler")
    out = []
    for r in readings:
        q0 = ref.neutral().copy()
        q0[crank] = r + OFFSET
        closed = mjcf_close(ref, q0)
        assert closed.success
        ref.data.qpos[:] = closed.q
        mujoco.mj_kinematics(ref.model, ref.data)
        out.append(ref.data.xpos[body].copy())
    return np.array(out)


def test_an_mjcf_robot_calibrated_is_written_as_a_folder_that_reproduces_the_measurements(
    tmp_path,
):
    path = tmp_path / "fourbar.xml"
    path.write_text(FOUR_BAR)
    mech = rsrkit.load(path)
    readings = np.linspace(-0.5, 0.6, 9)[:, None]
    points = _measured(path, readings[:, 0])
    data = from_arrays(mech, readings, points, frame="coupler")
    result = calibrate(mech, data, "motors")
    (value,) = result.values
    assert abs(value - OFFSET) < 1e-9 and result.rms_after < 1e-9
    folder = write_calibrated(result, tmp_path / "calibrated")
    written = rsrkit.load(folder)
    for r, point in zip(readings, points, strict=True):
        sol = written.forward_kinematics(r)
        np.testing.assert_allclose(
            written.frame_placements(sol.q, ["coupler"])["coupler"].translation, point, atol=1e-9
        )
