"""The compiled fast path of polygon validation: when it says "simple", shapely agrees; scenario
files are accepted or refused exactly as by shapely's checks alone."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given
from hypothesis import strategies as st

from pathviz.geometry.rings import certainly_simple, certainly_simple_rings
from pathviz.scenario import ScenarioError, parse_scenario

coord = st.floats(-4, 4, allow_nan=False, width=32)
rings = st.lists(st.tuples(coord, coord), min_size=3, max_size=9)


def shapely_verdict(pts) -> bool:
    """The scenario format's polygon checks, by shapely alone (the reference)."""
    ring = shapely.LinearRing(pts)
    return bool(ring.convex_hull.area > 1e-12 and ring.is_simple
                and shapely.Polygon(ring).area > 1e-12)


@given(rings)
def test_simple_only_when_shapely_agrees(pts):
    if certainly_simple(np.array(pts)):
        assert shapely_verdict(pts)


def well_conditioned(pts) -> bool:
    """Every corner clearly turns and non-adjacent edges stay clearly apart."""
    p = np.asarray(pts, dtype=float)
    n = len(p)
    a, b, c = p, np.roll(p, -1, axis=0), np.roll(p, -2, axis=0)
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    if np.min(np.abs(cross)) < 1e-6:
        return False
    edges = [shapely.LineString([p[i], p[(i + 1) % n]]) for i in range(n)]
    return all(edges[i].distance(edges[j]) > 1e-6 for i in range(n) for j in range(i + 2, n)
               if not (i == 0 and j == n - 1))


@given(rings)
def test_clear_simple_rings_are_accepted(pts):
    if shapely_verdict(pts) and well_conditioned(pts):
        assert certainly_simple(np.array(pts))


@given(st.lists(st.floats(0.05, 0.9), min_size=4, max_size=14), st.floats(0, 6.2),
       st.lists(st.floats(0.5, 3.0), min_size=14, max_size=14))
def test_star_shaped_polygons_are_accepted(gaps, turn, radii):
    """Vertices at increasing angles about the origin, no gap (the closing one included) as wide
    as a half turn: a polygon star-shaped about the origin, so simple."""
    ang = turn + np.cumsum(gaps)
    span = ang[-1] - ang[0]
    if not math.pi + 0.05 < span < 2 * math.pi - 0.05:
        return
    pts = np.column_stack((np.cos(ang), np.sin(ang))) * np.array(radii[: len(ang)])[:, None]
    if shapely_verdict(pts) and well_conditioned(pts):
        assert certainly_simple(pts)
    assert shapely.LinearRing(pts).is_simple


@pytest.mark.parametrize(("pts", "simple"), [
    ([[0, 0], [1, 0], [0, 1]], True),
    ([[0, 0], [4, 0], [4, 1], [1, 1], [1, 3], [4, 3], [4, 4], [0, 4]], True),  # a C shape
    ([[0, 0], [2, 2], [2, 0], [0, 2]], False),  # a bow tie
    ([[0, 0], [1, 0], [2, 0]], False),  # collinear
    ([[0, 0], [1, 0], [1, 0], [0, 1]], False),  # a repeated vertex
    ([[0, 0], [2, 0], [2, 2], [1, 0], [0, 2]], False),  # touches itself at a vertex
    ([[0, 0], [math.inf, 0], [0, 1]], False),
])
def test_known_rings(pts, simple):
    assert certainly_simple(np.array(pts, dtype=float)) is simple


def test_rings_in_one_call_match_one_by_one():
    polys = [[[0, 0], [1, 0], [0, 1]], [[0, 0], [2, 2], [2, 0], [0, 2]], [[5, 5], [6, 5], [6, 6]]]
    verts = np.array([p for poly in polys for p in poly], dtype=float)
    ostart = np.array([0, 3, 7, 10])
    assert certainly_simple_rings(verts, ostart).tolist() == [True, False, True]


@given(rings)
def test_scenario_files_accept_exactly_what_shapely_accepts(pts):
    scene = {"bounds": [-10, -10, 10, 10], "obstacles": [[list(p) for p in pts]],
             "robot": {"model": "holonomic", "footprint": [[-0.1, -0.1], [0.1, -0.1], [0, 0.1]]},
             "start": [-9, -9, 0], "goal": [9, 9, 0]}
    try:
        parse_scenario(scene)
        accepted = True
    except ScenarioError as e:
        assert [err["loc"][:2] for err in e.errors] == [["obstacles", 0]]
        accepted = False
    assert accepted == shapely_verdict(pts)
