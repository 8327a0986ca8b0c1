"""The free space of a disc robot as polygons: the bounds shrunk and the obstacles grown.

A disc of radius ``r`` at ``p`` is free when ``p`` is farther than ``r`` from every obstacle
and from the edge of the bounds: ``p`` lies outside every obstacle's Minkowski sum with the disc
(its offset by ``r``, rounded at the corners) and inside the bounds shrunk by ``r``. The offset's
round arcs are replaced by polygon edges *outside* them. Shapely's (GEOS's) buffer puts its
vertices on the circle of the radius asked for and splits an arc of angle ``a`` into
``round(a / s)`` edges, ``s = pi / (2 q)`` for ``q`` edges per quarter circle, so an edge spans at
most ``1.5 s`` and its middle lies at least ``R cos(3 pi / (8 q))`` from the corner. Asking for
``R = r / cos(3 pi / (8 q))`` (:func:`grown_radius`) therefore puts every edge at least ``r``
from the obstacle: the grown obstacles contain the true ones, and a point on or outside them is
free for the disc; a further relative margin of :data:`MARGIN` makes touching them free too. The
price: with ``q = 4`` a grown corner reaches up to 4.5 % of ``r`` farther than needed, so a gap
narrower than about ``2.09 r`` may be closed.

A robot of any outline fits in its circumscribed disc (about its reference point) at every
heading, so a path free for that disc is free for the robot, whatever it turns on the way.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from numpy.typing import NDArray

__all__ = ["QUAD_SEGS", "MARGIN", "MAX_BOUNDARY", "TooLarge", "grown_radius", "free_space",
           "rings", "holds", "boundary_size", "clearance"]

QUAD_SEGS = 4
MARGIN = 1e-6
MAX_BOUNDARY = 50_000  # vertices of the free space's boundary the combinatorial methods take


class TooLarge(ValueError):
    """A structure would exceed what it is allowed to build; the message says what and why."""


def grown_radius(radius: float, quad_segs: int = QUAD_SEGS) -> float:
    """The buffer distance whose polygon edges all lie at least ``radius`` out (metres).

    >>> round(grown_radius(1.0, 2), 4), round(grown_radius(1.0, 4), 4)
    (1.2027, 1.045)
    """
    return radius / math.cos(3 * math.pi / (8 * quad_segs)) * (1 + MARGIN) + MARGIN * 1e-3


def free_space(bounds: NDArray[np.float64] | list[float], obstacles: list[NDArray[np.float64]],
               radius: float, quad_segs: int = QUAD_SEGS) -> shapely.Geometry:
    """Where a disc of ``radius`` (metres) can be centred, as a (Multi)Polygon, possibly empty.

    >>> sq = np.array([[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0]])
    >>> f = free_space([0, 0, 10, 10], [sq], 0.5)
    >>> round(81 - (4 + 8 * 0.5 + math.pi * 0.25), 2), round(f.area, 2)  # grown a little more
    (72.21, 71.98)
    """
    x0, y0, x1, y1 = (float(v) for v in bounds)
    m = radius * (1 + MARGIN) + MARGIN * 1e-3
    if x1 - x0 <= 2 * m or y1 - y0 <= 2 * m:
        return shapely.Polygon()
    room = shapely.box(x0 + m, y0 + m, x1 - m, y1 - m)
    if len(obstacles):
        polys = [shapely.Polygon(np.asarray(o, dtype=np.float64)) for o in obstacles]
        grown = shapely.buffer(polys, grown_radius(radius, quad_segs), quad_segs=quad_segs) \
            if radius > 0 else shapely.buffer(polys, MARGIN * 1e-3, join_style="mitre")
        room = room.difference(shapely.union_all(grown))
    return shapely.orient_polygons(room)


def rings(free: shapely.Geometry) -> list[NDArray[np.float64]]:
    """Every boundary ring of ``free`` as (k, 2) vertices, not closed, the free space on the left
    (outer rings counter-clockwise, holes clockwise)."""
    out = []
    for p in getattr(free, "geoms", [free]):
        if not isinstance(p, shapely.Polygon) or p.is_empty:
            continue
        p = shapely.orient_polygons(p)
        for ring in (p.exterior, *p.interiors):
            out.append(np.asarray(ring.coords, dtype=np.float64)[:-1])
    return out


def holds(free: shapely.Geometry, x: float, y: float) -> bool:
    """Whether the point ``(x, y)`` lies in ``free`` or on its boundary."""
    return bool(shapely.intersects_xy(free, x, y))


def boundary_size(free: shapely.Geometry) -> int:
    """The number of vertices on ``free``'s boundary rings."""
    return int(shapely.get_num_coordinates(free))


def clearance(bounds: NDArray[np.float64] | list[float], obstacles: list[NDArray[np.float64]],
              x: float, y: float) -> float:
    """The distance (metres) from ``(x, y)``, inside the bounds, to the nearest obstacle or
    edge of the bounds.

    >>> clearance([0, 0, 10, 10], [np.array([[4.0, 4.0], [6.0, 4.0], [6.0, 6.0]])], 7.0, 5.0)
    1.0
    """
    x0, y0, x1, y1 = (float(v) for v in bounds)
    d = min(x - x0, x1 - x, y - y0, y1 - y)
    if len(obstacles):
        polys = shapely.union_all([shapely.Polygon(np.asarray(o, dtype=np.float64))
                                   for o in obstacles])
        d = min(d, float(shapely.distance(polys, shapely.Point(x, y))))
    return d
