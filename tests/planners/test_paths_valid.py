"""Every planner x every robot model x every example for it, checked by the independent path check.

Each run is planned once without shortcutting; the raw path is checked, then shortcut exactly as
a run with ``shortcut`` on does (:func:`solution_event`) and checked again. Every motion the run
reports (tree and roadmap edges, the bridge between trees) must be one the robot can drive between
the poses it joins, every node must be free and every rejected motion must really collide where
it says. Budgets are node and iteration counts, never time, so the runs are the same everywhere.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from helpers import example_as
from pathcheck import Robot, collides, edge_problems, path_problems
from pathcheck_trailer import trailer_event_problems
from pathviz import collision
from pathviz.events import (
    EdgeAdded,
    EdgeRejected,
    Event,
    NodeAdded,
    Rewired,
    SolutionFound,
    Status,
    TreeId,
    TreesConnected,
)
from pathviz.planners.base import solution_event
from pathviz.run import run_setup, setup
from pathviz.scenario import parse_scenario

VARIANTS: dict[str, tuple[str, dict[str, Any]]] = {
    "prm": ("prm", {}),
    "rrt": ("rrt", {}),
    "rrt-connect": ("rrt-connect", {}),
    "est": ("est", {"bidirectional": True}),
    "est-one-tree": ("est", {"bidirectional": False}),
    "rrt-star": ("rrt-star", {"improve_iterations": 50}),
    "kpiece": ("kpiece", {}),
}
# PRM* builds and searches its roadmap with PRM's code, only with more neighbours: it is swept
# over one case per robot model (a directed roadmap for the Dubins car among them).
OPTIMAL = {"prm-star": ("prm-star", {"improve_iterations": 50})}
OPTIMAL_CASES = [("maze_holonomic", "holonomic"), ("maze_diff_drive", "diff_drive"),
                 ("open_dubins", "dubins"), ("parallel_parking_reeds_shepp", "reeds_shepp")]
# Planners for the cars only: swept over the car cases below.
CAR = {"hybrid-astar": ("hybrid-astar", {})}
# The combinatorial planners, for the holonomic robot and the differential drive: swept over
# their cases (deterministic, so one seed; both resolutions).
# Cars' outlines turned holonomic have a circumscribed disc too large for their scenes.
GRAPH = {"trapezoid": ("trapezoid", {}), "visibility_graph": ("visibility_graph", {}),
         "quadtree": ("quadtree", {}), "voronoi": ("voronoi", {})}
# (example, model): each bundled example with its own robot, and turned into other robots where
# the result is solvable (found by these planners at both seeds).
CASES = [
    ("open_holonomic", "holonomic"), ("maze_holonomic", "holonomic"),
    ("maze_diff_drive", "holonomic"), ("parallel_parking_reeds_shepp", "holonomic"),
    ("narrow_passage_reeds_shepp", "holonomic"),
    ("maze_diff_drive", "diff_drive"), ("open_holonomic", "diff_drive"),
    ("maze_holonomic", "diff_drive"), ("parallel_parking_reeds_shepp", "diff_drive"),
    ("dead_end_uturn_reeds_shepp", "diff_drive"),  # turns on the spot, 3.3 m outline radius
    ("open_dubins", "dubins"), ("narrow_passage_reeds_shepp", "dubins"),
    ("maze_reeds_shepp", "dubins"),
    ("open_reeds_shepp", "reeds_shepp"), ("parallel_parking_reeds_shepp", "reeds_shepp"),
    ("narrow_passage_reeds_shepp", "reeds_shepp"), ("maze_reeds_shepp", "reeds_shepp"),
    ("dead_end_uturn_reeds_shepp", "reeds_shepp"),
]
UNSOLVABLE = [("dead_end_uturn_dubins", "dubins")]
GRAPH_CASES = [c for c in CASES if c[1] in ("holonomic", "diff_drive")
               and c[0] not in ("parallel_parking_reeds_shepp", "narrow_passage_reeds_shepp")]
RUNS = [(1, 0.1), (2, 0.25)]  # (seed, resolution)
BUDGET = {"time_limit": 120.0, "max_nodes": 20_000}


def event_problems(scenario: Any, events: list[Event]) -> list[str]:
    """Every reported motion drivable between the poses it joins; nodes free; rejections real."""
    robot = Robot.of(scenario)
    poses: dict[tuple[int, int], np.ndarray] = {}
    out: list[str] = []
    rejected = []
    for e in events:
        if isinstance(e, NodeAdded):
            poses[int(e.tree), e.id] = e.pose
            if e.parent is not None and e.path is not None:
                ends = (poses[int(e.tree), e.parent], e.pose)
                frm, to = ends[::-1] if e.tree is TreeId.GOAL else ends
                out += edge_problems(robot, e.path.to_dict(), frm, to, f"node {e.tree}:{e.id}")
        elif isinstance(e, EdgeAdded):
            out += edge_problems(robot, e.path.to_dict(), poses[int(e.tree), e.a],
                                 poses[int(e.tree), e.b], f"roadmap edge {e.a}->{e.b}")
        elif isinstance(e, Rewired):
            out += edge_problems(robot, e.path.to_dict(), poses[int(e.tree), e.parent],
                                 poses[int(e.tree), e.id], f"rewired node {e.tree}:{e.id}")
        elif isinstance(e, TreesConnected):
            out += edge_problems(robot, e.path.to_dict(), poses[0, e.a], poses[1, e.b],
                                 f"bridge {e.a}->{e.b}")
        elif isinstance(e, EdgeRejected):
            rejected.append(e.where)
    nodes = np.array(list(poses.values()))
    if collides(scenario, robot.footprint, nodes).any():
        out.append("a node collides")
    if rejected and not collides(scenario, robot.footprint, np.array(rejected)).all():
        out.append("a rejected motion is free where it says it collides")
    return out


def run(scenario: Any, variant: str, seed: int, params: dict[str, Any]
        ) -> tuple[list[Event], SolutionFound | None]:
    """The run's events (shortcutting off) and, if solved, its path shortcut."""
    planner, own = {**VARIANTS, **OPTIMAL, **CAR, **GRAPH}[variant]
    s = setup(scenario, planner, {**own, **BUDGET, **params, "shortcut": False}, seed)
    events = list(run_setup(s))
    raw = events[-2] if len(events) > 1 else None
    if not isinstance(raw, SolutionFound):
        return events, None
    return events, solution_event(s.space, list(raw.paths), True, goal=s.problem.goal)


def assert_valid(scenario: Any, variant: str, seed: int, res: float) -> None:
    events, short = run(scenario, variant, seed, {"resolution": res})
    finished, raw = events[-1], events[-2]
    assert finished.status is Status.SOLVED, (seed, finished.reason)
    assert isinstance(raw, SolutionFound) and short is not None
    assert path_problems(scenario, raw.to_dict(), res) == [], ("raw", seed)
    assert path_problems(scenario, short.to_dict(), res) == [], ("shortcut", seed)
    assert short.raw_length == raw.length and short.length <= raw.length + 1e-9
    assert event_problems(scenario, events) == [], seed


@pytest.mark.parametrize("variant", sorted(VARIANTS))
@pytest.mark.parametrize("name,model", CASES)
def test_paths_are_valid(name: str, model: str, variant: str) -> None:
    scenario = example_as(name, model)
    for seed, res in RUNS:
        assert_valid(scenario, variant, seed, res)


@pytest.mark.parametrize("variant", sorted(OPTIMAL))
@pytest.mark.parametrize("name,model", OPTIMAL_CASES)
def test_optimal_planners_paths_are_valid(name: str, model: str, variant: str) -> None:
    test_paths_are_valid(name, model, variant)


@pytest.mark.parametrize("variant", sorted(CAR))
# (The Reeds-Shepp maze, some 5 s a run here, is solved in test_planners_contract.py.)
@pytest.mark.parametrize("name,model", [c for c in CASES if c[1] in ("dubins", "reeds_shepp")
                                        and c != ("maze_reeds_shepp", "reeds_shepp")])
def test_car_planners_paths_are_valid(name: str, model: str, variant: str) -> None:
    test_paths_are_valid(name, model, variant)


@pytest.mark.parametrize("variant", sorted(GRAPH))
@pytest.mark.parametrize("name,model", GRAPH_CASES)
def test_graph_planners_paths_are_valid(name: str, model: str, variant: str) -> None:
    test_paths_are_valid(name, model, variant)


TRAILER_VARIANTS = ["rrt", "rrt-connect", "est", "est-one-tree", "hybrid-astar"]


@pytest.mark.parametrize("variant", TRAILER_VARIANTS)
def test_trailer_paths_are_valid(variant: str) -> None:
    """The car with a trailer (small bodies, the block of the determinism scene): raw paths (they
    are not shortcut) through the trailer check, and every streamed motion driven again."""
    scenario = parse_scenario({
        "name": "trailer_block", "bounds": [0, 0, 10, 10],
        "obstacles": [[[4, 3.5], [6, 3.5], [6, 6.5], [4, 6.5]]],
        "robot": {"model": "trailer", "footprint": [[0.3, -0.25], [0.3, 0.25], [-0.3, 0.25],
                                                    [-0.3, -0.25]], "turning_radius": 1.0,
                  "trailer": {"hitch_offset": 0.2, "hitch_length": 0.6, "max_hitch_angle": 1.0,
                              "footprint": [[-0.2, -0.2], [0.3, -0.2], [0.3, 0.2], [-0.2, 0.2]]}},
        "start": [1.5, 1.5, 0.0, 0.0], "goal": [8.5, 8.5, 1.5707963, 0.0]})
    for seed, res in RUNS:
        events, short = run(scenario, variant, seed, {"resolution": res, "max_nodes": 3000})
        raw = events[-2]
        assert events[-1].status is Status.SOLVED and isinstance(raw, SolutionFound), seed
        assert path_problems(scenario, raw.to_dict(), res) == [], seed
        assert short is not None and short.paths == raw.paths  # kept as found
        assert trailer_event_problems(scenario, events) == [], seed


@pytest.mark.parametrize("variant", sorted(VARIANTS))
@pytest.mark.parametrize("name,model", [("maze_holonomic", "holonomic"),
                                        ("dead_end_uturn_reeds_shepp", "diff_drive"),
                                        ("parallel_parking_reeds_shepp", "reeds_shepp")])
def test_paths_are_valid_with_the_shapely_checker(name: str, model: str, variant: str,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """The numpy and shapely pipeline (``PATHVIZ_COMPILED=0``) gives valid paths too."""
    monkeypatch.setattr(collision, "COMPILED", False)
    assert_valid(example_as(name, model), variant, 1, 0.1)


@pytest.mark.parametrize("variant", sorted(VARIANTS))
@pytest.mark.parametrize("name,model", UNSOLVABLE)
def test_unsolvable_ends_cleanly(name: str, model: str, variant: str) -> None:
    scenario = example_as(name, model)
    assert scenario.solvable is False
    budget = ({"max_nodes": 400} if variant == "prm" else
              {"max_iterations": 1500} if variant in ("rrt-star", "kpiece") else
              {"max_iterations": 3000})
    for seed, res in RUNS:
        events, short = run(scenario, variant, seed, {"resolution": res, **budget})
        finished = events[-1]
        assert short is None and finished.status is Status.NO_PATH and "budget" in finished.reason
        assert not any(isinstance(e, SolutionFound) for e in events)
        assert event_problems(scenario, events) == [], seed
