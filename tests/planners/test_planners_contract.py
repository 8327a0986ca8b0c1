"""Every planner on every holonomic and diff-drive example (OMPL_PLANNER_TEST idea)."""

import numpy as np
import pytest

from helpers import box, scene
from pathcheck import path_problems
from pathviz.events import (
    EdgeAdded,
    EdgeRejected,
    Finished,
    NodeAdded,
    SolutionFound,
    Status,
    TreesConnected,
)
from pathviz.planners import PLANNERS
from pathviz.problem import Termination
from pathviz.run import collect, plan, setup
from pathviz.scenario import load_example

SCENARIOS = ["open_holonomic", "maze_holonomic", "maze_diff_drive", "open_dubins",
             "open_reeds_shepp", "parallel_parking_reeds_shepp", "narrow_passage_reeds_shepp",
             "maze_reeds_shepp", "dead_end_uturn_reeds_shepp"]
# Planners for every robot model (or every one they can steer exactly, all but the trailer); one
# for some models only (Hybrid A*, for the cars) solves the examples of those models here and has
# the rest of its contract in its own test file.
PLANNER_NAMES = sorted(n for n, c in PLANNERS.items()
                       if getattr(c, "models", None) is None or getattr(c, "exact_only", False))


def plans_for(planner: str, name: str) -> bool:
    models = getattr(PLANNERS[planner], "models", None)
    return models is None or load_example(name).robot.model in models


SOLVES = [(n, p) for n in SCENARIOS for p in sorted(PLANNERS) if plans_for(p, n)]


def check_solution(name, sol: SolutionFound, resolution=0.1):
    """The path checked independently (tests/pathcheck.py): from the start to the goal by its own
    segments, continuous, drivable by the robot, free between its checked poses."""
    assert path_problems(load_example(name), sol.to_dict(), resolution) == []
    assert sol.length <= sol.raw_length + 1e-9
    assert sol.length == pytest.approx(sum(p.length for p in sol.paths))


@pytest.mark.parametrize(("name", "planner"), SOLVES)
def test_solves_example(planner, name):
    r = collect(plan(load_example(name), planner, {"time_limit": 60}, seed=1), keep=True)
    assert r.finished.status is Status.SOLVED, r.finished.reason
    check_solution(name, r.solution)
    st = r.finished.stats
    assert st.nodes >= 2 and st.collision_checks > 0 and st.path_length == r.solution.length
    # event grammar: exactly one Finished, last; one SolutionFound just before it
    assert isinstance(r.events[-1], Finished) and isinstance(r.events[-2], SolutionFound)
    assert sum(isinstance(e, Finished) for e in r.events) == 1
    ids: dict[int, set[int]] = {}
    for e in r.events:
        if isinstance(e, NodeAdded):
            seen = ids.setdefault(int(e.tree), set())
            assert e.id not in seen and (e.parent is None or e.parent in seen)
            seen.add(e.id)
        elif isinstance(e, EdgeAdded):
            assert {e.a, e.b} <= ids[int(e.tree)]
        elif isinstance(e, EdgeRejected):
            assert e.a in ids[int(e.tree)]
        elif isinstance(e, TreesConnected):
            assert e.a in ids[0] and e.b in ids[1]


@pytest.mark.parametrize("planner", PLANNER_NAMES)
def test_same_seed_same_events(planner):
    def run(seed):
        # all but the last event (its elapsed time), and an anytime planner's times of improvement
        return [{k: v for k, v in e.to_dict().items() if k != "elapsed_s"}
                for e in plan(load_example("maze_holonomic"), planner, {"max_nodes": 150},
                              seed=seed)][:-1]

    first, second = run(7), run(7)
    assert first == second
    assert first != run(8)


UNSOLVABLE = dict(obstacles=[box(6, 6, 10, 6.5), box(6, 6, 6.5, 10)], goal=(8.5, 8.5, 0))


@pytest.mark.parametrize("planner", PLANNER_NAMES)
def test_no_path_ends_cleanly_on_the_budget(planner):
    r = collect(plan(scene(**UNSOLVABLE), planner, {"max_nodes": 300, "flood_fill": False},
                    seed=0))
    assert r.finished.status is Status.NO_PATH
    assert "node budget" in r.finished.reason
    assert r.solution is None


@pytest.mark.parametrize("planner", PLANNER_NAMES)
def test_stop_request_ends_a_run_promptly(planner):
    """A stop set between two events ends the run within a few more: the planner asks after
    every motion it tries."""
    term = Termination()
    events = plan(scene(**UNSOLVABLE), planner, {"time_limit": 60, "flood_fill": False}, seed=0,
                  term=term)
    before = [next(events) for _ in range(200)]
    term.cancel.set()
    after = list(events)
    assert len(before) == 200 and isinstance(after[-1], Finished)
    assert after[-1].status is Status.STOPPED and "stopped by request" in after[-1].reason
    assert len(after) <= 10


def test_time_budget():
    r = collect(plan(scene(**UNSOLVABLE), "rrt", {"time_limit": 0.2, "flood_fill": False}, seed=0))
    assert r.finished.status is Status.NO_PATH and "time limit of 0.2 s" in r.finished.reason
    assert 0.2 <= r.finished.stats.elapsed_s < 30  # the budget is used, then the run ends


def test_prm_roadmap_serves_several_queries():
    s = setup(load_example("maze_holonomic"), "prm", seed=3)
    s.term.begin()
    first = next(_drain(s.planner.solve(s.space, s.problem, s.term)))
    assert first is not None
    size = len(s.planner.roadmap)
    from pathviz.problem import Problem

    other = Problem(np.array([36.0, 36.0, 0.0]), np.array([14.0, 20.0, 1.0]))
    s.term.begin()
    paths = next(_drain(s.planner.query(s.space, other, s.term)))
    assert paths is not None and len(s.planner.roadmap) == size  # no new samples needed
    assert np.allclose(paths[0].start, other.start) and np.allclose(paths[-1].end, other.goal)


def _drain(gen):
    try:
        while True:
            next(gen)
    except StopIteration as stop:
        yield stop.value


def test_planner_params_are_checked():
    from pathviz.scenario import ScenarioError

    with pytest.raises(ScenarioError, match="params.range: must be at least"):
        list(plan(load_example("open_holonomic"), "rrt", {"range": -1}))
    with pytest.raises(ScenarioError, match="unknown planner"):
        list(plan(load_example("open_holonomic"), "astar"))


def test_shortcut_shortens_and_honours_its_stop():
    from pathviz.planners.base import shortcut

    s = setup(load_example("open_holonomic"), "rrt")
    pts = [np.array([2.0, 2.0, 0.0]), np.array([3.0, 3.0, 0.0]), np.array([4.0, 2.0, 0.0]),
           np.array([5.0, 2.5, 0.0])]
    raw = [s.space.steer(a, b) for a, b in zip(pts, pts[1:], strict=False)]
    short = shortcut(s.space, raw)
    assert len(short) == 1 and sum(p.cost for p in short) < sum(p.cost for p in raw)
    assert shortcut(s.space, raw, stop=lambda: True) == raw
