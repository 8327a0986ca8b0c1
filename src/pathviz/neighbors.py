"""Nearest-neighbour search over a growing set of poses with a cheap lower-bound prefilter.

Car distances are not metrics (Dubins is not even symmetric), so metric trees do not apply. The
search keeps poses in a preallocated array, bounds every distance from below by the Euclidean
distance of the positions, and computes exact distances only for the candidates whose bound can
still beat the best exact distance found so far, in blocks of closest bounds first.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

__all__ = ["LinearNeighbors"]

Metric = Callable[[NDArray[np.float64], NDArray[np.float64]], NDArray[np.float64]]

_BLOCK = 64


class LinearNeighbors:
    """Poses with exact ``distance(q, rows)`` and a ``bound(q, rows) <= distance`` prefilter.

    ``distance`` is called as ``distance(query, candidates)`` and must return (N,) costs; the
    caller fixes its direction (to or from the query). ``cheap`` skips the prefilter for models
    whose exact distance costs no more than the bound.
    """

    def __init__(self, dim: int, distance: Metric, bound: Metric, cheap: bool,
                 capacity: int = 1024) -> None:
        self.poses = np.empty((capacity, dim))
        self.size = 0
        self.distance = distance
        self.bound = bound
        self.cheap = cheap

    def add(self, pose: NDArray[np.float64]) -> int:
        if self.size == len(self.poses):
            grown = np.empty((2 * len(self.poses), self.poses.shape[1]))
            grown[: self.size] = self.poses[: self.size]
            self.poses = grown
        self.poses[self.size] = pose
        self.size += 1
        return self.size - 1

    @property
    def active(self) -> NDArray[np.float64]:
        return self.poses[: self.size]

    def nearest(self, q: NDArray[np.float64]) -> tuple[int, float]:
        idx, dist = self.k_nearest(q, 1)
        return int(idx[0]), float(dist[0])

    def k_nearest(self, q: NDArray[np.float64], k: int) -> tuple[NDArray[np.int64], NDArray]:
        """Indices and distances of the ``k`` nearest poses, closest first."""
        pts = self.active
        k = min(k, self.size)
        if k == 0:
            return np.empty(0, dtype=np.int64), np.empty(0)
        if self.cheap or self.size <= _BLOCK:
            d = self.distance(q, pts)
            idx = np.argpartition(d, k - 1)[:k] if k < self.size else np.arange(self.size)
            order = np.argsort(d[idx], kind="stable")
            return idx[order], d[idx[order]]
        lb = self.bound(q, pts)
        order = np.argsort(lb, kind="stable")
        found_i: list[NDArray[np.int64]] = []
        found_d: list[NDArray[np.float64]] = []
        kth = np.inf
        for s in range(0, self.size, _BLOCK):
            block = order[s : s + _BLOCK]
            if lb[block[0]] > kth:
                break
            found_i.append(block)
            found_d.append(self.distance(q, pts[block]))
            if sum(len(b) for b in found_i) >= k:
                allv = np.concatenate(found_d)
                kth = float(np.partition(allv, k - 1)[k - 1])
        ii, dd = np.concatenate(found_i), np.concatenate(found_d)
        sel = np.argsort(dd, kind="stable")[:k]
        return ii[sel], dd[sel]

    def within(self, q: NDArray[np.float64], radius: float) -> NDArray[np.int64]:
        """Indices of the poses at distance <= ``radius``."""
        pts = self.active
        cand = np.flatnonzero(self.bound(q, pts) <= radius)
        if cand.size == 0:
            return cand
        return cand[self.distance(q, pts[cand]) <= radius]
