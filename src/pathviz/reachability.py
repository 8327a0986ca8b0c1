"""Whether start and goal lie in one free region of the workspace: a proof that no path exists,
for every robot model and planner, found before planning.

The claim, exactly. Let ``D`` be a disc (centre ``c`` in the body frame, radius ``r``) inside the
robot's footprint, the largest one. At every collision-free pose the disc, placed by that pose,
is inside the bounds and meets no obstacle (touching is a collision), so its centre lies in
``F``: the points farther than ``r`` from every obstacle and from the edge of the bounds. Along
any collision-free motion (forward, reverse, turning in place: any steering) the centre moves
continuously inside ``F``. So if the centres at start and goal lie in different connected parts
of ``F``, no collision-free path exists. The converse does not hold: start and goal in one part
says nothing about the robot itself (its footprint is larger than the disc, a car cannot turn
on the spot). Only "closed off" is a conclusion.

``F`` is computed as polygons: the bounds shrunk by ``r`` less the obstacles grown by ``r``
(shapely's buffer). The buffer's arcs are chords whose vertices lie on the true offset, so the
grown obstacles are a little smaller than the true ones and the computed ``F`` a little larger:
two parts apart in it are apart in the true ``F``. Each connected part is one region of a flood
fill of the free space, found exactly: a gap narrower than ``2 r`` closes a region, a wider one
does not (benchmarks/bench_reachability.py: under 2 ms on the bundled scenes, against some 80 ms
for a grid flood fill at ``r / 6``). The parts of a scene are kept for the scenes seen last
(:data:`KEPT`), so a run on an unchanged scene, or a moved start or goal, asks only which part
holds each pose.
"""

from __future__ import annotations

import hashlib
import math
import threading
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import ArrayLike, NDArray
from shapely.ops import polylabel

__all__ = ["Disc", "Reachability", "inscribed_disc", "free_space", "reachability"]

QUAD_SEGS = 8   # buffer vertices per quarter circle: the chords lie within 0.5 % of r inside
_SHRINK = 1e-7  # the grown obstacles a hair smaller still: overlay rounding cannot close a gap
KEPT = 16  # scenes whose free-space parts are remembered (least recently used dropped first)
_kept: OrderedDict[bytes, list[shapely.Polygon]] = OrderedDict()
_kept_lock = threading.Lock()

@dataclass(frozen=True, slots=True)
class Disc:
    """A disc inside a footprint: centre (body frame, metres) and radius (metres)."""

    center: tuple[float, float]
    radius: float

    def at(self, pose: ArrayLike) -> tuple[float, float]:
        """The disc's centre in the world for a robot at ``pose`` = (x, y, theta, ...)."""
        x, y, th = (float(v) for v in np.asarray(pose, dtype=np.float64)[:3])
        cx, cy = self.center
        return x + cx * math.cos(th) - cy * math.sin(th), y + cx * math.sin(th) + cy * math.cos(th)


@dataclass(frozen=True, slots=True)
class Reachability:
    """The answer. ``closed`` is True only when no path can exist; ``closed_off`` then names the
    end ("start" or "goal") whose region is the smaller, of ``region_m2`` square metres."""

    closed: bool
    disc: Disc
    regions: int = 0  # parts of the disc's free space
    closed_off: str | None = None
    region_m2: float = 0.0

    def explain(self) -> str:
        """One sentence for the run's outcome ("" when nothing is proven)."""
        if not self.closed:
            return ""
        other = "start" if self.closed_off == "goal" else "goal"
        return (f"no path exists: the {self.closed_off}'s region is closed off from the "
                f"{other}; even a disc of radius {self.disc.radius:.3g} m, the largest inside "
                f"the robot's footprint, cannot get from one to the other")


def inscribed_disc(footprint: NDArray[np.float64]) -> Disc:
    """The largest disc inside the polygon ``footprint`` (body frame, (M, 2) metres), found as
    the pole of inaccessibility.

    >>> d = inscribed_disc(np.array([[1.0, 0.5], [-1.0, 0.5], [-1.0, -0.5], [1.0, -0.5]]))
    >>> round(d.radius, 2)
    0.5
    """
    poly = shapely.Polygon(footprint)
    size = math.sqrt(max(poly.area, 1e-12))
    p = polylabel(poly, tolerance=size * 1e-3)
    r = float(poly.exterior.distance(p)) if poly.contains(p) else 0.0
    return Disc((float(p.x), float(p.y)), r)


def free_space(bounds: Sequence[float], obstacles: Sequence[NDArray[np.float64]],
               radius: float) -> list[shapely.Polygon]:
    """The parts of the workspace where the centre of a free disc of ``radius`` (metres) can be,
    slightly over-approximated (see the module's docstring); touching parts are merged.

    Remembered for the last :data:`KEPT` scenes, keyed by the exact coordinates and radius."""
    h = hashlib.blake2b(np.asarray([*bounds, radius], dtype="<f8").tobytes(), digest_size=20)
    for o in obstacles:
        a = np.ascontiguousarray(o, dtype="<f8") + 0.0
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    key = h.digest()
    with _kept_lock:
        parts = _kept.get(key)
        if parts is not None:
            _kept.move_to_end(key)
            return parts
    parts = _free_space(bounds, obstacles, radius)
    with _kept_lock:
        _kept[key] = parts
        while len(_kept) > KEPT:
            _kept.popitem(last=False)
    return parts


def _free_space(bounds: Sequence[float], obstacles: Sequence[NDArray[np.float64]],
                radius: float) -> list[shapely.Polygon]:
    x0, y0, x1, y1 = (float(v) for v in bounds)
    if x1 - x0 <= 2 * radius or y1 - y0 <= 2 * radius:
        return []
    room = shapely.box(x0 + radius, y0 + radius, x1 - radius, y1 - radius)
    if len(obstacles):
        grown = shapely.union_all([shapely.Polygon(o) for o in obstacles])
        room = room.difference(grown.buffer(radius * (1 - _SHRINK), QUAD_SEGS))
    parts = [g for g in getattr(room, "geoms", [room]) if isinstance(g, shapely.Polygon)]
    return _merge_touching(parts)


def _merge_touching(parts: list[shapely.Polygon]) -> list[shapely.Polygon]:
    """Parts that share a boundary point as one region (the overlay may split a region where it
    narrows to a point): a union-find over the pairs the STR-tree finds intersecting."""
    if len(parts) < 2:
        return parts
    root = list(range(len(parts)))

    def find(i: int) -> int:
        while root[i] != i:
            root[i] = root[root[i]]
            i = root[i]
        return i

    left, right = shapely.STRtree(parts).query(parts, predicate="intersects")
    for i, j in zip(left.tolist(), right.tolist(), strict=True):
        root[find(i)] = find(j)
    groups: dict[int, list[shapely.Polygon]] = {}
    for i, p in enumerate(parts):
        groups.setdefault(find(i), []).append(p)
    return [g[0] if len(g) == 1 else shapely.MultiPolygon(g) for g in groups.values()]


def reachability(bounds: Sequence[float], obstacles: Sequence[NDArray[np.float64]],
                 footprint: NDArray[np.float64], start: ArrayLike,
                 goal: ArrayLike) -> Reachability:
    """Whether the free space of the footprint's inscribed disc joins ``start``'s and ``goal``'s
    poses (metres, radians); see the module's docstring for what ``closed`` proves.

    >>> walls = [np.array([[4.0, 0], [4.2, 0], [4.2, 10], [4.0, 10]])]
    >>> square = np.array([[0.3, 0.3], [-0.3, 0.3], [-0.3, -0.3], [0.3, -0.3]])
    >>> reachability([0, 0, 10, 10], walls, square, (1, 1, 0), (8, 8, 0)).closed
    True
    """
    disc = inscribed_disc(footprint)
    parts = free_space(bounds, obstacles, disc.radius) if disc.radius > 0 else []
    a, b = shapely.Point(disc.at(start)), shapely.Point(disc.at(goal))
    holds_a = [p for p in parts if p.covers(a)]
    holds_b = [p for p in parts if p.covers(b)]
    if not (holds_a and holds_b) or holds_a[0] is holds_b[0]:
        return Reachability(False, disc, len(parts))  # one region, or a pose not free
    which, area = min(("goal", holds_b[0].area), ("start", holds_a[0].area), key=lambda w: w[1])
    return Reachability(True, disc, len(parts), which, float(area))
