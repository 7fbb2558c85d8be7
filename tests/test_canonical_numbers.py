"""Generated files hold their numbers in one canonical form (rsrkit._canonical), so the same
design gives the same bytes on every CPU: tested the way it failed (a computed angle one
ulp off on an AMD EPYC), by moving every computed value by one ulp, and by regenerating
with NumPy's SIMD code paths turned off."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from decimal import Decimal
from unittest import mock

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rsrkit
import rsrkit._compat.yourdfpy as urdf_writer
import rsrkit.interop.mjcf as mjcf
import rsrkit.rsr.generator as generator
from rsrkit._canonical import (
    ANGLE_EXPONENT,
    SIGNIFICANT_DIGITS,
    canonical_angle,
    canonical_groups,
    canonical_urdf,
    decade,
    number_text,
    quantize,
)
from rsrkit.rsr.registry import MODELS

from .conftest import ROOT
from .file_numbers import value_changes
from .simd_off import run_simd_off

#: The committed models and a few others: 1 mm and 10 m scales, three layers.
DESIGNS = {
    **MODELS,
    "1mm": rsrkit.StackDesign(
        rsrkit.LayerParameters(
            base_radius=0.001,
            link_length=0.0008,
            link_radius=0.0001,
            knee_radius=0.0001,
            platform_thickness=0.0001,
        )
    ),
    "10m": rsrkit.StackDesign(
        rsrkit.LayerParameters(
            base_radius=10.0,
            link_length=8.0,
            link_radius=0.5,
            knee_radius=0.8,
            platform_thickness=0.5,
        ),
        layers=2,
    ),
    "eq9_3_layers": rsrkit.StackDesign(rsrkit.PAPER_EQ9, layers=3),
    "paper_3_uncoupled": rsrkit.StackDesign(rsrkit.PAPER, layers=3, coupled=False),
}


def _significant_digits(text: str) -> int:
    digits = Decimal(text).normalize().as_tuple().digits
    return len(digits)


# ------------------------------------------------------------------------------------------
# the number form


@settings(max_examples=300, deadline=None)
@given(
    st.floats(allow_nan=False, allow_infinity=False, min_value=-1e30, max_value=1e30),
    st.integers(min_value=-30, max_value=5),
)
def test_canonical_text_reads_back_within_half_a_grid_step(x, exponent):
    q = quantize(x, exponent)
    text = number_text(q)
    assert float(text) == q  # the text is the rounded value, exactly
    assert not text.startswith("-0.0") or q != 0.0
    assert _significant_digits(text) <= 15
    top = decade(x)
    step = 10.0 ** (exponent if top is None else max(exponent, top - 14))
    assert abs(q - x) <= 0.5 * step * (1 + 1e-12) + 4 * np.spacing(abs(x) + abs(q))
    assert quantize(q, exponent) == q  # rounding twice changes nothing


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(min_value=-1e3, max_value=1e3), min_size=1, max_size=6))
def test_a_group_keeps_12_digits_of_its_largest(values):
    (rounded,) = canonical_groups([("length", values)])
    top = max(abs(v) for v in values)
    for v, r in zip(values, rounded, strict=True):
        # half a step of 10**(decade - 11): at most 5e-12 of the group's largest (the docs)
        assert abs(r - v) <= 5e-12 * top * (1 + 1e-6) + 4 * np.spacing(top)
        assert _significant_digits(number_text(r)) <= SIGNIFICANT_DIGITS + 1


def test_angles_sit_on_the_absolute_grid():
    # the two machines' -2 pi / 3 (an ulp apart) are written as the constant
    assert number_text(canonical_angle(-2.0943951023931957)) == "-2.0943951023931953"
    assert number_text(canonical_angle(-2.094395102393196)) == "-2.0943951023931953"
    assert number_text(canonical_angle(math.pi)) == "3.141592653589793"
    assert number_text(canonical_angle(1.2345678901234567)) == "1.234567890123"
    assert (
        abs(canonical_angle(1.2345678901234567) - 1.2345678901234567) <= 0.5 * 10.0**ANGLE_EXPONENT
    )
    assert number_text(canonical_angle(-0.0)) == "0.0"
    assert number_text(canonical_angle(6.123233995736766e-17)) == "0.0"  # cos(pi / 2)


def test_noise_and_negative_zero_are_written_as_zero():
    inertia, lever = canonical_groups(
        [
            ("inertia", [6.926791757661339e-08, -2.3123833850000896e-23, 1.8297963269595145e-06]),
            ("length", [-0.0, 5e-324, -0.016914336855147927]),
        ]
    )
    assert [number_text(v) for v in inertia] == ["6.926791758e-08", "0.0", "1.82979632696e-06"]
    assert [number_text(v) for v in lever] == ["0.0", "0.0", "-0.0169143368551"]
    assert number_text(quantize(0.0048000000000000004, -13)) == "0.0048"


def test_a_scale_at_a_power_of_ten_picks_one_grid():
    """0.1 computed one ulp low must not get a grid ten times finer."""
    for x in (0.1, 1e-3, 10.0, 1.0):
        assert (
            decade(float(np.nextafter(x, 0.0)))
            == decade(x)
            == decade(float(np.nextafter(x, 2 * x)))
        )
    low = canonical_groups([("length", [float(np.nextafter(0.1, 0.0)), 0.0866025403784439])])
    high = canonical_groups([("length", [0.1, 0.0866025403784439])])
    assert low == high


def test_a_computed_zero_in_a_large_model_is_zero():
    """The floor: a whole group of rounding noise (1e-17 m) in a 0.05 m model is 0."""
    rounded = canonical_groups([("length", [0.05, 0.0, 0.0]), ("length", [1e-17, -3e-18, 0.0])])
    assert rounded[1] == [0.0, 0.0, 0.0]


def test_a_prismatic_no_limit_does_not_coarsen_the_geometry():
    """A prismatic range of +-1e16 m (SDF's "no limit") is its own kind, not a length."""
    from lxml import etree

    root = etree.fromstring(
        b'<robot name="r"><link name="a"/><link name="b"/>'
        b'<joint name="j" type="prismatic"><parent link="a"/><child link="b"/>'
        b'<origin xyz="0.021 0.135 0.0" rpy="0 0 0"/>'
        b'<limit lower="-1e16" upper="1e16" effort="1" velocity="1"/></joint></robot>'
    )
    canonical_urdf(root)
    assert root.find("joint/origin").get("xyz") == "0.021 0.135 0.0"
    assert root.find("joint/limit").get("upper") == "1e+16"


# ------------------------------------------------------------------------------------------
# the generator's files


def _shift_every_number(root, direction: float) -> None:
    """Move every number of a URDF tree by one ulp toward ``direction`` (zeros included)."""
    for element in root.iter():
        for attribute, text in element.attrib.items():
            try:
                values = [float(t) for t in text.split()]
            except ValueError:
                continue
            if values:
                moved = (repr(float(np.nextafter(v, direction))) for v in values)
                element.set(attribute, " ".join(moved))


def _generate_shifted(design, direction: float):
    """The generator's files with every computed number one ulp away before rounding: the
    URDF's (the tree yourdfpy builds) and the sidecar's home configuration."""

    def shifted_canonical_urdf(root):
        _shift_every_number(root, direction)
        canonical_urdf(root)

    def shifted_angle(x):
        return canonical_angle(float(np.nextafter(x, direction)))

    with (
        mock.patch.object(urdf_writer, "canonical_urdf", shifted_canonical_urdf),
        mock.patch.object(generator, "canonical_angle", shifted_angle),
    ):
        return generator.generate(design)


@pytest.mark.parametrize("name", sorted(DESIGNS))
def test_one_ulp_on_every_computed_value_leaves_the_bytes(name):
    design = DESIGNS[name]
    reference = generator.generate(design)
    for direction in (math.inf, -math.inf):
        moved = _generate_shifted(design, direction)
        assert value_changes(reference.urdf_xml, moved.urdf_xml) == [], direction
        assert moved.urdf_xml == reference.urdf_xml
        assert moved.sidecar.to_yaml() == reference.sidecar.to_yaml()


def test_the_shift_reaches_the_numbers():
    """The perturbation of the test above is real: without the rounding it changes the text."""
    design = DESIGNS["rsr_single"]
    reference = generator.generate(design)
    with mock.patch.object(
        urdf_writer, "canonical_urdf", lambda root: _shift_every_number(root, math.inf)
    ):
        raw = generator.generate(design).urdf_xml
    assert len(value_changes(reference.urdf_xml, raw)) > 100


def test_generate_with_numpys_simd_paths_off_writes_the_committed_bytes(tmp_path):
    code = "import sys\nfrom rsrkit.cli import main\n"
    code += "sys.exit(main(['generate', '--out', sys.argv[1]]))"
    run_simd_off(code, str(tmp_path))
    for name in sorted(MODELS):
        for f, kind in (("robot.urdf", "xml"), ("robot.yaml", "yaml")):
            new, committed = tmp_path / name / f, ROOT / "urdf" / name / f
            assert value_changes(committed.read_text(), new.read_text(), kind) == [], (name, f)
            assert new.read_bytes() == committed.read_bytes(), (name, f)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_the_committed_files_are_in_the_canonical_form(name):
    """Rounding the committed URDF's numbers again changes no byte (the form is a fixed
    point), and no number has more digits than its grid gives (12 significant digits, 13
    for an angle above 1 rad on the 1e-12 grid, 17 for the constants k pi / 12) or a minus zero."""
    from lxml import etree

    path = ROOT / "urdf" / name / "robot.urdf"
    tree = etree.parse(str(path))
    canonical_urdf(tree.getroot())
    text = etree.tostring(tree, pretty_print=True, xml_declaration=True, encoding="utf-8")
    assert text == path.read_bytes()
    for element in tree.iter():
        for value in element.attrib.values():
            for token in value.split():
                try:
                    float(token)
                except ValueError:
                    continue
                assert not token.startswith("-0.0") or float(token) != 0.0, token
                exact_angle = any(float(token) == k * math.pi / 12 for k in range(-48, 49))
                assert exact_angle or _significant_digits(token) <= SIGNIFICANT_DIGITS + 1, token


def test_value_changes_name_the_value_and_how_far_it_moved():
    """The comparison the freshness tests use reports the moved number, not just "differs"."""
    committed = (ROOT / "urdf" / "rsr_single" / "robot.urdf").read_text()
    old = 'rpy="0.0 0.0 -2.0943951023931953"'
    moved = committed.replace(old, 'rpy="0.0 0.0 -2.0943951023941953"', 1)
    assert old in committed and moved != committed
    (line,) = value_changes(committed, moved)
    assert "@rpy" in line and "-2.0943951023931953" in line and "moved by 1e-12" in line


@pytest.mark.parametrize("name", sorted(MODELS))
def test_one_ulp_on_every_number_of_the_mjcf_leaves_its_bytes(name):
    """The MJCF export is computed from Pinocchio's kinematics at home (Eigen, libm, BLAS):
    moving each of its numbers by one ulp before the rounding changes nothing."""
    mech = rsrkit.load(name)
    reference = mjcf.export_mjcf(mech).xml
    rounding = mjcf._canonical

    for direction in (math.inf, -math.inf):

        def shifted(root, direction=direction):
            for element in root.iter():
                for attribute, text in element.attrib.items():
                    if mjcf._mjcf_kind(None, element, attribute) is not None:
                        moved = (
                            repr(float(np.nextafter(float(v), direction))) for v in text.split()
                        )
                        element.set(attribute, " ".join(moved))
            rounding(root)

        with mock.patch.object(mjcf, "_canonical", shifted):
            moved = mjcf.export_mjcf(mech).xml
        assert value_changes(reference, moved) == [], direction
        assert moved == reference


@pytest.mark.parametrize("k", [-48, -8, -3, -1, 1, 2, 3, 6, 8, 12, 24, 48])
def test_an_angle_near_a_multiple_of_pi_over_12_is_that_constant(k):
    """The angles of the mechanisms (pi, -2 pi / 3, pi / 4, ...) are written as the double
    a reader compares with, from any of its neighbours a libm may return; an angle
    2e-12 rad away from the multiple is not snapped."""
    exact = k * math.pi / 12
    for ulps in range(-4, 5):
        x = exact
        for _ in range(abs(ulps)):
            x = np.nextafter(x, math.inf if ulps > 0 else -math.inf)
        assert canonical_angle(float(x)) == exact
    assert canonical_angle(exact + 2e-12) != exact
    assert abs(canonical_angle(exact + 2e-12) - (exact + 2e-12)) <= 5e-13


def test_the_committed_revolute_limits_are_exactly_pi():
    """The shipped models' passive revolutes span [-pi, pi] and the inputs [0, pi], as
    the design says, exactly (a full turn is recognised by comparing with pi)."""
    root = ET.parse(ROOT / "urdf" / "rsr_double" / "robot.urdf").getroot()
    for joint in root.iter("joint"):
        limit = joint.find("limit")
        if joint.get("type") != "revolute" or limit is None:
            continue
        lower, upper = float(limit.get("lower")), float(limit.get("upper"))
        assert (lower, upper) in ((0.0, math.pi), (-math.pi, math.pi)), joint.get("name")
