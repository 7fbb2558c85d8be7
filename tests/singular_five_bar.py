"""A planar five-bar (a quadruped's leg) whose neutral configuration is closed and
singular: both knees folded flat on the x axis, the legs meeting at the origin, every
link collinear (the tips can only move along y to first order there). Built for the
tests of the home search (tests/test_home.py) and of the robot options
(tests/test_cli_flags.py).
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["HALF_SPAN", "SHIN", "SIDECAR", "THIGH", "five_bar_urdf", "write_five_bar"]

HALF_SPAN = 0.1  # motors at x = -+0.1 m
THIGH = 0.25  # proximal links [m], pointing to the other side at zero
SHIN = 0.15  # distal links [m], folded back at zero: THIGH - SHIN = HALF_SPAN


def _link(name: str) -> str:
    return (
        f'<link name="{name}"><inertial><mass value="0.1"/>'
        '<inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>'
    )


def _revolute(name: str, parent: str, child: str, xyz: str) -> str:
    return (
        f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}"/><axis xyz="0 0 1"/>'
        '<limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>'
    )


def _fixed(name: str, parent: str, child: str, xyz: str) -> str:
    return (
        f'<joint name="{name}" type="fixed"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}"/></joint>'
    )


def five_bar_urdf() -> str:
    """The URDF text: motors mot_l/mot_r at x = -+HALF_SPAN, knees knee_l/knee_r, tips
    end_l/end_r (the loop's two frames), every revolute about z within [-2.5, 2.5] rad."""
    parts = [_link("base")]
    for side, sign in (("l", -1.0), ("r", 1.0)):
        toward = -sign  # each thigh points toward the other side
        parts += [_link(f"thigh_{side}"), _link(f"shin_{side}"), _link(f"end_{side}")]
        thigh, shin, end = f"thigh_{side}", f"shin_{side}", f"end_{side}"
        parts.append(_revolute(f"mot_{side}", "base", thigh, f"{sign * HALF_SPAN} 0 0"))
        parts.append(_revolute(f"knee_{side}", thigh, shin, f"{toward * THIGH} 0 0"))
        parts.append(_fixed(f"tip_{side}", shin, end, f"{-toward * SHIN} 0 0"))
    return '<robot name="five_bar_flat">' + "".join(parts) + "</robot>"


SIDECAR = "closed_loop: [['end_l', 'end_r']]\ntype: ['3d']\nname_mot: ['mot_l', 'mot_r']\n"


def write_five_bar(folder: Path) -> Path:
    """robot.urdf + robot.yaml (a 3d loop end_l-end_r, motors mot_l, mot_r) in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "robot.urdf").write_text(five_bar_urdf())
    (folder / "robot.yaml").write_text(SIDECAR)
    return folder
