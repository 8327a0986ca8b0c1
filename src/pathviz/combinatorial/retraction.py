"""Joining a start or goal to the Voronoi diagram, and the roadmap graph that results.

The retraction (Choset et al. 2005, 5.4.2; O'Dunlaing and Yap 1985): from a free point ``p``,
move straight away from its nearest boundary point ``q``, up the clearance gradient. Along that
ray ``q`` stays the nearest boundary point until the ray meets the diagram, so the clearance
only grows on the way and the motion is free wherever ``p`` is. The ray's first crossing of a
diagram edge is the join (``"gradient"``). Because the diagram is an approximation, the straight
motion to the join is checked exactly (shapely's distance to the boundary, more than the disc's
radius); when that fails, the ray meets no edge, or ``p`` is on the diagram already (within the
samples' spacing: a point equidistant from two obstacles has no single direction away from
them), the join is the nearest diagram point that the disc reaches by a straight motion checked
the same way (``"visible"``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.combinatorial.graph_search import Graph
from pathviz.combinatorial.voronoi import Diagram

__all__ = ["Join", "retract", "roadmap", "disc_fits", "TRIES"]

TRIES = 64  # nearest diagram points tried for a visible join


@dataclass(frozen=True, slots=True)
class Join:
    point: NDArray[np.float64]  # on the diagram
    edge: int  # index into the diagram's edges
    method: str  # "gradient" or "visible"


def _free_motions(boundary: shapely.Geometry, p: NDArray[np.float64], to: NDArray[np.float64],
                  radius: float) -> NDArray[np.bool_]:
    lines = shapely.linestrings(np.stack([np.broadcast_to(p, to.shape), to], axis=1))
    return ~shapely.dwithin(lines, boundary, radius)


def disc_fits(free: shapely.Geometry, p: NDArray[np.float64], radius: float) -> bool:
    """Whether the disc of ``radius`` about ``p`` lies in ``free`` without touching its edge."""
    return bool(shapely.contains_xy(free, p[0], p[1])
                and not shapely.dwithin(shapely.points(p), free.boundary, radius))


def retract(free: shapely.Geometry, d: Diagram, p: NDArray[np.float64],
            radius: float) -> Join | None:
    """Where ``p`` joins the diagram ``d`` of ``free`` for a disc of ``radius``, or None."""
    if len(d.edges) == 0 or not shapely.contains_xy(free, p[0], p[1]):
        return None
    boundary = free.boundary
    shapely.prepare(boundary)
    a, b = d.points[d.edges[:, 0]], d.points[d.edges[:, 1]]
    e = b - a
    k = np.clip(((p - a) * e).sum(1) / np.maximum((e * e).sum(1), 1e-300), 0.0, 1.0)
    near = a + k[:, None] * e
    gap = np.hypot(*(near - p).T)
    if gap.min() > d.spacing:  # not on the diagram already (within the samples' spacing)
        join = _gradient(boundary, a, e, p, radius)
        if join is not None:
            return join
    order = np.argsort(gap, kind="stable")[:TRIES]
    ok = np.flatnonzero(_free_motions(boundary, p, near[order], radius))
    if len(ok) == 0:
        return None
    i = int(order[ok[0]])
    return Join(near[i], i, "visible")


def _gradient(boundary: shapely.Geometry, a: NDArray[np.float64], e: NDArray[np.float64],
              p: NDArray[np.float64], radius: float) -> Join | None:
    """The first diagram edge (from ``a`` along ``e``) that the ray from ``p`` away from its
    nearest boundary point crosses, if the motion there is free."""
    q = np.asarray(shapely.shortest_line(shapely.points(p), boundary).coords)[1]
    away = p - q
    if not np.hypot(*away) > 0:
        return None
    u = away / np.hypot(*away)
    den = u[0] * e[:, 1] - u[1] * e[:, 0]
    w = a - p
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / den  # along the ray
        k = (w[:, 0] * u[1] - w[:, 1] * u[0]) / den  # along the edge
    hit = np.flatnonzero((den != 0) & (t >= 0) & (k >= 0) & (k <= 1))
    if len(hit) == 0:
        return None
    i = int(hit[np.argmin(t[hit])])
    at = p + t[i] * u
    return Join(at, i, "gradient") if _free_motions(boundary, p, at[None, :], radius)[0] else None
def roadmap(d: Diagram, joins: list[tuple[NDArray[np.float64], Join]]) -> Graph:
    """The diagram as a :class:`Graph` (its vertices first, in order), then for each
    ``(point, join)`` the join splitting its edge and the point joined to it (two vertices
    each, in order: the join, then the point)."""
    g = Graph()
    for x, y in d.points:
        g.add_vertex(x, y)
    for a, b in d.edges:
        g.add_edge(int(a), int(b))
    for p, j in joins:
        at = g.add_vertex(*j.point)
        a, b = (int(v) for v in d.edges[j.edge])
        g.add_edge(at, a)
        g.add_edge(at, b)
        me = g.add_vertex(*p)
        g.add_edge(me, at)
    return g
