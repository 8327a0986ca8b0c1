"""One run of a sweep: a picklable job in, a record of OMPL's run properties out.

A job carries the scenario as its JSON document, so it runs the same in this process and on a
Dask worker. Apart from ``time`` and ``memory`` every field of the record is deterministic: the
same job gives the same record wherever it runs (budgets other than ``time_limit`` are).
"""

from __future__ import annotations

import os
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from pathviz.events import CostImproved, Finished, SolutionFound, Status
from pathviz.run import run_setup, setup
from pathviz.scenario import parse_scenario

__all__ = ["Job", "RunRecord", "run_job", "cusps", "STATUS_ENUM"]

STATUS_ENUM = ("Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type",
               "Timeout", "Approximate solution", "Exact solution", "Crash", "Abort",
               "Infeasible")
"""OMPL's ``PlannerStatus`` values in order: the ``status`` enum of the database."""

EXACT, TIMEOUT, ABORT, INFEASIBLE = 6, 4, 8, 9


@dataclass(frozen=True, slots=True)
class Job:
    """One combination: ``scenario`` is the scenario's JSON document."""

    experiment: str
    scenario: Mapping[str, Any]
    planner: str
    params: Mapping[str, Any]
    seed: int


@dataclass(frozen=True, slots=True)
class RunRecord:
    """What one run gave, under OMPL's run property names (plus pathviz's own)."""

    job: Job
    time: float
    solved: bool
    status: int
    memory: float
    solution_length: float | None
    simplified_solution_length: float | None
    solution_segments: int | None
    graph_states: int
    graph_motions: int
    iterations: int
    collision_checks: int
    cusps: int | None
    reason: str
    wall: float = 0.0  # seconds the whole job took (set-up included), for the experiment's total
    progress: tuple[tuple[float, float, int], ...] = field(default=())  # (time, cost, iteration)

    def key(self) -> tuple[Any, ...]:
        """The deterministic part: equal for equal jobs wherever they ran."""
        return (self.solved, self.status, self.solution_length, self.simplified_solution_length,
                self.solution_segments, self.graph_states, self.graph_motions, self.iterations,
                self.collision_checks, self.cusps, self.reason,
                tuple((c, i) for _, c, i in self.progress))


def cusps(paths: Any) -> int:
    """Changes of driving direction along a path's segments (zero-length ones skipped)."""
    dirs = [seg.direction for p in paths for seg in p.segments if seg.length > 0]
    return sum(1 for a, b in zip(dirs, dirs[1:], strict=False) if a != b)


def _rss_mb() -> float:
    """This process's resident memory in MB (what OMPL's ``memory`` measures, before/after)."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError, IndexError):
        return 0.0


def _status(finished: Finished) -> int:
    if finished.status is Status.SOLVED:
        return EXACT
    if finished.status is Status.STOPPED:
        return ABORT
    return INFEASIBLE if finished.reason.startswith("no path exists") else TIMEOUT


def run_job(job: Job) -> RunRecord:
    """Run the job as ``pathviz plan`` would; ``time`` is the planner's computing time."""
    before, start = _rss_mb(), time.perf_counter()
    s = setup(parse_scenario(dict(job.scenario)), job.planner, dict(job.params), job.seed,
              detail=False)
    solution: SolutionFound | None = None
    finished: Finished | None = None
    progress: list[tuple[float, float, int]] = []
    for ev in run_setup(s):
        if isinstance(ev, CostImproved):
            progress.append((ev.elapsed_s, ev.cost, ev.iteration))
        elif isinstance(ev, SolutionFound):
            solution = ev
        elif isinstance(ev, Finished):
            finished = ev
    assert finished is not None, "every run ends with a finished event"
    st = finished.stats
    return RunRecord(
        job=job, time=st.elapsed_s,
        solved=finished.status is Status.SOLVED, status=_status(finished),
        memory=max(0.0, _rss_mb() - before),
        solution_length=solution.raw_length if solution else None,
        simplified_solution_length=solution.length if solution else None,
        solution_segments=len(solution.paths) if solution else None,
        graph_states=st.nodes, graph_motions=st.edges, iterations=st.iterations,
        collision_checks=st.collision_checks,
        cusps=cusps(solution.paths) if solution else None, reason=finished.reason,
        wall=time.perf_counter() - start, progress=tuple(progress))
