"""Compiled extension step of the exact-steering cars: steer, cut to a cost, sample, in one call.

A tree planner's step steers from a node towards a sample (the Dubins or Reeds-Shepp word),
keeps the first (or, for a goal tree, the last) ``limit`` of cost and samples the motion at the
collision-checking resolution. Done with :class:`~pathviz.steering.base.LocalPath` objects that
is a few dozen microseconds of Python; :func:`car_motion` does the same arithmetic in the same
order, so its numbers are bit for bit those of ``dubins_path`` / ``reeds_shepp_path``,
``prefix`` / ``suffix`` and ``sample`` (tests/steering/test_fused.py). Segment kinds are coded
0 = L, 1 = R, 2 = S.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz.steering._dubins_words import dubins_solve
from pathviz.steering._jit import HALF_PI, TWO_PI, jit, local_goal
from pathviz.steering._rs_words import PATTERNS, SIGNS, rs_solve
from pathviz.steering._sample import sample_segments

__all__ = ["car_motion", "OK", "NO_PATH", "UNSURE", "DUBINS", "REEDS_SHEPP"]

OK, NO_PATH, UNSURE = 0, 1, 2
"""Status of :func:`car_motion`: a motion, no path (it would not reach), or decide in Python."""
DUBINS, REEDS_SHEPP = 0, 1
_LETTER = {"L": 0, "R": 1, "S": 2}
_RS_LETTERS = np.array([[_LETTER[c] for c, _ in p] + [0] * (5 - len(p)) for p in PATTERNS])
_RS_SRC = np.array([[s for _, s in p] + [0] * (5 - len(p)) for p in PATTERNS])
_RS_SIGNS = np.array([list(s) + [0] * (5 - len(s)) for s in SIGNS])
_RS_LEN = np.array([len(p) for p in PATTERNS])
_DUBINS_LETTERS = np.array([[0, 2, 0], [1, 2, 1], [0, 2, 1], [1, 2, 0], [0, 1, 0], [1, 0, 1]])
_DROP = 1e-14
_REACH_TOL = 1e-8


@jit
def _advance(x: float, y: float, t: float, length: float, direction: float, turn: float,
             f: float) -> tuple[float, float, float]:
    """``base._advance1`` of an L, R or S segment (the same operations in the same order)."""
    d = direction * length * f
    phi = turn * f
    half = phi / 2
    chord = d * (math.sin(half) / half if abs(half) > 1e-12 else 1.0)
    return x + chord * math.cos(t + half), y + chord * math.sin(t + half), t + phi


@jit
def _wrap(a: float) -> float:
    return a if -math.pi <= a < math.pi else (a + math.pi) % TWO_PI - math.pi


@jit
def _segments(model: int, x: float, y: float, phi: float, r: float,
              segs: NDArray[np.float64]) -> tuple[int, int, int]:
    """Fill ``segs`` rows (kind, length, direction, turn) of the shortest word: (count, code,
    1 if the last free arc v is >= 0)."""
    if model == DUBINS:
        _, code, t, u, v = dubins_solve(x, y, phi)
        vals = (t, u, v, 0.0, 0.0)
        n = 3
    else:
        _, code, t, u, v = rs_solve(x, y, phi)
        vals = (t, u, v, -HALF_PI, -u)
        n = _RS_LEN[code >> 2]
    k = 0
    for j in range(n):
        if model == DUBINS:
            letter, val, sign = _DUBINS_LETTERS[code, j], vals[j], 1
        else:
            base, mirrored, flipped = code >> 2, (code >> 1) & 1, code & 1
            letter, sign = _RS_LETTERS[base, j], _RS_SIGNS[base, j]
            val = abs(vals[_RS_SRC[base, j]])
            if sign == 0:
                sign = 1 if v >= 0.0 else -1
            if flipped:
                sign = -sign
            if mirrored and letter < 2:
                letter = 1 - letter
        if val <= _DROP:
            continue
        length = val * r
        segs[k, 0] = letter
        segs[k, 1] = length
        segs[k, 2] = sign
        segs[k, 3] = 0.0 if letter == 2 else (1.0 if letter == 0 else -1.0) * sign * length / r
        k += 1
    return k, code, 1 if v >= 0.0 else 0


@jit
def _chain(x: float, y: float, t: float, segs: NDArray[np.float64], n: int
           ) -> NDArray[np.float64]:
    """Pose at the start of each segment and the integrated end (``LocalPath._starts``)."""
    out = np.empty((n + 1, 3))
    out[0, 0], out[0, 1], out[0, 2] = x, y, t
    for i in range(n):
        x, y, t = _advance(x, y, t, segs[i, 1], segs[i, 2], segs[i, 3], 1.0)
        out[i + 1, 0], out[i + 1, 1], out[i + 1, 2] = x, y, t
    return out


@jit
def _split(segs: NDArray[np.float64], n: int, c: float) -> tuple[int, float]:
    """``LocalPath._split``: segment index and fraction where cost ``c`` is reached."""
    acc = 0.0
    for i in range(n):
        ci = segs[i, 1] + 0.0
        if c < acc + ci or i == n - 1:
            f = (c - acc) / ci if ci > 0 else 1.0
            return i, min(max(f, 0.0), 1.0)
        acc += ci
    return 0, 1.0


@jit
def _reaches(starts: NDArray[np.float64], segs: NDArray[np.float64], n: int,
             a: NDArray[np.float64], b: NDArray[np.float64], r: float) -> int:
    """``LocalPath.reaches_end`` (OK or NO_PATH), UNSURE near the heading tolerance."""
    x, y, th = starts[n, 0], starts[n, 1], starts[n, 2]
    scale = max(1.0, r, abs(a[0]), abs(a[1]), abs(b[0]), abs(b[1]))
    turned = 0.0
    for i in range(n):
        turned += abs(segs[i, 3])
    tol = _REACH_TOL * max(1.0, abs(a[2]), turned)
    if not (math.hypot(x - b[0], y - b[1]) <= _REACH_TOL * scale < math.inf) or not tol < math.inf:
        return NO_PATH
    dth = th - b[2]
    if not math.isfinite(dth):
        return NO_PATH
    miss = abs(dth - TWO_PI * round(dth / TWO_PI))  # math.remainder, up to rounding
    return OK if miss <= 0.5 * tol else (NO_PATH if miss >= 2.0 * tol else UNSURE)


@jit
def car_motion(model: int, a: NDArray[np.float64], b: NDArray[np.float64], r: float,
               limit: float, forward: bool, resolution: float, rho: float):  # type: ignore[no-untyped-def]
    """The motion from pose ``a`` to pose ``b`` cut to ``limit`` of cost and sampled.

    ``a`` and ``b`` are (3,) with finite values. The cut keeps the path's start when
    ``forward``, else its end. Returns (status, word code, v >= 0, reached, segments (k, 4),
    k, start, end, segment starts (k + 1, 3), sampled poses): the cut path's segments, its
    ends and what ``LocalPath._starts`` and ``LocalPath.sample`` give for it.
    """
    full = np.empty((5, 4))
    x, y, phi = local_goal(a[0], a[1], math.cos(a[2]), math.sin(a[2]), a[2], b[0], b[1], b[2],
                           1.0 / r)
    n, code, vpos = _segments(model, x, y, phi, r, full)
    end = b.copy()
    end[2] = (end[2] + math.pi) % TWO_PI - math.pi
    start = a.copy()
    starts = _chain(a[0], a[1], a[2], full, n)
    status = _reaches(starts, full, n, start, end, r)
    cost = 0.0
    for i in range(n):
        cost += full[i, 1]
    reached = cost <= limit
    segs = full
    k = n
    if status == OK and not reached and n > 0:
        segs = np.empty((5, 4))
        k = 0
        c = limit if forward else cost - limit
        i, f = _split(full, n, max(c, 0.0))
        px, py, pt = _advance(starts[i, 0], starts[i, 1], starts[i, 2], full[i, 1], full[i, 2],
                              full[i, 3], f)
        if forward:
            for j in range(i):
                segs[k] = full[j]
                k += 1
            g = f
            end = start.copy()
            end[0], end[1], end[2] = px, py, _wrap(pt)
        else:
            g = 1.0 - f
            start = start.copy()
            start[0], start[1], start[2] = px, py, _wrap(pt)
        keep = f > 0 if forward else f < 1
        if keep:
            segs[k, 0], segs[k, 1], segs[k, 2] = full[i, 0], full[i, 1] * g, full[i, 2]
            segs[k, 3] = full[i, 3] * g
            k += 1
        if not forward:
            for j in range(i + 1, n):
                segs[k] = full[j]
                k += 1
        starts = _chain(start[0], start[1], start[2], segs, k)
    rows = np.zeros((k, 5))
    total = 0.0
    for j in range(k):
        rows[j, 1] = segs[j, 2] * segs[j, 1]
        rows[j, 2] = segs[j, 3]
        rows[j, 4] = math.ceil((segs[j, 1] + rho * abs(segs[j, 3])) / resolution)
        total += rows[j, 4]
    poses = np.empty((1 + max(1, int(total)), 3))
    poses[:] = start
    poses[0, 2] = _wrap(start[2])
    sample_segments(starts, rows, poses)
    poses[-1] = end
    poses[-1, 2] = _wrap(end[2])
    return status, code, vpos, reached, segs[:k].copy(), k, start, end, starts, poses
