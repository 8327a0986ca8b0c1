"""The flood fill that proves a start or goal closed off, against a shapely reference."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
import shapely
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from pathviz import collect, load_example, parse_scenario, plan
from pathviz.events import Status
from pathviz.reachability import inscribed_disc, reachability

BOUNDS = (0.0, 0.0, 10.0, 10.0)
EXAMPLES = sorted(
    p.stem for p in (Path(__file__).parents[1] / "src/pathviz/examples").glob("*.json"))
SHARED = Path(os.environ.get("PATHVIZ_SHARED", "/work/shared")) / "scenarios"


def square(r: float) -> np.ndarray:
    return np.array([[r, r], [-r, r], [-r, -r], [r, -r]])


def grid_apart(obstacles: list[np.ndarray], r: float, a, b, inner: bool) -> bool | None:
    """An independent reference: a grid flood fill (cells of r / 3, 8-connected) of the disc's
    free space F, from exact point distances. ``inner``: only cells wholly inside F count, so
    "joined" proves a path of disc centres; else every cell that may touch F counts, so "apart"
    proves there is none. None when ``a`` or ``b`` reaches no counted cell."""
    cell = r / 3
    h = cell * math.sqrt(0.5)
    xs = np.arange(cell / 2, 10, cell)
    gx, gy = np.meshgrid(xs, xs)
    union = shapely.union_all([shapely.Polygon(o) for o in obstacles])
    d = np.minimum(shapely.distance(union, shapely.points(gx, gy)),
                   np.minimum.reduce([gx, 10 - gx, gy, 10 - gy]))
    free = d > r + h if inner else d >= r - h
    label = np.where(free, np.arange(free.size).reshape(free.shape), free.size)
    while True:  # every free cell takes the smallest label among itself and its neighbours
        pad = np.pad(label, 1, constant_values=free.size)
        best = np.minimum.reduce([pad[1 + di:pad.shape[0] - 1 + di, 1 + dj:pad.shape[1] - 1 + dj]
                                  for di in (-1, 0, 1) for dj in (-1, 0, 1)])
        best = np.where(free, best, free.size)
        if np.array_equal(best, label):
            break
        label = best
    if inner:  # joined to the cells it sees within its clearance beyond r (straight moves in F)
        la, lb = (np.unique(label[np.hypot(gx - p[0], gy - p[1]) < clearance(obstacles, p) - r])
                  for p in (a, b))
        la, lb = la[la < free.size], lb[lb < free.size]
        return None if not (la.size and lb.size) else not np.intersect1d(la, lb).size
    la, lb = (label[int(p[1] // cell), int(p[0] // cell)] for p in (a, b))
    if free.size in (la, lb):
        return None
    return bool(la != lb)


def clearance(obstacles: list[np.ndarray], p) -> float:
    union = shapely.union_all([shapely.Polygon(o) for o in obstacles])
    return min(union.distance(shapely.Point(p)), p[0], 10 - p[0], p[1], 10 - p[1])


walls = st.lists(st.tuples(st.floats(0.5, 9.0), st.floats(0.5, 9.0), st.floats(0.1, 4.0),
                           st.booleans()), min_size=0, max_size=4)


def wall_polygons(spec) -> list[np.ndarray]:
    out = []
    for x, y, length, horizontal in spec:
        w, h = (length, 0.2) if horizontal else (0.2, length)
        out.append(np.array(shapely.box(x, y, min(x + w, 10), min(y + h, 10)).exterior.coords[:-1]))
    return out


def barrier(x: float, y: float, gap: float) -> list[np.ndarray]:
    """A wall across the bounds at ``x`` with a gap of ``gap`` metres centred at ``y``."""
    parts = [shapely.box(x, 0, x + 0.2, max(0.0, y - gap / 2)),
             shapely.box(x, min(10.0, y + gap / 2), x + 0.2, 10)]
    return [np.array(p.exterior.coords[:-1]) for p in parts if p.area > 1e-6]


@settings(max_examples=60)
@given(walls, st.floats(3, 7), st.floats(0, 10), st.floats(0, 1), st.floats(0.25, 0.6),
       st.floats(0.3, 2.8), st.floats(0.3, 2.8), st.floats(0.2, 9.8), st.floats(0.2, 9.8))
def test_closed_off_agrees_with_grid_flood_fills(spec, x, y, g, r, ax, bx, ay, by):
    """Never closed off where a path of disc centres exists (sound), always where even the
    coarse over-approximating fill finds none (complete up to a grid). Scenes: random walls and
    a barrier with a gap between 0 and 5 r, start left of it, goal right of it."""
    obstacles = wall_polygons(spec) + barrier(x, y, 5 * r * g)
    a, b = (x - ax, ay), (x + 0.2 + bx, by)
    assume(clearance(obstacles, a) > r and clearance(obstacles, b) > r)  # start, goal free
    got = reachability(BOUNDS, obstacles, square(r), (*a, 0.3), (*b, -1.2))
    assert got.disc.radius == pytest.approx(r, rel=1e-3)
    if grid_apart(obstacles, r, a, b, inner=True) is False:
        assert not got.closed, "closed off, yet a path of disc centres joins start and goal"
    if grid_apart(obstacles, r, a, b, inner=False):
        assert got.closed and got.closed_off in ("start", "goal") and got.region_m2 > 0


@given(st.floats(3, 7), st.floats(0, 10), st.floats(0, 4), st.floats(0.2, 0.6))
def test_a_barrier_closes_exactly_when_its_gap_is_narrower_than_the_disc(x, y, gap, r):
    """The gap that is left inside the bounds, against the disc's diameter (1 % either side)."""
    left = min(10.0, y + gap / 2) - max(0.0, y - gap / 2)
    assume(abs(left - 2 * r) > 0.01 * r)
    got = reachability(BOUNDS, barrier(x, y, gap), square(r), (x - 1, 5, 0), (x + 1.2, 5, 0))
    assert got.closed == (left < 2 * r)


@pytest.mark.parametrize("gap", [0.0, 0.5, 1.19])
def test_a_gap_narrower_than_the_disc_closes_the_room(gap):
    """A room around the goal, one wall with a gap narrower than the disc's 1.2 m."""
    r = 0.6
    got = reachability(BOUNDS, room(gap), square(r), (1, 1, 0), (7, 7, 0))
    assert got.closed and got.closed_off == "goal"
    assert "no path exists: the goal's region is closed off from the start" in got.explain()


@pytest.mark.parametrize("gap", [1.21, 2.0])
def test_a_gap_the_disc_passes_is_not_closed(gap):
    got = reachability(BOUNDS, room(gap), square(0.6), (1, 1, 0), (7, 7, 0))
    assert not got.closed and got.explain() == ""


def room(gap: float) -> list[np.ndarray]:
    """Walls 0.2 m thick around [5, 9] x [5, 9]; the bottom wall has a gap centred at x = 7."""
    half = gap / 2
    out = [shapely.box(5, 9, 9.2, 9.2), shapely.box(5, 5, 5.2, 9.2), shapely.box(9, 5, 9.2, 9.2),
           shapely.box(5, 5, 7 - half, 5.2), shapely.box(7 + half, 5, 9.2, 5.2)]
    return [np.array(b.exterior.coords[:-1]) for b in out if b.area > 0]


def test_the_disc_sits_where_the_footprint_is_widest():
    """A car whose reference point is its rear axle: the disc's centre is 1 m ahead of it."""
    car = np.array([[2.5, 0.8], [-0.5, 0.8], [-0.5, -0.8], [2.5, -0.8]])
    d = inscribed_disc(car)
    assert d.radius == pytest.approx(0.8, rel=1e-2) and -0.5 + 0.8 <= d.center[0] <= 2.5 - 0.8
    assert d.at((3.0, 4.0, math.pi / 2)) == pytest.approx((3.0, 4.0 + d.center[0]), abs=1e-9)


def known_paths() -> list[tuple[str, dict]]:
    out = [(n, load_example(n).model_dump(mode="json")) for n in EXAMPLES]
    out += [(p.stem, json.loads(p.read_text())) for p in sorted(SHARED.glob("*.json"))]
    return [(n, sc) for n, sc in out if sc.get("solvable") is not False]


@pytest.mark.parametrize("name,data", known_paths(), ids=[n for n, _ in known_paths()])
def test_no_scene_with_a_known_path_is_called_closed(name, data):
    sc = parse_scenario(data)
    got = reachability(sc.bounds, [np.array(o) for o in sc.obstacles],
                       np.array(sc.robot.footprint), sc.start, sc.goal)
    assert not got.closed, name


def walled() -> dict:
    sc = load_example("open_holonomic").model_dump(mode="json")
    gx, gy = sc["goal"][:2]
    parts = [shapely.box(*b) for b in [(gx - 2.5, gy - 2.5, gx + 2.5, gy - 2),
                                       (gx - 2.5, gy + 2, gx + 2.5, gy + 2.5),
                                       (gx - 2.5, gy - 2, gx - 2, gy + 2),
                                       (gx + 2, gy - 2, gx + 2.5, gy + 2)]]
    sc["obstacles"] += [list(map(list, p.exterior.coords[:-1])) for p in parts]
    sc["solvable"] = False
    return sc


@pytest.mark.parametrize("planner", ["rrt", "rrt-connect", "est", "prm"])
def test_a_walled_in_goal_ends_the_run_at_once(planner):
    r = collect(plan(parse_scenario(walled()), planner, {"time_limit": 30}, seed=1))
    assert r.finished.status is Status.NO_PATH and r.finished.stats.nodes == 0
    assert r.finished.reason.startswith("no path exists: the goal's region is closed off")
    assert r.finished.stats.elapsed_s < 5


def test_without_the_fill_a_sampling_planner_says_what_it_cannot_conclude():
    r = collect(plan(parse_scenario(walled()), "rrt", {"max_nodes": 200, "flood_fill": False}))
    assert r.finished.status is Status.NO_PATH and r.finished.stats.nodes == 200
    assert "has not shown that none exists" in r.finished.reason


def test_the_cli_says_closed_off(tmp_path, capsys):
    from pathviz.cli import main

    f = tmp_path / "walled.json"
    f.write_text(json.dumps(walled()))
    assert main(["plan", str(f), "--planner", "rrt"]) == 1
    assert "closed off" in capsys.readouterr().out
