"""Hypothesis strategies for the collision-structure tests: bounds, convex obstacles, poses."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import strategies as st
from numpy.typing import NDArray

__all__ = ["bounds", "obstacle", "obstacles", "query_box", "footprint", "poses"]

bounds = st.tuples(st.integers(4, 16), st.integers(4, 16)).map(
    lambda wh: np.array([0.0, 0.0, float(wh[0]), float(wh[1])]))


@st.composite
def obstacle(draw: st.DrawFn, w: float = 16.0, h: float = 16.0) -> NDArray[np.float64]:
    """A convex polygon: a regular n-gon, or a triangle on the quarter-metre lattice (whose
    edges often lie exactly on cell boundaries, so touching is exercised)."""
    if draw(st.booleans()):
        cx = draw(st.floats(0, w, allow_nan=False))
        cy = draw(st.floats(0, h, allow_nan=False))
        r = draw(st.floats(0.05, 3.0))
        n = draw(st.integers(3, 8))
        a0 = draw(st.floats(0, 2 * math.pi))
        a = a0 + np.arange(n) * 2 * math.pi / n
        return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])
    x, y = draw(st.integers(0, int(4 * w))) / 4, draw(st.integers(0, int(4 * h))) / 4
    a = draw(st.integers(1, 12)) / 4 * draw(st.sampled_from([1, -1]))
    b, c = draw(st.integers(-12, 12)) / 4, draw(st.integers(1, 12)) / 4
    return np.array([[x, y], [x + a, y], [x + b, y + c]])


obstacles = st.lists(obstacle(), min_size=0, max_size=12)


@st.composite
def query_box(draw: st.DrawFn) -> NDArray[np.float64]:
    x = draw(st.floats(-1, 17))
    y = draw(st.floats(-1, 17))
    return np.array([x, y, x + draw(st.floats(0, 5)), y + draw(st.floats(0, 5))])


@st.composite
def footprint(draw: st.DrawFn) -> NDArray[np.float64]:
    """A robot rectangle about its reference point, from a small disc-like to a long car."""
    back = draw(st.floats(0.1, 1.5))
    front = draw(st.floats(0.1, 4.0))
    half = draw(st.floats(0.1, 1.0))
    return np.array([[-back, -half], [front, -half], [front, half], [-back, half]])


@st.composite
def poses(draw: st.DrawFn, n: int = 12) -> NDArray[np.float64]:
    rows = [[draw(st.floats(-1, 17)), draw(st.floats(-1, 17)), draw(st.floats(-4, 4))]
            for _ in range(draw(st.integers(1, n)))]
    return np.array(rows, dtype=np.float64)
