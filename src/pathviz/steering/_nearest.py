"""Compiled k-nearest search: one pass, exact distances only where they can win.

For cars, each pose's lower bound ``max(|dxy|, r |dtheta|)`` is compared with the k-th best exact
distance found so far; only poses whose bound is smaller get their exact Dubins or Reeds-Shepp
length. Holonomic robots use the same loop with their own (cheap) metric.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz.steering._dubins_words import dubins_solve
from pathviz.steering._jit import jit, local_goal, wrap_pi
from pathviz.steering._rs_words import rs_solve

__all__ = ["car_knn", "CompiledSearch", "DUBINS", "REEDS_SHEPP", "HOLONOMIC"]

DUBINS = 0
REEDS_SHEPP = 1
HOLONOMIC = 2  # |dxy| + radius * |dtheta|: ``radius`` is then the rotation weight


@jit
def _exact(word: int, a: NDArray[np.float64], b: NDArray[np.float64], radius: float) -> float:
    if word == HOLONOMIC:
        return math.hypot(b[0] - a[0], b[1] - a[1]) + radius * abs(wrap_pi(b[2] - a[2]))
    x, y, phi = local_goal(a[0], a[1], math.cos(a[2]), math.sin(a[2]), a[2], b[0], b[1], b[2],
                           1.0 / radius)
    if word == DUBINS:
        return dubins_solve(x, y, phi)[0] * radius
    return rs_solve(x, y, phi)[0] * radius


@jit
def _knn(word: int, q: NDArray[np.float64], pts: NDArray[np.float64], n: int, radius: float,
         k: int, into: bool, idx: NDArray[np.int64], dist: NDArray[np.float64]) -> int:
    found = 0
    worst2 = math.inf  # square of the k-th best distance once k are found
    qx, qy, qt = q[0], q[1], q[2]
    for i in range(n):
        dx = pts[i, 0] - qx
        dy = pts[i, 1] - qy
        e2 = dx * dx + dy * dy
        if e2 >= worst2:
            continue
        p = pts[i]
        if found == k and radius * abs(wrap_pi(p[2] - qt)) >= dist[k - 1]:
            continue
        d = _exact(word, p, q, radius) if into else _exact(word, q, p, radius)
        if found == k and d >= dist[k - 1]:
            continue
        j = found if found < k else k - 1
        while j > 0 and dist[j - 1] > d:
            dist[j] = dist[j - 1]
            idx[j] = idx[j - 1]
            j -= 1
        dist[j] = d
        idx[j] = i
        if found < k:
            found += 1
        if found == k:
            worst2 = dist[k - 1] * dist[k - 1]
    return found


def car_knn(word: int, q: NDArray[np.float64], pts: NDArray[np.float64], n: int, radius: float,
            k: int, into: bool) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """The ``k`` poses among ``pts[:n]`` nearest to ``q``, closest first (ties: lower index).

    ``into`` measures the paths from each pose to ``q``, else from ``q`` to each pose.
    """
    idx = np.empty(max(k, 1), dtype=np.int64)
    dist = np.empty(max(k, 1))
    found = _knn(word, np.ascontiguousarray(q[:3], dtype=np.float64), pts, n, radius, k, into,
                 idx, dist)
    return idx[:found], dist[:found]


class CompiledSearch:
    """A model's compiled search (``word``, ``radius`` as in :func:`car_knn`, one direction):
    called as ``(q, pts, n, k)`` for the k nearest; :meth:`nearest` for the one nearest, the
    tree planners' query of every step, without allocating its answer."""

    def __init__(self, word: int, radius: float, into: bool) -> None:
        self.word, self.radius, self.into = word, float(radius), into
        self._idx = np.empty(1, dtype=np.int64)
        self._dist = np.empty(1)

    def __call__(self, q: NDArray[np.float64], pts: NDArray[np.float64], n: int, k: int
                 ) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
        return car_knn(self.word, q, pts, n, self.radius, k, self.into)

    def nearest(self, q: NDArray[np.float64], pts: NDArray[np.float64], n: int
                ) -> tuple[int, float]:
        """Index and distance of the pose among ``pts[:n]`` (n >= 1) nearest to ``q``, a
        contiguous float pose (a sample or a tree's row): the first answer of ``k = 1``."""
        _knn(self.word, q, pts, n, self.radius, 1, self.into, self._idx, self._dist)
        return int(self._idx[0]), float(self._dist[0])
