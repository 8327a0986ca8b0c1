"""The vertical (trapezoidal) decomposition of a polygonal free space, and its adjacency graph.

Exact cell decomposition (LaValle 2006, 6.2.2; de Berg et al. 2008, ch. 6): a vertical line
through every vertex of the free space's boundary, extended up and down only until it meets
that boundary, cuts the free space into trapezoids (some degenerate into triangles). Each cell
lies between one boundary edge below and one above, from one vertical cut to the next.

Built by a sweep over the vertices' x coordinates: between two consecutive ones (a *slab*) no
vertex lies, so the edges crossing the slab are ordered by height and the free intervals are
between the 1st and 2nd, 3rd and 4th, ... of them (a vertical line crosses the boundary into
and out of the free space in turn). A cell is a run of consecutive slabs with the same edge below
and above: nothing can lie between two edges that continue across a cut unless it shows in the
slab on one side. The whole sweep is a few numpy sorts.

Two cells are adjacent where one ends at the cut at ``x`` and the other begins there, their
sides overlapping in a segment of positive length: the graph joins each cell's centroid to the
midpoint of every such shared side (a cell is convex, so each edge of the graph is inside one).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.combinatorial.free_space import TooLarge, rings
from pathviz.combinatorial.graph_search import Graph

__all__ = ["Decomposition", "decompose", "MAX_CROSSINGS"]

_TOL = 1e-12
MAX_CROSSINGS = 4_000_000  # (edge, slab) pairs of a sweep: some 200 MB of arrays at most


@dataclass(frozen=True, slots=True)
class Decomposition:
    """Cells ``k``: between ``x0[k]`` and ``x1[k]``, above the line from ``(x0, yb0)`` to
    ``(x1, yb1)`` and below the one from ``(x0, yt0)`` to ``(x1, yt1)`` (metres).
    ``sides[j] = (left cell, right cell, x, y_low, y_high)`` is a shared vertical side."""

    x0: NDArray[np.float64]
    x1: NDArray[np.float64]
    yb0: NDArray[np.float64]
    yb1: NDArray[np.float64]
    yt0: NDArray[np.float64]
    yt1: NDArray[np.float64]
    sides: list[tuple[int, int, float, float, float]]

    def __len__(self) -> int:
        return len(self.x0)

    def polygon(self, k: int) -> list[tuple[float, float]]:
        """Cell ``k``'s corners, counter-clockwise, a corner shared by two sides given once."""
        pts = [(self.x0[k], self.yb0[k]), (self.x1[k], self.yb1[k]),
               (self.x1[k], self.yt1[k]), (self.x0[k], self.yt0[k])]
        out: list[tuple[float, float]] = []
        for x, y in pts:
            p = (float(x), float(y))
            if not out or abs(out[-1][1] - p[1]) > _TOL or out[-1][0] != p[0]:
                out.append(p)
        if len(out) > 3 and out[0][0] == out[-1][0] and abs(out[0][1] - out[-1][1]) <= _TOL:
            out.pop()
        return out

    def areas(self) -> NDArray[np.float64]:
        return (self.x1 - self.x0) * ((self.yt0 - self.yb0) + (self.yt1 - self.yb1)) / 2

    def centroids(self) -> NDArray[np.float64]:
        """(K, 2) centroids: the trapezoid as two triangles, weighted by their areas."""
        a = np.stack([self.x0, self.yb0], 1)
        b, c = np.stack([self.x1, self.yb1], 1), np.stack([self.x1, self.yt1], 1)
        d = np.stack([self.x0, self.yt0], 1)
        w1 = np.abs(_cross(b - a, c - a))[:, None]
        w2 = np.abs(_cross(c - a, d - a))[:, None]
        tot = np.maximum(w1 + w2, 1e-300)
        return ((a + b + c) * w1 + (a + c + d) * w2) / (3 * tot)

    def locate(self, x: float, y: float) -> int | None:
        """A cell holding the point ``(x, y)`` (its boundary included), or None."""
        inside = (self.x0 <= x) & (x <= self.x1)
        t = np.where(inside, (x - self.x0) / np.where(inside, self.x1 - self.x0, 1.0), 0.0)
        lo = self.yb0 + t * (self.yb1 - self.yb0)
        hi = self.yt0 + t * (self.yt1 - self.yt0)
        hit = np.flatnonzero(inside & (lo - _TOL <= y) & (y <= hi + _TOL))
        return int(hit[0]) if len(hit) else None

    def graph(self) -> Graph:
        """Vertices 0..K-1 at the cells' centroids, then one at each shared side's midpoint,
        each joined to the centroids of its two cells."""
        g = Graph()
        for x, y in self.centroids():
            g.add_vertex(x, y)
        for left, right, x, lo, hi in self.sides:
            m = g.add_vertex(x, (lo + hi) / 2)
            g.add_edge(left, m)
            g.add_edge(m, right)
        return g


def _cross(u: NDArray[np.float64], v: NDArray[np.float64]) -> NDArray[np.float64]:
    return u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]  # type: ignore[no-any-return]


def decompose(free: shapely.Geometry, max_crossings: int = MAX_CROSSINGS) -> Decomposition:
    """The vertical decomposition of ``free`` (a polygon or multipolygon, holes allowed).

    Raises :class:`TooLarge` when the sweep would cross more than ``max_crossings`` edge and
    slab pairs (each edge counts once for every slab it spans)."""
    segs = [np.concatenate([r, np.roll(r, -1, axis=0)], axis=1) for r in rings(free)]
    e = np.concatenate(segs) if segs else np.zeros((0, 4))
    e = e[e[:, 0] != e[:, 2]]  # vertical edges cross no slab
    swap = e[:, 0] > e[:, 2]
    e[swap] = e[swap][:, [2, 3, 0, 1]]
    empty = np.zeros(0)
    if not len(e):
        return Decomposition(empty, empty, empty, empty, empty, empty, [])
    xs = np.unique(e[:, [0, 2]])
    first = np.searchsorted(xs, e[:, 0])
    last = np.searchsorted(xs, e[:, 2])  # the edge spans slabs first .. last - 1
    span = last - first
    if int(span.sum()) > max_crossings:
        raise TooLarge(f"the decomposition would cut {int(span.sum()):,} pieces of edges, more "
                       f"than the {max_crossings:,} it may (fewer or simpler obstacles)")
    edge = np.repeat(np.arange(len(e)), span)
    slab = first[edge] + np.arange(len(edge)) - np.repeat(np.cumsum(span) - span, span)
    ym = _y_at(e, edge, (xs[slab] + xs[slab + 1]) / 2)
    order = np.lexsort((ym, slab))
    slab, edge = slab[order], edge[order]
    rank = np.arange(len(slab)) - np.searchsorted(slab, slab)
    bottom, top, sl = edge[rank % 2 == 0], edge[rank % 2 == 1], slab[rank % 2 == 0]
    # Runs of consecutive slabs with the same (bottom, top) pair are one cell.
    key = bottom * len(e) + top
    by = np.lexsort((sl, key))
    key, sl, bottom, top = key[by], sl[by], bottom[by], top[by]
    new = np.ones(len(key), dtype=bool)
    new[1:] = (key[1:] != key[:-1]) | (sl[1:] != sl[:-1] + 1)
    starts = np.flatnonzero(new)
    ends = np.append(starts[1:], len(key)) - 1
    x0, x1 = xs[sl[starts]], xs[sl[ends] + 1]
    b, t = bottom[starts], top[starts]
    cells = (x0, x1, _y_at(e, b, x0), _y_at(e, b, x1), _y_at(e, t, x0), _y_at(e, t, x1))
    return Decomposition(*cells, _sides(*cells))


def _y_at(e: NDArray[np.float64], idx: NDArray[np.int64], x: NDArray[np.float64]
          ) -> NDArray[np.float64]:
    ax, ay, bx, by = e[idx, 0], e[idx, 1], e[idx, 2], e[idx, 3]
    t = (x - ax) / (bx - ax)
    return np.where(x == bx, by, ay + t * (by - ay))  # type: ignore[no-any-return]


def _sides(x0: NDArray[np.float64], x1: NDArray[np.float64], yb0: NDArray[np.float64],
           yb1: NDArray[np.float64], yt0: NDArray[np.float64], yt1: NDArray[np.float64]
           ) -> list[tuple[int, int, float, float, float]]:
    """Shared vertical sides: at each cut, the cells ending there against those beginning."""
    ending: dict[float, list[tuple[float, float, int]]] = {}
    for k in np.argsort(yb1, kind="stable").tolist():
        ending.setdefault(float(x1[k]), []).append((float(yb1[k]), float(yt1[k]), k))
    out = []
    for k in np.argsort(yb0, kind="stable").tolist():
        lefts = ending.get(float(x0[k]), ())
        lo, hi = float(yb0[k]), float(yt0[k])
        for llo, lhi, j in lefts:
            a, b = max(lo, llo), min(hi, lhi)
            if b - a > _TOL * max(1.0, abs(a)):
                out.append((j, k, float(x0[k]), a, b))
    return sorted(out)
