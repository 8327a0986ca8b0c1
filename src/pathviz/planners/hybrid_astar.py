"""Hybrid A*: A* over a lattice of (x, y, heading) cells whose nodes hold exact car poses.

Dolgov, Thrun, Montemerlo and Diebel, "Practical search techniques in path planning for
autonomous driving", 2008 (and IJRR 2010). The search keeps the continuous pose each lattice
cell was first reached with (cells of ``cell_size`` metres and ``heading_bins`` headings) and
expands it by *primitives*: arcs of length ``step`` at the curvatures ``k / (n r)``, k = -n..n
(n = ``steering_values``, r the turning radius; k = 0 drives straight), forwards, and in reverse
for the Reeds-Shepp car. Each primitive is a :class:`LocalPath` checked by
``space.check_motion``, so the paths have the resolution guarantee of every planner.

Costs: metres driven, those in reverse times ``reverse_penalty``, plus ``switch_penalty`` for
each change between forward and reverse. The heuristic is the larger of two lower bounds on the
length still to drive, so it never exceeds the (penalised) cost still to pay: the obstacle-free
Dubins or Reeds-Shepp distance to the goal (``space.distance``) and the obstacle-aware distance
of :mod:`pathviz.planners.hybrid_heuristic`. Every ``analytic_every`` expansions, and at every
expansion once that bound is under three turning radii, the popped node tries the exact
shortest Dubins or Reeds-Shepp path to the goal (``space.steer``); a free one ends the search at
exactly the goal pose.

Events: ``node`` for each node put in the open set (tree 0, with its parent and primitive),
``expand`` when a node is popped (``weight`` = g / f, the share of its estimated total cost
already driven: 0 at the start, 1 at the goal), ``rejected`` for each colliding primitive or
analytic path, and the free analytic path as the last ``node`` (at the goal). The search is
deterministic: it draws no random numbers, so every seed gives the same run.

For the car with a trailer the lattice adds cells of ``hitch_cell`` radians of hitch angle
(:meth:`HybridAStar.key`), and each primitive carries the trailer along (``space.carry``: the
hitch angle integrated in closed form); a primitive is valid only if both bodies are free and
the hitch stays within its limit all along. The heuristic is the same (the car's length still to
drive bounds the whole robot's). The analytic expansion is the Reeds-Shepp path with the trailer
simulated along it (``space.connect``: shot over the turning radius until the trailer arrives
within ``goal_hitch_tolerance`` of the goal's hitch angle), accepted if it is valid; a popped
node inside the goal region (position, heading and hitch tolerances) also ends the search there.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Generator
from typing import ClassVar

import numpy as np
from numpy.typing import NDArray

from pathviz.events import Event, NodeAdded, NodeExpanded, TreeId
from pathviz.params import Param
from pathviz.planners.base import COMMON_PARAMS, Planner, Solve, add_root, tree_for
from pathviz.planners.hybrid_heuristic import DistanceGrid, reference_radius
from pathviz.planners.propagation import GOAL_TOLERANCE
from pathviz.planners.tree import Tree
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace
from pathviz.steering.base import Kind, LocalPath, Segment, arc, straight

__all__ = ["HybridAStar"]

_NEAR = 3.0  # turning radii: closer than this, every expansion tries the analytic path
Key = tuple[int, ...]


class HybridAStar(Planner):
    name = "hybrid-astar"
    label = "Hybrid A*"
    summary = ("A* over a grid of positions and headings, expanded by steering arcs the car can "
               "drive and finished by the exact Dubins or Reeds-Shepp path to the goal.")
    models: ClassVar[tuple[str, ...] | None] = ("dubins", "reeds_shepp", "trailer")
    why_not = "its motion primitives are the arcs of a car with a minimum turning radius"
    not_a_proof = ("a lattice search that finds no path has not shown that none exists (smaller "
                   "cells, a shorter step or more steering values may find one)")
    params = (
        Param("cell_size", float, 1.0, 0.05, 100.0, "Side of the lattice's position cells", "m"),
        Param("heading_bins", int, 36, 4, 720, "Heading cells of the lattice (a full turn)"),
        Param("step", float, 0.0, 0.0, 100.0,
              "Length of each motion primitive (0: 1.5 times the cell's diagonal)", "m"),
        Param("steering_values", int, 1, 1, 8,
              "Curvatures each side of straight ahead, up to 1 / turning radius"),
        Param("reverse_penalty", float, 2.0, 1.0, 100.0,
              "Cost of a metre driven in reverse, in metres driven forwards"),
        Param("switch_penalty", float, 2.0, 0.0, 1000.0,
              "Added cost of each change between forward and reverse", "m"),
        Param("analytic_every", int, 5, 1, 100_000,
              "Try the exact Dubins or Reeds-Shepp path to the goal every this many expansions"),
        Param("hitch_cell", float, 0.5, 0.01, 3.2,
              "Car with a trailer: width of the lattice's hitch-angle cells", "rad"),
        *GOAL_TOLERANCE, *COMMON_PARAMS)

    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        self._prepare(space, problem)
        tree = tree_for(space, problem.start, TreeId.START)
        self.nodes = 1
        yield add_root(tree)
        self.g, self.dirs = [0.0], [0]
        self.best: dict[Key, float] = {self.key(problem.start): 0.0}
        closed: set[Key] = set()
        h0 = self.heuristic(space, problem.start)
        heap: list[tuple[float, int]] = [(h0, 0)] if math.isfinite(h0) else []
        while heap:
            if self.stop_reason(term) is not None:
                return None
            f, node = heapq.heappop(heap)
            key = self.key(tree.pose(node))
            if key in closed or self.g[node] > self.best[key]:
                continue  # a cheaper node reached this cell since
            closed.add(key)
            self.iterations += 1
            yield NodeExpanded(tree.id, node, self.g[node] / f if f > 0 else 1.0)
            if self.in_goal(space, tree.pose(node), problem.goal):
                return tree.paths_from_root(node)
            if self._analytic_due(f - self.g[node]):
                done = yield from self._analytic(space, tree, node, problem.goal)
                if done is not None:
                    return done
            for seg in self.segments:
                new = yield from self._expand(space, tree, node, seg, closed)
                if new is not None:
                    heapq.heappush(heap, new)
        self.stop = "every lattice cell the car can reach was expanded"
        return None

    # -- set-up -----------------------------------------------------------------------------
    def _prepare(self, space: PlanningSpace, problem: Problem) -> None:
        p, model = self.p, space.model
        self.r = r = float(model.turning_radius or 1.0)
        self.reverse = model.symmetric  # the Reeds-Shepp car reverses, the Dubins car does not
        self.origin = np.asarray(space.bounds[:2], dtype=np.float64)
        step = p["step"] or 1.5 * math.sqrt(2.0) * p["cell_size"]
        n = p["steering_values"]
        segs: list[Segment] = []
        for direction in ((1, -1) if self.reverse else (1,)):
            segs.append(straight(step, direction))
            for k in range(1, n + 1):
                segs += [arc(Kind.LEFT, step, direction, r * n / k),
                         arc(Kind.RIGHT, step, direction, r * n / k)]
        self.segments = segs
        obstacles = [np.asarray(o, dtype=np.float64) for o in space.obstacles]
        self.grid = DistanceGrid(np.asarray(space.bounds), obstacles,
                                 reference_radius(model.footprint), problem.goal)
        self.goal = problem.goal
        self.since_analytic = 0

    def key(self, pose: NDArray[np.float64]) -> Key:
        """The lattice cell of ``pose``."""
        c, bins = self.p["cell_size"], self.p["heading_bins"]
        t = int((pose[2] + math.pi) / (2 * math.pi) * bins) % bins
        cell = (int((pose[0] - self.origin[0]) // c), int((pose[1] - self.origin[1]) // c), t)
        return cell if len(pose) < 4 else (*cell, math.floor(pose[3] / self.p["hitch_cell"]))

    def heuristic(self, space: PlanningSpace, pose: NDArray[np.float64]) -> float:
        """A lower bound on the length from ``pose`` to the goal (inf: the goal is out of reach)."""
        around = self.grid(pose)
        if not math.isfinite(around):
            return math.inf
        return max(around, float(space.distance(pose, self.goal[None, :])[0]))

    # -- steps ------------------------------------------------------------------------------
    def primitive(self, pose: NDArray[np.float64], seg: Segment) -> NDArray[np.float64]:
        """The pose ``seg`` driven from ``pose`` ends at: along the arc's chord (length
        d sinc(phi / 2) in the mean heading)."""
        d, phi = seg.direction * seg.length, seg.turn
        half = phi / 2
        chord = d * (math.sin(half) / half if abs(half) > 1e-12 else 1.0)
        end = pose.copy()
        end[0] += chord * math.cos(pose[2] + half)
        end[1] += chord * math.sin(pose[2] + half)
        end[2] = math.remainder(pose[2] + phi, 2 * math.pi)
        if end[2] >= math.pi:
            end[2] -= 2 * math.pi
        return end

    def _expand(self, space: PlanningSpace, tree: Tree, node: int, seg: Segment,
                closed: set[Key]) -> Generator[Event, None, tuple[float, int] | None]:
        """Drive ``seg`` from ``node``; the new open-set entry (f, id), or None."""
        pose = tree.pose(node)
        path = space.carry(LocalPath(pose.copy(), self.primitive(pose, seg), (seg,),
                                     radius=self.r, word=seg.kind.value))
        end = path.end
        key = self.key(end)
        if key in closed:
            return None
        last = self.dirs[node]
        g = (self.g[node] + seg.length * (self.p["reverse_penalty"] if seg.direction < 0 else 1.0)
             + (self.p["switch_penalty"] if last and last != seg.direction else 0.0))
        if g >= self.best.get(key, math.inf):
            return None
        h = self.heuristic(space, end)
        if not math.isfinite(h):
            return None
        hit = space.check_motion(path)
        if hit is not None:
            yield from self.reject(space, tree.id, node, path, hit)
            return None
        new = tree.add(path.end, node, path)
        self.g.append(g)
        self.dirs.append(seg.direction)
        self.best[key] = g
        self.nodes += 1
        self.edges += 1
        yield NodeAdded(tree.id, new, path.end, node, path)
        return g + h, new

    def _analytic_due(self, h: float) -> bool:
        self.since_analytic += 1
        if h < _NEAR * self.r or self.since_analytic >= self.p["analytic_every"]:
            self.since_analytic = 0
            return True
        return False

    def _analytic(self, space: PlanningSpace, tree: Tree, node: int, goal: NDArray[np.float64]
                  ) -> Generator[Event, None, list[LocalPath] | None]:
        """The exact path from ``node`` to the goal, if it is free: the whole path then."""
        path = (space.steer(tree.pose(node), goal) if space.exact_steering else
                space.connect(tree.pose(node), goal, self.p["goal_hitch_tolerance"]))
        if path is None or not (space.exact_steering or self.in_goal(space, path.end, goal)):
            return None
        hit = space.check_motion(path)
        if hit is not None:
            yield from self.reject(space, tree.id, node, path, hit)
            return None
        end = goal if space.exact_steering else path.end  # the trailer: its arrival angle
        new = tree.add(end, node, path)
        self.nodes += 1
        self.edges += 1
        yield NodeAdded(tree.id, new, end, node, path)
        return tree.paths_from_root(new)
