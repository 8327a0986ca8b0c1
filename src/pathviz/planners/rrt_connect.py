"""RRT-Connect: a tree from the start and one from the goal, each greedily connecting to the other.

Kuffner and LaValle, "RRT-Connect: an efficient approach to single-query path planning", 2000;
seed Algorithms 3.3-3.5. The goal tree grows with paths that end at its nodes, so it is correct for
robots whose paths cannot be reversed (Dubins cars).
"""

from __future__ import annotations

from dataclasses import replace

from pathviz.events import TreeId, TreesConnected
from pathviz.planners.base import COMMON_PARAMS, RANGE, Extend, Planner, Solve, add_root, tree_for
from pathviz.planners.propagation import GOAL_TOLERANCE, bridge, link, to_goal
from pathviz.planners.tree import Tree, join
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace

__all__ = ["RRTConnect", "connect_range"]


def connect_range(model: str, turning_radius: float | None) -> float:
    """RRT-Connect's range when none is given: 8 m, or two turning radii for a Dubins or
    Reeds-Shepp car that turns tighter (at most about 115 degrees of turn per step).

    Its connect step chains steps towards the other tree; for a car that turns tightly a long
    step towards a pose beside or behind it loops round and hits a wall. benchmarks/
    bench_range.py (40 seeds, set-up included) measured the mean time of 6 m steps against 8 m
    for the cars of radius 3 m: 0.71 in the Reeds-Shepp maze, 0.81 in the twisting corridor,
    0.93 and 0.97 in the forests of 400 and 100 polygons (the medians: 0.84, 1.13, 0.89, 1.08;
    a seed may take five times another). For the cars of radius 4 m shorter steps were faster in
    the dead end and slower in the open scenes; for holonomic robots 6 m was mixed (0.60 of the
    time in the quadtree passage, 1.30 in the bug trap), so they keep 8 m.
    """
    r = turning_radius
    return min(RANGE.default, 2.0 * r) if model in ("dubins", "reeds_shepp") and r else \
        RANGE.default


CONNECT_RANGE = replace(
    RANGE, default=None, auto=connect_range,
    description="Longest motion added to a tree in one step (a cost: metres for cars); when not "
                "given, 8 m, or two turning radii for a Dubins or Reeds-Shepp car if that is less")


class RRTConnect(Planner):
    name = "rrt-connect"
    label = "RRT-Connect"
    summary = "Two trees, from start and goal; one extends, the other tries to connect to it; swap."
    params = (CONNECT_RANGE, *GOAL_TOLERANCE, *COMMON_PARAMS)

    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        self.goal = problem.goal
        a = tree_for(space, problem.start, TreeId.START)
        b = tree_for(space, problem.goal, TreeId.GOAL)
        self.nodes = 2
        yield add_root(a)
        yield add_root(b)
        while self.stop_reason(term) is None:
            self.iterations += 1
            q = space.sample()
            yield from self.drawn(q)
            result, new = yield from self.extend(space, a, q)
            if result is not Extend.TRAPPED:
                if not space.exact_steering and a.forward:  # the trailer: try the goal region
                    done = yield from to_goal(self, space, a, new, problem.goal)
                    if done is not None:
                        return done
                joined = yield from self.connect(space, term, b, a, new)
                if joined is not None:
                    return joined
            a, b = b, a
        return None

    def connect(self, space: PlanningSpace, term: Termination, tree: Tree, other: Tree,
                target: int) -> Solve:
        """Extend ``tree`` towards node ``target`` of ``other`` until trapped or joined."""
        q = other.pose(target)
        while self.stop_reason(term) is None:
            near, _ = tree.nearest(q)
            exact = space.exact_steering
            ends = (tree.pose(near), q) if tree.forward else (q, tree.pose(near))
            if exact:  # steered and, within the range, checked in one step
                step = space.extend_motion(*ends, self.p["range"], tree.forward, whole=True,
                                           hit_path=self.detail)
                path, fits, hit = (None, False, None) if step is None else step
            else:
                path = link(self, space, *ends)
                fits = path is not None
                hit = None if path is None else space.check_motion(path)
            if fits:  # within the range: the join is the motion (its path unbuilt if it hits)
                if hit is not None:
                    yield from self.reject(space, tree.id, near, path, hit, b=target)
                    return None
                assert path is not None
                self.edges += 1
                s, g = (tree, other) if tree.forward else (other, tree)
                si, gi = (near, target) if tree.forward else (target, near)
                joined = join(s, si, g, gi, path) if exact else bridge(
                    self, space, s, si, g, gi, path, self.goal)
                if joined is not None:
                    yield TreesConnected(si, gi, path)
                return joined
            result, _ = yield from self.extend(space, tree, q, near=near)
            if result is not Extend.ADVANCED or not exact:
                return None  # a propagated step is one random control: one per connect
        return None
