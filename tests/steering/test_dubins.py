"""Dubins steering: lengths against OMPL, and the paths' geometry checked independently."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from ompl import base as ob

from car_cases import assert_reaches, near, ompl_lengths, pose, pose_pairs, radius_st, wrapped
from pathviz.steering.dubins import dubins_distance, dubins_lower_bound, dubins_path

RADII = (0.05, 0.4, 1.0, 3.7)
REL = 1e-6
ABS = 1e-7
SNAP = 2e-12
"""Lengths may differ from the exact ones by ~1e-12 r: arcs and offsets below 1e-12 r are zero."""
WORDS = {"LSL", "RSR", "LSR", "RSL", "LRL", "RLR"}


# -- OMPL oracle -----------------------------------------------------------------------------
@pytest.mark.parametrize("radius", RADII)
def test_lengths_match_ompl(radius: float) -> None:
    """12,000 pairs over four radii agree with OMPL to 1e-6 relative and are never longer.

    The exceptions are goals within ~1e-6 r of the start: OMPL accepts arcs down to -1e-6 r and
    returns the straight-line distance for nearly coincident poses, so there its length can be
    shorter than any forward path. Each such pair is checked: OMPL's own path, interpolated to
    a millionth before its end, is farther from the goal than that last millionth could drive,
    and ours reaches the goal. Where OMPL is the longer one (rounding decides between a straight
    line and a loop just ahead of the start), our path must be valid.
    """
    rng = np.random.default_rng(int(radius * 1000) + 1)
    q0, q1 = pose_pairs(rng, radius, 3000)
    mine = np.array([dubins_distance(q0[i], q1[i : i + 1], radius)[0] for i in range(len(q0))])
    ref = ompl_lengths(ob.DubinsStateSpace(radius, False), q0, q1)  # one-way length
    tol = REL * ref + ABS * radius
    euclid = np.hypot(*(q1[:, :2] - q0[:, :2]).T)
    longer = np.flatnonzero(mine > ref + tol)
    shorter = np.flatnonzero(mine < ref - tol)
    for i in longer:
        assert euclid[i] < 1e-6 * radius
        assert ompl_misses_goal(radius, q0[i], q1[i], ref[i])
    for i in np.concatenate([longer, shorter]):
        assert_reaches(dubins_path(q0[i], q1[i], radius), q1[i])
    assert np.all(euclid[shorter] < 1e-4 * radius)
    assert shorter.size <= 0.01 * len(q0)
    fair = mine <= ref + tol
    conditioned = fair & (ref > 1e-3 * radius)
    assert np.all(np.abs(mine - ref)[fair] <= tol[fair])
    assert np.max(np.abs(mine - ref)[conditioned] / ref[conditioned]) <= REL


def ompl_misses_goal(radius: float, p: np.ndarray, q: np.ndarray, length: float) -> bool:
    """Whether OMPL's own path of ``length`` from ``p`` cannot end on ``q``."""
    space = ob.DubinsStateSpace(radius, False)
    a, b, o = space.allocState(), space.allocState(), space.allocState()
    a.setX(p[0]), a.setY(p[1]), a.setYaw(p[2])
    b.setX(q[0]), b.setY(q[1]), b.setYaw(q[2])
    f = 1e-6
    space.interpolate(a, b, 1.0 - f, o)
    gap = math.hypot(o.getX() - q[0], o.getY() - q[1])
    turn = abs(wrapped(o.getYaw() - q[2]))
    return gap > f * length + 1e-9 * radius or turn > f * length / radius + 1e-9


def test_known_values() -> None:
    r = 2.0
    d = dubins_distance([0, 0, 0], [[5, 0, 0], [0, 0, np.pi], [0, 2 * r, np.pi]], r)
    assert d[0] == pytest.approx(5.0)
    assert d[1] == pytest.approx(7 * np.pi / 3 * r)  # LRL: turn around on the spot
    assert d[2] == pytest.approx(np.pi * r)  # half a left circle
    assert dubins_path([0, 0, 0], [0, 2 * r, np.pi], r).word == "LSL"
    behind = dubins_distance([0, 0, 0], [[-1e-3, 0, 0]], 1.0)[0]
    assert behind == pytest.approx(2 * np.pi, abs=0.01)  # a loop: no reversing


def test_input_forms() -> None:
    bad = dubins_distance([0, 0, 0], [[np.nan, 0, 0], [1, 1, np.inf], [1, 1, 1]], 1.0)
    assert np.isinf(bad[:2]).all() and np.isfinite(bad[2])
    with pytest.raises(ValueError):
        dubins_path([0, 0, np.nan], [1, 1, 1], 1.0)
    assert dubins_distance((1, 2, 3), [4, 5, 6], 1.0).shape == (1,)
    assert dubins_distance([0, 0, 0], np.empty((0, 3)), 1.0).shape == (0,)
    p = dubins_path([0, 0, 0.5], [1, 1, -9.0], 1.0)
    assert p.end[2] == pytest.approx(wrapped(-9.0)) and -np.pi <= p.end[2] < np.pi
    assert p.start.tolist() == [0.0, 0.0, 0.5]
    with pytest.raises(ValueError):
        dubins_distance([0, 0, 0], [[1, 1, 1]], float("nan"))
    with pytest.raises(ValueError):
        dubins_path([0, 0], [1, 1, 1], 1.0)


def test_words_occur() -> None:
    rng = np.random.default_rng(12)
    goals = np.column_stack([rng.uniform(-4, 4, (3000, 2)), rng.uniform(-np.pi, np.pi, 3000)])
    assert {dubins_path([0, 0, 0], g, 1.0).word for g in goals} == WORDS


# -- properties ------------------------------------------------------------------------------


@settings(max_examples=300, deadline=None)
@given(pose, st.one_of(pose, near), radius_st)
def test_path_reaches_goal(q0: np.ndarray, q1: np.ndarray, radius: float) -> None:
    path = dubins_path(q0, q1, radius)
    assert path.word in WORDS
    assert all(s.direction == 1 for s in path.segments) and path.cusps == 0
    assert_reaches(path, q1)
    samples = path.sample(0.05 * radius)
    assert np.allclose(samples[-1, :2], q1[:2], rtol=0, atol=1e-9 * radius)
    assert abs(wrapped(samples[-1, 2] - q1[2])) <= 1e-9
    # Curvature bound between consecutive samples: on a curve of radius >= r, two points a chord
    # c apart differ in heading by at most 2 asin(c / 2r).
    chord = np.hypot(*np.diff(samples[:, :2], axis=0).T)
    dth = np.abs(np.angle(np.exp(1j * np.diff(samples[:, 2]))))
    assert np.all(chord <= 0.05 * radius * (1 + 1e-9) + 1e-12)
    assert np.all(dth <= 2 * np.arcsin(np.minimum(1, chord / (2 * radius))) * (1 + 1e-6) + 1e-10)
    assert all(abs(s.turn) <= s.length / radius * (1 + 1e-12) for s in path.segments)
    assert path.length == pytest.approx(dubins_distance(q0, q1[None], radius)[0], rel=1e-12)


@settings(max_examples=300, deadline=None)
@given(pose, st.one_of(pose, near), radius_st)
def test_bounds(q0: np.ndarray, q1: np.ndarray, radius: float) -> None:
    d = dubins_distance(q0, q1[None], radius)[0]
    euclid = math.hypot(q1[0] - q0[0], q1[1] - q0[1])
    assert d >= euclid * (1 - 1e-12) - SNAP * radius
    assert d >= dubins_lower_bound(q0, q1[None], radius)[0] * (1 - 1e-12) - SNAP * radius
    assert dubins_lower_bound(q0, q1[None], radius)[0] >= euclid * (1 - 1e-12)
    assert d <= euclid + (4 * np.pi + 2) * radius  # an LSL word always exists


@settings(max_examples=200, deadline=None)
@given(pose, st.one_of(pose, near), radius_st, st.sampled_from([0.01, 0.5, 3.0, 1000.0]))
def test_scaling(q0: np.ndarray, q1: np.ndarray, radius: float, s: float) -> None:
    scale = np.array([s, s, 1.0])
    d = dubins_distance(q0, q1[None], radius)[0]
    ds = dubins_distance(q0 * scale, (q1 * scale)[None], radius * s)[0]
    assert ds == pytest.approx(s * d, rel=1e-9, abs=SNAP * radius * s)
