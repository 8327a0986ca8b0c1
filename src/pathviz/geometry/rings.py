"""A compiled, exact test that a polygon is simple and has area: the fast path of its validation.

:func:`certainly_simple` answers True only when it is sure: every pair of non-adjacent edges is
disjoint and every pair of adjacent edges turns (their shared vertex is all they have in common),
each decided by the exact orientation tests of :mod:`pathviz._collide` (an orientation too close to
call counts as "not sure"), and the area is above ``min_area`` by more than its rounding error.
False means "not sure", never "not simple": the caller then asks shapely, which also gives the
reason. Compiled by numba on first use and cached on disk.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz._collide import orient, segments_intersect
from pathviz.steering._jit import jit

__all__ = ["certainly_simple", "certainly_simple_rings"]


@jit
def _simple(p, start: int, stop: int, min_area: float) -> bool:
    """``p[start:stop]`` (rows x, y) is certainly simple, with area above ``min_area``."""
    vx, vy = p[:, 0], p[:, 1]
    n = stop - start
    if n < 3:
        return False
    twice, mag = 0.0, 0.0
    for k in range(n):
        i = start + k
        j = start + (k + 1) % n
        h = start + (k + 2) % n
        twice += vx[i] * vy[j] - vx[j] * vy[i]
        mag += abs(vx[i] * vy[j]) + abs(vx[j] * vy[i])
        o = orient(vx[i], vy[i], vx[j], vy[j], vx[h], vy[h])
        if o == 0 or o == 2:  # a straight or folded corner, or a repeated vertex
            return False
    if abs(twice) * 0.5 <= min_area + 1e-12 * mag:
        return False
    for a in range(n):
        for b in range(a + 2, n):
            if a == 0 and b == n - 1:
                continue  # adjacent through the closing edge
            i, j = start + a, start + (a + 1) % n
            r, q = start + b, start + (b + 1) % n
            if segments_intersect(vx[i], vy[i], vx[j], vy[j], vx[r], vy[r], vx[q], vy[q]) != 0:
                return False
    return True


@jit
def _simple_rings(p, ostart, min_area: float, out) -> None:
    for k in range(ostart.shape[0] - 1):
        out[k] = _simple(p, ostart[k], ostart[k + 1], min_area)


def certainly_simple(points: NDArray[np.float64], min_area: float = 1e-12) -> bool:
    """Whether the ring ``points`` (M, 2) is certainly simple with area above ``min_area``.

    >>> certainly_simple(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]))
    True
    >>> certainly_simple(np.array([[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]]))
    False
    """
    pts = np.ascontiguousarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2 or not math.isfinite(pts.sum()):
        return False  # (an overflowing sum only sends a finite ring to the slow path)
    return bool(_simple(pts, 0, len(pts), min_area))


def certainly_simple_rings(verts: NDArray[np.float64], ostart: NDArray[np.int64],
                           min_area: float = 0.0) -> NDArray[np.bool_]:
    """:func:`certainly_simple` for each ring ``verts[ostart[k]:ostart[k + 1]]`` (finite)."""
    out = np.zeros(len(ostart) - 1, dtype=np.bool_)
    _simple_rings(np.ascontiguousarray(verts, dtype=np.float64),
                  np.ascontiguousarray(ostart, dtype=np.int64), min_area, out)
    return out
