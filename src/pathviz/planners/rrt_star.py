"""RRT*: RRT that picks each new node's cheapest parent and rewires its neighbours through it.

Karaman and Frazzoli, "Sampling-based algorithms for optimal motion planning", IJRR 2011
(Algorithm 6, the k-nearest variant). Each new node ``x`` joins the tree as in RRT (the motion from
the nearest node must be free), then:

- *choose parent*: among the k(n) = ``rewire_factor`` * 2^(d + 1) e (1 + 1/d) log n nearest
  nodes, ``x`` takes the one through which it is reached most cheaply by a free motion;
- *rewire*: each of those neighbours that would be reached more cheaply through ``x`` gets ``x``
  as its parent, and its whole subtree becomes cheaper by the same amount.

Both try only motions within ``range`` (as OMPL's RRTstar): with k(n) in the hundreds most
neighbours of a young tree are far, and a long motion is costly to check and seldom free.

With k(n) above 2^(d + 1) e (1 + 1/d) log n the cost of the best path converges to the optimum
as the tree grows (asymptotic optimality; d is the dimension of the configuration space). That is
the k-nearest constant of Karaman and Frazzoli's proof as OMPL's RRTstar uses it; the smaller
e (1 + 1/d), PRM*'s, gives a tree whose parents are too near to straighten a path: on
open_holonomic at 3000 nodes its raw path cost 3 % more. The planner is *anytime*:
it keeps improving after the first path and reports every improvement (:class:`CostImproved`),
until the budget ends or ``improve_iterations`` iterations have passed since the first path (of a
time limit it keeps the last 2.5 %, at most 0.1 s, to shortcut the path: ``time_to_shorten``).
After the first path of cost c the samples come from the ellipse of positions whose straight-line
distances to the start and goal sum to less than c (``informed``; Gammell, Srinivasa and Barfoot,
"Informed RRT*", IROS 2014): every model's cost is at least that distance, so no cheaper path
passes anywhere else.
Costs are the robot model's own: the length for cars, length plus weighted turning for the
holonomic robot. Edges only run from parent to child, so Dubins cars are handled correctly.
"""

from __future__ import annotations

import math
from collections.abc import Generator

import numpy as np
from numpy.typing import NDArray

from pathviz.events import CostImproved, Event, NodeAdded, Rewired, TreeId
from pathviz.params import Param
from pathviz.planners.base import COMMON_PARAMS, RANGE, Planner, Solve, add_root, tree_for
from pathviz.planners.tree import Tree
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace
from pathviz.steering.base import LocalPath

__all__ = ["RRTStar"]

_EPS = 1e-9  # a cost must fall by more than this to count as cheaper


class RRTStar(Planner):
    name = "rrt-star"
    label = "RRT*"
    exact_only = True
    summary = ("RRT that gives each new node its cheapest neighbour as parent and rewires the "
               "neighbours through it: the path keeps getting shorter (asymptotically optimal).")
    description = (
        "RRT* grows one tree from the start as RRT does, but each new node looks at its k(n) "
        "nearest nodes, k(n) = rewire_factor * 2^(d+1) e(1 + 1/d) * log n for n nodes in a "
        "d-dimensional configuration space, and takes as its parent the one through which a free "
        "motion reaches it most cheaply (choose parent). Then each of those neighbours that "
        "would be cheaper through the new node is rewired to it: its old edge is replaced and "
        "its whole subtree gets cheaper. With rewire_factor at least 1 the best path's cost "
        "converges to the optimum as the tree grows (asymptotic optimality, Karaman and Frazzoli "
        "2011). It is an anytime planner: it reports every cheaper path ('improved') and keeps "
        "improving for improve_iterations iterations after the first path, or until the budget "
        "ends. Use it when the path's quality matters more than the time to a first path; "
        "RRT-Connect finds a feasible path sooner. Parameters: range (the longest motion added "
        "in one step), goal_bias (how often it steers to the goal), rewire_factor (more "
        "neighbours: better paths per node, more collision checks), improve_iterations (how "
        "long it polishes the path; 0 stops at the first), informed (after the first path of "
        "cost c, draw samples only from the ellipse of positions whose straight-line distances "
        "to the start and the goal add up to less than c: no cheaper path can pass elsewhere, "
        "so the tree grows where it can still improve; Gammell et al. 2014). Costs are the "
        "robot model's: the length for cars, the length plus weighted turning for holonomic "
        "and diff-drive robots.")
    params = (RANGE,
              Param("goal_bias", float, 0.05, 0.0, 1.0,
                    "Probability of extending towards the goal instead of a sample"),
              Param("rewire_factor", float, 1.1, 1.0, 10.0,
                    "Neighbours considered: this times 2^(d+1) e(1 + 1/d) log n (1 is the "
                    "theory's bound)"),
              Param("improve_iterations", int, 1000, 0, 2_000_000,
                    "After the first path, keep improving it for this many iterations "
                    "(0: stop at the first path)"),
              Param("informed", bool, True, None, None,
                    "After the first path, sample only where a cheaper path could pass (the "
                    "ellipse about the start and goal)"),
              *COMMON_PARAMS)

    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        self.tree = tree = tree_for(space, problem.start, TreeId.START)
        self.cost = np.zeros(1024)  # cost-to-come of each node (grown as the tree grows)
        self.children: list[list[int]] = [[]]
        self.nodes = 1
        yield add_root(tree)
        goal = problem.goal
        ends: list[tuple[int, LocalPath | None]] = []  # node, its free motion to the goal
        best = math.inf
        best_end: tuple[int, LocalPath | None] | None = None
        d = space.model.dim
        k_rrt = self.p["rewire_factor"] * 2 ** (d + 1) * math.e * (1.0 + 1.0 / d)
        first = None
        while self.stop_reason(term) is None:
            if first is not None and self.iterations - first >= self.p["improve_iterations"]:
                self.stop = f"improved for {self.p['improve_iterations']} iterations"
                break
            if first is not None and self.time_to_shorten(term):
                break
            self.iterations += 1
            # Towards the goal only until it is reached: afterwards a goal sample would add the
            # goal's pose again (OMPL's RRTstar stops goal biasing there too).
            to_goal = best_end is None and space.rng.random() < self.p["goal_bias"]
            q = (goal if to_goal else space.sample_informed(problem.start, goal, best)
                 if self.p["informed"] and best_end is not None else space.sample())
            if not to_goal:
                yield from self.drawn(q)
            new = yield from self.grow(space, q, k_rrt)
            if new is None:
                continue
            pose = tree.pose(new)
            gap = space.distance(pose, goal[None, :])[0]
            if gap <= _EPS:
                ends.append((new, None))
            elif gap <= self.p["range"]:
                got = space.steer_checked(pose, goal)
                if got is not None and got[1] is None:
                    ends.append((new, got[0]))
            improved = False
            for end in ends:
                cost = float(self.cost[end[0]]) + (end[1].cost if end[1] is not None else 0.0)
                if cost < best - _EPS:
                    best, best_end, improved = cost, end, True
            if improved and best_end is not None:
                first = self.iterations if first is None else first
                length = sum(p.length for p in self.route(best_end))
                yield CostImproved(self.iterations, best, length, self.nodes, term.elapsed())
        return None if best_end is None else self.route(best_end)

    def route(self, end: tuple[int, LocalPath | None]) -> list[LocalPath]:
        node, last = end
        return self.tree.paths_from_root(node) + ([last] if last is not None else [])

    def grow(self, space: PlanningSpace, q: NDArray[np.float64], k_rrt: float
             ) -> Generator[Event, None, int | None]:
        """Add a node towards ``q`` with its cheapest parent, then rewire; its id, or None."""
        tree = self.tree
        near, _ = tree.nearest(q)
        path = self.steer_from(space, tree, near, q)
        if path is None:
            return None
        if path.cost > self.p["range"]:
            path = path.prefix(self.p["range"])
        hit = space.check_motion(path)
        if hit is not None:
            yield from self.reject(space, tree.id, near, path, hit)
            return None
        pose = path.end
        k = min(len(tree), math.ceil(k_rrt * math.log(len(tree) + 1)))
        ids, into = tree.nn.k_nearest(pose, k)  # costs from each neighbour to the new pose
        parent, edge = near, path
        # the neighbours within range that would reach the new pose more cheaply than ``near``,
        # cheapest first (a motion longer than a step is not tried, as in OMPL's RRTstar)
        totals = self.cost[ids] + into
        cheaper = np.flatnonzero((totals < self.cost[near] + path.cost - _EPS)
                                 & (into < self.p["range"]))
        for j in cheaper[np.lexsort((ids[cheaper], totals[cheaper]))]:
            i = int(ids[j])
            got = space.steer_checked(tree.pose(i), pose)
            if got is not None and got[1] is None:
                parent, edge = i, got[0]
                break
        new = tree.add(pose, parent, edge)
        if new == len(self.cost):
            self.cost = np.concatenate((self.cost, np.zeros(len(self.cost))))
        self.cost[new] = self.cost[parent] + edge.cost
        self.children.append([])
        self.children[parent].append(new)
        self.nodes += 1
        self.edges += 1
        yield NodeAdded(tree.id, new, pose, parent, edge)
        yield from self.rewire(space, tree, new, ids.tolist())
        return new

    def rewire(self, space: PlanningSpace, tree: Tree, new: int, ids: list[int]
               ) -> Generator[Event, None, None]:
        """Give each of ``ids`` the parent ``new`` where that makes it cheaper."""
        pose = tree.pose(new)
        idx = np.asarray(ids, dtype=np.int64)
        out = space.distance(pose, tree.nn.active[idx])  # costs from the new pose to each
        for j in np.flatnonzero((self.cost[new] + out < self.cost[idx] - _EPS)
                                & (out < self.p["range"])):
            i = int(idx[j])
            # the cost of ``i`` may have fallen since (a rewiring above lowered its subtree)
            if self.cost[new] + out[j] >= self.cost[i] - _EPS or i == tree.parents[new]:
                continue
            got = space.steer_checked(pose, tree.pose(i))
            if got is None or got[1] is not None:
                continue
            cand = got[0]
            saved = self.cost[i] - (self.cost[new] + cand.cost)
            if saved <= _EPS:
                continue
            self.children[tree.parents[i]].remove(i)
            self.children[new].append(i)
            tree.parents[i], tree.paths[i] = new, cand
            self.lower(i, saved)
            yield Rewired(tree.id, i, new, cand, saved)

    def lower(self, node: int, saved: float) -> None:
        """Make ``node`` and everything below it ``saved`` cheaper."""
        todo = [node]
        while todo:
            n = todo.pop()
            self.cost[n] -= saved
            todo.extend(self.children[n])
