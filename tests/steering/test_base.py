import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from helpers import integrate
from pathviz.steering.base import Kind, LocalPath, arc, spin, straight

R = 2.0


def three_part(d1: float, d2: float, d3: float, dirs=(1, 1, 1)) -> LocalPath:
    segs = (arc(Kind.LEFT, d1, dirs[0], R), straight(d2, dirs[1]), arc(Kind.RIGHT, d3, dirs[2], R))
    start = np.array([1.0, 2.0, 0.3])
    probe = LocalPath(start, start, segs, radius=R)
    return LocalPath(start, integrate(probe), segs, radius=R)


def test_quarter_circle_left_by_hand():
    p = LocalPath(np.zeros(3), np.array([R, R, math.pi / 2]), (arc(Kind.LEFT, math.pi, 1, R),),
                  radius=R)
    mid = p.pose_at_cost(math.pi / 2)
    assert np.allclose(mid, [R * math.sin(math.pi / 4), R * (1 - math.cos(math.pi / 4)),
                             math.pi / 4])


def test_reverse_right_arc_by_hand():
    # Backing up on a right arc turns the heading left (positive), moving the car backwards.
    p = LocalPath(np.zeros(3), np.zeros(3), (arc(Kind.RIGHT, math.pi * R / 2, -1, R),), radius=R)
    assert np.allclose(integrate(p), [-R, -R, math.pi / 2])  # centre (0, -R), a quarter turn


lengths = st.floats(0.0, 10.0)


@given(lengths, lengths, lengths, st.floats(0.01, 1.0))
def test_sample_has_exact_endpoints_and_bounded_steps(d1, d2, d3, res):
    p = three_part(d1, d2, d3)
    pts = p.sample(res, rho=1.5)
    assert np.array_equal(pts[0, :2], p.start[:2])
    assert np.array_equal(pts[-1, :2], p.end[:2])
    assert np.all((pts[:, 2] >= -math.pi) & (pts[:, 2] < math.pi))
    step = np.hypot(*np.diff(pts[:, :2], axis=0).T)
    assert np.all(step <= res + 1e-9)


@given(lengths, lengths, lengths, st.floats(0.0, 1.0))
def test_prefix_and_suffix_meet(d1, d2, d3, f):
    p = three_part(d1, d2, d3, dirs=(1, -1, 1))
    c = f * p.cost
    head, tail = p.prefix(c), p.suffix(p.cost - c)
    assert math.isclose(head.cost + tail.cost, p.cost, abs_tol=1e-9)
    assert np.allclose(head.end[:2], tail.start[:2], atol=1e-9)
    assert np.allclose(np.cos(head.end[2]), np.cos(tail.start[2]), atol=1e-9)
    assert np.array_equal(tail.end, p.end)


def test_spin_costs_rotation_weight_and_sweeps_rho():
    p = LocalPath(np.zeros(3), np.array([0, 0, 1.0]), (spin(1.0),), rotation_weight=0.5)
    assert p.cost == 0.5 and p.length == 0.0
    pts = p.sample(0.1, rho=2.0)
    assert len(pts) - 1 == 20  # rho * angle / resolution


def test_cusps_counted():
    assert three_part(1, 1, 1, dirs=(1, -1, 1)).cusps == 2
    assert three_part(1, 1, 1).cusps == 0


def test_to_dict_round_numbers():
    d = three_part(1, 2, 3).to_dict()
    assert [s["kind"] for s in d["segments"]] == ["L", "S", "R"]
    assert math.isclose(d["length"], 6.0)


@given(lengths, lengths, lengths)
def test_reversed_sweeps_the_same_poses_backwards(d1, d2, d3):
    p = three_part(d1, d2, d3, dirs=(1, -1, 1))
    back = p.reversed()
    assert np.array_equal(back.start, p.end) and np.array_equal(back.end, p.start)
    assert np.allclose(integrate(back)[:2], p.start[:2], atol=1e-9)
    fwd, rev = p.sample(0.05, 1.0), back.sample(0.05, 1.0)[::-1]
    assert fwd.shape == rev.shape
    assert np.allclose(fwd[:, :2], rev[:, :2], atol=1e-9)
    assert np.allclose(np.cos(fwd[:, 2]), np.cos(rev[:, 2]), atol=1e-9)
    assert back.cost == pytest.approx(p.cost, rel=1e-12) and back.cusps == p.cusps


def test_reversed_holonomic_and_spin():
    from pathviz.models.holonomic import Holonomic

    m = Holonomic(np.array([[0.5, 0.0], [0.0, 0.5], [-0.5, 0.0]]))
    p = m.steer(np.array([0.0, 0.0, 0.0]), np.array([3.0, 4.0, 2.0]))
    back = p.reversed()
    assert np.allclose(integrate(back), [0.0, 0.0, 0.0], atol=1e-12)
    s = LocalPath(np.zeros(3), np.array([0, 0, 1.0]), (spin(1.0),), rotation_weight=0.5)
    assert s.reversed().segments[0].turn == -1.0
