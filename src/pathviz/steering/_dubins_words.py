"""Compiled solver for the six Dubins words, for one pose pair or a batch.

Coordinates are the goal in the start frame divided by the turning radius. A left arc's centre sits
one unit left of the car, a right arc's one unit right. With the start at the origin heading 0 its
left centre is (0, 1); the goal's left centre is (x - sin phi, y + cos phi) and its right centre
(x + sin phi, y - cos phi). Each word is solved in closed form from the polar coordinates
(rho, theta) of one of two centre differences::

    A = goal left centre - start left centre  = (x - sin phi, y - 1 + cos phi)
    B = goal right centre - start left centre = (x + sin phi, y - 1 - cos phi)

    LSL  t = theta_A,                 u = rho_A,                  v = phi - t
    LSR  t = theta_B + atan2(2, u),   u = sqrt(rho_B^2 - 4),      v = t - phi
    LRL  t = theta_A + u / 2,         u = 2 pi - 2 asin(rho_A / 4) (or 2 asin), v = phi - t + u

with arcs read modulo 2 pi in [0, 2 pi). The right-first words are the left-first words of the
mirrored goal (x, -y, -phi).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz.steering._jit import EPS, TWO_PI, jit, local_goal, wrap_2pi, wrap_pi

__all__ = ["WORDS", "dubins_solve", "dubins_batch"]

WORDS = ("LSL", "RSR", "LSR", "RSL", "LRL", "RLR")
"""Word names by code: code 2 k + m is the left-first word k, mirrored when m = 1."""


@jit
def dubins_solve(x: float, y: float, phi: float) -> tuple[float, int, float, float, float]:
    """Shortest Dubins word to the local goal: (length, word code, t, u, v), radius 1.

    A goal ahead on the start's line within EPS, heading within EPS, is reached by the straight
    line: rounding would otherwise turn some such goals into loops.
    """
    if x >= 0.0 and abs(y) <= EPS and abs(wrap_pi(phi)) <= EPS:
        return x, 0, 0.0, x, 0.0
    s = math.sin(phi)
    c = math.cos(phi)
    best = math.inf
    code = 0
    bt = 0.0
    bu = 0.0
    bv = 0.0
    for m in range(2):
        sg = 1.0 - 2.0 * m
        yr = sg * y
        pr = sg * phi
        sr = sg * s
        xa = x - sr
        ya = yr - 1.0 + c
        xb = x + sr
        yb = yr - 1.0 - c
        rho_a2 = xa * xa + ya * ya
        rho_b2 = xb * xb + yb * yb
        th_a = math.atan2(ya, xa)
        # LSL / RSR
        u = math.sqrt(rho_a2)
        t = wrap_2pi(th_a)
        v = wrap_2pi(pr - t)
        length = t + u + v
        if length < best:
            best, code, bt, bu, bv = length, m, t, u, v
        # LSR / RSL
        if rho_b2 >= 4.0:
            u = math.sqrt(rho_b2 - 4.0)
            if u < best:
                # t = theta_B + atan2(2, u) = arg(B (u + 2i))
                t = wrap_2pi(math.atan2(2.0 * xb + yb * u, xb * u - 2.0 * yb))
                v = wrap_2pi(t - pr)
                length = t + u + v
                if length < best:
                    best, code, bt, bu, bv = length, 2 + m, t, u, v
        # LRL / RLR, both roots of the middle arc
        if rho_a2 <= 16.0 and 0.5 * math.sqrt(rho_a2) < best:  # u >= 2 asin(rho / 4) >= rho / 2
            half = math.asin(min(1.0, 0.25 * math.sqrt(rho_a2)))
            for k in range(2):
                u = 2.0 * half if k == 0 else TWO_PI - 2.0 * half
                t = wrap_2pi(th_a + 0.5 * u)
                v = wrap_2pi(pr - t + u)
                length = t + u + v
                if length < best:
                    best, code, bt, bu, bv = length, 4 + m, t, u, v
    return best, code, bt, bu, bv


@jit
def dubins_batch(q0: NDArray[np.float64], q: NDArray[np.float64], radius: float,
                 out: NDArray[np.float64]) -> None:
    """``out[i]`` = shortest Dubins length from pose ``q0`` to pose ``q[i]`` (metres)."""
    c0 = math.cos(q0[2])
    s0 = math.sin(q0[2])
    inv_r = 1.0 / radius
    for i in range(q.shape[0]):
        x, y, phi = local_goal(q0[0], q0[1], c0, s0, q0[2], q[i, 0], q[i, 1], q[i, 2], inv_r)
        out[i] = dubins_solve(x, y, phi)[0] * radius
