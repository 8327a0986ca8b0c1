"""Cutting a local path at or beyond its whole cost leaves it as it is, end pose included."""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from helpers import integrate
from pathviz.steering.base import Kind, LocalPath, arc, straight

R = 1.5


def drive(d1: float, d2: float, d3: float) -> LocalPath:
    """Left arc, reverse straight, right arc; the end as integrated (heading not wrapped)."""
    segs = (arc(Kind.LEFT, d1, 1, R), straight(d2, -1), arc(Kind.RIGHT, d3, 1, R))
    start = np.array([-2.0, 0.5, 2.8])
    return LocalPath(start, integrate(LocalPath(start, start, segs, radius=R)), segs, radius=R)


lengths = st.floats(0.0, 12.0)


@given(lengths, lengths, lengths, st.floats(0.0, 5.0))
def test_cutting_nothing_off_keeps_the_path(d1, d2, d3, extra):
    p = drive(d1, d2, d3)
    for cut in (p.prefix(p.cost + extra), p.suffix(p.cost + extra)):
        assert np.array_equal(cut.start, p.start) and np.array_equal(cut.end, p.end)
        assert cut.segments == p.segments and cut.cost == p.cost


def test_the_end_heading_is_kept_unwrapped():
    p = drive(6.0, 1.0, 0.0)                   # 2.8 + 6 / 1.5 rad: past pi
    assert p.end[2] > np.pi
    assert p.prefix(p.cost).end[2] == p.end[2]
