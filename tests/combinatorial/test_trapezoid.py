"""The vertical decomposition: its cells are free and tile the free space; the graph joins them."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from combinatorial_scenes import BOUNDS, obstacles, radii
from pathviz.combinatorial.free_space import free_space
from pathviz.combinatorial.graph_search import shortest_path
from pathviz.combinatorial.trapezoid import decompose


@settings(max_examples=25, deadline=None)
@given(obstacles(), radii, st.data())
def test_cells_are_free_and_tile_the_free_space(obs, r, data):
    free = free_space(BOUNDS, obs, r)
    d = decompose(free)
    cells = [shapely.Polygon(d.polygon(k)) for k in range(len(d))]
    assert all(c.is_valid and c.area > 0 for c in cells)
    area = float(d.areas().sum())
    assert abs(area - free.area) <= 1e-9 * max(free.area, 1.0)
    assert np.allclose(shapely.area(cells), d.areas(), rtol=1e-9, atol=1e-12)
    # Inside the free space: with the areas equal, the cells cannot overlap either.
    outside = shapely.area(shapely.difference(cells, free.buffer(1e-9))) if cells else []
    assert all(a <= 1e-9 for a in outside)
    # Free for the disc: a point of a cell is at least r from every obstacle and the bounds edge.
    if cells:
        k = data.draw(st.integers(0, len(cells) - 1))
        u, v = data.draw(st.floats(0, 1)), data.draw(st.floats(0, 1))
        x = d.x0[k] + u * (d.x1[k] - d.x0[k])
        lo = d.yb0[k] + u * (d.yb1[k] - d.yb0[k])
        hi = d.yt0[k] + u * (d.yt1[k] - d.yt0[k])
        p = shapely.Point(x, lo + v * (hi - lo))
        assert d.locate(p.x, p.y) is not None
        for o in obs:
            assert shapely.Polygon(o).distance(p) >= r * (1 - 1e-9)
        x0, y0, x1, y1 = BOUNDS
        assert min(p.x - x0, x1 - p.x, p.y - y0, y1 - p.y) >= r


@settings(max_examples=15, deadline=None)
@given(obstacles(), radii)
def test_the_graph_joins_the_cells_of_each_free_region_and_no_others(obs, r):
    free = free_space(BOUNDS, obs, r)
    d = decompose(free)
    polys = [shapely.Polygon(d.polygon(k)) for k in range(len(d))]
    for left, right, x, lo, hi in d.sides:
        shared = polys[left].intersection(polys[right])
        assert abs(shared.length - (hi - lo)) <= 1e-9 and d.x1[left] == x == d.x0[right]
    g = d.graph()
    regions = [p for p in getattr(free, "geoms", [free]) if not p.is_empty]
    owner = [next(i for i, reg in enumerate(regions) if reg.buffer(1e-9).covers(c))
             for c in polys]
    for a in range(len(d)):
        for b in range(a + 1, min(len(d), a + 6)):
            astar, dijkstra = shortest_path(g, a, b), shortest_path(g, a, b, "dijkstra")
            assert (astar.path is not None) == (owner[a] == owner[b]), (a, b)
            assert astar.cost == dijkstra.cost or abs(astar.cost - dijkstra.cost) <= 1e-9


def test_a_square_in_a_box_gives_four_cells_round_it():
    sq = np.array([[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0]])
    d = decompose(free_space((0, 0, 10, 10), [sq], 0.0))
    assert len(d) == 4 and len(d.sides) == 4  # left, below, above, right of the square
    assert np.allclose(sorted(d.areas()), [8.0, 8.0, 40.0, 40.0], atol=1e-7)
    assert d.locate(5.0, 5.0) is None and d.locate(5.0, 8.0) is not None


def test_a_sweep_over_its_budget_is_refused():
    from pathviz.combinatorial.free_space import TooLarge

    sq = np.array([[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0]])
    with pytest.raises(TooLarge, match="more than the 5 it may"):
        decompose(free_space((0, 0, 10, 10), [sq], 0.5), max_crossings=5)
