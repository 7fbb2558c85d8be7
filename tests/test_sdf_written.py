"""The folder ``rsrkit convert`` writes from an SDF: its URDF's numbers are in the canonical
form of rsrkit._canonical (issue 20), so the same SDF gives the same bytes on every CPU.

What the conversion computes (4x4 products, trig) is tested before writing in
tests/test_sdf.py: there the loops close at the SDF's reference pose to 1e-14, by
construction. Here the WRITTEN file is tested: against the SDF poses at the resolution of
the canonical form, its loops closed by rsrkit's own solve at home, and its bytes moved by
nothing an ulp of a computed value or NumPy's SIMD code paths can change.

Resolution of the written file (the rule of rsrkit._canonical): a length is rounded to 12
significant digits of its group, i.e. by at most half a grid step, 5e-12 of its group's
largest number, and never more than 5e-12 of the file's largest length L (the floor only
makes a finer grid coarser up to 1e-14 L); an origin's xyz therefore moves by at most
sqrt(3) * 5e-12 * L. An angle moves by at most half its 1e-12 grid step, plus as much
again when it is written as the constant k pi / 12 it rounds as: 1e-12 rad, so one rpy
rotation by at most 3e-12 rad, which moves a frame D away (D: the largest distance of any
frame from the root, doubled for the distance between two frames) by 3e-12 * 2 D. A frame
n joints down the tree accumulates at most n times that (first order; the second order is
below 1e-22 m).
"""

from __future__ import annotations

import contextlib
import math
import xml.etree.ElementTree as ET
from dataclasses import replace
from unittest import mock

import numpy as np
import pinocchio as pin
import pytest

import rsrkit
import rsrkit.core.io.sdf as sdf
import rsrkit.core.io.sdf.emit as emit
import rsrkit.core.io.urdf_elements as elements
from rsrkit.cli import main
from rsrkit.core.io.convert import convert
from rsrkit.core.io.sdf import read_sdf

from .file_numbers import value_changes
from .reference import load_reference, loop_residual
from .robot_corpus import CASSIE_DIR
from .simd_off import run_simd_off
from .test_sdf import CASES, MIXED, Built, _sdf_pose

pytestmark = pytest.mark.skipif(
    not CASSIE_DIR.is_dir(), reason=f"example-robot-data's Cassie not found at {CASSIE_DIR}"
)

#: Per number of the written file (module docstring): a length by 5e-12 of the file's
#: largest length, an angle by 1e-12 rad.
LENGTH_ROUNDING = 5e-12 * 1.000001  # the rule's decade margin
ANGLE_ROUNDING = 1e-12
#: Files whose SDF reference pose (all joints 0) puts the foot motors outside their limits
#: ([-2.44, -0.61] rad): loaded with respect_limits=False (the unrounded conversion too).
REFERENCE_OUTSIDE_LIMITS = {"cassie_reduced.sdf", "cassie_simple.sdf", "cassie_v2.sdf"}
#: Floating-point evaluation of the forward kinematics (the in-memory conversion meets
#: 1e-14 at its loops, tests/test_sdf.py).
EVALUATION = 1e-13


def _depths(root: ET.Element) -> dict[str, int]:
    """Link name -> number of URDF joints from the root to it."""
    parent = {j.find("child").get("link"): j.find("parent").get("link") for j in root.iter("joint")}

    def depth(link: str) -> int:
        n = 0
        while link in parent:
            link, n = parent[link], n + 1
        return n

    return {lk.get("name"): depth(lk.get("name")) for lk in root.iter("link")}


def _largest_length(root: ET.Element) -> float:
    values = [float(t) for o in root.iter("origin") for t in o.get("xyz", "0 0 0").split()]
    for tag, attributes in (("box", ("size",)), ("cylinder", ("radius", "length"))):
        for e in root.iter(tag):
            values += [float(t) for a in attributes for t in e.get(a, "0").split()]
    values += [float(e.get("radius")) for e in root.iter("sphere")]
    return max(abs(v) for v in values)


def _bounds(written: str, reach: float) -> tuple[dict[str, float], dict[str, float]]:
    """Per link: the bound on its position error [m] and on its rotation error [rad]."""
    root = ET.fromstring(written)
    per_joint_p = math.sqrt(3) * LENGTH_ROUNDING * _largest_length(root)
    per_joint_p += 3 * ANGLE_ROUNDING * 2 * reach
    per_joint_r = 3 * ANGLE_ROUNDING
    depths = _depths(root)
    return (
        {k: n * per_joint_p + EVALUATION for k, n in depths.items()},
        {k: n * per_joint_r + EVALUATION for k, n in depths.items()},
    )


def _written(conv, tmp_path) -> str:
    folder = sdf.write_model_folder(conv, tmp_path / "out")
    return (folder / "robot.urdf").read_text(encoding="utf-8")


@pytest.mark.parametrize("name", sorted(CASES))
def test_written_links_sit_at_their_sdf_poses_to_the_canonical_resolution(name, tmp_path):
    conv = read_sdf(CASSIE_DIR / name)
    written = _written(conv, tmp_path)
    b = Built(replace(conv, urdf_xml=written))
    model = ET.parse(CASSIE_DIR / name).getroot().find("model")
    poses = {lk.get("name"): _sdf_pose(lk.find("pose")) for lk in model.findall("link")}
    root = pin.SE3.Identity() if b.model.existFrame("world") else poses["pelvis"]
    wanted = {link: root.actInv(X) for link, X in poses.items()}
    reach = max(float(np.linalg.norm(X.translation)) for X in wanted.values())
    bound_p, bound_r = _bounds(written, reach)
    pin.framesForwardKinematics(b.model, b.data, b.q_of(dict(conv.reference_q)))
    worst = 0.0
    for link, want in wanted.items():
        got = b.data.oMf[b.model.getFrameId(link)]
        dp = float(np.linalg.norm(got.translation - want.translation))
        dr = float(np.linalg.norm(pin.log3(want.rotation.T @ got.rotation)))
        assert dp <= bound_p[link] and dr <= bound_r[link], (link, dp, dr, bound_p[link])
        worst = max(worst, dp)
    # the rounding is there (1.04e-12 m measured): the computed poses sit within 1e-15 m
    assert worst > 1e-14
    # the loops, open in the written file by at most the two sides' bounds
    dp, dr = b.gaps(b.q_of(dict(conv.reference_q)))
    frames = [f for a, c, _ in conv.loops for f in (a, c)]
    assert dp <= 2 * max(bound_p[f] for f in frames), dp
    assert dr <= 2 * max(bound_r[f] for f in frames), dr


@pytest.mark.parametrize("name", sorted(CASES))
def test_written_loops_close_after_rsrkits_solve_at_home(name, tmp_path):
    """The loader solves home on the written file; the closure then holds to the usual
    tolerance, checked again by the independent reference (Pinocchio frames, no rsrkit)."""
    folder = sdf.write_model_folder(read_sdf(CASSIE_DIR / name), tmp_path / "out")
    mech = rsrkit.load(folder, respect_limits=name not in REFERENCE_OUTSIDE_LIMITS)
    bound = mech.tolerance * mech.scale
    assert mech.loop_residual(mech.q0) <= bound
    ref = load_reference(folder)
    assert np.abs(loop_residual(ref, mech.q0)).max() <= bound


# ------------------------------------------------------------------------------------------
# the bytes


def _mixed_sdf(tmp_path):
    path = tmp_path / "mixed.sdf"
    path.write_text(MIXED, encoding="utf-8")
    return path


def _sources(tmp_path) -> dict[str, str]:
    return {"cassie": "cassie", "mixed": str(_mixed_sdf(tmp_path))}


def _converted(source: str, out) -> str:
    convert(source, out)
    return (out / "robot.urdf").read_text(encoding="utf-8")


#: The round-off a computed zero carries at Cassie's scale (an ulp of 0.1 m).
ZERO_NOISE = float(np.spacing(0.1))


def _shifted(direction: float):
    """Patches for the number writers of the SDF emitter and of the URDF elements it
    writes with: every nonzero number one ulp toward
    ``direction``, and every zero of a pose, axis, size or colour (what ``vec`` writes)
    replaced by ZERO_NOISE of that sign. Zeros written alone (a joint's friction, a
    limit) are the SDF's exact inputs and stay 0."""
    real_num, real_vec = elements.num, elements.vec
    sign = math.copysign(1.0, direction)

    def num(x):
        x = float(x)
        return real_num(float(np.nextafter(x, direction)) if x else x)

    def vec(values):
        return real_vec([float(v) if v else sign * ZERO_NOISE for v in values])

    stack = contextlib.ExitStack()
    for module in (emit, elements):
        stack.enter_context(mock.patch.multiple(module, num=num, vec=vec))
    return stack


@pytest.mark.parametrize("which", ["cassie", "mixed"])
def test_one_ulp_on_every_computed_value_leaves_the_written_bytes(which, tmp_path):
    """Every number the converter writes (poses from 4x4 products and trig, inertias
    divided among copies, limits) moved by one ulp up, then down, before the rounding."""
    source = _sources(tmp_path)[which]
    reference = _converted(source, tmp_path / "ref")
    for k, direction in enumerate((math.inf, -math.inf)):
        with _shifted(direction):
            moved = _converted(source, tmp_path / f"moved{k}")
        assert value_changes(reference, moved) == [], direction
        assert moved == reference


def test_the_shift_reaches_the_numbers(tmp_path):
    """The perturbation above is real: it changes the computed (in-memory) text."""
    path = str(CASSIE_DIR / "cassie.sdf")
    reference = read_sdf(path).urdf_xml
    with _shifted(math.inf):
        moved = read_sdf(path).urdf_xml
    assert len(value_changes(reference, moved)) > 500


def test_convert_with_numpys_simd_paths_off_writes_the_same_bytes(tmp_path):
    sources = _sources(tmp_path)
    code = (
        "import sys\n"
        "from rsrkit.cli import main\n"
        "for source, out in zip(sys.argv[1::2], sys.argv[2::2]):\n"
        "    assert main(['convert', source, out]) == 0, source\n"
    )
    argv = [a for which, s in sources.items() for a in (s, str(tmp_path / f"off_{which}"))]
    run_simd_off(code, *argv)
    for which, source in sources.items():
        assert main(["convert", source, str(tmp_path / f"on_{which}")]) == 0
        for f, kind in (("robot.urdf", "xml"), ("robot.yaml", "yaml")):
            new, normal = tmp_path / f"off_{which}" / f, tmp_path / f"on_{which}" / f
            assert value_changes(normal.read_text(), new.read_text(), kind) == [], (which, f)
            assert new.read_bytes() == normal.read_bytes(), (which, f)
