"""Exact cell decomposition: the vertical (trapezoidal) decomposition of the free space, its
adjacency graph through the cells' shared sides, and Dijkstra or A* on it.

LaValle, *Planning Algorithms*, 2006, 6.2.2 (vertical cell decomposition); Chazelle 1987 and
de Berg et al., *Computational Geometry*, 2008, ch. 6 (trapezoidal maps). The geometry is
:mod:`pathviz.combinatorial.trapezoid`; the search, the events and the robot models are those of
:mod:`pathviz.planners.graph_planner`. Events: first a ``cell`` (state ``free``) for each
trapezoid, left to right as the sweep closes them, then the graph and the search.
"""

from __future__ import annotations

from typing import Any

from pathviz.combinatorial.trapezoid import decompose
from pathviz.events import CellAdded
from pathviz.planners.graph_planner import STOP_EVERY, Build, GraphPlanner
from pathviz.problem import Problem
from pathviz.space import PlanningSpace

__all__ = ["Trapezoid"]


class Trapezoid(GraphPlanner):
    name = "trapezoid"
    label = "Vertical cell decomposition"
    summary = ("Cuts the free space into trapezoids by vertical lines through the obstacles' "
               "corners, joins neighbouring cells through their shared sides and searches that "
               "graph (exact for the robot's circumscribed disc).")
    description = (
        "The vertical cell decomposition is an exact cell decomposition: it cuts the free space "
        "into cells that cover it exactly, no more and no less. The obstacles are first grown by "
        "the robot's circumscribed radius (for a robot that is not a disc it plans for that "
        "disc, which holds the robot at every heading) and the bounds shrunk by it. From every "
        "corner of the grown obstacles a vertical line runs up and down until it meets an "
        "obstacle or the bounds; these lines cut the free space into trapezoids, some of them "
        "triangles, each convex. Two cells that share a piece of a vertical line are neighbours. "
        "The graph has a vertex at each cell's centroid and at the midpoint of each shared side, "
        "and the start and goal join the centroids of their cells. Then the search runs over "
        "it: A* with the straight-line distance to the goal as its heuristic, or Dijkstra "
        "(search). The method is complete for the grown polygons: if start and goal lie in "
        "cells that no chain of neighbours joins, no path exists for a disc 4.6 % wider than "
        "the robot's (the grown corners reach that far), and the run says so. Use it to see how "
        "a planner can decide exactly whether a path exists; its paths zigzag through the "
        "cells' centres and are not short (shortcut straightens them afterwards). It plans "
        "for the holonomic robot and the differential drive, which turns on the spot.")

    def build(self, space: PlanningSpace, problem: Problem, free: Any) -> Build:
        d = decompose(free)
        for k in range(len(d)):
            if k % STOP_EVERY == 0 and self.stop_reason(self.term) is not None:
                return None  # cut short: proven stays False
            yield CellAdded(k, tuple(d.polygon(k)), "free")
        graph = d.graph()
        ends = []
        for where, pose in (("start", problem.start), ("goal", problem.goal)):
            x, y = float(pose[0]), float(pose[1])
            cell = d.locate(x, y)
            if cell is None:
                self.stop = self.outside_grown(space, where, pose)
                return None
            v = graph.add_vertex(x, y)
            graph.add_edge(v, cell)  # of weight 0 when it stands on the centroid
            ends.append((v, cell))
        (s, cs), (t, ct) = ends
        if cs == ct:
            graph.add_edge(s, t)  # one convex cell holds both
        self.cells = d
        self.start_cell, self.goal_cell = cs, ct
        return graph, s, t

    def unreached(self) -> str:
        return (f"start and goal lie in cells not connected: no chain of adjacent free cells "
                f"joins cell {self.start_cell} to cell {self.goal_cell}")
