"""Hybrid A*: valid paths on the bundled car examples, an admissible heuristic, a search that
draws no random numbers, and a clear refusal for robots it does not plan for."""

from __future__ import annotations

import heapq
import json
import math
from typing import Any

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from helpers import example_as
from pathcheck import collides, path_problems
from pathviz.cli import main
from pathviz.events import EdgeRejected, Event, NodeAdded, NodeExpanded, SolutionFound, Status
from pathviz.planners.hybrid_heuristic import DistanceGrid, reference_radius
from pathviz.problem import Termination
from pathviz.run import plan, run_setup, setup
from pathviz.scenario import ScenarioError, load_example
from pathviz.web.i18n.reasons import localize

SOLVABLE = ["open_dubins", "open_reeds_shepp", "parallel_parking_reeds_shepp",
            "narrow_passage_reeds_shepp", "dead_end_uturn_reeds_shepp", "maze_reeds_shepp"]
FAST = {"maze_reeds_shepp": {"cell_size": 1.5}}  # coarser lattice: a second instead of five
CAR = [[-0.8, -0.9], [3.2, -0.9], [3.2, 0.9], [-0.8, 0.9]]


def run(scenario: Any, **params: Any) -> tuple[Any, list[Event]]:
    s = setup(scenario, "hybrid-astar", {"time_limit": 60.0, **params}, seed=1)
    return s, list(run_setup(s))


@pytest.mark.parametrize("name", SOLVABLE)
def test_solves_the_bundled_car_examples_with_valid_paths(name: str) -> None:
    scenario = load_example(name)
    s, events = run(scenario, shortcut=False, **FAST.get(name, {}))
    assert events[-1].status is Status.SOLVED, events[-1].reason
    sol = events[-2]
    assert isinstance(sol, SolutionFound)
    assert path_problems(scenario, sol.to_dict(), 0.1) == []
    # Admissible: the bound at every pose of the path is at most the length still to drive.
    left = sol.length
    for path in sol.paths:
        assert s.planner.heuristic(s.space, path.start) <= left + 1e-9
        left -= path.length
    assert abs(left) < 1e-9
    # The last edge is the analytic expansion: a node at exactly the goal.
    last = [e for e in events if isinstance(e, NodeAdded)][-1]
    assert np.array_equal(last.pose, s.problem.goal) and last.path is sol.paths[-1]
    if scenario.robot.model == "dubins":
        drives = [seg.direction for e in events if isinstance(e, NodeAdded | EdgeRejected)
                  and e.path is not None for seg in e.path.segments]
        assert drives and set(drives) == {1}  # never reverses, not even in a rejected motion


def test_the_shortcut_path_is_valid_too() -> None:
    scenario = load_example("parallel_parking_reeds_shepp")
    _, events = run(scenario)
    sol = events[-2]
    assert isinstance(sol, SolutionFound) and sol.length <= sol.raw_length + 1e-9
    assert path_problems(scenario, sol.to_dict(), 0.1) == []


def test_events_stream_the_open_and_closed_sets() -> None:
    scenario = load_example("dead_end_uturn_reeds_shepp")
    _, events = run(scenario)
    nodes = [e for e in events if isinstance(e, NodeAdded)]
    assert [e.id for e in nodes] == list(range(len(nodes)))
    assert nodes[0].parent is None and all(0 <= e.parent < e.id for e in nodes[1:])
    expanded = [e for e in events if isinstance(e, NodeExpanded)]
    assert len({e.id for e in expanded}) == len(expanded)  # a lattice cell is closed once
    assert expanded[0].id == 0 and expanded[0].weight == 0.0
    assert all(0.0 <= e.weight <= 1.0 for e in expanded)
    for e in events:  # each node is popped only after it was put in the open set
        if isinstance(e, NodeExpanded):
            assert e.id < len(nodes)
    where = np.array([e.where for e in events if isinstance(e, EdgeRejected)])
    assert len(where) and collides(scenario, np.array(CAR), where).all()


def test_a_walled_in_dubins_car_ends_when_the_lattice_is_exhausted() -> None:
    _, events = run(load_example("dead_end_uturn_dubins"))
    assert events[-1].status is Status.NO_PATH
    assert events[-1].reason == (
        "no path found: every lattice cell the car can reach was expanded; a lattice search that "
        "finds no path has not shown that none exists (smaller cells, a shorter step or more "
        "steering values may find one)")
    assert not any(isinstance(e, SolutionFound) for e in events)


def test_every_seed_gives_the_same_events() -> None:
    scenario = load_example("parallel_parking_reeds_shepp")
    runs = [[e.to_dict() for e in run_setup(setup(scenario, "hybrid-astar", {}, seed))]
            for seed in (1, 1, 2)]
    for r in runs:
        r[-1]["stats"].pop("elapsed_s")
    assert runs[0] == runs[1] == runs[2] and len(runs[0]) > 50


def test_a_stop_request_ends_the_search_promptly() -> None:
    term = Termination()
    events = plan(load_example("maze_reeds_shepp"), "hybrid-astar", {"time_limit": 60}, 0,
                  term=term)
    before = [next(events) for _ in range(200)]
    term.cancel.set()
    after = list(events)
    assert len(before) == 200 and after[-1].status is Status.STOPPED and len(after) <= 10


@pytest.mark.parametrize("model", ["holonomic", "diff_drive"])
def test_refuses_robots_it_does_not_plan_for(model: str) -> None:
    with pytest.raises(ScenarioError) as exc:
        setup(example_as("open_holonomic", model), "hybrid-astar")
    assert exc.value.errors[0]["loc"] == ["planner"]
    msg = exc.value.errors[0]["msg"]
    assert msg == (f"Hybrid A* plans only for the robot models dubins, reeds_shepp, trailer, not "
                   f"for {model}: its motion primitives are the arcs of a car with a minimum "
                   "turning radius")


def test_the_planner_lists_say_which_robots_it_plans_for(capsys: Any) -> None:
    assert main(["planners"]) == 0
    block = capsys.readouterr().out.split("\nhybrid-astar: ", 1)[1].split("\n    ", 1)[0]
    assert block.splitlines()[-1] == ("  robot models: dubins, reeds_shepp, trailer only (its "
                                      "motion primitives are the arcs of a car with a minimum "
                                      "turning radius)")
    assert main(["planners", "--json"]) == 0
    doc = {p["name"]: p for p in json.loads(capsys.readouterr().out)}
    assert doc["hybrid-astar"]["models"] == ["dubins", "reeds_shepp", "trailer"]
    assert "models" not in doc["rrt"]  # every robot model


def test_the_refusal_reads_in_czech() -> None:
    with pytest.raises(ScenarioError) as exc:
        setup(load_example("open_holonomic"), "hybrid-astar")
    (cs,) = localize(exc.value.errors, "cs")
    assert cs["type"] == "planner.models_why"
    assert cs["msg"] == ("Hybrid A* plánuje jen pro modely robotů dubins, reeds_shepp, trailer, "
                         "ne pro holonomic: jeho pohybová primitiva jsou oblouky auta s nejmenším "
                         "poloměrem otáčení")


def test_reference_radius() -> None:
    assert reference_radius(np.array(CAR)) == pytest.approx(0.8)
    assert reference_radius(np.array(CAR) + [1.0, 0.0]) == 0.0  # origin behind the car


# -- the obstacle-aware bound against an exact shortest path ---------------------------------
def geodesic(free: shapely.Geometry, p: tuple[float, float], g: tuple[float, float]) -> float:
    """Shortest path from p to g inside ``free`` (polygons): Dijkstra over the visibility graph
    of its vertices (written here, apart from the planner)."""
    rings = [free] if isinstance(free, shapely.Polygon) else list(free.geoms)
    pts = [g, p] + [tuple(c) for poly in rings
                    for ring in (poly.exterior, *poly.interiors) for c in ring.coords[:-1]]
    grown = free.buffer(1e-9)

    def sees(a: tuple[float, float], b: tuple[float, float]) -> bool:
        return a == b or grown.covers(shapely.LineString([a, b]))

    dist = [math.inf] * len(pts)
    dist[0] = 0.0
    heap = [(0.0, 0)]
    while heap:
        d, i = heapq.heappop(heap)
        if i == 1:
            return d
        if d > dist[i]:
            continue
        for j in range(len(pts)):
            w = math.dist(pts[i], pts[j])
            if d + w < dist[j] and sees(pts[i], pts[j]):
                dist[j] = d + w
                heapq.heappush(heap, (d + w, j))
    return math.inf


boxes = st.lists(st.tuples(st.floats(1, 13), st.floats(1, 8), st.floats(0.2, 4),
                           st.floats(0.2, 4)), min_size=1, max_size=3)


@settings(max_examples=25, deadline=None)
@given(boxes, st.lists(st.tuples(st.floats(0, 1), st.floats(0, 1)), min_size=4, max_size=4))
def test_the_obstacle_aware_bound_never_exceeds_the_shortest_path(obs, probes) -> None:
    rho, bounds = 0.6, (0.0, 0.0, 16.0, 10.0)
    polys = [np.array([[x, y], [x + w, y], [x + w, y + h], [x, y + h]]) for x, y, w, h in obs]
    free = shapely.box(rho, rho, 16 - rho, 10 - rho).difference(
        shapely.union_all([shapely.Polygon(q) for q in polys]).buffer(rho, quad_segs=16))
    goal = (1.0, 5.0)
    if free.is_empty or not free.contains(shapely.Point(goal)):
        return
    grid = DistanceGrid(np.array(bounds), polys, rho, np.array([*goal, 0.0]))
    for u, v in probes:
        p = (16 * u, 10 * v)
        if free.contains(shapely.Point(p)):
            bound, exact = grid(np.array([*p, 0.0])), geodesic(free, p, goal)
            assert bound <= exact + 1e-9, (p, bound, exact)
            if exact < math.inf:
                assert bound >= 0.5 * exact - 4 * grid.cell * 5  # and it is not trivially 0


def test_a_cell_walled_off_from_the_goal_is_out_of_reach() -> None:
    wall = np.array([[5.0, 0.0], [5.5, 0.0], [5.5, 10.0], [5.0, 10.0]])
    grid = DistanceGrid(np.array([0.0, 0.0, 10.0, 10.0]), [wall], 0.8, np.array([8.0, 5.0, 0.0]))
    assert grid(np.array([2.0, 5.0, 0.0])) == math.inf
    assert 2.0 < grid(np.array([8.0, 2.0, 0.0])) <= 3.0
