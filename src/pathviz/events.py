"""Typed events that planners yield while they run; the web layer streams them as they happen.

Events hold numpy arrays and :class:`LocalPath` objects as the planner made them; turning them into
JSON happens only in :meth:`to_dict`, so a run that nobody watches pays for little more than the
allocation of each event.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum, StrEnum
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from pathviz.steering.base import LocalPath

__all__ = [
    "Status",
    "TreeId",
    "Stats",
    "Event",
    "SampleDrawn",
    "NodeAdded",
    "EdgeAdded",
    "EdgeRejected",
    "NodeExpanded",
    "CellAdded",
    "FrontierPushed",
    "TreesConnected",
    "Rewired",
    "CostImproved",
    "SolutionFound",
    "Finished",
    "EVENT_TYPES",
]


class Status(StrEnum):
    SOLVED = "solved"
    NO_PATH = "no_path"
    STOPPED = "stopped"


class TreeId(IntEnum):
    START = 0
    GOAL = 1
    ROADMAP = 2


def _pose(p: NDArray[np.float64]) -> list[float]:
    return p.tolist()  # type: ignore[no-any-return]


@dataclass(frozen=True, slots=True)
class Stats:
    iterations: int = 0
    nodes: int = 0
    edges: int = 0
    collision_checks: int = 0
    elapsed_s: float = 0.0
    path_length: float | None = None
    path_cost: float | None = None

    def to_dict(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in self.__slots__}  # type: ignore[attr-defined]


class Event:
    """Base of all events; ``type`` is the wire name."""

    type: ClassVar[str] = "event"
    __slots__ = ()

    def to_dict(self) -> dict[str, Any]:
        raise NotImplementedError


@dataclass(frozen=True, slots=True)
class SampleDrawn(Event):
    """A random configuration was drawn; ``free`` says if it is collision free (None: unchecked)."""

    type: ClassVar[str] = "sample"
    iteration: int
    pose: NDArray[np.float64]
    free: bool | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "iteration": self.iteration, "pose": _pose(self.pose),
                "free": self.free}


@dataclass(frozen=True, slots=True)
class NodeAdded(Event):
    """A node joined a tree (with its parent and the local path from it) or the roadmap."""

    type: ClassVar[str] = "node"
    tree: TreeId
    id: int
    pose: NDArray[np.float64]
    parent: int | None = None
    path: LocalPath | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "tree": int(self.tree), "id": self.id, "pose": _pose(self.pose),
                "parent": self.parent, "path": self.path.to_dict() if self.path else None}


@dataclass(frozen=True, slots=True)
class EdgeAdded(Event):
    """A roadmap edge between two existing nodes (PRM)."""

    type: ClassVar[str] = "edge"
    tree: TreeId
    a: int
    b: int
    path: LocalPath

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "tree": int(self.tree), "a": self.a, "b": self.b,
                "path": self.path.to_dict()}


@dataclass(frozen=True, slots=True)
class EdgeRejected(Event):
    """A local path from node ``a`` collided at ``where`` with ``obstacle`` (-1: the bounds)."""

    type: ClassVar[str] = "rejected"
    tree: TreeId
    a: int
    path: LocalPath
    where: NDArray[np.float64]
    obstacle: int
    b: int | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "tree": int(self.tree), "a": self.a, "b": self.b,
                "path": self.path.to_dict(), "where": _pose(self.where), "obstacle": self.obstacle}


@dataclass(frozen=True, slots=True)
class NodeExpanded(Event):
    """EST chose this node to expand (its selection weight falls with the local density)."""

    type: ClassVar[str] = "expand"
    tree: TreeId
    id: int
    weight: float

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "tree": int(self.tree), "id": self.id, "weight": self.weight}


@dataclass(frozen=True, slots=True)
class CellAdded(Event):
    """A cell of a decomposition of the workspace: its outline (metres, counter-clockwise), and
    whether it is ``free``, ``full`` (inside the grown obstacles) or ``mixed``; ``depth`` is its
    level in a hierarchy of cells (None for a decomposition without one)."""

    type: ClassVar[str] = "cell"
    id: int
    polygon: tuple[tuple[float, float], ...]
    state: str = "free"
    depth: int | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "id": self.id, "polygon": [list(p) for p in self.polygon],
                "state": self.state, "depth": self.depth}


@dataclass(frozen=True, slots=True)
class FrontierPushed(Event):
    """A graph search put roadmap vertex ``id`` on its frontier, or lowered its cost there: cost
    ``g`` from the start through ``parent`` (None for the start), and ``f`` = g + the heuristic
    (f = g for Dijkstra)."""

    type: ClassVar[str] = "frontier"
    id: int
    g: float
    f: float
    parent: int | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "id": self.id, "g": self.g, "f": self.f, "parent": self.parent}


@dataclass(frozen=True, slots=True)
class TreesConnected(Event):
    """The start tree's node ``a`` and the goal tree's node ``b`` were joined by ``path``."""

    type: ClassVar[str] = "connected"
    a: int
    b: int
    path: LocalPath

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "a": self.a, "b": self.b, "path": self.path.to_dict()}


@dataclass(frozen=True, slots=True)
class Rewired(Event):
    """An optimizing planner gave node ``id`` the cheaper parent ``parent``, reached by ``path``;
    the node's old edge is gone and every node below it is ``saved`` cheaper (RRT*)."""

    type: ClassVar[str] = "rewire"
    tree: TreeId
    id: int
    parent: int
    path: LocalPath
    saved: float

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "tree": int(self.tree), "id": self.id, "parent": self.parent,
                "path": self.path.to_dict(), "saved": self.saved}


@dataclass(frozen=True, slots=True)
class CostImproved(Event):
    """An anytime planner's best path so far got cheaper: its ``cost`` and ``length`` now, at
    ``iteration`` and ``elapsed_s`` of computing (for a cost-against-time plot; the first
    solution is the first of these). ``elapsed_s`` is the one field that differs between runs."""

    type: ClassVar[str] = "improved"
    iteration: int
    cost: float
    length: float
    nodes: int
    elapsed_s: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "iteration": self.iteration, "cost": self.cost,
                "length": self.length, "nodes": self.nodes, "elapsed_s": self.elapsed_s}


@dataclass(frozen=True, slots=True)
class SolutionFound(Event):
    """The solution: local paths from start to goal, and poses sampled along them."""

    type: ClassVar[str] = "solution"
    paths: tuple[LocalPath, ...]
    poses: NDArray[np.float64]
    length: float
    cost: float
    raw_length: float
    # robots with a goal region (the trailer): how far the path's end is from the goal
    # (position m, heading rad, hitch angle rad)
    goal_error: tuple[float, ...] | None = None

    def to_dict(self) -> dict[str, Any]:
        out = {"type": self.type, "length": self.length, "cost": self.cost,
               "raw_length": self.raw_length, "segments": [p.to_dict() for p in self.paths],
               "poses": self.poses.tolist()}
        if self.goal_error is not None:
            out["end"] = self.poses[-1].tolist()
            out["goal_error"] = dict(zip(("position", "heading", "hitch"), self.goal_error,
                                         strict=False))
        return out


@dataclass(frozen=True, slots=True)
class Finished(Event):
    """The run ended: solved, no path within the budget, or stopped by the caller."""

    type: ClassVar[str] = "finished"
    status: Status
    stats: Stats = field(default_factory=Stats)
    reason: str = ""

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "status": self.status.value, "reason": self.reason,
                "stats": self.stats.to_dict()}


EVENT_TYPES: tuple[type[Event], ...] = (SampleDrawn, NodeAdded, EdgeAdded, EdgeRejected,
                                        NodeExpanded, CellAdded, FrontierPushed, TreesConnected,
                                        Rewired, CostImproved, SolutionFound, Finished)
