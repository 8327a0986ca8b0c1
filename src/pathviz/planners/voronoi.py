"""The Voronoi roadmap: the generalized Voronoi diagram of the free space, start and goal
retracted onto it, and the path along it, as far from the obstacles as the diagram keeps.

Choset et al. 2005, 5.4 (the generalized Voronoi diagram and its retraction); O'Dunlaing and Yap
1985; LaValle 2006, 6.2.3 (maximum-clearance roadmaps). The diagram is
:mod:`pathviz.combinatorial.voronoi`: computed from boundary samples at most ``spacing`` apart,
every vertex equidistant from its two nearest obstacles within the bound stated there, and cut
to where the robot's circumscribed disc fits (so every point of every edge is free for it).
Start and goal join it by :func:`pathviz.combinatorial.retraction.retract` (up the clearance
gradient, or else to the nearest diagram point reached by a free straight motion). The search
is the one of :mod:`pathviz.planners.graph_planner`.

Events: ``node`` and ``edge`` (tree 2) for the diagram, with the points where start and goal
join it; the retraction as a start-tree ``node`` (tree 0: the start, then the join point with
the motion to it) and a goal-tree ``node`` (tree 1: the goal, then its join point); then the
search's ``frontier`` and ``expand`` steps.
"""

from __future__ import annotations

from collections.abc import Generator
from typing import Any

import numpy as np

from pathviz.combinatorial.graph_search import Graph
from pathviz.combinatorial.retraction import disc_fits, retract, roadmap
from pathviz.combinatorial.voronoi import MAX_SAMPLES, auto_spacing, diagram, free_space
from pathviz.events import EdgeAdded, Event, NodeAdded, TreeId
from pathviz.params import Param
from pathviz.planners.graph_planner import GRAPH_PARAMS, Build, GraphPlanner
from pathviz.problem import Problem
from pathviz.space import PlanningSpace

__all__ = ["VoronoiRoadmap"]


class VoronoiRoadmap(GraphPlanner):
    name = "voronoi"
    label = "Voronoi roadmap"
    summary = ("Follows the generalized Voronoi diagram, the points equidistant from their two "
               "nearest obstacles: the path of maximum clearance (for the robot's "
               "circumscribed disc).")
    description = (
        "The generalized Voronoi diagram is the set of free points with two nearest obstacles "
        "at the same distance: the middle of every corridor. pathviz computes it from points "
        "sampled along the obstacles' and the bounds' sides (spacing; 0 picks half the robot's "
        "circumscribed radius), keeping only the Voronoi edges between samples of different "
        "sides, and states how far that is from the exact diagram of line and parabola arcs "
        "(at most h^2 / (8 d) at clearance d for spacing h). It keeps only the part where the "
        "robot's circumscribed disc fits. The start and the goal are retracted onto it: each "
        "moves straight away from its nearest obstacle, up the clearance, until it meets the "
        "diagram (or, where that fails, to the nearest diagram point it reaches by a free "
        "straight motion). A* or Dijkstra then searches the diagram (search). The path keeps "
        "as far from the obstacles as the corridors allow, where the visibility graph's hugs "
        "them; it is not the shortest. If start and goal join parts of the diagram that do not "
        "meet, no path exists for the disc. It plans for the holonomic robot and the "
        "differential drive, which turns on the spot.")
    params = (Param("spacing", float, 0.0, 0.0, 100.0,
                    "Largest gap between boundary samples (0: half the circumscribed radius, or "
                    "wider for a boundary that needs more than 4,000 samples; any spacing is "
                    "widened to keep 10,000 at most)", "m"),
              *GRAPH_PARAMS)
    proof = ("the diagram is complete among the obstacles grown by the robot's circumscribed "
             "radius (their corners up to 4.6 % farther) up to its sampling error (at most half "
             "the spacing): no path exists for a disc that much wider than the robot's "
             "circumscribed one; that disc itself may still pass a slightly wider gap, and a "
             "robot smaller than its disc in some direction may pass narrower ones")

    def build(self, space: PlanningSpace, problem: Problem, free: Any) -> Build:
        r = float(space.model.rho)
        room = free_space(space.bounds, space.obstacles)
        h = max(self.p["spacing"] or auto_spacing(room, r), auto_spacing(room, 0, MAX_SAMPLES))
        d = diagram(space.bounds, space.obstacles, r, h, free=room)
        joins = []
        for where, pose in (("start", problem.start), ("goal", problem.goal)):
            p = np.asarray(pose[:2], dtype=np.float64)
            if not disc_fits(room, p, r):
                self.stop = self.disc_outside(where)
                return None
            j = retract(room, d, p, r)
            if j is None:
                self.stop = (f"the {where} cannot join the diagram: no free straight motion "
                             f"of the robot's circumscribed disc ({r:.3g} m) reaches it")
                return None
            joins.append((p, j))
        self.diagram_size, self.methods = len(d.points), tuple(j.method for _, j in joins)
        yield from ()
        graph = roadmap(d, joins)
        n = len(d.points)
        return graph, n + 1, n + 3

    def graph_events(self, space: PlanningSpace, problem: Problem,
                     graph: Graph) -> Generator[Event, None, None]:
        n = self.diagram_size
        poses = [self.pose(problem, graph.position(v)) for v in range(len(graph))]
        poses[n + 1], poses[n + 3] = problem.start, problem.goal
        ends = {n + 1, n + 3}
        for v, p in enumerate(poses):
            if v not in ends:
                yield NodeAdded(TreeId.ROADMAP, v, p)
        for a, b, _ in graph.edges():
            if a in ends or b in ends:
                continue
            path = space.steer(poses[a], poses[b])
            if path is not None:
                self.edges += 1
                yield EdgeAdded(TreeId.ROADMAP, a, b, path)
        for tree, end, join in ((TreeId.START, n + 1, n), (TreeId.GOAL, n + 3, n + 2)):
            yield NodeAdded(tree, end, poses[end])
            ends_of = (end, join) if tree is TreeId.START else (join, end)
            yield NodeAdded(tree, join, poses[join], end,
                            space.steer(poses[ends_of[0]], poses[ends_of[1]]))

    def unreached(self) -> str:
        return ("start and goal join parts of the diagram that do not meet (retracted by "
                + " and ".join(self.methods) + ")")
