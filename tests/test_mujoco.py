"""MuJoCo, a second engine, agrees with rsrkit's forward kinematics.

MuJoCo integrates the exported bodies under position servos with soft knee and
coupling constraints; it knows nothing of rsrkit's closure solver. Once the motion has
died out, its platform poses must be rsrkit's FK poses to 1e-6 m and 1e-5 rad (zero
gravity: the kinematic scene). With gravity the servos sag, by an amount that the
statics of the closed chain predicts: tau_motors = T^T g(q), T = dq/dbeta from rsrkit,
g(q) Pinocchio's generalized gravity.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.interop.mjcf import MjcfSettings, mjcf_xml

mujoco = pytest.importorskip(
    "mujoco", reason="MuJoCo is not installed (pip install 'rsrkit[mujoco]'; it is in [dev])"
)

from rsrkit.interop.mujoco_check import (  # noqa: E402
    configuration_from_qpos,
    load_model,
    platform_bodies,
    qpos_from_configuration,
    settle,
)

POSITION_TOL = 1e-6  # [m]
ROTATION_TOL = 1e-5  # [rad]

DESIGNS = {
    "single": rsrkit.StackDesign(rsrkit.PAPER, 1),
    "double": rsrkit.StackDesign(rsrkit.PAPER, 2, coupled=True),
    "double-uncoupled": rsrkit.StackDesign(rsrkit.PAPER, 2, coupled=False),
    "stack3": rsrkit.StackDesign(rsrkit.PAPER, 3, coupled=True),
    "single-eq9": rsrkit.StackDesign(rsrkit.PAPER_EQ9, 1),
    "double-eq9": rsrkit.StackDesign(rsrkit.PAPER_EQ9, 2, coupled=True),
}

#: Input offsets from home [deg], one row per motor triple (resized for 6 motors); the
#: last one is near a singularity (rcond 0.017 for the uncoupled double), where a step
#: of the servo targets sent MuJoCo into another assembly mode.
OFFSETS = ((0.0, 0.0, 0.0), (-5.0, 5.0, 0.0), (8.0, -4.0, 10.0), (-10.0, 10.0, 0.0))


def _mechanism(design):
    return rsrkit.build(design.layer, layers=design.layers, coupled=design.coupled)


def _inputs(design, mech, offsets):
    extra = np.radians(np.resize(offsets, len(mech.actuation.motors)))
    return design.layer.home_input + extra


def _pose_errors(a_list, b_list) -> tuple[float, float]:
    dp = max(
        np.linalg.norm(a.translation - b.translation) for a, b in zip(a_list, b_list, strict=True)
    )
    dr = max(
        np.linalg.norm(pin.log3(a.rotation.T @ b.rotation))
        for a, b in zip(a_list, b_list, strict=True)
    )
    return float(dp), float(dr)


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    """Each design exported by the CLI (zero gravity) and loaded from the file."""
    folder = tmp_path_factory.mktemp("mjcf")
    out = {}
    for name, design in DESIGNS.items():
        path = folder / f"{name}.xml"
        if name in ("single", "double", "double-uncoupled"):
            args = ["--mechanism", name]
        else:
            args = ["--layers", str(design.layers)]
            args += [] if design.coupled else ["--uncoupled"]
        if design.layer == rsrkit.PAPER_EQ9:
            args += ["--preset", "paper_eq9"]
        assert main(["export-mjcf", *args, "--out", str(path), "--no-gravity"]) == 0
        out[name] = (design, _mechanism(design), mujoco.MjModel.from_xml_path(str(path)))
    return out


@pytest.mark.parametrize("name", sorted(DESIGNS))
@pytest.mark.parametrize("offsets", OFFSETS)
def test_settled_pose_is_rsrkit_fk(cases, name, offsets):
    design, mech, model = cases[name]
    beta = _inputs(design, mech, offsets)
    rest = settle(model, beta)
    fk = mech.forward_kinematics(beta)
    assert platform_bodies(model) == mech.platform_names
    dp, dr = _pose_errors(rest.platforms, fk.platforms)
    assert dp < POSITION_TOL and dr < ROTATION_TOL, (dp, dr)
    np.testing.assert_allclose(rest.inputs, beta, atol=1e-9)
    # MuJoCo's rest configuration, read back, is one of rsrkit's closed configurations,
    # in the designed assembly mode.
    q = configuration_from_qpos(model, mech, rest.qpos)
    assert mech.loop_residual(q) < 1e-9
    assert mech.assembly_mode(q) == "designed"
    if np.any(offsets):  # the platform really moved away from home
        home = mech.forward_kinematics(mech.q0[mech.motor_q])
        assert _pose_errors(rest.platforms, home.platforms)[0] > 1e-3


@pytest.mark.parametrize("name", sorted(DESIGNS))
def test_mujoco_kinematics_at_the_fk_configuration(cases, name):
    """Without any dynamics: MuJoCo's qpos0 is rsrkit's home, and at rsrkit's FK
    configuration MuJoCo's bodies sit on rsrkit's frames and its equality constraints
    (knees, couplings) are satisfied."""
    design, mech, model = cases[name]
    np.testing.assert_allclose(
        qpos_from_configuration(model, mech, mech.q0), model.qpos0, atol=1e-12
    )
    fk = mech.forward_kinematics(_inputs(design, mech, OFFSETS[2]))
    data = mujoco.MjData(model)
    data.qpos[:] = qpos_from_configuration(model, mech, fk.q)
    mujoco.mj_forward(model, data)
    assert data.ne == 3 * len(mech.closures) + len(mech.couplings)
    assert np.abs(data.efc_pos[: data.ne]).max() < 1e-12
    ref = mech.model.createData()
    pin.framesForwardKinematics(mech.model, ref, fk.q)
    for b in range(1, model.nbody):
        name_b = model.body(b).name
        frame = ref.oMf[mech.model.getFrameId(name_b, pin.FrameType.BODY)]
        np.testing.assert_allclose(data.xpos[b], frame.translation, atol=1e-13)
        np.testing.assert_allclose(data.xmat[b].reshape(3, 3), frame.rotation, atol=1e-12)
    # The check can fail: at the home configuration the knees of the moved pose are open.
    data.qpos[:] = model.qpos0
    data.qpos[[model.jnt_qposadr[model.joint(m).id] for m in mech.actuation.motors]] = fk.beta
    mujoco.mj_forward(model, data)
    assert np.abs(data.efc_pos[: data.ne]).max() > 1e-4


@pytest.mark.parametrize("name", ["single", "double", "double-uncoupled"])
def test_gravity_sag_matches_the_statics_of_the_closed_chain(name):
    """With gravity the servos hold the load at beta = target - T^T g(q) / kp, the statics
    of the closed chain at the pose where they hold it (kp: each servo's stiffness as
    written in the MJCF)."""
    design = DESIGNS[name]
    mech = _mechanism(design)
    settings = MjcfSettings(gravity=True)
    model = load_model(mjcf_xml(design, settings))
    kp = model.actuator_gainprm[:, 0]
    beta = _inputs(design, mech, OFFSETS[1])
    rest = settle(model, beta)
    held = mech.forward_kinematics(rest.inputs)
    gravity = pin.computeGeneralizedGravity(mech.model, mech.model.createData(), held.q)
    predicted = held.tangent.T @ gravity / kp
    sag = beta - rest.inputs
    assert np.abs(predicted).max() > 1e-5  # a real load
    # MuJoCo's constraints stretch a little: 2 % of the sag.
    np.testing.assert_allclose(sag, predicted, atol=0.02 * np.abs(predicted).max())
    # Where the inputs actually are, the pose is the kinematic one (up to that stretch).
    dp, dr = _pose_errors(rest.platforms, mech.forward_kinematics(rest.inputs).platforms)
    assert dp < 2e-6 and dr < 5e-5, (dp, dr)


def test_bad_targets_raise_rsrkit_errors(cases):
    model = cases["single"][2]
    with pytest.raises(rsrkit.ParameterError, match="3 actuators; got 2"):
        settle(model, [0.7, 0.7])
    with pytest.raises(rsrkit.ParameterError, match="outside the actuator's range"):
        settle(model, [0.7, 0.7, 4.0])
    with pytest.raises(rsrkit.ParameterError, match="outside the actuator's range"):
        settle(model, [0.7, float("nan"), 0.7])
    with pytest.raises(rsrkit.RsrkitError, match="cannot compile"):
        load_model("<mujoco><worldbody><body><joint type='bogus'/></body></worldbody></mujoco>")
    with pytest.raises(rsrkit.ConvergenceError, match="did not come to rest"):
        settle(model, [0.5, 0.9, 0.8], max_duration=0.05)


def test_the_demo_section_reports_the_agreement():
    from rsrkit.interop.second_opinion import agreement
    from rsrkit.reports import second_opinion_report as report

    mechs = {n: rsrkit.load(n) for n in ("rsr_single", "rsr_double", "rsr_double_uncoupled")}
    beta = np.radians([40.0, 50.0, 45.0])
    for mech in mechs.values():
        a = agreement(mech, np.resize(beta, len(mech.actuation.motors)))
        assert a.position_error < POSITION_TOL and a.rotation_error < ROTATION_TOL
        assert a.mjcf_loop_residual < 1e-12 and a.settle_time > 0
    text = report(mechs, [beta])
    assert len(text.splitlines()) == 3 and "rsr_double_uncoupled beta=(40.0, 50.0, 45.0)" in text


def test_a_step_of_the_targets_can_change_the_assembly_mode(cases):
    """Why settle() ramps the targets: stepping them near a singularity lets the servo
    transient carry MuJoCo into another (closed) assembly mode."""
    design, mech, _ = cases["double-uncoupled"]
    # stiff servos on heavy rotors, as a fast industrial drive (the default gains are
    # gentler and do not overshoot that far)
    stiff = MjcfSettings(
        gravity=False,
        servo_kp=2000.0,
        servo_kv=2.0 * (2000.0 * 0.01) ** 0.5,
        motor_armature=0.01,
        joint_damping=0.01,
    )
    model = load_model(mjcf_xml(design, stiff))
    beta = _inputs(design, mech, OFFSETS[3])
    stepped = settle(model, beta, ramp=0.0)
    q = configuration_from_qpos(model, mech, stepped.qpos)
    assert mech.loop_residual(q) < 1e-9
    assert mech.assembly_mode(q) == "other"
    dp, _ = _pose_errors(stepped.platforms, mech.forward_kinematics(beta).platforms)
    assert dp > 1e-2
