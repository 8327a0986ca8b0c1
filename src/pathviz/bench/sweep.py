"""A sweep: every scenario x planner x seed, run here or on a Dask cluster, stored as it ends.

Runs already in the database (same scenario document, planner, resolved parameters and seed) are
not run again, so a sweep that was stopped (Ctrl+C, ``max_runs``, a lost cluster) resumes where
it stopped when it is started again with the same arguments. Results are stored by this process
alone, one transaction per run, whatever the cluster.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from pathviz.bench.jobs import Job, RunRecord, run_job
from pathviz.bench.ompl_db import ResultsDb
from pathviz.compare import Entry
from pathviz.params import resolve
from pathviz.run import get_planner

__all__ = ["Sweep", "sweep", "OnRun"]

OnRun = Callable[[int, int, RunRecord], None]
"""Called after each stored run with (runs stored so far, runs this call will make, the run)."""


@dataclass(frozen=True, slots=True)
class Sweep:
    """What to run: named scenario documents, planners with their parameters, seeds."""

    scenarios: Sequence[tuple[str, Mapping[str, Any]]]
    entries: Sequence[Entry]
    seeds: range
    time_limit: float = 10.0

    def configs(self) -> list[tuple[str, dict[str, Any]]]:
        """Each planner with every parameter resolved (the sweep's time limit unless set)."""
        out = []
        for e in self.entries:
            cls = get_planner(e.planner)
            out.append((cls.name, resolve(cls.params, {"time_limit": self.time_limit,
                                                       **e.params})))
        return out


def _todo(plan: Sweep, db: ResultsDb) -> list[tuple[int, int, Job]]:
    """(experiment id, planner id, job) for every combination not yet in the database."""
    out = []
    configs = plan.configs()
    for name, doc in plan.scenarios:
        exp = db.experiment(name, doc, plan.time_limit, plan.seeds)
        for planner, params in configs:
            pid = db.planner(planner, params)
            done = db.done_seeds(exp, pid)
            out += [(exp, pid, Job(name, doc, planner, params, seed))
                    for seed in plan.seeds if seed not in done]
    return out


def _local(jobs: Iterable[Job]) -> Iterator[tuple[Job, RunRecord]]:
    for job in jobs:
        yield job, run_job(job)


def _dask(address: str, jobs: Sequence[Job]) -> Iterator[tuple[Job, RunRecord]]:
    from distributed import Client, as_completed

    with Client(address) as client:
        futures = client.map(run_job, jobs, pure=False)
        by_key = {f.key: job for f, job in zip(futures, jobs, strict=True)}
        try:
            for fut in as_completed(futures):
                yield by_key[fut.key], fut.result()
        finally:
            client.cancel(futures)


def sweep(plan: Sweep, db: ResultsDb, dask: str | None = None, max_runs: int | None = None,
          on_run: OnRun | None = None) -> list[RunRecord]:
    """Run what the database lacks (at most ``max_runs`` of it); returns the runs made now."""
    todo = _todo(plan, db)[:max_runs]
    ids = {id(job): (exp, pid) for exp, pid, job in todo}
    jobs = [job for _, _, job in todo]
    made: list[RunRecord] = []
    for job, rec in (_dask(dask, jobs) if dask else _local(jobs)):
        exp, pid = ids[id(job)]
        db.add_run(exp, pid, rec)
        db.add_time(exp, rec.wall)
        made.append(rec)
        if on_run is not None:
            on_run(len(made), len(jobs), rec)
    return made
