"""RRT: one tree from the start, grown towards uniform samples and, with some probability, the goal.

LaValle, "Rapidly-exploring random trees: a new tool for path planning", 1998; seed Algorithms
3.3 and 3.4 (extendRRT).
"""

from __future__ import annotations

from pathviz.events import TreeId
from pathviz.params import Param
from pathviz.planners.base import COMMON_PARAMS, RANGE, Extend, Planner, Solve, add_root, tree_for
from pathviz.planners.propagation import GOAL_TOLERANCE
from pathviz.planners.propagation import to_goal as into_goal
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace

__all__ = ["RRT"]


class RRT(Planner):
    name = "rrt"
    label = "RRT"
    summary = "One tree from the start; each step extends the nearest node towards a random sample."
    params = (RANGE, Param("goal_bias", float, 0.05, 0.0, 1.0,
                           "Probability of extending towards the goal instead of a sample"),
              *GOAL_TOLERANCE, *COMMON_PARAMS)

    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        tree = tree_for(space, problem.start, TreeId.START)
        self.nodes = 1
        yield add_root(tree)
        bias = self.p["goal_bias"]
        while self.stop_reason(term) is None:
            self.iterations += 1
            to_goal = space.rng.random() < bias
            q = problem.goal if to_goal else space.sample()
            if not to_goal:
                yield from self.drawn(q)
            result, new = yield from self.extend(space, tree, q)
            if not space.exact_steering:
                # the trailer: each new node tries the goal region (module propagation)
                done = None if result is Extend.TRAPPED else (
                    yield from into_goal(self, space, tree, new, problem.goal))
                if done is not None:
                    return done
                continue
            if result is Extend.TRAPPED or to_goal:
                if result is Extend.REACHED and to_goal:
                    return tree.paths_from_root(new)
                continue
            # A new node close to the goal tries the goal straight away.
            if space.distance(tree.pose(new), problem.goal[None, :])[0] <= self.p["range"]:
                result, last = yield from self.extend(space, tree, problem.goal, near=new)
                if result is Extend.REACHED:
                    return tree.paths_from_root(last)
        return None
