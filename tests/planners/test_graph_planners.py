"""The combinatorial planners (trapezoid, visibility_graph): valid paths, equal costs for A*
and Dijkstra, the events in order, and a clear no_path saying why when none exists."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import shapely
from hypothesis import event, given, settings
from hypothesis import strategies as st

from combinatorial_scenes import BOUNDS, point_pairs
from combinatorial_scenes import obstacles as random_obstacles
from helpers import example_as
from pathcheck import path_problems
from pathviz.combinatorial.free_space import free_space, grown_radius
from pathviz.events import (
    CellAdded,
    EdgeAdded,
    FrontierPushed,
    NodeAdded,
    NodeExpanded,
    SolutionFound,
    Status,
)
from pathviz.run import collect, plan
from pathviz.scenario import ScenarioError, parse_scenario

PLANNERS = ("trapezoid", "visibility_graph")
SQUARE = [[0.3, -0.25], [0.3, 0.25], [-0.3, 0.25], [-0.3, -0.25]]
DISC = float(np.hypot(0.3, 0.25))  # the square's circumscribed radius, the disc planned for


def scene(obstacles: list, start: list, goal: list, model: str = "holonomic") -> Any:
    return parse_scenario({"name": "t", "bounds": [0, 0, 10, 10], "obstacles": obstacles,
                           "robot": {"model": model, "footprint": SQUARE},
                           "start": start, "goal": goal})


@pytest.mark.parametrize("planner", PLANNERS)
@pytest.mark.parametrize(("name", "model"), [("maze_holonomic", "holonomic"),
                                             ("maze_diff_drive", "diff_drive")])
def test_astar_and_dijkstra_give_valid_paths_of_equal_cost(planner, name, model):
    sc = example_as(name, model)
    runs = {s: collect(plan(sc, planner, {"search": s}), keep=True) for s in ("astar", "dijkstra")}
    for r in runs.values():
        assert r.solved, r.finished.reason
        assert path_problems(sc, r.solution.to_dict(), 0.1) == []  # type: ignore[union-attr]
    a, d = (runs[s].solution for s in ("astar", "dijkstra"))
    assert a is not None and d is not None and a.cost == pytest.approx(d.cost, rel=1e-9)
    settled = {s: sum(isinstance(e, NodeExpanded) for e in r.events) for s, r in runs.items()}
    assert settled["astar"] < settled["dijkstra"]  # the heuristic saves work, not cost


@pytest.mark.parametrize("planner", PLANNERS)
def test_events_come_as_structure_graph_then_search(planner):
    r = collect(plan(example_as("open_holonomic", "holonomic"), planner, {"search": "dijkstra"}),
                keep=True)
    kinds = [type(e).__name__ for e in r.events]
    order = {"CellAdded": 0, "NodeAdded": 1, "EdgeAdded": 2, "FrontierPushed": 3,
             "NodeExpanded": 3, "SolutionFound": 4, "Finished": 5}
    assert [order[k] for k in kinds] == sorted(order[k] for k in kinds)
    assert any(isinstance(e, CellAdded) for e in r.events) == (planner == "trapezoid")
    nodes = {e.id for e in r.events if isinstance(e, NodeAdded)}
    assert all(e.a in nodes and e.b in nodes for e in r.events if isinstance(e, EdgeAdded))
    pushed = [e for e in r.events if isinstance(e, FrontierPushed)]
    assert pushed[0].g == 0.0 and pushed[0].parent is None
    g = [e.weight for e in r.events if isinstance(e, NodeExpanded)]
    assert g == sorted(g)  # Dijkstra settles by cost
    assert isinstance(r.events[-2], SolutionFound)


@pytest.mark.parametrize("planner", PLANNERS)
def test_a_walled_off_goal_ends_with_no_path_and_why(planner):
    wall = [[5.0, 0.0], [5.4, 0.0], [5.4, 10.0], [5.0, 10.0]]
    sc = scene([wall], [2, 5, 0], [8, 5, 0])
    r = collect(plan(sc, planner, {"flood_fill": False}))
    assert r.finished.status is Status.NO_PATH and r.solution is None
    why = {"trapezoid": "start and goal lie in cells not connected",
           "visibility_graph": "not joined in the visibility graph"}[planner]
    assert why in r.finished.reason and "circumscribed radius" in r.finished.reason


@pytest.mark.parametrize("planner", PLANNERS)
def test_a_start_whose_disc_is_not_free_is_named(planner):
    # The footprint (0.3 m half-length) fits 0.35 m from the wall, its 0.39 m disc does not.
    sc = scene([[[3.0, 0.0], [4.0, 0.0], [4.0, 7.0], [3.0, 7.0]]], [2.65, 5, 0], [8, 5, 0])
    r = collect(plan(sc, planner))
    assert r.finished.status is Status.NO_PATH
    assert "the start is within 0.391 m" in r.finished.reason


@pytest.mark.parametrize("planner", PLANNERS)
def test_a_start_whose_disc_is_free_beside_a_grown_corner_is_told_so(planner):
    # 1.03 radii diagonally off a corner: the disc is free there, the grown corner (+4.5 %) is not
    off = 1.03 * DISC
    sc = scene([[[4, 4], [6, 4], [6, 6], [4, 6]]], [6 + off / 2**0.5, 6 + off / 2**0.5, 0],
               [1, 1, 0])
    r = collect(plan(sc, planner, {"flood_fill": False}))
    assert r.finished.status is Status.NO_PATH
    assert f"the start is {off:.3g} m from the nearest obstacle or edge, farther" \
        in r.finished.reason
    assert "the disc around it is not free" not in r.finished.reason


@pytest.mark.parametrize("planner", PLANNERS)
def test_a_gap_the_disc_fits_but_the_grown_corners_close_is_not_called_impassable(planner):
    gap = 2.05 * DISC  # wider than the disc, narrower than the grown corners leave
    sc = scene([[[5, 0], [5.3, 0], [5.3, 4], [5, 4]], [[5, 4 + gap], [5.3, 4 + gap],
                                                         [5.3, 10], [5, 10]]], [2, 5, 0], [8, 5, 0])
    room = shapely.box(DISC, DISC, 10 - DISC, 10 - DISC).difference(shapely.union_all(
        [shapely.Polygon(o).buffer(DISC, quad_segs=64) for o in sc.obstacles]))
    assert not isinstance(room, shapely.MultiPolygon)  # the disc itself can pass
    assert grown_radius(DISC) < 1.046 * DISC  # what the claim below rests on
    r = collect(plan(sc, planner, {"flood_fill": False}))
    assert r.finished.status is Status.NO_PATH
    assert "no path exists for a disc 4.6 % wider than the robot's circumscribed one; that " \
           "disc itself may still pass a gap up to 4.6 % wider than it" in r.finished.reason


@pytest.mark.parametrize("where", ["start", "goal", "both"])
def test_a_start_or_goal_on_a_cells_centroid_is_joined_to_the_graph(where):
    from pathviz.combinatorial.trapezoid import decompose

    obs = [[[4, 4], [6, 4], [6, 6], [4, 6]]]
    cells = decompose(free_space((0, 0, 10, 10), [np.array(o, dtype=float) for o in obs], DISC))
    c = cells.centroids()
    left, right = c[np.argmin(c[:, 0])].tolist(), c[np.argmax(c[:, 0])].tolist()
    ends = {"start": (left, [9, 9]), "goal": ([1, 1], right), "both": (left, left)}[where]
    sc = scene(obs, [*ends[0], 0.0], [*ends[1], 1.0])
    r = collect(plan(sc, "trapezoid", {"flood_fill": False}), keep=True)
    assert r.solved, r.finished.reason
    assert path_problems(sc, r.solution.to_dict(), 0.1) == []  # type: ignore[union-attr]


def test_cars_and_unknown_searches_are_refused_at_the_field():
    with pytest.raises(ScenarioError, match="plans only for the robot models"):
        plan(example_as("open_dubins", "dubins"), "trapezoid")
    with pytest.raises(ScenarioError, match="must be one of astar, dijkstra") as e:
        plan(example_as("open_holonomic", "holonomic"), "visibility_graph", {"search": "bfs"})
    assert e.value.errors[0]["loc"] == ["params", "search"]


def test_the_search_is_a_word_parameter_with_its_choices():
    from pathviz.params import parse_assignment
    from pathviz.planners import PLANNERS

    params = PLANNERS["trapezoid"].params
    assert parse_assignment("search=dijkstra", params) == ("search", "dijkstra")
    with pytest.raises(ScenarioError, match="must be one of astar, dijkstra"):
        parse_assignment("search=greedy", params)
    info = next(p for p in PLANNERS["visibility_graph"].describe()["params"]
                if p["name"] == "search")
    assert info["type"] == "str" and info["default"] == "astar"
    assert info["choices"] == ["astar", "dijkstra"]
    assert PLANNERS["trapezoid"].describe()["models"] == ["holonomic", "diff_drive"]


def test_big_scenes_are_bounded_in_time_and_size(monkeypatch):
    import json
    from pathlib import Path

    from pathviz.planners import graph_planner

    data = json.loads((Path(__file__).parents[2] / "benchmarks" / "scenes"
                       / "forest_400_reeds_shepp.json").read_text())
    data["robot"] = {"model": "holonomic", "footprint": SQUARE}
    sc = parse_scenario(data)
    r = collect(plan(sc, "visibility_graph", {"time_limit": 0.05, "flood_fill": False}))
    assert r.finished.status is Status.NO_PATH and "time limit of 0.05 s" in r.finished.reason
    assert "says nothing about whether a path exists" in r.finished.reason  # no proof claimed
    assert r.finished.stats.elapsed_s < 5  # 8,000 corners: the pairs are tested in pieces
    monkeypatch.setattr(graph_planner, "MAX_BOUNDARY", 100)
    r = collect(plan(sc, "trapezoid", {"flood_fill": False}))
    assert "more than the 100 this planner takes" in r.finished.reason


@pytest.mark.parametrize(("planner", "kind"), [("trapezoid", CellAdded),
                                               ("trapezoid", EdgeAdded),
                                               ("visibility_graph", EdgeAdded)])
def test_a_stop_while_the_structure_streams_ends_the_run_promptly(planner, kind):
    import json
    from pathlib import Path

    from pathviz.planners.graph_planner import STOP_EVERY
    from pathviz.problem import Termination

    data = json.loads((Path(__file__).parents[2] / "benchmarks" / "scenes"
                       / "forest_100_holonomic.json").read_text())
    term = Termination()
    events = plan(parse_scenario(data), planner, {"flood_fill": False, "max_nodes": 50_000},
                  term=term)
    seen = 0
    for e in events:
        seen += isinstance(e, kind)
        if seen == 3:
            break
    term.cancel.set()
    after = list(events)
    assert after[-1].status is Status.STOPPED  # type: ignore[attr-defined]
    assert len(after) <= STOP_EVERY + 1  # some thousands of cells or edges were left


@settings(max_examples=12, deadline=None)
@given(random_obstacles(max_count=4), st.data())
def test_a_path_exists_exactly_when_start_and_goal_share_a_free_region(obs, data):
    """Both planners are complete for the disc: solved exactly when one part of the disc's free
    space (shapely) holds start and goal, and then the path is valid (tests/pathcheck.py)."""
    # A wall across the bounds with a gap: shut, narrower than the disc, or open.
    x, gap = data.draw(st.floats(3.0, 17.0)), data.draw(st.sampled_from([0.0, 0.6, 2.0]))
    y = data.draw(st.floats(1.0, 11.0))
    obs = [*obs, np.array([[x, 0.0], [x + 0.3, 0.0], [x + 0.3, y], [x, y]])]
    if y + gap < BOUNDS[3]:
        obs.append(np.array([[x, y + gap], [x + 0.3, y + gap], [x + 0.3, 14.0], [x, 14.0]]))
    free = free_space(BOUNDS, obs, DISC)
    pts = point_pairs(data.draw, free, 2)
    if len(pts) < 2:
        return
    sc = parse_scenario({"name": "random", "bounds": list(BOUNDS),
                         "obstacles": [o.tolist() for o in obs],
                         "robot": {"model": "holonomic", "footprint": SQUARE},
                         "start": [*pts[0], 0.0], "goal": [*pts[1], 1.0]})
    together = any(p.covers(shapely.Point(pts[0])) and p.covers(shapely.Point(pts[1]))
                   for p in getattr(free, "geoms", [free]))
    event("one region" if together else "apart")
    for planner in PLANNERS:
        r = collect(plan(sc, planner, {"flood_fill": False}))
        assert r.solved == together, (planner, r.finished.reason)
        if r.solution is not None:
            assert path_problems(sc, r.solution.to_dict(), 0.1) == [], planner
