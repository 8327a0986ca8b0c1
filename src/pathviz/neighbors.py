"""Nearest-neighbour search over a growing set of poses with a cheap lower-bound prefilter.

Car distances are not metrics (Dubins is not even symmetric), so metric trees do not apply. The
search keeps poses in a preallocated array and bounds every distance from below (the Euclidean
distance of the positions, or better): exact distances are computed for the poses with the
smallest bounds, and then only for those whose bound can still beat the k-th best found.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

__all__ = ["LinearNeighbors"]

Metric = Callable[[NDArray[np.float64], NDArray[np.float64]], NDArray[np.float64]]


class Search(Protocol):
    """A model's compiled search (:meth:`pathviz.models.base.RobotModel.searcher`)."""

    def __call__(self, q: NDArray[np.float64], pts: NDArray[np.float64], n: int, k: int
                 ) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
        """The ``k`` poses among ``pts[:n]`` nearest to ``q``: (indices, distances), closest
        first."""

    def nearest(self, q: NDArray[np.float64], pts: NDArray[np.float64], n: int
                ) -> tuple[int, float]:
        """The first answer of ``k = 1`` (n >= 1), as plain numbers."""

_BLOCK = 64


class LinearNeighbors:
    """Poses with exact ``distance(q, rows)`` and a ``bound(q, rows) <= distance`` prefilter.

    ``distance`` is called as ``distance(query, candidates)`` and must return (N,) costs; the
    caller fixes its direction (to or from the query). ``cheap`` skips the prefilter for models
    whose exact distance costs no more than the bound. ``search``, when a model has one, does the
    whole k-nearest query in compiled code with the same semantics.
    """

    def __init__(self, dim: int, distance: Metric, bound: Metric, cheap: bool,
                 capacity: int = 1024, search: Search | None = None) -> None:
        self.poses = np.empty((capacity, dim))
        self.size = 0
        self.distance = distance
        self.bound = bound
        self.cheap = cheap
        self.search = search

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
        if self.search is not None and self.size:
            return self.search.nearest(q, self.poses, self.size)
        idx, dist = self.k_nearest(q, 1)
        return int(idx[0]), float(dist[0])

    def k_nearest(self, q: NDArray[np.float64], k: int) -> tuple[NDArray[np.int64], NDArray]:
        """Indices and distances of the ``k`` nearest poses, closest first."""
        pts = self.active
        k = min(k, self.size)
        if k == 0:
            return np.empty(0, dtype=np.int64), np.empty(0)
        if self.search is not None:
            return self.search(q, self.poses, self.size, k)
        if self.cheap or self.size <= _BLOCK:
            d = self.distance(q, pts)
            idx = np.argpartition(d, k - 1)[:k] if k < self.size else np.arange(self.size)
            order = np.argsort(d[idx], kind="stable")
            return idx[order], d[idx[order]]
        lb = self.bound(q, pts)
        # The _BLOCK smallest bounds first; then every pose whose bound could still beat the k-th
        # exact distance found. Two linear passes, no full sort.
        first = np.argpartition(lb, _BLOCK - 1)[:_BLOCK]
        d_first = self.distance(q, pts[first])
        kth = float(np.partition(d_first, k - 1)[k - 1]) if k <= _BLOCK else np.inf
        rest = np.flatnonzero(lb <= kth)
        rest = rest[~np.isin(rest, first, assume_unique=True)]
        ii = np.concatenate((first, rest))
        dd = np.concatenate((d_first, self.distance(q, pts[rest]) if rest.size else rest * 0.0))
        sel = np.lexsort((ii, dd))[:k]
        return ii[sel], dd[sel]
