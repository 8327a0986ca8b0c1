"""The car with a trailer: hitch kinematics against an independent integration, the jack-knife
limit along motions, both bodies checked, and the resolution guarantee of both bodies."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from pathviz.collision import CollisionChecker
from pathviz.models import build_model
from pathviz.models._hitch import hitch_along, hitch_rate
from pathviz.models.trailer import Trailer
from pathviz.scenario import load_example
from pathviz.space import JACKKNIFE, PlanningSpace
from pathviz.steering.base import Kind, LocalPath, arc, straight

sys.path.insert(0, str(Path(__file__).parent.parent))
from pathcheck_trailer import Seg, integrate_hitch, trailer_poses  # noqa: E402

SCENE = load_example("trailer_loading_bay")
CAR = np.array(SCENE.robot.footprint)
TRAILER = np.array(SCENE.robot.trailer.footprint)


def model(a: float = 1.0, d: float = 3.0, limit: float = 1.05, r: float = 4.0) -> Trailer:
    return Trailer(CAR, r, a, d, limit, TRAILER)


def wrap(x: float) -> float:
    return (x + math.pi) % (2 * math.pi) - math.pi


def same(p: np.ndarray, q: np.ndarray) -> bool:
    return (math.dist(p[:2], q[:2]) < 1e-9 and abs(wrap(p[2] - q[2])) < 1e-9
            and abs(wrap(p[3] - q[3])) < 1e-9)


angles = st.floats(-3.0, 3.0)


@settings(max_examples=40, deadline=None)
@given(phi0=angles, k=st.floats(-0.6, 0.6), s=st.floats(-25.0, 25.0), a=st.floats(0.0, 3.0),
       d=st.floats(0.3, 6.0))
def test_the_closed_form_matches_a_fine_runge_kutta_integration(phi0, k, s, a, d):
    """Agreement to 1e-8 rad times the most any error can grow over the motion, exp(L |s|)
    (L bounds how fast neighbouring solutions part: reversing amplifies rounding too)."""
    grow = abs(s) * math.hypot(1.0, a * k) / d
    assume(grow <= 12)
    kind = "L" if k >= 0 else "R"
    seg = Seg("S" if k == 0 else kind, abs(s), 1 if s >= 0 else -1, k * s)
    ref = integrate_hitch(phi0, seg, np.array([1.0]), a, d, step=0.005)[0]
    got = hitch_along(phi0, k, np.array([s]), a, d)[0]
    assert abs(wrap(got - ref)) < 1e-8 * math.exp(grow)


def test_driving_forwards_settles_and_reversing_diverges():
    forward = hitch_along(0.4, 0.0, np.array([3.0, 30.0]), 1.0, 3.0)
    back = hitch_along(0.04, 0.0, np.array([-3.0, -9.0]), 1.0, 3.0)
    assert abs(forward[1]) < 1e-3 < abs(forward[0]) < 0.4
    assert 0.04 < back[0] < back[1]
    assert hitch_rate(0.25, 1.0, 3.0) == pytest.approx(0.25 + math.hypot(0.25, 1) / 3)


@settings(max_examples=12, deadline=None)
@given(st.lists(st.floats(-1, 1), min_size=8, max_size=8), st.sampled_from([0.05, 0.2, 0.5]))
def test_no_point_of_either_body_moves_more_than_the_resolution(u, res):
    """Between consecutive sampled poses, every vertex of the car and of the trailer travels at
    most ``resolution`` (travel summed over a finer walk of the same motion)."""
    m = model()
    a = np.array([5 * u[0], 5 * u[1], 3 * u[2], u[3]])
    b = np.array([5 * u[4], 5 * u[5], 3 * u[6], 0.0])
    path = m.steer(a, b)
    assert path is not None
    poses, counts = path.sample(res), path.counts(res)
    if sum(counts) == 0:  # a motion that does not move: its two ends
        assert len(poses) == 2 and np.allclose(poses[0][:2], poses[1][:2])
        return
    lengths = [sg.length for sg in path.segments]
    costs = [0.0] + [sum(lengths[:i]) + lengths[i] * j / n
                     for i, n in enumerate(counts) for j in range(1, n + 1)]
    assert len(costs) == len(poses)
    for c, p in zip(costs[1:-1:7], poses[1:-1:7], strict=True):  # the samples are where we say
        q = path.pose_at_cost(c)
        assert math.dist(q[:2], p[:2]) < 1e-9 and abs(wrap(q[3] - p[3])) < 1e-9
    for c0, c1 in zip(costs, costs[1:], strict=False):
        fine = np.array([path.pose_at_cost(c) for c in np.linspace(c0, c1, 12)])
        for fp, at in ((CAR, fine[:, :3]), (TRAILER, trailer_poses(fine, 1.0, 3.0))):
            world = _place(at, fp)
            travel = np.hypot(*np.moveaxis(np.diff(world, axis=0), -1, 0)).sum(axis=0)
            assert travel.max() <= res * (1 + 1e-6) + 1e-9


def _place(poses: np.ndarray, fp: np.ndarray) -> np.ndarray:
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    return np.stack([poses[:, :1] + c * fp[:, 0] - s * fp[:, 1],
                     poses[:, 1:2] + s * fp[:, 0] + c * fp[:, 1]], axis=-1)


def test_sampled_hitch_angles_follow_the_car_and_the_ends_are_exact():
    m = model()
    a, b = np.array([28.0, 14.0, math.pi, 0.2]), np.array([14.0, 7.0, math.pi / 2, 0.0])
    path = m.steer(a, b)
    poses = path.sample(0.1)
    assert np.allclose(poses[-1][:3], [14, 7, math.pi / 2]) and poses[0][3] == 0.2
    phi, k = 0.2, 0
    for seg, start in zip(path.segments, path.hitch_starts(), strict=False):
        assert start == pytest.approx(phi, abs=1e-9)
        s = Seg(seg.kind.value, seg.length, seg.direction, seg.turn)
        phi = float(integrate_hitch(phi, s, np.array([1.0]), 1.0, 3.0)[0])
        k += 1
    assert abs(wrap(poses[-1][3] - phi)) < 1e-6 and path.end[3] == poses[-1][3]
    # cutting keeps the hitch angle on the motion
    half = path.prefix(path.cost / 2)
    assert same(half.end, path.pose_at_cost(path.cost / 2))
    assert same(path.suffix(path.cost / 2).start, half.end)
    assert same(path.reversed().sample(0.1)[-1], a)


def test_the_limit_holds_all_along_a_motion_not_only_at_its_ends():
    """Reverse at full lock (the hitch grows past the limit), then forwards (it settles back): both
    ends are within the limit, the middle is not, and the motion is refused there."""
    m = model()
    start = np.array([20.0, 15.0, 0.0, 0.0])
    segs = (arc(Kind.LEFT, 6.0, -1, 4.0), straight(25.0, 1))
    car = LocalPath(start, start.copy(), segs, radius=4.0)
    end = car._starts[-1]
    path = m.carry(LocalPath(start, np.array([*end, 0.0]), segs, radius=4.0))
    peak = path.hitch_starts()
    assert abs(path.end[3]) < 1.05 and abs(peak[1]) > 1.05
    space = PlanningSpace(m, m.make_checker([0, 0, 100, 100], []), 0.1,
                          np.random.default_rng(0))
    hit = space.check_motion(path)
    assert hit is not None and hit.obstacle == JACKKNIFE
    poses = space.last_motion
    assert abs(poses[hit.index, 3]) > 1.05 and np.all(np.abs(poses[: hit.index, 3]) <= 1.05)
    assert not space.is_valid(np.array([20.0, 15.0, 0.0, 1.2]))


def test_both_bodies_are_checked_and_the_compiled_check_agrees_with_shapely():
    m = build_model(SCENE.robot)
    fast = m.make_checker(SCENE.bounds, SCENE.obstacles)
    slow = CollisionChecker(SCENE.bounds, SCENE.obstacles, m.place, m.rho, cover=m.cover,
                            compiled=False)
    assert fast.compiled
    poses = m.sample_uniform(np.random.default_rng(3), np.array(SCENE.bounds), 3000)
    assert np.array_equal(fast.is_free(poses), slow.is_free(poses))
    # The car in the open road, the trailer swung into the wall below it.
    pose = np.array([8.0, 11.0, 0.0, -1.0])
    car_alone = CollisionChecker(SCENE.bounds, SCENE.obstacles,
                                 build_model(SCENE.robot.model_copy(
                                     update={"model": "reeds_shepp"})).place, m.rho)
    assert car_alone.is_free(pose[None, :3])[0] and not fast.is_free(pose[None])[0]
    hit = fast.first_collision(np.array([[28, 14, 0, 0], pose]))
    assert hit is not None and hit.index == 1


def test_connect_lands_within_the_tolerance_and_random_controls_drive_the_car():
    m = model()
    rng = np.random.default_rng(5)
    goal = np.array([14.0, 7.0, math.pi / 2, 0.0])
    landed = plain = 0
    for _ in range(300):
        a = np.array([rng.uniform(5, 35), rng.uniform(10, 23), rng.uniform(-3, 3),
                      rng.uniform(-1, 1)])
        one = m.steer(a, goal)
        plain += abs(one.end[3]) <= 0.1 and np.all(np.abs(one.hitch_starts()) <= 1.05)
        p = m.connect(a, goal, 0.1)
        if p is not None:
            landed += 1
            assert abs(p.end[3]) <= 0.1 and np.allclose(p.end[:3], goal[:3])
            assert np.all(np.abs(p.sample(0.2)[:, 3]) <= 1.05)
    assert landed >= max(5, 3 * plain)  # shooting over the radius lands far more often
    c = m.propagate(np.array([0.0, 0.0, 0.0, 0.3]), rng, 2.0)
    assert c.length == pytest.approx(2.0) and abs(c.segments[0].turn) <= 2.0 / 4.0 + 1e-12
