"""``rsrkit convert`` writes Menagerie's ToddlerBot, a CAD-rounded MJCF file, as a model
folder (tests/data/robots_mjcf/menagerie_toddlerbot_2xc, in the repository).

Its published numbers (8 decimals) leave the neck's parallel linkage open at ``qpos0`` by
their last digit: the front rod's connects by (-3, 0, 2) x 1e-8 m (3.6e-8 m), the back
rod's by 1e-8 m, as the file's decimals add up (exactly, here) and as MuJoCo computes it
(``efc_pos``). The folder must be that mechanism, as open as the file, no more and no less:
convert's check once asked the written loops to close to 1e-9 m, which the source does
not, and refused the robot ("the written folder's loops are 3.61e-08 open"). The written
folder is checked against MuJoCo on the source file, not against rsrkit's own reading.

Its mobility: 38 (docs/robot_corpus.md) by MuJoCo's equality Jacobian, whose 13th singular
value is set by the last printed digit; rsrkit dof counted that digit (37) until its rank
threshold followed the model's closure tolerance (1e-6 here). About 7 s, most
of it the conversion (one per xdist worker): a module for tests/slow.py's SLOW_MODULES.
"""

from __future__ import annotations

import contextlib
import io
import xml.etree.ElementTree as ET
from decimal import Decimal
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.io.mechanism_check import SAME_TOLERANCE, check_same_mechanism
from rsrkit.core.io.mjcf import composite_parts, load_mjcf
from rsrkit.core.io.urdf_writer import mechanism_folder_text
from rsrkit.errors import ModelFormatError

from .test_cad_tolerance import TODDLERBOT

mujoco = pytest.importorskip("mujoco")

#: Round-off of a gap between two points about 0.5 m from the origin (64 ulps there): far
#: below the file's last digit (1e-8 m) that the gaps are, and no last bits of a float.
ROUNDOFF = 64 * float(np.spacing(0.5))

#: Each rod's end, on the rod and on the neck (``neck_yaw_link``): site1, site2, the
#: bodies from the neck to site1's.
RODS = {
    "front": ("closing_neck_pitch_front_1", "closing_neck_pitch_front_2", "neck_rod"),
    "back": ("closing_neck_pitch_back_1", "closing_neck_pitch_back_2", "neck_rod_2"),
}


def _decimal_gaps() -> dict[str, tuple[Decimal, ...]]:
    """site1 - site2 at qpos0 from the file's text, in exact decimals: at qpos0 every
    frame from the neck to the rods is unturned (quat 1 0 0 0, joints at 0), so site1's
    position in the neck's frame is the sum of the ``pos`` of head, plate, rod and site."""
    root = ET.parse(TODDLERBOT).getroot()
    by_name = {e.get("name"): e for e in root.iter() if e.tag in ("body", "site")}

    def pos(name: str) -> tuple[Decimal, ...]:
        element = by_name[name]
        assert element.get("quat", "1 0 0 0") == "1 0 0 0" or element.tag == "site"
        return tuple(Decimal(x) for x in element.get("pos", "0 0 0").split())

    gaps = {}
    for rod, (site1, site2, body) in RODS.items():
        chain = [pos(n) for n in ("head", "neck_pitch_plate", body, site1)]
        end = tuple(sum(c[i] for c in chain) for i in range(3))
        gaps[rod] = tuple(e - s for e, s in zip(end, pos(site2), strict=True))
    return gaps


def _qpos(m, mech: rsrkit.Mechanism, q: np.ndarray) -> np.ndarray:
    """MuJoCo's qpos of rsrkit's q, joint by joint by name (quaternions w x y z)."""
    qpos = np.array(m.qpos0)
    model = mech.model
    for j in range(1, model.njoints):
        joint = model.joints[j]
        adr = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, model.names[j])]
        value = q[joint.idx_q : joint.idx_q + joint.nq]
        if joint.nq == 7:
            value = np.concatenate([value[:3], value[6:], value[3:6]])
        qpos[adr : adr + joint.nq] = value
    return qpos


def _connect_rows(m, d) -> np.ndarray:
    """MuJoCo's connect rows (efc_pos: site1 - site2, world), one row of 3 per connect,
    in the file's order."""
    rows = np.flatnonzero(d.efc_type[: d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
    n = sum(int(m.eq_type[k]) == int(mujoco.mjtEq.mjEQ_CONNECT) for k in range(m.neq))
    return np.array(d.efc_pos[rows[: 3 * n]]).reshape(n, 3)


def _site1_joint(m, k: int) -> str:
    """The joint of the body that carries connect k's site1 (the rod's hinge)."""
    body = m.site_bodyid[m.eq_obj1id[k]]
    return mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, m.body_jntadr[body])


@pytest.fixture(scope="module")
def converted(tmp_path_factory) -> tuple[int, str, Path]:
    """``rsrkit convert TODDLERBOT OUT``: (exit code, stderr, OUT)."""
    out = tmp_path_factory.mktemp("toddlerbot") / "out"
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        rc = main(["convert", str(TODDLERBOT), str(out)])
    return rc, err.getvalue(), out


@pytest.fixture(scope="module")
def written(converted) -> rsrkit.Mechanism:
    """The folder ``rsrkit convert`` wrote, loaded."""
    rc, err, out = converted
    assert rc == 0, err
    return rsrkit.load(out)


def test_convert_accepts_it(converted):
    rc, err, out = converted
    assert (rc, err) == (0, "")
    assert sorted(p.name for p in out.iterdir()) == ["robot.urdf", "robot.yaml"]


def test_the_published_digits_leave_the_neck_open_by_their_last_one():
    """The reference the others stand on: the file's decimals, added exactly, are MuJoCo's
    own loop rows at qpos0, both connects of a rod alike (two points of one hinge)."""
    gaps = _decimal_gaps()
    assert gaps["front"] == (Decimal("-3E-8"), 0, Decimal("2E-8"))
    assert gaps["back"] == (0, 0, Decimal("-1E-8"))
    m = mujoco.MjModel.from_xml_path(str(TODDLERBOT))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    rows = _connect_rows(m, d)
    expected = [gaps["front"], gaps["front"], gaps["back"], gaps["back"]]  # file order
    np.testing.assert_allclose(rows, np.array(expected, dtype=float), rtol=0, atol=ROUNDOFF)


def test_convert_writes_it_as_open_as_the_file(written):
    """At the written folder's home the neck's loops are open by the file's last digits,
    each connect as MuJoCo has it on the source file (the same vector, world frame), and
    the folder's loop residual is the front rod's sqrt(13) x 1e-8 m: nothing was lost
    or closed in writing."""
    m = mujoco.MjModel.from_xml_path(str(TODDLERBOT))
    d = mujoco.MjData(m)
    d.qpos[:] = _qpos(m, written, written.q0)
    mujoco.mj_forward(m, d)
    theirs = {_site1_joint(m, k): row for k, row in enumerate(_connect_rows(m, d))}
    assert set(theirs) == {"neck_pitch_front", "neck_pitch_back"}
    model, data = written.model, written.model.createData()
    pin.framesForwardKinematics(model, data, written.q0)
    for c in written.closures:  # Pinocchio numbers the connects in its own order
        a, b = (model.frames[model.getFrameId(f)] for f in (c.frame_a, c.frame_b))
        assert model.names[b.parentJoint] == "neck_yaw_driven"
        ours = (
            data.oMf[model.getFrameId(c.frame_a)].translation
            - data.oMf[model.getFrameId(c.frame_b)].translation
        )
        np.testing.assert_allclose(ours, theirs[model.names[a.parentJoint]], rtol=0, atol=ROUNDOFF)
    front = float(np.linalg.norm([float(x) for x in _decimal_gaps()["front"]]))
    assert written.loop_residual(written.q0) == pytest.approx(front, rel=0, abs=ROUNDOFF)
    assert front == pytest.approx(np.sqrt(13) * 1e-8, rel=1e-8)


def test_the_written_folder_moves_as_mujoco_moves_the_file(written):
    """FK of the written folder with its motors moved from home (inward from a limit):
    MuJoCo's equality rows on the source file hold to the folder's closure tolerance, and
    every body is where MuJoCo puts it (1e-9 m, 1e-9 in the rotation matrix)."""
    home = written.motor_values(written.q0)
    _, hi = written.motor_bounds
    sol = written.forward_kinematics(home + np.where(home + 0.02 > hi, -0.02, 0.02))
    m = mujoco.MjModel.from_xml_path(str(TODDLERBOT))
    d = mujoco.MjData(m)
    d.qpos[:] = _qpos(m, written, sol.q)
    mujoco.mj_forward(m, d)
    rows = np.flatnonzero(d.efc_type[: d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
    assert np.abs(d.efc_pos[rows]).max() < written.tolerance * written.scale
    model, data = written.model, written.model.createData()
    pin.framesForwardKinematics(model, data, sol.q)
    compared = 0
    for b in range(1, m.nbody):
        body = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b)
        if not model.existFrame(body, pin.FrameType.BODY):
            continue  # a jointless body Pinocchio merges into its parent
        placement = data.oMf[model.getFrameId(body, pin.FrameType.BODY)]
        assert np.abs(placement.translation - d.xpos[b]).max() < 1e-9, body
        assert np.abs(placement.rotation - d.xmat[b].reshape(3, 3)).max() < 1e-9, body
        compared += 1
    assert compared > 40


class _OneLoopMoreOpen:
    """A written mechanism whose loop ``k`` reads ``extra`` more open than it is (its
    first row moved away from zero by ``extra``: its gap grows by at most that)."""

    def __init__(self, mech: rsrkit.Mechanism, k: int, extra: float):
        self._mech, self._k, self._extra = mech, k, extra

    def __getattr__(self, name: str):
        return getattr(self._mech, name)

    @property
    def closed_loop(self):
        cl = self._mech.closed_loop
        first = sum(c.rows for c in cl.closures[: self._k])

        def loop_residual(q: np.ndarray) -> np.ndarray:
            rows = cl.solver.loop_residual(q).copy()
            rows[first] += np.copysign(self._extra, rows[first])
            return rows

        solver = SimpleNamespace(
            loop_residual=loop_residual, coupling_residual=cl.solver.coupling_residual
        )
        return SimpleNamespace(closures=cl.closures, solver=solver)


def _gaps_at_home(mech) -> list[float]:
    cl = mech.closed_loop
    rows, start, gaps = cl.solver.loop_residual(mech.q0), 0, []
    for c in cl.closures:
        block = rows[start : start + c.rows].reshape(-1, 3)
        gaps.append(float(np.sqrt((block * block).sum(axis=1)).max()))
        start += c.rows
    return gaps


def test_the_check_holds_the_folder_to_the_source_not_to_its_tolerance(written):
    """The check passes the faithful folder, and refuses one whose most open loop is 2e-9
    m more open than the source's, although that is far inside the 5.6e-7 m the robot
    closes to (its tolerance 1e-6 of its 0.56 m size): the bound is the source's own
    residual plus 1e-9, not the closure tolerance."""
    source = load_mjcf(TODDLERBOT)
    slices = mechanism_folder_text(source, part_names=composite_parts(TODDLERBOT)).q_slices
    assert check_same_mechanism(source, written, slices, "toddlerbot") >= 1
    extra = 2 * SAME_TOLERANCE
    assert extra < 1e-2 * source.tolerance * source.scale
    gaps = _gaps_at_home(written)
    widest = int(np.argmax(gaps))
    more_open = _OneLoopMoreOpen(written, widest, extra)
    with pytest.raises(
        ModelFormatError, match=r"loop .* is 3\.8\d*e-08 open .*source's is 3\.61e-08"
    ):
        check_same_mechanism(source, more_open, slices, "toddlerbot")  # type: ignore[arg-type]


def test_a_loop_written_wrongly_does_not_hide_under_a_wider_one(written):
    """Each loop is held to its own gap in the source: a less open loop (the back rod's,
    1e-8 m at home) written 2e-8 m more open is refused, although the largest gap of all
    (the front rod's 3.6e-8 m) is unchanged."""
    source = load_mjcf(TODDLERBOT)
    slices = mechanism_folder_text(source, part_names=composite_parts(TODDLERBOT)).q_slices
    gaps = _gaps_at_home(written)
    widest = max(gaps)
    k = min((g, i) for i, g in enumerate(gaps) if g > 0.0)[1]
    assert gaps[k] + 2e-8 < widest
    hidden = _OneLoopMoreOpen(written, k, 2e-8)
    with pytest.raises(ModelFormatError, match=r"loop .* is 2\.8\d*e-08 open .*source's is 1e-08"):
        check_same_mechanism(source, hidden, slices, "toddlerbot")  # type: ignore[arg-type]


#: The last digit of the neck's four site2 positions, moved by at most 3e-8 m so that the
#: rods close exactly at qpos0 (another rounding of the same design).
REROUNDED = {
    '"closing_neck_pitch_front_2" pos="0.00724444 -0.004 0.0169411"': (
        '"closing_neck_pitch_front_2" pos="0.00724441 -0.004 0.01694112"'
    ),
    '"closing_neck_pitch_front_2_z" pos="0.00724444 0.096 0.0169411"': (
        '"closing_neck_pitch_front_2_z" pos="0.00724441 0.096 0.01694112"'
    ),
    '"closing_neck_pitch_back_2" pos="-0.00724444 -0.004 0.0130589"': (
        '"closing_neck_pitch_back_2" pos="-0.00724444 -0.004 0.01305889"'
    ),
    '"closing_neck_pitch_back_2_z" pos="-0.00724444 0.096 0.0130589"': (
        '"closing_neck_pitch_back_2_z" pos="-0.00724444 0.096 0.01305889"'
    ),
}


def _equality_jacobian_at_qpos0(m) -> tuple[float, np.ndarray]:
    """(largest |efc_pos| of the equalities, their efc_J's singular values relative to the
    largest) at qpos0: MuJoCo's own analytic rows, no rsrkit, no Pinocchio."""
    m.opt.jacobian = mujoco.mjtJacobian.mjJAC_DENSE
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    rows = np.flatnonzero(d.efc_type[: d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
    assert rows.size == 4 * 3 + 9  # four connects, nine gear couplings
    jac = np.array(d.efc_J[: d.nefc * m.nv]).reshape(d.nefc, m.nv)[rows]
    s = np.linalg.svd(jac, compute_uv=False)
    return float(np.abs(d.efc_pos[rows]).max()), s / s[0]


def test_the_38th_freedom_is_hidden_only_by_the_last_printed_digit():
    """Mobility 38 (docs/robot_corpus.md's hand count: 50 - 21 + 9) by MuJoCo's equality
    Jacobian: rank 12 at qpos0, the 12th singular value 1.1e-2 of the largest and the
    13th below 1e-7, at the size of the 3e-8 m the published digits leave open; move the
    last digit of four site positions (at most 3e-8 m) and the loops close to 1e-16 while
    the 13th value falls to below 1e-9 (2.7e-10), the 12th unchanged. A constraint that
    a rounding of the 8th decimal makes or unmakes is no constraint of the robot: its
    neck's linkage moves (the motor neck_pitch_act drives it, rsrkit's FK and MuJoCo
    agree), as rsrkit's mobility within its closure tolerance is (test_corpus_rsrkit)."""
    text = TODDLERBOT.read_text(encoding="utf-8")
    gap, published = _equality_jacobian_at_qpos0(mujoco.MjModel.from_xml_path(str(TODDLERBOT)))
    for old, new in REROUNDED.items():
        assert text.count(old) == 1
        text = text.replace(old, new)
    closed, rerounded = _equality_jacobian_at_qpos0(mujoco.MjModel.from_xml_string(text))
    assert 2e-8 < gap < 4e-8 and closed < ROUNDOFF
    assert published[11] > 1e-2 and rerounded[11] == pytest.approx(published[11], rel=1e-6)
    assert 1e-9 < published[12] < 1e-7  # counted by an exact rank (1e-9), not at 1e-7
    assert rerounded[12] < 1e-9  # counted by neither
    nv = 50
    assert nv - np.count_nonzero(published > 1e-7) == nv - np.count_nonzero(rerounded > 1e-9)
    assert nv - np.count_nonzero(rerounded > 1e-9) == 38


def test_rsrkit_dof_reports_the_mobility_mujoco_counts(written):
    from rsrkit.core.analysis.mobility import mobility

    report = mobility(written)
    assert (report.mobility, report.warnings) == (38, ())
