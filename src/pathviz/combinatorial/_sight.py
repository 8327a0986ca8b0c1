"""Compiled line-of-sight tests for the visibility graph (numba, cached on disk).

Points ``0 .. V-1`` are the vertices of the free space's boundary rings, the free space on the
left of each ring; ``prv`` and ``nxt`` give each one's neighbours on its ring (-1 for a point
that is on no ring: the start and the goal). A segment between two points is *free* when it
stays in the closed free space: it crosses no boundary edge at an interior point of both, and
wherever it passes through a boundary vertex (its ends included) it leaves that vertex into the
vertex's free wedge. Touching the boundary, or running along an edge, is free. Only the edges
listed in the grid cells a segment passes are tested.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from pathviz.steering._jit import jit

__all__ = ["free_pairs"]


@jit
def _cross(ax: float, ay: float, bx: float, by: float) -> float:
    return ax * by - ay * bx


@jit
def _in_wedge(px, py, prv, nxt, w, dx, dy):  # type: ignore[no-untyped-def]
    """Whether the direction (dx, dy) from vertex ``w`` enters its closed free wedge."""
    ax, ay = px[nxt[w]] - px[w], py[nxt[w]] - py[w]
    bx, by = px[prv[w]] - px[w], py[prv[w]] - py[w]
    turn = _cross(-bx, -by, ax, ay)
    left = _cross(ax, ay, dx, dy) >= 0.0
    right = _cross(dx, dy, bx, by) >= 0.0
    if turn > 0.0:
        return left and right
    if turn < 0.0:
        return left or right
    return left


@jit
def _tangent(px, py, prv, nxt, w, dx, dy):  # type: ignore[no-untyped-def]
    """Whether the line through ``w`` in direction (dx, dy) has both of ``w``'s ring neighbours
    on one side (or on it): a shortest path can bend at ``w`` only along such a line."""
    s1 = _cross(dx, dy, px[prv[w]] - px[w], py[prv[w]] - py[w])
    s2 = _cross(dx, dy, px[nxt[w]] - px[w], py[nxt[w]] - py[w])
    return s1 * s2 >= 0.0


@jit
def _edge_blocks(px, py, prv, nxt, w, a, b):  # type: ignore[no-untyped-def]
    """Whether the ring edge from ``w`` (or a pass through ``w``) blocks the segment a-b."""
    ax, ay, bx, by = px[a], py[a], px[b], py[b]
    dx, dy = bx - ax, by - ay
    n = nxt[w]
    wx, wy, nx_, ny_ = px[w], py[w], px[n], py[n]
    o1 = _cross(dx, dy, wx - ax, wy - ay)
    o2 = _cross(dx, dy, nx_ - ax, ny_ - ay)
    if o1 * o2 < 0.0:
        ex, ey = nx_ - wx, ny_ - wy
        if _cross(ex, ey, ax - wx, ay - wy) * _cross(ex, ey, bx - wx, by - wy) < 0.0:
            return True  # a proper crossing
    if o1 == 0.0 and w != a and w != b:
        t = (wx - ax) * dx + (wy - ay) * dy
        if 0.0 < t < dx * dx + dy * dy:  # through the vertex w: both ways must be free
            return not (_in_wedge(px, py, prv, nxt, w, dx, dy)
                        and _in_wedge(px, py, prv, nxt, w, -dx, -dy))
    return False


@jit
def _buckets(px, py, nxt, nring, x0, y0, h, gx, gy):  # type: ignore[no-untyped-def]
    """CSR lists of the ring edges whose bounding box (padded a hair) meets each grid cell."""
    pad = h * 1e-9
    count = np.zeros(gx * gy + 1, dtype=np.int64)
    lo = np.empty((nring, 4), dtype=np.int64)
    for w in range(nring):
        n = nxt[w]
        i0 = min(max(int((min(px[w], px[n]) - pad - x0) / h), 0), gx - 1)
        i1 = min(max(int((max(px[w], px[n]) + pad - x0) / h), 0), gx - 1)
        j0 = min(max(int((min(py[w], py[n]) - pad - y0) / h), 0), gy - 1)
        j1 = min(max(int((max(py[w], py[n]) + pad - y0) / h), 0), gy - 1)
        lo[w, 0], lo[w, 1], lo[w, 2], lo[w, 3] = i0, i1, j0, j1
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                count[i * gy + j + 1] += 1
    ptr = np.cumsum(count)
    fill = ptr[:-1].copy()
    items = np.empty(ptr[-1], dtype=np.int64)
    for w in range(nring):
        for i in range(lo[w, 0], lo[w, 1] + 1):
            for j in range(lo[w, 2], lo[w, 3] + 1):
                items[fill[i * gy + j]] = w
                fill[i * gy + j] += 1
    return ptr, items


@jit
def _blocked(px, py, prv, nxt, a, b, x0, y0, h, gx, gy, ptr, items, seen, stamp
             ):  # type: ignore[no-untyped-def]
    """Walk the grid cells the segment a-b passes (Amanatides and Woo 1987), testing the edges
    listed in each once."""
    ax, ay = px[a], py[a]
    dx, dy = px[b] - ax, py[b] - ay
    i = min(max(int((ax - x0) / h), 0), gx - 1)
    j = min(max(int((ay - y0) / h), 0), gy - 1)
    si = 1 if dx > 0 else -1
    sj = 1 if dy > 0 else -1
    inf = np.inf
    tx = ((i + (1 if dx > 0 else 0)) * h + x0 - ax) / dx if dx != 0.0 else inf
    ty = ((j + (1 if dy > 0 else 0)) * h + y0 - ay) / dy if dy != 0.0 else inf
    ddx = h / abs(dx) if dx != 0.0 else inf
    ddy = h / abs(dy) if dy != 0.0 else inf
    for _ in range(gx + gy + 2):
        c = i * gy + j
        for k in range(ptr[c], ptr[c + 1]):
            w = items[k]
            if seen[w] != stamp:
                seen[w] = stamp
                if _edge_blocks(px, py, prv, nxt, w, a, b):
                    return True
        if tx > 1.0 and ty > 1.0:
            break
        if tx < ty:
            i += si
            tx += ddx
        else:
            j += sj
            ty += ddy
        if i < 0 or j < 0 or i >= gx or j >= gy:
            break
    return False


@jit
def _grid(px, py, nxt, nring):  # type: ignore[no-untyped-def]
    x0, y0 = px.min(), py.min()
    ext = max(px.max() - x0, py.max() - y0, 1e-9)
    g = max(1, min(256, int(np.sqrt(max(nring, 1)) * 1.5)))
    h = ext / g * (1 + 1e-9)
    ptr, items = _buckets(px, py, nxt, nring, x0, y0, h, g, g)
    return x0, y0, h, g, ptr, items


@jit
def _free_pairs(px, py, prv, nxt, cand, i0, i1, x0, y0, h, g, ptr, items, seen
                ):  # type: ignore[no-untyped-def]
    """The free tangent pairs (cand[i], cand[j]), i0 <= i < i1, i < j."""
    out_a, out_b = [0], [0]
    out_a.pop()
    out_b.pop()
    m = len(cand)
    for i in range(i0, i1):
        a = cand[i]
        for j in range(i + 1, m):
            b = cand[j]
            dx, dy = px[b] - px[a], py[b] - py[a]
            if dx == 0.0 and dy == 0.0:
                continue
            if prv[a] >= 0 and not (_tangent(px, py, prv, nxt, a, dx, dy)
                                    and _in_wedge(px, py, prv, nxt, a, dx, dy)):
                continue
            if prv[b] >= 0 and not (_tangent(px, py, prv, nxt, b, -dx, -dy)
                                    and _in_wedge(px, py, prv, nxt, b, -dx, -dy)):
                continue
            if not _blocked(px, py, prv, nxt, a, b, x0, y0, h, g, g, ptr, items, seen,
                            i * m + j):
                out_a.append(a)
                out_b.append(b)
    return np.array(out_a, dtype=np.int64), np.array(out_b, dtype=np.int64)


_CHUNK = 2_000_000  # candidate pairs between two looks at ``stop``


def free_pairs(px: NDArray[np.float64], py: NDArray[np.float64], prv: NDArray[np.int64],
               nxt: NDArray[np.int64], nring: int, cand: NDArray[np.int64],
               stop: Callable[[], bool] = lambda: False
               ) -> tuple[NDArray[np.int64], NDArray[np.int64]] | None:
    """The pairs of ``cand`` (point indices) joined by a free segment that is tangent to the
    boundary at each end that is a ring vertex: the edges of the reduced visibility graph.

    The pairs are tested a few million at a time; None when ``stop()`` turns true between."""
    x0, y0, h, g, ptr, items = _grid(px, py, nxt, nring)
    seen = np.full(max(nring, 1), -1, dtype=np.int64)
    m = len(cand)
    rows = max(1, _CHUNK // max(m, 1))
    got_a, got_b = [], []
    for i0 in range(0, m, rows):
        if stop():
            return None
        a, b = _free_pairs(px, py, prv, nxt, cand, i0, min(m, i0 + rows), x0, y0, h, g, ptr,
                           items, seen)
        got_a.append(a)
        got_b.append(b)
    if not got_a:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    return np.concatenate(got_a), np.concatenate(got_b)
