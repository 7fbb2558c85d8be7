"""rsrkit on the corpus robots added for issue 22 (Minitaur, the Menagerie MJCF files).

Each one either loads and rsrkit's own mobility analysis gives the hand count of
docs/robot_corpus.md (confirmed there by the independent references), or its load is
refused by a named rsrkit error in one line that names the file: never another exception,
never a wrong mobility. Which ones are refused today, and why, is the end-to-end table of
docs/robot_corpus.md (benchmarks/corpus_end_to_end.py); this test does not pin that list,
so that a fix to a refusal class needs no edit here.
"""

from __future__ import annotations

import pytest

import rsrkit
from rsrkit.core.analysis.mobility import mobility
from rsrkit.errors import RsrkitError

from .robot_corpus import FULL_ONLY, MJCF_ROBOTS, model_path
from .test_corpus_mjcf import CLOSED
from .test_corpus_mjcf import EXPECTED as MJCF_EXPECTED
from .test_corpus_reference import EXPECTED as URDF_EXPECTED

#: Loaded by rsrkit today, with the mobility it must report (a regression guard).
LOADS_TODAY = (
    "pybullet_minitaur",
    "menagerie_agility_cassie",
    "menagerie_agilex_piper",
    "menagerie_pal_talos",
    "menagerie_i2rt_yam",  # an actuator on joint1 of a joint equality: it leads it
    "menagerie_arx_l5",
    # an actuator on a fixed tendon over coupled fingers drives the finger the other follows
    "menagerie_franka_hand",
    "menagerie_robotiq_2f85",
    "menagerie_robotiq_2f85_v4",
    "menagerie_xarm7_hand",
    # CAD rounding: its loops close to 1.2e-8 m only, at the tolerance the loader picks
    "menagerie_toddlerbot_2xc",
    # joint equalities and motors on joints of several-joint bodies (composites, split)
    "menagerie_iit_softfoot",
    "menagerie_stanford_tidybot",
)


def _hand_count(name: str) -> tuple[int, int, bool]:
    """(exact mobility, mobility within tolerance, whether the exact one is pinned), as
    the references confirm them: both the hand count, but for a CAD-rounded model. The
    minitaur's exact rank reads its legs spatial (``mob_tol``); a model whose loops close
    only to a rounding floor (``closes``) has near-zero singular values whose exact count
    depends on the scaling of its rows (the references disagree there), so only the
    mobility within tolerance is pinned."""
    exp = URDF_EXPECTED.get(name) or MJCF_EXPECTED[name]
    if "mob_tol" in exp:
        return exp["mob"], exp["mob_tol"][1], True
    return exp["mob"], exp["mob"], exp.get("closes", CLOSED) <= CLOSED


@pytest.mark.parametrize("name", [*FULL_ONLY, *MJCF_ROBOTS])
def test_new_corpus_robot_loads_right_or_refuses_in_one_line(name):
    path = model_path(name)
    try:
        mech = rsrkit.load(path)
    except RsrkitError as exc:
        assert name not in LOADS_TODAY, f"{name} no longer loads: {exc}"
        text = str(exc)
        assert "\n" not in text.strip(), text
        assert path.name in text, text
        return
    report = mobility(mech)
    exact, within, pinned = _hand_count(name)
    assert report.near.mobility == within
    if pinned:
        assert report.mobility == exact
    assert report.mobility <= report.near.mobility
    assert bool(report.warnings) == (report.mobility != report.near.mobility)


@pytest.mark.parametrize(
    "name",
    ["menagerie_i2rt_yam", "menagerie_arx_l5", "menagerie_franka_hand"],
)
def test_a_driven_finger_leads_its_equality_as_mujoco_holds_it(name):
    """The gripper's actuator drives joint1 of the fingers' joint equality (YAM, ARX L5)
    or a fixed tendon over both fingers (Franka): rsrkit drives the finger the
    other follows, and its answer satisfies MuJoCo's own equalities (efc_pos: the
    coupling and the grippers' loops) with that finger where it was asked to be."""
    import mujoco
    import numpy as np

    from .reference.closure import load_mjcf_reference, mjcf_residual

    path = model_path(name)
    mech = rsrkit.load(path)
    ref = load_mjcf_reference(path)
    (coupling,) = mech.couplings
    assert coupling.leader in mech.actuation.motors
    motors = mech.motor_values(mech.q0)
    k = list(mech.actuation.motors).index(coupling.leader)
    lo, hi = mech.motor_bounds
    motors[k] = lo[k] + 0.3 * (hi[k] - lo[k])
    sol = mech.forward_kinematics(motors)
    qpos = ref.model.qpos0.copy()
    model = mech.model
    for j in range(1, model.njoints):
        adr = ref.model.jnt_qposadr[
            mujoco.mj_name2id(ref.model, mujoco.mjtObj.mjOBJ_JOINT, model.names[j])
        ]
        qpos[adr] = sol.q[model.joints[j].idx_q]
    assert np.max(np.abs(mjcf_residual(ref, qpos))) < 1e-12
    assert sol.q[model.joints[model.getJointId(coupling.leader)].idx_q] == motors[k]
