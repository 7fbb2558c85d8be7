"""MJCF joints without a ``name`` (legal in MJCF) get what MuJoCo compiles for them.

Pinocchio 4.1's MJCF parser names such a joint itself (``<body>Joint_<k>``), and the
loader's mends of what that parser misreads (a ball's or free joint's damping and
frictionloss, a slide's range under degrees, ``limited="false"``, limits shifted by
``ref``, the home at MuJoCo's qpos0) used to find their joint by the file's name, so an
unnamed joint silently kept Pinocchio's values. The reference is MuJoCo's compiled model
(``dof_damping``, ``dof_frictionloss``, ``dof_armature``, ``jnt_range``, ``jnt_limited``,
``qpos0``), read joint by joint through its own addresses (``jnt_qposadr``,
``jnt_dofadr``), not through the loader's matching. Files whose joints Pinocchio's parser
cannot be matched with are refused in one line naming the joint.
"""

from __future__ import annotations

import numpy as np
import pytest
from lxml import etree

import rsrkit
from rsrkit.errors import ModelFormatError

from .test_corpus_mjcf import MJCF as MJCF_DIR

mujoco = pytest.importorskip("mujoco", reason="MuJoCo is not installed (it is in [dev])")

_BALL = '<geom type="sphere" size="0.05" mass="1"/>'

#: A chain of unnamed joints of every kind, damped, limited and with dry friction, by
#: their own attributes and by classes: a free base, a ball, a body with a hinge (ref 10
#: deg, so Pinocchio would shift its limits) and a slide (its range in metres under
#: degrees), a hinge with limited="false", a body with a slide (with a ref) and a ball, a
#: named motor, and a second free body (top-level, so the worldbody is regrouped).
CHAIN = f"""<mujoco model="unnamed">
<default><joint damping="0.05"/>
  <default class="soft"><joint frictionloss="0.3" armature="0.02"/></default>
</default>
<worldbody>
<body name="base"><freejoint/>{_BALL}
  <body name="ball" pos="0 0 0.2"><joint type="ball" damping="0.7" frictionloss="0.2"/>{_BALL}
    <body name="two" pos="0 0 0.2" childclass="soft">
      <joint type="hinge" axis="0 1 0" range="-30 40" ref="10"/>
      <joint type="slide" axis="1 0 0" range="-0.1 0.2" damping="0.4"/>{_BALL}
      <body pos="0 0 0.2">
        <joint axis="1 0 0" limited="false" range="-20 20" frictionloss="0.15"/>{_BALL}
        <body pos="0 0 0.2">
          <joint type="slide" axis="0 0 1" range="-0.05 0.3" ref="0.02"/>
          <joint type="ball" damping="0.9"/>{_BALL}
        </body>
      </body>
    </body>
  </body>
  <body name="arm" pos="0.3 0 0"><joint name="drive" axis="0 0 1" range="-90 90"/>{_BALL}</body>
</body>
<body name="loose" pos="0.5 0 0">
  <joint type="free" damping="0.3" frictionloss="0.01"/>{_BALL}
</body>
</worldbody>
<actuator><motor joint="drive"/></actuator>
</mujoco>
"""

#: MuJoCo's joint types (mjtJoint): free, ball, slide, hinge -> (nq, nv).
_WIDTH = {0: (7, 6), 1: (4, 3), 2: (1, 1), 3: (1, 1)}


def _one_dof(mj, j: int) -> bool:
    """Whether MuJoCo's joint ``j`` is a hinge or a slide."""
    return int(mj.jnt_type[j]) in (
        int(mujoco.mjtJoint.mjJNT_HINGE),
        int(mujoco.mjtJoint.mjJNT_SLIDE),
    )


def _write(tmp_path, text: str, name: str = "robot.xml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def _joints_by_address(mj, model) -> list[tuple[int, int]]:
    """(MuJoCo joint, the model's joint at its qpos address) for every MuJoCo joint, each
    of the same width: the two parsers lay q out alike, which this checks first."""
    at_q = {model.joints[k].idx_q: k for k in range(1, model.njoints)}
    assert (mj.njnt, mj.nq, mj.nv) == (model.njoints - 1, model.nq, model.nv)
    pairs = []
    for j in range(mj.njnt):
        k = at_q[int(mj.jnt_qposadr[j])]
        joint = model.joints[k]
        assert (joint.nq, joint.nv) == _WIDTH[int(mj.jnt_type[j])], model.names[k]
        assert joint.idx_v == mj.jnt_dofadr[j], model.names[k]
        pairs.append((j, k))
    return pairs


def _assert_mujocos_joints(path, mech: rsrkit.Mechanism) -> tuple[int, int]:
    """Every joint of the loaded ``mech``: its degrees of freedom's damping, dry friction
    and armature, and a hinge's or slide's limits, are what MuJoCo compiles from ``path``.
    Returns the number of unnamed joints checked and of hinges and slides whose limits
    were."""
    mj = mujoco.MjModel.from_xml_path(str(path))
    model = mech.closed_loop.model
    unnamed = limited = 0
    for j, k in _joints_by_address(mj, model):
        name = mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_JOINT, j)
        label = f"MuJoCo joint {j} ({name or 'unnamed'}), rsrkit's {model.names[k]!r}"
        if name:
            assert model.names[k] == name, label
        unnamed += not name
        v, dof, nv = model.joints[k].idx_v, mj.jnt_dofadr[j], model.joints[k].nv
        for ours, theirs in (
            (model.damping, mj.dof_damping),
            (model.friction, mj.dof_frictionloss),
            (model.armature, mj.dof_armature),
        ):
            np.testing.assert_array_equal(ours[v : v + nv], theirs[dof : dof + nv], label)
        if _one_dof(mj, j):
            q = model.joints[k].idx_q
            want = mj.jnt_range[j] if mj.jnt_limited[j] else (-np.inf, np.inf)
            got = (model.lowerPositionLimit[q], model.upperPositionLimit[q])
            np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15, err_msg=label)
            limited += 1
    return unnamed, limited


def test_unnamed_joints_have_mujocos_damping_friction_armature_and_limits(tmp_path):
    """Pinocchio left the unnamed ball's and free joints' damping and frictionloss at 0
    (0.7 / 0.2, 0.9 / 0.3, 0.3 / 0.01 in MuJoCo), the hinge's limits shifted by -ref
    ([-40, 30] deg for MuJoCo's [-30, 40]), the slides' ranges read as degrees (0.2 m ->
    0.0035 m) and the limited="false" hinge bounded at +-20 deg."""
    path = _write(tmp_path, CHAIN)
    assert _assert_mujocos_joints(path, rsrkit.load(path, respect_limits=False)) == (8, 5)


def test_unnamed_joints_start_at_mujocos_qpos0(tmp_path):
    """A loop-free robot's home is MuJoCo's qpos0: the unnamed hinge at its ref (10 deg),
    the unnamed slide at its ref (0.02 m); Pinocchio's neutral has them at 0."""
    path = _write(tmp_path, CHAIN)
    mj = mujoco.MjModel.from_xml_path(str(path))
    mech = rsrkit.load(path)
    checked = [mech.model.joints[k].idx_q for j, k in _joints_by_address(mj, mech.model)]
    checked = [q for j, q in enumerate(checked) if _one_dof(mj, j)]
    np.testing.assert_allclose(mech.q0[checked], mj.qpos0[checked], rtol=0.0, atol=1e-15)
    np.testing.assert_allclose(mj.qpos0[[11, 14]], [np.radians(10.0), 0.02])  # the refs
    assert {11, 14} <= set(checked)


def test_a_named_joint_beside_an_unnamed_one_keeps_its_name(tmp_path):
    """A body with a named and an unnamed joint: the named one is still the motor the
    actuator names (Pinocchio's one composite joint was split into ``Composite_<name>_<k>``
    joints, and the actuator's joint was not found), the unnamed one is Pinocchio's
    ``<body>Joint_1`` and has MuJoCo's limits."""
    text = f"""<mujoco model="pair"><worldbody><body name="carriage">
<joint name="lift" type="slide" axis="0 0 1" range="0 0.3"/>
<joint type="hinge" axis="0 0 1" range="-45 45" damping="0.2"/>{_BALL}
</body></worldbody><actuator><position joint="lift"/></actuator></mujoco>"""
    path = _write(tmp_path, text)
    mech = rsrkit.load(path, respect_limits=False)
    assert tuple(mech.actuation.motors) == ("lift",)
    assert list(mech.model.names[1:]) == ["lift", "carriageJoint_1"]
    assert _assert_mujocos_joints(path, mech) == (1, 2)


@pytest.fixture(scope="module")
def cassie_unnamed(tmp_path_factory):
    """Menagerie's Cassie (tests/data/robots_mjcf) with the name stripped from every joint
    that no actuator or equality names (its two damped balls, the shins, the tarsi with
    ref=58 deg, the heel springs, the foot cranks, the plantar rods: 12 of 16; its
    freejoint has none) and its joint sensors left out; its home keyframe is kept."""
    source = MJCF_DIR / "menagerie_agility_cassie" / "cassie.xml"
    if not source.is_file():
        pytest.skip("the corpus's Menagerie Cassie is not on disk")
    root = etree.parse(str(source)).getroot()
    for sensor in root.findall("sensor"):
        root.remove(sensor)
    keys = ("joint", "joint1", "joint2", "jointinparent")
    named = {e.get(k) for e in root.iter() for k in keys if isinstance(e.tag, str) and e.get(k)}
    stripped = 0
    for joint in root.iter("joint"):
        if joint.getparent().tag == "body" and joint.get("name") not in named:
            del joint.attrib["name"]
            stripped += 1
    assert stripped == 12
    path = tmp_path_factory.mktemp("cassie") / "cassie.xml"
    path.write_bytes(etree.tostring(root))
    return source, path


def test_menagerie_cassie_without_joint_names_is_what_mujoco_compiles(cassie_unnamed):
    """Pinocchio left the stripped balls' damping 0.01 at 0 and the stripped tarsi's
    limits at [-8, 112] deg (shifted by -ref) for MuJoCo's [50, 170]."""
    _, path = cassie_unnamed
    assert _assert_mujocos_joints(path, rsrkit.load(path, respect_limits=False)) == (13, 20)


def test_menagerie_cassie_without_joint_names_loads_as_with_them(cassie_unnamed):
    """The home search starts at the keyframe for the unnamed joints too: the same closed
    home, limits, damping and friction as the published file (joints named by Pinocchio)."""
    source, path = cassie_unnamed
    named, unnamed = rsrkit.load(source), rsrkit.load(path)
    np.testing.assert_allclose(unnamed.q0, named.q0, rtol=0.0, atol=1e-12)
    for attr in ("lowerPositionLimit", "upperPositionLimit", "damping", "friction", "armature"):
        np.testing.assert_array_equal(
            getattr(unnamed.model, attr), getattr(named.model, attr), err_msg=attr
        )


_SIBLINGS = f"""<mujoco model="s"><worldbody><body name="a"><joint axis="0 0 1"/>{_BALL}
<body pos="0 0 0.2"><joint axis="0 1 0" damping="1"/>{_BALL}</body>
<body pos="0 0.2 0"><joint type="slide" damping="2"/>{_BALL}</body>
</body></worldbody></mujoco>"""
_NO_ATTRIBUTE = f"""<mujoco model="n"><worldbody><body name="a"><joint axis="0 0 1"/>{_BALL}
<body><joint type="slide" damping="2"/>{_BALL}</body>
</body></worldbody></mujoco>"""
_CLASHING = f"""<mujoco model="c"><worldbody><body name="a"><freejoint/>{_BALL}
<body name="b" pos="0 0 0.2"><joint axis="0 0 1" damping="1"/>{_BALL}</body>
<body name="c" pos="0 0.2 0"><joint name="bJoint_0" type="slide" damping="2"/>{_BALL}</body>
</body></worldbody></mujoco>"""
_IN_FRAME = f"""<mujoco model="f"><worldbody><body name="a"><joint axis="0 0 1"/>{_BALL}
<frame pos="0 0 0.2"><body name="b"><joint type="slide"/>{_BALL}</body></frame>
</body></worldbody></mujoco>"""
_CLASS_TYPE = f"""<mujoco model="t"><default><default class="s"><joint type="slide"/></default>
<default class="h"><joint damping="0.1"/></default></default>
<worldbody><body name="a" childclass="s"><joint class="h" axis="0 0 1"/>{_BALL}
</body></worldbody></mujoco>"""


@pytest.mark.parametrize(
    "text, said",
    [
        # Pinocchio names both unnamed siblings aBis and reads the first for both (the
        # slide became a second copy of the damped hinge)
        (_SIBLINGS, r"line 3: <body> without a name is named 'aBis' .* as the body at .*line 2"),
        # Pinocchio drops a body without attributes, and its slide with it
        (_NO_ATTRIBUTE, r"line 2: <body> without a name has no attribute"),
        # the unnamed hinge of body b and the slide named bJoint_0: two joints of one name
        (_CLASHING, r"line 3: <joint name='bJoint_0'> would be joint 'bJoint_0' .*line 2"),
        # a <frame> is not read by Pinocchio: its body and slide would be lost
        (_IN_FRAME, r"line 2: <joint> without a name is inside a <frame>"),
        # MuJoCo: class h (a hinge); Pinocchio applies the body's childclass too (a slide)
        (_CLASS_TYPE, r"line 3: <joint> without a name \(hinge 'aJoint_0'\) cannot be matched"),
    ],
    ids=["unnamed-siblings", "body-without-attributes", "name-clash", "frame", "class-type"],
)
def test_joints_that_cannot_be_matched_are_refused_in_one_line(tmp_path, text, said):
    """MuJoCo compiles each of these files (checked here); Pinocchio's model of it has a
    joint in the wrong place, twice, or not at all, so the file is refused, naming the
    joint or its body and why, rather than mended on a guess."""
    path = _write(tmp_path, text)
    mujoco.MjModel.from_xml_path(str(path))
    with pytest.raises(ModelFormatError, match=said) as caught:
        rsrkit.load(path)
    assert "\n" not in str(caught.value)
