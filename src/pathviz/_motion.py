"""A car's tree step and its collision check in one compiled call.

:func:`step_first_hit` is :func:`~pathviz.steering._fused.car_motion` (steer, cut to the step's
cost, sample at the resolution) followed by :func:`~pathviz._collide.first_hit` on the poses
the step must check, so a tree planner's step crosses from Python into compiled code once. Its
answers are those of the Python route, steer, cut, sample and check (tests/steering/test_fused.py).
"""

from __future__ import annotations

import numpy as np

from pathviz._collide import first_hit
from pathviz.steering._fused import OK, car_motion
from pathviz.steering._jit import jit

__all__ = ["step_first_hit", "UNCHECKED"]

UNCHECKED = -5
"""The hit code of a step that was not checked (no path, undecided, or a join not reached)."""


@jit
def step_first_hit(model: int, a, b, r: float, limit: float, forward: bool, resolution: float,
                   rho: float, first: int, whole: bool, out, foot, discs, krho: float, bounds,
                   cell: float, safe, doomed, obox, ostart, vx, vy, bucket, nbx: int, nby: int,
                   bptr, bobs, allobs):  # type: ignore[no-untyped-def]
    """``car_motion``'s answer plus ``(index, code)`` of ``first_hit`` on the sampled poses
    ``[first, len - 1 + first)``: the poses other than the tree's own node. With ``whole`` (a
    join) a step that does not reach is not checked; nor is one whose status is not OK. The
    index counts from ``first``."""
    status, code, vpos, reached, segs, k, start, end, starts, poses = car_motion(
        model, a, b, r, limit, forward, resolution, rho)
    index, hit = 0, UNCHECKED
    if status == OK and (reached or not whole):
        none = np.empty(0)
        index, hit = first_hit(poses[first:poses.shape[0] - 1 + first], none, none, 0, True, out,
                               foot, discs, krho, bounds, cell, safe, doomed, obox, ostart, vx,
                               vy, bucket, nbx, nby, bptr, bobs, allobs)
    return status, code, vpos, reached, segs, k, start, end, starts, poses, index, hit

