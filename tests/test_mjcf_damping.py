"""The exported joints' damping: the robot's own viscous damping plus the numerical aid.

Each MJCF joint's ``damping`` is ``model.damping`` (what rsrkit's simulation applies) plus
the aid ``damping_rate * M_jj`` or a fixed ``joint_damping`` (rsrkit.interop.mjcf_servos).
The references are independent of the exporter: MuJoCo's compiled ``dof_damping``, mapped
onto Pinocchio's degrees of freedom by joint name (``jnt_dofadr``); the mass matrix from
``pinocchio.crba`` here; MuJoCo's own reading of the published MJCF files; and, for an
undamped robot, the whole document written with the aid alone (the rule before the robot's
own damping was written).
"""

from __future__ import annotations

import shutil

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
import rsrkit.interop.mjcf as mjcf_module
from rsrkit.cli import main
from rsrkit.errors import ParameterError
from rsrkit.interop.mjcf import MjcfSettings, export_mjcf, joint_layout, mjcf_xml, write_mjcf

from .robot_corpus import CASSIE_DIR, GEPETTO, load_robot, model_path

mujoco = pytest.importorskip("mujoco", reason="MuJoCo is not installed (it is in [dev])")

RATE = MjcfSettings().damping_rate  # [1/s]


@pytest.fixture(scope="module")
def cassie(tmp_path_factory) -> rsrkit.Mechanism:
    """example-robot-data's Cassie (4 loops, damping 1 N m s/rad on 16 of its joints)."""
    if not CASSIE_DIR.is_dir():
        pytest.skip("example-robot-data's Cassie is not installed")
    return load_robot("cassie", tmp_path_factory.mktemp("cassie"))


def _compiled(mech, settings: MjcfSettings, path) -> mujoco.MjModel:
    """The export written (so checked in MuJoCo) and compiled from its file."""
    return mujoco.MjModel.from_xml_path(str(write_mjcf(mech, path, settings, meshes="none")))


def _inertia_diagonal(mech) -> np.ndarray:
    """(nv,) M_jj at home, from Pinocchio's crba."""
    return np.diag(np.array(pin.crba(mech.model, mech.model.createData(), mech.q0))).copy()


def _by_pinocchio_dof(model: mujoco.MjModel, mech) -> list[tuple[list[int], list[int]]]:
    """(MuJoCo dofs, the Pinocchio dofs each one stands for) per written joint: a hinge or
    slide is its dof; a floating joint's three slides its three linear dofs; a ball's three
    dofs (alone or a floating joint's) the mean of its three angular ones; a free joint
    none here (its own damping alone is written, no aid: test_a_free_joints_own_damping_*)."""
    out = []
    for jm in joint_layout(mech):
        v = mech.model.joints[jm.joint].idx_v
        adr = [int(model.jnt_dofadr[model.joint(n).id]) for n in jm.mjcf_names]
        if jm.kind in ("hinge", "slide", "continuous"):
            out.append(([adr[0]], [v]))
        elif jm.kind == "floating":
            out += [([adr[k]], [v + k]) for k in range(3)]
            out.append(([adr[3] + k for k in range(3)], [v + 3, v + 4, v + 5]))
        elif jm.kind == "ball":
            out.append(([adr[0] + k for k in range(3)], [v, v + 1, v + 2]))
        else:
            assert jm.kind == "free", jm.kind
            out.append(([adr[0] + k for k in range(6)], []))
    assert sorted(d for dofs, _ in out for d in dofs) == list(range(model.nv))
    return out


def _assert_dof_damping(model: mujoco.MjModel, mech, per_dof: np.ndarray) -> None:
    """MuJoCo's dof_damping is ``per_dof`` (Pinocchio's dofs) through the export's joints."""
    expected = np.zeros(model.nv)
    for dofs, vs in _by_pinocchio_dof(model, mech):
        expected[dofs] = float(np.mean(per_dof[vs])) if vs else 0.0
    # the canonical form: 12 digits of each number, floored 1e3 below the file's largest
    scale = float(np.abs(expected).max(initial=0.0))
    np.testing.assert_allclose(model.dof_damping, expected, rtol=1e-11, atol=1e-12 * scale)


def test_rate_zero_writes_exactly_the_robots_own_damping(cassie, tmp_path):
    """Cassie with damping_rate=0: every MuJoCo dof carries the model's damping."""
    own = np.array(cassie.model.damping)
    assert own.any() and own.min() >= 0.0
    model = _compiled(cassie, MjcfSettings(damping_rate=0.0), tmp_path / "cassie.xml")
    _assert_dof_damping(model, cassie, own)
    assert np.count_nonzero(model.dof_damping) == np.count_nonzero(own)


def test_the_default_rate_adds_its_aid_to_the_robots_damping(cassie, tmp_path):
    """dof_damping = model.damping + rate * M_jj (crba at home, computed here)."""
    own = np.array(cassie.model.damping)
    aid = RATE * _inertia_diagonal(cassie)
    assert own.any() and aid.min() > 0.0
    model = _compiled(cassie, MjcfSettings(), tmp_path / "cassie.xml")
    _assert_dof_damping(model, cassie, own + aid)


def test_a_fixed_joint_damping_replaces_the_aid_only(cassie, tmp_path):
    """joint_damping=c writes model.damping + c on every joint (the robot's own kept)."""
    model = _compiled(cassie, MjcfSettings(joint_damping=0.03), tmp_path / "cassie.xml")
    _assert_dof_damping(model, cassie, np.array(cassie.model.damping) + 0.03)


def test_a_floating_platforms_slides_and_ball_carry_their_dofs_damping(tmp_path):
    """The double layer with a distinct damping on every dof: each slide of a platform's
    floating joint carries its linear dof's, the ball the mean of its three angular dofs'
    (MuJoCo's ball has one damping)."""
    mech = rsrkit.load("rsr_double")
    mech.model.damping = np.linspace(0.01, 0.24, mech.nv)
    assert any(jm.kind == "floating" for jm in joint_layout(mech))
    model = _compiled(mech, MjcfSettings(damping_rate=0.0), tmp_path / "double.xml")
    _assert_dof_damping(model, mech, np.array(mech.model.damping))
    rate = _compiled(mech, MjcfSettings(), tmp_path / "double_rate.xml")
    _assert_dof_damping(rate, mech, np.array(mech.model.damping) + RATE * _inertia_diagonal(mech))


_MENAGERIE = (
    "menagerie_robotiq_2f85",  # loops, a joint equality, hinges
    "menagerie_franka_hand",  # slides
    "menagerie_pal_talos",  # a free joint, 44 damped hinges
    "menagerie_aero_hand",
    "menagerie_agility_cassie",  # two damped ball joints (the loader's workaround)
)


@pytest.mark.parametrize("name", _MENAGERIE)
def test_a_menagerie_model_keeps_its_published_damping(name, tmp_path):
    """Loaded from MJCF and exported with damping_rate=0, every joint has the damping
    MuJoCo compiles from the published file."""
    mech = load_robot(name, tmp_path)
    source = mujoco.MjModel.from_xml_path(str(model_path(name)))
    exported = _compiled(mech, MjcfSettings(damping_rate=0.0), tmp_path / f"{name}.xml")
    width = {0: 6, 1: 3, 2: 1, 3: 1}  # free, ball, slide, hinge
    compared = 0
    for j in range(source.njnt):
        if source.jnt_type[j] == 0:  # a free joint (the export names an unnamed one):
            continue  # test_a_free_joints_own_damping_*
        n = width[int(source.jnt_type[j])]
        a = source.dof_damping[source.jnt_dofadr[j] :][:n]
        k = exported.joint(source.joint(j).name).id
        np.testing.assert_allclose(
            exported.dof_damping[exported.jnt_dofadr[k] :][:n], a, rtol=1e-12, atol=0.0
        )
        compared += bool(a.any())
    assert compared >= 2


def test_an_undamped_robot_exports_the_same_bytes_as_with_the_aid_alone(tmp_path, monkeypatch):
    """The double layer has no damping of its own: its MJCF is, byte for byte, the one
    written with the aid alone (rate * M_jj or the fixed value, the rule that ignored
    model.damping), and MuJoCo reads rate * M_jj back."""
    mech = rsrkit.load("rsr_double")
    assert not np.asarray(mech.model.damping).any()
    settings = (MjcfSettings(), MjcfSettings(joint_damping=0.01), MjcfSettings(damping_rate=3.0))
    written = [mjcf_xml(mech, s, meshes="none") for s in settings]

    def aid_alone(m, rate, fixed=None):
        diagonal = np.diag(np.array(pin.crba(m.model, m.model.createData(), m.q0)))
        return np.full(m.nv, float(fixed)) if fixed is not None else rate * diagonal

    monkeypatch.setattr(mjcf_module, "joint_damping", aid_alone)
    for s, text in zip(settings, written, strict=True):
        assert mjcf_xml(mech, s, meshes="none") == text
    monkeypatch.undo()
    _assert_dof_damping(
        mujoco.MjModel.from_xml_string(written[0]), mech, RATE * _inertia_diagonal(mech)
    )


@pytest.mark.parametrize("bad", [-0.1, np.nan, np.inf])
def test_a_negative_or_non_finite_damping_is_refused_naming_its_joint(bad, tmp_path):
    """export_mjcf refuses the model (rsrkit.core.dynamics.damping's check) and
    write_mjcf writes nothing, whatever the aid."""
    mech = rsrkit.load("rsr_double")
    hinge = [jm for jm in joint_layout(mech) if jm.kind == "hinge"][2]
    damping = np.zeros(mech.nv)
    damping[mech.model.joints[hinge.joint].idx_v] = bad
    mech.model.damping = damping
    name = mech.model.names[hinge.joint]
    said = rf"joint '{name}' .* damping {bad!r}: .*non-negative"
    for settings in (
        MjcfSettings(),
        MjcfSettings(damping_rate=0.0),
        MjcfSettings(joint_damping=1.0),
    ):
        with pytest.raises(ParameterError, match=said):
            export_mjcf(mech, settings, meshes="none")
    with pytest.raises(ParameterError, match=said):
        write_mjcf(mech, tmp_path / "x.xml", meshes="none")
    assert not list(tmp_path.iterdir())


def test_the_command_refuses_a_urdf_negative_damping_in_one_line(tmp_path, capsys):
    """A URDF ``<dynamics damping="-0.1">``: export-mjcf says which joint, exit 2, no file."""
    folder = shutil.copytree(GEPETTO / "5bar_linkage", tmp_path / "5bar")
    urdf = folder / "robot.urdf"
    joint = '<joint name="free1" type="revolute">'
    text = urdf.read_text()
    assert text.count(joint) == 1
    urdf.write_text(text.replace(joint, joint + '\n    <dynamics damping="-0.1"/>'))
    out = tmp_path / "out.xml"
    assert main(["export-mjcf", "--model", str(folder), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "joint 'free1'" in err and "damping -0.1" in err
    assert not out.exists()


def test_a_free_joints_own_damping_is_written_without_the_aid(tmp_path):
    """Talos's floating base: undamped, a <freejoint> (no aid on a free base); damped 0.5,
    a <joint type="free"> that MuJoCo compiles to 0.5 on its six dofs; damped unevenly,
    the mean of its six, with a note naming it (MuJoCo's free joint takes one value)."""
    mech = load_robot("menagerie_pal_talos", tmp_path)
    (free,) = (jm for jm in joint_layout(mech) if jm.kind == "free")
    assert not any("free joint" in n for n in export_mjcf(mech, meshes="none").notes)
    assert 'type="free"' not in mjcf_xml(mech, MjcfSettings(), meshes="none")
    v = mech.model.joints[free.joint].idx_v
    for own, mean in (([0.5] * 6, 0.5), ([0.2] * 3 + [0.8] * 3, 0.5)):
        damping = np.array(mech.model.damping)
        damping[v : v + 6] = own
        mech.model.damping = damping
        model = _compiled(mech, MjcfSettings(), tmp_path / "talos.xml")
        dof = model.jnt_dofadr[model.joint(free.name).id]
        np.testing.assert_array_equal(model.dof_damping[dof : dof + 6], [mean] * 6)
        noted = [n for n in export_mjcf(mech, meshes="none").notes if free.name in n]
        assert bool(noted) == (len(set(own)) > 1), noted
