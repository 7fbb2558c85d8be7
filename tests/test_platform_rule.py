"""The default platform rule (core.analysis.end_effector): a model we did not write gets
the body its loops meet, else a body named like an end effector. Checked on a generated
6-UPS Stewart platform (the platform welded to the last revolute of leg 1's expanded
ball joint, the five other legs closed on it by point constraints: the old rule took a
ball-joint link) and on Gepetto's delta with its 'effector' name taken away; each time
the platform DOF and motion type against a hand count and an independent numpy rank of
the platform twist map from plain Pinocchio Jacobians."""

from __future__ import annotations

import json
import math
import shutil

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
from rsrkit.cli import main
from rsrkit.core.analysis.end_effector import choose_platform, named_like_end_effector

from .conftest import ROOT

DELTA = ROOT / "tests" / "data" / "robots" / "robot_delta"


def _num(x: float) -> str:
    return repr(float(x))


def _xyz(v) -> str:
    return " ".join(_num(x) for x in v)


def _rpy(rotation: np.ndarray) -> str:
    return _xyz(pin.rpy.matrixToRpy(rotation))


def _link(name: str) -> str:
    return (
        f'<link name="{name}"><inertial><mass value="0.1"/><origin xyz="0 0 0"/>'
        '<inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>'
    )


def _joint(name, kind, parent, child, xyz="0 0 0", rpy="0 0 0", axis="0 0 1") -> str:
    limit = "" if kind == "fixed" else '<limit lower="-1" upper="1" effort="1" velocity="1"/>'
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>{limit}</joint>'
    )


def stewart(folder) -> None:
    """A 6-UPS Stewart platform closed at q = 0: base points on a circle of 0.2 m at
    120 k +- 10 degrees, platform points on one of 0.1 m at 120 k +- 50 degrees, 0.3 m
    up; each leg a universal joint (x, y of a frame whose z points along the leg), a
    prismatic motor along z, and on leg 1 a ball joint (three revolutes) carrying the
    platform; legs 2-6 close on it by 3d points."""
    centre = np.array([0.0, 0.0, 0.3])
    parts = [_link("base"), _link("top_plate")]
    pairs = []
    for i in range(6):
        a = math.radians(120 * (i // 2) + (10 if i % 2 else -10))
        b = math.radians(120 * (i // 2) + (50 if i % 2 else -50))
        base = 0.2 * np.array([math.cos(a), math.sin(a), 0.0])
        top = centre + 0.1 * np.array([math.cos(b), math.sin(b), 0.0])
        d = (top - base) / np.linalg.norm(top - base)
        x = np.cross([0.0, 1.0, 0.0], d)
        x /= np.linalg.norm(x)
        frame = np.column_stack([x, np.cross(d, x), d])
        k = i + 1
        parts += [_link(f"u{k}a"), _link(f"u{k}b"), _link(f"piston{k}")]
        parts += [
            _joint(f"u{k}x", "revolute", "base", f"u{k}a", _xyz(base), _rpy(frame), "1 0 0"),
            _joint(f"u{k}y", "revolute", f"u{k}a", f"u{k}b", axis="0 1 0"),
            _joint(f"leg{k}", "prismatic", f"u{k}b", f"piston{k}"),
        ]
        tip = f"0 0 {_num(np.linalg.norm(top - base))}"
        if k == 1:
            parts += [_link("s1a"), _link("s1b"), _link("s1c")]
            parts += [
                _joint("s1x", "revolute", "piston1", "s1a", tip, axis="1 0 0"),
                _joint("s1y", "revolute", "s1a", "s1b", axis="0 1 0"),
                _joint("s1z", "revolute", "s1b", "s1c", axis="0 0 1"),
                _joint(
                    "s1_platform",
                    "fixed",
                    "s1c",
                    "top_plate",
                    _xyz(frame.T @ (centre - top)),
                    _rpy(frame.T),
                ),
            ]
        else:
            parts += [_link(f"tip{k}"), _link(f"anchor{k}")]
            parts += [
                _joint(f"tip{k}_fix", "fixed", f"piston{k}", f"tip{k}", tip),
                _joint(f"anchor{k}_fix", "fixed", "top_plate", f"anchor{k}", _xyz(top - centre)),
            ]
            pairs.append(f"[tip{k}, anchor{k}]")
    text = '<?xml version="1.0"?><robot name="stewart">' + "".join(parts) + "</robot>"
    folder.mkdir()
    (folder / "robot.urdf").write_text(text)
    (folder / "robot.yaml").write_text(
        f"closed_loop: [{', '.join(pairs)}]\ntype: [{', '.join(['3d'] * 5)}]\n"
        f"name_mot: [{', '.join(f'leg{k}' for k in range(1, 7))}]\n"
    )


def _twist_rank(urdf, q, pairs, platform: str, rows: int) -> tuple[int, int]:
    """(mobility, platform DOF) by numpy SVD from plain Pinocchio: the closures' world
    Jacobians (the first ``rows`` rows of each pair's difference), their null space, and
    the rank of the platform's world twist over it."""
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    pin.computeJointJacobians(model, data, q)
    pin.framesForwardKinematics(model, data, q)

    def jac(name, ref=pin.LOCAL_WORLD_ALIGNED):
        return pin.getFrameJacobian(model, data, model.getFrameId(name), ref)

    J = np.vstack([(jac(a) - jac(b))[:rows] for a, b in pairs])
    _, s, vt = np.linalg.svd(J)
    rank = int(np.count_nonzero(s > 1e-9 * s[0]))
    null = vt[rank:].T
    twists = jac(platform, pin.WORLD) @ null
    t = np.linalg.svd(twists, compute_uv=False)
    return null.shape[1], int(np.count_nonzero(t > 1e-9 * max(1.0, t[0])))


def test_the_names_rule():
    for name in ("foot_left", "left_foot", "left-foot", "hand_r", "tool0", "ee_link", "tcp_1"):
        assert named_like_end_effector(name), name
    for name in ("panto_tool0", "panda_hand"):  # a robot's prefix before the name
        assert named_like_end_effector(name), name
    # a part of a foot or of a platform is not one
    for name in ("footprint", "knee", "handle", "toolbar", "right-foot-crank", "foot_part_int1_6"):
        assert not named_like_end_effector(name), name


@pytest.fixture(scope="module")
def stewart_folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("stewart") / "stewart"
    stewart(folder)
    return folder


def test_a_stewart_platforms_default_is_its_platform(stewart_folder, capsys):
    mech = rsrkit.load(stewart_folder)
    r = mech.dof()
    assert r.platform.name == "top_plate" and "5 of the 5 loops meet" in r.platform.rule
    # hand count: six UPS legs, one motor each, the platform 6 DOF, nothing idle
    assert (r.mobility, r.platform_dof, r.motion_type, r.idle_motions) == (6, 6, "3R3T", 0)
    assert r.actuation_ok
    pairs = [(f"tip{k}", f"anchor{k}") for k in range(2, 7)]
    urdf = stewart_folder / "robot.urdf"
    assert _twist_rank(urdf, r.q, pairs, "top_plate", 3) == (6, 6)
    assert _twist_rank(urdf, r.q, pairs, "s1b", 3) == (6, 5)  # the old choice: a ball link
    assert main(["dof", "--model", str(stewart_folder), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["platform"] == {"name": "top_plate", "rule": r.platform.rule}
    assert d["end_effectors"] == list(mech.end_effectors)


def test_the_delta_without_its_effector_name_keeps_its_effector(tmp_path):
    folder = tmp_path / "delta"
    shutil.copytree(DELTA, folder)
    urdf = folder / "robot.urdf"
    urdf.write_text(urdf.read_text().replace('"effector"', '"nacelle"'))
    named = rsrkit.load(DELTA).dof()
    r = rsrkit.load(folder).dof()
    assert named.platform.name == "effector" and "end-effector names" in named.platform.rule
    assert r.platform.name == "nacelle" and "loops meet" in r.platform.rule
    # hand count: Gepetto's delta is planar, two motors: the nacelle translates in its plane
    assert (r.platform_dof, r.motion_type) == (named.platform_dof, named.motion_type) == (2, "0R2T")
    pairs = [("closedloop1_A", "closedloop1_B"), ("closedloop2_B", "closedloop2_A")]
    pairs.append(("closedloop3_A", "closedloop3_B"))
    assert _twist_rank(urdf, r.q, pairs, "nacelle", 6) == (r.mobility, 2)


def test_the_corpus_stewart_without_its_foot_name_keeps_its_platform(tmp_path):
    """wl16_like, a 6-SPS Stewart platform, with its 'foot' frames renamed: the old
    deepest-leaf rule took a ball-joint link (4 DOF, 3R1T); the loops meet on the
    platform. Hand count: 6 legs of 3 + 1 + 3 joints, 5 welds of 6 rows: mobility
    42 - 30 = 12, the platform's 6 (3R3T) and the 6 legs' spins."""
    folder = tmp_path / "wl16"
    shutil.copytree(
        ROOT / "tests" / "data" / "example-parallel-robots" / "robots" / "wl16_like", folder
    )
    urdf = folder / "robot.urdf"
    text = urdf.read_text()
    for old in ("foot", "foot_part", "foot_frame"):
        text = text.replace(f'"{old}"', f'"{old.replace("foot", "plate")}"')
    urdf.write_text(text)
    mech = rsrkit.load(folder)
    r = mech.dof()
    assert r.platform.name == "plate_part" and "5 of the 5 loops meet" in r.platform.rule
    assert (r.mobility, r.platform_dof, r.motion_type, r.idle_motions) == (12, 6, "3R3T", 6)
    pairs = [(c.frame_a, c.frame_b) for c in mech.closed_loop.closures]
    assert _twist_rank(urdf, r.q, pairs, "plate_part", 6) == (12, 6)


def test_a_five_bars_default_is_its_tool_point_where_the_loop_is_cut():
    """ICube's haptic pantograph (tests/data/robots/icube_pantograph): one loop, cut at
    ``panto_tool0``, the tool point where the two arms meet; no other body is named like an
    end effector. Its origin moves in the plane as the five-bar's two motors say (the
    reference: the tool point of the closed-form five-bar, from the arms' lengths)."""
    mech = rsrkit.load(ROOT / "tests" / "data" / "robots" / "icube_pantograph")
    choice = choose_platform(mech)
    assert choice.name == "panto_tool0" and "loop is cut" in choice.rule
    a1, a5 = 0.4, -0.3
    sol = mech.forward_kinematics([a1, a5])
    tool = sol.frames["panto_tool0"].translation
    p2 = np.array([0.1 * np.cos(a1), 0.1 * np.sin(a1)])  # left elbow (P1 at the origin)
    p4 = np.array([0.085 + 0.1 * np.cos(a5), 0.1 * np.sin(a5)])  # right elbow
    assert abs(np.linalg.norm(tool[:2] - p2) - 0.165) < 1e-9
    assert abs(np.linalg.norm(tool[:2] - p4) - 0.165) < 1e-9
    assert abs(tool[2]) < 1e-12
