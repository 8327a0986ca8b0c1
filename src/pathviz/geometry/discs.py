"""Bounding volumes made of discs: a few circles that cover a footprint, and one inside it.

A long car footprint has a circumscribed circle much larger than the car; three or four discs
along its axis hug it far more tightly (the seed's bounding circles, 2.2), so the collision
checker's clearance grid decides many more poses without a polygon test.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import shapely
from numpy.typing import NDArray

__all__ = ["Cover", "cover_polygon"]


@dataclass(frozen=True, slots=True)
class Cover:
    """Body-frame discs: ``centres`` (n, 2) of common ``radius`` contain the footprint; the disc
    of ``inner_radius`` about ``inner_centre`` lies inside it (radius 0 when there is none)."""

    centres: NDArray[np.float64]
    radius: float
    inner_centre: NDArray[np.float64]
    inner_radius: float


def _strip(points: list[tuple[float, float]], x0: float, x1: float) -> list[tuple[float, float]]:
    """The corners of the polygon's part with x0 <= x <= x1: its vertices there and the points
    where its edges cross x = x0 and x = x1 (empty when the strip misses it). Plain floats: a
    footprint has a handful of vertices."""
    out = [p for p in points if x0 <= p[0] <= x1]
    for (ax, ay), (bx, by) in zip(points, points[1:] + points[:1], strict=True):
        if ax == bx:
            continue
        for x in (x0, x1):
            if min(ax, bx) <= x <= max(ax, bx):
                out.append((x, ay + (x - ax) / (bx - ax) * (by - ay)))
    return out


def _cover(points: list[tuple[float, float]], n: int) -> tuple[NDArray[np.float64], float]:
    xs = [p[0] for p in points]
    edges = np.linspace(min(xs), max(xs), n + 1).tolist()
    centres, radius = [], 0.0
    for x0, x1 in zip(edges, edges[1:], strict=False):
        pts = _strip(points, x0, x1)
        if not pts:
            continue
        ys = [p[1] for p in pts]
        cx, cy = (x0 + x1) / 2, (min(ys) + max(ys)) / 2
        radius = max(radius, max(math.hypot(x - cx, y - cy) for x, y in pts))
        centres.append((cx, cy))
    return np.array(centres), radius


def cover_polygon(points: NDArray[np.float64], max_discs: int = 5) -> Cover:
    """The tightest cover by up to ``max_discs`` equal discs spread along the body x axis.

    Remembered for the last 64 outlines (a robot's cover is built once, not on every run); the
    arrays of a remembered cover are read-only.

    Examples
    --------
    >>> c = cover_polygon(np.array([[-1.0, -1.0], [5.0, -1.0], [5.0, 1.0], [-1.0, 1.0]]))
    >>> len(c.centres), round(c.radius, 3), round(c.inner_radius, 3)
    (5, 1.166, 1.0)
    """
    pts = np.ascontiguousarray(points, dtype=np.float64)
    return _cover_of(pts.tobytes(), pts.shape, max_discs)


@lru_cache(maxsize=64)
def _cover_of(data: bytes, shape: tuple[int, ...], max_discs: int) -> Cover:
    points = np.frombuffer(data, dtype=np.float64).reshape(shape)
    poly = shapely.Polygon(points)
    corners = [(float(x), float(y)) for x, y in points]
    best: tuple[NDArray[np.float64], float] | None = None
    for n in range(1, max_discs + 1):
        centres, radius = _cover(corners, n)
        # each extra disc costs a lookup; take it only for a clearly tighter cover
        if best is None or radius < 0.85 * best[1]:
            best = (centres, radius)
    assert best is not None
    centres, radius = best
    inner_c, inner_r = np.zeros(2), 0.0
    for c in [np.zeros(2), *centres, np.array(poly.representative_point().coords[0])]:
        p = shapely.Point(*c)
        if poly.contains(p):
            r = float(poly.exterior.distance(p))
            if r > inner_r:
                inner_c, inner_r = np.asarray(c, dtype=float), r
    if not math.isfinite(radius):  # pragma: no cover - polygons are validated upstream
        raise ValueError("footprint has no finite cover")
    for a in (centres, inner_c):
        a.flags.writeable = False
    return Cover(centres, radius, inner_c, inner_r)
