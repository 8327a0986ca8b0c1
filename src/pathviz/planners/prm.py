"""PRM: a probabilistic roadmap of free samples joined to their k nearest neighbours.

Kavraki, Svestka, Latombe and Overmars, "Probabilistic roadmaps for path planning in
high-dimensional configuration spaces", 1996; seed Algorithms 3.1 (roadmap) and 3.2 (query).
For robots whose motions cannot be reversed (Dubins cars) the roadmap is a directed graph: every
edge is a local path checked in its own direction. The roadmap is kept on the planner, so further
queries (:meth:`PRM.query`) reuse it; a query may report its connections of the start and goal
to the roadmap as events (``links``). When a query fails the roadmap grows by another batch of
samples (the seed's "repeat the first phase": ``samples`` at first, later a quarter of the
roadmap), until the budget ends.
"""

from __future__ import annotations

import heapq
from collections.abc import Generator

import numpy as np
from numpy.typing import NDArray

from pathviz.events import EdgeAdded, Event, NodeAdded, TreeId
from pathviz.neighbors import LinearNeighbors
from pathviz.params import Param
from pathviz.planners.base import COMMON_PARAMS, Planner, Solve, rejection
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace
from pathviz.steering.base import LocalPath

__all__ = ["PRM", "Roadmap"]

# out[a][b] = (cost, checked): the edge a -> b, checked in that direction or (False) the exact
# reverse of the checked edge b -> a. Paths are steered again when a solution uses them, so the
# roadmap holds no local paths (a 50,000-node roadmap would otherwise hold millions).
Edges = dict[int, dict[int, tuple[float, bool]]]


class Roadmap:
    """Nodes and directed edges (both directions stored for reversible robots)."""

    def __init__(self, space: PlanningSpace) -> None:
        self.space = space
        cheap = getattr(space.model, "cheap_distance", True)
        self.nn = LinearNeighbors(space.model.dim, lambda q, pts: space.distance(q, pts),
                                  space.lower_bound, cheap, search=space.searcher(into=False))
        # Directed roadmaps also look for the nodes with the shortest paths *into* a pose.
        self.nn_into = self.nn if space.symmetric else LinearNeighbors(
            space.model.dim, lambda q, pts: space.distance_to(pts, q), space.lower_bound, cheap,
            search=space.searcher(into=True))
        self.out: Edges = {}

    def __len__(self) -> int:
        return self.nn.size

    def add(self, pose: NDArray[np.float64]) -> int:
        i = self.nn.add(pose)
        if self.nn_into is not self.nn:
            self.nn_into.add(pose)
        self.out[i] = {}
        return i

    def link(self, a: int, b: int, path: LocalPath) -> None:
        self.out[a][b] = (path.cost, True)
        if self.space.symmetric and a not in self.out[b]:
            # A reversible robot can drive the same motion backwards at the same cost.
            self.out[b][a] = (path.cost, False)


class PRM(Planner):
    name = "prm"
    label = "PRM"
    exact_only = True
    summary = "Roadmap of random free poses, each joined to its k nearest; A* from start to goal."
    multi_query = True
    params = (Param("samples", int, 25, 2, 100_000,
                    "Free poses added before the first query attempt (later: a quarter of the "
                    "roadmap, at least this many)"),
              Param("neighbors", int, 10, 1, 100,
                    "Nearest nodes each node tries to connect to (k)"),
              Param("max_edge", float, 1000.0, 0.05, 10_000.0,
                    "Longest local path tried as a roadmap edge (a cost)", "m"),
              *COMMON_PARAMS)

    def __init__(self, values=None) -> None:  # type: ignore[no-untyped-def]
        super().__init__(values)
        self.roadmap: Roadmap | None = None
        self._memo: dict[tuple[bytes, bool], dict[int, LocalPath | None]] = {}

    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        self.roadmap = Roadmap(space)
        return (yield from self.query(space, problem, term))

    def query(self, space: PlanningSpace, problem: Problem, term: Termination,
              links: bool = False) -> Solve:
        """Search the roadmap (growing it while the budget lasts) for a path start -> goal.

        With ``links`` every local path tried between the start or goal and a roadmap node is
        an event: ``EdgeAdded`` / ``EdgeRejected`` of tree START (``a`` = -1, the start; ``b``
        the node) or GOAL (``a`` the node, ``b`` = -1, the goal).
        """
        if self.roadmap is None:
            self.roadmap = Roadmap(space)
        self._memo.clear()  # remembered links of earlier queries are of no further use
        while True:
            if len(self.roadmap):
                found = yield from self._search(space, problem, term, links)
                if found is not None:
                    return found
            if self.stop_reason(term) is not None:
                return None
            yield from self._grow(space, term)

    # -- phase one: roadmap ------------------------------------------------------------------
    def _grow(self, space: PlanningSpace, term: Termination,
              informed: tuple[NDArray, NDArray, float] | None = None, found: bool = False
              ) -> Generator[Event, None, None]:
        """Add a batch of free samples (drawn as ``PlanningSpace.sample_free`` draws them with
        ``informed``) and try their edges; with a path ``found``, stop when the rest of the time
        is for shortening it (:meth:`Planner.time_to_shorten`)."""

        def halt() -> bool:
            return self.stop_reason(term) is not None or (found and self.time_to_shorten(term))

        rm = self.roadmap
        assert rm is not None
        first = len(rm)
        # Small batches first, so easy queries end early; then a quarter of the roadmap at a time,
        # so the queries' cost stays proportional to the roadmap's growth.
        for pose in space.sample_free(max(self.p["samples"], first // 4), informed=informed):
            if halt():
                return
            self.iterations += 1
            yield from self.drawn(pose, True)
            i = rm.add(pose)
            self.nodes += 1
            yield NodeAdded(TreeId.ROADMAP, i, pose)
        for i in range(first, len(rm)):
            q = rm.nn.poses[i]
            pairs = [(i, j) for j in self._near(rm.nn, q, i)]
            if not space.symmetric:
                pairs += [(j, i) for j in self._near(rm.nn_into, q, i)]
            for a, b in pairs:
                if halt():
                    return
                if b not in rm.out[a]:
                    yield from self._try_edge(space, rm, a, b)

    def _near(self, nn: LinearNeighbors, q: NDArray[np.float64], exclude: int) -> list[int]:
        k = self.neighbours()
        idx, dist = nn.k_nearest(q, k + 1)
        return [int(j) for j, d in zip(idx, dist, strict=True)
                if j != exclude and d <= self.p["max_edge"]][:k]

    def neighbours(self) -> int:
        """How many nearest nodes a node tries to join (PRM: the ``neighbors`` parameter)."""
        return int(self.p["neighbors"])

    def _try_edge(self, space: PlanningSpace, rm: Roadmap, a: int, b: int
                  ) -> Generator[Event, None, bool]:
        got = space.steer_checked(rm.nn.poses[a], rm.nn.poses[b])
        if got is None:
            return False
        path, hit = got
        if hit is not None:
            yield from self.reject(space, TreeId.ROADMAP, a, path, hit, b)
            return False
        rm.link(a, b, path)
        self.edges += 1
        yield EdgeAdded(TreeId.ROADMAP, a, b, path)
        return True

    # -- phase two: query --------------------------------------------------------------------
    def _search(self, space: PlanningSpace, problem: Problem, term: Termination,
                links: bool = False) -> Solve:
        rm = self.roadmap
        assert rm is not None
        k = self.neighbours()
        near_start = [int(v) for v in rm.nn.k_nearest(problem.start, k)[0]]
        near_goal = [int(v) for v in rm.nn_into.k_nearest(problem.goal, k)[0]]
        starts = yield from self._links(space, problem.start, near_start, True, links)
        if not starts:
            return None
        goals = yield from self._links(space, problem.goal, near_goal, False, links)
        if not goals:
            return None
        ids = self._astar(space, rm, starts, goals, problem.goal)
        if ids is None:
            return None
        paths = [starts[ids[0]]]
        for a, b in zip(ids, ids[1:], strict=False):
            paths.append(self._edge(space, rm, a, b))
        paths.append(goals[ids[-1]])
        return paths

    def _links(self, space: PlanningSpace, q: NDArray[np.float64], nodes: list[int],
               outgoing: bool, report: bool) -> Generator[Event, None, dict[int, LocalPath]]:
        """Free local paths between a query pose and roadmap nodes (from q, or into q).

        Results are remembered, so a query repeated after the roadmap grew only steers to the
        nodes it has not tried yet; with ``report`` each new try is an event.
        """
        rm = self.roadmap
        assert rm is not None
        memo = self._memo.setdefault((q.tobytes(), outgoing), {})
        tree = TreeId.START if outgoing else TreeId.GOAL
        for j in nodes:
            if j in memo:
                continue
            a, b = (q, rm.nn.poses[j]) if outgoing else (rm.nn.poses[j], q)
            ends = (-1, j) if outgoing else (j, -1)
            got = space.steer_checked(a, b)
            path, hit = (None, None) if got is None else got
            memo[j] = path if path is not None and hit is None else None
            if report and path is not None:
                yield (EdgeAdded(tree, *ends, path) if hit is None
                       else rejection(space, tree, ends[0], path, hit, ends[1]))
        return {j: p for j, p in memo.items() if p is not None}

    @staticmethod
    def _edge(space: PlanningSpace, rm: Roadmap, a: int, b: int) -> LocalPath:
        """The checked local path of edge a -> b (steering is deterministic)."""
        _, checked = rm.out[a][b]
        if checked:
            path = space.steer(rm.nn.poses[a], rm.nn.poses[b])
            assert path is not None
            return path
        back = space.steer(rm.nn.poses[b], rm.nn.poses[a])
        assert back is not None
        return back.reversed()

    @staticmethod
    def _astar(space: PlanningSpace, rm: Roadmap, starts: dict[int, LocalPath],
               goals: dict[int, LocalPath], goal: NDArray[np.float64]) -> list[int] | None:
        h = space.lower_bound(goal, rm.nn.active)
        g: dict[int, float] = {}
        parent: dict[int, int] = {}
        heap: list[tuple[float, float, int]] = []
        for j, p in starts.items():
            g[j] = p.cost
            parent[j] = -1
            heapq.heappush(heap, (p.cost + h[j], p.cost, j))
        best, best_node = np.inf, -1
        done: set[int] = set()
        while heap:
            f, gc, u = heapq.heappop(heap)
            if f >= best:
                break
            if u in done:
                continue
            done.add(u)
            if u in goals and gc + goals[u].cost < best:
                best, best_node = gc + goals[u].cost, u
            for v, (cost, _) in rm.out[u].items():
                ng = gc + cost
                if ng < g.get(v, np.inf):
                    g[v] = ng
                    parent[v] = u
                    heapq.heappush(heap, (ng + h[v], ng, v))
        if best_node < 0:
            return None
        ids = [best_node]
        while parent[ids[-1]] >= 0:
            ids.append(parent[ids[-1]])
        return ids[::-1]
