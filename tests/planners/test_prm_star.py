"""PRM*: neighbours growing with log n, a roadmap that keeps improving the path, and the optimum
approached where it is known."""

from __future__ import annotations

import math

import numpy as np
import pytest

from helpers import example_as, samples_after_a_path, scene
from pathcheck import path_problems
from pathviz.events import CostImproved, EdgeAdded, SolutionFound, Status
from pathviz.planners.prm_star import PRMStar
from pathviz.run import run_setup, setup


def run(sc, seed=0, **params):  # type: ignore[no-untyped-def]
    s = setup(sc, "prm-star", {"shortcut": False, **params}, seed)
    return s, list(run_setup(s))


def test_neighbours_grow_with_the_log_of_the_roadmap() -> None:
    sc = example_as("maze_holonomic", "holonomic")
    s, events = run(sc, seed=0, improve_iterations=0)
    planner = s.planner
    assert isinstance(planner, PRMStar)
    n = len(planner.roadmap)
    assert planner.neighbours() == math.ceil(1.1 * math.e * (1 + 1 / 3) * math.log(n))
    # no node was tried against more than k(n) others when it joined (k only grows)
    tried: dict[int, set[int]] = {}
    for e in events:
        if isinstance(e, EdgeAdded):
            tried.setdefault(e.a, set()).add(e.b)
    assert max(len(v) for v in tried.values()) <= 2 * planner.neighbours()


def test_improvements_fall_and_end_after_the_asked_samples() -> None:
    sc = example_as("maze_holonomic", "holonomic")
    _, events = run(sc, seed=3, improve_iterations=200)
    found = [e for e in events if isinstance(e, CostImproved)]
    costs = [e.cost for e in found]
    assert len(costs) >= 2 and all(b < a for a, b in zip(costs, costs[1:], strict=False))
    sol = events[-2]
    assert isinstance(sol, SolutionFound) and sol.cost == pytest.approx(costs[-1], rel=1e-9)
    assert path_problems(sc, sol.to_dict(), 0.1) == []
    fin = events[-1]
    assert fin.status is Status.SOLVED
    assert fin.stats.iterations - found[0].iteration >= 200


@pytest.mark.parametrize("model,radius", [("holonomic", None), ("reeds_shepp", 2.0)])
def test_open_space_cost_approaches_the_direct_motion(model: str, radius: float | None) -> None:
    extra = {"turning_radius": radius} if radius else {}
    sc = scene([], model, start=(2, 2, 0), goal=(18, 14, 1.0), bounds=(0, 0, 20, 20), **extra)
    s, events = run(sc, seed=1, max_edge=4.0, improve_iterations=400)
    best = s.space.steer(np.array(sc.start), np.array(sc.goal)).cost
    sol = events[-2]
    assert isinstance(sol, SolutionFound)
    assert best - 1e-9 <= sol.cost <= 1.1 * best, (sol.cost, best)


@pytest.mark.parametrize("model", ["holonomic", "reeds_shepp"])
def test_after_the_first_path_new_samples_lie_where_a_cheaper_path_could_pass(model: str) -> None:
    sc = example_as("open_holonomic", model)
    for informed in (True, False):
        _, events = run(sc, seed=3, informed=informed, improve_iterations=400)
        poses, outside = samples_after_a_path(sc, events)
        assert len(poses) >= 300
        missed = sum(outside)
        assert (missed == 0) if informed else (missed > len(poses) / 10), (informed, missed)
