"""The main job: build both mechanisms, solve them, report, and write what can be viewed."""

from __future__ import annotations

from pathlib import Path

from .parameters import PAPER
from .registry import MODELS, build


def _section(title: str) -> None:
    print()
    print(title)
    print("-" * len(title))


def run_demo(out: str | Path = "rsrkit-out") -> None:
    """Print the report of every registered mechanism (built in memory from ``PAPER``)."""
    _section("Models (paper preset: R = 44.97 mm, l = 39.24 mm per link)")
    for name, design in MODELS.items():
        mech = build(PAPER, layers=design.layers, coupled=design.coupled)
        couplings = ", ".join(f"{c.follower} = {c.multiplier:g} {c.leader}" for c in mech.couplings)
        print(f"{name}:")
        print(f"  nq {mech.model.nq}, nv {mech.model.nv}, loop rows {mech.loop_rows}")
        print(f"  motors: {', '.join(mech.actuation.motors)}")
        print(f"  couplings: {couplings or 'none'}")
        print(f"  home loop residual: {mech.loop_residual(mech.q_home):.3e} m")
