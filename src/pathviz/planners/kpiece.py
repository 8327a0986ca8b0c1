"""KPIECE: a tree grown from the cells of a grid over a projection, favouring the frontier.

Şucan and Kavraki, "Kinodynamic motion planning by interior-exterior cell exploration", WAFR
2008 (KPIECE1, the geometric variant of OMPL). The *projection* maps a pose to the plane: its
position (x, y), the reference point of the robot; heading and any hitch angle are left out, so
the grid's cells are squares of ``cell_size`` metres of the workspace. A cell is *interior* when
all four of its side neighbours hold tree nodes too, else *exterior* (the frontier).

Each iteration picks a cell: from the exterior cells with probability ``border_fraction``, else
from the interior ones, the cell of highest importance

    importance = score / ((neighbours + 1) * coverage * selections)

(neighbours: occupied side neighbours; coverage: the cell's nodes; selections: how often it was
picked). A new cell scores (1 + ln i) / (1 + d), i the iteration and d its first node's distance
to the goal, and a failed expansion halves the score of its cell. In the cell it picks a node,
recent ones more likely (half-normal), steers towards a pose drawn within ``range`` of it, and
keeps the motion if it is free, or its free beginning if that is at least
``min_valid_path_fraction`` of it. A node within ``range`` of the goal tries the goal.
Narrow, twisting passages suit it: the frontier cells inside them keep being picked however few
nodes they hold, where RRT's samples rarely fall there.
"""

from __future__ import annotations

import math
from collections.abc import Generator

import numpy as np

from pathviz.events import Event, NodeAdded, NodeExpanded, TreeId
from pathviz.params import Param
from pathviz.planners.base import COMMON_PARAMS, RANGE, Planner, Solve, add_root, tree_for
from pathviz.planners.tree import Tree
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace
from pathviz.steering.base import LocalPath

__all__ = ["KPIECE"]

_SIDES = ((1, 0), (-1, 0), (0, 1), (0, -1))


class _Grid:
    """The cells of the projection: their nodes and the figures importance is made of."""

    def __init__(self) -> None:
        self.index: dict[tuple[int, int], int] = {}
        self.nodes: list[list[int]] = []
        self.score: list[float] = []
        self.selections: list[int] = []
        self.neighbours: list[int] = []

    def add(self, key: tuple[int, int], node: int, score: float) -> int:
        c = self.index.get(key)
        if c is None:
            c = self.index[key] = len(self.nodes)
            self.nodes.append([])
            self.score.append(score)
            self.selections.append(1)
            self.neighbours.append(0)
            for dx, dy in _SIDES:
                n = self.index.get((key[0] + dx, key[1] + dy))
                if n is not None:
                    self.neighbours[n] += 1
                    self.neighbours[c] += 1
        self.nodes[c].append(node)
        return c

    def choose(self, rng: np.random.Generator, border_fraction: float) -> tuple[int, float]:
        """The cell to expand and its importance."""
        nb = np.array(self.neighbours)
        imp = np.array(self.score) / ((nb + 1) * np.array([len(n) for n in self.nodes])
                                      * np.array(self.selections))
        exterior = nb < len(_SIDES)
        pool = exterior if rng.random() < border_fraction else ~exterior
        if not pool.any():
            pool = ~pool
        c = int(np.argmax(np.where(pool, imp, -np.inf)))
        self.selections[c] += 1
        return c, float(imp[c])


class KPIECE(Planner):
    name = "kpiece"
    label = "KPIECE"
    exact_only = True
    summary = ("Grows a tree from grid cells over the robot's position, preferring frontier cells "
               "that are little explored: good in narrow, twisting corridors.")
    description = (
        "KPIECE (Kinodynamic Planning by Interior-Exterior Cell Exploration, Şucan and Kavraki "
        "2008; OMPL's KPIECE1) grows one tree from the start and decides where to grow it with a "
        "grid over a projection of the configuration space. The projection is the robot's "
        "position: a pose (x, y, theta) maps to (x, y), heading and hitch angle left out, so the "
        "cells are squares of cell_size metres of the workspace. A cell whose four side "
        "neighbours all hold tree nodes is interior; the others are exterior, the frontier. Each "
        "iteration picks the most important cell, from the frontier with probability "
        "border_fraction; importance falls with how often the cell was picked, how many nodes "
        "it holds and how many neighbours it has, and is higher for cells found later and nearer "
        "the goal (a failed expansion halves it). A node of that cell, recent ones more likely, "
        "is steered towards a pose within range of it; a colliding motion is kept up to the "
        "collision if its free part is at least min_valid_path_fraction of it. Use it in narrow, "
        "twisting corridors: the frontier cells inside keep being picked however few samples "
        "fall there, where RRT's uniform samples rarely do. It does not optimise the path. "
        "Parameters: range, goal_bias, cell_size (0: a twentieth of the bounds' longer side), "
        "border_fraction, min_valid_path_fraction.")
    params = (RANGE,
              Param("goal_bias", float, 0.05, 0.0, 1.0,
                    "Probability of steering towards the goal instead of near the chosen node"),
              Param("cell_size", float, 0.0, 0.0, 1000.0,
                    "Side of the projection's grid cells (0: a twentieth of the bounds' longer "
                    "side)", "m"),
              Param("border_fraction", float, 0.9, 0.0, 1.0,
                    "Probability of expanding a frontier (exterior) cell"),
              Param("min_valid_path_fraction", float, 0.2, 0.0, 1.0,
                    "A motion that collides is kept up to the collision if its free part is at "
                    "least this fraction of it"),
              *COMMON_PARAMS)

    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        self.tree = tree = tree_for(space, problem.start, TreeId.START)
        x0, y0, x1, y1 = space.bounds
        self.cell = self.p["cell_size"] or max(x1 - x0, y1 - y0) / 20.0
        self.grid = _Grid()
        self.nodes = 1
        self.goal = problem.goal
        self.place(space, 0)
        yield add_root(tree)
        while self.stop_reason(term) is None:
            self.iterations += 1
            c, importance = self.grid.choose(space.rng, self.p["border_fraction"])
            members = self.grid.nodes[c]
            back = int(abs(space.rng.standard_normal()) * len(members) / 3.0)
            node = members[max(0, len(members) - 1 - back)]
            yield NodeExpanded(tree.id, node, importance)
            to_goal = space.rng.random() < self.p["goal_bias"]
            q = problem.goal if to_goal else space.sample_near(tree.pose(node), self.p["range"])
            if not to_goal:
                yield from self.drawn(q)
            new = yield from self.expand(space, node, q)
            if new is None:
                self.grid.score[c] *= 0.5
                continue
            done = yield from self.try_goal(space, new)
            if done is not None:
                return done
        return None

    def place(self, space: PlanningSpace, node: int) -> None:
        pose = self.tree.pose(node)
        key = (math.floor(pose[0] / self.cell), math.floor(pose[1] / self.cell))
        gap = float(space.distance(pose, self.goal[None, :])[0])
        self.grid.add(key, node, (1.0 + math.log(max(1, self.iterations))) / (1.0 + gap))

    def expand(self, space: PlanningSpace, node: int, q: np.ndarray
               ) -> Generator[Event, None, int | None]:
        """A new node on the motion from ``node`` towards ``q`` (its free part), or None."""
        tree = self.tree
        step = space.extend_motion(tree.pose(node), q, self.p["range"], True)
        if step is None:
            return None
        path, _, hit = step
        if hit is not None:
            yield from self.reject(space, tree.id, node, path, hit)
            part = self.free_part(space, path, hit.index)
            if part is None:
                return None
            path = part
        new = tree.add(path.end, node, path)
        self.nodes += 1
        self.edges += 1
        self.place(space, new)
        yield NodeAdded(tree.id, new, path.end, node, path)
        return new

    def free_part(self, space: PlanningSpace, path: LocalPath, hit: int) -> LocalPath | None:
        """The beginning of ``path`` before the colliding sample ``hit``, if long enough."""
        samples = len(space.last_motion) if space.last_motion is not None else 0
        fraction = (hit - 1) / max(1, samples - 1)
        if fraction < max(self.p["min_valid_path_fraction"], 1e-9):
            return None
        part = path.prefix(fraction * path.cost)
        return part if space.check_motion(part) is None else None

    def try_goal(self, space: PlanningSpace, new: int) -> Solve:
        tree: Tree = self.tree
        pose = tree.pose(new)
        gap = space.distance(pose, self.goal[None, :])[0]
        if gap <= 1e-9:
            return tree.paths_from_root(new)
        if gap > self.p["range"]:
            return None
        step = space.extend_motion(pose, self.goal, math.inf, True, whole=True)
        if step is None:
            return None
        to, _, hit = step
        if hit is not None:
            yield from self.reject(space, tree.id, new, to, hit)
            return None
        self.edges += 1
        return tree.paths_from_root(new) + [to]
