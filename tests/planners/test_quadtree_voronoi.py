"""The quadtree and Voronoi planners: a passage found only at depth 6, Dijkstra and A* at one
cost, the Voronoi path valid and farther from the obstacles than the quadtree's, their events."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import shapely

from helpers import example_as
from pathcheck import path_problems
from pathviz import collect, parse_scenario, plan
from pathviz.events import CellAdded, FrontierPushed, NodeAdded, NodeExpanded, Status, TreeId

PASSAGE = parse_scenario(json.loads(
    (Path(__file__).parents[2] / "benchmarks/scenes/quadtree_passage.json").read_text()))


@pytest.fixture(scope="module")
def maze():
    return example_as("maze_holonomic", "holonomic")


def clearance(scenario, poses: np.ndarray) -> float:
    """Least distance of the poses' positions to an obstacle or the bounds' edge (shapely)."""
    x0, y0, x1, y1 = scenario.bounds
    room = shapely.box(x0, y0, x1, y1).boundary
    walls = shapely.union_all([room, *[shapely.Polygon(o) for o in scenario.obstacles]])
    return float(shapely.distance(shapely.points(poses[:, :2]), walls).min())


def test_the_passage_opens_only_at_depth_6():
    shallow = collect(plan(PASSAGE, "quadtree", {"depth": 5}))
    assert shallow.finished.status is Status.NO_PATH
    assert "no path at depth 5" in shallow.finished.reason
    assert "a deeper tree may open a passage" in shallow.finished.reason
    deep = collect(plan(PASSAGE, "quadtree", {"depth": 6}))
    assert deep.solved
    assert path_problems(PASSAGE, deep.solution.to_dict(), 0.1) == []
    ys = deep.solution.poses[:, 1]
    crossing = deep.solution.poses[(ys > 7) & (ys < 9)]
    assert (crossing[:, 0] > 7.6).all() and (crossing[:, 0] < 8.6).all()  # through the gap


def test_a_start_in_a_full_cell_is_named():
    r = collect(plan(PASSAGE.model_copy(update={"start": (3.0, 6.75, 0.0)}), "quadtree",
                     {"flood_fill": False}))
    assert r.finished.status is Status.NO_PATH and "the start's cell is" in r.finished.reason


@pytest.mark.parametrize("planner", ["quadtree", "voronoi"])
def test_dijkstra_and_astar_find_the_same_cost(maze, planner):
    runs = {m: collect(plan(maze, planner, {"search": m})) for m in ("astar", "dijkstra")}
    assert all(r.solved for r in runs.values())
    a, d = runs["astar"], runs["dijkstra"]
    assert a.solution.raw_length == pytest.approx(d.solution.raw_length, rel=1e-9)
    assert a.finished.stats.iterations < d.finished.stats.iterations  # A* settles fewer


def test_voronoi_path_is_valid_and_keeps_away_from_the_obstacles(maze):
    vor = collect(plan(maze, "voronoi"))
    assert vor.solved and path_problems(maze, vor.solution.to_dict(), 0.1) == []
    for other in ("quadtree", "visibility_graph"):  # the counterpart hugs the obstacles
        r = collect(plan(maze, other))
        assert r.solved
        assert clearance(maze, vor.solution.poses) > clearance(maze, r.solution.poses) + 0.5


def test_quadtree_events_come_in_pre_order(maze):
    events = collect(plan(maze, "quadtree", {"depth": 4}), keep=True).events
    cells = [e for e in events if isinstance(e, CellAdded)]
    assert cells[0].depth == 0 and cells[0].state == "mixed"
    assert [c.id for c in cells] == list(range(len(cells)))
    for k, c in enumerate(cells[:-1]):  # a split cell's next cell is its first quarter
        if c.state == "mixed" and c.depth < 4:
            first = cells[k + 1]
            assert first.depth == c.depth + 1 and first.polygon[0] == c.polygon[0]
    leaves = [c for c in cells if not (c.state == "mixed" and c.depth < 4)]
    area = sum(shapely.Polygon(c.polygon).area for c in leaves)
    assert area == pytest.approx(40 * 40)
    nodes = [e for e in events if isinstance(e, NodeAdded)]
    assert len(nodes) == sum(c.state == "free" for c in leaves) + 2


def test_voronoi_retraction_and_search_events(maze):
    events = collect(plan(maze, "voronoi"), keep=True).events
    trees = {t: [e for e in events if isinstance(e, NodeAdded) and e.tree is t] for t in TreeId}
    assert [e.parent is None for e in trees[TreeId.START]] == [True, False]
    assert [e.parent is None for e in trees[TreeId.GOAL]] == [True, False]
    assert trees[TreeId.START][0].pose.tolist() == list(maze.start)
    pushed = [e for e in events if isinstance(e, FrontierPushed)]
    settled = [e for e in events if isinstance(e, NodeExpanded)]
    assert pushed[0].id == trees[TreeId.START][0].id and pushed[0].g == 0
    assert settled[-1].id == trees[TreeId.GOAL][0].id


@pytest.mark.parametrize("planner", ["quadtree", "voronoi"])
def test_a_budget_stop_is_not_called_complete(maze, planner):
    r = collect(plan(maze, planner, {"max_nodes": 100}), keep=True)
    assert r.finished.status is Status.NO_PATH and "node budget of 100" in r.finished.reason
    assert "says nothing" in r.finished.reason and "complete" not in r.finished.reason
    assert sum(isinstance(e, CellAdded) for e in r.events) <= 100


@pytest.mark.parametrize("spacing", [1e-9, 0.01, 0.03])
def test_a_tiny_spacing_is_widened_to_the_sample_cap_not_an_error(spacing):
    """Any spacing is widened to keep 10,000 samples at most, side by side rounding included
    (a side of length l takes ceil(l / h) samples)."""
    r = collect(plan(example_as("maze_holonomic", "holonomic"), "voronoi",
                     {"spacing": spacing, "flood_fill": False}))
    assert r.finished.status.value == "solved", r.finished.reason
    assert path_problems(example_as("maze_holonomic", "holonomic"), r.solution.to_dict(),
                         0.1) == []


SMALL_BOX = [[0.3, -0.25], [0.3, 0.25], [-0.3, 0.25], [-0.3, -0.25]]
BOX_DISC = float(np.hypot(0.3, 0.25))


def test_a_gap_the_disc_passes_is_not_claimed_impassable_for_the_disc():
    """Two wall ends 2.05 radii apart: the disc passes; a run that finds no path (the grown
    corners close the gap) must not claim that the disc cannot pass."""
    gap = 2.05 * BOX_DISC
    obs = [[[5, 0], [5.3, 0], [5.3, 4], [5, 4]], [[5, 4 + gap], [5.3, 4 + gap], [5.3, 10], [5, 10]]]
    sc = parse_scenario({"name": "t", "bounds": [0, 0, 10, 10], "obstacles": obs,
                         "robot": {"model": "holonomic", "footprint": SMALL_BOX},
                         "start": [2, 5, 0], "goal": [8, 5, 0]})
    grown = shapely.union_all([shapely.Polygon(o).buffer(BOX_DISC, quad_segs=64) for o in obs])
    room = shapely.box(BOX_DISC, BOX_DISC, 10 - BOX_DISC, 10 - BOX_DISC).difference(grown)
    assert isinstance(room, shapely.Polygon)  # one region: the disc itself passes the gap
    r = collect(plan(sc, "voronoi", {"flood_fill": False}))
    assert r.solved or "no path exists for a disc that much wider" in r.finished.reason, \
        r.finished.reason
