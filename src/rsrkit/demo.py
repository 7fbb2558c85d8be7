"""The main job: build both mechanisms, solve them, report, and write what can be viewed."""

from __future__ import annotations

from pathlib import Path

from .branches import analyse_stack
from .finite_screws import finite_motion
from .mobility import format_report, mobility
from .parameters import PAPER
from .registry import MODELS, build


def _section(title: str) -> None:
    print()
    print(title)
    print("-" * len(title))


def run_demo(out: str | Path = "rsrkit-out") -> None:
    """Print the report of every registered mechanism (built in memory from ``PAPER``)."""
    _section("Models (paper preset: R = 44.97 mm, l = 39.24 mm per link)")
    mechanisms = []
    for name, design in MODELS.items():
        mech = build(PAPER, layers=design.layers, coupled=design.coupled)
        mechanisms.append(mech)
        couplings = ", ".join(f"{c.follower} = {c.multiplier:g} {c.leader}" for c in mech.couplings)
        print(f"{name}:")
        print(f"  nq {mech.model.nq}, nv {mech.model.nv}, loop rows {mech.loop_rows}")
        print(f"  motors: {', '.join(mech.actuation.motors)}")
        print(f"  couplings: {couplings or 'none'}")
        print(f"  home loop residual: {mech.loop_residual(mech.q_home):.3e} m")

    _section("Degrees of freedom at home (Jacobian rank, checked against screw theory)")
    for mech in mechanisms:
        report = mobility(mech)
        print(format_report(report))
        screws = analyse_stack(mech, report.q)
        same = screws.platform_twists.same_span(report.platform_twists)
        print(
            f"  screw theory (branch intersections, layer by layer): platform DOF {screws.dof}, "
            f"{'the same' if same else 'a DIFFERENT'} twist system"
        )

    _section("Finite motion of the top platform (sampled closed configurations)")
    for mech in mechanisms:
        for reference in ("base", "home"):
            print(finite_motion(mech, samples=6, reference=reference).statement)
