"""Uniform grid, hierarchical grid and quadtree against brute force with shapely."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from pathviz.structures import hierarchical_grid, quadtree, uniform_grid
from pathviz.structures.cells import TooManyCells
from pathviz.structures.hgrid import level_of
from structure_cases import bounds, obstacles, query_box

cells = st.sampled_from([0.5, 0.75, 1.0, 1.5, 2.5, 4.0])


def _meets(poly, box) -> bool:
    return bool(shapely.intersects(shapely.Polygon(poly), shapely.box(*box)))


def _boxes_meeting(boxes, box):
    return {tuple(b) for b in boxes if shapely.intersects(shapely.box(*b), shapely.box(*box))}


def _all_boxes(b, side):
    nx = int(np.ceil((b[2] - b[0]) / side - 1e-9))
    ny = int(np.ceil((b[3] - b[1]) / side - 1e-9))
    return [(b[0] + i * side, b[1] + k * side, b[0] + (i + 1) * side, b[1] + (k + 1) * side)
            for k in range(ny) for i in range(nx)]


def _brute_candidates(boxes, members, visited):
    keep = {tuple(b) for b in visited}
    held = [set(m.tolist()) for b, m in zip(boxes, members, strict=True) if tuple(b) in keep]
    return sorted(set().union(*held))


@settings(max_examples=20)
@given(bounds, obstacles, cells, query_box())
def test_uniform_grid_matches_brute_force(b, obs, cell, box):
    g = uniform_grid(b, obs, cell)
    assert [tuple(x) for x in g.boxes] == _all_boxes(b, cell)
    for cb, m in zip(g.boxes, g.members, strict=True):
        assert m.tolist() == [j for j, o in enumerate(obs) if _meets(o, cb)]
    v = g.query(box)
    assert {tuple(x) for x in v.boxes} == _boxes_meeting(g.boxes, box)
    assert v.candidates.tolist() == _brute_candidates(g.boxes, g.members, v.boxes)


@settings(max_examples=20)
@given(bounds, obstacles, cells, st.integers(1, 5), query_box())
def test_hierarchical_grid_matches_brute_force(b, obs, cell, levels, box):
    g = hierarchical_grid(b, obs, cell, levels)
    expect = {}
    for j, o in enumerate(obs):
        ob = shapely.bounds(shapely.Polygon(o))
        size = max(ob[2] - ob[0], ob[3] - ob[1])
        lv = next((k for k in range(levels) if cell * 2**k >= size), levels - 1)
        for cb in _all_boxes(b, cell * 2**lv):
            if _meets(o, cb):
                expect.setdefault((lv, cb), []).append(j)
    got = {(int(lv), tuple(cb)): m.tolist() for lv, cb, m in zip(g.level, g.boxes, g.members,
                                                                  strict=True)}
    assert got == expect
    used = sorted({lv for lv, _ in expect})
    v = g.query(box)
    want = {(lv, x) for lv in used for x in _boxes_meeting(_all_boxes(b, cell * 2**lv), box)}
    assert {(int(lv), tuple(x)) for lv, x in zip(v.levels, v.boxes, strict=True)} == want
    assert v.candidates.tolist() == sorted({j for (lv, cb), m in expect.items() for j in m
                                            if (lv, cb) in want})


@settings(max_examples=20)
@given(bounds, obstacles, st.integers(1, 4), st.integers(0, 6), query_box())
def test_quadtree_matches_brute_force(b, obs, max_objects, max_depth, box):
    q = quadtree(b, obs, max_objects, max_depth)
    leaves = np.flatnonzero(q.leaf)
    area = float(np.sum((q.boxes[leaves, 2] - q.boxes[leaves, 0])
                        * (q.boxes[leaves, 3] - q.boxes[leaves, 1])))
    assert area == pytest.approx((b[2] - b[0]) * (b[3] - b[1]), rel=1e-12)
    assert shapely.union_all(shapely.box(*q.boxes[leaves].T)).area == pytest.approx(area)
    for i, cb in enumerate(q.boxes):
        held = [j for j, o in enumerate(obs) if _meets(o, cb)]
        if q.leaf[i]:
            assert q.members[i].tolist() == held
            assert len(held) <= max_objects or q.level[i] == max_depth
        else:
            assert len(held) > max_objects and q.level[i] < max_depth
    v = q.query(box)
    assert {tuple(x) for x in v.boxes} == _boxes_meeting(q.boxes[leaves], box)
    assert v.candidates.tolist() == _brute_candidates(q.boxes[leaves],
                                                      [q.members[i] for i in leaves], v.boxes)


@settings(max_examples=15)
@given(bounds, obstacles, cells, st.integers(1, 4), query_box())
def test_every_obstacle_meeting_the_box_inside_the_bounds_is_a_candidate(b, obs, cell, k, box):
    """The broad phase never drops an obstacle the query box meets within the bounds."""
    inside = shapely.intersection(shapely.box(*box), shapely.box(*b))
    truth = [j for j, o in enumerate(obs)
             if not inside.is_empty and shapely.intersects(shapely.Polygon(o), inside)]
    for part in (uniform_grid(b, obs, cell), hierarchical_grid(b, obs, cell, k),
                 quadtree(b, obs, k, 5)):
        assert set(truth) <= set(part.query(box).candidates.tolist()), part.kind


def test_level_of_picks_the_smallest_fitting_side():
    assert [level_of(e, 0.5, 4) for e in (0.1, 0.5, 0.51, 1.0, 1.9, 2.0, 2.1, 50)] == \
        [0, 0, 1, 1, 2, 2, 3, 3]


def test_too_many_cells_are_refused(monkeypatch):
    b = np.array([0, 0, 100, 100.0])
    with pytest.raises(TooManyCells, match="cells"):
        uniform_grid(b, [], 0.1)
    with pytest.raises(TooManyCells, match="cells"):
        hierarchical_grid(b, [], 0.1, 3)
    big = [np.array([[-1, -1], [101, -1], [101, 101], [-1, 101.0]])] * 2
    monkeypatch.setattr("pathviz.structures.quadtrees.MAX_CELLS", 300)
    assert len(quadtree(b, big, 1, 3)) == 1 + 4 + 16 + 64
    with pytest.raises(TooManyCells, match="cells"):
        quadtree(b, big, 1, 10)
