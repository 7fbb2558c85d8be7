"""The main job: build both mechanisms, solve them, report, and write what can be viewed."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pinocchio as pin

from . import compiled_status
from .core.analysis.mobility import mobility
from .demo_outputs import write_demo_outputs
from .errors import ModelFormatError
from .reports import (
    dof_report,
    format_dof_by_layers,
    second_opinion_report,
    trajectory_summary,
    workspace_comparison,
)
from .rsr import closed_form
from .rsr.branches import analyse_stack
from .rsr.dof import dof_by_layers
from .rsr.finite_screws import finite_motion
from .rsr.kinematics import top_task
from .rsr.parameters import PAPER
from .rsr.registry import MODELS, build, load
from .rsr.stack import Stack

__all__ = [
    "DEMO_INPUTS",
    "run_demo",
]


#: Inputs shown by the demo [rad]: home, a moderate tilt, a larger one.
DEMO_INPUTS = (
    (math.radians(45.0),) * 3,
    tuple(math.radians(v) for v in (40.0, 45.0, 50.0)),
    tuple(math.radians(v) for v in (35.0, 55.0, 45.0)),
)


def _section(title: str) -> None:
    print()
    print(title)
    print("-" * len(title))


def _models() -> dict[str, Stack]:
    _section("Models (paper preset: R = 44.97 mm, l = 39.24 mm per link)")
    mechs = {}
    for name, design in MODELS.items():
        mech = load(name)
        if not isinstance(mech, Stack):  # the registered folder lost its design record
            raise ModelFormatError(f"urdf/{name}/robot.yaml has no rsrkit.design record")
        built = build(design.layer, layers=design.layers, coupled=design.coupled)
        same = list(built.model.names) == list(mech.model.names) and np.array_equal(
            built.q0, mech.q0
        )
        couplings = ", ".join(f"{c.follower} = {c.multiplier:g} {c.leader}" for c in mech.couplings)
        print(
            f"{name}:  (urdf/{name}/, {'identical to' if same else 'DIFFERS from'} the generator)"
        )
        print(f"  nq {mech.model.nq}, nv {mech.model.nv}, loop rows {mech.loop_rows}")
        print(f"  motors: {', '.join(mech.actuation.motors)}")
        print(f"  couplings: {couplings or 'none'}")
        print(f"  home loop residual: {mech.loop_residual(mech.q0):.3e} m")
        mechs[name] = mech
    return mechs


def _degrees_of_freedom(mechs: dict[str, Stack]) -> None:
    _section("Degrees of freedom at home (Jacobian rank, checked against screw theory)")
    for mech in mechs.values():
        report = mobility(mech)
        print(dof_report(report))
        screws = analyse_stack(mech, report.q)
        same = screws.platform_twists.same_span(report.platform_twists)
        print(
            f"  screw theory (branch intersections, layer by layer): platform DOF {screws.dof}, "
            f"{'the same' if same else 'a DIFFERENT'} twist system"
        )

    _section("Degrees of freedom as a function of the number of layers (at home)")
    print(format_dof_by_layers(dof_by_layers(PAPER)))
    _section("Finite motion of the top platform (sampled closed configurations)")
    for mech in mechs.values():
        for reference in ("base", "home"):
            print(finite_motion(mech, samples=6, reference=reference).statement)


def _closed_form_top(mech: Stack, motors: np.ndarray):
    top = closed_form.design_poses(mech.design, motors).top
    return top.position[0], top.rotation[0]


def _kinematics(mechs: dict[str, Stack]) -> None:
    _section("Forward kinematics (Pinocchio proximal solve) vs the paper's closed form")
    for name, mech in mechs.items():
        print(f"{name}:")
        for beta in DEMO_INPUTS:
            motors = np.array(beta * (len(mech.actuation.motors) // 3))
            sol = mech.forward_kinematics(motors)
            position, rotation = _closed_form_top(mech, motors)
            dp = np.linalg.norm(sol.top.translation - position)
            dr = np.linalg.norm(pin.log3(rotation.T @ sol.top.rotation))
            p = sol.top.translation * 1e3
            tilt = math.degrees(np.linalg.norm(pin.log3(sol.top.rotation)))
            deg = "/".join(f"{math.degrees(b):.0f}" for b in beta)
            print(
                f"  beta {deg} deg: top at ({p[0]:7.3f}, {p[1]:7.3f}, {p[2]:7.3f}) mm, tilt "
                f"{tilt:6.3f} deg; {sol.iterations} it, residual {sol.residual:.1e} m, "
                f"{sol.mode}; vs closed form {dp:.1e} m, {dr:.1e} rad"
            )
    _section("Inverse kinematics (damped least squares on the closed-loop Jacobian)")
    for name in ("rsr_single", "rsr_double"):
        mech = mechs[name]
        for beta in DEMO_INPUTS[1:]:
            z, rx, ry = top_task(mech, mech.forward_kinematics(beta, tol=1e-15).q)
            for branch in ("inward", "outward"):
                try:
                    ik = mech.height_tilt_ik(z, rx, ry, branch=branch)
                except Exception as exc:  # an unreachable branch is a result, not a crash
                    print(f"  {name} {branch}: {exc}")
                    continue
                exact = closed_form.inverse_kinematics(
                    z, rx, ry, mech.design.layer, layers=mech.design.layers, branch=branch
                ).beta[0]
                deg = ", ".join(f"{math.degrees(b):8.4f}" for b in ik.beta)
                print(
                    f"  {name} z {z * 1e3:7.3f} mm, r ({math.degrees(rx):6.2f}, "
                    f"{math.degrees(ry):6.2f}) deg, {branch:7s}: beta ({deg}) deg in "
                    f"{ik.iterations} steps; vs closed form {np.abs(ik.beta - exact).max():.1e} rad"
                )


def _outputs(out: str | Path) -> None:

    _section(f"Pages and plots (written to {out}/)")
    for path in write_demo_outputs(out):
        print(f"  {Path(path).resolve()}")
    print("  open the .html file in a browser: it runs offline, no server needed")


def _motion() -> None:

    _section("The paper's trajectory (eqs. 41-43): theory vs constrained-dynamics simulation")
    print(trajectory_summary())
    _section("Workspace: single vs double layer (and taller stacks)")
    print(workspace_comparison())


def _second_opinion(mechs: dict[str, Stack]) -> None:

    _section("A second engine: the same models exported to MJCF and settled in MuJoCo")
    print(second_opinion_report(mechs, DEMO_INPUTS[1:2]))


def run_demo(out: str | Path = "rsrkit-out") -> None:
    """Build, load and solve every registered mechanism, print the report and write the
    viewable outputs into ``out``."""
    print(f"compiled code: {compiled_status()}")  # which paths run
    mechs = _models()
    _degrees_of_freedom(mechs)
    _kinematics(mechs)
    _motion()
    _second_opinion(mechs)
    _outputs(out)
