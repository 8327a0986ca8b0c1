"""The visibility graph of a polygonal free space: shortest paths among polygons.

Lozano-Pérez and Wesley 1979; LaValle 2006, 6.2.4; de Berg et al. 2008, ch. 15. The shortest
path from start to goal in the closure of a polygonal free space is a polyline that bends only
at the boundary's *reflex* vertices (where an obstacle's corner juts into the free space), and
each of its segments is *tangent* to the boundary at the vertices it joins (the two neighbours
of such a vertex lie on one side of the segment's line). So the graph whose vertices are the
start, the goal and those corners, and whose edges are the free tangent segments between them
(the reduced visibility graph), holds a shortest path: A* or Dijkstra on it finds it. Edges may
touch the boundary and run along it, never cross into an obstacle.

Built on the free space of :mod:`pathviz.combinatorial.free_space`, the robot's grown obstacles:
the paths hug the grown obstacles, so they keep exactly the robot's radius (and the small
outward margin of the polygonal offset) from the real ones. The candidate pairs are tested in a
compiled loop (:mod:`pathviz.combinatorial._sight`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.combinatorial._sight import free_pairs
from pathviz.combinatorial.free_space import rings
from pathviz.combinatorial.graph_search import Graph

__all__ = ["Visibility", "visibility_graph", "ring_points"]


@dataclass(frozen=True, slots=True)
class Visibility:
    """``graph``: vertex 0 is the start, 1 the goal, then the corners ``corners`` in order."""

    graph: Graph
    corners: NDArray[np.int64]  # indices into the ring points of each graph vertex from 2 on


def ring_points(free: shapely.Geometry) -> tuple[NDArray[np.float64], NDArray[np.int64],
                                                 NDArray[np.int64]]:
    """All ring vertices (V, 2) with each one's previous and next vertex on its ring."""
    rs = rings(free)
    pts = np.concatenate(rs) if rs else np.zeros((0, 2))
    prv, nxt, base = [], [], 0
    for r in rs:
        idx = np.arange(base, base + len(r))
        prv.append(np.roll(idx, 1))
        nxt.append(np.roll(idx, -1))
        base += len(r)
    cat = (lambda a: np.concatenate(a).astype(np.int64)) if rs else (
        lambda a: np.zeros(0, dtype=np.int64))
    return pts, cat(prv), cat(nxt)


def reflex(pts: NDArray[np.float64], prv: NDArray[np.int64], nxt: NDArray[np.int64]
           ) -> NDArray[np.int64]:
    """The ring vertices where the free space turns right: an obstacle's corner."""
    a, b = pts - pts[prv], pts[nxt] - pts
    return np.flatnonzero(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0] < 0).astype(np.int64)


def visibility_graph(free: shapely.Geometry, start: tuple[float, float],
                     goal: tuple[float, float], stop: Callable[[], bool] = lambda: False
                     ) -> Visibility | None:
    """The reduced visibility graph of ``free`` with ``start`` and ``goal`` (metres), both in
    ``free``'s closure; edge weights are the segments' lengths. None if ``stop()`` turned true
    while the candidate segments were tested (some thousand corners take seconds)."""
    pts, prv, nxt = ring_points(free)
    v = len(pts)
    corners = reflex(pts, prv, nxt)
    allp = np.vstack([pts, np.array([start, goal], dtype=np.float64)])
    prv2 = np.concatenate([prv, [-1, -1]]).astype(np.int64)
    nxt2 = np.concatenate([nxt, [-1, -1]]).astype(np.int64)
    cand = np.concatenate([[v, v + 1], corners]).astype(np.int64)
    pairs = free_pairs(np.ascontiguousarray(allp[:, 0]), np.ascontiguousarray(allp[:, 1]),
                       prv2, nxt2, v, cand, stop)
    if pairs is None:
        return None
    a, b = pairs
    g = Graph()
    for x, y in allp[cand]:
        g.add_vertex(x, y)
    where = np.full(v + 2, -1, dtype=np.int64)
    where[cand] = np.arange(len(cand))
    for i, j in zip(where[a].tolist(), where[b].tolist(), strict=True):
        g.add_edge(i, j)
    if tuple(start) == tuple(goal):
        g.add_edge(0, 1)  # one point: the path only turns there
    return Visibility(g, corners)
