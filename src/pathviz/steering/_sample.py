"""Compiled sampling of constant-curvature segments (the loop of ``LocalPath.sample``)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz.steering._jit import jit

__all__ = ["sample_segments", "FREE_CODE"]

FREE_CODE = 1.0  # column 0 of a segment row: 1 for holonomic H segments, 0 otherwise


@jit
def sample_segments(starts: NDArray[np.float64], rows: NDArray[np.float64],
                    out: NDArray[np.float64]) -> None:
    """Fill ``out[1:]`` with poses along the segments; ``out[0]`` is left as the start.

    ``rows[i]`` = (H flag, signed distance d, heading change phi, course, count n): the segment
    starting at ``starts[i]`` is sampled at fractions 1/n, 2/n, ..., 1. Headings are wrapped to
    [-pi, pi).
    """
    k = 1
    two_pi = 2.0 * math.pi
    for i in range(rows.shape[0]):
        n = int(rows[i, 4])
        x0, y0, t0 = starts[i, 0], starts[i, 1], starts[i, 2]
        free, dd, pp, course = rows[i, 0], rows[i, 1], rows[i, 2], rows[i, 3]
        cc, sc = math.cos(course), math.sin(course)
        for j in range(1, n + 1):
            f = j / n
            d = dd * f
            phi = pp * f
            if free == FREE_CODE:
                x = x0 + d * cc
                y = y0 + d * sc
            else:
                half = 0.5 * phi
                chord = d * math.sin(half) / half if abs(half) > 1e-12 else d
                x = x0 + chord * math.cos(t0 + half)
                y = y0 + chord * math.sin(t0 + half)
            t = t0 + phi + math.pi
            out[k, 0] = x
            out[k, 1] = y
            out[k, 2] = t - two_pi * math.floor(t / two_pi) - math.pi
            k += 1
