"""The verified claim of the design search (issue 16), as a script whose output is quoted.

Run: python benchmarks/design_claim.py [--budget N] [--samples N] [--serial]

Searches coupled stacks of 1-4 layers inside the paper's envelope (the radius and height
of the paper's double layer at home) for the reachable (z, rx, ry) volume and the tilt
at 60 mm, takes the front's best design on the volume, and re-checks that it beats the
paper's double layer: both volumes again on 40 000 shared Monte Carlo targets (a paired
standard error), and Pinocchio's closure solve on random reached targets of both.
"""

from __future__ import annotations

import argparse
import math

from rsrkit.reports import design_report
from rsrkit.rsr.design.evaluate import EvaluationSettings
from rsrkit.rsr.design.objectives import parse_objective
from rsrkit.rsr.design.search import BASELINES, dask_client, search
from rsrkit.rsr.design.space import DesignSpace, Envelope
from rsrkit.rsr.design.verify import check_volume_claim


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget", type=int, default=400)
    parser.add_argument("--samples", type=int, default=4000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--serial", action="store_true")
    args = parser.parse_args()
    paper = dict(BASELINES)["paper double"]
    envelope = Envelope.of(paper)
    space = DesignSpace((0.02, 0.08), (0.02, 0.08), (1, 2, 3, 4), envelope)
    objectives = (parse_objective("volume"), parse_objective("tilt@0.06"))
    settings = EvaluationSettings(space, objectives, samples=args.samples)
    print(
        f"envelope (the paper's double at home): radius {envelope.radius * 1e3:.2f} mm, "
        f"height {envelope.height * 1e3:.2f} mm"
    )
    if args.serial:
        result = search(settings, args.budget, seed=args.seed)
    else:
        with dask_client() as client:
            result = search(settings, args.budget, seed=args.seed, client=client)
    print(design_report(result))
    best = result.best("volume")
    check = check_volume_claim(best.candidate, paper, settings)
    c = best.candidate
    print(
        f"\nbest on volume: {c.layers} layers, R = {c.base_radius * 1e3:.2f} mm, l = "
        f"{c.link_length * 1e3:.2f} mm"
    )
    print(
        f"re-estimated on {check.samples} shared targets: {check.volume:.4f} vs the paper's "
        f"double {check.baseline_volume:.4f} m rad^2: difference {check.difference:.4f} +- "
        f"{check.difference_error:.4f} (paired standard error), margin {check.margin:+.1%}"
    )
    print(
        f"Pinocchio FK at random reached targets: {check.verified}/{check.checked} of the best "
        f"design's and {check.baseline_verified}/{check.baseline_checked} of the paper's "
        f"confirmed (designed mode, within limits, on the target; largest errors "
        f"{check.largest_position_error:.1e} m, {check.largest_rotation_error:.1e} rad; "
        f"{check.cold} solved from home without the closed-form seed); verified margin "
        f"{check.verified_margin:+.1%}"
    )
    tilt_best = result.best("tilt@0.06")
    base = dict(result.baselines)["paper double"]
    print(
        f"best on tilt@0.06: {tilt_best.candidate.as_dict()}: "
        f"{math.degrees(tilt_best.values['tilt@0.06']):.0f} deg vs the paper's double "
        f"{math.degrees(base.values['tilt@0.06']):.0f} deg"
    )


if __name__ == "__main__":
    main()
