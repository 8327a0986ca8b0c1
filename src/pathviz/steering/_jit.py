"""Compiled scalar helpers shared by the car steering kernels.

Everything here is compiled by numba on first use and cached on disk (``cache=True``), so only the
first process after an install or an edit pays the compile time (a few seconds for the Reeds-Shepp
kernel, see benchmarks/bench_steering.py). The helpers work on one pose pair in the start pose's
frame, scaled so that the turning radius is 1; :func:`run_batch` splits large batches across
threads (the kernels release the GIL).
"""

from __future__ import annotations

import math
import os
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any, TypeVar

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "EPS",
    "HALF_PI",
    "PI",
    "TWO_PI",
    "INV_TWO_PI",
    "jit",
    "wrap_pi",
    "wrap_2pi",
    "local_goal",
    "as_pose",
    "as_poses",
    "check_radius",
    "run_batch",
    "THREADS",
    "PARALLEL_MIN",
]

F = TypeVar("F", bound=Callable[..., Any])

PI = math.pi
HALF_PI = 0.5 * math.pi
TWO_PI = 2.0 * math.pi
INV_TWO_PI = 1.0 / TWO_PI
EPS = 1e-12
"""Slack (in radius units) for the sign tests of segment lengths, far below any tolerance used."""


def jit(fn: F) -> F:
    """Compile ``fn`` in nopython mode with an on-disk cache."""
    return numba.njit(cache=True, nogil=True)(fn)  # type: ignore[return-value]


@jit
def wrap_pi(a: float) -> float:
    """``a`` modulo 2 pi in (-pi, pi]."""
    r = a - TWO_PI * math.floor(a * INV_TWO_PI)
    if r > PI:
        r -= TWO_PI
    return r


@jit
def wrap_2pi(a: float) -> float:
    """``a`` modulo 2 pi in [0, 2 pi), with values within EPS below 2 pi read as 0."""
    r = a - TWO_PI * math.floor(a * INV_TWO_PI)
    if r >= TWO_PI - EPS:
        r = 0.0
    return r


@jit
def local_goal(
    x0: float, y0: float, c0: float, s0: float, th0: float,
    x1: float, y1: float, th1: float, inv_r: float,
) -> tuple[float, float, float]:
    """Goal ``(x1, y1, th1)`` in the frame of the start pose, lengths divided by the radius.

    ``c0, s0`` are the cosine and sine of the start heading ``th0``.
    """
    dx = x1 - x0
    dy = y1 - y0
    return (dx * c0 + dy * s0) * inv_r, (dy * c0 - dx * s0) * inv_r, th1 - th0


THREADS = max(1, int(os.environ.get("PATHVIZ_STEERING_THREADS", min(2, os.cpu_count() or 1))))
"""Threads used for large batches (environment variable ``PATHVIZ_STEERING_THREADS``)."""
PARALLEL_MIN = 4096
"""Batches with fewer goals run on the calling thread only."""
_pools: dict[int, ThreadPoolExecutor] = {}
_pools_lock = threading.Lock()

Kernel = Callable[[NDArray[np.float64], NDArray[np.float64], float, NDArray[np.float64]], None]


def _pool(workers: int) -> ThreadPoolExecutor:
    with _pools_lock:
        pool = _pools.get(workers)
        if pool is None:
            pool = _pools[workers] = ThreadPoolExecutor(workers, thread_name_prefix="steering")
        return pool


def run_batch(kernel: Kernel, q0: NDArray[np.float64], q: NDArray[np.float64], radius: float,
              threads: int | None = None) -> NDArray[np.float64]:
    """``kernel(q0, q, radius, out)`` over goals ``q``, split into chunks on ``threads`` threads.

    The kernels release the GIL, so the chunks run in parallel; the calling thread takes one.
    """
    n = q.shape[0]
    out = np.empty(n)
    k = THREADS if threads is None else max(1, threads)
    if k == 1 or n < PARALLEL_MIN:
        kernel(q0, q, radius, out)
        return out
    cuts = [n * i // k for i in range(k + 1)]
    pool = _pool(k - 1)
    jobs = [pool.submit(kernel, q0, q[a:b], radius, out[a:b])
            for a, b in zip(cuts[1:-1], cuts[2:], strict=True)]
    kernel(q0, q[: cuts[1]], radius, out[: cuts[1]])
    for job in jobs:
        job.result()
    return out


def as_pose(q: ArrayLike) -> NDArray[np.float64]:
    """The first three coordinates of a pose as a float array (a copy)."""
    a = np.array(q, dtype=np.float64).reshape(-1)
    if a.shape[0] < 3:
        raise ValueError(f"a pose needs x, y and heading, got {a.shape[0]} values")
    a = a[:3].copy()
    if not (math.isfinite(a[0]) and math.isfinite(a[1]) and math.isfinite(a[2])):
        raise ValueError(f"pose values must be finite, got {a.tolist()}")
    return a


def as_poses(q: ArrayLike) -> NDArray[np.float64]:
    """Poses (N, >=3) as a C-contiguous float array, one pose given alone read as N = 1."""
    a = np.asarray(q, dtype=np.float64)
    if a.ndim == 1:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] < 3:
        raise ValueError(f"poses must have shape (N, 3), got {a.shape}")
    return np.ascontiguousarray(a[:, :3])


def check_radius(radius: float) -> float:
    r = float(radius)
    if not (r > 0.0 and math.isfinite(r)):
        raise ValueError(f"turning radius must be positive and finite, got {radius!r}")
    return r
