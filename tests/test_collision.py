import numpy as np
import pytest
import shapely

from helpers import box, scene
from pathviz.collision import BOUNDS, CollisionChecker
from pathviz.models import build_model
from pathviz.run import setup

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


def test_thin_wall_is_not_tunnelled():
    """The motion check's guarantee: no obstacle wider than the resolution is crossed."""
    res = 0.1
    wall = box(5.0, 0.0, 5.0 + 1.01 * res, 10)
    s = setup(scene([wall], start=(2, 5, 0), goal=(8, 5, 0), footprint=[[0, -0.01], [0.01, 0],
                                                                     [0, 0.01]]),
              "rrt", {"resolution": res})
    path = s.space.steer(s.problem.start, s.problem.goal)
    assert s.space.check_motion(path) is not None


def test_cspace_obstacles_are_grown_by_the_radius():
    c, m = checker([box(4, 4, 6, 6)])
    grown = c.cspace_obstacles()
    poly = shapely.Polygon(grown[0])
    assert poly.area == pytest.approx(4 + 8 * m.rho + np.pi * m.rho**2, rel=0.01)
    assert c.bounding_boxes().tolist() == [[4, 4, 6, 6]]
