"""What the combinatorial planners share: a graph over the free space of the robot's disc,
searched by Dijkstra or A* with every step streamed, and the path it finds.

The graph comes from :mod:`pathviz.combinatorial` (a subclass builds it in :meth:`build`); it is
exact for a disc of the robot's circumscribed radius ``rho`` about its reference point: the
obstacles grown by ``rho`` (by a polygon just outside the round offset) and the bounds shrunk by
it. Every robot fits in that disc at every heading, so the path is free for the holonomic robot
(which turns while it translates) and for the differential drive (which turns on the spot at
each vertex and drives straight); the cars cannot follow a polyline, so these planners are for
those two models only (``models``).

Events: the subclass's own (cells), then a ``node`` (tree 2) for every graph vertex and an
``edge`` (tree 2) for every graph edge, then the search: ``frontier`` when a vertex enters the
frontier or gets cheaper there (its g and f), ``expand`` (tree 2) when it is settled and joins
the closed set (``weight`` = its g, the cost of the shortest path to it). Deterministic: no
random numbers are drawn, so every seed gives the same run.
"""

from __future__ import annotations

import math
from abc import abstractmethod
from collections.abc import Generator
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from pathviz.combinatorial.free_space import (
    MAX_BOUNDARY,
    TooLarge,
    boundary_size,
    clearance,
    free_space,
)
from pathviz.combinatorial.graph_search import METHODS, Graph, Push, Settle, search
from pathviz.events import EdgeAdded, Event, FrontierPushed, NodeAdded, NodeExpanded, TreeId
from pathviz.params import Param
from pathviz.planners.base import COMMON_PARAMS, Planner, Solve
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace
from pathviz.steering.base import LocalPath

__all__ = ["GraphPlanner", "SEARCH", "GRAPH_PARAMS", "STOP_EVERY"]

SEARCH = Param("search", str, "astar", None, None,
               "Graph search: A* (straight-line distance to the goal as its heuristic) or "
               "Dijkstra", choices=METHODS)
GRAPH_PARAMS = (SEARCH, *(Param("shortcut", bool, False, None, None, p.description)
                          if p.name == "shortcut" else p for p in COMMON_PARAMS))
Build = Generator[Event, None, tuple[Graph, int, int] | None]
STOP_EVERY = 256  # streamed cells or edges between two looks at the time limit and a stop
PROOF = ("the graph is complete among the obstacles grown by the robot's circumscribed radius "
         "(polygons just outside the round offset, their corners up to 4.6 % farther): no path "
         "exists for a disc 4.6 % wider than the robot's circumscribed one; that disc itself may "
         "still pass a gap up to 4.6 % wider than it, and a robot that is smaller than its disc "
         "in some direction may pass narrower ones")


class GraphPlanner(Planner):
    """A planner that builds a graph over the disc's free space and searches it."""

    models: ClassVar[tuple[str, ...]] = ("holonomic", "diff_drive")
    params = GRAPH_PARAMS
    proven = False  # the run showed that no path exists for the disc (else it was cut short)
    proof: ClassVar[str] = PROOF  # what a run without a path has shown when it is proven

    @property
    def not_a_proof(self) -> str:
        """What a run without a path has shown (read by :func:`pathviz.run._finished`)."""
        if self.proven:
            return self.proof
        return ("the graph was not built and searched to the end, so this says nothing about "
                "whether a path exists")

    @classmethod
    def describe(cls) -> dict[str, Any]:
        return {**super().describe(), "models": list(cls.models)}

    @abstractmethod
    def build(self, space: PlanningSpace, problem: Problem, free: Any) -> Build:
        """Yield the structure's own events; return the graph with the start's and the goal's
        vertices, or None (with ``self.stop`` saying why) when they cannot be joined to it."""

    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        self.radius = r = float(space.model.rho)
        obstacles = [np.asarray(o, dtype=np.float64) for o in space.obstacles]
        free = free_space(np.asarray(space.bounds), obstacles, r)
        if (n := boundary_size(free)) > MAX_BOUNDARY:
            self.stop = (f"the free space's boundary has {n:,} vertices, more than the "
                         f"{MAX_BOUNDARY:,} this planner takes (fewer or simpler obstacles)")
            return None
        self.term = term  # builds that take long look at it (stop_reason) as they go
        try:
            built = yield from self.build(space, problem, free)
        except TooLarge as too_large:
            self.stop = str(too_large)
            return None
        if built is None:
            return None
        graph, s, t = built
        self.nodes = len(graph)
        if self.stop_reason(term) is not None:
            return None
        yield from self.graph_events(space, problem, graph)
        if self.stop_reason(term) is not None:
            return None
        path = yield from self.search(graph, s, t, term)
        if path is None:
            return None
        return self.local_paths(space, problem, graph, path)

    def disc_outside(self, where: str) -> str:
        self.proven = True
        return (f"the {where} is within {self.radius:.3g} m (the robot's circumscribed radius) "
                f"of an obstacle or the bounds: the disc around it is not free")

    def outside_grown(self, space: PlanningSpace, where: str, pose: NDArray[np.float64]) -> str:
        """Why the start or goal is not in the grown obstacles' free space, saying how far it
        truly is: beside a grown corner the disc itself may be free."""
        d = clearance(np.asarray(space.bounds), list(space.obstacles), float(pose[0]),
                      float(pose[1]))
        if d <= self.radius:
            return self.disc_outside(where)
        self.proven = True
        return (f"the {where} is {d:.3g} m from the nearest obstacle or edge, farther than the "
                f"robot's circumscribed radius ({self.radius:.3g} m), but inside the obstacles "
                f"grown by it, whose polygons reach up to 4.6 % farther at their corners")

    def pose(self, problem: Problem, xy: tuple[float, float]) -> NDArray[np.float64]:
        p = problem.start.copy()
        p[0], p[1] = xy
        return p

    def graph_events(self, space: PlanningSpace, problem: Problem,
                     graph: Graph) -> Generator[Event, None, None]:
        poses = [self.pose(problem, graph.position(v)) for v in range(len(graph))]
        for v, p in enumerate(poses):
            yield NodeAdded(TreeId.ROADMAP, v, p)
        for k, (a, b, _) in enumerate(graph.edges()):
            if k % STOP_EVERY == 0 and self.stop_reason(self.term) is not None:
                return  # solve sees the stop
            path = space.steer(poses[a], poses[b])
            if path is not None:
                self.edges += 1
                yield EdgeAdded(TreeId.ROADMAP, a, b, path)

    def search(self, graph: Graph, s: int, t: int, term: Termination
               ) -> Generator[Event, None, list[int] | None]:
        steps = search(graph, s, t, self.p["search"])
        while True:
            try:
                step = next(steps)
            except StopIteration as done:
                if done.value.path is None:
                    self.stop = self.unreached()
                    self.proven = True
                return done.value.path  # type: ignore[no-any-return]
            if isinstance(step, Push):
                yield FrontierPushed(step.vertex, step.g, step.f, step.parent)
            elif isinstance(step, Settle):
                self.iterations += 1
                yield NodeExpanded(TreeId.ROADMAP, step.vertex, step.g)
                if self.stop_reason(term) is not None:
                    return None

    def unreached(self) -> str:
        return "the search settled every vertex it could reach and the goal was not among them"

    def local_paths(self, space: PlanningSpace, problem: Problem, graph: Graph,
                    path: list[int]) -> list[LocalPath] | None:
        """Straight motions through the path's vertices; each is checked like any planner's."""
        pts = [graph.position(v) for v in path]
        poses = [problem.start]
        for (ax, ay), (bx, by) in zip(pts, pts[1:-1], strict=False):
            p = self.pose(problem, (bx, by))
            if math.hypot(bx - ax, by - ay) > 0 and len(p) > 2:
                p[2] = math.atan2(by - ay, bx - ax)  # facing the way it came
            poses.append(space.model.normalize(p))
        poses.append(problem.goal)
        out = []
        for a, b in zip(poses, poses[1:], strict=False):
            if np.array_equal(a, b):
                continue
            lp = space.steer(a, b)
            if lp is None or space.check_motion(lp) is not None:
                self.stop = ("a motion along the graph collides: the resolution check found a "
                             "contact the grown polygons did not")
                return None
            out.append(lp)
        return out
