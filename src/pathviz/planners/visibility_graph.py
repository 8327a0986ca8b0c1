"""The visibility graph: the shortest path among the grown obstacles, which hugs their corners.

Lozano-Pérez and Wesley, "An algorithm for planning collision-free paths among polyhedral
obstacles", CACM 1979; LaValle, *Planning Algorithms*, 2006, 6.2.4. The graph joins the start,
the goal and the grown obstacles' corners by every free segment tangent at its corners
(:mod:`pathviz.combinatorial.visibility`); the search, the events and the robot models are those
of :mod:`pathviz.planners.graph_planner`. The path found is the shortest for the robot's
circumscribed disc among the grown polygons: it touches them, keeping exactly the radius (and
the small outward margin of the polygons) from the obstacles, where a Voronoi roadmap keeps as
far from them as it can.
"""

from __future__ import annotations

from typing import Any

from pathviz.combinatorial.free_space import holds
from pathviz.combinatorial.visibility import visibility_graph
from pathviz.planners.graph_planner import Build, GraphPlanner
from pathviz.problem import Problem
from pathviz.space import PlanningSpace

__all__ = ["VisibilityGraph"]


class VisibilityGraph(GraphPlanner):
    name = "visibility_graph"
    label = "Visibility graph"
    summary = ("Joins start, goal and the grown obstacles' corners by every free straight segment "
               "and searches that graph: the shortest path, hugging the obstacles (for the "
               "robot's circumscribed disc).")
    description = (
        "The visibility graph gives the shortest path among polygons. The obstacles are first "
        "grown by the robot's circumscribed radius (for a robot that is not a disc it plans for "
        "that disc, which holds the robot at every heading) and the bounds shrunk by it. A "
        "shortest path from start to goal is then a chain of straight segments that bends only "
        "at corners of the grown obstacles, and each of its segments touches the obstacle at "
        "the corners it joins without entering it. So the graph joins the start, the goal and "
        "those corners by every free segment between them that is tangent at its corners (the "
        "reduced visibility graph); segments may touch an obstacle or run along its side, never "
        "cross it. The search runs over it: A* with the straight-line distance to the goal as "
        "its heuristic, admissible because every edge costs its length, or Dijkstra (search); "
        "both find the same cost. Use it when the shortest path matters and the obstacles are "
        "few polygons: the path hugs the obstacles at exactly the robot's radius, where a "
        "Voronoi roadmap keeps as far from them as it can. It plans for the holonomic robot and "
        "the differential drive, which turns on the spot at each corner.")

    def build(self, space: PlanningSpace, problem: Problem, free: Any) -> Build:
        s, g = problem.start, problem.goal
        for where, pose in (("start", s), ("goal", g)):
            if not holds(free, float(pose[0]), float(pose[1])):
                self.stop = self.outside_grown(space, where, pose)
                return None
        vis = visibility_graph(free, (float(s[0]), float(s[1])), (float(g[0]), float(g[1])),
                               stop=lambda: self.stop_reason(self.term) is not None)
        yield from ()
        return None if vis is None else (vis.graph, 0, 1)

    def unreached(self) -> str:
        return ("start and goal are not joined in the visibility graph: no chain of free "
                "segments between the grown obstacles' corners leads from one to the other")
