"""The cells of a spatial partition, the obstacles each holds, and what a query box visits."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

__all__ = ["Cells", "Visit", "TooManyCells", "MAX_CELLS", "members_of", "polygons_of",
           "default_cell", "scene_box"]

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
               near: Callable[[int], list[int]]) -> tuple[NDArray[np.int64], ...]:
    """Per cell, the obstacles whose polygon meets it; ``near(j)`` lists the cells obstacle ``j``
    might meet (a superset; every pair is then tested exactly, in one vectorised call)."""
    js, cells = [], []
    for j in range(len(polys)):
        idx = near(j)
        js.extend([j] * len(idx))
        cells.extend(idx)
    jj, cc = np.array(js, dtype=np.int64), np.array(cells, dtype=np.int64)
    found: list[list[int]] = [[] for _ in range(boxes.shape[0])]
    if jj.size:
        b = boxes[cc]
        hit = shapely.intersects(polys[jj], shapely.box(b[:, 0], b[:, 1], b[:, 2], b[:, 3]))
        for j, c in zip(jj[hit].tolist(), cc[hit].tolist(), strict=True):
            found[c].append(j)
    return tuple(np.array(sorted(f), dtype=np.int64) for f in found)


def polygons_of(obstacles: list[NDArray[np.float64]]) -> NDArray[np.object_]:
    """Shapely polygons of ``obstacles`` ((k, 2) vertex arrays of any sizes), as an array."""
    if not obstacles:
        return np.zeros(0, dtype=object)
    sizes = [len(o) for o in obstacles]
    owner = np.repeat(np.arange(len(sizes)), sizes)
    rings = shapely.linearrings(np.vstack(obstacles), indices=owner)
    return np.asarray(shapely.polygons(rings), dtype=object)


def default_cell(bounds: NDArray[np.float64] | tuple[float, ...]) -> float:
    """A cell side giving 16 cells along the longer side of ``bounds`` (xmin, ymin, xmax, ymax).

    >>> default_cell((0, 0, 32, 20))
    2.0
    """
    return float(max(bounds[2] - bounds[0], bounds[3] - bounds[1])) / 16


def scene_box(bounds: NDArray[np.float64] | tuple[float, ...],
              obstacles: list[NDArray[np.float64]], cell: float | None = None
              ) -> NDArray[np.float64]:
    """``bounds`` grown to hold every obstacle (a scene's obstacles may reach past its bounds),
    by whole cells of side ``cell`` from the bounds' corners when given, so that the cells inside
    the bounds stay where they were.

    >>> scene_box((0, 0, 4, 4), [np.array([[3.0, 1.0], [5.5, 1.0], [5.5, 2.0]])], 1.0).tolist()
    [0.0, 0.0, 6.0, 4.0]
    """
    b = np.asarray(bounds, dtype=np.float64)
    if not obstacles:
        return b
    pts = np.vstack(obstacles)
    lo, hi = np.minimum(b[:2], pts.min(axis=0)), np.maximum(b[2:], pts.max(axis=0))
    if cell is not None:
        lo = b[:2] - np.ceil((b[:2] - lo) / cell) * cell
        hi = b[2:] + np.ceil((hi - b[2:]) / cell) * cell
    return np.concatenate([lo, hi])
