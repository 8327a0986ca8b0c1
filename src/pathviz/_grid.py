"""Compiled clearance grids: signed distances from cell centres to polygon obstacles.

One pass over the obstacles: for each, the cells within ``reach`` of its boundary get the
polygon's signed distance (negative inside), the cells of its bounding box farther in get
``-inf``, and the minimum over the obstacles is kept. Outside every obstacle that minimum is the
exact distance to the union (up to ``reach``); inside overlapping obstacles it is an upper bound
of the union's signed distance (the depth into one obstacle, not into the union), which keeps
both grids conservative. Cells out of reach of every obstacle keep ``inf``.

Compiled by numba on first use and cached on disk, like :mod:`pathviz._collide`.
"""

from __future__ import annotations

import math

import numpy as np

from pathviz.steering._jit import jit

__all__ = ["signed_distances", "bucket_lists"]


@jit
def _seg_d2(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    """Squared distance from p to the segment ab."""
    ex, ey = bx - ax, by - ay
    wx, wy = px - ax, py - ay
    ee = ex * ex + ey * ey
    t = 0.0
    if ee > 0.0:
        t = min(max((wx * ex + wy * ey) / ee, 0.0), 1.0)
    dx, dy = wx - t * ex, wy - t * ey
    return dx * dx + dy * dy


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
        best = min(best, _seg_d2(px, py, ax, ay, bx, by))
        if (ay > py) != (by > py):  # crossing of the horizontal ray to the right of p
            xc = ax + (py - ay) * (bx - ax) / (by - ay)
            if xc > px:
                inside = not inside
    d = math.sqrt(best)
    return -d if inside else d


@jit
def _lo(v: float, origin: float, cell: float) -> int:
    """The first cell whose centre is at or after ``v`` (or one before)."""
    return int(math.floor((v - origin) / cell - 0.5))


@jit
def _hi(v: float, origin: float, cell: float) -> int:
    return int(math.ceil((v - origin) / cell - 0.5))


@jit
def _edge_band(near, i0: int, j0: int, xmin: float, ymin: float, cell: float, band: float,
               ax: float, ay: float, bx: float, by: float) -> None:
    """Lower ``near`` (squared distances, window origin cell (i0, j0)) to the squared distance
    to the segment ab in every cell whose centre may lie within ``band`` of it.

    Column by column: a centre within ``band`` of the segment has its nearest point among the
    segment's points within ``band`` in x, so only the rows that part spans, grown by ``band``,
    are visited.
    """
    wi, wj = near.shape
    ex, ey = bx - ax, by - ay
    c0 = max(_lo(min(ax, bx) - band, xmin, cell), i0)
    c1 = min(_hi(max(ax, bx) + band, xmin, cell), i0 + wi - 1)
    for i in range(c0, c1 + 1):
        cx = xmin + (i + 0.5) * cell
        t0, t1 = 0.0, 1.0
        if ex != 0.0:
            ta, tb = (cx - band - ax) / ex, (cx + band - ax) / ex
            t0, t1 = max(min(ta, tb), 0.0), min(max(ta, tb), 1.0)
            if t0 > t1:
                continue
        ya, yb = ay + t0 * ey, ay + t1 * ey
        r0 = max(_lo(min(ya, yb) - band, ymin, cell), j0)
        r1 = min(_hi(max(ya, yb) + band, ymin, cell), j0 + wj - 1)
        for j in range(r0, r1 + 1):
            d2 = _seg_d2(cx, ymin + (j + 0.5) * cell, ax, ay, bx, by)
            if d2 < near[i - i0, j - j0]:
                near[i - i0, j - j0] = d2


_DIRECT = 4
"""The bands' pass over a bounding box costs about this many edges' distances per cell."""


@jit
def _band_cells(vx, vy, s: int, n: int, band: float, cell: float) -> float:
    """About how many cells the bands of polygon ``v[s:s + n]``'s edges visit."""
    total = 0.0
    for q in range(n):
        a, b = s + q, s + (q + 1 if q + 1 < n else 0)
        dx, dy = abs(vx[b] - vx[a]), abs(vy[b] - vy[a])
        total += ((dx + 2 * band) / cell + 1) * ((min(dx, dy) + 2 * band) / cell + 1)
    return total


@jit
def signed_distances(xmin: float, ymin: float, cell: float, nx: int, ny: int, reach: float,
                     vx, vy, ostart, obox):
    """(nx, ny) signed distances of the cell centres ``xmin + (i + 0.5) cell`` (and likewise in
    y) to the obstacles ``v[ostart[k]:ostart[k + 1]]`` (negative inside), exact where they are
    within ``reach`` of an obstacle's boundary; farther, ``inf`` outside and ``-inf`` inside.

    A small polygon's cells get its signed distance edge by edge (:func:`_signed`). For a large
    one, each edge lowers the squared distances of the cells in a band of width
    ``reach`` about it (:func:`_edge_band`), and each row of cell centres is split into inside
    and outside by where the obstacle's edges cross it (the even-odd rule, crossings sorted).
    The work is the cells near the boundary plus one pass over the obstacle's bounding box, not
    every cell of the box times every edge. Away from a polygon's boundary by more than rounding
    the sign is exact; nearer, it may be either, and the distance (about zero there) says so.
    """
    out = np.full((nx, ny), np.inf)
    band = reach * (1.0 + 1e-9) + 1e-12  # every centre within reach is visited, despite rounding
    for k in range(obox.shape[0]):
        i0 = max(_lo(obox[k, 0] - band, xmin, cell), 0)
        i1 = min(_hi(obox[k, 2] + band, xmin, cell), nx - 1)
        j0 = max(_lo(obox[k, 1] - band, ymin, cell), 0)
        j1 = min(_hi(obox[k, 3] + band, ymin, cell), ny - 1)
        if i1 < i0 or j1 < j0:
            continue
        s, e = ostart[k], ostart[k + 1]
        n = e - s
        cells = (i1 - i0 + 1) * (j1 - j0 + 1)
        if cells * n <= _DIRECT * cells + _band_cells(vx, vy, s, n, band, cell):
            # a small polygon: every edge for every cell of the box costs less than the bands
            for i in range(i0, i1 + 1):
                cx = xmin + (i + 0.5) * cell
                for j in range(j0, j1 + 1):
                    sd = _signed(cx, ymin + (j + 0.5) * cell, vx, vy, s, e)
                    if sd < out[i, j]:
                        out[i, j] = sd
            continue
        near = np.full((i1 - i0 + 1, j1 - j0 + 1), np.inf)
        for q in range(n):
            a, b = s + q, s + (q + 1 if q + 1 < n else 0)
            _edge_band(near, i0, j0, xmin, ymin, cell, band, vx[a], vy[a], vx[b], vy[b])
        limit = band * band
        xs = np.empty(n)
        for j in range(j0, j1 + 1):
            cy = ymin + (j + 0.5) * cell
            m = 0
            for q in range(n):  # crossings of the horizontal line through the row's centres
                a, b = s + q, s + (q + 1 if q + 1 < n else 0)
                ay, by = vy[a], vy[b]
                if (ay > cy) != (by > cy):
                    xs[m] = vx[a] + (cy - ay) * (vx[b] - vx[a]) / (by - ay)
                    m += 1
            order = np.sort(xs[:m])
            p = 0  # crossings at or left of the centre; inside when an odd number lie right of it
            for i in range(i0, i1 + 1):
                cx = xmin + (i + 0.5) * cell
                while p < m and order[p] <= cx:
                    p += 1
                d2 = near[i - i0, j - j0]
                d = math.sqrt(d2) if d2 <= limit else np.inf
                sd = -d if (m - p) % 2 == 1 else d
                if sd < out[i, j]:
                    out[i, j] = sd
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
