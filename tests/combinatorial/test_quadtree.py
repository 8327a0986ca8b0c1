"""The quadtree decomposition: free cells are free, full cells full, leaves tile the bounds,
adjacency is shared sides, and centre-to-centre moves stay in the two cells."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from pathviz.combinatorial.quadtree_cells import MAX_DEPTH, CellState, decompose

BOUNDS = np.array([0.0, 0.0, 12.0, 8.0])


@st.composite
def scenes(draw):
    """A few random convex polygons (hulls of random points) and a disc radius."""
    n = draw(st.integers(0, 4))
    seed = draw(st.integers(0, 2**31))
    rng = np.random.default_rng(seed)
    obstacles = []
    for _ in range(n):
        c = rng.uniform(BOUNDS[:2] + 1, BOUNDS[2:] - 1)
        hull = shapely.MultiPoint(c + rng.normal(0, 1.0, (6, 2))).convex_hull
        if hull.geom_type == "Polygon":
            obstacles.append(np.asarray(hull.exterior.coords)[:-1])
    radius = draw(st.floats(0.05, 0.8))
    depth = draw(st.integers(2, 6))
    return obstacles, radius, depth, rng


def _points_in(boxes, rng, k=6):
    """The corners and ``k`` random points of each box: (N, 4 + k, 2)."""
    corners = boxes[:, [[0, 1], [2, 1], [2, 3], [0, 3]]]
    inner = rng.uniform(boxes[:, None, :2], boxes[:, None, 2:], (len(boxes), k, 2))
    return np.concatenate([corners, inner], axis=1)


def _clearance(points, obstacles):
    """Distance of each point to the bounds' edge and to the nearest obstacle (inf: none)."""
    walls = np.minimum.reduce([points[..., 0] - BOUNDS[0], points[..., 1] - BOUNDS[1],
                               BOUNDS[2] - points[..., 0], BOUNDS[3] - points[..., 1]])
    if not obstacles:
        return walls, np.full(walls.shape, np.inf)
    pts = shapely.points(points)
    d = np.min([shapely.distance(pts, shapely.Polygon(o)) for o in obstacles], axis=0)
    return walls, d


@settings(max_examples=30, deadline=None)
@given(scenes())
def test_free_cells_are_free_and_full_cells_full(case):
    obstacles, radius, depth, rng = case
    qt = decompose(BOUNDS, obstacles, radius, depth)
    walls, d = _clearance(_points_in(qt.boxes, rng), obstacles)
    free, full = qt.state == CellState.FREE, qt.state == CellState.FULL
    assert (walls[free] >= radius).all() and (d[free] > radius).all()
    assert ((walls[full] < radius) | (d[full] <= radius)).all()
    if obstacles:  # free: the whole box, exactly
        union = shapely.union_all([shapely.Polygon(o) for o in obstacles])
        assert (shapely.distance(shapely.box(*qt.boxes[free].T), union) > radius).all()


@settings(max_examples=20, deadline=None)
@given(scenes())
def test_leaves_tile_the_bounds(case):
    obstacles, radius, depth, _ = case
    qt = decompose(BOUNDS, obstacles, radius, depth)
    areas = np.prod(qt.boxes[:, 2:] - qt.boxes[:, :2], axis=1)
    assert areas.sum() == pytest.approx(np.prod(BOUNDS[2:] - BOUNDS[:2]), rel=1e-12)
    union = shapely.union_all(shapely.box(*qt.boxes.T))
    assert union.area == pytest.approx(areas.sum(), rel=1e-9)  # no overlaps
    assert (qt.level <= depth).all()
    assert (qt.state[qt.level < depth] != CellState.MIXED).all()  # mixed only at the depth


@settings(max_examples=20, deadline=None)
@given(scenes())
def test_adjacency_is_shared_sides_and_centre_moves_stay_inside(case):
    obstacles, radius, depth, _ = case
    qt = decompose(BOUNDS, obstacles, radius, min(depth, 4))
    pairs = {tuple(p) for p in qt.adjacent().tolist()}
    boxes = shapely.box(*qt.boxes.T)
    ii, jj = np.triu_indices(len(boxes), 1)
    shared = shapely.intersection(boxes[ii], boxes[jj])  # brute force over every pair
    side = np.isin(shapely.get_type_id(shared), (1, 5)) & (shapely.length(shared) > 0)
    assert {(int(i), int(j)) for i, j in zip(ii[side], jj[side], strict=True)} == pairs
    i, j = qt.adjacent().T
    moves = shapely.linestrings(np.stack([qt.centres[i], qt.centres[j]], axis=1))
    cells = shapely.buffer(shapely.union(boxes[i], boxes[j]), 1e-9, join_style="mitre")
    assert shapely.covers(cells, moves).all()


def test_free_adjacency_only_joins_free_cells():
    qt = decompose(BOUNDS, [np.array([[5.0, 3.0], [7.0, 3.0], [6.0, 5.0]])], 0.3, 5)
    free = qt.state == CellState.FREE
    pairs = qt.adjacent(free)
    assert len(pairs) > 0 and free[pairs].all()


def test_deeper_trees_free_more_and_mix_less_area():
    obstacles = [np.array([[5.0, 3.0], [7.0, 3.0], [6.0, 5.0]])]
    free_area, mixed_area = [], []
    for depth in range(1, 7):
        qt = decompose(BOUNDS, obstacles, 0.3, depth)
        area = np.prod(qt.boxes[:, 2:] - qt.boxes[:, :2], axis=1)
        free_area.append(area[qt.state == CellState.FREE].sum())
        mixed_area.append(area[qt.state == CellState.MIXED].sum())
    assert np.all(np.diff(free_area) >= 0) and free_area[-1] > free_area[1]
    assert np.all(np.diff(mixed_area) <= 0) and mixed_area[-1] < mixed_area[1]


def test_locate_and_depth_checked():
    qt = decompose(BOUNDS, [], 0.5, 3)
    i = qt.locate(np.array([6.1, 4.1]))
    box = qt.boxes[i]
    assert box[0] <= 6.1 <= box[2] and box[1] <= 4.1 <= box[3]
    assert qt.locate(np.array([-1.0, 0.0])) == -1
    with pytest.raises(ValueError, match="depth"):
        decompose(BOUNDS, [], 0.5, MAX_DEPTH + 1)
