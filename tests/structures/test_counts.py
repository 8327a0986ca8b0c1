"""Narrow-phase counts per bounding volume against brute force with shapely, pair by pair."""

from __future__ import annotations

import numpy as np
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from pathviz.geometry.discs import cover_polygon
from pathviz.geometry.se2 import transform_points
from pathviz.structures import VOLUMES, narrow_phase_counts, obstacle_volumes, robot_volumes
from pathviz.structures.counts import colliding_pairs, overlapping_pairs
from structure_cases import footprint, obstacle, poses

scene = st.lists(obstacle(), min_size=1, max_size=8)


def _volume(kind, pts):
    """The brute-force volume of a point set, as a shapely geometry or (centre, radius)."""
    mp = shapely.MultiPoint(pts)
    if kind == "aabb":
        return shapely.box(*mp.bounds)
    if kind == "obb":
        return shapely.minimum_rotated_rectangle(mp)
    if kind == "hull":
        return mp.convex_hull
    c = shapely.minimum_bounding_circle(mp).centroid
    return c, float(np.max([c.distance(shapely.Point(p)) for p in pts]))


def _brute(kind, foot, cover, pose, obs):
    """Whether the volumes of ``kind`` of the robot at ``pose`` and of ``obs`` meet."""
    pts = transform_points(pose[None], foot)[0]
    poly = shapely.Polygon(obs)
    if kind == "exact":
        return shapely.Polygon(pts).intersects(poly)
    if kind == "discs":
        centres = transform_points(pose[None], cover.centres)[0]
        return any(poly.distance(shapely.Point(c)) <= cover.radius for c in centres)
    a, b = _volume(kind, pts), _volume(kind, obs)
    if kind == "circle":
        return a[0].distance(b[0]) <= a[1] + b[1]
    return a.intersects(b)


@settings(max_examples=25)
@given(footprint(), scene, poses())
def test_pairs_of_every_kind_equal_brute_force(foot, obs, ps):
    cover = cover_polygon(foot)
    outlines = [transform_points(ps, foot)]
    for kind in (*VOLUMES, "exact"):
        if kind == "exact":
            qi, oi = colliding_pairs(outlines, obs)
        else:
            qi, oi = overlapping_pairs(robot_volumes(outlines, ps, cover, kind),
                                       obstacle_volumes(obs, kind))
        got = set(zip(qi.tolist(), oi.tolist(), strict=True))
        want = {(i, j) for i in range(len(ps)) for j in range(len(obs))
                if _brute(kind, foot, cover, ps[i], obs[j])}
        assert got == want, kind


@settings(max_examples=25)
@given(footprint(), scene, poses(20))
def test_volumes_are_conservative_and_the_hull_is_tightest(foot, obs, ps):
    """Every kind lets through each colliding pair; the hull lies inside the box, the oriented
    box and the circle, so it never lets through more than they do."""
    outlines = [transform_points(ps, foot)]
    cover = cover_polygon(foot)
    true = set(zip(*(a.tolist() for a in colliding_pairs(outlines, obs)), strict=True))
    sets = {}
    for kind in VOLUMES:
        qi, oi = overlapping_pairs(robot_volumes(outlines, ps, cover, kind),
                                   obstacle_volumes(obs, kind))
        sets[kind] = set(zip(qi.tolist(), oi.tolist(), strict=True))
        assert true <= sets[kind], kind
    for wider in ("aabb", "obb", "circle"):
        assert sets["hull"] <= sets[wider], wider
    counts, exact = narrow_phase_counts(outlines, ps, cover, obs)
    assert [c.pairs for c in counts] == [len(sets[k]) for k in VOLUMES]
    assert [c.poses for c in counts] == [len({i for i, _ in sets[k]}) for k in VOLUMES]
    assert exact.pairs == len(true) and exact.poses == len({i for i, _ in true})


def _pairs(foot, pose, obstacles):
    ps = np.array([pose], dtype=np.float64)
    counts, exact = narrow_phase_counts([transform_points(ps, foot)], ps, cover_polygon(foot),
                                        obstacles)
    return exact.pairs, {c.kind: c.pairs for c in counts}


def test_a_long_car_shows_why_the_choice_matters():
    """A 5 m by 1 m car. Along a wall 0.4 m from its side, only its circumscribed circle (radius
    above 2.5 m) reaches the wall. Turned 45 degrees, its axis-aligned box (4.2 m square) grows
    over a post 1.6 m from its side, and so does the circle; the oriented box, the hull and the
    disc cover still hug the car."""
    foot = np.array([[-1, -0.5], [4, -0.5], [4, 0.5], [-1, 0.5]])
    wall = [np.array([[-2, 0.9], [6, 0.9], [6, 1.2], [-2, 1.2]])]
    assert _pairs(foot, [0, 0, 0], wall) == (
        0, {"aabb": 0, "obb": 0, "circle": 1, "hull": 0, "discs": 0})
    post = [np.array([[2.5, -1.0], [3.0, -1.0], [3.0, -0.5], [2.5, -0.5]])]
    assert _pairs(foot, [0, 0, np.pi / 4], post) == (
        0, {"aabb": 1, "obb": 0, "circle": 1, "hull": 0, "discs": 0})
    assert _pairs(foot, [2.75, -0.75, np.pi / 4], post)[0] == 1
