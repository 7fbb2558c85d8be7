"""Multi-objective design search: NSGA-II (pymoo) over a design space, evaluated on Dask.

Why pymoo: NSGA-II is a population method, so each generation is one batch of
independent evaluations (what a cluster wants), and pymoo's run is fixed by its seed and
the objective values alone. Optuna's multi-objective samplers are trial-by-trial and
would need a batch layer on top. Each candidate is measured by
[`rsrkit.rsr.design.evaluate.evaluate`][], a pure function of (candidate, settings,
seed): the same seed gives the same front serially, on a local cluster or on a remote
one, whatever the order in which workers answer and even when a worker dies (Dask
re-runs its tasks elsewhere).

The paper's designs ([`BASELINES`][]) are candidates of the search: each is evaluated
first, with the same settings and Monte Carlo targets as every other candidate, and the
feasible ones seed NSGA-II's first population. A baseline outside the space (a layer
count it does not allow, R or l outside its bounds, a home pose outside the envelope) is
infeasible, with the reason. So every feasible baseline is on the front or dominated by
(or equal to) a design of the front.

The front is the set of feasible evaluated candidates that no other feasible candidate
dominates (all objectives at least as good, one better), best first on the first
objective; candidates with equal objective values count once (the one with fewer layers,
then smaller R and l).
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import tempfile
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from ..._progress import bar
from ..._validate import integer
from ...errors import ParameterError, RsrkitError
from ..parameters import PAPER, PAPER_EQ9
from .evaluate import Evaluation, EvaluationSettings, evaluate, evaluate_all
from .space import Candidate

__all__ = [
    "BASELINES",
    "MAX_BUDGET",
    "MAX_POPULATION",
    "MAX_SEED",
    "MAX_TARGETS",
    "MAX_WORKERS",
    "TASKS_PER_WORKER",
    "SearchResult",
    "check_work",
    "dask_client",
    "pareto_front",
    "search",
]

#: The paper's designs, evaluated on the same objectives (both readings of its L).
BASELINES: tuple[tuple[str, Candidate], ...] = (
    ("paper single", Candidate(PAPER.base_radius, PAPER.link_length, 1)),
    ("paper double", Candidate(PAPER.base_radius, PAPER.link_length, 2)),
    ("paper_eq9 single", Candidate(PAPER_EQ9.base_radius, PAPER_EQ9.link_length, 1)),
    ("paper_eq9 double", Candidate(PAPER_EQ9.base_radius, PAPER_EQ9.link_length, 2)),
)


@dataclass(frozen=True)
class SearchResult:
    """What a search found.

    Attributes:
        settings: how candidates were measured.
        seed: the seed of the search and of the Monte Carlo targets.
        budget: candidate evaluations the search was allowed.
        evaluations: every distinct candidate evaluated, in the order first asked (the
            baselines first).
        front: the Pareto front of the evaluations (module docstring).
        baselines: (name, evaluation) of the paper's designs, candidates like the others
            (module docstring).
        runner: "serial" or the Dask scheduler's address.
        seconds: wall-clock time of the search [s].
    """

    settings: EvaluationSettings
    seed: int
    budget: int
    evaluations: tuple[Evaluation, ...]
    front: tuple[Evaluation, ...]
    baselines: tuple[tuple[str, Evaluation], ...]
    runner: str
    seconds: float

    @property
    def keys(self) -> tuple[str, ...]:
        return tuple(o.key for o in self.settings.objectives)

    def best(self, key: str | None = None) -> Evaluation:
        """The front's best design on objective ``key`` (default: the first)."""
        key = key or self.keys[0]
        spec = {o.key: o for o in self.settings.objectives}.get(key)
        if spec is None:
            raise ParameterError(f"unknown objective {key!r}; this search has {list(self.keys)}")
        if not self.front:
            raise ParameterError("the search found no feasible design")
        return min(self.front, key=lambda e: (spec.minimised(e.values[key]), _order(e)))

    def to_json(self) -> dict[str, object]:
        return {
            "seed": self.seed,
            "budget": self.budget,
            "evaluated": len(self.evaluations),
            "feasible": sum(e.feasible for e in self.evaluations),
            "runner": self.runner,
            "seconds": self.seconds,
            "samples": self.settings.samples,
            "margin": self.settings.margin,
            "space": self.settings.space.as_dict(),
            "objectives": [
                {"key": o.key, "unit": o.unit, "sense": "max" if o.maximise else "min"}
                for o in self.settings.objectives
            ],
            "front": [e.to_json() for e in self.front],
            "baselines": [{"name": n, **e.to_json()} for n, e in self.baselines],
        }


def pareto_front(evaluations: Sequence[Evaluation], settings: EvaluationSettings):
    """The feasible evaluations no other feasible one dominates, best first on the first
    objective (ties: by the candidate's dimensions)."""
    feasible = [e for e in evaluations if e.feasible]
    if not feasible:
        return ()
    F = np.array([[o.minimised(e.values[o.key]) for o in settings.objectives] for e in feasible])
    keep = []
    for i in range(len(feasible)):
        dominated = np.all(F <= F[i], axis=1) & np.any(F < F[i], axis=1)
        if not dominated.any():
            keep.append(i)
    # designs with equal objectives are one point of the front: keep the first by size
    points: dict[tuple, Evaluation] = {}
    for i in sorted(keep, key=lambda i: (tuple(F[i]), _order(feasible[i]))):
        points.setdefault(tuple(F[i]), feasible[i])
    return tuple(points.values())


def _order(e: Evaluation) -> tuple:
    c = e.candidate
    return (c.layers, c.base_radius, c.link_length)


#: Most candidate evaluations a search may ask (about 12 ms each with 10^4 samples on one
#: core: 10^5 is 20 minutes on one core).
MAX_BUDGET = 100_000
#: Most Monte Carlo targets of a whole search, budget x samples (10^5 designs of 10^4
#: samples: about 20 minutes on one core).
MAX_TARGETS = 10**9
#: Largest seed (32 bits: plenty to tell runs apart, and exact in every JSON reader).
MAX_SEED = 2**32 - 1
#: Largest NSGA-II population.
MAX_POPULATION = 10_000
#: Most processes of a local cluster (each holds its own interpreter, about 150 MB).
MAX_WORKERS = 32

#: Tasks sent per Dask worker in each NSGA-II generation (load balance against overhead).
TASKS_PER_WORKER = 4


class _Batch:
    """Evaluates candidates serially or on a Dask client, with a cache and a progress bar."""

    def __init__(self, settings, seed, client, progress, on_submit):
        self.settings, self.seed, self.client = settings, seed, client
        self.on_submit = on_submit
        self.cache: dict[Candidate, Evaluation] = {}
        self.bar = bar(progress=progress, desc="design evaluations", unit="design", leave=False)

    def __call__(self, candidates: Sequence[Candidate]) -> list[Evaluation]:
        new = list(dict.fromkeys(c for c in candidates if c not in self.cache))
        if self.client is None:
            for c in new:
                self.cache[c] = evaluate(c, self.settings, self.seed)
                self._tick()
        elif new:
            # a few tasks per worker (each a run of candidates): one task per candidate
            # would cost the scheduler about as much as an evaluation. The settings (under
            # 1 KB) travel inside each task: scattered data lives on workers, and a worker
            # killed mid-run took it along ("lost dependencies", the search then failed)
            workers = max(1, len(self.client.scheduler_info()["workers"]))
            count = min(len(new), TASKS_PER_WORKER * workers)
            chunks = [new[k::count] for k in range(count)]
            futures = self.client.map(
                evaluate_all, chunks, [self.settings] * count, [self.seed] * count, pure=False
            )
            if self.on_submit is not None:
                self.on_submit(futures)
            from dask.distributed import as_completed

            sizes = {future.key: len(chunk) for future, chunk in zip(futures, chunks, strict=True)}
            for future in as_completed(futures):
                self._tick(sizes[future.key])
            found: dict[Candidate, Evaluation] = {}
            for chunk, future in zip(chunks, futures, strict=True):
                found.update(zip(chunk, _result(future), strict=True))
            self.cache.update((c, found[c]) for c in new)  # in the order first asked
        return [self.cache[c] for c in candidates]

    def _tick(self, count: int = 1) -> None:
        if self.bar is not None:
            self.bar.update(count)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def check_work(budget: int, samples: int) -> None:
    """ParameterError when ``budget`` designs of ``samples`` Monte Carlo targets each
    exceed [`MAX_TARGETS`][]."""
    if budget * samples > MAX_TARGETS:
        raise ParameterError(
            f"a search of {budget} designs x {samples} samples draws {budget * samples:.3g} "
            f"Monte Carlo targets, above the limit of {MAX_TARGETS:.0e} (about 20 minutes on "
            "one core): give fewer designs or samples"
        )


def _result(future) -> list[Evaluation]:
    """The evaluations of one Dask task. An evaluation reports a rejected candidate in its
    result, so any exception here is the cluster's (a worker killed more often than Dask
    allows, a worker without rsrkit): one RsrkitError naming it."""
    try:
        return future.result()
    except Exception as exc:
        raise RsrkitError(
            f"a Dask task of the design search failed ({type(exc).__name__}: {exc}); the "
            "workers need the same rsrkit as this process, or run with --serial"
        ) from None


def search(
    settings: EvaluationSettings,
    budget: int,
    *,
    seed: int = 0,
    client=None,
    population: int | None = None,
    progress: bool | None = None,
    baselines: bool = True,
    on_submit: Callable[[list], None] | None = None,
) -> SearchResult:
    """Search the design space for the Pareto front of the objectives.

    Args:
        settings: the space, objectives and measurement settings.
        budget: candidate evaluations asked by NSGA-II, 2 to [`MAX_BUDGET`][], and
            budget x samples at most [`MAX_TARGETS`][] (repeats
            are answered from a cache; the last generation is completed, so up to a
            population more may be asked; the baselines come on top).
        seed: seed of NSGA-II and of the Monte Carlo targets, 0 to [`MAX_SEED`][].
        client: a ``dask.distributed.Client`` (None: evaluate in this process).
        population: NSGA-II population size, 2 to [`MAX_POPULATION`][] (default:
            about sqrt(budget), 8 to 64; never more than the budget).
        progress: a tqdm bar of the evaluations; None shows one while a command runs on a
            terminal, or when stderr is one (`rsrkit._progress`).
        baselines: make the paper's designs ([`BASELINES`][]) candidates of the search
            (module docstring).
        on_submit: called with the futures of each batch sent to Dask (tests use it).
    """
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.problem import Problem
    from pymoo.optimize import minimize

    integer(budget, "budget (designs)", low=2, high=MAX_BUDGET)
    integer(seed, "seed", low=0, high=MAX_SEED)
    if population is not None:
        integer(population, "population", low=2, high=MAX_POPULATION)
    check_work(budget, settings.samples)
    size = population or int(min(64, max(8, round(math.sqrt(budget)))))
    size = min(size, budget)
    space, objectives = settings.space, settings.objectives
    batch = _Batch(settings, seed, client, progress, on_submit)
    tick = time.perf_counter()

    class _Problem(Problem):
        def __init__(self):
            super().__init__(n_var=space.dimensions, n_obj=len(objectives), n_ieq_constr=1)
            self.xl, self.xu = np.zeros(space.dimensions), np.ones(space.dimensions)

        def _evaluate(self, X, out, *args, **kwargs):
            found = batch([space.decode(x) for x in X])
            out["F"] = np.array(
                [
                    [o.minimised(e.values[o.key]) if e.feasible else 0.0 for o in objectives]
                    for e in found
                ]
            )
            out["G"] = np.array([[0.0 if e.feasible else 1.0] for e in found])

    try:
        named = BASELINES if baselines else ()
        measured = batch([c for _, c in named])  # first, so that they are candidates
        options = {}
        seeds = [space.encode(e.candidate) for e in measured if e.feasible][:size]
        if seeds:  # the feasible baselines, then uniform random points (pymoo's default);
            # their stream is not the Monte Carlo targets' (default_rng(seed))
            rng = np.random.default_rng((seed, 1))
            fill = rng.random((size - len(seeds), space.dimensions))
            options["sampling"] = np.vstack([np.array(seeds), fill])
        minimize(
            _Problem(),
            NSGA2(pop_size=size, eliminate_duplicates=True, **options),
            ("n_eval", budget),
            seed=seed,
            verbose=False,
        )
    finally:
        batch.close()
    evaluations = tuple(batch.cache.values())
    return SearchResult(
        settings=settings,
        seed=seed,
        budget=budget,
        evaluations=evaluations,
        front=pareto_front(evaluations, settings),
        baselines=tuple((name, e) for (name, _), e in zip(named, measured, strict=True)),
        runner="serial" if client is None else str(client.scheduler.address),
        seconds=time.perf_counter() - tick,
    )


@contextlib.contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None) -> Iterator:
    """A ``dask.distributed`` client: on the running scheduler at ``scheduler``
    (``tcp://HOST:PORT``), or on a local cluster of ``workers`` processes, 1 to
    [`MAX_WORKERS`][] (default: one per core), bound to 127.0.0.1. The local cluster
    is shut down on exit."""
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - dask is a dependency
        raise RsrkitError(
            "the design search needs dask[distributed]: pip install 'dask[distributed]'"
        ) from None
    if scheduler is not None:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as exc:
            raise RsrkitError(f"cannot reach the Dask scheduler at {scheduler!r}: {exc}") from None
        try:
            yield client
        finally:
            client.close()
        return
    if workers is None:
        count = min(os.cpu_count() or 1, MAX_WORKERS)
    else:
        count = integer(workers, "workers (local cluster processes)", low=1, high=MAX_WORKERS)
    import dask

    # Dask sets MALLOC_TRIM_THRESHOLD_ in its workers, which fixes glibc's mmap threshold
    # at 128 KiB: every numpy temporary of the evaluation is then mapped and unmapped,
    # and the evaluation runs about 3x slower than in this process. Unset it.
    # The workers' scratch (spill files, lock files) in a folder of this run's, removed
    # after it: by default Dask leaves /tmp/dask-scratch-space/ behind.
    with (
        tempfile.TemporaryDirectory(prefix="rsrkit-dask-") as scratch,
        dask.config.set(
            {
                "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
                "temporary-directory": scratch,  # the scheduler's and the workers'
            }
        ),
    ):
        cluster = LocalCluster(
            n_workers=count,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
            silence_logs=logging.ERROR,
        )
        client = Client(cluster)
        try:
            yield client
        finally:
            client.close()
            cluster.close()
