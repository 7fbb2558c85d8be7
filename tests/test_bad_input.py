"""Bad input raises an rsrkit error that names the value and what would be valid."""

from __future__ import annotations

import math
import shutil

import pytest

import rsrkit
from rsrkit.core.io.folder import write_models
from rsrkit.core.io.loader import load_folder
from rsrkit.errors import ModelFormatError, ParameterError, UnknownNameError
from rsrkit.rsr.generator import generate

from .conftest import ROOT


@pytest.mark.parametrize("value", [0.0, -0.04, math.nan, math.inf, -math.inf, "0.04", True])
@pytest.mark.parametrize("field", ["base_radius", "link_length", "density", "link_radius"])
def test_impossible_dimensions(field, value):
    kwargs = {"base_radius": 0.045, "link_length": 0.04}
    kwargs[field] = value
    with pytest.raises(ParameterError, match=field):
        rsrkit.LayerParameters(**kwargs)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"base_radius": 1e200, "link_length": 1e200, "home_input": 1.2},
        {"base_radius": 1e150, "link_length": 1e150, "home_input": 1.2},
        {"base_radius": 0.045, "link_length": 0.04, "density": 1e200},
    ],
)
def test_dimensions_too_large_to_compute_with_are_refused(kwargs):
    """Lengths above rsrkit.limits.MAX_MAGNITUDE (1024 m) or a density above any
    material's: refused by name, where rsrkit.build raised a bare OverflowError and
    generate wrote inertias of inf and nan into robot.urdf."""
    field = next(k for k, v in kwargs.items() if v > 1e100)
    with pytest.raises(ParameterError, match=rf"{field} must be a finite number in \(0, "):
        rsrkit.LayerParameters(**kwargs)


def test_link_too_short_to_close_the_legs():
    with pytest.raises(ParameterError, match=r"too short.*link_length > 0\.01"):
        rsrkit.LayerParameters(base_radius=0.05, platform_radius=0.03, link_length=0.009)


def test_home_past_the_knee_crossing():
    with pytest.raises(ParameterError, match=r"acos\(R/l\)|crosses the legs"):
        rsrkit.LayerParameters(base_radius=0.04497, link_length=0.07848, home_input=0.5)


def test_bad_limits():
    with pytest.raises(ParameterError, match="input_limits"):
        rsrkit.LayerParameters(base_radius=0.045, link_length=0.04, input_limits=(1.0, 0.5))
    with pytest.raises(ParameterError, match="home_input"):
        rsrkit.LayerParameters(base_radius=0.045, link_length=0.04, home_input=4.0)


def test_unknown_preset_lists_valid_names():
    with pytest.raises(UnknownNameError, match="paper, paper_eq9"):
        rsrkit.preset("papr")


def test_unknown_model_lists_valid_names():
    with pytest.raises(UnknownNameError, match="rsr_double, rsr_double_uncoupled, rsr_single"):
        rsrkit.load("rsr_tripple")


def test_stack_needs_equal_radii_and_positive_layers():
    uneven = rsrkit.LayerParameters(base_radius=0.045, platform_radius=0.04, link_length=0.04)
    with pytest.raises(ParameterError, match="platform_radius == base_radius"):
        rsrkit.StackDesign(uneven, layers=2)
    for layers in (0, 17):  # 16 layers: nv 192 <= rsrkit.limits.MAX_NV
        with pytest.raises(ParameterError, match=r"layers must be an integer in \[1, 16\]"):
            rsrkit.StackDesign(rsrkit.PAPER, layers=layers)


@pytest.fixture
def single_folder(tmp_path):
    folder = tmp_path / "rsr_single"
    shutil.copytree(ROOT / "urdf" / "rsr_single", folder)
    return folder


def _edit(path, old, new, count=1):
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, count))


def test_yaml_frame_that_does_not_exist(single_folder):
    _edit(single_folder / "robot.yaml", "closedloop2_B", "closedloop9_B")
    with pytest.raises(ModelFormatError, match=r"robot\.yaml.*'closedloop9_B' does not exist"):
        load_folder(single_folder)


def test_yaml_loops_and_types_of_different_lengths(single_folder):
    _edit(single_folder / "robot.yaml", "type: [3d, 3d, 3d]", "type: [3d, 3d]")
    with pytest.raises(ModelFormatError, match=r"3 loop.*2 in type"):
        load_folder(single_folder)


def test_yaml_unknown_motor(single_folder):
    _edit(single_folder / "robot.yaml", "name_mot: [l1_input_1", "name_mot: [l1_inptu_1")
    with pytest.raises(ModelFormatError, match="motor 'l1_inptu_1' is not a joint"):
        load_folder(single_folder)


def test_urdf_with_a_cycle(single_folder):
    # make the platform the parent of the base: base -> platform -> base
    _edit(
        single_folder / "robot.urdf", '<parent link="l1_lower_1"/>', '<parent link="l1_upper_1"/>'
    )
    _edit(
        single_folder / "robot.urdf",
        '<parent link="l1_platform"/>\n    <child link="l1_upper_1"/>',
        '<parent link="closedloop1_A"/>\n    <child link="l1_upper_1"/>',
    )
    with pytest.raises(ModelFormatError, match="cycle"):
        load_folder(single_folder)


def test_urdf_with_a_missing_link(single_folder):
    _edit(single_folder / "robot.urdf", '<child link="l1_lower_2"/>', '<child link="l1_lowr_2"/>')
    with pytest.raises(ModelFormatError, match="child link 'l1_lowr_2', which does not exist"):
        load_folder(single_folder)


def test_urdf_with_a_bad_mimic(tmp_path):
    folder = tmp_path / "rsr_double"
    shutil.copytree(ROOT / "urdf" / "rsr_double", folder)
    _edit(folder / "robot.urdf", 'mimic joint="l1_passive_2"', 'mimic joint="l1_pasive_2"')
    with pytest.raises(ModelFormatError, match="mimics 'l1_pasive_2', which is not a joint"):
        load_folder(folder)


def test_generate_never_leaves_a_half_written_folder(tmp_path, monkeypatch):
    """If writing fails midway, the previous folders are untouched and nothing is left."""
    models = [generate(rsrkit.StackDesign(rsrkit.PAPER, n)) for n in (1, 2)]
    write_models(models, tmp_path)
    before = {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
    calls = {"n": 0}
    real = type(tmp_path).write_text

    def failing_write(self, *args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 3:
            raise OSError(28, "No space left on device")
        return real(self, *args, **kwargs)

    monkeypatch.setattr(type(tmp_path), "write_text", failing_write)
    changed = [generate(rsrkit.StackDesign(rsrkit.PAPER_EQ9, n)) for n in (1, 2)]
    with pytest.raises(rsrkit.RsrkitError, match="No space left"):
        write_models(changed, tmp_path)
    after = {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
    assert after == before


def test_a_single_layer_is_one_design_whether_called_coupled_or_not(tmp_path):
    """One layer has nothing to couple: StackDesign(coupled=False) is the coupled design,
    so generate --uncoupled then generate into the same folder is the same design (it was
    refused as "holds a different design" over byte-identical URDFs)."""
    from rsrkit.cli import main

    assert rsrkit.StackDesign(rsrkit.PAPER, 1, coupled=False) == rsrkit.StackDesign(rsrkit.PAPER)
    out = str(tmp_path / "L1")
    assert main(["generate", "--out", out, "--layers", "1", "--uncoupled"]) == 0
    first = (tmp_path / "L1" / "rsr_single" / "robot.yaml").read_bytes()
    assert main(["generate", "--out", out, "--layers", "1"]) == 0
    assert (tmp_path / "L1" / "rsr_single" / "robot.yaml").read_bytes() == first


def test_a_continuous_mimic_follower_is_refused_naming_what_it_may_be(tmp_path):
    """A coupling's follower must be revolute or prismatic (one coordinate); the refusal
    listed 'continuous' among the kinds it takes."""
    folder = shutil.copytree(ROOT / "urdf" / "rsr_double", tmp_path / "double")
    urdf = folder / "robot.urdf"
    text = urdf.read_text()
    old = '<joint name="l2_input_1" type="revolute">'
    assert old in text  # the premise: l2_input_1 follows l1_passive_1
    urdf.write_text(text.replace(old, '<joint name="l2_input_1" type="continuous">'))
    with pytest.raises(ModelFormatError, match="l2_input_1") as info:
        rsrkit.load(folder)
    assert "(revolute or prismatic)" in str(info.value)
