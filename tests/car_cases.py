"""Shared by the Dubins and Reeds-Shepp tests: an independent integrator, OMPL lengths and the
pose pairs (uniform and degenerate) they are compared on."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import strategies as st

from pathviz.steering.base import Kind, LocalPath


def integrate(path: LocalPath) -> np.ndarray:
    """The pose reached by chaining the segments' motions from ``path.start`` (own formulas)."""
    x, y, th = (float(v) for v in path.start[:3])
    r = path.radius
    for seg in path.segments:
        s = seg.direction * seg.length
        if seg.kind is Kind.STRAIGHT:
            assert seg.turn == 0.0
            x, y = x + s * math.cos(th), y + s * math.sin(th)
            continue
        side = 1.0 if seg.kind is Kind.LEFT else -1.0
        assert seg.kind in (Kind.LEFT, Kind.RIGHT)
        assert seg.turn == pytest.approx(side * s / r, rel=1e-12, abs=1e-15)
        th1 = th + side * s / r
        x += side * r * (math.sin(th1) - math.sin(th))
        y -= side * r * (math.cos(th1) - math.cos(th))
        th = th1
    return np.array([x, y, th])


def wrapped(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def assert_reaches(path: LocalPath, goal: np.ndarray) -> None:
    end = integrate(path)
    assert math.hypot(end[0] - goal[0], end[1] - goal[1]) <= 1e-9 * max(path.radius, 1.0)
    assert abs(wrapped(end[2] - goal[2])) <= 1e-9


def ompl_lengths(space, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
    """OMPL's ``space.distance`` for each pair of rows of ``q0`` and ``q1``."""
    a, b = space.allocState(), space.allocState()
    out = np.empty(len(q0))
    for i in range(len(q0)):
        a.setX(q0[i, 0]), a.setY(q0[i, 1]), a.setYaw(q0[i, 2])
        b.setX(q1[i, 0]), b.setY(q1[i, 1]), b.setYaw(q1[i, 2])
        out[i] = space.distance(a, b)
    return out


def pose_pairs(rng: np.random.Generator, radius: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """``n`` pose pairs: 7/12 uniform at scales from 0.01 r to 100 r, 5/12 degenerate.

    The degenerate kinds are the same pose, the same position with another heading, goals on the
    start's line of travel (ahead or behind), goals beside the start at distances where word
    families meet, and goals within 1e-7 r of the start.
    """
    k = n // 12

    def poses(m: int, spread: float) -> np.ndarray:
        return np.column_stack([rng.uniform(-spread, spread, (m, 2)), rng.uniform(-7, 7, m)])

    q0 = poses(12 * k, 5 * radius)
    scales = np.repeat([0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 100.0], k)[:, None] * [1.0, 1.0, 0.0]
    uniform = q0[: 7 * k] + poses(7 * k, 1.0) * (scales + [0.0, 0.0, 1.0])
    same, other, along, side, tiny = (q0[(7 + j) * k : (8 + j) * k].copy() for j in range(5))
    other[:, 2] += rng.choice([np.pi, -np.pi, np.pi / 2, 2 * np.pi, 1e-7, 3.0], k)
    d = rng.choice([1e-9, 1e-5, 0.3, 2.0, 40.0], k) * radius * rng.choice([-1.0, 1.0], k)
    along[:, 0] += d * np.cos(along[:, 2])
    along[:, 1] += d * np.sin(along[:, 2])
    along[:, 2] += rng.choice([0.0, np.pi, -2 * np.pi, 4 * np.pi], k)
    d = rng.choice([1.0, 2.0, 4.0, 2 * math.sqrt(5), 6.0], k) * radius * rng.choice([-1, 1], k)
    side[:, 0] -= d * np.sin(side[:, 2])
    side[:, 1] += d * np.cos(side[:, 2])
    side[:, 2] += rng.choice([0.0, np.pi, np.pi / 2], k)
    tiny += rng.normal(0.0, 1e-7 * radius, tiny.shape)
    return q0, np.concatenate([uniform, same, other, along, side, tiny])


# Hypothesis strategies for poses (any heading range) and radii.
coord = st.floats(-30.0, 30.0, allow_nan=False)
heading = st.floats(-20.0, 20.0, allow_nan=False)
pose = st.tuples(coord, coord, heading).map(np.array)
radius_st = st.sampled_from([0.2, 1.0, 2.5, 10.0])
near = st.tuples(st.floats(-3, 3), st.floats(-3, 3), heading).map(np.array)
