"""KPIECE: the grid over the projection, the cell choice by importance, and kept free parts."""

from __future__ import annotations

import math

import numpy as np
import pytest

from helpers import box, example_as, scene
from pathcheck import Robot, edge_problems, path_problems
from pathviz.events import EdgeRejected, NodeAdded, NodeExpanded, SolutionFound, Status
from pathviz.planners.kpiece import _Grid
from pathviz.run import run_setup, setup

CORRIDOR = scene([box(0, 4, 16, 6), box(4, 10, 20, 12), box(0, 16, 16, 18)], "holonomic",
                 start=(2, 2, 0), goal=(2, 20, 0), bounds=(0, 0, 20, 22),
                 footprint=[[-0.4, -0.4], [0.4, -0.4], [0.4, 0.4], [-0.4, 0.4]])


def run(sc, seed=0, **params):  # type: ignore[no-untyped-def]
    s = setup(sc, "kpiece", {"shortcut": False, **params}, seed)
    return s, list(run_setup(s))


def test_every_node_sits_in_the_cell_of_its_projection() -> None:
    s, events = run(CORRIDOR, seed=1)
    assert events[-1].status is Status.SOLVED
    planner, grid = s.planner, s.planner.grid
    cell = planner.cell
    assert cell == pytest.approx(22 / 20)
    seen: list[int] = []
    for key, c in grid.index.items():
        for node in grid.nodes[c]:
            x, y = planner.tree.pose(node)[:2]
            assert (math.floor(x / cell), math.floor(y / cell)) == key
            seen.append(node)
        occupied = sum((key[0] + dx, key[1] + dy) in grid.index
                       for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)))
        assert grid.neighbours[c] == occupied
    assert sorted(seen) == list(range(len(planner.tree)))


def test_the_cell_chosen_is_the_most_important_of_its_kind() -> None:
    g = _Grid()
    # a plus shape: the centre (0, 0) is interior, the four arms exterior
    for i, key in enumerate([(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)]):
        g.add(key, i, 1.0)
    g.add((1, 0), 5, 1.0)  # the right arm holds two nodes: half as important
    g.score[g.index[(0, -1)]] = 3.0
    rng = np.random.default_rng(0)
    c, imp = g.choose(rng, border_fraction=1.0)
    assert c == g.index[(0, -1)] and imp == pytest.approx(3.0 / ((1 + 1) * 1 * 1))
    c, imp = g.choose(rng, border_fraction=0.0)
    assert c == g.index[(0, 0)] and imp == pytest.approx(1.0 / ((4 + 1) * 1 * 1))
    assert g.selections[g.index[(0, -1)]] == 2 and g.selections[g.index[(0, 0)]] == 2
    # picked again, the cell's importance halves with its selections
    c, imp = g.choose(rng, border_fraction=1.0)
    assert c == g.index[(0, -1)] and imp == pytest.approx(3.0 / (2 * 2))


def test_expansions_come_from_chosen_nodes_and_free_parts_are_kept() -> None:
    s, events = run(CORRIDOR, seed=2, min_valid_path_fraction=0.1)
    robot = Robot.of(CORRIDOR)
    poses: dict[int, np.ndarray] = {}
    chosen, partial = None, 0
    rejected_from: int | None = None
    for e in events:
        if isinstance(e, NodeExpanded):
            chosen, rejected_from = e.id, None
            assert e.weight > 0
        elif isinstance(e, EdgeRejected):
            rejected_from = e.a
        elif isinstance(e, NodeAdded):
            poses[e.id] = e.pose
            if e.parent is None:
                continue
            assert e.parent == chosen
            assert edge_problems(robot, e.path.to_dict(), poses[e.parent], e.pose, "edge") == []
            partial += rejected_from == e.parent
    assert partial > 0
    _, strict = run(CORRIDOR, seed=2, min_valid_path_fraction=1.0)
    kept = [i for i, e in enumerate(strict) if isinstance(e, NodeAdded)
            and i > 0 and isinstance(strict[i - 1], EdgeRejected)]
    assert kept == []


@pytest.mark.parametrize("name,model", [("maze_holonomic", "holonomic"),
                                        ("open_dubins", "dubins"),
                                        ("parallel_parking_reeds_shepp", "reeds_shepp")])
def test_solves_with_a_valid_path(name: str, model: str) -> None:
    sc = example_as(name, model)
    _, events = run(sc, seed=0)
    sol = events[-2]
    assert events[-1].status is Status.SOLVED and isinstance(sol, SolutionFound)
    assert path_problems(sc, sol.to_dict(), 0.1) == []
