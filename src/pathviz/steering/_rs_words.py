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
sin(t - u/2)); for word 4, B = 2 (2 cos u - 1) (sin a, -cos a) with a = t - u (the root
cos u = (2 + rho_B) / 4 of the paper; the other one, u > pi/3, never gave a shorter path in
200,000 random trials); for word 10, B = rotation(t) (-2, u - 4). So each word's first arc is
t = arg(z) for z = A or B times a fixed complex number, its last arc v = +-t + b with b known,
and every length is |t| + |v| + the rest. These are the formulas of Reeds and Shepp (1990),
section 8, derived again from the centre chains.

Cost: the batch distance runs this solver for every pair, so atan2 (the expensive part) is only
evaluated for words that may win. Each word first passes sign tests on sin t and sin v (cheap
products of z with cos phi and sin phi, with slack, so no valid word is dropped) and a lower
bound on its length: exact for words 0, 7 and 9, chords |e^(it) - 1| <= |t| for the others. The
least bound of words 0, 7 and 9 stands in for the best length, and that word is solved only if
no other word beats it; about two atan2 per pair remain. Time
flip maps A = (a, b) to (-a, b), so two differences of each kind serve all 44 candidates.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz.steering._jit import (
    EPS,
    HALF_PI,
    INV_TWO_PI,
    PI,
    TWO_PI,
    jit,
    local_goal,
    wrap_pi,
)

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

SLACK = 1e-9
"""Relative slack of the sign pre-tests on sines (the exact tests allow EPS on the angles)."""
MARGIN = 1e-9
"""Lower bounds are lowered by this (radius units) before they prune, far above rounding."""


@jit
def _lb_wrap(a: float) -> float:
    """The representative of ``a`` modulo 2 pi in [-MARGIN, 2 pi - MARGIN)."""
    b = a + MARGIN
    return b - TWO_PI * math.floor(b * INV_TWO_PI) - MARGIN


@jit
def _bound(zr: float, zi: float, zn: float, ts: float, vk: float, cb: float, sb: float,
           vs: float, rest: float, lbd: float, best: float) -> float:
    """A lower bound on the length of one word, or inf where its sign pre-tests fail.

    The word's first arc is t = arg(zr + i zi), |z| = zn, driven in direction ``ts``; its last
    arc is v = vk t + b modulo 2 pi (cb, sb = cos b, sin b), driven in direction ``vs`` (0:
    either); its length is |t| + |v| + rest, and ``lbd`` bounds |t| + |v| from below. Chord
    bounds (|a| >= |e^(ia) - 1|) are only computed while the bound is below ``best``.
    """
    sl = SLACK * zn
    if ts * zi < -sl:
        return math.inf
    zvi = vk * zi
    cv = cb * zr - sb * zvi  # e^(iv) zn
    sv = sb * zr + cb * zvi
    if vs * sv < -sl:
        return math.inf
    lb = rest + lbd
    if lb - MARGIN < best and zn > 0.0:
        chords = (math.sqrt((zr - zn) ** 2 + zi * zi) + math.sqrt((cv - zn) ** 2 + sv * sv)) / zn
        lb = max(lb, rest + chords)
    return lb


@jit
def _exact(st: State, code: int, zr: float, zi: float, ts: float, vk: float, b: float, vs: float,
           rest: float, u: float) -> State:
    """The word of :func:`_bound` solved exactly, kept in ``st`` if valid and shorter."""
    t = math.atan2(zi, zr)
    if ts * t < -EPS:
        return st
    v = wrap_pi(vk * t + b)
    if vs * v < -EPS:
        return st
    length = abs(t) + abs(v) + rest
    if length < st[0]:
        return (length, code, t, u, v)
    return st


@jit
def _cand(st: State, code: int, zr: float, zi: float, zn: float, ts: float, vk: float, b: float,
          cb: float, sb: float, vs: float, rest: float, u: float, lbd: float) -> State:
    """Solve one word exactly unless its lower bound shows that it cannot beat ``st``."""
    if _bound(zr, zi, zn, ts, vk, cb, sb, vs, rest, lbd, st[0]) - MARGIN >= st[0]:
        return st
    return _exact(st, code, zr, zi, ts, vk, b, vs, rest, u)


@jit
def _centres(x: float, y: float, s: float, c: float, m: int) -> tuple[float, float, float, float]:
    """Centre differences A and B of reflection ``m`` (goal (x, -y, -phi) when m = 1)."""
    sg = 1.0 - 2.0 * m
    return x - sg * s, sg * y - 1.0 + c, x + sg * s, sg * y - 1.0 - c


Args = tuple[int, float, float, float, float, float, float, float, float, float, float, float,
             float]


@jit
def _cheap_args(j: int, f: int, m: int, phi: float, s: float, c: float, xa: float, ya: float,
                xb: float, yb: float, ra: float, rb: float) -> Args:
    """Arguments of :func:`_cand` for word 0, 7 or 9 (j = 0, 1, 2), whose bounds are exact.

    Returns (code, zr, zi, zn, ts, vk, b, cb, sb, vs, rest, u, lbd); zn < 0 if infeasible.
    """
    fs = 1.0 - 2.0 * f
    sg = fs * (1.0 - 2.0 * m)
    pf, sf = sg * phi, sg * s
    k = 2 * m + f
    if j == 0:
        return (k, fs * xa, ya, ra, 1.0, -1.0, pf, c, sf, 1.0, ra, ra, _lb_wrap(pf))
    u = 2.0 - rb
    zn = rb if rb >= 2.0 else -1.0
    if j == 1:
        return (28 + k, -yb, fs * xb, zn, 1.0, 1.0, HALF_PI - pf, sf, c, -1.0, HALF_PI - u, u,
                _lb_wrap(pf - HALF_PI))
    return (36 + k, -fs * xb, -yb, zn, -1.0, 1.0, -HALF_PI - pf, -sf, -c, 1.0, HALF_PI - u, u,
            _lb_wrap(-HALF_PI - pf))


@jit
def _cheap_pick(low: float, pick: Args, m: int, phi: float, s: float, c: float, xa: float,
                ya: float, xb: float, yb: float, ra: float, rb: float) -> tuple[float, Args]:
    """The word 0, 7 or 9 of reflection ``m`` with the least bound, if below ``low``."""
    for f in range(2):
        for j in range(3):
            a = _cheap_args(j, f, m, phi, s, c, xa, ya, xb, yb, ra, rb)
            if a[3] >= 0.0:
                lb = _bound(a[1], a[2], a[3], a[4], a[5], a[7], a[8], a[9], a[10], a[12],
                            -math.inf)
                if lb < low:
                    low, pick = lb, a
    return low, pick


@jit
def _cheap_all(st: State, m: int, phi: float, s: float, c: float, xa: float, ya: float,
               xb: float, yb: float, ra: float, rb: float) -> State:
    """Words 0, 7 and 9 of reflection ``m``, each solved unless its bound rules it out."""
    for f in range(2):
        for j in range(3):
            a = _cheap_args(j, f, m, phi, s, c, xa, ya, xb, yb, ra, rb)
            if a[3] >= 0.0:
                st = _cand(st, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10],
                           a[11], a[12])
    return st


@jit
def _rest(st: State, m: int, phi: float, s: float, c: float, xa: float, ya: float, xb: float,
          yb: float, ra: float, rb: float) -> State:
    """Words 1-6, 8 and 10 of reflection ``m``, for both time flips."""
    ra2 = xa * xa + ya * ya
    rb2 = xb * xb + yb * yb
    turn = abs(wrap_pi(phi))  # |t| + |v| >= |t - v| = |phi| for words 1, 5 and 10
    # 1: L S R
    if rb2 >= 4.0:
        u = math.sqrt(rb2 - 4.0)
        if u + turn - MARGIN < st[0]:
            for f in range(2):
                fs = 1.0 - 2.0 * f
                pf, sf, xbf = fs * (1.0 - 2.0 * m) * phi, fs * (1.0 - 2.0 * m) * s, fs * xb
                st = _cand(st, 4 + 2 * m + f, xbf * u - 2.0 * yb, 2.0 * xbf + yb * u, rb2, 1.0,
                           1.0, -pf, c, -sf, 1.0, u, u, turn)
    # 6, 8: L | R(pi/2) S L and L S R(pi/2) | L; heading phi = t + pi/2 + v
    if ra2 >= 8.0:
        r = math.sqrt(ra2 - 4.0)
        u = 2.0 - r
        pr = (1.0 - 2.0 * m) * phi
        q0, q1 = abs(wrap_pi(pr - HALF_PI)), abs(wrap_pi(-pr - HALF_PI))
        if HALF_PI - u + min(q0, q1) - MARGIN < st[0]:
            for f in range(2):
                fs = 1.0 - 2.0 * f
                pf, sf, xaf = fs * (1.0 - 2.0 * m) * phi, fs * (1.0 - 2.0 * m) * s, fs * xa
                q = q0 if f == 0 else q1
                st = _cand(st, 24 + 2 * m + f, -2.0 * xaf - r * ya, r * xaf - 2.0 * ya, ra2, 1.0,
                           -1.0, pf - HALF_PI, sf, -c, -1.0, HALF_PI - u, u, q)
                st = _cand(st, 32 + 2 * m + f, -r * xaf - 2.0 * ya, 2.0 * xaf - r * ya, ra2, -1.0,
                           -1.0, pf - HALF_PI, sf, -c, 1.0, HALF_PI - u, u, q)
    # 10: L | R(pi/2) S L(pi/2) | R
    if rb2 >= 20.0:
        w = math.sqrt(rb2 - 4.0)
        u = 4.0 - w
        if PI - u + turn - MARGIN < st[0]:
            for f in range(2):
                fs = 1.0 - 2.0 * f
                pf, sf, xbf = fs * (1.0 - 2.0 * m) * phi, fs * (1.0 - 2.0 * m) * s, fs * xb
                st = _cand(st, 40 + 2 * m + f, -2.0 * xbf - w * yb, w * xbf - 2.0 * yb, rb2, 1.0,
                           1.0, -pf, c, -sf, 1.0, PI - u, u, turn)
    # 2, 3: L R L with a cusp after the first or the second arc; phi = t -/+ 2h + v
    if ra <= 4.0 and 0.5 * ra - MARGIN < st[0]:
        sh = 0.25 * ra
        ch = math.sqrt(max(0.0, 1.0 - sh * sh))
        h = math.asin(min(1.0, sh))
        c2, s2 = 1.0 - 2.0 * sh * sh, 2.0 * sh * ch
        for f in range(2):
            fs = 1.0 - 2.0 * f
            pf, sf, xaf = fs * (1.0 - 2.0 * m) * phi, fs * (1.0 - 2.0 * m) * s, fs * xa
            st = _cand(st, 8 + 2 * m + f, -xaf * ch - ya * sh, xaf * sh - ya * ch, ra, 1.0, -1.0,
                       pf - 2.0 * h, c * c2 + sf * s2, sf * c2 - c * s2, 0.0, 2.0 * h, -2.0 * h,
                       abs(wrap_pi(pf - 2.0 * h)))
            st = _cand(st, 12 + 2 * m + f, xaf * ch - ya * sh, xaf * sh + ya * ch, ra, 1.0, -1.0,
                       pf + 2.0 * h, c * c2 - sf * s2, sf * c2 + c * s2, -1.0, 2.0 * h, 2.0 * h,
                       abs(wrap_pi(pf + 2.0 * h)))
    # 4: L R | L R, from rho_B = 2 (2 cos u - 1) (the other root, u > pi/3, is never shorter)
    if rb <= 2.0:
        cu = 0.25 * (2.0 + rb)
        su = math.sqrt(max(0.0, 1.0 - cu * cu))
        u = math.acos(cu)
        if 2.0 * u - MARGIN < st[0]:
            c2, s2 = 1.0 - 2.0 * su * su, 2.0 * su * cu
            for f in range(2):
                fs = 1.0 - 2.0 * f
                pf, sf, xbf = fs * (1.0 - 2.0 * m) * phi, fs * (1.0 - 2.0 * m) * s, fs * xb
                cc, ss = c2 * c - s2 * sf, s2 * c + c2 * sf  # cos, sin of 2 u + phi
                st = _cand(st, 16 + 2 * m + f, -xbf * su - yb * cu, xbf * cu - yb * su, rb, 1.0,
                           1.0, -2.0 * u - pf, cc, -ss, -1.0, 2.0 * u, u, _lb_wrap(2.0 * u + pf))
    # 5: L | R L | R
    cu = (20.0 - rb2) / 16.0
    if -1.0 <= cu <= 1.0:
        u = -math.acos(cu)
        if turn - 2.0 * u - MARGIN < st[0]:
            sq = math.sqrt(max(0.0, 1.0 - cu * cu))
            zn = rb * math.sqrt(5.0 - 4.0 * cu)
            for f in range(2):
                fs = 1.0 - 2.0 * f
                pf, sf, xbf = fs * (1.0 - 2.0 * m) * phi, fs * (1.0 - 2.0 * m) * s, fs * xb
                st = _cand(st, 20 + 2 * m + f, -xbf * sq - yb * (2.0 - cu),
                           xbf * (2.0 - cu) - yb * sq, zn, 1.0, 1.0, -pf, c, -sf, 1.0, -2.0 * u,
                           u, turn)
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
    xa0, ya0, xb0, yb0 = _centres(x, y, s, c, 0)
    xa1, ya1, xb1, yb1 = _centres(x, y, s, c, 1)
    ra0 = math.sqrt(xa0 * xa0 + ya0 * ya0)
    rb0 = math.sqrt(xb0 * xb0 + yb0 * yb0)
    ra1 = math.sqrt(xa1 * xa1 + ya1 * ya1)
    rb1 = math.sqrt(xb1 * xb1 + yb1 * yb1)
    # Words 0, 7 and 9 have exact bounds. The least one stands in for the best length (code -1)
    # while the other words are tried, and is solved only if none of them beats it.
    pick = _cheap_args(0, 0, 0, phi, s, c, xa0, ya0, xb0, yb0, ra0, rb0)
    low, pick = _cheap_pick(math.inf, pick, 0, phi, s, c, xa0, ya0, xb0, yb0, ra0, rb0)
    low, pick = _cheap_pick(low, pick, 1, phi, s, c, xa1, ya1, xb1, yb1, ra1, rb1)
    st = (low, -1, 0.0, 0.0, 0.0)
    st = _rest(st, 0, phi, s, c, xa0, ya0, xb0, yb0, ra0, rb0)
    st = _rest(st, 1, phi, s, c, xa1, ya1, xb1, yb1, ra1, rb1)
    if st[1] >= 0:
        return st
    if low < math.inf:
        st = _exact((math.inf, 0, 0.0, 0.0, 0.0), pick[0], pick[1], pick[2], pick[4], pick[5],
                    pick[6], pick[9], pick[10], pick[11])
        if st[0] <= low + MARGIN:
            return st
    # The stand-in failed its exact test (a boundary case): try every word.
    st = (math.inf, 0, 0.0, 0.0, 0.0)
    st = _cheap_all(st, 0, phi, s, c, xa0, ya0, xb0, yb0, ra0, rb0)
    st = _cheap_all(st, 1, phi, s, c, xa1, ya1, xb1, yb1, ra1, rb1)
    st = _rest(st, 0, phi, s, c, xa0, ya0, xb0, yb0, ra0, rb0)
    return _rest(st, 1, phi, s, c, xa1, ya1, xb1, yb1, ra1, rb1)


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
