"""The generalized Voronoi diagram of the free space, approximated from boundary samples.

What it is. The free space ``F`` is the bounds rectangle minus the obstacles. Its *sites* are the
sides of its boundary: every side of every obstacle and the four sides of the bounds. The
diagram is the set of points of ``F`` with two nearest sites (equidistant from them), so the
points farthest from the obstacles around them (Choset et al. 2005, 5.4; LaValle 2006, 6.2.3);
exactly, its arcs are straight lines and parabolas.

The stated approximation. Every side is sampled at spacing at most ``h`` (its ends included),
and the Voronoi diagram of the samples (the dual of their Delaunay triangulation: GEOS's
triangles, each checked to have no sample inside its circumcircle, with the circumcentres
computed here) is kept only on ridges between samples of *different* sides
(a sample at a corner belongs to both its sides). Each kept ridge is a straight segment whose
points have two nearest samples ``a`` and ``b`` at a common distance ``d`` and no sample nearer.
A point's true distance ``D`` to the boundary is at most ``d`` (samples lie on it), and its
nearest boundary point is either a corner (a sample: ``D = d``) or the foot of a perpendicular
to a side, with a sample within ``h / 2`` along the side, so ``d^2 <= D^2 + h^2 / 4``. Hence the
two sides of ``a`` and ``b`` are both within ``[D, d]`` of the point, no site is nearer than
``D``, and the point is equidistant from its two nearest sites within

    eps(d) = d - sqrt(d^2 - h^2 / 4)   (at most h / 2, and h^2 / (8 D) for D >= h / 2),

which :meth:`Diagram.error_bound` returns and the tests check at every vertex.

Pruning. A ridge is also kept only if its two samples are more than ``h`` apart. Samples of one
convex obstacle that are both within ``d`` of a point outside it lie in a cap of the disc of
radius ``d`` whose chord is at most ``2 sqrt(d^2 - D^2) <= h`` long, so at most ``h`` apart:
when the obstacles are convex and apart, every point kept has its two nearest samples on
different obstacles (or sides of the bounds). What goes is the sampling's whiskers at acute
corners, and pieces where two obstacles come within ``h`` (too narrow for the disc anyway when
``h <= 2 r``, as the default ``h = r / 2``).

Clearance. A disc of radius ``r`` centred on the diagram is free where ``D > r``; the kept ridges
are cut where ``d`` falls to ``r_plus = sqrt(r^2 + h^2 / 4)`` (which gives ``D >= r``): the
diagram returned is the part on which the disc fits, so every point of every edge is free for
it, along the whole edge, not only at its ends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

__all__ = ["Diagram", "diagram", "free_space", "sample_boundary", "auto_spacing", "MAX_SAMPLES",
           "AUTO_SAMPLES"]

AUTO_SAMPLES = 4_000
MAX_SAMPLES = 10_000  # GEOS triangulates points along long sides in ~quadratic time (3 s here)


@dataclass(frozen=True, slots=True)
class Diagram:
    """The diagram as a graph of straight pieces: ``points`` (V, 2) metres, ``edges`` (E, 2)
    vertex pairs, ``clearance`` (V,) each vertex's distance to its nearest samples (an upper
    bound of its true clearance, at most ``error_bound`` above it), ``spacing`` ``h``."""

    points: NDArray[np.float64]
    edges: NDArray[np.int64]
    clearance: NDArray[np.float64]
    spacing: float
    samples: int

    def error_bound(self, d: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """The most a point at sample distance ``d`` is off equidistance from its two nearest
        sites (metres), and the most its true clearance falls below ``d``."""
        d = np.asarray(d, dtype=np.float64)
        return d - np.sqrt(np.maximum(d * d - self.spacing**2 / 4, 0.0))


def free_space(bounds: NDArray[np.float64] | list[float],
               obstacles: list[NDArray[np.float64]]) -> shapely.Geometry:
    """The bounds rectangle minus the obstacles (a Polygon or MultiPolygon).

    Obstacles apart from each other and inside the bounds are simply its holes; others are
    merged and cut out (GEOS's overlay, slower)."""
    box = shapely.box(*np.asarray(bounds, dtype=np.float64))
    if not obstacles:
        return box
    polys = shapely.polygons(shapely.linearrings(
        np.concatenate(obstacles),
        indices=np.repeat(np.arange(len(obstacles)), [len(o) for o in obstacles])))
    pairs = shapely.STRtree(polys).query(polys, predicate="intersects")
    inside = shapely.contains_properly(box, polys).all()
    if inside and (pairs[0] == pairs[1]).all() and shapely.is_valid(polys).all():
        return shapely.Polygon(box.exterior, [p.exterior for p in polys])
    return shapely.difference(box, shapely.union_all(polys))


def sample_boundary(free: shapely.Geometry, spacing: float, limit: int = MAX_SAMPLES
                    ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Points along every side of ``free``'s boundary at most ``spacing`` apart, each with the
    ids (2,) of the sides it lies on (a corner: both of its sides; else the side twice).

    Raises ValueError, before sampling, when there would be more than ``limit`` points."""
    rings = shapely.get_rings(shapely.get_parts(free))
    xy, ring = shapely.get_coordinates(rings, return_index=True)
    if len(xy) == 0:
        return np.zeros((0, 2)), np.zeros((0, 2), dtype=np.int64)
    last = np.r_[ring[1:] != ring[:-1], True]  # each ring's closing point repeats its first
    v, w = xy[~last], xy[1:][~last[:-1]]
    first = np.r_[True, ring[1:] != ring[:-1]][~last]  # each ring's first side
    start = np.maximum.accumulate(np.where(first, np.arange(len(v)), 0))
    end = np.r_[start[1:][first[1:]], len(v)]  # one past each ring's last side
    prev_side = np.arange(len(v)) - 1
    prev_side[first] = end[np.cumsum(first)[first] - 1] - 1
    n = np.maximum(np.ceil(np.hypot(*(w - v).T) / spacing).astype(np.int64), 1)
    if n.sum() > limit:
        raise ValueError(f"{int(n.sum())} boundary samples at spacing {spacing:g} m exceed "
                         f"{limit}: a larger spacing is needed")
    side = np.repeat(np.arange(len(v)), n)
    t = (np.arange(int(n.sum())) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
    pts = v[side] + t[:, None] * (w - v)[side]
    other = np.where(t == 0, prev_side[side], side)
    return pts, np.stack([side, other], axis=1)


def auto_spacing(free: shapely.Geometry, radius: float, samples: int = 0) -> float:
    """Half the disc's radius (then ``eps <= radius / 32``), or wider if the boundary would
    take more than ``samples`` (default :data:`AUTO_SAMPLES`) points.

    A side of length l takes ceil(l / h) <= l / h + 1 samples, so L / (samples - sides) keeps
    the total within ``samples`` for a boundary of length L with ``sides`` sides."""
    samples = samples or AUTO_SAMPLES
    sides = len(shapely.get_coordinates(shapely.get_rings(shapely.get_parts(free))))
    room = max(samples - sides, 1)
    return max(radius / 2, float(shapely.length(free)) / room)


def _triangles(points: NDArray[np.float64]) -> NDArray[np.int64]:
    """GEOS's Delaunay triangles of ``points`` as (T, 3) indices into them."""
    tri = shapely.delaunay_triangles(shapely.multipoints(points))
    corners = shapely.get_coordinates(tri).reshape(-1, 4, 2)[:, :3]
    keys = points[:, 0] + 1j * points[:, 1]
    order = np.argsort(keys)
    pos = np.searchsorted(keys[order], corners[..., 0] + 1j * corners[..., 1])
    idx = order[np.minimum(pos, len(order) - 1)]
    if not np.array_equal(points[idx], corners):
        raise RuntimeError("Delaunay corners do not match the samples")
    return idx


def _circumcentres(p: NDArray[np.float64], tri: NDArray[np.int64]) -> NDArray[np.float64]:
    a, b, c = p[tri[:, 0]], p[tri[:, 1]], p[tri[:, 2]]
    b, c = b - a, c - a
    d = 2 * (b[:, 0] * c[:, 1] - b[:, 1] * c[:, 0])
    bb, cc = (b * b).sum(1), (c * c).sum(1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ux = (c[:, 1] * bb - b[:, 1] * cc) / d
        uy = (b[:, 0] * cc - c[:, 0] * bb) / d
    return a + np.stack([ux, uy], axis=1)


def _locally_delaunay(p: NDArray[np.float64], tri: NDArray[np.int64], pair: NDArray[np.int64],
                      tris: NDArray[np.int64]) -> NDArray[np.bool_]:
    """For each edge ``pair`` between triangles ``tris``: whether the far corner of the second
    lies outside the first's circumcircle (all true: the triangulation is Delaunay)."""
    a, b = p[pair[:, 0]], p[pair[:, 1]]
    c = p[tri[tris[:, 0]].sum(1) - pair.sum(1)]
    d = p[tri[tris[:, 1]].sum(1) - pair.sum(1)]
    u, v, w = a - d, b - d, c - d
    lift = [(q * q).sum(1) for q in (u, v, w)]
    det = (u[:, 0] * (v[:, 1] * lift[2] - lift[1] * w[:, 1])
           - u[:, 1] * (v[:, 0] * lift[2] - lift[1] * w[:, 0])
           + lift[0] * (v[:, 0] * w[:, 1] - v[:, 1] * w[:, 0]))
    ab, ac = b - a, c - a
    turn = np.sign(ab[:, 0] * ac[:, 1] - ab[:, 1] * ac[:, 0])
    scale = np.max([lift[0], lift[1], lift[2]], axis=0) ** 2
    return det * turn <= 1e-9 * scale


def _empty(p: NDArray[np.float64], tri: NDArray[np.int64],
           centre: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Whether each triangle's circumcircle holds no sample nearer its centre than its corners
    (GEOS's triangulation of near-degenerate samples is not always Delaunay: a ridge is kept
    only between two triangles that are, so it is a true edge of the samples' diagram)."""
    radius = np.hypot(*(centre - p[tri[:, 0]]).T)
    ok = np.isfinite(radius)
    near = np.full(len(tri), -np.inf)
    _, near[ok] = shapely.STRtree(shapely.points(p)).query_nearest(
        shapely.points(centre[ok]), return_distance=True, all_matches=False)
    return ok & (near >= radius * (1 - 1e-9))


def _ridges(tri: NDArray[np.int64]) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Delaunay edges shared by two triangles: sample pairs (R, 2) and triangle pairs (R, 2)."""
    e = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    owner = np.tile(np.arange(len(tri)), 3)
    key = e[:, 0] * (int(tri.max()) + 1) + e[:, 1]
    order = np.argsort(key, kind="stable")
    k = key[order]
    pair = np.flatnonzero(k[1:] == k[:-1])
    return e[order[pair]], np.stack([owner[order[pair]], owner[order[pair + 1]]], axis=1)


def diagram(bounds: NDArray[np.float64] | list[float], obstacles: list[NDArray[np.float64]],
            radius: float, spacing: float, free: shapely.Geometry | None = None) -> Diagram:
    """The diagram of the free space, on which a disc of ``radius`` metres fits, from boundary
    samples at most ``spacing`` metres apart (see the module's text for the error bound).
    ``free``: :func:`free_space` of ``bounds`` and ``obstacles`` when the caller has it already.

    >>> d = diagram([0, 0, 10, 4], [], 0.5, 0.25)
    >>> bool(np.allclose(d.points[d.clearance > 1.9][:, 1], 2.0))  # the corridor's midline
    True
    """
    if free is None:
        free = free_space(bounds, obstacles)
    pts, lab = sample_boundary(free, spacing)
    b = np.asarray(bounds, dtype=np.float64)
    far = 4 * math.hypot(b[2] - b[0], b[3] - b[1])
    mid = (b[:2] + b[2:]) / 2
    frame = mid + far * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [0, -1.5], [0, 1.5],
                                  [-1.5, 0], [1.5, 0]])
    allp = np.concatenate([pts, frame])  # far points: every ridge inside the bounds is finite
    tri = _triangles(allp)
    centre = _circumcentres(allp, tri)
    pair, tris = _ridges(tri)
    real = (pair < len(pts)).all(axis=1)
    la, lb = lab[np.minimum(pair[:, 0], len(pts) - 1)], lab[np.minimum(pair[:, 1], len(pts) - 1)]
    apart = ((la[:, :, None] != lb[:, None, :]).all(axis=(1, 2))) & real
    if not _locally_delaunay(allp, tri, pair, tris).all():  # then check every circle
        apart &= _empty(allp, tri, centre)[tris].all(axis=1)
    # Samples more than h apart (see the module's text: no whiskers of one convex obstacle).
    apart &= ((allp[pair[:, 0]] - allp[pair[:, 1]]) ** 2).sum(1) > spacing**2
    pair, tris = pair[apart], tris[apart]
    return _clip(free, pts, pair, centre[tris[:, 0]], centre[tris[:, 1]], tris, radius, spacing,
                 len(pts))


def _clip(free: shapely.Geometry, pts: NDArray[np.float64], pair: NDArray[np.int64],
          c1: NDArray[np.float64], c2: NDArray[np.float64], tris: NDArray[np.int64],
          radius: float, spacing: float, n_samples: int) -> Diagram:
    """Cut each ridge ``c1``-``c2`` to where its sample distance is at least ``r_plus`` and
    keep the pieces inside ``free``; vertices are triangles (shared) or cut points (new)."""
    r_plus = math.sqrt(radius**2 + spacing**2 / 4) * (1 + 1e-9)
    s = pts[pair[:, 0]]
    u = c2 - c1
    # |c1 + t u - s|^2 = r_plus^2: a t^2 + 2 b t + c = 0
    qa = (u * u).sum(1)
    qb = (u * (c1 - s)).sum(1)
    qc = ((c1 - s) ** 2).sum(1) - r_plus**2
    disc = qb * qb - qa * qc
    root = np.sqrt(np.maximum(disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        t0 = np.where(qa > 0, (-qb - root) / qa, 0.0)
        t1 = np.where(qa > 0, (-qb + root) / qa, 0.0)
    whole = (disc <= 0) | (t0 >= 1) | (t1 <= 0)  # never closer than r_plus on [0, 1]
    full, low, high = whole & (qc >= 0), ~whole & (t0 > 0), ~whole & (t1 < 1)
    idx = np.concatenate([np.flatnonzero(full), np.flatnonzero(low), np.flatnonzero(high)])
    ta = np.concatenate([np.zeros(int(full.sum()) + int(low.sum())), t1[high]])
    tb = np.concatenate([np.ones(int(full.sum())), t0[low], np.ones(int(high.sum()))])
    if len(idx) == 0:
        return Diagram(np.zeros((0, 2)), np.zeros((0, 2), dtype=np.int64), np.zeros(0),
                       spacing, n_samples)
    pa = c1[idx] + ta[:, None] * u[idx]
    pb = c1[idx] + tb[:, None] * u[idx]
    mid = (pa + pb) / 2
    inside = shapely.contains_xy(free, mid[:, 0], mid[:, 1])
    idx, ta, tb, pa, pb = idx[inside], ta[inside], tb[inside], pa[inside], pb[inside]
    # Vertex keys: a triangle's circumcentre (t == 0 or 1) is shared; a cut point is new.
    ka = np.where(ta == 0, tris[idx, 0], -1 - 2 * np.arange(len(idx)))
    kb = np.where(tb == 1, tris[idx, 1], -2 - 2 * np.arange(len(idx)))
    keys, inv = np.unique(np.concatenate([ka, kb]), return_inverse=True)
    points = np.zeros((len(keys), 2))
    points[inv] = np.concatenate([pa, pb])
    edges = inv.reshape(2, -1).T
    edges = edges[edges[:, 0] != edges[:, 1]]
    owner = np.zeros(len(keys), dtype=np.int64)
    owner[inv] = np.concatenate([idx, idx])
    clearance = np.hypot(*(points - s[owner]).T)
    return Diagram(points, np.sort(edges, axis=1), clearance, spacing, n_samples)
