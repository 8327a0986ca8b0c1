"""Compiled solver for the 48 Reeds-Shepp words, for one pose pair or a batch.

Coordinates are the goal (x, y, phi) in the start frame divided by the turning radius. Every word is
one of eleven base words below, starting with a left arc, under time flip (drive the mirrored goal
(-x, y, -phi) and negate every length) and reflection (mirror (x, -y, -phi) and swap L and R).
Signed lengths t, u, v are positive forwards; the base words and their sign patterns are::

    0  L t  S u  L v                 CSC        t, u, v >= 0
    1  L t  S u  R v                 CSC        t, u, v >= 0
    2  L t  R u  L v                 C|C|C, C|CC t >= 0, u <= 0
    3  L t  R u  L v                 CC|C       t, u >= 0, v <= 0
    4  L t  R u  L -u  R v           CCu|CuC    t, u >= 0, v <= 0
    5  L t  R u  L u   R v           C|CuCu|C   t, v >= 0, u <= 0
    6  L t  R -pi/2  S u  L v        C|C(pi/2)SC          t >= 0, u, v <= 0
    7  L t  R -pi/2  S u  R v        C|C(pi/2)SC          t >= 0, u, v <= 0
    8  L t  S u  R -pi/2  L v        CSC(pi/2)|C          t, u <= 0, v >= 0
    9  L t  S u  L -pi/2  R v        CSC(pi/2)|C          t, u <= 0, v >= 0
    10 L t  R -pi/2  S u  L -pi/2  R v   C|C(pi/2)SC(pi/2)|C  t, v >= 0, u <= 0

Words 8 and 9 are words 6 and 7 driven backwards (Reeds and Shepp's "backwards" symmetry), written
out directly. Each base word is solved in closed form from the polar coordinates (rho, theta) of one
of two differences of turning-circle centres (the start's left centre is (0, 1))::

    A = goal left centre - start left centre  = (x - sin phi, y - 1 + cos phi)
    B = goal right centre - start left centre = (x + sin phi, y - 1 - cos phi)

Chaining the centres along a word gives, e.g. for word 2, A = 4 sin(u/2) (cos(t - u/2),
sin(t - u/2)); for word 4, B = 2 (2 cos u - 1) (sin a, -cos a) with a = t - u (both roots of
cos u are tried); for word 10, B = rotation(t) (-2, u - 4). Time flip keeps rho and maps theta to
pi - theta, so only two centre differences of each kind are computed per pose pair. Arcs are read
modulo 2 pi in (-pi, pi]. These are the formulas of Reeds and Shepp (1990), section 8, derived
again from the centre chains.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz.steering._jit import EPS, HALF_PI, PI, jit, local_goal, wrap_pi

__all__ = ["PATTERNS", "SIGNS", "rs_solve", "rs_batch"]

# Segment pattern of each base word: (letter, source) with source 0, 1, 2 = t, u, v, 3 = -pi/2 and
# 4 = -u. SIGNS holds the driving direction of each segment (0: the sign of v).
PATTERNS: tuple[tuple[tuple[str, int], ...], ...] = (
    (("L", 0), ("S", 1), ("L", 2)),
    (("L", 0), ("S", 1), ("R", 2)),
    (("L", 0), ("R", 1), ("L", 2)),
    (("L", 0), ("R", 1), ("L", 2)),
    (("L", 0), ("R", 1), ("L", 4), ("R", 2)),
    (("L", 0), ("R", 1), ("L", 1), ("R", 2)),
    (("L", 0), ("R", 3), ("S", 1), ("L", 2)),
    (("L", 0), ("R", 3), ("S", 1), ("R", 2)),
    (("L", 0), ("S", 1), ("R", 3), ("L", 2)),
    (("L", 0), ("S", 1), ("L", 3), ("R", 2)),
    (("L", 0), ("R", 3), ("S", 1), ("L", 3), ("R", 2)),
)
SIGNS: tuple[tuple[int, ...], ...] = (
    (1, 1, 1), (1, 1, 1), (1, -1, 0), (1, 1, -1), (1, 1, -1, -1), (1, -1, -1, 1),
    (1, -1, -1, -1), (1, -1, -1, -1), (-1, -1, -1, 1), (-1, -1, -1, 1), (1, -1, -1, -1, 1),
)

State = tuple[float, int, float, float, float]


@jit
def _take(st: State, length: float, code: int, t: float, u: float, v: float) -> State:
    if length < st[0]:
        return (length, code, t, u, v)
    return st


@jit
def _cheap(st: State, c: int, pf: float, ra: float, ta: float, rb: float, tb: float) -> State:
    """Words 0, 7 and 9 (no transcendental function beyond the polar coordinates)."""
    t = wrap_pi(ta)
    v = wrap_pi(pf - t)
    if t >= -EPS and v >= -EPS:
        st = _take(st, abs(t) + ra + abs(v), c, t, ra, v)
    if rb >= 2.0:
        u = 2.0 - rb
        t = wrap_pi(tb + HALF_PI)
        v = wrap_pi(t + HALF_PI - pf)
        if t >= -EPS and v <= EPS:
            st = _take(st, abs(t) + HALF_PI - u + abs(v), 28 + c, t, u, v)
        t = wrap_pi(tb + PI)
        v = wrap_pi(t - HALF_PI - pf)
        if t <= EPS and v >= -EPS:
            st = _take(st, abs(t) + HALF_PI - u + abs(v), 36 + c, t, u, v)
    return st


@jit
def _rest(st: State, m: int, pr: float, ra: float, ta: float, rb2: float, rb: float,
          tb: float) -> State:
    """Words 1-6, 8 and 10 for both time flips of one reflection ``m``."""
    # 1: L S R
    if rb2 >= 4.0:
        u = math.sqrt(rb2 - 4.0)
        if u < st[0]:
            a = math.atan2(2.0, u)
            for f in range(2):
                pf, tbf = (pr, tb) if f == 0 else (-pr, PI - tb)
                t = wrap_pi(tbf + a)
                v = wrap_pi(t - pf)
                if t >= -EPS and v >= -EPS:
                    st = _take(st, abs(t) + u + abs(v), 4 + 2 * m + f, t, u, v)
    # 2, 3: L R L with a cusp after the first or the second arc
    if ra <= 4.0 and 0.5 * ra < st[0]:
        h = math.asin(min(1.0, 0.25 * ra))
        for f in range(2):
            pf, taf = (pr, ta) if f == 0 else (-pr, PI - ta)
            t = wrap_pi(taf + PI - h)
            v = wrap_pi(pf - t - 2.0 * h)
            if t >= -EPS:
                st = _take(st, abs(t) + 2.0 * h + abs(v), 8 + 2 * m + f, t, -2.0 * h, v)
            t = wrap_pi(taf + h)
            v = wrap_pi(pf - t + 2.0 * h)
            if t >= -EPS and v <= EPS:
                st = _take(st, abs(t) + 2.0 * h + abs(v), 12 + 2 * m + f, t, 2.0 * h, v)
    # 4: L R | L R, both roots of rho_B = 2 |2 cos u - 1|
    if rb <= 2.0:
        for k in range(2):
            u = math.acos(0.25 * (2.0 + rb)) if k == 0 else math.acos(0.25 * (2.0 - rb))
            off = HALF_PI if k == 0 else -HALF_PI
            for f in range(2):
                pf, tbf = (pr, tb) if f == 0 else (-pr, PI - tb)
                t = wrap_pi(tbf + off + u)
                v = wrap_pi(t - 2.0 * u - pf)
                if t >= -EPS and v <= EPS:
                    st = _take(st, abs(t) + 2.0 * u + abs(v), 16 + 2 * m + f, t, u, v)
    # 5: L | R L | R
    cu = (20.0 - rb2) / 16.0
    if -1.0 <= cu <= 1.0:
        u = -math.acos(cu)
        if -2.0 * u < st[0]:
            b = math.atan2(-math.sqrt(1.0 - cu * cu), 2.0 - cu)
            for f in range(2):
                pf, tbf = (pr, tb) if f == 0 else (-pr, PI - tb)
                t = wrap_pi(tbf + HALF_PI - b)
                v = wrap_pi(t - pf)
                if t >= -EPS and v >= -EPS:
                    st = _take(st, abs(t) - 2.0 * u + abs(v), 20 + 2 * m + f, t, u, v)
    # 6, 8: L | R(pi/2) S L and L S R(pi/2) | L
    ra2 = ra * ra
    if ra2 >= 8.0:
        r = math.sqrt(ra2 - 4.0)
        u = 2.0 - r
        if HALF_PI - u < st[0]:
            q = math.atan(0.5 * r)
            for f in range(2):
                pf, taf = (pr, ta) if f == 0 else (-pr, PI - ta)
                t = wrap_pi(taf + PI - q)
                v = wrap_pi(pf - HALF_PI - t)
                if t >= -EPS and v <= EPS:
                    st = _take(st, abs(t) + HALF_PI - u + abs(v), 24 + 2 * m + f, t, u, v)
                t = wrap_pi(taf + HALF_PI + q)
                v = wrap_pi(pf - t - HALF_PI)
                if t <= EPS and v >= -EPS:
                    st = _take(st, abs(t) + HALF_PI - u + abs(v), 32 + 2 * m + f, t, u, v)
    # 10: L | R(pi/2) S L(pi/2) | R
    if rb2 >= 20.0:
        w = math.sqrt(rb2 - 4.0)
        u = 4.0 - w
        if PI - u < st[0]:
            a = math.atan2(w, -2.0)
            for f in range(2):
                pf, tbf = (pr, tb) if f == 0 else (-pr, PI - tb)
                t = wrap_pi(tbf + a)
                v = wrap_pi(t - pf)
                if t >= -EPS and v >= -EPS:
                    st = _take(st, abs(t) + PI - u + abs(v), 40 + 2 * m + f, t, u, v)
    return st


@jit
def rs_solve(x: float, y: float, phi: float) -> State:
    """Shortest Reeds-Shepp word to the local goal: (length, code, t, u, v), radius 1.

    ``code = 4 * base word + 2 * reflected + time flipped``; t, u, v are the base word's signed
    lengths before the time flip. A goal on the start's line within EPS, heading within EPS, is
    reached by the straight line, like in the Dubins solver.
    """
    if abs(y) <= EPS and abs(wrap_pi(phi)) <= EPS:
        return abs(x), 0 if x >= 0.0 else 1, 0.0, abs(x), 0.0
    s = math.sin(phi)
    c = math.cos(phi)
    st = (math.inf, 0, 0.0, 0.0, 0.0)
    # Reflection m = 0, 1: goal (x, sg y, sg phi).
    pr0, pr1 = phi, -phi
    xa0, ya0 = x - s, y - 1.0 + c
    xb0, yb0 = x + s, y - 1.0 - c
    xa1, ya1 = x + s, -y - 1.0 + c
    xb1, yb1 = x - s, -y - 1.0 - c
    ra0 = math.sqrt(xa0 * xa0 + ya0 * ya0)
    ra1 = math.sqrt(xa1 * xa1 + ya1 * ya1)
    rb20 = xb0 * xb0 + yb0 * yb0
    rb21 = xb1 * xb1 + yb1 * yb1
    rb0 = math.sqrt(rb20)
    rb1 = math.sqrt(rb21)
    ta0 = math.atan2(ya0, xa0)
    ta1 = math.atan2(ya1, xa1)
    tb0 = math.atan2(yb0, xb0)
    tb1 = math.atan2(yb1, xb1)
    st = _cheap(st, 0, pr0, ra0, ta0, rb0, tb0)
    st = _cheap(st, 1, -pr0, ra0, PI - ta0, rb0, PI - tb0)
    st = _cheap(st, 2, pr1, ra1, ta1, rb1, tb1)
    st = _cheap(st, 3, -pr1, ra1, PI - ta1, rb1, PI - tb1)
    st = _rest(st, 0, pr0, ra0, ta0, rb20, rb0, tb0)
    st = _rest(st, 1, pr1, ra1, ta1, rb21, rb1, tb1)
    return st


@jit
def rs_batch(q0: NDArray[np.float64], q: NDArray[np.float64], radius: float,
             out: NDArray[np.float64]) -> None:
    """``out[i]`` = shortest Reeds-Shepp length from pose ``q0`` to pose ``q[i]`` (metres)."""
    c0 = math.cos(q0[2])
    s0 = math.sin(q0[2])
    inv_r = 1.0 / radius
    for i in range(q.shape[0]):
        x, y, phi = local_goal(q0[0], q0[1], c0, s0, q0[2], q[i, 0], q[i, 1], q[i, 2], inv_r)
        out[i] = rs_solve(x, y, phi)[0] * radius
