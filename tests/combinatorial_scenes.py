"""Random scenes for the combinatorial property tests: convex obstacles in a box, a disc radius."""

from __future__ import annotations

import numpy as np
import shapely
from hypothesis import strategies as st

BOUNDS = (0.0, 0.0, 20.0, 14.0)


@st.composite
def obstacles(draw: st.DrawFn, max_count: int = 7) -> list[np.ndarray]:
    """Up to ``max_count`` convex polygons (hulls of a few random points) inside BOUNDS."""
    out = []
    for _ in range(draw(st.integers(0, max_count))):
        cx = draw(st.floats(1.0, 19.0))
        cy = draw(st.floats(1.0, 13.0))
        n = draw(st.integers(3, 6))
        pts = [(cx + draw(st.floats(-2.5, 2.5)), cy + draw(st.floats(-2.5, 2.5)))
               for _ in range(n)]
        hull = shapely.MultiPoint(pts).convex_hull
        if isinstance(hull, shapely.Polygon) and hull.area > 0.05:
            out.append(np.asarray(hull.exterior.coords)[:-1])
    return out


radii = st.sampled_from([0.0, 0.2, 0.45, 0.8])


def point_pairs(draw: st.DrawFn, free: shapely.Geometry, n: int) -> list[tuple[float, float]]:
    """``n`` points of ``free`` (rejection sampling over its bounding box, drawn by hypothesis)."""
    x0, y0, x1, y1 = free.bounds
    pts: list[tuple[float, float]] = []
    for _ in range(40 * n):
        if len(pts) == n:
            break
        p = (draw(st.floats(x0, x1)), draw(st.floats(y0, y1)))
        if free.contains(shapely.Point(p)):
            pts.append(p)
    return pts


def floyd_warshall(n: int, edges: list[tuple[int, int, float]]) -> np.ndarray:
    """All-pairs shortest costs (n, n), written apart from the search under test."""
    d = np.full((n, n), np.inf)
    np.fill_diagonal(d, 0.0)
    for a, b, w in edges:
        d[a, b] = d[b, a] = min(d[a, b], w)
    for k in range(n):
        d = np.minimum(d, d[:, k, None] + d[None, k, :])
    return d
