"""Dijkstra and A* over a small weighted graph in the plane, one search step at a time.

The API, for the planners and decompositions built on it:

- :class:`Graph`: vertices with positions (metres) and undirected weighted edges.
  ``g.add_vertex(x, y) -> id``; ``g.add_edge(a, b, weight=None)`` (default weight: the Euclidean
  distance between the two positions; a weight below it is refused, see below);
  ``g.neighbours(v)``, ``g.edges()`` (each edge once, ``a < b``), ``g.position(v)``, ``len(g)``.
- :func:`search` ``(graph, start, goal, method="astar" | "dijkstra")`` is a generator: it yields
  the steps of the search, in order, and returns a :class:`SearchResult` (the vertex path from
  start to goal and its cost, or ``path=None`` when the goal is not reachable in the graph).
  Drive it with ``result = yield from search(...)``, or call :func:`shortest_path` for the result.
- The steps: :class:`Push` (a vertex enters the frontier, or gets a lower ``g`` there; with its
  parent, ``g`` and ``f = g + h``), :class:`Settle` (the vertex with the lowest ``f`` leaves the
  frontier and joins the closed set: its ``g`` is final), :class:`Relax` (an edge out of the vertex
  just settled was looked at; ``improved`` says whether it lowered the other end's ``g``, in which
  case a :class:`Push` follows).

The heuristic of A* is ``h(v) = |position(v) - position(goal)|``, the straight-line distance.
Every edge weight is the length of some curve between its ends, so at least the straight
distance between them (:meth:`Graph.add_edge` enforces it): then ``h`` never exceeds the cost of
any path to the goal (it is *admissible*) and ``h(u) <= w(u, v) + h(v)`` on every edge (it is
*consistent*), so A* settles each vertex once, with its final cost, and returns a shortest path,
the same cost as Dijkstra (``h = 0``). Ties on ``f`` go to the vertex pushed first, so a search
is deterministic.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Generator, Iterator
from dataclasses import dataclass
from typing import Literal

__all__ = ["Graph", "Push", "Settle", "Relax", "Step", "SearchResult", "search",
           "shortest_path", "METHODS"]

METHODS = ("astar", "dijkstra")
Method = Literal["astar", "dijkstra"]
_SLACK = 1e-9  # relative: a weight may fall this far below the straight distance (rounding)


class Graph:
    """Vertices at positions in the plane, joined by undirected edges of given weight."""

    def __init__(self) -> None:
        self.xy: list[tuple[float, float]] = []
        self.adj: list[dict[int, float]] = []

    def __len__(self) -> int:
        return len(self.xy)

    def add_vertex(self, x: float, y: float) -> int:
        self.xy.append((float(x), float(y)))
        self.adj.append({})
        return len(self.xy) - 1

    def position(self, v: int) -> tuple[float, float]:
        return self.xy[v]

    def distance(self, a: int, b: int) -> float:
        (ax, ay), (bx, by) = self.xy[a], self.xy[b]
        return math.hypot(bx - ax, by - ay)

    def add_edge(self, a: int, b: int, weight: float | None = None) -> float:
        """Join ``a`` and ``b`` (a second edge between them keeps the lower weight); the weight.

        Raises ValueError for a loop, an unknown vertex or a weight below the straight distance.
        """
        if a == b or not (0 <= a < len(self.xy) and 0 <= b < len(self.xy)):
            raise ValueError(f"edge ({a}, {b}): not two distinct vertices of the graph")
        d = self.distance(a, b)
        w = d if weight is None else float(weight)
        if not w >= d * (1 - _SLACK):
            raise ValueError(f"edge ({a}, {b}): weight {w} is below the straight distance {d}")
        w = min(w, self.adj[a].get(b, math.inf))
        self.adj[a][b] = self.adj[b][a] = w
        return w

    def neighbours(self, v: int) -> Iterator[tuple[int, float]]:
        """``(u, weight)`` for each edge at ``v``, in the order the edges were added."""
        return iter(self.adj[v].items())

    def edges(self) -> Iterator[tuple[int, int, float]]:
        """Every edge once, as ``(a, b, weight)`` with ``a < b``."""
        for a, nbrs in enumerate(self.adj):
            for b, w in nbrs.items():
                if a < b:
                    yield a, b, w


@dataclass(frozen=True, slots=True)
class Push:
    vertex: int
    parent: int | None
    g: float
    f: float


@dataclass(frozen=True, slots=True)
class Settle:
    vertex: int
    g: float
    f: float


@dataclass(frozen=True, slots=True)
class Relax:
    a: int
    b: int
    g: float  # the cost to b through a
    improved: bool


Step = Push | Settle | Relax


@dataclass(frozen=True, slots=True)
class SearchResult:
    path: list[int] | None  # vertex ids from start to goal; None: the goal is not reachable
    cost: float  # inf without a path
    settled: int  # vertices closed
    reached: int  # vertices ever put in the frontier


def search(graph: Graph, start: int, goal: int, method: Method = "astar"
           ) -> Generator[Step, None, SearchResult]:
    """Search ``graph`` from ``start`` to ``goal`` with A* or Dijkstra, yielding each step."""
    if method not in METHODS:
        raise ValueError(f"search method {method!r}: expected one of {', '.join(METHODS)}")
    if not (0 <= start < len(graph) and 0 <= goal < len(graph)):
        raise ValueError(f"start {start} or goal {goal} is not a vertex of the graph")
    gx, gy = graph.position(goal)

    def h(v: int) -> float:
        if method == "dijkstra":
            return 0.0
        x, y = graph.position(v)
        return math.hypot(gx - x, gy - y)

    g: dict[int, float] = {start: 0.0}
    parent: dict[int, int | None] = {start: None}
    closed: set[int] = set()
    seq = 0
    heap: list[tuple[float, int, int]] = [(h(start), seq, start)]
    yield Push(start, None, 0.0, h(start))
    while heap:
        f, _, u = heapq.heappop(heap)
        if u in closed:
            continue  # an entry left behind when u got a lower g
        closed.add(u)
        yield Settle(u, g[u], f)
        if u == goal:
            return SearchResult(_backtrace(parent, goal), g[u], len(closed), len(g))
        for v, w in graph.neighbours(u):
            if v in closed:
                continue
            cand = g[u] + w
            better = cand < g.get(v, math.inf)
            yield Relax(u, v, cand, better)
            if better:
                g[v], parent[v] = cand, u
                seq += 1
                heapq.heappush(heap, (cand + h(v), seq, v))
                yield Push(v, u, cand, cand + h(v))
    return SearchResult(None, math.inf, len(closed), len(g))


def _backtrace(parent: dict[int, int | None], goal: int) -> list[int]:
    path = [goal]
    while (p := parent[path[-1]]) is not None:
        path.append(p)
    return path[::-1]


def shortest_path(graph: Graph, start: int, goal: int, method: Method = "astar"
                  ) -> SearchResult:
    """The result of :func:`search`, its steps discarded.

    >>> g = Graph()
    >>> a, b, c = g.add_vertex(0, 0), g.add_vertex(3, 4), g.add_vertex(6, 0)
    >>> _ = g.add_edge(a, b), g.add_edge(b, c), g.add_edge(a, c, 20.0)
    >>> r = shortest_path(g, a, c)
    >>> r.path, r.cost
    ([0, 1, 2], 10.0)
    """
    steps = search(graph, start, goal, method)
    while True:
        try:
            next(steps)
        except StopIteration as done:
            result: SearchResult = done.value
            return result
