"""Shortcutting replaces a run of local paths only by a motion that costs less than the run."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from pathviz.planners.base import shortcut


@dataclass(frozen=True)
class Motion:
    start: np.ndarray
    end: np.ndarray
    cost: float


class Space:
    """Free space whose motions cost ``factor`` times their straight-line length."""

    exact_steering = True  # it joins any two poses (a trailer's space does not: no shortcuts)

    def __init__(self, factor: float) -> None:
        self.factor, self.checked = factor, 0

    def steer(self, a, b):
        return Motion(a, b, self.factor * float(np.hypot(*(b - a)[:2])))

    def check_motion(self, path):
        self.checked += 1
        return None

    def steer_checked(self, a, b):  # what the planning space gives: the motion and its hit
        path = self.steer(a, b)
        return path, self.check_motion(path)


def chain(points):
    pts = [np.array([x, y, 0.0]) for x, y in points]
    return [Motion(a, b, float(np.hypot(*(b - a)[:2])))
            for a, b in zip(pts, pts[1:], strict=False)]


corners = st.lists(st.tuples(st.floats(-50, 50), st.floats(-50, 50)), min_size=3, max_size=8)


@given(corners)
def test_motions_that_cost_more_than_the_run_are_never_taken(points):
    raw = chain(points)
    space = Space(factor=3.0)                      # every jump costs 3 times its length
    out = shortcut(space, raw)
    # a jump is cheaper than the run it skips only where the run is crooked: never dearer
    assert sum(p.cost for p in out) <= sum(p.cost for p in raw) + 1e-9
    assert out[0].start is raw[0].start and out[-1].end is raw[-1].end


def test_a_jump_no_cheaper_than_the_run_keeps_the_run():
    raw = chain([(0, 0), (1, 0), (2, 0), (3, 0)])    # collinear: the jump costs the same
    assert shortcut(Space(factor=1.0), raw) == raw
    assert shortcut(Space(factor=1.5), raw) == raw
    zigzag = chain([(0, 0), (1, 1), (2, 0), (3, 1)])
    short = shortcut(Space(factor=1.0), zigzag)
    assert len(short) == 1 and short[0].cost < sum(p.cost for p in zigzag)
