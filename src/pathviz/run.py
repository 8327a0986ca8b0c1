"""Wire a scenario to a planner and run it: the one entry point of the CLI, REST and WebSocket."""

from __future__ import annotations

import time
from collections.abc import Generator, Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from functools import cache
from typing import Any, TypeVar

import numpy as np

from pathviz.collision import BOUNDS, CollisionChecker
from pathviz.events import Event, Finished, SolutionFound, Stats, Status
from pathviz.models import MODELS, build_model
from pathviz.params import resolve
from pathviz.planners import PLANNERS, Planner
from pathviz.problem import Problem, Termination
from pathviz.reachability import reachability
from pathviz.scenario import Scenario, ScenarioError, parse_scenario
from pathviz.space import PlanningSpace

__all__ = ["plan", "Setup", "setup", "collect", "Result", "get_planner", "check_applies",
           "warm_up"]

T = TypeVar("T")
R = TypeVar("R")


@dataclass(slots=True)
class Setup:
    """Everything a run needs, built once from a scenario (OMPL's SimpleSetup)."""

    scenario: Scenario
    space: PlanningSpace
    problem: Problem
    planner: Planner
    term: Termination


def get_planner(name: str) -> type[Planner]:
    try:
        return PLANNERS[name] if name in PLANNERS else PLANNERS[name.replace("_", "-")]
    except KeyError:
        known = ", ".join(sorted(PLANNERS))
        raise ScenarioError.at(["planner"], f"unknown planner {name!r} (known: {known})") from None


def check_applies(cls: type[Planner], model: str) -> None:
    """Refuse (at ``planner``) a planner that plans for some robot models only, not ``model``."""
    models = getattr(cls, "models", None)  # None: every model
    if models is not None and model not in models:
        why = getattr(cls, "why_not", "")
        raise ScenarioError.at(["planner"], f"{cls.label} plans only for the robot models "
                               f"{', '.join(models)}, not for {model}"
                               + (f": {why}" if why else ""))


def _check_pose(space: PlanningSpace, pose: np.ndarray, field_name: str) -> None:
    hit = space.checker.first_collision(pose[None, :])
    if hit is not None:
        what = ("leaves the bounds" if hit.obstacle == BOUNDS
                else f"collides with obstacle {hit.obstacle}")
        raise ScenarioError.at([field_name], f"the robot's footprint at the {field_name} {what}")
    if not space.is_valid(pose):
        raise ScenarioError.at([field_name], f"the hitch angle of the {field_name} is beyond the "
                               "trailer's max_hitch_angle")


def setup(scenario: Scenario, planner: str = "rrt-connect", params: Mapping[str, Any] | None = None,
          seed: int = 0, term: Termination | None = None, detail: bool = True) -> Setup:
    """Check the scenario against its robot and build model, checker, space, problem and planner.

    The robot's compiled kernels are made ready first (:func:`warm_up`), before any clock runs.
    Without ``detail`` the run leaves out the events that only draw the search (samples drawn,
    motions rejected: :attr:`Planner.detail`), for a caller that reads the result alone.
    """
    _warm(scenario.robot.model)
    return _setup(scenario, planner, params, seed, term, detail)


def _setup(scenario: Scenario, planner: str, params: Mapping[str, Any] | None, seed: int,
           term: Termination | None, detail: bool = True) -> Setup:
    cls = get_planner(planner)
    check_applies(cls, scenario.robot.model)
    values = resolve(cls.params, params, scenario.robot)
    model = build_model(scenario.robot)
    make = getattr(model, "make_checker", None)  # a model with a checker of its own (trailer)
    checker = (make(scenario.bounds, scenario.obstacles) if make is not None else
               CollisionChecker(scenario.bounds, scenario.obstacles, model.place, model.rho,
                                cover=model.cover))
    rng = np.random.default_rng(seed)
    space = PlanningSpace(model, checker, values["resolution"], rng)
    start = model.normalize(np.array(scenario.start))
    goal = model.normalize(np.array(scenario.goal))
    _check_pose(space, start, "start")
    _check_pose(space, goal, "goal")
    checker.checks = 0
    if term is None:
        term = Termination()
    term.max_iterations = values["max_iterations"]
    term.max_nodes = values["max_nodes"]
    term.time_limit_s = values["time_limit"]
    chosen = cls(values)
    chosen.detail = detail
    return Setup(scenario, space, Problem(start, goal), chosen, term)


def plan(scenario: Scenario, planner: str = "rrt-connect", params: Mapping[str, Any] | None = None,
         seed: int = 0, term: Termination | None = None, detail: bool = True) -> Iterator[Event]:
    """Run a planner on a scenario, yielding its events; the last one is always :class:`Finished`.

    Raises :class:`ScenarioError` before the first event for bad input (unknown planner or
    parameter, start or goal in collision). ``detail``: as for :func:`setup`.
    """
    s = setup(scenario, planner, params, seed, term, detail)
    return run_setup(s)


def run_setup(s: Setup) -> Iterator[Event]:
    """The run's events; its time budget counts only the time spent computing them (see
    :class:`Termination`), not the time each event waits to be taken."""
    s.term.begin()
    closed = _closed_off(s)
    if closed:
        yield Finished(Status.NO_PATH, Stats(elapsed_s=s.term.elapsed()), closed)
        return
    solution: SolutionFound | None = None
    raw = yield from _computing(s.planner.solve(s.space, s.problem, s.term), s.term)
    if raw is not None:
        solution = _solution(s, raw)
        s.term.suspend()  # not computing while the solution waits to be taken
        yield solution
        s.term.resume()
    yield _finished(s, solution)


def _finished(s: Setup, solution: SolutionFound | None,
              before: tuple[int, int, int, int] = (0, 0, 0, 0)) -> Finished:
    """The run's last event; its counts are those since ``before`` (iterations, nodes, edges,
    collision checks: a query on a kept roadmap counts only its own work)."""
    p = s.planner
    stats = Stats(p.iterations - before[0], p.nodes - before[1], p.edges - before[2],
                  s.space.checks - before[3], s.term.elapsed(),
                  solution.length if solution else None, solution.cost if solution else None)
    if solution is not None:
        return Finished(Status.SOLVED, stats, "path found")
    if s.term.cancel.is_set():
        return Finished(Status.STOPPED, stats, p.stop or "stopped by request")
    return Finished(Status.NO_PATH, stats, f"no path found: {p.stop or 'search exhausted'}; "
                    + getattr(p, "not_a_proof", NOT_A_PROOF))


def _computing(gen: Generator[T, None, R], term: Termination) -> Generator[T, None, R]:
    """``gen``'s items, with ``term``'s clock stopped while the consumer holds each one: the
    clock runs only inside ``next()``, where the planner computes."""
    try:
        while True:
            try:
                item = next(gen)
            except StopIteration as stop:
                value: R = stop.value
                return value
            term.suspend()
            try:
                yield item
            finally:
                term.resume()
    finally:
        gen.close()


NOT_A_PROOF = ("a sampling planner that finds no path has not shown that none exists (a longer "
               "run or another seed may find one)")


def _closed_off(s: Setup) -> str:
    """Why no path can exist (the flood fill of :mod:`pathviz.reachability`), or ""."""
    if not s.planner.p["flood_fill"]:
        return ""
    sc = s.scenario
    r = reachability(sc.bounds, [np.asarray(o, dtype=np.float64) for o in sc.obstacles],
                     np.asarray(sc.robot.footprint, dtype=np.float64), s.problem.start,
                     s.problem.goal)
    return r.explain()


_WARM_SCENE: dict[str, Any] = {
    "name": "warm-up", "bounds": [0, 0, 10, 10], "obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],
    "start": [1, 1, 0], "goal": [9, 9, 0],
    "robot": {"footprint": [[0.4, 0.2], [-0.4, 0.2], [-0.4, -0.2], [0.4, -0.2]]},
}


_WARM_TRAILER = {"hitch_offset": 0.2, "hitch_length": 0.6, "max_hitch_angle": 1.0,
                 "footprint": [[-0.2, -0.2], [0.3, -0.2], [0.3, 0.2], [-0.2, 0.2]]}


@cache
def _warm(model: str) -> None:
    if model not in MODELS:
        return
    robot = {**_WARM_SCENE["robot"], "model": model}
    scene = dict(_WARM_SCENE)
    if model in ("dubins", "reeds_shepp", "trailer"):
        robot["turning_radius"] = 1.0
    if model == "trailer":
        robot["trailer"] = _WARM_TRAILER
        scene.update(start=[1.5, 1, 0, 0], goal=[9, 9, 0, 0])
    scenario = parse_scenario({**scene, "robot": robot})
    for name, cls in PLANNERS.items():
        if model in (getattr(cls, "models", None) or (model,)):
            collect(run_setup(_setup(scenario, name, {"max_nodes": 60}, 0, None)))


def warm_up(models: Iterable[str] | None = None) -> None:
    """Compile (or load from numba's cache) the kernels the planners use for these robot models
    (default: all), by planning a tiny scene with each planner; later calls return at once."""
    for model in MODELS if models is None else models:
        _warm(model)


def _solution(s: Setup, raw: list) -> SolutionFound:
    from pathviz.planners.base import solution_event

    # Shortcutting shares the run's budget: it ends on a stop request or when the time is up.
    term = s.term
    return solution_event(s.space, raw, s.planner.p["shortcut"],
                          stop=lambda: term.cancel.is_set() or term.elapsed() >= term.time_limit_s,
                          goal=s.problem.goal)


@dataclass(slots=True)
class Result:
    """A finished run: the final event, the solution (if any) and, optionally, every event."""

    finished: Finished
    solution: SolutionFound | None
    events: list[Event] = field(default_factory=list)
    elapsed_s: float = 0.0
    truncated: bool = False  # more events happened than were kept

    @property
    def solved(self) -> bool:
        return self.finished.status is Status.SOLVED


def collect(events: Iterator[Event], keep: bool = False, max_kept: int | None = None) -> Result:
    """Drain an event stream into a :class:`Result`, keeping the events (the first ``max_kept``)
    when asked."""
    t0 = time.perf_counter()
    kept: list[Event] = []
    solution = None
    last: Event | None = None
    dropped = False
    for ev in events:
        if keep:
            if max_kept is None or len(kept) < max_kept:
                kept.append(ev)
            else:
                dropped = True
        if isinstance(ev, SolutionFound):
            solution = ev
        last = ev
    assert isinstance(last, Finished)
    return Result(last, solution, kept, time.perf_counter() - t0, dropped)
