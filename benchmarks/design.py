"""Design-search throughput: designs evaluated per second, serial vs a local Dask cluster.

Run: python benchmarks/design.py [--designs N] [--samples N] [--workers N] [--search N]

Evaluates the same N random feasible candidates of the paper-envelope space (objectives: volume
and tilt@0.06, the issue's 2-objective case) in this process and on a local cluster of
``workers`` processes, side by side, and prints designs/s and their ratio; the two runs
must give identical results. With --search N it also times a whole search of N designs
on the cluster (the issue's target: 2 000 designs x 1e4 samples in under 2 minutes).
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

from rsrkit.errors import ParameterError
from rsrkit.rsr.design.evaluate import EvaluationSettings, evaluate, evaluate_all
from rsrkit.rsr.design.objectives import parse_objective
from rsrkit.rsr.design.search import BASELINES, TASKS_PER_WORKER, dask_client, search
from rsrkit.rsr.design.space import DesignSpace, Envelope, check_candidate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--designs", type=int, default=40)
    parser.add_argument("--samples", type=int, default=10_000)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--search", type=int, default=0, metavar="N")
    args = parser.parse_args()
    paper = dict(BASELINES)["paper double"]
    envelope = Envelope.of(paper)
    space = DesignSpace((0.02, 0.08), (0.02, 0.08), (1, 2, 3, 4), envelope)
    objectives = (parse_objective("volume"), parse_objective("tilt@0.06"))
    settings = EvaluationSettings(space, objectives, samples=args.samples)
    rng = np.random.default_rng(0)
    candidates = []  # feasible ones: rejected designs cost microseconds and say nothing
    while len(candidates) < args.designs:
        c = space.decode(rng.uniform(size=3))
        try:
            check_candidate(space, c)
        except ParameterError:
            continue
        if c not in candidates:
            candidates.append(c)
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"load average {os.getloadavg()[0]:.1f}; {len(candidates)} feasible designs x "
        f"{args.samples} samples, objectives volume + tilt@0.06"
    )
    tick = time.perf_counter()
    serial = [evaluate(c, settings, 0) for c in candidates]
    t_serial = time.perf_counter() - tick
    feasible = sum(e.feasible for e in serial)
    with dask_client(workers=args.workers) as client:
        # workers up, with rsrkit imported and warm
        client.gather(client.map(evaluate, candidates[:2], [settings] * 2, [0] * 2, pure=False))
        tick = time.perf_counter()
        # as the search sends them: a few runs of candidates per worker
        count = min(len(candidates), TASKS_PER_WORKER * args.workers)
        chunks = [candidates[k::count] for k in range(count)]
        futures = client.map(evaluate_all, chunks, [settings] * count, [0] * count, pure=False)
        found = dict(
            pair
            for chunk, done in zip(chunks, client.gather(futures), strict=True)
            for pair in zip(chunk, done, strict=True)
        )
        clustered = [found[c] for c in candidates]
        t_cluster = time.perf_counter() - tick
        same = clustered == serial
        print(
            f"serial:        {len(candidates) / t_serial:7.2f} designs/s ({t_serial:.1f} s; "
            f"{feasible} feasible)"
        )
        print(
            f"local cluster: {len(candidates) / t_cluster:7.2f} designs/s ({t_cluster:.1f} s, "
            f"{args.workers} workers); ratio {t_serial / t_cluster:.2f}x; identical results: {same}"
        )
        if args.search:
            tick = time.perf_counter()
            result = search(settings, args.search, seed=0, client=client, baselines=False)
            spent = time.perf_counter() - tick
            print(
                f"search of {args.search} designs x {args.samples} samples on the cluster: "
                f"{spent:.1f} s ({len(result.evaluations)} distinct, "
                f"{len(result.evaluations) / spent:.2f} designs/s; target: 2000 in < 120 s)"
            )


if __name__ == "__main__":
    main()
