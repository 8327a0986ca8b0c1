"""Hybrid A*'s obstacle-aware heuristic: a lower bound on the distance still to drive.

What it bounds. Let ``rho`` be the radius of the largest disc about the robot's reference point
inside its footprint. At every collision-free pose that disc is inside the bounds and meets no
obstacle, so the reference point lies in ``F``: the points whose clearance (distance to every
obstacle and to the bounds' edge) is at least ``rho``. A car's cost is the length its reference
point drives, so every collision-free path from ``p`` to the goal costs at least the length of a
curve in ``F`` from ``p`` to the goal's position ``g``; the heuristic never exceeds that length.

How it is computed so that it never overestimates. A grid of square cells of side ``c``; a cell
is *open* unless its centre's clearance is below ``rho - c / sqrt 2`` (clearance changes by at
most the distance moved, so an open cell holds every point of ``F`` that falls in it; blocked
cells hold none). Walk along any curve in ``F`` from ``p``: mark the first point whose cell is
``K`` cells away (Chebyshev, in cell indices) from the last mark's cell, and so on. Consecutive
marks lie in open cells exactly ``K`` apart, and the curve between them is at least as long as
the shortest distance between those two cells, ``c * hypot(max(|di| - 1, 0), max(|dj| - 1, 0))``.
After the last mark the curve stays within ``K - 1`` cells and ends at ``g``: it is at least as
long as the distance from the mark's cell to ``g``. A Dijkstra search over open cells with these
edges (from every cell within ``K - 1`` of the goal's cell, started at its distance to ``g``)
therefore gives each cell a value no larger than the length of any such curve from any point in
it. It loses about ``1 / K`` of the distance and may jump blocked bands thinner than
``(K - 1) c`` (still a lower bound); with ``K = 8`` and ``c = rho / 7`` the grown obstacles'
bands, at least ``2 rho - c sqrt 2 > (K - 1) c`` wide, are not jumped (unless the grid, at most
250,000 cells, must be coarser). A cell the search
cannot reach is ``inf``: no path to the goal passes there. Without such a disc (the reference
point outside the footprint) the bound is 0.
"""

from __future__ import annotations

import heapq
import math

import numba
import numpy as np
from numpy.typing import NDArray

__all__ = ["DistanceGrid", "reference_radius"]

RING = 8  # K above
_MAX_CELLS = 250_000


def reference_radius(footprint: NDArray[np.float64]) -> float:
    """Radius of the largest disc about the body-frame origin inside ``footprint`` (0 if the
    origin is outside it)."""
    a, b = footprint, np.roll(footprint, -1, axis=0)
    e = b - a
    t = np.clip(-(a * e).sum(1) / np.maximum((e * e).sum(1), 1e-300), 0.0, 1.0)
    near = a + t[:, None] * e
    dist = float(np.min(np.hypot(near[:, 0], near[:, 1])))
    crosses = (a[:, 1] > 0) != (b[:, 1] > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = a[:, 0] - a[:, 1] * e[:, 0] / e[:, 1]
    inside = int(np.count_nonzero(crosses & (xc > 0))) % 2 == 1
    return dist if inside else 0.0


def _open_cells(xs: NDArray, ys: NDArray, bounds: NDArray, obstacles: list[NDArray[np.float64]],
                least: float) -> NDArray[np.bool_]:
    """Cells whose centre (x, y grids) has a clearance of at least ``least`` from the bounds'
    edge and every obstacle (negative inside one); each obstacle is measured only over the
    cells its bounding box grown by ``least`` covers."""
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    edge = np.minimum(np.minimum(gx - bounds[0], bounds[2] - gx),
                      np.minimum(gy - bounds[1], bounds[3] - gy))
    out = edge >= least
    reach = max(least, 0.0)
    for poly in obstacles:
        lo, hi = poly.min(axis=0) - reach, poly.max(axis=0) + reach
        i0, i1 = np.searchsorted(xs, lo[0]), np.searchsorted(xs, hi[0], side="right")
        j0, j1 = np.searchsorted(ys, lo[1]), np.searchsorted(ys, hi[1], side="right")
        if i0 >= i1 or j0 >= j1:
            continue
        px, py = gx[i0:i1, j0:j1], gy[i0:i1, j0:j1]
        best = np.full(px.shape, np.inf)
        inside = np.zeros(px.shape, dtype=bool)
        for (ax, ay), (bx, by) in zip(poly, np.roll(poly, -1, axis=0), strict=True):
            ex, ey = bx - ax, by - ay
            t = np.clip(((px - ax) * ex + (py - ay) * ey) / max(ex * ex + ey * ey, 1e-300), 0, 1)
            best = np.minimum(best, np.hypot(px - ax - t * ex, py - ay - t * ey))
            if ay != by:
                crosses = (ay > py) != (by > py)
                inside ^= crosses & (ax + (py - ay) * ex / ey > px)
        out[i0:i1, j0:j1] &= np.where(inside, -best, best) >= least
    return out


class DistanceGrid:
    """Lower bounds (metres) on the length still to drive to ``goal`` from every cell."""

    def __init__(self, bounds: NDArray[np.float64], obstacles: list[NDArray[np.float64]],
                 rho: float, goal: NDArray[np.float64]) -> None:
        self.bounds = b = np.asarray(bounds, dtype=np.float64)
        self.goal = (float(goal[0]), float(goal[1]))
        self.rho = rho
        w, h = b[2] - b[0], b[3] - b[1]
        c = max(rho / (RING - 1), math.sqrt(w * h / _MAX_CELLS), 1e-6)
        self.cell = c
        self.nx, self.ny = max(1, math.ceil(w / c)), max(1, math.ceil(h / c))
        if rho <= 0:
            self.values = np.zeros((self.nx, self.ny))
            return
        xs = b[0] + (np.arange(self.nx) + 0.5) * c
        ys = b[1] + (np.arange(self.ny) + 0.5) * c
        open_ = _open_cells(xs, ys, b, obstacles, rho - c * math.sqrt(0.5))
        self.values = _search(open_, c, self.index(goal), self.goal, b)

    def index(self, pose: NDArray[np.float64]) -> tuple[int, int]:
        i = int((pose[0] - self.bounds[0]) // self.cell)
        j = int((pose[1] - self.bounds[1]) // self.cell)
        return min(max(i, 0), self.nx - 1), min(max(j, 0), self.ny - 1)

    def __call__(self, pose: NDArray[np.float64]) -> float:
        return float(self.values[self.index(pose)])


def _ring() -> list[tuple[int, int, float]]:
    """Offsets exactly RING cells away and the shortest distance between such cells (in cells)."""
    out = []
    for di in range(-RING, RING + 1):
        for dj in range(-RING, RING + 1):
            if max(abs(di), abs(dj)) == RING:
                out.append((di, dj, math.hypot(max(abs(di) - 1, 0), max(abs(dj) - 1, 0))))
    return out


@numba.njit(cache=True, nogil=True)
def _dijkstra(open_, dist, ring):  # type: ignore[no-untyped-def]
    """Relax ``dist`` (the sources set, the rest inf) over open cells joined by ``ring``'s
    offsets (rows di, dj, length); compiled, as the grid has some 10^5 cells."""
    nx, ny = open_.shape
    heap = [(0.0, 0, 0) for _ in range(0)]
    for i in range(nx):
        for j in range(ny):
            if dist[i, j] < np.inf:
                heap.append((dist[i, j], i, j))
    heapq.heapify(heap)
    while heap:
        d, i, j = heapq.heappop(heap)
        if d > dist[i, j]:
            continue
        for k in range(ring.shape[0]):
            u, v = i + int(ring[k, 0]), j + int(ring[k, 1])
            if 0 <= u < nx and 0 <= v < ny and open_[u, v] and d + ring[k, 2] < dist[u, v]:
                dist[u, v] = d + ring[k, 2]
                heapq.heappush(heap, (d + ring[k, 2], u, v))
    return dist


def _search(open_: NDArray[np.bool_], c: float, goal_cell: tuple[int, int],
            goal: tuple[float, float], b: NDArray[np.float64]) -> NDArray[np.float64]:
    nx, ny = open_.shape
    dist = np.full((nx, ny), np.inf)
    gi, gj = goal_cell
    for i in range(max(gi - RING + 1, 0), min(gi + RING, nx)):
        for j in range(max(gj - RING + 1, 0), min(gj + RING, ny)):
            if open_[i, j]:
                # distance from the goal to the closed square of cell (i, j)
                dx = max(b[0] + i * c - goal[0], goal[0] - (b[0] + (i + 1) * c), 0.0)
                dy = max(b[1] + j * c - goal[1], goal[1] - (b[1] + (j + 1) * c), 0.0)
                dist[i, j] = math.hypot(dx, dy)
    ring = np.array([(di, dj, w * c) for di, dj, w in _ring()])
    return _dijkstra(open_, dist, ring)  # type: ignore[no-any-return]
