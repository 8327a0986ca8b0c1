"""RRT*: the tree its events describe, costs that add up, rewiring that only ever saves, and paths
that approach the optimum where the optimum is known."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from helpers import box, example_as, samples_after_a_path, scene
from pathcheck import Robot, edge_problems, path_problems
from pathviz.events import CostImproved, NodeAdded, Rewired, SolutionFound, Status
from pathviz.run import collect, plan, run_setup, setup


def run(sc: Any, seed: int = 0, **params: Any):  # type: ignore[no-untyped-def]
    s = setup(sc, "rrt-star", {"shortcut": False, **params}, seed)
    events = list(run_setup(s))
    return s, events


def replay(events: list) -> tuple[dict[int, np.ndarray], dict[int, int], dict[int, Any]]:
    """Poses, parents and edge paths of the tree as the events build and rewire it."""
    poses: dict[int, np.ndarray] = {}
    parents: dict[int, int] = {}
    paths: dict[int, Any] = {}
    for e in events:
        if isinstance(e, NodeAdded):
            poses[e.id] = e.pose
            if e.parent is not None:
                parents[e.id], paths[e.id] = e.parent, e.path
        elif isinstance(e, Rewired):
            parents[e.id], paths[e.id] = e.parent, e.path
    return poses, parents, paths


def cost_from_root(node: int, parents: dict[int, int], paths: dict[int, Any]) -> float:
    total, seen = 0.0, set()
    while node in parents:
        assert node not in seen, "the rewired tree has a cycle"
        seen.add(node)
        total += paths[node].cost
        node = parents[node]
    assert node == 0, "a node is cut off from the root"
    return total


@pytest.mark.parametrize("model", ["holonomic", "diff_drive", "dubins", "reeds_shepp"])
def test_events_describe_a_tree_whose_costs_add_up(model: str) -> None:
    name = {"holonomic": "maze_holonomic", "diff_drive": "maze_diff_drive",
            "dubins": "open_dubins", "reeds_shepp": "parallel_parking_reeds_shepp"}[model]
    sc = example_as(name, model)
    s, events = run(sc, seed=3, improve_iterations=150)
    assert events[-1].status is Status.SOLVED
    poses, parents, paths = replay(events)
    robot = Robot.of(sc)
    planner = s.planner
    for node in poses:
        # the planner's own cost of each node is the sum along the tree the events describe
        assert planner.cost[node] == pytest.approx(cost_from_root(node, parents, paths), abs=1e-7)
    for e in events:
        if isinstance(e, Rewired):
            assert e.saved > 0
            assert edge_problems(robot, e.path.to_dict(), poses[e.parent], poses[e.id],
                                 f"rewire {e.id}") == []
    assert sum(isinstance(e, Rewired) for e in events) > 0


def test_improvements_fall_and_the_solution_is_the_last_one() -> None:
    sc = example_as("maze_holonomic", "holonomic")
    _, events = run(sc, seed=1, improve_iterations=600)
    costs = [e.cost for e in events if isinstance(e, CostImproved)]
    assert len(costs) >= 2 and all(b < a for a, b in zip(costs, costs[1:], strict=False))
    sol = events[-2]
    assert isinstance(sol, SolutionFound)
    assert sol.cost == pytest.approx(costs[-1], rel=1e-9)
    assert path_problems(sc, sol.to_dict(), 0.1) == []
    # improving stops after the asked-for number of iterations past the first path
    first = next(e.iteration for e in events if isinstance(e, CostImproved))
    assert events[-1].stats.iterations == first + 600


def test_zero_improvement_iterations_stop_at_the_first_path() -> None:
    _, events = run(example_as("maze_holonomic", "holonomic"), seed=2, improve_iterations=0)
    assert sum(isinstance(e, CostImproved) for e in events) == 1
    first = next(e for e in events if isinstance(e, CostImproved))
    assert events[-1].stats.iterations == first.iteration


@pytest.mark.parametrize("model,radius,iterations", [("holonomic", None, 1500),
                                                     ("reeds_shepp", 2.0, 2500),
                                                     ("dubins", 2.0, 400)])
def test_open_space_cost_approaches_the_direct_motion(model: str, radius: float | None,
                                                      iterations: int) -> None:
    """With no obstacles the optimum is the direct local path: never beaten, closely approached.

    Parents and rewirings are tried within ``range`` only, so with a range of 3 m the path
    straightens over some hundreds of iterations (the holonomic robot's random headings too)."""
    extra = {"turning_radius": radius} if radius else {}
    sc = scene([], model, start=(2, 2, 0), goal=(18, 14, 1.0), bounds=(0, 0, 20, 20), **extra)
    s, events = run(sc, seed=4, range=3.0, improve_iterations=iterations)
    best = s.space.steer(np.array(sc.start), np.array(sc.goal)).cost
    sol = events[-2]
    assert isinstance(sol, SolutionFound)
    assert sol.cost >= best - 1e-9
    assert sol.cost <= 1.06 * best, (sol.cost, best)


def test_finds_cheaper_paths_than_rrt_around_an_obstacle() -> None:
    """The same scene and seeds: RRT*'s paths are shorter than RRT's (unshortcut) every time."""
    sc = scene([box(8, 2, 12, 18)], "holonomic", start=(2, 10, 0), goal=(18, 10, 0),
               bounds=(0, 0, 20, 20))
    for seed in range(3):
        rrt = collect(plan(sc, "rrt", {"shortcut": False, "range": 3.0}, seed=seed))
        star = collect(plan(sc, "rrt-star", {"shortcut": False, "range": 3.0,
                                             "improve_iterations": 1500}, seed=seed))
        assert rrt.solved and star.solved
        assert star.solution.length < rrt.solution.length
    # and never shorter than going round the box's corner by straight lines
    around = 2 * math.hypot(8 - 0.5 - 2, 18 + 0.5 - 10) + (12.5 - 7.5)
    assert star.solution.length >= around - 1e-6


def test_the_svg_draws_the_tree_as_it_ends() -> None:
    """A rewired node's old edge is not drawn: the picture equals that of the final tree."""
    from dataclasses import replace

    from pathviz.svg import render_svg

    sc = example_as("maze_holonomic", "holonomic")
    s, events = run(sc, seed=5, improve_iterations=100)
    _, _, final = replay(events)
    assert any(isinstance(e, Rewired) for e in events)
    settled = [replace(e, path=final[e.id]) if isinstance(e, NodeAdded) and e.parent is not None
               else e for e in events if not isinstance(e, Rewired)]
    fp = [np.array(sc.robot.footprint)]
    assert render_svg(sc, events, fp) == render_svg(sc, settled, fp)
    assert render_svg(sc, events, fp) != render_svg(sc, [e for e in events
                                                         if not isinstance(e, Rewired)], fp)


@pytest.mark.parametrize("model", ["holonomic", "reeds_shepp"])
def test_after_the_first_path_samples_come_from_the_informed_ellipse(model: str) -> None:
    """Once a path of cost c is known, every sample lies where a cheaper path could pass: its
    straight-line distances to start and goal sum to less than c (and it is in the bounds)."""
    sc = example_as("open_holonomic", model)
    xmin, ymin, xmax, ymax = sc.bounds
    for informed in (True, False):
        _, events = run(sc, seed=1, informed=informed, improve_iterations=600)
        poses, outside = samples_after_a_path(sc, events)
        assert all(xmin <= q[0] <= xmax and ymin <= q[1] <= ymax for q in poses)
        assert len(poses) > 300
        # uniform samples fall outside the ellipse often; informed ones never
        missed = sum(outside)
        assert (missed == 0) if informed else (missed > len(poses) / 10), (informed, missed)


def test_informed_samples_are_uniform_over_ellipse_and_bounds() -> None:
    """Both ways of drawing (from the ellipse, or from the bounds when the ellipse is larger)
    give poses inside both, spread evenly: as many on each side of the ellipse's axes."""
    sc = example_as("open_holonomic", "holonomic")
    space = setup(sc, "rrt-star", {}, 0).space
    xmin, ymin, xmax, ymax = space.bounds
    start = np.array([xmin + 10.0, (ymin + ymax) / 2, 0.0])
    goal = np.array([xmin + 14.0, (ymin + ymax) / 2, 0.0])
    for cost in (6.0, 4.0 * (xmax - xmin)):  # an ellipse inside the bounds; one far larger
        q = np.array([space.sample_informed(start, goal, cost) for _ in range(4000)])
        assert np.all((q[:, 0] >= xmin) & (q[:, 0] <= xmax) & (q[:, 1] >= ymin) & (q[:, 1] <= ymax))
        sums = np.hypot(*(q[:, :2] - start[:2]).T) + np.hypot(*(q[:, :2] - goal[:2]).T)
        assert np.all(sums < cost)
        assert np.all((q[:, 2] >= -np.pi) & (q[:, 2] <= np.pi))
        if cost == 6.0:
            centre = (start + goal) / 2
            for axis in (0, 1):
                share = np.mean(q[:, axis] > centre[axis])
                assert 0.45 < share < 0.55
            # uniform in area: a quarter of the points within half the semi-axes' ellipse
            a, b = cost / 2, math.sqrt(9 - 4)
            inner = ((q[:, 0] - centre[0]) / a) ** 2 + ((q[:, 1] - centre[1]) / b) ** 2 < 0.25
            assert 0.21 < inner.mean() < 0.29


@pytest.mark.parametrize("planner", ["rrt-star", "prm-star"])
def test_an_anytime_run_to_its_time_limit_keeps_the_last_of_it_to_shorten_the_path(planner):
    """Improving stops 2.5 % before the limit, so the path is shortcut within the budget."""
    sc = example_as("narrow_passage_reeds_shepp", "reeds_shepp")
    s = setup(sc, planner, {"time_limit": 0.6, "improve_iterations": 2_000_000,
                            "max_nodes": 200_000, "max_iterations": 2_000_000}, 1)
    r = collect(run_setup(s))
    assert r.solved and r.solution is not None
    assert "kept to shorten the path" in s.planner.stop and "15 ms" in s.planner.stop
    assert s.term.elapsed() <= 0.6 + 0.05
    assert r.solution.length < r.solution.raw_length - 1e-6  # the kept time was used
    unshortened = setup(sc, planner, {"time_limit": 0.6, "improve_iterations": 2_000_000,
                                      "max_nodes": 200_000, "max_iterations": 2_000_000,
                                      "shortcut": False}, 1)
    collect(run_setup(unshortened))
    assert unshortened.planner.stop.startswith("time limit of 0.6 s reached")
    assert "kept" not in unshortened.planner.stop
