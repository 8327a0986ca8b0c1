"""Dijkstra and A*: equal costs, shortest against an all-pairs brute force, the steps' grammar."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from combinatorial_scenes import floyd_warshall
from pathviz.combinatorial.graph_search import (
    Graph,
    Push,
    Relax,
    Settle,
    search,
    shortest_path,
)


@st.composite
def graphs(draw: st.DrawFn) -> tuple[Graph, list[tuple[int, int, float]]]:
    n = draw(st.integers(1, 12))
    coord = st.integers(0, 20).map(float)
    g = Graph()
    for _ in range(n):
        g.add_vertex(draw(coord), draw(coord))
    added = []
    pairs = [(a, b) for a in range(n) for b in range(a + 1, n)]
    for a, b in draw(st.lists(st.sampled_from(pairs), max_size=30)) if pairs else []:
        stretch = draw(st.sampled_from([1.0, 1.0, 1.5, 3.0]))
        w = g.add_edge(a, b, g.distance(a, b) * stretch)
        added.append((a, b, w))
    return g, added


def run(g: Graph, s: int, t: int, method: str) -> tuple[list, object]:
    steps: list = []
    gen = search(g, s, t, method)  # type: ignore[arg-type]
    while True:
        try:
            steps.append(next(gen))
        except StopIteration as done:
            return steps, done.value


def ends(data: st.DataObject, g: Graph) -> tuple[int, int]:
    return data.draw(st.integers(0, len(g) - 1)), data.draw(st.integers(0, len(g) - 1))


@settings(max_examples=80, deadline=None)
@given(graphs(), st.data())
def test_astar_and_dijkstra_find_the_brute_force_shortest_cost(gg, data):
    g, edges = gg
    s, t = ends(data, g)
    ref = floyd_warshall(len(g), edges)[s][t]
    for method in ("astar", "dijkstra"):
        r = shortest_path(g, s, t, method)  # type: ignore[arg-type]
        if math.isinf(ref):
            assert r.path is None and math.isinf(r.cost)
            continue
        assert r.path is not None and r.path[0] == s and r.path[-1] == t
        assert r.cost == pytest.approx(ref, rel=1e-12, abs=1e-12)
        walked = sum(g.adj[a][b] for a, b in zip(r.path, r.path[1:], strict=False))
        assert walked == pytest.approx(r.cost, rel=1e-12, abs=1e-12)


@settings(max_examples=50, deadline=None)
@given(graphs(), st.data())
def test_steps_settle_each_vertex_once_with_its_final_cost(gg, data):
    g, edges = gg
    s, t = ends(data, g)
    ref = floyd_warshall(len(g), edges)[s]
    for method in ("astar", "dijkstra"):
        steps, result = run(g, s, t, method)
        settled = [st_.vertex for st_ in steps if isinstance(st_, Settle)]
        assert len(settled) == len(set(settled)) == result.settled
        for step in steps:
            if isinstance(step, Settle):  # consistent heuristic: g is final when settled
                assert step.g == pytest.approx(ref[step.vertex], rel=1e-12, abs=1e-12)
                assert step.f >= step.g - 1e-12
            elif isinstance(step, Relax):
                assert step.a in settled and step.b not in settled[: settled.index(step.a) + 1]
        pushed = [p for p in steps if isinstance(p, Push)]
        assert pushed[0] == Push(s, None, 0.0, pushed[0].f)
        improved = [r for r in steps if isinstance(r, Relax) and r.improved]
        assert len(improved) == len(pushed) - 1


def test_astar_settles_fewer_vertices_than_dijkstra_on_a_line():
    g = Graph()
    for i in range(21):
        g.add_vertex(float(i - 10), 0.0)
    for i in range(20):
        g.add_edge(i, i + 1)
    a = shortest_path(g, 10, 20, "astar")
    d = shortest_path(g, 10, 20, "dijkstra")
    assert a.cost == d.cost == 10.0
    assert a.settled == 11 and d.settled > 11  # Dijkstra grows both ways, A* only towards 20


def test_a_weight_below_the_straight_distance_is_refused():
    g = Graph()
    a, b = g.add_vertex(0, 0), g.add_vertex(3, 4)
    with pytest.raises(ValueError, match="below the straight distance"):
        g.add_edge(a, b, 4.0)
    with pytest.raises(ValueError, match="distinct"):
        g.add_edge(a, a)
    with pytest.raises(ValueError, match="search method"):
        shortest_path(g, a, b, "bfs")  # type: ignore[arg-type]
