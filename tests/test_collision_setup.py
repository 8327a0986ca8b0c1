"""The collision set-up built once per scene: clearance grids exactly as the distances say (safe
cells truly clear, doomed cells truly blocked), and the kernel's obstacle lists per bucket."""

from __future__ import annotations

import math

import numpy as np
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from pathviz._grid import bucket_lists, signed_distances
from pathviz.collision_setup import build, flat_obstacles
from pathviz.geometry.clearance import clearance_grids
from pathviz.geometry.discs import Cover

BOUNDS = np.array([0.0, 0.0, 10.0, 8.0])


@st.composite
def polygons(draw):
    """Star-shaped polygons (3-8 vertices) somewhere in and around the bounds."""
    cx, cy = draw(st.floats(-1, 11)), draw(st.floats(-1, 9))
    n = draw(st.integers(3, 8))
    ang = np.cumsum(draw(st.lists(st.floats(0.3, 2 * math.pi / n), min_size=n, max_size=n)))
    r = np.array(draw(st.lists(st.floats(0.1, 2.0), min_size=n, max_size=n)))
    pts = np.column_stack((cx + r * np.cos(ang), cy + r * np.sin(ang)))
    return pts if shapely.Polygon(pts).is_valid else draw(polygons())


def signed_distance(obstacles, x, y):
    """Exact-enough signed distance to the union (shapely), negative inside."""
    union = shapely.union_all([shapely.Polygon(o) for o in obstacles])
    pts = shapely.points(x, y)
    out = shapely.distance(union, pts)
    inside = shapely.contains_xy(union, x, y)
    return np.where(inside, -shapely.distance(union.boundary, pts), out)


@settings(max_examples=40)
@given(st.lists(polygons(), min_size=1, max_size=5), st.floats(0.05, 1.5), st.floats(0, 1.0),
       st.sampled_from([None, 0.1, 0.37]))
def test_grids_match_the_distances(obstacles, radius, inner, cell):
    cover = Cover(np.zeros((1, 2)), radius, np.zeros(2), min(inner, radius))
    verts, ostart = flat_obstacles(obstacles)
    obox = shapely.bounds(shapely.polygons([shapely.LinearRing(o) for o in obstacles]))
    size, safe, doomed = clearance_grids(verts, ostart, obox, BOUNDS, cover, cell)
    nx, ny = safe.shape
    gx, gy = np.meshgrid(BOUNDS[0] + (np.arange(nx) + 0.5) * size,
                         BOUNDS[1] + (np.arange(ny) + 0.5) * size, indexing="ij")
    d = signed_distance(obstacles, gx.ravel(), gy.ravel()).reshape(nx, ny)
    half = size * math.sqrt(0.5)
    margin = radius + half
    clear = np.abs(d - margin) > 1e-6  # away from the threshold, exactly the distance's verdict
    assert np.array_equal(safe[clear], (d > margin)[clear])
    assert np.all(d[safe] > margin)  # never a cell closer than the margin
    depth = cover.inner_radius - half
    assert np.all(d[doomed] <= depth + 1e-9)
    if cover.inner_radius > 0 and len(obstacles) == 1:  # one obstacle: doomed is exact too
        sure = np.abs(d - depth) > 1e-6
        assert np.array_equal(doomed[sure], (d <= depth)[sure])


@st.composite
def large_polygons(draw):
    """Star-shaped polygons of 12-40 vertices, up to 6 m across the bounds: many edges over many
    cells, so the distances come edge band by edge band."""
    cx, cy = draw(st.floats(2, 8)), draw(st.floats(2, 6))
    n = draw(st.integers(12, 40))
    ang = np.cumsum(draw(st.lists(st.floats(0.05, 2 * math.pi / n), min_size=n, max_size=n)))
    r = np.array(draw(st.lists(st.floats(0.5, 6.0), min_size=n, max_size=n)))
    pts = np.column_stack((cx + r * np.cos(ang), cy + r * np.sin(ang)))
    return pts if shapely.Polygon(pts).is_valid else draw(large_polygons())


@settings(max_examples=30, deadline=None)
@given(st.lists(large_polygons() | polygons(), min_size=1, max_size=3), st.floats(0.1, 1.5),
       st.sampled_from([0.05, 0.1, 0.23]))
def test_signed_distances_are_exact_within_reach_and_signed_beyond(obstacles, reach, cell):
    verts, ostart = flat_obstacles(obstacles)
    obox = shapely.bounds(shapely.polygons([shapely.LinearRing(o) for o in obstacles]))
    nx, ny = math.ceil(10 / cell), math.ceil(8 / cell)
    got = signed_distances(0.0, 0.0, cell, nx, ny, reach, np.ascontiguousarray(verts[:, 0]),
                           np.ascontiguousarray(verts[:, 1]), ostart, obox)
    gx, gy = np.meshgrid((np.arange(nx) + 0.5) * cell, (np.arange(ny) + 0.5) * cell,
                         indexing="ij")
    polys = [shapely.Polygon(o) for o in obstacles]
    pts = shapely.points(gx.ravel(), gy.ravel())
    # the minimum over the obstacles of each one's signed distance
    each = [np.where(shapely.contains_xy(p, gx.ravel(), gy.ravel()),
                     -shapely.distance(p.boundary, pts), shapely.distance(p.boundary, pts))
            for p in polys]
    want = np.min(each, axis=0).reshape(nx, ny)
    near = np.abs(want) < reach - 1e-9
    assert np.allclose(got[near], want[near], atol=1e-9)
    far = np.abs(want) > reach + 1e-9
    assert np.all(np.abs(got[far]) > reach)
    assert np.array_equal(np.sign(got[far]), np.sign(want[far]))


def brute_buckets(obox, pad, xmin, ymin, size, nbx, nby):
    """Every bucket each obstacle's grown box reaches (one more each side), by plain loops."""
    lists = [[] for _ in range(nbx * nby)]
    for k, (x0, y0, x1, y1) in enumerate(obox):
        i0 = min(max(math.floor((x0 - pad - xmin) / size) - 1, 0), nbx - 1)
        i1 = min(max(math.floor((x1 + pad - xmin) / size) + 1, 0), nbx - 1)
        j0 = min(max(math.floor((y0 - pad - ymin) / size) - 1, 0), nby - 1)
        j1 = min(max(math.floor((y1 + pad - ymin) / size) + 1, 0), nby - 1)
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                lists[i * nby + j].append(k)
    return lists


@given(st.lists(polygons(), max_size=12), st.floats(0.0, 2.0), st.floats(0.3, 3.0))
def test_bucket_lists_hold_every_obstacle_in_reach_in_order(obstacles, pad, size):
    obox = (shapely.bounds(shapely.polygons([shapely.LinearRing(o) for o in obstacles]))
            if obstacles else np.zeros((0, 4)))
    nbx, nby = math.ceil(10 / size), math.ceil(8 / size)
    bptr, bobs = bucket_lists(np.ascontiguousarray(obox, dtype=float), pad, 0.0, 0.0, size,
                              nbx, nby)
    want = brute_buckets(obox, pad, 0.0, 0.0, size, nbx, nby)
    assert [bobs[bptr[b]:bptr[b + 1]].tolist() for b in range(nbx * nby)] == want


def test_flat_obstacles_from_lists_and_arrays_agree():
    lists = [[[0, 0], [1, 0], [0, 1]], [[2, 2], [3, 2], [3, 3], [2, 3]]]
    a, sa = flat_obstacles(lists)
    b, sb = flat_obstacles([np.array(o, dtype=float) for o in lists])
    assert np.array_equal(a, b) and sa.tolist() == sb.tolist() == [0, 3, 7]
    empty, se = flat_obstacles([])
    assert empty.shape == (0, 2) and se.tolist() == [0]


def test_a_setup_lists_its_obstacles_and_builds_the_kernel_only_when_it_applies():
    foot = np.array([[-0.2, -0.2], [0.2, -0.2], [0.2, 0.2], [-0.2, 0.2]])
    cover = Cover(np.zeros((1, 2)), 0.3, np.zeros(2), 0.2)
    verts, ostart = flat_obstacles([[[4, 4], [6, 4], [6, 6], [4, 6]], [[1, 1], [2, 1], [1, 2]]])
    s = build(BOUNDS, verts, ostart, foot, 0.3, cover, None, True)
    assert [o.tolist() for o in s.obstacles] == [[[4, 4], [6, 4], [6, 6], [4, 6]],
                                                  [[1, 1], [2, 1], [1, 2]]]
    assert s.kargs is not None and len(s.geoms) == 2
    assert build(BOUNDS, verts, ostart, None, 0.3, cover, None, True).kargs is None
    bow = flat_obstacles([[[0, 0], [2, 2], [2, 0], [0, 2]]])
    assert build(BOUNDS, *bow, foot, 0.3, cover, None, True).kargs is None
