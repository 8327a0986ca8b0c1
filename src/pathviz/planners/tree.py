"""A search tree: poses, parents and the local paths reaching each node (all tree planners)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from pathviz.events import TreeId
from pathviz.neighbors import LinearNeighbors
from pathviz.space import PlanningSpace
from pathviz.steering.base import LocalPath

__all__ = ["Tree", "join"]


class Tree:
    """Nodes of one tree. START tree edges run parent -> child; GOAL tree edges child -> parent.

    ``nearest(q)`` measures in the direction the tree grows: from a node to ``q`` for START trees,
    from ``q`` to a node for GOAL trees (the two differ for Dubins cars).
    """

    def __init__(self, space: PlanningSpace, root: NDArray[np.float64], tree_id: TreeId) -> None:
        self.id = tree_id
        forward = tree_id is not TreeId.GOAL
        metric = ((lambda q, pts: space.distance_to(pts, q)) if forward
                  else (lambda q, pts: space.distance(q, pts)))
        cheap = getattr(space.model, "cheap_distance", True)
        self.nn = LinearNeighbors(root.shape[0], metric, space.lower_bound, cheap,
                                  search=space.searcher(into=forward))
        self.parents: list[int] = []
        self.paths: list[LocalPath | None] = []
        self.add(root, -1, None)

    @property
    def forward(self) -> bool:
        return self.id is not TreeId.GOAL

    def __len__(self) -> int:
        return self.nn.size

    def pose(self, i: int) -> NDArray[np.float64]:
        return self.nn.poses[i]

    def add(self, pose: NDArray[np.float64], parent: int, path: LocalPath | None) -> int:
        self.parents.append(parent)
        self.paths.append(path)
        return self.nn.add(pose)

    def nearest(self, q: NDArray[np.float64]) -> tuple[int, float]:
        return self.nn.nearest(q)

    def backtrace(self, i: int) -> list[int]:
        """Node ids from the root to ``i``."""
        ids = [i]
        while self.parents[ids[-1]] >= 0:
            ids.append(self.parents[ids[-1]])
        return ids[::-1]

    def paths_from_root(self, i: int) -> list[LocalPath]:
        """Local paths from the root to node ``i`` (START tree), in driving order."""
        return [p for p in (self.paths[j] for j in self.backtrace(i)[1:]) if p is not None]

    def paths_to_root(self, i: int) -> list[LocalPath]:
        """Local paths from node ``i`` to the root (GOAL tree), in driving order."""
        return [p for p in (self.paths[j] for j in self.backtrace(i)[::-1][:-1]) if p is not None]


def join(start: Tree, si: int, goal: Tree, gi: int, bridge: LocalPath) -> list[LocalPath]:
    """The whole path: start root -> node ``si``, the ``bridge``, node ``gi`` -> goal root."""
    return start.paths_from_root(si) + [bridge] + goal.paths_to_root(gi)
