import math
import os
import subprocess
import sys
import zlib

import numpy as np
import pytest
import shapely
import shapely.affinity
from hypothesis import assume, given
from hypothesis import strategies as st

from helpers import box, scene
from pathcheck import Robot, collides, density_problems
from pathviz import _collide, collision
from pathviz.collision import BOUNDS, CollisionChecker
from pathviz.models import MODELS, build_model
from pathviz.models.holonomic import Holonomic
from pathviz.run import setup
from pathviz.scenario import example_names, load_example

UNIT = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]


def checker(obstacles, bounds=(0, 0, 10, 10), footprint=UNIT):
    m = build_model(scene(obstacles, footprint=footprint, start=(5, 5, 0), goal=(5, 5, 0),
                          bounds=bounds).robot)
    return CollisionChecker(bounds, obstacles, m.place, m.rho), m


def free(c, *pose):
    return bool(c.is_free(np.array([pose], dtype=float))[0])


def test_touching_an_obstacle_edge_is_a_collision():
    c, _ = checker([box(6, 0, 7, 10)])
    assert not free(c, 5.5, 5, 0)          # footprint's right edge at x=6 touches
    assert free(c, 5.5 - 1e-6, 5, 0)


def test_touching_a_vertex_is_a_collision():
    c, _ = checker([box(6, 6, 7, 7)])
    assert not free(c, 5.5, 5.5, 0)
    assert free(c, 5.5 - 1e-6, 5.5, 0)


def test_footprint_inside_obstacle_and_obstacle_inside_footprint():
    c, _ = checker([box(2, 2, 8, 8)])
    assert not free(c, 5, 5, 0.3)          # robot entirely inside the obstacle
    small, _ = checker([box(4.9, 4.9, 5.1, 5.1)])
    assert not free(small, 5, 5, 0.7)      # obstacle entirely inside the robot


def test_rotation_matters():
    c, _ = checker([box(5.6, 0, 7, 10)])
    assert free(c, 5, 5, 0)                # half width 0.5 < 0.6
    assert not free(c, 5, 5, np.pi / 4)    # half diagonal 0.707 > 0.6


def test_bounds_are_reported():
    c, _ = checker([])
    assert not free(c, 0.4, 5, 0)
    hit = c.first_collision(np.array([[5, 5, 0], [9.7, 5, 0.0]]))
    assert hit is not None and hit.index == 1 and hit.obstacle == BOUNDS


def test_first_collision_names_the_obstacle():
    c, _ = checker([box(1, 1, 2, 2), box(6, 4, 7, 6)])
    hit = c.first_collision(np.array([[4, 5, 0], [5, 5, 0], [5.8, 5, 0]]))
    assert (hit.index, hit.obstacle) == (2, 1)


def test_batch_agrees_with_brute_force_shapely():
    s = [box(1, 1, 3, 2), [[5, 5], [8, 5], [6.5, 8]], box(7, 1, 7.2, 4)]
    c, m = checker(s)
    rng = np.random.default_rng(1)
    poses = m.sample_uniform(rng, c.bounds, 3000)
    got = c.is_free(poses)
    obstacles = shapely.union_all([shapely.Polygon(o) for o in s])
    world = m.place(poses)[0]
    area = shapely.box(0, 0, 10, 10)
    want = np.array([area.contains(shapely.Polygon(w)) and not shapely.Polygon(w)
                     .intersects(obstacles) for w in world])
    assert np.array_equal(got, want)
    assert c.checks == 3000


def test_clearance_grid_skips_narrow_phase_far_from_obstacles():
    c, _ = checker([box(8, 8, 9, 9)])
    i, j = (int(v / c.cell) for v in (8.5, 8.5))
    assert c.safe[0, 0] and not c.safe[i, j]


RES = 0.1
TIP = [[0, -0.01], [0.01, 0], [0, 0.01]]
NEEDLE = box(0, -0.01, 2, 0.01)  # 2 m long: its tip moves 2 m per radian


@pytest.fixture(params=[True, False], ids=["compiled", "shapely"])
def compiled(request, monkeypatch):
    """Both collision pipelines: the compiled kernel, and the numpy and shapely fallback."""
    monkeypatch.setattr(collision, "COMPILED", request.param)
    return request.param


def motion(obstacles, start, goal, model="holonomic", footprint=TIP, **robot):
    """The space of a run on this scene and the local path from start to goal."""
    s = setup(scene(obstacles, model, start, goal, footprint=footprint, **robot), "rrt",
              {"resolution": RES})
    return s.space, s.space.steer(s.problem.start, s.problem.goal)


def radial_wall(centre, angle, r0, r1, width):
    """A thin box from radius r0 to r1 about ``centre`` along the direction ``angle``."""
    wall = shapely.affinity.rotate(shapely.box(r0, -width / 2, r1, width / 2), angle,
                                   origin=(0, 0), use_radians=True)
    return (np.asarray(wall.exterior.coords)[:-1] + centre).tolist()


def spy(space):
    """Every batch of poses the space's collision checker is asked about, in order."""
    log, first = [], space.checker.first_collision

    def recorded(poses):
        log.append(np.array(poses, copy=True))
        return first(poses)

    space.checker.first_collision = recorded
    return log


@pytest.mark.parametrize("offset", [0.013, 0.37, 0.61, 0.89])
def test_thin_wall_is_not_tunnelled(offset, compiled):
    """The motion check's guarantee: no obstacle wider than the resolution is crossed, wherever
    it stands between the sampled poses (the motion's length is no multiple of the step)."""
    x0 = 5.0 + offset * RES
    space, path = motion([box(x0, 0.0, x0 + 1.01 * RES, 10)], (2, 5, 0), (8.03, 5, 0))
    assert space.checker.compiled is compiled
    hit = space.check_motion(path)
    assert hit is not None and hit.obstacle == 0


@pytest.mark.parametrize("angle", [0.3011, 0.777, 1.2345])
@pytest.mark.parametrize("model", ["holonomic", "diff_drive"])
def test_thin_wall_is_not_tunnelled_by_a_turn_on_the_spot(model, angle, compiled):
    wall = radial_wall((5, 5), angle, 1.2, 1.9, 1.01 * RES)
    space, path = motion([wall], (5, 5, 0), (5, 5, math.pi / 2), model, footprint=NEEDLE)
    hit = space.check_motion(path)
    assert hit is not None and hit.obstacle == 0


@pytest.mark.parametrize("angle", [-1.31, -0.777, -0.2345])
@pytest.mark.parametrize("model", ["dubins", "reeds_shepp"])
def test_thin_wall_is_not_tunnelled_on_an_arc(model, angle, compiled):
    """A quarter circle of radius 3 about (2, 5), crossed by a thin wall off the sample lattice."""
    wall = radial_wall((2, 5), angle, 2.5, 3.5, 1.01 * RES)
    space, path = motion([wall], (2, 2, 0), (5, 5, math.pi / 2), model, turning_radius=3.0)
    assert path.length == pytest.approx(1.5 * math.pi)  # the quarter circle itself
    hit = space.check_motion(path)
    assert hit is not None and hit.obstacle == 0


@pytest.mark.parametrize("model", ["holonomic", "diff_drive"])
def test_a_long_bar_turning_on_the_spot_hits_a_post(model, compiled):
    """A 4 m bar turning 90 degrees sweeps through a post at 45 degrees: its ends move pi metres,
    so the motion is checked at 33 poses, not only at the two ends (both free)."""
    post = box(6.3, 6.3, 6.45, 6.45)
    space, path = motion([post], (5, 5, 0), (5, 5, math.pi / 2), model,
                         footprint=box(-2, -0.05, 2, 0.05))
    log = spy(space)
    hit = space.check_motion(path)
    assert hit is not None and hit.obstacle == 0
    robot = Robot.of(scene(model=model, footprint=box(-2, -0.05, 2, 0.05)))
    assert density_problems(robot, path.to_dict(), space.last_motion[1:], RES) == []
    assert len(space.last_motion) == 1 + math.ceil(space.model.rho * math.pi / 2 / RES)
    assert all(collides(scene([post]), robot.footprint, b).any() for b in log[-1:])


@pytest.mark.parametrize("model", ["holonomic", "diff_drive", "reeds_shepp", "dubins"])
def test_the_checked_poses_cover_a_free_motion(model, compiled):
    """Whichever pipeline checks it, a free motion is checked at poses no farther apart than the
    resolution (the fallback's coarse pass first, then every pose)."""
    space, path = motion([box(1, 8, 2, 9)], (2, 2, 0.3), (8, 5, 2.5), model,
                         footprint=box(-0.8, -0.9, 3.2, 0.9), bounds=(-10, -10, 20, 20),
                         **({"turning_radius": 3.0} if model in ("dubins", "reeds_shepp") else {}))
    log = spy(space)
    assert space.check_motion(path) is None
    robot = Robot.of(scene(model=model, footprint=box(-0.8, -0.9, 3.2, 0.9), turning_radius=3.0))
    assert density_problems(robot, path.to_dict(), log[-1], RES) == []
    assert len(log) == (1 if compiled else 2)


def test_the_fallback_finds_a_collision_between_its_coarse_poses(compiled):
    """Poses 8 and 16 of this motion are free; pose 11 meets the wall."""
    space, path = motion([box(3.02, 0, 3.17, 10)], (2, 5, 0), (4, 5, 0))
    poses = space.sample_path(path)
    assert len(poses) == 21 and poses[11, 0] == pytest.approx(3.1)
    hit = space.check_motion(path)
    assert hit == collision.Collision(11, 0)


def test_pathviz_compiled_0_selects_the_fallback():
    code = ("from pathviz.run import setup; from pathviz.scenario import load_example; "
            "print(setup(load_example('open_holonomic')).space.checker.compiled)")
    for value, want in (("0", "False"), ("1", "True")):
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env={**os.environ, "PATHVIZ_COMPILED": value}, timeout=120)
        assert r.stdout.strip() == want, r.stderr


def test_cspace_obstacles_are_grown_by_the_radius():
    c, m = checker([box(4, 4, 6, 6)])
    grown = c.cspace_obstacles()
    poly = shapely.Polygon(grown[0])
    assert poly.area == pytest.approx(4 + 8 * m.rho + np.pi * m.rho**2, rel=0.01)
    assert c.bounding_boxes().tolist() == [[4, 4, 6, 6]]


# -- the compiled kernel ----------------------------------------------------------------------

CAR = [[-0.8, -0.9], [3.2, -0.9], [3.2, 0.9], [-0.8, 0.9]]
DISC16 = [[0.6 * math.cos(k * math.pi / 8), 0.6 * math.sin(k * math.pi / 8)] for k in range(16)]
ELL = [[-0.5, -0.5], [1.5, -0.5], [1.5, 0.0], [0.0, 0.0], [0.0, 1.5], [-0.5, 1.5]]
U_SHAPE = [[3, 3], [7, 3], [7, 7], [6, 7], [6, 4], [4, 4], [4, 7], [3, 7]]
STAR = [[6.5 + (1.6 if k % 2 == 0 else 0.6) * math.cos(k * math.pi / 5),
         2.5 + (1.6 if k % 2 == 0 else 0.6) * math.sin(k * math.pi / 5)] for k in range(10)]
SCENES = {
    "boxes": [box(1, 1, 3, 2), [[5, 5], [8, 5], [6.5, 8]], box(7, 1, 7.2, 4)],
    "u_star": [U_SHAPE, STAR, box(1, 7.5, 2, 8.5)],
    "u_inside": [U_SHAPE, box(4.6, 5.0, 5.4, 5.4), box(0, 0, 10, 0.3)],
}
# A thin bar: its inscribed disc is smaller than half a grid cell, so the grid's "certainly
# colliding" region comes from shrinking the obstacles (the case with reflex-corner arcs).
THIN = [[-0.1, -0.03], [2.0, -0.03], [2.0, 0.03], [-0.1, 0.03]]
FOOTPRINTS = {"car": CAR, "disc16": DISC16, "ell": ELL, "unit": UNIT, "thin": THIN}


def reference_hits(bounds, obstacles, world):
    """Brute force with shapely: -2 free, -1 out of bounds, else the lowest obstacle touched."""
    polys = shapely.polygons(world)
    inside = shapely.contains(shapely.box(*bounds), polys)
    geoms = [shapely.Polygon(o) for o in obstacles]
    out = np.where(inside, -2, -1)
    for k in range(len(geoms) - 1, -1, -1):
        out[inside & shapely.intersects(geoms[k], polys)] = k
    return out


def reference_first(bounds, obstacles, world):
    hits = reference_hits(bounds, obstacles, world)
    bad = np.flatnonzero(hits != -2)
    return None if bad.size == 0 else (int(bad[0]), int(hits[bad[0]]))


def pair(obstacles, footprint, bounds=(0, 0, 10, 10), cover=True):
    m = Holonomic(np.array(footprint, dtype=float))
    kw = {"cover": m.cover} if cover else {}
    fast = CollisionChecker(bounds, obstacles, m.place, m.rho, compiled=True, **kw)
    slow = CollisionChecker(bounds, obstacles, m.place, m.rho, compiled=False, **kw)
    assert fast.compiled and not slow.compiled
    return fast, slow, m


def touching_poses(rng, n):
    """Axis-aligned poses on a 0.1 m lattice: many exact edge, vertex and corner contacts."""
    poses = np.zeros((n, 3))
    poses[:, 0] = rng.integers(0, 101, n) / 10
    poses[:, 1] = rng.integers(0, 101, n) / 10
    poses[:, 2] = rng.choice([0.0, 0.0, math.pi / 2, math.pi], n)
    return poses


@pytest.mark.parametrize("fp_name", sorted(FOOTPRINTS))
@pytest.mark.parametrize("scene_name", sorted(SCENES))
@pytest.mark.parametrize("cover", [True, False])
def test_compiled_agrees_with_brute_force(fp_name, scene_name, cover):
    obstacles = SCENES[scene_name]
    fast, slow, m = pair(obstacles, FOOTPRINTS[fp_name], cover=cover)
    rng = np.random.default_rng(zlib.crc32(f"{fp_name} {scene_name}".encode()))
    poses = np.concatenate([m.sample_uniform(rng, fast.bounds, 4000), touching_poses(rng, 3000)])
    want = reference_hits(fast.bounds, obstacles, m.place(poses)[0])
    assert np.array_equal(fast.is_free(poses), want == -2)
    assert np.array_equal(slow.is_free(poses), want == -2)
    codes = fast._hits(poses)
    assert np.array_equal(codes, slow._shapely_hits(poses))
    named = codes >= -1
    assert np.array_equal(codes[named], want[named])
    assert fast.checks == 2 * len(poses)
    for i in rng.choice(len(poses), 400, replace=False):   # single poses: the named obstacle
        got = fast.first_collision(poses[i : i + 1])
        ref = None if want[i] == -2 else (0, int(want[i]))
        assert (None if got is None else (got.index, got.obstacle)) == ref


def test_touching_and_containment_compiled():
    c, _, _ = pair([box(6, 0, 7, 10)], UNIT, cover=False)
    assert not free(c, 5.5, 5, 0) and free(c, 5.5 - 1e-6, 5, 0)      # edge on edge
    c, _, _ = pair([box(6, 6, 7, 7)], UNIT, cover=False)
    assert not free(c, 5.5, 5.5, 0) and free(c, 5.5 - 1e-9, 5.5, 0)  # vertex on vertex
    c, _, _ = pair([[[6, 5], [7, 4], [7, 6]]], UNIT, cover=False)
    assert not free(c, 5.5, 5, 0) and free(c, 5.5 - 1e-9, 5, 0)      # vertex on edge
    c, _, _ = pair([box(2, 2, 8, 8)], UNIT)
    assert not free(c, 5, 5, 0.3)                                     # inside the obstacle
    c, _, _ = pair([box(4.9, 4.9, 5.1, 5.1)], CAR)
    assert not free(c, 4, 5, 0.1)                                     # obstacle inside the car
    c, _, _ = pair([U_SHAPE], UNIT)
    assert free(c, 5, 5.5, 0.4) and not free(c, 5.4, 5.5, 0.4)        # in the U's cavity


def test_near_degenerate_contact_is_decided_by_shapely():
    """A vertex on a slanted edge: the orientation is too close to call in floating point."""
    a, b = np.array([2.0, 1.0]), np.array([8.0, 3.2])
    t = 0.37
    p = a + t * (b - a)
    assert _collide.orient(a[0], a[1], b[0], b[1], p[0], p[1]) in (0, 2)
    tri = [a.tolist(), b.tolist(), [2.0, 6.0]]
    fp = [[0.0, 0.0], [-0.5, -0.8], [0.4, -0.7]]
    fast, slow, _ = pair([tri], fp, cover=False)
    poses = np.array([[p[0], p[1], 0.0], [p[0], p[1] - 1e-9, 0.0], [p[0], p[1] + 1e-9, 0.0]])
    codes = np.empty(3, dtype=np.int64)
    _collide.first_hit(poses, np.cos(poses[:, 2]), np.sin(poses[:, 2]), 0, False, codes,
                       *fast._kargs)
    assert codes[0] == _collide.UNSURE           # the kernel hands this pose to shapely
    assert fast.first_collision(poses) == slow.first_collision(poses)
    assert np.array_equal(fast.is_free(poses), slow.is_free(poses))
    want = reference_hits(fast.bounds, [tri], Holonomic(np.array(fp)).place(poses)[0])
    assert np.array_equal(fast.is_free(poses), want == -2)


def test_unusual_robots_keep_the_shapely_path():
    m = Holonomic(np.array(UNIT, dtype=float))
    assert not CollisionChecker((0, 0, 10, 10), [], lambda p: m.place(p), m.rho).compiled

    class Two(Holonomic):
        @property
        def footprints(self):
            return [self.footprint, self.footprint + 1.0]

    t = Two(np.array(UNIT, dtype=float))
    assert not CollisionChecker((0, 0, 10, 10), [], t.place, t.rho).compiled

    class Own(Holonomic):
        def place(self, poses):
            return super().place(poses)

    o = Own(np.array(UNIT, dtype=float))
    assert not CollisionChecker((0, 0, 10, 10), [], o.place, o.rho).compiled
    assert CollisionChecker((0, 0, 10, 10), [], m.place, m.rho, compiled=True).compiled


# The bundled examples of one-body robots (the trailer's two bodies and their compiled check:
# tests/models/test_trailer.py).
BUNDLED = [n for n in example_names()
           if load_example(n).robot.model in MODELS and load_example(n).robot.model != "trailer"]


def test_bundled_examples_are_there():
    assert len(BUNDLED) >= 10 and len(example_names()) - len(BUNDLED) <= 1


@pytest.mark.parametrize("name", BUNDLED)
def test_examples_agree_with_brute_force(name):
    s = setup(load_example(name), "rrt")
    space, sc, model = s.space, s.scenario, s.space.model
    c = CollisionChecker(sc.bounds, sc.obstacles, model.place, model.rho, cover=model.cover,
                         compiled=True)
    slow = CollisionChecker(sc.bounds, sc.obstacles, model.place, model.rho, cover=model.cover,
                            compiled=False)
    assert c.compiled
    space.checker = c
    rng = np.random.default_rng(7)
    poses = model.sample_uniform(rng, c.bounds, 5000)
    want = reference_hits(sc.bounds, sc.obstacles, model.place(poses)[0])
    assert np.array_equal(c.is_free(poses), want == -2)
    hits = 0
    for _ in range(150):
        path = space.steer(space.sample(), space.sample())
        if path is None:
            continue
        path = path.prefix(6.0)
        motion = space.sample_path(path)
        got = c.first_collision(motion)
        assert got == slow.first_collision(motion)
        exact = reference_first(sc.bounds, sc.obstacles, model.place(motion)[0])
        assert (None if got is None else (got.index, got.obstacle)) == exact
        # check_motion: the first colliding pose after the start, counting the poses examined
        before = c.checks
        hit = space.check_motion(path)
        exact = reference_first(sc.bounds, sc.obstacles, model.place(motion[1:])[0])
        assert (None if hit is None else (hit.index - 1, hit.obstacle)) == exact
        assert c.checks - before == (len(motion) - 1 if hit is None else hit.index)
        hits += hit is not None
    assert hits > 0


coord = st.integers(-4, 4).map(float) | st.floats(-4, 4, allow_nan=False, width=32).map(float)
point = st.tuples(coord, coord)


@given(point, point, point, point)
def test_segment_intersection_matches_shapely(a, b, c, d):
    got = _collide.segments_intersect(*a, *b, *c, *d)
    assume(got != 2)
    want = shapely.intersects(shapely.LineString([a, b]) if a != b else shapely.Point(a),
                              shapely.LineString([c, d]) if c != d else shapely.Point(c))
    assert got == int(want)


@given(st.lists(st.tuples(st.integers(1, 5), st.integers(0, 359)), min_size=3, max_size=9,
                unique_by=lambda t: t[1]), point)
def test_point_in_polygon_matches_shapely(spokes, p):
    spokes.sort(key=lambda t: t[1])
    ring = np.array([[round(r * math.cos(math.radians(a)), 1),
                      round(r * math.sin(math.radians(a)), 1)] for r, a in spokes])
    poly = shapely.Polygon(ring)
    assume(poly.is_valid and poly.area > 0)
    got = _collide.point_in_polygon(p[0], p[1], ring[:, 0].copy(), ring[:, 1].copy(), 0, len(ring))
    assume(got != 2)
    assert got == int(poly.covers(shapely.Point(p)))


@given(point)
def test_point_on_the_boundary_counts_as_inside(p):
    ring = np.array(U_SHAPE, dtype=float)
    for (x0, y0), (x1, y1) in zip(ring, np.roll(ring, -1, axis=0), strict=True):
        for t in (0.0, 0.25, 0.5):
            q = (x0 + t * (x1 - x0), y0 + t * (y1 - y0))
            assert _collide.point_in_polygon(q[0], q[1], ring[:, 0].copy(), ring[:, 1].copy(),
                                             0, len(ring)) == 1
    got = _collide.point_in_polygon(p[0] + 5, p[1] + 5, ring[:, 0].copy(), ring[:, 1].copy(),
                                    0, len(ring))
    assert got == int(shapely.Polygon(ring).covers(shapely.Point(p[0] + 5, p[1] + 5)))
