"""Queries on the roadmap of a finished PRM run: valid paths, directed for Dubins, repeatable."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathcheck import Robot, edge_problems, path_problems
from pathviz.events import EdgeAdded, EdgeRejected, Finished, NodeAdded, SolutionFound, TreeId
from pathviz.query import query, roadmap_size
from pathviz.run import Setup, collect, run_setup, setup
from pathviz.scenario import ScenarioError, load_example

pytestmark = pytest.mark.timeout(240)

MAZE = load_example("maze_holonomic")
NEW = ([3.0, 36.0, 0.0], [36.0, 36.0, 0.0])  # free corners of the maze, not the run's poses


def built(sc, seed=2, **params):  # type: ignore[no-untyped-def]
    s = setup(sc, "prm", {"time_limit": 60, **params}, seed)
    run = collect(run_setup(s), keep=True)
    assert run.solved, run.finished.reason
    return s, run


def at(sc, start, goal):  # type: ignore[no-untyped-def]
    """The scenario with the query's start and goal (what the path check drives from)."""
    return sc.model_copy(update={"start": list(start), "goal": list(goal)})


def link_problems(robot: Robot, s: Setup, events, start, goal) -> list[str]:  # type: ignore[no-untyped-def]
    """Start links drive from the start to their node, goal links from their node to the goal."""
    poses = s.planner.roadmap.nn.poses
    out = []
    for e in events:
        if isinstance(e, EdgeAdded) and e.tree is TreeId.START:
            assert e.a == -1
            out += edge_problems(robot, e.path.to_dict(), start, poses[e.b], f"start->{e.b}")
        elif isinstance(e, EdgeAdded) and e.tree is TreeId.GOAL:
            assert e.b == -1
            out += edge_problems(robot, e.path.to_dict(), poses[e.a], goal, f"{e.a}->goal")
    return out


def test_a_query_reuses_the_roadmap_and_counts_only_its_own_work():
    s, run = built(MAZE)
    nodes, edges = roadmap_size(s.planner)
    events = list(query(s, *NEW))
    fin = events[-1]
    assert isinstance(fin, Finished) and fin.status.value == "solved", fin.reason
    sol = next(e for e in events if isinstance(e, SolutionFound))
    assert path_problems(at(MAZE, *NEW), sol.to_dict(), 0.1) == []
    assert sol.paths[0].start[:2].tolist() == NEW[0][:2]
    assert sol.paths[-1].end[:2].tolist() == NEW[1][:2]
    grown = sum(isinstance(e, NodeAdded) for e in events)
    assert roadmap_size(s.planner)[0] == nodes + grown == nodes + fin.stats.nodes
    links = [e for e in events
             if isinstance(e, EdgeAdded | EdgeRejected) and e.tree != TreeId.ROADMAP]
    assert links and {e.tree for e in links} == {TreeId.START, TreeId.GOAL}
    assert link_problems(Robot.of(MAZE), s, events, *NEW) == []
    # the query checked far fewer poses than building the roadmap did
    assert 0 < fin.stats.collision_checks < run.finished.stats.collision_checks / 5
    assert fin.stats.edges == edges_added(events)
    assert roadmap_size(s.planner)[1] >= edges


def edges_added(events) -> int:  # type: ignore[no-untyped-def]
    return sum(isinstance(e, EdgeAdded) and e.tree is TreeId.ROADMAP for e in events)


def test_a_query_is_what_the_seed_makes_it():
    """Running PRM with a seed and then querying gives the same events every time."""
    first = [e.to_dict() for e in query(built(MAZE, seed=5)[0], *NEW)]
    again = [e.to_dict() for e in query(built(MAZE, seed=5)[0], *NEW)]
    for d in first + again:
        if d["type"] == "finished":
            d["stats"].pop("elapsed_s")
    assert first == again


@pytest.mark.parametrize("start, goal", [([3, 10, -1.57], [18, 10, 0]),
                                         ([27, 3, 1.57], [3, 10, -1.57])])
def test_dubins_queries_drive_forwards_on_the_directed_roadmap(start, goal):
    sc = load_example("open_dubins")
    s, _ = built(sc, seed=1, shortcut=False)
    events = list(query(s, start, goal))
    sol = next(e for e in events if isinstance(e, SolutionFound))
    assert path_problems(at(sc, start, goal), sol.to_dict(), 0.1) == []
    assert all(seg.direction == 1 for p in sol.paths for seg in p.segments)
    assert link_problems(Robot.of(sc), s, events, start, goal) == []


def test_a_query_pose_in_collision_is_refused_before_any_event():
    s, _ = built(MAZE)
    inside = np.mean(np.array(MAZE.obstacles[0]), axis=0).tolist() + [0.0]
    with pytest.raises(ScenarioError) as exc:
        query(s, NEW[0], inside)
    assert exc.value.errors[0]["loc"] == ["goal"]
    with pytest.raises(ScenarioError) as exc:
        query(s, [-5.0, 1.0, 0.0], NEW[1])
    assert exc.value.errors[0]["loc"] == ["start"] and "bounds" in exc.value.errors[0]["msg"]


def test_query_needs_a_prm_run():
    s = setup(MAZE, "rrt", {}, 0)
    with pytest.raises(TypeError):
        query(s, *NEW)


_SHARED: dict[str, Setup] = {}


def _maze() -> Setup:
    if "s" not in _SHARED:
        _SHARED["s"] = built(MAZE, seed=3)[0]
    return _SHARED["s"]


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.tuples(st.floats(1, 39), st.floats(1, 39), st.floats(-3.1, 3.1)),
       st.tuples(st.floats(1, 39), st.floats(1, 39), st.floats(-3.1, 3.1)))
def test_any_solved_query_is_a_free_path_between_its_poses(a, b):
    s = _maze()
    try:
        events = list(query(s, list(a), list(b)))
    except ScenarioError:
        return  # a pose in collision: refused, as the previous test shows
    sol = next((e for e in events if isinstance(e, SolutionFound)), None)
    assert isinstance(events[-1], Finished)
    if sol is None:
        return
    assert path_problems(at(MAZE, a, b), sol.to_dict(), 0.1) == []
    assert np.allclose(sol.paths[0].start[:2], a[:2]) and np.allclose(sol.paths[-1].end[:2], b[:2])
