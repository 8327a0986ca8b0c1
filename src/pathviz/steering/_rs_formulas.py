"""The closed-form word solutions of Reeds and Shepp (1990), section 8 (8.1-8.11).

Each base formula solves one left-first word in the goal frame scaled to radius 1 and returns its
signed segment lengths (positive forwards), or None where the word has no solution; the other
words follow from these by the paper's symmetries (:mod:`pathviz.steering.words`).
"""

from __future__ import annotations

import math
from collections.abc import Callable

__all__ = ["BASES", "TOL", "Values", "pi_wrap", "polar", "pos_wrap"]

TOL = 1e-10  # slack (radius units) of the sign tests on segment lengths
_HALF = 0.5 * math.pi

def pi_wrap(a: float) -> float:
    """``a`` modulo 2 pi in (-pi, pi]."""
    r = math.fmod(a, 2 * math.pi)
    if r <= -math.pi:
        r += 2 * math.pi
    elif r > math.pi:
        r -= 2 * math.pi
    return r


def pos_wrap(a: float) -> float:
    """``a`` modulo 2 pi in [0, 2 pi)."""
    r = math.fmod(a, 2 * math.pi)
    return r + 2 * math.pi if r < 0 else r


def polar(x: float, y: float) -> tuple[float, float]:
    return math.hypot(x, y), math.atan2(y, x)


# -- the eight base formulas of Reeds and Shepp (1990), section 8 -------------------------------
# Each returns the signed segment lengths (positive forwards) of a left-first word, or None.
Values = tuple[float, ...]


def _lsl(x: float, y: float, phi: float) -> Values | None:  # 8.1
    u, t = polar(x - math.sin(phi), y - 1 + math.cos(phi))
    v = pi_wrap(phi - t)
    return (t, u, v) if t >= -TOL and v >= -TOL else None


def _lsr(x: float, y: float, phi: float) -> Values | None:  # 8.2
    rho, theta = polar(x + math.sin(phi), y - 1 - math.cos(phi))
    if rho * rho < 4:
        return None
    u = math.sqrt(rho * rho - 4)
    t = pi_wrap(theta + math.atan2(2, u))
    v = pi_wrap(t - phi)
    return (t, u, v) if t >= -TOL and v >= -TOL else None


def _lrl(x: float, y: float, phi: float) -> Values | None:  # 8.3, 8.4 (any sign of v)
    rho, theta = polar(x - math.sin(phi), y - 1 + math.cos(phi))
    if rho > 4:
        return None
    u = -2 * math.asin(rho / 4)
    t = pi_wrap(theta + u / 2 + math.pi)
    v = pi_wrap(phi - t + u)
    return (t, u, v) if t >= -TOL and u <= TOL else None


def _tau_omega(u: float, v: float, xi: float, eta: float, phi: float) -> tuple[float, float]:
    delta = pi_wrap(u - v)
    a = math.sin(u) - math.sin(delta)
    b = math.cos(u) - math.cos(delta) - 1
    t1 = math.atan2(eta * a - xi * b, xi * a + eta * b)
    t2 = 2 * (math.cos(delta) - math.cos(v) - math.cos(u)) + 3
    tau = pi_wrap(t1 + math.pi) if t2 < 0 else pi_wrap(t1)
    return tau, pi_wrap(tau - u + v - phi)


def _lrlr_in(x: float, y: float, phi: float) -> Values | None:  # 8.7: L+ R+u | L-u R-
    xi, eta = x + math.sin(phi), y - 1 - math.cos(phi)
    c = (2 + math.hypot(xi, eta)) / 4
    if c > 1:
        return None
    u = math.acos(c)
    t, v = _tau_omega(u, -u, xi, eta, phi)
    return (t, u, -u, v) if t >= -TOL and v <= TOL else None


def _lrlr_out(x: float, y: float, phi: float) -> Values | None:  # 8.8: L+ | R-u L-u | R+
    xi, eta = x + math.sin(phi), y - 1 - math.cos(phi)
    c = (20 - xi * xi - eta * eta) / 16
    if not -1 <= c <= 1:
        return None
    u = -math.acos(c)
    t, v = _tau_omega(u, u, xi, eta, phi)
    return (t, u, u, v) if t >= -TOL and v >= -TOL else None


def _lrsl(x: float, y: float, phi: float) -> Values | None:  # 8.9: L+ | R-(pi/2) S- L-
    rho, theta = polar(x - math.sin(phi), y - 1 + math.cos(phi))
    if rho < 2:
        return None
    r = math.sqrt(rho * rho - 4)
    u = 2 - r
    t = pi_wrap(theta + math.atan2(r, -2))
    v = pi_wrap(phi - _HALF - t)
    return (t, -_HALF, u, v) if t >= -TOL and u <= TOL and v <= TOL else None


def _lrsr(x: float, y: float, phi: float) -> Values | None:  # 8.10: L+ | R-(pi/2) S- R-
    rho, t = polar(-(y - 1 - math.cos(phi)), x + math.sin(phi))
    if rho < 2:
        return None
    u = 2 - rho
    v = pi_wrap(t + _HALF - phi)
    return (t, -_HALF, u, v) if t >= -TOL and u <= TOL and v <= TOL else None


def _lrslr(x: float, y: float, phi: float) -> Values | None:  # 8.11: L+ | R-(pi/2) S- L-(pi/2) | R+
    xi, eta = x + math.sin(phi), y - 1 - math.cos(phi)
    rho = math.hypot(xi, eta)
    if rho < 2:
        return None
    u = 4 - math.sqrt(rho * rho - 4)
    if u > TOL:
        return None
    t = pi_wrap(math.atan2((4 - u) * xi - 2 * eta, -2 * xi + (u - 4) * eta))
    v = pi_wrap(t - phi)
    return (t, -_HALF, u, -_HALF, v) if t >= -TOL and v >= -TOL else None


Solver = Callable[[float, float, float], "Values | None"]
# (solver, letters, nominal driving directions (0: the sign of the last length), family, whether
# the word is also solved backwards)
BASES: tuple[tuple[Solver, str, tuple[int, ...], str, bool], ...] = (
    (_lrl, "LRL", (1, -1, 0), "", True),
    (_lsl, "LSL", (1, 1, 1), "CSC", False),
    (_lsr, "LSR", (1, 1, 1), "CSC", False),
    (_lrlr_in, "LRLR", (1, 1, -1, -1), "CC_b|C_bC", False),
    (_lrlr_out, "LRLR", (1, -1, -1, 1), "C|C_bC_b|C", False),
    (_lrsl, "LRSL", (1, -1, -1, -1), "C|C_pi/2SC", True),
    (_lrsr, "LRSR", (1, -1, -1, -1), "C|C_pi/2SC", True),
    (_lrslr, "LRSLR", (1, -1, -1, -1, 1), "C|C_pi/2SC_pi/2|C", False),
)
