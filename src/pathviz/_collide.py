"""Compiled collision kernel: one rigid polygon footprint against polygon obstacles.

The kernel repeats, pose by pose, the decisions of :class:`pathviz.collision.CollisionChecker`'s
numpy and shapely pipeline: the same bounds test, the same clearance-grid lookups (with the same
floating-point operations, so the same cells) and an exact polygon intersection test in place of
GEOS. The predicates are exact where they answer: every orientation test is the floating-point
determinant with Shewchuk's static error bound, and a determinant too close to zero to be sure of
its sign is reported as *unsure*. The caller then decides that one pose with shapely, so the answer
never depends on rounding.

Everything compiles on first use and is cached on disk.
"""

from __future__ import annotations

import math

import numpy as np

from pathviz.steering._jit import jit

__all__ = ["FREE", "BOUNDS", "SOME", "UNSURE", "orient", "segments_intersect", "point_in_polygon",
           "polygons_intersect", "first_hit"]

FREE = -2
BOUNDS = -1
SOME = -3      # certainly collides (decided by the grid)
UNSURE = -4    # an orientation was too close to call: decide the pose with shapely

_EPS = 2.0**-53
_ERR = (3.0 + 16.0 * _EPS) * _EPS  # Shewchuk's ccwerrboundA


@jit
def orient(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> int:
    """Sign of the turn a -> b -> c: 1 left, -1 right, 0 collinear, 2 too close to call."""
    left = (ax - cx) * (by - cy)
    right = (ay - cy) * (bx - cx)
    det = left - right
    if left > 0.0:
        if right <= 0.0:
            return 1 if det > 0.0 else (-1 if det < 0.0 else 0)
        total = left + right
    elif left < 0.0:
        if right >= 0.0:
            return 1 if det > 0.0 else (-1 if det < 0.0 else 0)
        total = -left - right
    else:
        return 1 if det > 0.0 else (-1 if det < 0.0 else 0)
    bound = _ERR * total
    if det >= bound and det > 0.0:
        return 1
    if -det >= bound and det < 0.0:
        return -1
    return 2


@jit
def _within(ax: float, ay: float, bx: float, by: float, px: float, py: float) -> bool:
    """Whether p lies in the bounding box of segment ab (closed)."""
    return (min(ax, bx) <= px <= max(ax, bx)) and (min(ay, by) <= py <= max(ay, by))


@jit
def segments_intersect(ax: float, ay: float, bx: float, by: float,
                       cx: float, cy: float, dx: float, dy: float) -> int:
    """Whether the closed segments ab and cd share a point: 1 yes, 0 no, 2 unsure."""
    o1 = orient(ax, ay, bx, by, cx, cy)
    o2 = orient(ax, ay, bx, by, dx, dy)
    if o1 != 2 and o1 == o2 and o1 != 0:
        return 0
    o3 = orient(cx, cy, dx, dy, ax, ay)
    o4 = orient(cx, cy, dx, dy, bx, by)
    if o3 != 2 and o3 == o4 and o3 != 0:
        return 0
    if o1 == 2 or o2 == 2 or o3 == 2 or o4 == 2:
        return 2
    if o1 * o2 < 0 and o3 * o4 < 0:
        return 1
    if o1 == 0 and _within(ax, ay, bx, by, cx, cy):
        return 1
    if o2 == 0 and _within(ax, ay, bx, by, dx, dy):
        return 1
    if o3 == 0 and _within(cx, cy, dx, dy, ax, ay):
        return 1
    if o4 == 0 and _within(cx, cy, dx, dy, bx, by):
        return 1
    return 0


@jit
def point_in_polygon(px: float, py: float, vx, vy, start: int, stop: int) -> int:
    """Whether p is in the closed polygon ``v[start:stop]`` (boundary included): 1, 0 or 2 unsure.

    The ring is implicit: its last vertex joins the first. Winding number with exact crossings.
    """
    wind = 0
    unsure = False
    n = stop - start
    for k in range(n):
        i = start + k
        j = start + (k + 1 if k + 1 < n else 0)
        ax, ay, bx, by = vx[i], vy[i], vx[j], vy[j]
        if ay <= py:
            if by > py:  # upward crossing of the horizontal through p
                o = orient(ax, ay, bx, by, px, py)
                if o == 2:
                    unsure = True
                elif o == 0:
                    return 1
                elif o > 0:
                    wind += 1
            elif by == py and ay == py and _within(ax, ay, bx, by, px, py):
                return 1  # on a horizontal edge
            elif by == py and bx == px:
                return 1  # on a vertex
        elif by <= py:  # downward crossing
            o = orient(ax, ay, bx, by, px, py)
            if o == 2:
                unsure = True
            elif o == 0:
                return 1
            elif o < 0:
                wind -= 1
    if unsure:
        return 2
    return 1 if wind != 0 else 0


@jit
def polygons_intersect(fx, fy, m: int, fbox, vx, vy, start: int, stop: int) -> int:
    """Whether the closed polygon ``f[:m]`` (bounding box ``fbox``) meets ``v[start:stop]``.

    1 yes, 0 no, 2 unsure. Both rings are implicit (last vertex joins the first).
    """
    n = stop - start
    unsure = False
    x0, y0, x1, y1 = fbox[0], fbox[1], fbox[2], fbox[3]
    for k in range(n):
        i = start + k
        j = start + (k + 1 if k + 1 < n else 0)
        cx, cy, dx, dy = vx[i], vy[i], vx[j], vy[j]
        if max(cx, dx) < x0 or min(cx, dx) > x1 or max(cy, dy) < y0 or min(cy, dy) > y1:
            continue
        for a in range(m):
            b = a + 1 if a + 1 < m else 0
            ax, ay, bx, by = fx[a], fy[a], fx[b], fy[b]
            if (max(ax, bx) < min(cx, dx) or min(ax, bx) > max(cx, dx)
                    or max(ay, by) < min(cy, dy) or min(ay, by) > max(cy, dy)):
                continue
            r = segments_intersect(ax, ay, bx, by, cx, cy, dx, dy)
            if r == 1:
                return 1
            if r == 2:
                unsure = True
    if unsure:
        return 2
    # The boundaries are disjoint: one polygon contains the other or they are apart.
    r = point_in_polygon(fx[0], fy[0], vx, vy, start, stop)
    if r != 0:
        return r
    return point_in_polygon(vx[start], vy[start], fx, fy, 0, m)


@jit
def _obstacle(fx, fy, m, fbox, cand, c0, c1, obox, ostart, vx, vy) -> int:
    """The lowest-index obstacle of ``cand[c0:c1]`` (ascending) that the footprint meets.

    FREE when none does, UNSURE when an undecided one comes before any sure hit.
    """
    for q in range(c0, c1):
        k = cand[q]
        if (obox[k, 0] > fbox[2] or obox[k, 2] < fbox[0]
                or obox[k, 1] > fbox[3] or obox[k, 3] < fbox[1]):
            continue
        r = polygons_intersect(fx, fy, m, fbox, vx, vy, ostart[k], ostart[k + 1])
        if r == 1:
            return k
        if r == 2:
            return UNSURE
    return FREE


@jit
def _in_grid(grid, px: float, py: float, xmin: float, ymin: float, cell: float) -> bool:
    gx = (px - xmin) / cell
    gy = (py - ymin) / cell
    nx, ny = grid.shape
    if gx >= 0 and gy >= 0 and gx < nx and gy < ny:
        return grid[int(gx), int(gy)]
    return False


@jit
def first_hit(poses, cos, sin, begin: int, stop_first: bool, out,
              foot, discs, rho: float, bounds, cell: float, safe, doomed,
              obox, ostart, vx, vy, bucket, nbx: int, nby: int, bptr, bobs, allobs):
    """Check ``poses[begin:]`` in order; per pose a code as in ``CollisionChecker._hits``.

    ``cos``/``sin`` are the headings' cosines and sines (computed by numpy, so the outlines are
    bit for bit those of :func:`pathviz.geometry.se2.transform_points`); empty arrays ask for
    each checked pose's own to be computed here, so a motion rejected early pays for the poses
    it examined only. With ``stop_first`` the
    loop returns at the first pose that is not free (its index and code; UNSURE included);
    otherwise every code goes to ``out`` and the result is (N, FREE). ``(N, FREE)`` means all free.
    """
    n = poses.shape[0]
    trig = cos.shape[0] > 0
    m = foot.shape[0]
    nd = discs.shape[0] - 1
    xmin, ymin, xmax, ymax = bounds[0], bounds[1], bounds[2], bounds[3]
    nobs = obox.shape[0]
    fx = np.empty(m)
    fy = np.empty(m)
    fbox = np.empty(4)
    bx0, by0, bsize = bucket[0], bucket[1], bucket[2]
    for i in range(begin, n):
        x = poses[i, 0]
        y = poses[i, 1]
        if trig:
            c = cos[i]
            s = sin[i]
        else:
            c = math.cos(poses[i, 2])
            s = math.sin(poses[i, 2])
        code = FREE
        near = (x - xmin < rho) or (xmax - x < rho) or (y - ymin < rho) or (ymax - y < rho)
        band = False
        for d in range(nd):
            px = x + c * discs[d, 0] - s * discs[d, 1]
            py = y + s * discs[d, 0] + c * discs[d, 1]
            if not _in_grid(safe, px, py, xmin, ymin, cell):
                band = True
                break
        if near or band:
            x0 = np.inf
            y0 = np.inf
            x1 = -np.inf
            y1 = -np.inf
            for a in range(m):
                wx = x + c * foot[a, 0] - s * foot[a, 1]
                wy = y + s * foot[a, 0] + c * foot[a, 1]
                fx[a] = wx
                fy[a] = wy
                x0 = min(x0, wx)
                y0 = min(y0, wy)
                x1 = max(x1, wx)
                y1 = max(y1, wy)
            if x0 < xmin or x1 > xmax or y0 < ymin or y1 > ymax:
                code = BOUNDS
            elif nobs > 0:
                fbox[0] = x0
                fbox[1] = y0
                fbox[2] = x1
                fbox[3] = y1
                px = x + c * discs[nd, 0] - s * discs[nd, 1]
                py = y + s * discs[nd, 0] + c * discs[nd, 1]
                sure = _in_grid(doomed, px, py, xmin, ymin, cell)
                if sure and not stop_first:
                    code = SOME
                elif sure or band:
                    gx = (x - bx0) / bsize
                    gy = (y - by0) / bsize
                    if gx >= 0 and gy >= 0 and gx < nbx and gy < nby:
                        b = int(gx) * nby + int(gy)
                        code = _obstacle(fx, fy, m, fbox, bobs, bptr[b], bptr[b + 1], obox,
                                         ostart, vx, vy)
                    else:
                        code = _obstacle(fx, fy, m, fbox, allobs, 0, nobs, obox, ostart, vx, vy)
                    if sure and code == FREE:
                        code = BOUNDS  # as the shapely path: no obstacle found to name
        if stop_first:
            if code != FREE:
                return i, code
        else:
            out[i] = code
    return n, FREE
