"""Compiled clearance grids: signed distances from cell centres to polygon obstacles.

One pass over the obstacles: for each, only the cells whose centres lie within ``reach`` of its
bounding box are visited, and each gets the polygon's signed distance (negative inside), the
minimum over the obstacles kept. Outside every obstacle that minimum is the exact distance to the
union; inside overlapping obstacles it is an upper bound of the union's signed distance (the depth
into one obstacle, not into the union), which keeps both grids conservative. Cells out of reach of
every obstacle keep ``inf``.

Compiled by numba on first use and cached on disk, like :mod:`pathviz._collide`.
"""

from __future__ import annotations

import math

import numpy as np

from pathviz.steering._jit import jit

__all__ = ["signed_distances", "bucket_lists"]


@jit
def _signed(px: float, py: float, vx, vy, start: int, stop: int) -> float:
    """Signed distance from p to the polygon ``v[start:stop]`` (ring implicit), negative inside."""
    best = np.inf
    inside = False
    n = stop - start
    for k in range(n):
        i = start + k
        j = start + (k + 1 if k + 1 < n else 0)
        ax, ay, bx, by = vx[i], vy[i], vx[j], vy[j]
        ex, ey = bx - ax, by - ay
        wx, wy = px - ax, py - ay
        ee = ex * ex + ey * ey
        t = 0.0
        if ee > 0.0:
            t = min(max((wx * ex + wy * ey) / ee, 0.0), 1.0)
        dx, dy = wx - t * ex, wy - t * ey
        best = min(best, dx * dx + dy * dy)
        if (ay > py) != (by > py):  # crossing of the horizontal ray to the right of p
            xc = ax + (py - ay) * ex / ey
            if xc > px:
                inside = not inside
    d = math.sqrt(best)
    return -d if inside else d


@jit
def signed_distances(xmin: float, ymin: float, cell: float, nx: int, ny: int, reach: float,
                     vx, vy, ostart, obox):
    """(nx, ny) signed distances of the cell centres ``xmin + (i + 0.5) cell`` (and likewise in
    y) to the obstacles ``v[ostart[k]:ostart[k + 1]]``, for cells within ``reach`` of an
    obstacle's bounding box ``obox[k]``; ``inf`` elsewhere.

    Away from a polygon's boundary by more than rounding the sign is exact; nearer, it may be
    either, and the distance (about zero there) says so.
    """
    out = np.full((nx, ny), np.inf)
    for k in range(obox.shape[0]):
        i0 = max(int(math.floor((obox[k, 0] - reach - xmin) / cell - 0.5)), 0)
        i1 = min(int(math.ceil((obox[k, 2] + reach - xmin) / cell - 0.5)), nx - 1)
        j0 = max(int(math.floor((obox[k, 1] - reach - ymin) / cell - 0.5)), 0)
        j1 = min(int(math.ceil((obox[k, 3] + reach - ymin) / cell - 0.5)), ny - 1)
        for i in range(i0, i1 + 1):
            cx = xmin + (i + 0.5) * cell
            for j in range(j0, j1 + 1):
                cy = ymin + (j + 0.5) * cell
                s = _signed(cx, cy, vx, vy, ostart[k], ostart[k + 1])
                if s < out[i, j]:
                    out[i, j] = s
    return out


@jit
def _span(lo: float, hi: float, origin: float, size: float, count: int) -> tuple[int, int]:
    """Buckets ``[first, last]`` of a coarse grid that the interval [lo, hi] may reach, one more
    each side, clipped to the grid."""
    first = min(max(int(math.floor((lo - origin) / size)) - 1, 0), count - 1)
    last = min(max(int(math.floor((hi - origin) / size)) + 1, 0), count - 1)
    return first, last


@jit
def bucket_lists(obox, pad: float, xmin: float, ymin: float, size: float, nbx: int, nby: int):
    """Obstacles per bucket of a coarse grid (``bucket b = i * nby + j``): obstacle ``k`` is
    listed in every bucket of its bounding box grown by ``pad`` (plus one bucket each side).

    Returns ``(bptr, bobs)``: bucket ``b`` lists ``bobs[bptr[b]:bptr[b + 1]]``, ascending.
    """
    nb = nbx * nby
    bptr = np.zeros(nb + 1, dtype=np.int64)
    for k in range(obox.shape[0]):  # count, then fill in obstacle order (a counting sort)
        i0, i1 = _span(obox[k, 0] - pad, obox[k, 2] + pad, xmin, size, nbx)
        j0, j1 = _span(obox[k, 1] - pad, obox[k, 3] + pad, ymin, size, nby)
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                bptr[i * nby + j + 1] += 1
    for b in range(nb):
        bptr[b + 1] += bptr[b]
    fill = bptr[:-1].copy()
    bobs = np.empty(bptr[nb], dtype=np.int64)
    for k in range(obox.shape[0]):
        i0, i1 = _span(obox[k, 0] - pad, obox[k, 2] + pad, xmin, size, nbx)
        j0, j1 = _span(obox[k, 1] - pad, obox[k, 3] + pad, ymin, size, nby)
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                b = i * nby + j
                bobs[fill[b]] = k
                fill[b] += 1
    return bptr, bobs
