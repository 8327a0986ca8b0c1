"""The compiled extension step of the cars equals steer, prefix/suffix, sample and check_motion.

Bit for bit: the same segments, ends, segment starts and samples, the same first colliding pose
and obstacle, the same count of checked poses, and so the same events for the same seed.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from helpers import box, scene
from pathviz.run import collect, run_setup, setup, warm_up
from pathviz.scenario import load_example
from pathviz.steering._fused import DUBINS, REEDS_SHEPP, car_motion
from pathviz.steering.dubins import dubins_path
from pathviz.steering.fused import UNDECIDED, CarStep
from pathviz.steering.reeds_shepp import reeds_shepp_path

STEER = {DUBINS: dubins_path, REEDS_SHEPP: reeds_shepp_path}
coord = st.floats(-60.0, 60.0)
heading = st.floats(-12.0, 12.0)
pose = st.tuples(coord, coord, heading).map(np.array)


def same_path(a, b) -> None:  # type: ignore[no-untyped-def]
    assert a.segments == b.segments and a.word == b.word and a.radius == b.radius
    assert np.array_equal(a.start, b.start) and np.array_equal(a.end, b.end)
    assert np.array_equal(a._starts, b._starts)


def unfused(model: int, a, b, r: float, limit: float, keep_start: bool):  # type: ignore[no-untyped-def]
    path = STEER[model](a, b, r)
    if path is None:
        return None
    reached = path.cost <= limit
    if not reached:
        path = path.prefix(limit) if keep_start else path.suffix(limit)
    return path, reached


@settings(max_examples=300, deadline=None)
@given(st.sampled_from([DUBINS, REEDS_SHEPP]), pose, pose, st.floats(0.2, 10.0),
       st.floats(0.05, 60.0), st.booleans(), st.floats(0.01, 1.0), st.floats(0.0, 3.0),
       st.sampled_from(["any", "same", "ahead"]))
def test_the_step_is_steer_cut_and_sample(model, a, b, r, limit, keep_start, res, rho, kind):
    if kind == "same":
        b = a.copy()
    elif kind == "ahead":           # on the start's line, same heading: the straight-line case
        b = a + np.array([np.cos(a[2]), np.sin(a[2]), 0.0]) * abs(b[0])
    got = CarStep(model, r, res, rho).step(*car_motion(model, a, b, r, limit, keep_start, res,
                                                      rho))
    if got is UNDECIDED:
        return
    want = unfused(model, a, b, r, limit, keep_start)
    assert (got is None) == (want is None)
    if got is not None:
        path, reached, poses = got
        same_path(path, want[0])
        assert reached == want[1]
        assert np.array_equal(poses, want[0].sample(res, rho))


def spaces(model: str, boxes):  # type: ignore[no-untyped-def]
    sc = scene([box(*b) for b in boxes], model=model, start=(1, 1, 0), goal=(19, 19, 0),
               bounds=(0, 0, 20, 20), turning_radius=2.0)
    fused, plain = (setup(sc, "rrt", {"resolution": 0.15}, 0).space for _ in range(2))
    plain._step = None
    assert fused._step is not None and fused.checker.compiled
    return fused, plain


corner = st.tuples(st.floats(2.5, 15.0), st.floats(2.5, 15.0), st.floats(0.3, 3.0),
                   st.floats(0.3, 3.0)).map(lambda c: (c[0], c[1], c[0] + c[2], c[1] + c[3]))
inside = st.tuples(st.floats(0.5, 19.5), st.floats(0.5, 19.5), heading).map(np.array)


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(["dubins", "reeds_shepp"]), st.lists(corner, min_size=1, max_size=6),
       st.lists(st.tuples(inside, inside, st.floats(0.3, 30.0), st.booleans(), st.booleans()),
                min_size=1, max_size=8))
def test_the_first_collision_is_the_same(model, boxes, motions):
    """Steered, sampled and checked in one compiled call (pathviz._motion), or in Python."""
    fused, plain = spaces(model, boxes)
    for a, b, limit, keep_start, whole in motions:
        got = fused.extend_motion(a, b, limit, keep_start, whole)
        want = plain.extend_motion(a, b, limit, keep_start, whole)
        assert (got is None) == (want is None)
        if got is None:
            continue
        assert got[1:] == want[1:]            # reached, and the collision (index, obstacle)
        if whole and not got[1]:
            continue  # a join out of reach: unchecked, and its path is not used
        same_path(got[0], want[0])
        assert np.array_equal(fused.last_motion, plain.last_motion)
        assert fused.checks == plain.checks


def events(name: str, planner: str, seed: int, fused: bool) -> list[str]:
    s = setup(load_example(name), planner, {"time_limit": 60, "max_iterations": 400}, seed)
    if not fused:
        s.space._step = None
    out = collect(run_setup(s), keep=True).events
    # elapsed_s (of 'improved') is the one field that differs between equal runs
    return [json.dumps({k: v for k, v in e.to_dict().items() if k != "elapsed_s"})
            for e in out if e.type != "finished"]


@pytest.mark.parametrize(("name", "planner"), [("dead_end_uturn_reeds_shepp", "rrt-connect"),
                                               ("parallel_parking_reeds_shepp", "est"),
                                               ("narrow_passage_reeds_shepp", "rrt"),
                                               ("dead_end_uturn_dubins", "rrt-connect"),
                                               ("parallel_parking_reeds_shepp", "kpiece"),
                                               ("open_dubins", "kpiece"),
                                               ("parallel_parking_reeds_shepp", "prm-star"),
                                               ("dead_end_uturn_dubins", "prm"),
                                               ("narrow_passage_reeds_shepp", "rrt-star")])
def test_a_run_streams_the_same_events(name, planner):
    warm_up(["reeds_shepp", "dubins"])
    for seed in range(2):
        fast = events(name, planner, seed, True)
        assert fast == events(name, planner, seed, False)
        assert any('"rejected"' in e for e in fast) and any('"node"' in e for e in fast)
