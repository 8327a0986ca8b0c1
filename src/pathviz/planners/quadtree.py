"""Approximate cell decomposition: a quadtree of free, full and mixed cells, searched for a path.

Choset et al. 2005, 5.2 (approximate decompositions); LaValle 2006, 6.3.2. The decomposition is
:mod:`pathviz.combinatorial.quadtree_cells` for the disc that holds the robot at every heading
(its circumscribed disc): cells are marked against the obstacles grown by that disc, mixed ones
split until ``depth``. Free cells sharing a side are joined centre to centre, the start and goal
to the centres of their cells, and the graph is searched by A* or Dijkstra.

Events: ``cell`` for every cell in pre-order (a mixed cell, then its four quarters), with its
state and level; ``node`` and ``edge`` (tree 2, the roadmap) for the graph of free cells, the
start and the goal last; the search's ``frontier`` and ``expand`` steps. The method is complete
at its depth: no path means none runs through this tree's free cells, and the reason says
whether a mixed cell borders the free cells the search reached (a deeper tree may open a
passage there) or none does (no deeper tree finds one either).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pathviz.combinatorial.graph_search import Graph
from pathviz.combinatorial.quadtree_cells import MAX_DEPTH, CellState, Quadtree, decompose
from pathviz.events import CellAdded
from pathviz.params import Param
from pathviz.planners.graph_planner import GRAPH_PARAMS, Build, GraphPlanner
from pathviz.problem import Problem
from pathviz.space import PlanningSpace

__all__ = ["QuadtreePlanner"]


class QuadtreePlanner(GraphPlanner):
    name = "quadtree"
    label = "Quadtree decomposition"
    summary = ("Splits the workspace into free, full and mixed cells down to a depth and "
               "searches the graph of free cells (for the robot's circumscribed disc).")
    description = (
        "Approximate cell decomposition: the workspace is split into four, again and again, and "
        "each cell is marked free (the robot's circumscribed disc fits anywhere in it), full "
        "(it fits nowhere) or mixed; mixed cells are split until the depth. Free cells that "
        "share a side are joined through their centres, the start and goal to the centres of "
        "their cells, and A* or Dijkstra searches that graph (search). It is complete at its "
        "depth: if it finds no path, none runs through free cells of this tree, and it says "
        "whether mixed cells border the part the search reached, where a deeper tree may open "
        "a passage. A narrow passage needs cells small enough to fit in it: raise the depth "
        "(each level halves the cells, and multiplies their number by up to four). It plans "
        "for the holonomic robot and the differential drive, which turns on the spot.")
    params = (Param("depth", int, 6, 1, MAX_DEPTH,
                    "Levels of splitting: the smallest cells are 2^-depth of the bounds' sides"),
              *GRAPH_PARAMS)
    proof = ("the quadtree is complete at its depth only: cells left mixed were counted as "
             "blocked")

    def build(self, space: PlanningSpace, problem: Problem, free: Any) -> Build:
        qt = decompose(space.bounds, space.obstacles, float(space.model.rho),
                       self.p["depth"])
        if len(qt.order) > self.p["max_nodes"]:  # cells count as nodes: the stream is bounded
            self.stop = (f"the quadtree has {len(qt.order)} cells at depth {qt.depth}, more than "
                         f"the node budget of {self.p['max_nodes']}")
            return None
        for k, i in enumerate(qt.order):
            box = qt.split[-1 - i] if i < 0 else qt.boxes[i]
            state = CellState.MIXED if i < 0 else CellState(int(qt.state[i]))
            level = qt.split_level[-1 - i] if i < 0 else qt.level[i]
            x0, y0, x1, y1 = (float(v) for v in box)
            yield CellAdded(k, ((x0, y0), (x1, y0), (x1, y1), (x0, y1)), state.name.lower(),
                            int(level))
        graph = Graph()
        is_free = qt.state == CellState.FREE
        vertex = np.full(len(qt.boxes), -1)
        for i in np.flatnonzero(is_free):
            vertex[i] = graph.add_vertex(*qt.centres[i])
        for a, b in qt.adjacent(is_free):
            graph.add_edge(int(vertex[a]), int(vertex[b]))
        ends = []
        for where, pose in (("start", problem.start), ("goal", problem.goal)):
            cell = qt.locate(pose[:2])
            if cell < 0 or not is_free[cell]:
                self.stop, self.proven = _unfree(qt, where, cell), True
                return None
            ends.append(graph.add_vertex(float(pose[0]), float(pose[1])))
            graph.add_edge(ends[-1], int(vertex[cell]))
        self.qt, self.vertex, self.graph = qt, vertex, graph
        return graph, ends[0], ends[1]

    def unreached(self) -> str:
        return _why_none(self.qt, self.vertex, _component(self.graph, len(self.graph) - 2))


def _component(graph: Graph, start: int) -> set[int]:
    """The vertices joined to ``start`` (what an exhausted search settled)."""
    seen, todo = {start}, [start]
    while todo:
        for u, _ in graph.neighbours(todo.pop()):
            if u not in seen:
                seen.add(u)
                todo.append(u)
    return seen


def _unfree(qt: Quadtree, which: str, cell: int) -> str:
    if cell < 0:
        return f"the {which} lies outside the bounds"
    if qt.state[cell] == CellState.FULL:
        return (f"at depth {qt.depth} the {which}'s cell is full: the robot's circumscribed "
                f"disc fits nowhere in it")
    return (f"at depth {qt.depth} the {which}'s cell is mixed: the robot's circumscribed disc "
            f"does not fit everywhere in it, and a deeper tree may free a smaller cell round it")


def _why_none(qt: Quadtree, vertex: np.ndarray, reached: set[int]) -> str:
    """Whether a mixed cell borders the free cells the search reached."""
    mine = np.isin(vertex, np.fromiter(reached, dtype=np.int64)) & (vertex >= 0)
    mixed = qt.state == CellState.MIXED
    pairs = qt.adjacent(mine | mixed)
    border = int(np.count_nonzero(mine[pairs[:, 0]] & mixed[pairs[:, 1]])
                 + np.count_nonzero(mine[pairs[:, 1]] & mixed[pairs[:, 0]]))
    if border:
        return (f"no path at depth {qt.depth}: the start's free cells border {border} mixed "
                f"cells, so a deeper tree may open a passage")
    return (f"no path at depth {qt.depth}, and no mixed cell borders the start's free cells: "
            f"no deeper tree finds one either (none exists for the robot's circumscribed disc)")
