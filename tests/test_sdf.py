"""rsrkit.core.io.sdf: SDF (example-robot-data's Cassie files) to URDF + loop sidecar.

Checked with Pinocchio, numpy and scipy only: the URDF builds, every SDF link sits at its SDF
pose and every joint axis where the SDF puts it, the loops close at the SDF's reference pose,
there are as many loops of each type as the SDF's joint graph has, the mobility matches a
hand count, a random motor setting closes, and malformed files fail with ModelFormatError.

Mobility hand counts (fixed root link; Grübler-Kutzbach, each loop with its own order)
-------------------------------------------------------------------------------------
M = nv - sum of the loop orders, where a loop's order is the number of independent
constraints it adds: a spatial weld ('6d') 6, a planar weld (all revolute axes parallel,
sliders perpendicular to them) 3, a spatial ball loop ('3d') 3, and a ball loop whose
revolutes are all parallel 2 (the point cannot leave their common plane, so one of its three
rows is identically zero). Per leg, the right leg mirroring the left:

- cassie.sdf, nv = 42 = 2 x 21: rotors roll/yaw/pitch/knee/foot-ip (5), outputs *-op (5),
  pitch-rod ball in the tree (3 revolutes), knee-spring, knee-shin, shin-tarsus,
  achilles-spring, tarsus-crank, crank-rod (6), and the loop joints tarsus-spring (R) and
  shin-spring (P) on copies (2).
  knee-spring loop {knee-spring-joint, knee-shin-joint: both along (0.0008, -1, 0);
  shin-spring slider along (-0.71, 0, -0.71), perpendicular to 6e-4 rad}: planar weld, 3.
  achilles loop {pitch-rod ball, achilles-spring (tilted 4.5 deg), tarsus-spring,
  shin-tarsus, knee-shin, knee-op}: spatial weld, 6.
  foot loop {tarsus-crank, crank-rod, foot-op: all along -y; plantar-foot ball}: 2.
  M = 42 - 2 x (3 + 6 + 2) = 20, of which 10 are the rotors: SDF gearboxes are couplings
  (recorded in ``couplings``), not loops, so nothing ties a rotor to its output here.
  The knee-spring loop is 3 joints against 3 constraints, rigid; but its slider is, to the
  file's 5 digits, perpendicular to the line through its two pivots, a shaky (first-order
  mobile) configuration: its singular value is 3.7e-6 (left) and 2.8e-7 (right) of the
  largest, counted as rank by the 1e-8 threshold below; the near-null motion is the knee
  spring deflection (knee-spring-joint = knee-shin-joint, as in the SRDF's standing pose).
- cassie_v2.sdf, nv = 22 = 2 x 11 (roll/yaw/pitch/knee-op, knee-shin, shin-tarsus,
  tarsus-spring, achilles-spring, tarsus-crank, crank-rod, foot-op).
  achilles loop cut at the pitch-rod ball {knee-op, knee-shin, shin-tarsus along -y;
  tarsus-spring, achilles-spring tilted 4.5 deg}: spatial ball, 3. foot loop: 2.
  M = 22 - 2 x (3 + 2) = 12.
- cassie_reduced.sdf, nv = 23 = 1 (the 'static' slider from world) + 2 x 11: as v2, but the
  plantar rod's frame is yawed by 0.1 rad, so crank-rod's axis (0.0998, -0.995, 0) leaves
  the foot's plane: foot loop spatial ball, 3. M = 23 - 2 x (3 + 3) = 11: the foot linkage
  is locked (3 revolutes against 3 constraints), foot-op cannot be driven.
- cassie_simple.sdf, nv = 29 = 1 + 2 x 14 (v2's 11 with the pitch-rod ball in the tree as 3
  revolutes; achilles-spring is the loop joint on a copy of the rod): achilles loop spatial
  weld, 6; foot loop spatial ball (yawed plantar rod as in reduced), 3. M = 29 - 18 = 11.
- cassie_wo_gearbox_spring.sdf, nv = 29 = 1 + 2 x 14 (pitch-rod ball in the tree;
  tarsus-spring the loop joint on a copy of the heel spring): achilles loop spatial weld, 6;
  foot loop (plantar rod not yawed) 2. M = 29 - 2 x 8 = 13.
"""

from __future__ import annotations

import json
import math
import os
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from scipy.optimize import least_squares

from rsrkit.core.io.known_robots import KNOWN_MOTORS
from rsrkit.core.io.sdf import (
    SdfConversion,
    read_sdf,
    with_motors,
    write_model_folder,
)
from rsrkit.errors import ModelFormatError

from .robot_corpus import CASSIE_DIR

pytestmark = pytest.mark.skipif(
    not CASSIE_DIR.is_dir(), reason=f"example-robot-data's Cassie not found at {CASSIE_DIR}"
)

#: Relative SVD threshold of the numerical rank. The finite-difference Jacobian's noise floor
#: is ~1e-11 of its largest singular value; the smallest genuine ones are 2.8e-7 (cassie.sdf's
#: shaky knee-spring loop) and 5e-5 (the yawed foot linkage).
RANK_TOL = 1e-8

#: Cassie's motors: SDF carries none, the table of known robots gives them.
CASSIE_MOTORS = KNOWN_MOTORS["cassie"]
FOOT_LOCKED = tuple(m for m in CASSIE_MOTORS if not m.endswith("foot-op"))


def _sides(**loops: str) -> dict[str, str]:
    return {f"{side}-{name}": t for name, t in loops.items() for side in ("left", "right")}


#: Per file: the loop joints and their types, nv, the hand count above, the motors that can
#: be held independently, the number of gearbox couplings.
CASES = {
    "cassie.sdf": dict(
        loops=_sides(**{"tarsus-spring-joint": "6d", "shin-spring-joint": "6d",
                        "plantar-foot-joint": "3d"}),
        nv=42, mobility=20, motors=CASSIE_MOTORS, couplings=10,
    ),
    "cassie_v2.sdf": dict(
        loops=_sides(**{"pitch-rod-joint": "3d", "plantar-foot-joint": "3d"}),
        nv=22, mobility=12, motors=CASSIE_MOTORS, couplings=0,
    ),
    "cassie_reduced.sdf": dict(
        loops=_sides(**{"pitch-rod-joint": "3d", "plantar-foot-joint": "3d"}),
        nv=23, mobility=11, motors=FOOT_LOCKED, couplings=0,
    ),
    "cassie_simple.sdf": dict(
        loops=_sides(**{"achilles-spring-joint": "6d", "plantar-foot-joint": "3d"}),
        nv=29, mobility=11, motors=FOOT_LOCKED, couplings=0,
    ),
    "cassie_wo_gearbox_spring.sdf": dict(
        loops=_sides(**{"tarsus-spring-joint": "6d", "plantar-foot-joint": "3d"}),
        nv=29, mobility=13, motors=CASSIE_MOTORS, couplings=0,
    ),
}  # fmt: skip


# ---------------------------------------------------------------------------------------------
# helpers


class Built:
    """A conversion with its Pinocchio model and loop residuals."""

    def __init__(self, conv: SdfConversion):
        self.conv = conv
        self.model = pin.buildModelFromXML(conv.urdf_xml)
        self.data = self.model.createData()
        self.frames = [
            (self.model.getFrameId(a), self.model.getFrameId(b), t) for a, b, t in conv.loops
        ]
        for (ia, ib, _), (a, b, _) in zip(self.frames, conv.loops, strict=True):
            assert ia < self.model.nframes and ib < self.model.nframes, (a, b)

    def q_of(self, values: dict[str, float]) -> np.ndarray:
        q = pin.neutral(self.model)
        for name, value in values.items():
            j = self.model.joints[self.model.getJointId(name)]
            assert j.nq == 1, name
            q[j.idx_q] = value
        return q

    def residual(self, q: np.ndarray) -> np.ndarray:
        pin.framesForwardKinematics(self.model, self.data, q)
        out = []
        for ia, ib, t in self.frames:
            A, B = self.data.oMf[ia], self.data.oMf[ib]
            out.append(A.translation - B.translation if t == "3d" else pin.log6(A.actInv(B)).vector)
        return np.concatenate(out)

    def gaps(self, q: np.ndarray) -> tuple[float, float]:
        """Largest position gap [m] and largest orientation gap of the 6d loops [rad]."""
        pin.framesForwardKinematics(self.model, self.data, q)
        dp, dr = 0.0, 0.0
        for ia, ib, t in self.frames:
            A, B = self.data.oMf[ia], self.data.oMf[ib]
            dp = max(dp, float(np.linalg.norm(A.translation - B.translation)))
            if t == "6d":
                dr = max(dr, float(np.linalg.norm(pin.log3(A.rotation.T @ B.rotation))))
        return dp, dr

    def jacobian(self, q: np.ndarray, eps: float = 1e-6) -> np.ndarray:
        """d residual / d v by central differences through pin.integrate."""
        nv = self.model.nv
        J = np.zeros((self.residual(q).size, nv))
        for i in range(nv):
            dv = np.zeros(nv)
            dv[i] = eps
            plus = self.residual(pin.integrate(self.model, q, dv))
            minus = self.residual(pin.integrate(self.model, q, -dv))
            J[:, i] = (plus - minus) / (2 * eps)
        return J

    def v_index(self, name: str) -> int:
        return self.model.joints[self.model.getJointId(name)].idx_v


def rank(J: np.ndarray, scale: float | None = None) -> int:
    s = np.linalg.svd(J, compute_uv=False)
    top = scale if scale is not None else (s[0] if s.size else 0.0)
    return int((s > RANK_TOL * top).sum())


@pytest.fixture(scope="module", params=sorted(CASES))
def cassie(request) -> tuple[str, Built]:
    return request.param, Built(read_sdf(CASSIE_DIR / request.param))


def _sdf_pose(elem: ET.Element | None) -> pin.SE3:
    """An SDF 1.6 <pose> without frame attribute: 'x y z roll pitch yaw'."""
    if elem is None or not (elem.text or "").strip():
        return pin.SE3.Identity()
    v = [float(x) for x in elem.text.split()]
    return pin.SE3(pin.rpy.rpyToMatrix(*v[3:]), np.array(v[:3]))


# ---------------------------------------------------------------------------------------------
# Cassie


def test_builds_with_the_sdf_loops(cassie):
    name, b = cassie
    case = CASES[name]
    conv = b.conv
    assert b.model.nv == b.model.nq == case["nv"]
    assert dict(zip(conv.loop_joints, (t for *_, t in conv.loops), strict=True)) == case["loops"]
    for (a, bb, _), joint in zip(conv.loops, conv.loop_joints, strict=True):
        assert (a, bb) == (f"closedloop_{joint}_A", f"closedloop_{joint}_B")
    assert len(conv.couplings) == case["couplings"]
    assert set(conv.reference_q) == {
        b.model.names[j] for j in range(1, b.model.njoints) if b.model.joints[j].nv == 1
    }
    assert all(v == 0.0 for v in conv.reference_q.values())
    assert conv.motors == ()  # the Cassie SDFs have no transmission elements


def test_coordinates_against_pinocchios_sdf_parser():
    """Pinocchio's C++ SDF parser gives cassie.sdf nq = 62 (its unittest/sdf.cpp): every
    joint a joint, gearboxes as revolutes, balls as spherical joints (nq 4). Ours has 42:
    no gearbox joints (10), the two ball loop joints as 3d loops (2 x 4) and the two ball
    tree joints as three revolutes (2 x (4 - 3))."""
    model = ET.parse(CASSIE_DIR / "cassie.sdf").getroot().find("model")
    types = [j.get("type") for j in model.findall("joint")]
    pinocchio_nq = sum(4 if t == "ball" else 1 for t in types)
    assert pinocchio_nq == 62
    conv = read_sdf(CASSIE_DIR / "cassie.sdf")
    ball_loops = sum(t == "3d" for *_, t in conv.loops)
    ball_tree = types.count("ball") - ball_loops
    ours = pinocchio_nq - types.count("gearbox") - 4 * ball_loops - ball_tree
    assert ours == 42 == pin.buildModelFromXML(conv.urdf_xml).nq


def test_loop_count_is_the_sdf_graph_cycle_count(cassie):
    """Independent count: kinematic joints minus the spanning tree's edges (bodies - 1)."""
    name, b = cassie
    model = ET.parse(CASSIE_DIR / name).getroot().find("model")
    joints = [j for j in model.findall("joint") if j.get("type") != "gearbox"]
    bodies = {lk.get("name") for lk in model.findall("link")}
    bodies |= {j.find("parent").text.strip() for j in joints}  # 'world' where used
    assert len(b.conv.loops) == len(joints) - (len(bodies) - 1)
    balls = {j.get("name") for j in joints if j.get("type") == "ball"}
    for joint, (*_, t) in zip(b.conv.loop_joints, b.conv.loops, strict=True):
        assert t == ("3d" if joint in balls else "6d")


def test_links_sit_at_their_sdf_poses(cassie):
    """Every SDF link frame at the reference pose equals its SDF <pose> (model frame; these
    files give link poses without frame attributes), relative to the URDF root."""
    name, b = cassie
    model = ET.parse(CASSIE_DIR / name).getroot().find("model")
    poses = {lk.get("name"): _sdf_pose(lk.find("pose")) for lk in model.findall("link")}
    rooted_at_world = b.model.existFrame("world")
    root = pin.SE3.Identity() if rooted_at_world else poses["pelvis"]
    pin.framesForwardKinematics(b.model, b.data, b.q_of(dict(b.conv.reference_q)))
    for link, X in poses.items():
        got = b.data.oMf[b.model.getFrameId(link)]
        want = root.actInv(X)
        assert np.allclose(got.homogeneous, want.homogeneous, atol=1e-12), link


def test_joint_axes_where_the_sdf_puts_them(cassie):
    """Each one-dof SDF joint moves its child about/along the SDF axis (model frame if
    use_parent_model_frame, else the joint frame: child link pose composed with the joint
    pose), through the SDF joint origin."""
    name, b = cassie
    model = ET.parse(CASSIE_DIR / name).getroot().find("model")
    poses = {lk.get("name"): _sdf_pose(lk.find("pose")) for lk in model.findall("link")}
    root = pin.SE3.Identity() if b.model.existFrame("world") else poses["pelvis"]
    q = b.q_of(dict(b.conv.reference_q))
    pin.computeJointJacobians(b.model, b.data, q)
    pin.framesForwardKinematics(b.model, b.data, q)
    checked = 0
    for j in model.findall("joint"):
        jn, jtype = j.get("name"), j.get("type")
        if jtype not in ("revolute", "prismatic") or not b.model.existJointName(jn):
            continue
        frame = poses[j.find("child").text.strip()] * _sdf_pose(j.find("pose"))
        origin = root.actInv(frame)
        xyz = np.array([float(x) for x in j.find("axis/xyz").text.split()])
        flag = j.find("axis/use_parent_model_frame")
        in_model = flag is not None and flag.text.strip() in ("1", "true")
        axis = root.rotation.T @ (xyz if in_model else frame.rotation @ xyz)
        axis /= np.linalg.norm(axis)
        jid = b.model.getJointId(jn)
        col = pin.getJointJacobian(b.model, b.data, jid, pin.LOCAL_WORLD_ALIGNED)[:, b.v_index(jn)]
        if jtype == "revolute":
            assert np.allclose(col[3:], axis, atol=1e-12), jn
            assert np.allclose(b.data.oMi[jid].translation, origin.translation, atol=1e-12), jn
            assert np.allclose(col[:3], 0, atol=1e-12), jn  # the axis passes through the origin
        else:
            assert np.allclose(col[:3], axis, atol=1e-12) and np.allclose(col[3:], 0), jn
        checked += 1
    assert checked >= 20


def test_loops_close_at_the_reference_pose(cassie):
    _, b = cassie
    dp, dr = b.gaps(b.q_of(dict(b.conv.reference_q)))
    assert dp < 1e-9 and dr < 1e-9, (dp, dr)
    assert dp < 1e-14 and dr < 1e-14  # by construction: both sides come from the same poses


def test_mobility_equals_the_hand_count(cassie):
    """nv - rank of the loop Jacobian (module docstring for the count)."""
    name, b = cassie
    J = b.jacobian(b.q_of(dict(b.conv.reference_q)))
    assert b.model.nv - rank(J) == CASES[name]["mobility"]


def test_motors_independent_where_the_linkage_allows(cassie):
    """Holding the chosen motors removes exactly that many freedoms (the loop Jacobian of the
    other joints keeps the full rank); in the files with the yawed plantar rod foot-op is
    locked by its linkage, so holding it would over-constrain the loops."""
    name, b = cassie
    J = b.jacobian(b.q_of(dict(b.conv.reference_q)))
    scale = np.linalg.svd(J, compute_uv=False)[0]
    full = rank(J, scale)

    def free_rank(motors):
        held = {b.v_index(m) for m in motors}
        return rank(J[:, [i for i in range(b.model.nv) if i not in held]], scale)

    assert free_rank(CASES[name]["motors"]) == full
    if CASES[name]["motors"] != CASSIE_MOTORS:
        assert free_rank(CASSIE_MOTORS) < full


def test_closes_at_random_motor_offsets(cassie):
    """Motors at random offsets (up to 0.1 rad) from the reference, every other coordinate
    solved by scipy's least_squares on the loop residuals: the pose reached is closed."""
    name, b = cassie
    motors = CASES[name]["motors"]
    rng = np.random.default_rng(sorted(CASES).index(name) + 7)
    offsets = dict(zip(motors, rng.uniform(-0.1, 0.1, len(motors)), strict=True))
    q0 = b.q_of({**b.conv.reference_q, **offsets})
    held = {b.v_index(m) for m in motors}
    free = [i for i in range(b.model.nv) if i not in held]
    assert np.linalg.norm(b.residual(q0)) > 1e-3  # the offsets open the loops

    def config(x):
        v = np.zeros(b.model.nv)
        v[free] = x
        return pin.integrate(b.model, q0, v)

    sol = least_squares(
        lambda x: b.residual(config(x)), np.zeros(len(free)), xtol=1e-15, ftol=1e-15, gtol=1e-15
    )
    q = config(sol.x)
    dp, dr = b.gaps(q)
    assert dp < 1e-9 and dr < 1e-9, (dp, dr)
    for m, value in offsets.items():
        assert q[b.model.joints[b.model.getJointId(m)].idx_q] == pytest.approx(value, abs=1e-15)


def test_gearboxes_become_couplings():
    conv = read_sdf(CASSIE_DIR / "cassie.sdf")
    got = {g: (i, o, f) for g, i, o, f in conv.couplings}
    assert got["left-roll-joint"] == ("left-roll-ip", "left-roll-op", pytest.approx(-0.04))
    assert got["right-foot-joint"] == ("right-foot-ip", "right-foot-op", pytest.approx(-0.02))
    assert got["left-knee-joint"][2] == pytest.approx(-0.0625)
    assert not any("-joint" in j and j.endswith(("roll-joint", "foot-joint")) for j in
                   conv.reference_q)  # fmt: skip
    assert any("gearbox 'left-roll-joint'" in n for n in conv.notes)


def test_tree_joints_reproduce_example_robot_data_guidance():
    """example-robot-data's parent guidance for cassie.sdf makes the tarsus-spring joints tree
    joints, so the achilles-spring joints close the loops instead; same mechanism."""
    guidance = [
        f"{s}-{j}"
        for s in ("left", "right")
        for j in ("roll-op", "yaw-op", "pitch-op", "knee-op", "tarsus-spring-joint", "foot-op")
    ]
    b = Built(read_sdf(CASSIE_DIR / "cassie.sdf", tree_joints=guidance))
    assert set(b.conv.loop_joints) == set(
        _sides(**{"achilles-spring-joint": 0, "shin-spring-joint": 0, "plantar-foot-joint": 0})
    )
    q = b.q_of(dict(b.conv.reference_q))
    assert max(b.gaps(q)) < 1e-14
    assert b.model.nv - rank(b.jacobian(q)) == 20
    with pytest.raises(ModelFormatError, match="tree_joints names 'nope'"):
        read_sdf(CASSIE_DIR / "cassie.sdf", tree_joints=["nope"])


def test_meshes_resolve_to_files(cassie):
    name, b = cassie
    root = ET.fromstring(b.conv.urdf_xml)
    meshes = [m.get("filename") for m in root.iter("mesh")]
    assert meshes and all(Path(f).is_absolute() and Path(f).is_file() for f in meshes)
    assert not any("not resolved" in n for n in b.conv.notes)
    if name == "cassie.sdf":
        geom = pin.buildGeomFromUrdfString(b.model, b.conv.urdf_xml, pin.GeometryType.COLLISION)
        assert geom.ngeoms > 0


def test_known_motors_are_keyed_by_the_model_name_the_files_carry():
    """Every Cassie file's ``<model name>`` finds its motors in the table of known robots,
    one-dof joints of each conversion."""
    for name in CASES:
        model = ET.parse(CASSIE_DIR / name).getroot().find("model")
        assert model.get("name") in KNOWN_MOTORS, name
        conv = read_sdf(CASSIE_DIR / name)
        assert set(KNOWN_MOTORS[model.get("name")]) <= set(conv.reference_q), name
    assert len(CASSIE_MOTORS) == 10 and len(set(CASSIE_MOTORS)) == 10


def test_with_motors_and_write_model_folder(tmp_path):
    conv = with_motors(read_sdf(CASSIE_DIR / "cassie.sdf"), CASSIE_MOTORS)
    assert conv.motors == CASSIE_MOTORS and len(CASSIE_MOTORS) == 10
    folder = write_model_folder(conv, tmp_path / "cassie")
    assert sorted(p.name for p in folder.iterdir()) == ["robot.urdf", "robot.yaml"]
    # the file holds the canonical form (tests/test_sdf_written.py checks its geometry)
    written = (folder / "robot.urdf").read_text(encoding="utf-8")
    assert written == conv.written_urdf_xml() != conv.urdf_xml
    lines = dict(line.split(": ", 1) for line in (folder / "robot.yaml").read_text().splitlines())
    assert json.loads(lines["closed_loop"]) == [[a, b] for a, b, _ in conv.loops]
    assert json.loads(lines["type"]) == [t for *_, t in conv.loops]
    assert json.loads(lines["name_mot"]) == list(CASSIE_MOTORS)
    # rewriting replaces the files in place and leaves no temporary file behind
    write_model_folder(with_motors(conv, CASSIE_MOTORS[:2]), folder)
    assert sorted(p.name for p in folder.iterdir()) == ["robot.urdf", "robot.yaml"]
    assert '["left-roll-op", "left-yaw-op"]' in (folder / "robot.yaml").read_text()
    with pytest.raises(ModelFormatError, match="not one-dof joints"):
        with_motors(conv, ["left-roll-joint"])  # a gearbox: not in the URDF


# ---------------------------------------------------------------------------------------------
# a four-bar written in SDF 1.6 and again in SDF 1.7 frame semantics


def _four_bar_16(transmission: bool = False) -> str:
    """Planar four-bar in the xz plane, revolute axes along y. Crank a pivots at O, coupler b
    at B = (0, 0, 1), rocker c at D = (2, 0, 0); the loop joint 'jl' joins b to c at
    C = (2, 0, 1.5). Link frames rotated on purpose; jb's axis given in its joint frame."""
    Rb = pin.rpy.rpyToMatrix(0.4, 0.5, 0.0)
    axis_b = " ".join(repr(float(x)) for x in Rb.T @ np.array([0.0, 1.0, 0.0]))
    tr = '<transmission name="t"><joint name="ja"/></transmission>' if transmission else ""
    return f"""<?xml version="1.0"?>
<sdf version="1.6"><model name="fourbar">
  <link name="base"><inertial><mass>1</mass></inertial></link>
  <link name="a"><pose>0 0 0 0 0 0</pose>
    <inertial><pose>0 0 0.5 0 0 0</pose><mass>0.5</mass>
      <inertia><ixx>0.1</ixx><iyy>0.1</iyy><izz>0.01</izz></inertia></inertial>
    <visual name="av"><geometry><mesh><uri>meshes/part.stl</uri></mesh></geometry></visual>
  </link>
  <link name="b"><pose>0 0 1 0.4 0.5 0</pose><inertial><mass>0.5</mass></inertial></link>
  <link name="c"><pose>2 0 0 0 0 0.3</pose><inertial><mass>0.5</mass></inertial></link>
  <joint name="ja" type="revolute"><parent>base</parent><child>a</child>
    <axis><xyz>0 1 0</xyz><use_parent_model_frame>1</use_parent_model_frame></axis></joint>
  <joint name="jc" type="revolute"><parent>base</parent><child>c</child>
    <axis><xyz>0 1 0</xyz><use_parent_model_frame>true</use_parent_model_frame>
      <limit><lower>-1</lower><upper>1</upper></limit></axis></joint>
  <joint name="jb" type="revolute"><parent>a</parent><child>b</child>
    <axis><xyz>{axis_b}</xyz></axis></joint>
  <joint name="jl" type="revolute"><pose>0 0 1.5 0 0 0</pose><parent>b</parent><child>c</child>
    <axis><xyz>0 1 0</xyz><use_parent_model_frame>1</use_parent_model_frame></axis></joint>
  {tr}
</model></sdf>
"""


FOUR_BAR_17 = f"""<?xml version="1.0"?>
<sdf version="1.7"><model name="fourbar">
  <frame name="tip" attached_to="a"><pose relative_to="a">0 0 1 0 0 0</pose></frame>
  <link name="base"><inertial><mass>1</mass></inertial></link>
  <link name="a"><pose relative_to="__model__">0 0 0 0 0 0</pose>
    <inertial><pose>0 0 0.5 0 0 0</pose><mass>0.5</mass>
      <inertia><ixx>0.1</ixx><iyy>0.1</iyy><izz>0.01</izz></inertia></inertial>
  </link>
  <link name="b"><pose relative_to="tip" degrees="true">0 0 0 {math.degrees(0.4)!r}
    {math.degrees(0.5)!r} 0</pose><inertial><mass>0.5</mass></inertial></link>
  <link name="c"><pose relative_to="jc" rotation_format="quat_xyzw">0 0 0 0 0
    {math.sin(0.15)!r} {math.cos(0.15)!r}</pose><inertial><mass>0.5</mass></inertial></link>
  <joint name="ja" type="revolute"><parent>base</parent><child>a</child>
    <axis><xyz expressed_in="tip">0 1 0</xyz></axis></joint>
  <joint name="jc" type="revolute"><pose relative_to="base">2 0 0 0 0 0</pose>
    <parent>base</parent><child>c</child>
    <axis><xyz expressed_in="__model__">0 1 0</xyz>
      <limit><lower>-1</lower><upper>1</upper></limit></axis></joint>
  <joint name="jb" type="revolute"><parent>a</parent><child>b</child>
    <axis><xyz expressed_in="__model__">0 1 0</xyz></axis></joint>
  <joint name="jl" type="revolute"><pose relative_to="__model__">2 0 1.5 0 0 0</pose>
    <parent>b</parent><child>c</child>
    <axis><xyz expressed_in="__model__">0 1 0</xyz></axis></joint>
</model></sdf>
"""


def _write(tmp_path: Path, text: str, name: str = "robot.sdf") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_four_bar_same_in_sdf_16_and_17(tmp_path):
    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes" / "part.stl").write_bytes(b"solid x\nendsolid x\n")
    b16 = Built(read_sdf(_write(tmp_path, _four_bar_16(transmission=True), "a.sdf")))
    b17 = Built(read_sdf(_write(tmp_path, FOUR_BAR_17, "b.sdf")))
    for b in (b16, b17):
        assert b.conv.loop_joints == ("jl",) and b.conv.loops[0][2] == "6d"
        q = b.q_of(dict(b.conv.reference_q))
        assert max(b.gaps(q)) < 1e-14
        assert b.model.nv - rank(b.jacobian(q)) == 1  # 4 revolutes - planar loop (3)
    q16, q17 = (b.q_of(dict(b.conv.reference_q)) for b in (b16, b17))
    pin.framesForwardKinematics(b16.model, b16.data, q16)
    pin.framesForwardKinematics(b17.model, b17.data, q17)
    for name in ("a", "b", "c", "closedloop_jl_A", "closedloop_jl_B"):
        X16 = b16.data.oMf[b16.model.getFrameId(name)]
        X17 = b17.data.oMf[b17.model.getFrameId(name)]
        assert np.allclose(X16.homogeneous, X17.homogeneous, atol=1e-12), name
    # B's pose in the model frame, independently
    Xb = b16.data.oMf[b16.model.getFrameId("b")]
    assert np.allclose(Xb.translation, [0, 0, 1])
    assert np.allclose(Xb.rotation, pin.rpy.rpyToMatrix(0.4, 0.5, 0.0))
    for jn in ("ja", "jb", "jc", "jl"):
        pin.computeJointJacobians(b16.model, b16.data, q16)
        col = pin.getJointJacobian(
            b16.model, b16.data, b16.model.getJointId(jn), pin.LOCAL_WORLD_ALIGNED
        )[:, b16.v_index(jn)]
        assert np.allclose(col[3:], [0, 1, 0], atol=1e-12), jn
    # the loop joint ends on a copy of c; c's inertia is shared between c and the copy
    assert b16.model.existFrame("c_jl")
    masses = {lk.get("name"): float(lk.find("inertial/mass").get("value"))
              for lk in ET.fromstring(b16.conv.urdf_xml).iter("link")
              if lk.find("inertial") is not None}  # fmt: skip
    assert masses["c"] == masses["c_jl"] == 0.25
    # closing at a moved crank keeps the loop closed along a one-dof path
    q = q16.copy()
    q[b16.model.joints[b16.model.getJointId("ja")].idx_q] = 0.2
    free = [b16.v_index(n) for n in ("jb", "jc", "jl")]

    def config(x):
        v = np.zeros(b16.model.nv)
        v[free] = x
        return pin.integrate(b16.model, q, v)

    sol = least_squares(lambda x: b16.residual(config(x)), np.zeros(3), xtol=1e-15, ftol=1e-15)
    assert max(b16.gaps(config(sol.x))) < 1e-9
    # the relative mesh path, the transmission, the limit
    mesh = ET.fromstring(b16.conv.urdf_xml).find(".//mesh").get("filename")
    assert mesh == str((tmp_path / "meshes" / "part.stl").resolve())
    assert b16.conv.motors == ("ja",)
    assert b16.model.upperPositionLimit[b16.model.joints[b16.model.getJointId("jc")].idx_q] == 1


def test_model_uri_resolution(tmp_path, monkeypatch):
    root = tmp_path / "models"
    (root / "mymodel" / "meshes").mkdir(parents=True)
    (root / "mymodel" / "meshes" / "m.stl").write_bytes(b"solid x\nendsolid x\n")
    text = _four_bar_16().replace("meshes/part.stl", "model://mymodel/meshes/m.stl")
    path = _write(tmp_path, text)
    monkeypatch.setenv("GAZEBO_MODEL_PATH", str(root))
    conv = read_sdf(path)
    assert ET.fromstring(conv.urdf_xml).find(".//mesh").get("filename") == str(
        (root / "mymodel" / "meshes" / "m.stl").resolve()
    )
    monkeypatch.delenv("GAZEBO_MODEL_PATH")
    for var in ("GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "SDF_PATH"):
        monkeypatch.delenv(var, raising=False)
    with pytest.raises(ModelFormatError, match="'mymodel' on GZ_SIM_RESOURCE_PATH"):
        read_sdf(path)


MIXED = """<?xml version="1.0"?>
<sdf version="1.7"><world name="w"><model name="mixed"><pose>0 0 1 0 0 0.5</pose>
  <link name="base"/>
  <link name="arm"><pose>0 0 0.5 0.2 0 0</pose><inertial><mass>2</mass></inertial></link>
  <link name="tip"><pose>0 0 1 0 0 0</pose></link>
  <link name="wheel"><pose>0 1 0 0 0 0</pose></link>
  <link name="loose"><pose>1 1 1 0 0 0</pose></link>
  <joint name="fix" type="fixed"><parent>world</parent><child>base</child></joint>
  <joint name="u" type="universal"><pose>0 0 -0.5 0 0 0</pose><parent>base</parent>
    <child>arm</child><axis><xyz>1 0 0</xyz></axis><axis2><xyz>0 1 0</xyz></axis2></joint>
  <joint name="t" type="prismatic"><parent>base</parent><child>tip</child>
    <axis><xyz>0 0 1</xyz><limit><lower>-0.1</lower><upper>0.1</upper></limit></axis></joint>
  <joint name="weld" type="fixed"><parent>arm</parent><child>tip</child></joint>
  <joint name="c" type="continuous"><parent>base</parent><child>wheel</child>
    <axis><xyz>0 1 0</xyz></axis></joint>
</model></world></sdf>
"""


def test_universal_fixed_loop_floating_link_and_model_pose(tmp_path):
    """A model in a world at a pose, fixed to world; a universal joint with an offset joint
    frame; a fixed joint closing a loop (a '6d' loop without a copy); a continuous joint; a
    link without parent joint (floating)."""
    b = Built(read_sdf(_write(tmp_path, MIXED)))
    assert b.conv.loops == (("closedloop_weld_A", "closedloop_weld_B", "6d"),)
    assert set(b.conv.reference_q) == {"u__axis1", "u__axis2", "t", "c"}
    kinds = {b.model.names[j]: b.model.joints[j].shortname() for j in range(1, b.model.njoints)}
    assert kinds["loose__floating"] == "JointModelFreeFlyer"
    assert kinds["c"] == "JointModelRUBY"  # continuous: (cos, sin) in Pinocchio
    q = pin.neutral(b.model)
    pin.framesForwardKinematics(b.model, b.data, q)
    world_M_model = pin.SE3(pin.rpy.rpyToMatrix(0, 0, 0.5), np.array([0, 0, 1.0]))
    for name, (xyz, rpy) in {
        "base": ((0, 0, 0), (0, 0, 0)),
        "arm": ((0, 0, 0.5), (0.2, 0, 0)),
        "tip": ((0, 0, 1), (0, 0, 0)),
        "wheel": ((0, 1, 0), (0, 0, 0)),
        "loose": ((1, 1, 1), (0, 0, 0)),
    }.items():
        want = world_M_model * pin.SE3(pin.rpy.rpyToMatrix(*rpy), np.array(xyz, dtype=float))
        got = b.data.oMf[b.model.getFrameId(name)]
        assert np.allclose(got.homogeneous, want.homogeneous, atol=1e-12), name
    # the universal joint's centre is the joint frame: arm's pose composed with (0, 0, -0.5)
    centre = world_M_model * pin.SE3(pin.rpy.rpyToMatrix(0.2, 0, 0), np.array([0, 0, 0.5]))
    centre = centre * pin.SE3(np.eye(3), np.array([0, 0, -0.5]))
    pin.forwardKinematics(b.model, b.data, q)
    for n in ("u__axis1", "u__axis2"):
        got = b.data.oMi[b.model.getJointId(n)].translation
        assert np.allclose(got, centre.translation, atol=1e-12), n
    assert max(b.gaps(q)) < 1e-14
    # nv 10 (2 + 1 + 1 + 6); the weld locks arm and tip (3 joints, rank 3): mobility 7
    assert b.model.nv == 10
    assert b.model.nv - rank(b.jacobian(q)) == 7
    assert any("'loose' has no parent joint" in n for n in b.conv.notes)


def test_gearbox_without_output_joint_is_refused(tmp_path):
    text = _four_bar_16().replace('name="jb" type="revolute"', 'name="jb" type="gearbox"')
    text = text.replace('name="jl" type="revolute"', 'name="jl" type="gearbox"')
    with pytest.raises(ModelFormatError, match="attached only through this gearbox"):
        read_sdf(_write(tmp_path, text))


# ---------------------------------------------------------------------------------------------
# malformed input

MALFORMED = {
    "missing parent link": (
        ("<parent>a</parent><child>b</child>", "<parent>nowhere</parent><child>b</child>"),
        "<parent> of <joint name='jb'>: 'nowhere' is not a link of <model name='fourbar'>; valid:",
    ),
    "unknown joint type": (
        ('name="jb" type="revolute"', 'name="jb" type="hinge"'),
        "<joint name='jb'>: joint type 'hinge' is not supported; valid: revolute, prismatic",
    ),
    "bad pose text": (
        ("<pose>0 0 1 0.4 0.5 0</pose>", "<pose>0 0 one 0.4 0.5 0</pose>"),
        "<pose> of <link name='b'>: '0 0 one 0.4 0.5 0' is not valid; expected 6 numbers",
    ),
    "pose with 5 numbers": (
        ("<pose>2 0 0 0 0 0.3</pose>", "<pose>2 0 0 0 0</pose>"),
        "<pose> of <link name='c'>: '2 0 0 0 0' is not valid; expected 6 numbers",
    ),
    "no parent element": (
        ("<parent>a</parent><child>b</child>", "<child>b</child>"),
        "<joint name='jb'>: has no <parent>; give the parent link's name",
    ),
    "revolute without axis": (
        ("<axis><xyz>0 1 0</xyz><use_parent_model_frame>1</use_parent_model_frame></axis></joint>\n"
         "  <joint name=\"jc\"", "</joint>\n  <joint name=\"jc\""),
        "<joint name='ja'>: has no <axis><xyz>; a revolute joint needs its axis",
    ),
    "screw joint": (
        ('name="jb" type="revolute"', 'name="jb" type="screw"'),
        "joint type 'screw' is not supported",
    ),
    "duplicate name": (
        ('<link name="c">', '<link name="b">'),
        "the name 'b' is already used",
    ),
    "relative_to cycle": (
        ("<pose>2 0 0 0 0 0.3</pose>", '<pose relative_to="jl">2 0 0 0 0 0.3</pose>'),
        "relative_to cycle",
    ),
    "nested model": (
        ('<link name="base">', '<model name="inner"/><link name="base">'),
        "<model name='inner'> in <model name='fourbar'>: not supported; flatten",
    ),
    "not a boolean": (
        ("<use_parent_model_frame>true</use_parent_model_frame>",
         "<use_parent_model_frame>yes</use_parent_model_frame>"),
        "'yes' is not a boolean; valid: true, false, 1, 0",
    ),
}  # fmt: skip


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_sdf_is_refused(tmp_path, case):
    (old, new), message = MALFORMED[case]
    text = _four_bar_16()
    assert old in text, case
    with pytest.raises(ModelFormatError, match=re.escape(message)) as exc:
        read_sdf(_write(tmp_path, text.replace(old, new, 1)))
    assert "robot.sdf" in str(exc.value)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("<sdf version='1.6'><model name='m'><link name='a'>", "not well-formed XML"),
        ("<robot name='r'/>", "root element <robot>; an SDF file starts with <sdf"),
        ("<sdf version='abc'><model name='m'/></sdf>", "is not a version"),
        ("<sdf version='1.6'><world name='w'/></sdf>", "no <model>"),
        (
            "<sdf version='1.6'><model name='m'><link name='a'/></model>"
            "<model name='n'><link name='a'/></model></sdf>",
            r"2 models \(m, n\); pass model_name=",
        ),
    ],
)
def test_malformed_files_are_refused(tmp_path, text, message):
    with pytest.raises(ModelFormatError, match=message):
        read_sdf(_write(tmp_path, text))


def test_unknown_model_name(tmp_path):
    with pytest.raises(ModelFormatError, match=r"no <model name='x'>; valid: fourbar"):
        read_sdf(_write(tmp_path, _four_bar_16()), model_name="x")


def test_written_folder_is_not_left_half_written(tmp_path, monkeypatch):
    """A failure while writing keeps the old file and removes the temporary one."""
    conv = read_sdf(_write(tmp_path, _four_bar_16()))
    folder = write_model_folder(conv, tmp_path / "out")
    before = (folder / "robot.yaml").read_text()

    def boom(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError, match="disk full"):
        write_model_folder(with_motors(conv, ["ja"]), folder)
    assert (folder / "robot.yaml").read_text() == before
    assert sorted(p.name for p in folder.iterdir()) == ["robot.urdf", "robot.yaml"]


# ---------------------------------------------------------------------------------------------
# a number followed by a mark (daniel-s-ingram/stewart writes sphere radii as 0.1")


def test_a_number_followed_by_a_mark_is_read_as_sdformat_reads_it(tmp_path):
    """SDFormat parses a one-number element with ``std::istringstream >> double``: the
    leading number is taken and the rest ignored, so Gazebo loads ``<mass>0.5"</mass>``
    as 0.5. rsrkit reads the same value and says so in a note."""
    text = _four_bar_16()
    old = '<link name="b"><pose>0 0 1 0.4 0.5 0</pose><inertial><mass>0.5</mass>'
    assert old in text
    conv = read_sdf(_write(tmp_path, text.replace(old, old.replace("0.5</mass>", '0.5"</mass>'))))
    plain = read_sdf(_write(tmp_path, text, "plain.sdf"))
    assert conv.urdf_xml == plain.urdf_xml
    (note,) = [n for n in conv.notes if "read as SDFormat reads them" in n]
    assert "<mass> of <inertial> of <link name='b'>: '0.5\"' read as 0.5" in note
    assert not any("read as SDFormat" in n for n in plain.notes)


@pytest.mark.parametrize("bad", ["0.5e", "0.5.1", "0.5 1", "mm0.5", "0.5-2", "0.5mm", "1_0"])
def test_a_mark_that_would_change_the_number_is_still_refused(tmp_path, bad):
    text = _four_bar_16()
    old = '<link name="b"><pose>0 0 1 0.4 0.5 0</pose><inertial><mass>0.5</mass>'
    new = old.replace("0.5</mass>", f"{bad}</mass>")
    with pytest.raises(ModelFormatError, match="expected one finite number"):
        read_sdf(_write(tmp_path, text.replace(old, new)))
