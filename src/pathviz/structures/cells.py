"""The cells of a spatial partition, the obstacles each holds, and what a query box visits."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

__all__ = ["Cells", "Visit", "TooManyCells", "MAX_CELLS", "members_of", "polygons_of"]

MAX_CELLS = 40_000
"""Most cells one partition may have (a request asking for more is refused)."""


class TooManyCells(ValueError):
    """The partition asked for would have more than :data:`MAX_CELLS` cells."""


@dataclass(frozen=True, slots=True)
class Visit:
    """What a query box meets: the ``boxes`` (V, 4) of the cells visited and their ``levels``,
    and the ``candidates`` (obstacles held by those cells, sorted: they reach the narrow
    phase)."""

    boxes: NDArray[np.float64]
    levels: NDArray[np.int64]
    candidates: NDArray[np.int64]


@dataclass(frozen=True, slots=True)
class Cells:
    """A partition's cells.

    ``boxes`` (C, 4) xmin, ymin, xmax, ymax in metres; ``level`` (C,) the grid level or tree
    depth; ``leaf`` (C,) whether the cell holds obstacles itself (a quadtree's inner nodes do
    not); ``members`` the sorted obstacle indices of each cell; ``query`` maps a box to a
    :class:`Visit`; ``sides`` the cell side of each grid level (empty for a quadtree). A cell
    holds every obstacle whose polygon meets the closed cell (touching counts); a box visits
    every leaf cell it meets. A hierarchical grid keeps only its occupied cells.
    """

    kind: str
    boxes: NDArray[np.float64]
    level: NDArray[np.int64]
    leaf: NDArray[np.bool_]
    members: tuple[NDArray[np.int64], ...]
    query: Callable[[NDArray[np.float64]], Visit]
    sides: tuple[float, ...] = ()

    def __len__(self) -> int:
        return int(self.boxes.shape[0])


def members_of(polys: NDArray[np.object_], boxes: NDArray[np.float64],
               near: Callable[[int], NDArray[np.int64]]) -> tuple[NDArray[np.int64], ...]:
    """Per cell, the obstacles whose polygon meets it; ``near(j)`` lists the cells obstacle ``j``
    might meet (a superset; each is then tested exactly)."""
    found: list[list[int]] = [[] for _ in range(boxes.shape[0])]
    for j, poly in enumerate(polys):
        idx = near(j)
        if idx.size == 0:
            continue
        cand = shapely.box(boxes[idx, 0], boxes[idx, 1], boxes[idx, 2], boxes[idx, 3])
        for i in idx[shapely.intersects(poly, cand)]:
            found[int(i)].append(j)
    return tuple(np.array(f, dtype=np.int64) for f in found)


def polygons_of(obstacles: list[NDArray[np.float64]]) -> NDArray[np.object_]:
    """Shapely polygons of ``obstacles`` ((k, 2) vertex arrays of any sizes), as an array."""
    out = np.empty(len(obstacles), dtype=object)
    out[:] = [shapely.Polygon(o) for o in obstacles]
    return out
