"""PRM roadmaps kept for re-queries: one per ``/ws/plan`` connection, bounded in nodes, bytes and
idle time, and all of a server's together in bytes (the least recently used goes first).

A connection's roadmap is the :class:`~pathviz.run.Setup` of its last PRM run: the planner with
its roadmap, the planning space (collision checker, random generator) and the run's figures. It
is dropped when the connection closes, when a new ``plan`` comes, when it grows past the node or
byte cap, after ``roadmap_idle_s`` without a query, or to make room for a newer one.
"""

from __future__ import annotations

import asyncio
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from pathviz.planners.prm import PRM
from pathviz.query import roadmap_size
from pathviz.run import Setup
from pathviz.web.settings import Settings

__all__ = ["Kept", "NoRoadmap", "RoadmapKeeper", "RoadmapStore", "roadmap_bytes"]

# Measured with tracemalloc on holonomic and Dubins roadmaps of 500 and 3,000 nodes (k = 10):
# the whole run allocates 150 to 165 bytes per directed edge (dict slot, (cost, checked) tuple,
# float) with node rows and edge dicts included; the counts below, with the pose arrays, stay
# above that (tests/web/test_roadmaps.py checks it).
EDGE_BYTES = 150
NODE_BYTES = 300


def roadmap_bytes(prm: PRM) -> int:
    """An upper estimate of the memory the planner's roadmap holds, bytes."""
    rm = prm.roadmap
    if rm is None:
        return 0
    nodes, edges = roadmap_size(prm)
    arrays = rm.nn.poses.nbytes + (rm.nn_into.poses.nbytes if rm.nn_into is not rm.nn else 0)
    return arrays + NODE_BYTES * nodes + EDGE_BYTES * edges


class NoRoadmap(Exception):
    """There is no roadmap to query; the message says why and what to do."""


@dataclass(slots=True)
class Kept:
    """A kept roadmap: the setup of run ``run`` and what building it cost."""

    run: int
    setup: Setup
    seed: int
    built: dict[str, Any]  # the building run's stats (collision_checks, elapsed_s, ...)
    nbytes: int = 0
    queries: int = 0

    @property
    def prm(self) -> PRM:
        assert isinstance(self.setup.planner, PRM)
        return self.setup.planner

    def describe(self) -> dict[str, Any]:
        nodes, edges = roadmap_size(self.prm)
        return {"built_by": self.run, "nodes": nodes, "edges": edges, "bytes": self.nbytes,
                "built": self.built}


class RoadmapStore:
    """The server's kept roadmaps, least recently used first, at most ``total_bytes`` together."""

    def __init__(self, total_bytes: int) -> None:
        self.total_bytes = total_bytes
        self.owners: OrderedDict[RoadmapKeeper, int] = OrderedDict()

    @classmethod
    def of(cls, state: Any, settings: Settings) -> RoadmapStore:
        """The store of an app (``app.state``), made on first use."""
        store = getattr(state, "roadmaps", None)
        if store is None:
            store = state.roadmaps = cls(settings.roadmap_total_bytes)
        assert isinstance(store, RoadmapStore)
        return store

    @property
    def used(self) -> int:
        return sum(self.owners.values())

    def put(self, owner: RoadmapKeeper, nbytes: int) -> None:
        """Count ``owner``'s roadmap (most recently used now); older ones go while over budget."""
        self.owners.pop(owner, None)
        self.owners[owner] = nbytes
        while self.used > self.total_bytes and len(self.owners) > 1:
            oldest = next(iter(self.owners))
            oldest.drop("the server's memory for kept roadmaps was needed for a newer one")

    def remove(self, owner: RoadmapKeeper) -> None:
        self.owners.pop(owner, None)


class RoadmapKeeper:
    """The roadmap of one connection; ``notify(message)`` tells its client when it goes."""

    def __init__(self, settings: Settings, store: RoadmapStore,
                 notify: Callable[[dict[str, Any]], None]) -> None:
        self.max_nodes = settings.roadmap_max_nodes
        self.max_bytes = settings.roadmap_max_bytes
        self.idle_s = settings.roadmap_idle_s
        self.store, self.notify = store, notify
        self.kept: Kept | None = None
        self.why = "no PRM run on this connection yet"
        self.timer: asyncio.TimerHandle | None = None

    def keep(self, kept: Kept) -> dict[str, Any]:
        """Keep (or, over a cap, refuse) a roadmap; the ``roadmap`` message for the client."""
        self.kept = kept
        return self.refresh()

    def refresh(self) -> dict[str, Any]:
        """Re-check the caps after a run or query on the kept roadmap and restart its idle time."""
        kept = self.kept
        assert kept is not None
        kept.nbytes = roadmap_bytes(kept.prm)
        nodes, _ = roadmap_size(kept.prm)
        if nodes == 0:
            return self._refuse(kept.run, "the run built no roadmap")
        if nodes > self.max_nodes:
            return self._refuse(kept.run, f"the roadmap has {nodes} nodes, more than the "
                                f"{self.max_nodes} the server keeps")
        if kept.nbytes > self.max_bytes:
            return self._refuse(kept.run, f"the roadmap needs about {kept.nbytes} bytes, more "
                                f"than the {self.max_bytes} the server keeps per connection")
        self.store.put(self, kept.nbytes)
        self._arm()
        return self.message(kept.run)

    def take(self) -> Kept:
        """The kept roadmap (its idle time starts again), else :class:`NoRoadmap`."""
        if self.kept is None:
            raise NoRoadmap(f"no roadmap to query ({self.why}): run PRM first")
        self._arm()  # idle from the start of the last query
        self.kept.queries += 1
        return self.kept

    def drop(self, why: str, tell: bool = True) -> None:
        had = self.kept
        self.kept, self.why = None, why
        self.store.remove(self)
        if self.timer is not None:
            self.timer.cancel()
            self.timer = None
        if had is not None and tell:
            self.notify(self.message(had.run))

    def message(self, run: int) -> dict[str, Any]:
        if self.kept is None:
            return {"type": "roadmap", "run": run, "kept": False, "reason": self.why}
        return {"type": "roadmap", "run": run, "kept": True, "expires_s": self.idle_s,
                **self.kept.describe()}

    def _refuse(self, run: int, why: str) -> dict[str, Any]:
        self.drop(why, tell=False)
        return self.message(run)

    def _arm(self) -> None:
        if self.timer is not None:
            self.timer.cancel()
        self.timer = asyncio.get_running_loop().call_later(
            self.idle_s, self.drop, f"not queried for {self.idle_s:g} s")
