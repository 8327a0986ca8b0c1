"""EST: expansive space trees, single or bidirectional.

Hsu, Latombe and Motwani, "Path planning in expansive configuration spaces", 1997; seed 3.2.3 and
Algorithm 3.6. A node is chosen for expansion with probability proportional to
``1 / (1 + n)``, where ``n`` counts the tree's other nodes within ``density_radius`` of it, so
sparse frontiers grow and crowded places (start and goal) are not oversampled. The chosen node is
extended towards a random pose within ``range`` of it. Bidirectional EST also grows a goal tree and,
after each new node, tries to join it to the nearest node of the other tree.
"""

from __future__ import annotations

import numpy as np

from pathviz.events import NodeExpanded, TreeId, TreesConnected
from pathviz.params import Param
from pathviz.planners.base import COMMON_PARAMS, RANGE, Extend, Planner, Solve, add_root, tree_for
from pathviz.planners.propagation import GOAL_TOLERANCE, bridge, link, to_goal
from pathviz.planners.tree import Tree, join
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace

__all__ = ["EST"]


class _Density:
    """Selection weights 1 / (1 + neighbours within radius), updated as nodes arrive."""

    def __init__(self, radius: float) -> None:
        self.radius = radius
        self.counts = np.zeros(1024)
        self.size = 0

    def add(self, tree: Tree, i: int) -> None:
        if self.size == len(self.counts):
            self.counts = np.concatenate((self.counts, np.zeros(len(self.counts))))
        pts, q = tree.nn.active[:i], tree.pose(i)
        near = np.flatnonzero(np.hypot(pts[:, 0] - q[0], pts[:, 1] - q[1]) <= self.radius)
        self.counts[near] += 1
        self.counts[i] = near.size
        self.size = i + 1

    def choose(self, rng: np.random.Generator) -> tuple[int, float]:
        w = 1.0 / (1.0 + self.counts[: self.size])
        c = np.cumsum(w)
        i = int(np.searchsorted(c, rng.random() * c[-1], side="right"))
        i = min(i, self.size - 1)
        return i, float(w[i] / c[-1])


class EST(Planner):
    name = "est"
    label = "EST"
    summary = "Expands nodes chosen with probability falling with the density of nodes around them."
    params = (RANGE,
              Param("density_radius", float, 3.0, 0.01, 1000.0,
                    "Nodes closer than this count towards a node's density", "m"),
              Param("bidirectional", bool, True, None, None, "Grow a second tree from the goal"),
              *GOAL_TOLERANCE, *COMMON_PARAMS)

    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        trees = [tree_for(space, problem.start, TreeId.START)]
        if self.p["bidirectional"]:
            trees.append(tree_for(space, problem.goal, TreeId.GOAL))
        dens = [_Density(self.p["density_radius"]) for _ in trees]
        for t, d in zip(trees, dens, strict=True):
            d.add(t, 0)
            yield add_root(t)
        self.nodes = len(trees)
        k = 0
        while self.stop_reason(term) is None:
            self.iterations += 1
            t, d = trees[k], dens[k]
            i, weight = d.choose(space.rng)
            yield NodeExpanded(t.id, i, weight)
            q = space.sample_near(t.pose(i), self.p["range"])
            yield from self.drawn(q)
            result, new = yield from self.extend(space, t, q, near=i)
            if result is not Extend.TRAPPED:
                d.add(t, new)
                joined = yield from self._join(space, trees, k, new, problem)
                if joined is not None:
                    return joined
            k = (k + 1) % len(trees)
        return None

    def _join(self, space: PlanningSpace, trees: list[Tree], k: int, new: int,
              problem: Problem) -> Solve:
        """Try to connect node ``new`` of ``trees[k]`` to the goal (one tree) or the other tree."""
        t = trees[k]
        if len(trees) == 1 and not space.exact_steering:
            return (yield from to_goal(self, space, t, new, problem.goal))
        if len(trees) == 1:
            other_pose, target = problem.goal, -1
        else:
            other = trees[1 - k]
            target, _ = other.nearest(t.pose(new))
            other_pose = other.pose(target)
        q_new = t.pose(new)
        ends = (q_new, other_pose) if t.forward else (other_pose, q_new)
        if not space.exact_steering:
            if t.forward:  # the start tree's nodes try the goal region first
                done = yield from to_goal(self, space, t, new, problem.goal)
                if done is not None:
                    return done
            path = link(self, space, *ends)
        else:
            path = space.steer(*ends)
        if path is None or (space.exact_steering and path.cost > self.p["range"]):
            return None
        hit = space.check_motion(path)
        if hit is not None:
            yield from self.reject(space, t.id, new, path, hit, None if target < 0 else target)
            return None
        self.edges += 1
        if len(trees) == 1:
            return t.paths_from_root(new) + [path]
        s, g = (t, trees[1 - k]) if t.forward else (trees[1 - k], t)
        si, gi = (new, target) if t.forward else (target, new)
        if space.exact_steering:
            yield TreesConnected(si, gi, path)
            return join(s, si, g, gi, path)
        joined = bridge(self, space, s, si, g, gi, path, problem.goal)
        if joined is not None:
            yield TreesConnected(si, gi, path)
        return joined

