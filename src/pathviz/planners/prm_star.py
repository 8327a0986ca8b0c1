"""PRM*: a roadmap whose nodes join their k(n) nearest neighbours, k growing with log n, and which
keeps growing after the first path, each cheaper path reported.

Karaman and Frazzoli, "Sampling-based algorithms for optimal motion planning", IJRR 2011 (k-nearest
PRM*, Algorithm 5): with k(n) = ``rewire_factor`` * e (1 + 1/d) log n (d the dimension of the
configuration space, ``rewire_factor`` >= 1) the shortest path in the roadmap converges to the
optimum as the roadmap grows, where PRM's fixed k gives no such guarantee. The roadmap is built
and searched as PRM's (:mod:`pathviz.planners.prm`), directed for cars that cannot reverse, and
kept for further queries. After the first path the roadmap grows for ``improve_iterations`` more
samples (or until the budget ends, less the part of a time limit kept to shortcut the path),
searched again after each batch; with ``informed`` those
samples come from where a cheaper path could pass (:meth:`PlanningSpace.sample_informed`).
"""

from __future__ import annotations

import math

from pathviz.events import CostImproved
from pathviz.params import Param
from pathviz.planners.base import Solve
from pathviz.planners.prm import PRM, Roadmap
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace
from pathviz.steering.base import LocalPath

__all__ = ["PRMStar"]

_EPS = 1e-9


class PRMStar(PRM):
    name = "prm-star"
    label = "PRM*"
    summary = ("PRM whose nodes join their k(n) ~ log n nearest, growing after the first path: "
               "the path keeps getting shorter (asymptotically optimal).")
    description = (
        "PRM* builds a roadmap as PRM does (random free poses, each joined by free local paths "
        "to its nearest nodes, searched with A*), but the number of neighbours grows with the "
        "roadmap: k(n) = rewire_factor * e(1 + 1/d) * log n for n nodes in a d-dimensional "
        "configuration space. PRM's fixed k can miss the best path however many samples are "
        "added; with k(n) growing like log n the shortest path in the roadmap converges to the "
        "optimum (Karaman and Frazzoli 2011). After the first path the roadmap keeps growing for "
        "improve_iterations more samples, searched again after each batch, and every cheaper "
        "path is reported ('improved'). For cars that cannot reverse the roadmap is directed. "
        "Use it when many queries share one scene or when the best path matters; the roadmap is "
        "kept for further queries. Parameters: samples (poses added before the first search), "
        "rewire_factor (more neighbours: more edges and checks, better paths), "
        "improve_iterations (how long the roadmap keeps growing after the first path; 0 stops "
        "there), informed (after the first path of cost c, new samples come only from the "
        "ellipse of positions whose straight-line distances to the start and the goal add up to "
        "less than c, where a cheaper path could pass; the roadmap then serves other queries "
        "less evenly), max_edge (the longest local path tried as an edge).")
    params = (PRM.params[0],
              Param("rewire_factor", float, 1.1, 1.0, 10.0,
                    "Neighbours joined: this times e(1 + 1/d) log n (1 is the theory's bound)"),
              Param("improve_iterations", int, 300, 0, 2_000_000,
                    "After the first path, add this many more samples to improve it "
                    "(0: stop at the first path)"),
              Param("informed", bool, True, None, None,
                    "After the first path, add samples only where a cheaper path could pass "
                    "(the ellipse about the start and goal)"),
              *PRM.params[2:])

    def neighbours(self) -> int:
        n = len(self.roadmap) if self.roadmap is not None else 1
        d = self.roadmap.space.model.dim if self.roadmap is not None else 3
        return max(1, math.ceil(self.p["rewire_factor"] * math.e * (1 + 1 / d)
                                * math.log(max(n, 2))))

    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        self.roadmap = rm = Roadmap(space)
        best: list[LocalPath] | None = None
        best_cost, first = math.inf, None
        while True:
            if len(rm):
                found = yield from self._search(space, problem, term)
                cost = math.inf if found is None else sum(p.cost for p in found)
                if found is not None and cost < best_cost - _EPS:
                    best, best_cost = found, cost
                    first = self.iterations if first is None else first
                    yield CostImproved(self.iterations, cost, sum(p.length for p in found),
                                       self.nodes, term.elapsed())
            if first is not None and self.iterations - first >= self.p["improve_iterations"]:
                self.stop = f"improved for {self.p['improve_iterations']} samples"
                return best
            if self.stop_reason(term) is not None or (best is not None
                                                      and self.time_to_shorten(term)):
                return best
            informed = ((problem.start, problem.goal, best_cost)
                        if self.p["informed"] and best is not None else None)
            yield from self._grow(space, term, informed, best is not None)
            if best is not None and self.time_to_shorten(term):
                return best  # the batch stopped for the shortcut: no search eats its time
