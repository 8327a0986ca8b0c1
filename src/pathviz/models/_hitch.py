"""The trailer's hitch angle along a constant-curvature motion of the car, in closed form.

With signed arc length ``s`` of the car's rear axle (negative in reverse), curvature ``k``,
hitch offset ``a`` (hitch point behind the rear axle) and hitch length ``d`` (hitch to trailer
axle), the hitch angle ``phi`` (car heading minus trailer heading) obeys

    dphi/ds = k - (sin phi - a k cos phi) / d = k + R cos(phi + delta),
    R = hypot(a k, 1) / d,   delta = atan2(1, a k).

With ``psi = phi + delta`` and ``u = tan(psi / 2)`` this is the Riccati equation
``du/ds = alpha - beta u^2`` (``alpha = (k + R) / 2``, ``beta = (R - k) / 2``), which
``u = y1 / y2`` turns into the linear system ``y' = M y``, ``M = [[0, alpha], [beta, 0]]``.
As ``M^2 = alpha beta I``, ``exp(s M) = C(s) I + S(s) M`` (cosh/sinh, cos/sin or 1/s as
``alpha beta`` is positive, negative or zero), and ``psi(s) = 2 atan2(y1, y2)``: the vector never
vanishes, so the formula holds across ``psi = pi`` where ``u`` has a pole. Dividing by
``cosh(omega s)`` keeps it finite for any ``s``. The result is exact up to rounding (about 1e-15
rad per call, tested against a tight numerical integration).

On one segment ``phi(s)`` is monotone (a one-dimensional autonomous equation), so the hitch
angle between two poses of a segment lies between their hitch angles: a limit that holds at a
segment's sampled poses holds all along it, as long as consecutive poses are closer than
``pi - 2 limit`` in hitch angle (:func:`hitch_rate` bounds ``|dphi/ds|``; sampling steps keep it
to hundredths of a radian).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz.steering._jit import TWO_PI, jit

__all__ = ["hitch_along", "hitch_at", "hitch_rate", "body_speed"]


@jit
def hitch_at(phi0: float, k: float, s: float, a: float, d: float) -> float:
    """The hitch angle after the signed distance ``s`` at curvature ``k`` from ``phi0``
    (compiled scalar form of :func:`hitch_along`; wrapped to [-pi, pi))."""
    big_r = math.hypot(a * k, 1.0) / d
    delta = math.atan2(1.0, a * k)
    alpha, beta = 0.5 * (k + big_r), 0.5 * (big_r - k)
    half = 0.5 * (phi0 + delta)
    y1, y2 = math.sin(half), math.cos(half)
    w2 = alpha * beta
    if abs(w2) * s * s < 1e-18:
        c, g = 1.0, s  # exp(sM) = I + sM to rounding
    elif w2 > 0:
        w = math.sqrt(w2)
        c, g = 1.0, math.tanh(w * s) / w  # exp(sM) / cosh(ws)
    else:
        w = math.sqrt(-w2)
        c, g = math.cos(w * s), math.sin(w * s) / w
    psi = 2.0 * math.atan2(c * y1 + g * alpha * y2, c * y2 + g * beta * y1)
    t = psi - delta + math.pi
    return t - TWO_PI * math.floor(t / TWO_PI) - math.pi


@jit
def _fill(phi0: float, k: float, s: NDArray[np.float64], a: float, d: float,
          out: NDArray[np.float64]) -> None:
    for i in range(s.shape[0]):
        out[i] = hitch_at(phi0, k, s[i], a, d)


def hitch_along(phi0: float, k: float, s: NDArray[np.float64] | float, a: float,
                d: float) -> NDArray[np.float64]:
    """Hitch angles after the signed distances ``s`` driven at curvature ``k`` from ``phi0``.

    Parameters
    ----------
    phi0 : hitch angle at ``s = 0``, radians.
    k : curvature of the car's rear axle path, 1/m (positive turns left when driving forwards).
    s : signed distances (N,), metres; negative in reverse.
    a, d : hitch offset and hitch length, metres (``d > 0``).

    Returns
    -------
    (N,) hitch angles wrapped to [-pi, pi).

    Examples
    --------
    Driving straight ahead the trailer settles behind the car; in reverse the angle grows:

    >>> hitch_along(0.3, 0.0, np.array([0.0, 9.0]), 1.0, 3.0).round(4)
    array([0.3  , 0.015])
    >>> float(hitch_along(0.1, 0.0, np.array([-3.0]), 1.0, 3.0)[0]) > 0.25
    True
    """
    s = np.ascontiguousarray(np.atleast_1d(np.asarray(s, dtype=np.float64)))
    out = np.empty(s.shape[0])
    _fill(float(phi0), float(k), s, float(a), float(d), out)
    return out


def hitch_rate(k: float, a: float, d: float) -> float:
    """A bound on ``|dphi/ds|`` at curvature ``k``: ``|k| + hypot(a k, 1) / d`` (rad/m)."""
    return abs(k) + math.hypot(a * k, 1.0) / d


def body_speed(k: float, a: float, d: float, car_reach: float, trailer_reach: float) -> float:
    """How far any point of either body moves per metre the rear axle drives at curvature ``k``.

    A car point within ``car_reach`` of the rear axle moves at most ``1 + car_reach |k|``. The
    hitch point moves ``hypot(1, a k)``; the trailer axle at most that (it moves along the trailer)
    and the trailer turns at most that over ``d``, so a trailer point within ``trailer_reach`` of
    its axle moves at most ``hypot(1, a k) (1 + trailer_reach / d)``.
    """
    return max(1.0 + car_reach * abs(k), math.hypot(1.0, a * k) * (1.0 + trailer_reach / d))
