"""The sampled Voronoi diagram: each vertex equidistant from its two nearest obstacles within the
stated bound, every edge free for the disc, the bound shrinking with the spacing, retraction."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from pathviz.combinatorial import voronoi
from pathviz.combinatorial.retraction import retract, roadmap
from pathviz.combinatorial.voronoi import MAX_SAMPLES, diagram, free_space, sample_boundary

BOUNDS = np.array([0.0, 0.0, 12.0, 8.0])
WALLS = [shapely.LineString([(0, 0), (12, 0)]), shapely.LineString([(12, 0), (12, 8)]),
         shapely.LineString([(12, 8), (0, 8)]), shapely.LineString([(0, 8), (0, 0)])]


@st.composite
def convex_scenes(draw):
    """Up to six disjoint convex polygons, one in each 4 x 4 cell (a margin of 0.5 m), so the
    obstacles, with the four sides of the bounds, are the sites."""
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    cells = draw(st.lists(st.sampled_from([(i, j) for i in range(3) for j in range(2)]),
                          min_size=1, max_size=6, unique=True))
    obstacles = []
    for i, j in cells:
        lo = np.array([4 * i + 0.5, 4 * j + 0.5])
        hull = shapely.MultiPoint(rng.uniform(lo, lo + 3, (5, 2))).convex_hull
        if hull.geom_type == "Polygon" and hull.area > 0.05:
            obstacles.append(np.asarray(hull.exterior.coords)[:-1])
    spacing = draw(st.sampled_from([0.1, 0.2, 0.3]))
    return obstacles, spacing


def _site_distances(points, obstacles):
    pts = shapely.points(points)
    sites = [shapely.Polygon(o) for o in obstacles] + WALLS
    return np.sort(np.array([shapely.distance(pts, s) for s in sites]), axis=0)


@settings(max_examples=25, deadline=None)
@given(convex_scenes())
def test_vertices_equidistant_from_their_two_nearest_obstacles(case):
    obstacles, spacing = case
    d = diagram(BOUNDS, obstacles, 0.2, spacing)
    assert len(d.points) > 0
    dist = _site_distances(d.points, obstacles)
    bound = d.error_bound(d.clearance)
    assert (bound <= spacing / 2).all()
    # the stated bound (not 1e-9: the diagram is the samples' one), plus rounding
    assert (dist[1] - dist[0] <= bound + 1e-9).all()
    assert (dist[0] <= d.clearance + 1e-9).all() and (d.clearance - dist[0] <= bound + 1e-9).all()


@settings(max_examples=20, deadline=None)
@given(convex_scenes(), st.floats(0.05, 0.6))
def test_every_edge_is_free_for_the_disc(case, radius):
    obstacles, spacing = case
    d = diagram(BOUNDS, obstacles, radius, spacing)
    free = free_space(BOUNDS, obstacles)
    edges = shapely.linestrings(np.stack([d.points[d.edges[:, 0]], d.points[d.edges[:, 1]]], 1))
    assert shapely.contains(free, shapely.points(d.points)).all()
    assert (shapely.distance(edges, free.boundary) >= radius).all()


@settings(max_examples=25, deadline=None)
@given(convex_scenes(), st.floats(0.5, 11.5), st.floats(0.5, 7.5))
def test_retraction_is_a_free_motion_up_the_clearance(case, x, y):
    obstacles, spacing = case
    radius = 0.2
    free = free_space(BOUNDS, obstacles)
    p = np.array([x, y])
    clear = float(shapely.distance(shapely.Point(p), free.boundary))
    assume(shapely.contains_xy(free, x, y) and clear > radius)
    d = diagram(BOUNDS, obstacles, radius, spacing)
    j = retract(free, d, p, radius)
    assert j is not None
    motion = shapely.LineString([p, j.point])
    assert shapely.distance(motion, free.boundary) > radius  # free for the disc all along
    a, b = d.points[d.edges[j.edge]]
    assert shapely.distance(shapely.Point(j.point), shapely.LineString([a, b])) < 1e-9
    if j.method == "gradient":  # straight away from the nearest obstacle: clearance grows
        there = float(shapely.distance(shapely.Point(j.point), free.boundary))
        assert there >= clear - 1e-9


def test_bound_shrinks_with_the_spacing():
    obstacles = [np.array([[2.0, 2.0], [5.0, 2.5], [4.0, 5.0]]),
                 np.array([[7.0, 1.0], [10.0, 1.0], [10.0, 6.0], [8.0, 6.0]])]
    worst = []
    for spacing in (0.4, 0.2, 0.1):
        d = diagram(BOUNDS, obstacles, 0.2, spacing)
        dist = _site_distances(d.points, obstacles)
        worst.append(float((dist[1] - dist[0]).max()))
        assert worst[-1] <= spacing**2 / (8 * 0.2) + 1e-9  # h^2 / (8 D), with D >= r
    assert worst[0] > worst[1] > worst[2]


def test_a_triangulation_that_is_not_delaunay_is_caught():
    rhombus = np.array([[0.0, 0.0], [1.0, 0.2], [2.0, 0.0], [1.0, -0.2]])
    for tri, delaunay in (([[0, 1, 2], [0, 2, 3]], False), ([[0, 1, 3], [1, 2, 3]], True)):
        tri = np.array(tri)
        pair, tris = voronoi._ridges(tri)
        assert voronoi._locally_delaunay(rhombus, tri, pair, tris).all() == delaunay
        centre = voronoi._circumcentres(rhombus, tri)
        assert voronoi._empty(rhombus, tri, centre).all() == delaunay


def test_corners_are_samples_on_both_sides():
    free = free_space(BOUNDS, [np.array([[2.0, 2.0], [4.0, 2.0], [3.0, 4.0]])])
    pts, labels = sample_boundary(free, 0.5)
    corners = labels[:, 0] != labels[:, 1]
    assert corners.sum() == 4 + 3
    gaps = np.hypot(*np.diff(pts, axis=0).T)
    assert gaps[gaps < 3].max() <= 0.5 + 1e-12  # spacing kept within each ring


def test_corridor_retraction_follows_the_gradient_to_the_midline():
    wall = [np.array([[0.0, 3.0], [12.0, 3.0], [12.0, 5.0], [0.0, 5.0]])]
    d = diagram(BOUNDS, wall, 0.3, 0.2)
    free = free_space(BOUNDS, wall)
    j = retract(free, d, np.array([5.05, 0.7]), 0.3)
    assert j is not None and j.method == "gradient"
    assert j.point == pytest.approx([5.05, 1.5], abs=0.2 ** 2 / 8)
    g = roadmap(d, [(np.array([5.05, 0.7]), j)])
    assert len(g) == len(d.points) + 2
    assert retract(free, d, np.array([5.0, 4.0]), 0.3) is None  # inside the wall


def test_a_disc_that_does_not_fit_has_no_diagram():
    d = diagram(BOUNDS, [np.array([[0.0, 1.0], [12.0, 1.0], [12.0, 7.0], [0.0, 7.0]])], 0.6, 0.2)
    assert len(d.points) == 0 and len(d.edges) == 0


def test_too_many_samples_refused():
    with pytest.raises(ValueError, match="spacing"):
        diagram([0, 0, 1e4, 1e4], [], 0.5, 4e4 / (MAX_SAMPLES + 10))
