"""The visibility graph: its edges are free, and its shortest path is the shortest among all
free segments between every boundary vertex (a brute force with shapely)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from combinatorial_scenes import BOUNDS, floyd_warshall, obstacles, point_pairs, radii
from pathviz.combinatorial.free_space import free_space
from pathviz.combinatorial.graph_search import shortest_path
from pathviz.combinatorial.visibility import ring_points, visibility_graph


def brute_force(free: shapely.Geometry, s: tuple, g: tuple) -> float:
    """The shortest path over every free segment between all ring vertices, start and goal."""
    pts, _, _ = ring_points(free)
    allp = [tuple(s), tuple(g), *map(tuple, pts)]
    closed = shapely.prepared.prep(free.buffer(1e-9))
    edges = []
    for i, j in itertools.combinations(range(len(allp)), 2):
        if allp[i] == allp[j]:
            edges.append((i, j, 0.0))  # one point (a start on the goal)
        elif closed.covers(shapely.LineString([allp[i], allp[j]])):
            edges.append((i, j, float(np.hypot(*np.subtract(allp[i], allp[j])))))
    return float(floyd_warshall(len(allp), edges)[0, 1])


@settings(max_examples=25, deadline=None)
@given(obstacles(max_count=4), radii, st.data())
def test_shortest_path_matches_the_brute_force_and_edges_are_free(obs, r, data):
    free = free_space(BOUNDS, obs, r, quad_segs=1)
    if free.is_empty:
        return
    pts = point_pairs(data.draw, free, 2)
    if len(pts) < 2:
        return
    vis = visibility_graph(free, pts[0], pts[1])
    g = vis.graph
    closed = free.buffer(1e-9)
    grown = [shapely.Polygon(o) for o in obs]
    for a, b, w in g.edges():
        seg = shapely.LineString([g.position(a), g.position(b)])
        assert closed.covers(seg), (a, b)
        assert all(o.distance(seg) >= r * (1 - 1e-9) for o in grown)
        assert w == pytest.approx(seg.length, rel=1e-12)
    ref = brute_force(free, pts[0], pts[1])
    for method in ("astar", "dijkstra"):
        got = shortest_path(g, 0, 1, method).cost  # type: ignore[arg-type]
        assert got == pytest.approx(ref, rel=1e-9, abs=1e-9), method


def test_a_square_between_start_and_goal_is_passed_along_its_grown_side():
    sq = np.array([[4.0, 3.0], [6.0, 3.0], [6.0, 7.0], [4.0, 7.0]])
    free = free_space((0, 0, 10, 10), [sq], 0.0)
    r = shortest_path(visibility_graph(free, (2.0, 5.0), (8.0, 5.0)).graph, 0, 1)
    assert r.cost == pytest.approx(2 * np.hypot(2, 2) + 2, rel=1e-6)  # over a corner pair
    assert r.path is not None and len(r.path) == 4


def test_a_walled_off_goal_has_no_path():
    wall = np.array([[5.0, -1.0], [5.5, -1.0], [5.5, 11.0], [5.0, 11.0]])
    free = free_space((0, 0, 10, 10), [wall], 0.3)
    assert shortest_path(visibility_graph(free, (2.0, 5.0), (8.0, 5.0)).graph, 0, 1).path is None
