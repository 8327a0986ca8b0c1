"""Angle helpers in radians, vectorised over numpy arrays."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["wrap_to_pi", "angle_diff", "TWO_PI"]

TWO_PI = 2.0 * np.pi


def wrap_to_pi(angle: ArrayLike) -> NDArray[np.float64]:
    """Wrap angles to the half-open interval [-pi, pi).

    Examples
    --------
    >>> float(wrap_to_pi(3 * np.pi / 2))
    -1.5707963267948966
    >>> float(wrap_to_pi(np.pi))
    -3.141592653589793
    """
    if isinstance(angle, float | int):
        if -np.pi <= angle < np.pi:
            return np.float64(angle)  # type: ignore[return-value]
        return np.float64(np.mod(angle + np.pi, TWO_PI) - np.pi)  # type: ignore[return-value]
    a = np.asarray(angle, dtype=np.float64)
    wrapped = np.mod(a + np.pi, TWO_PI) - np.pi
    # Angles already in range come back bit for bit (exact endpoints stay exact).
    return np.where((a >= -np.pi) & (a < np.pi), a, wrapped)


def angle_diff(a: ArrayLike, b: ArrayLike) -> NDArray[np.float64]:
    """Signed shortest rotation from ``b`` to ``a`` (that is ``a - b`` wrapped), in [-pi, pi).

    Examples
    --------
    >>> round(float(angle_diff(0.1, 2 * np.pi - 0.1)), 12)
    0.2
    """
    return wrap_to_pi(np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64))
