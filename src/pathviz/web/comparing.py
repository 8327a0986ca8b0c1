"""POST /api/compare's wire models and work: check the request, run the comparison, report it."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel, Field

from pathviz.compare import Comparison, Entry, compare, summarize
from pathviz.events import Event
from pathviz.params import resolve
from pathviz.problem import Termination
from pathviz.run import check_applies, get_planner, setup
from pathviz.scenario import Scenario, ScenarioError
from pathviz.web.gate import ComputeGate
from pathviz.web.limits import capped_params
from pathviz.web.planning import InputError, read_scenario
from pathviz.web.schemas import SCENARIO_FIELD, SEED_MAX, ScenarioJSON, Strict
from pathviz.web.settings import Settings

__all__ = ["CompareRequest", "CompareResponse", "CompareJob", "prepare_compare", "run_compare",
           "MAX_PLANNERS", "MAX_SEEDS", "compare_seconds"]

MAX_PLANNERS = 4
MAX_SEEDS = 50


def compare_seconds(settings: Settings) -> float:
    """Wall-clock bound of one comparison request: twice a single run's time cap."""
    return 2.0 * settings.max_run_seconds


class PlannerChoice(Strict):
    planner: str = Field(description="A name from GET /api/planners")
    params: dict[str, Any] = Field(default_factory=dict,
                                   description="Planner parameters; defaults for those left out")


class CompareRequest(Strict):
    """One scenario, up to four planners, up to fifty seeds: every planner runs every seed."""

    scenario: ScenarioJSON = SCENARIO_FIELD
    planners: list[PlannerChoice] = Field(description="1 to 4 different planners")
    seeds: list[int] = Field(description="1 to 50 different seeds, each 0 or more")


class RunRow(BaseModel):
    planner: str
    seed: int
    status: str = Field(description="solved, no_path or stopped")
    reason: str
    solved: bool
    path_length: float | None = Field(description="Length of the path found, m")
    nodes: int
    edges: int
    iterations: int
    collision_checks: int
    elapsed_s: float = Field(description="The planner's compute time, s")


class FiveNumbers(BaseModel):
    min: float
    q1: float
    median: float
    q3: float
    max: float


class PlannerSummary(BaseModel):
    planner: str
    runs: int
    solved: int
    success_rate: float
    elapsed_s: FiveNumbers | None
    path_length: FiveNumbers | None = Field(description="Over the solved runs only")
    collision_checks: FiveNumbers | None
    nodes: FiveNumbers | None
    iterations: FiveNumbers | None


class CompareResponse(BaseModel):
    runs: list[RunRow] = Field(description="Planner by planner, seed by seed")
    summary: list[PlannerSummary]
    params: list[dict[str, Any]] = Field(description="Each planner's parameters as run")
    complete: bool = Field(description="False when the request's time bound stopped it early")
    reason: str


@dataclass(frozen=True, slots=True)
class CompareJob:
    scenario: Scenario
    entries: list[Entry]
    params: list[dict[str, Any]]
    seeds: list[int]


def _refuse(loc: list[str | int], msg: str, status: int = 422) -> InputError:
    return InputError([{"loc": loc, "msg": msg}], status)


def _check_counts(body: CompareRequest) -> None:
    if not 1 <= len(body.planners) <= MAX_PLANNERS:
        raise _refuse(["planners"], f"must list 1 to {MAX_PLANNERS} planners")
    if not body.seeds:
        raise _refuse(["seeds"], "must list at least one seed")
    if len(body.seeds) > MAX_SEEDS:
        raise _refuse(["seeds"], f"at most {MAX_SEEDS} seeds on this server", 413)
    for i, seed in enumerate(body.seeds):
        if not 0 <= seed <= SEED_MAX:
            raise _refuse(["seeds", i], f"must be between 0 and {SEED_MAX}")
        if seed in body.seeds[:i]:
            raise _refuse(["seeds", i], f"seed {seed} is listed twice")


def prepare_compare(body: CompareRequest, settings: Settings) -> CompareJob:
    """Check counts, scenario, planners and params (capped as POST /api/plan caps them), and
    that start and goal are free; every error names its field."""
    _check_counts(body)
    scenario = read_scenario(body.scenario)
    entries: list[Entry] = []
    shown: list[dict[str, Any]] = []
    for i, choice in enumerate(body.planners):
        try:
            cls = get_planner(choice.planner)
            check_applies(cls, scenario.robot.model)
            params = capped_params(cls, choice.params, settings, settings.request_timeout_s)
            shown.append(resolve(cls.params, params, scenario.robot))
        except ScenarioError as exc:
            raise InputError([{"loc": ["planners", i, *e["loc"]], "msg": str(e["msg"])}
                              for e in exc.errors]) from None
        if any(e.planner == cls.name for e in entries):
            raise _refuse(["planners", i, "planner"], f"{cls.name} is listed twice")
        entries.append(Entry(cls.name, params))
    try:
        setup(scenario, entries[0].planner, entries[0].params, body.seeds[0])
    except ScenarioError as exc:  # start or goal in collision
        raise InputError.from_scenario(exc) from None
    return CompareJob(scenario, entries, shown, list(body.seeds))


def run_compare(job: CompareJob, term: Termination, gate: ComputeGate | None,
                slice_s: float) -> dict[str, Any]:
    """Run every planner with every seed (blocking); ``term.cancel`` ends it early."""
    cancel: threading.Event = term.cancel

    def pull(events: Iterator[Event], t: Termination) -> Any:
        return gate.gated(events, slice_s, stop=t.cancel.is_set) if gate else events

    result = Comparison(list(compare(job.scenario, job.entries, job.seeds, cancel, pull)))
    if cancel.is_set():
        result.complete, result.reason = False, term.stop_reason
    return {"runs": [r.to_dict() for r in result.runs], "summary": summarize(result.runs),
            "params": job.params, "complete": result.complete, "reason": result.reason}
