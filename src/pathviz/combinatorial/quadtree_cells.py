"""Approximate cell decomposition: a quadtree over the bounds, cells free, full or mixed.

The robot is taken as the disc of radius ``radius`` about its reference point (pathviz passes the
footprint's circumscribed radius, so a free cell is free for every heading of any footprint).
The quadtree splits the bounds rectangle into four equal rectangles, again and again, and marks
each cell against the configuration-space obstacles, the obstacles grown by the disc and the
band of width ``radius`` inside the bounds' edges:

- free: every point of the cell is farther than ``radius`` from every obstacle (no obstacle
  within ``radius`` of the cell: shapely's exact polygon distance, through an STRtree) and at
  least ``radius`` inside the bounds;
- full: the cell lies inside the obstacles grown by an inscribed polygon of the disc (shapely's
  buffer, whose vertices lie on the circle), or wholly in the edge band: no point is free;
- mixed: neither; split again until ``depth``, where a mixed cell stays a leaf and is blocked.

Free cells sharing a boundary segment of positive length are joined through their centres: the
segment between the centres of two adjacent cells of a quadtree crosses their shared side (the
smaller side lies within the larger, so the crossing is at most half the smaller side from its
middle), so it lies in the two cells and is free. The search is complete at its depth: when no
path joins the start's free cell to the goal's, none exists through free cells of this tree,
and a deeper tree can open one only if a mixed cell borders the start's part (Choset et al.
2005, 5.2; LaValle 2006, 6.3.2, approximate decompositions).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np
import shapely
from numpy.typing import NDArray

__all__ = ["CellState", "Quadtree", "decompose", "MAX_DEPTH"]

MAX_DEPTH = 10


class CellState(IntEnum):
    FREE = 0
    FULL = 1
    MIXED = 2


@dataclass(frozen=True, slots=True)
class Quadtree:
    """The leaves of a quadtree: ``boxes`` (N, 4) xmin, ymin, xmax, ymax in metres, ``state``
    (N,) :class:`CellState` values and ``level`` (N,) the depth of each leaf (0: the bounds);
    ``split`` (M, 4) and ``split_level`` (M,) the mixed cells that were split."""

    boxes: NDArray[np.float64]
    state: NDArray[np.int8]
    level: NDArray[np.int64]
    depth: int
    split: NDArray[np.float64]
    split_level: NDArray[np.int64]
    order: NDArray[np.int64]  # every cell, split ones (as -1 - index) and leaves, in pre-order

    @property
    def centres(self) -> NDArray[np.float64]:
        return (self.boxes[:, :2] + self.boxes[:, 2:]) / 2

    def count(self, state: CellState) -> int:
        return int(np.count_nonzero(self.state == state))

    def locate(self, point: NDArray[np.float64]) -> int:
        """The leaf holding ``point``, or -1; on a side shared by leaves, a free one if any."""
        b = self.boxes
        inside = ((b[:, 0] <= point[0]) & (point[0] <= b[:, 2])
                  & (b[:, 1] <= point[1]) & (point[1] <= b[:, 3]))
        hits = np.flatnonzero(inside)
        free = hits[self.state[hits] == CellState.FREE]
        return int(free[0]) if len(free) else int(hits[0]) if len(hits) else -1

    def adjacent(self, among: NDArray[np.bool_] | None = None) -> NDArray[np.int64]:
        """Pairs (E, 2), i < j, of leaves (of those marked in ``among``) sharing a side of
        positive length."""
        idx = np.flatnonzero(np.ones(len(self.boxes), bool) if among is None else among)
        if len(idx) < 2:
            return np.zeros((0, 2), dtype=np.int64)
        boxes = self.boxes[idx]
        tree = shapely.STRtree(shapely.box(*boxes.T))
        a, b = tree.query(shapely.box(*boxes.T), predicate="intersects")
        keep = a < b
        a, b = a[keep], b[keep]
        ox = np.minimum(boxes[a, 2], boxes[b, 2]) - np.maximum(boxes[a, 0], boxes[b, 0])
        oy = np.minimum(boxes[a, 3], boxes[b, 3]) - np.maximum(boxes[a, 1], boxes[b, 1])
        side = ((ox > 0) & (oy == 0)) | ((oy > 0) & (ox == 0))
        return np.stack([idx[a[side]], idx[b[side]]], axis=1)


def _classify(boxes: NDArray[np.float64], bounds: NDArray[np.float64], radius: float,
              tree: shapely.STRtree | None, grown: shapely.Geometry | None) -> NDArray[np.int8]:
    inner = bounds + np.array([radius, radius, -radius, -radius])
    in_band = ((boxes[:, 0] >= inner[0]) & (boxes[:, 1] >= inner[1])
               & (boxes[:, 2] <= inner[2]) & (boxes[:, 3] <= inner[3]))
    out_band = ((boxes[:, 2] < inner[0]) | (boxes[:, 3] < inner[1])
                | (boxes[:, 0] > inner[2]) | (boxes[:, 1] > inner[3]))
    geoms = shapely.box(*boxes.T)
    clear = np.ones(len(boxes), bool)
    covered = np.zeros(len(boxes), bool)
    if tree is not None and grown is not None:
        near, _ = tree.query(geoms, predicate="dwithin", distance=radius)  # distance <= radius
        clear[near] = False
        covered[~clear] = shapely.contains(grown, geoms[~clear])
    state = np.full(len(boxes), CellState.MIXED, dtype=np.int8)
    state[clear & in_band] = CellState.FREE
    state[covered | out_band] = CellState.FULL
    return state


def decompose(bounds: NDArray[np.float64] | list[float], obstacles: list[NDArray[np.float64]],
              radius: float, depth: int) -> Quadtree:
    """The quadtree of ``bounds`` (xmin, ymin, xmax, ymax) split to ``depth`` around the
    ``obstacles`` ((k, 2) vertex arrays) grown by a disc of ``radius`` metres.

    >>> qt = decompose([0, 0, 8, 8], [np.array([[3., 3.], [5., 3.], [5., 5.], [3., 5.]])],
    ...                0.5, 3)
    >>> qt.count(CellState.FREE) > 0 and qt.count(CellState.FULL) > 0
    True
    """
    if not 0 <= depth <= MAX_DEPTH:
        raise ValueError(f"depth must be within 0..{MAX_DEPTH}")
    b = np.asarray(bounds, dtype=np.float64)
    polys = [shapely.Polygon(o) for o in obstacles]
    tree = shapely.STRtree(polys) if polys else None
    grown = shapely.union_all(shapely.buffer(polys, radius, quad_segs=8)) if polys else None
    if grown is not None:
        shapely.prepare(grown)
    units = 2 ** depth  # cell corners on the finest level's integer lattice: sides match exactly
    ij = np.zeros((1, 2), dtype=np.int64)
    out_boxes, out_state, out_level, out_ij = [], [], [], []
    in_boxes, in_level, in_ij = [], [], []
    for level in range(depth + 1):
        size = units >> level
        lo, hi = ij, ij + size
        boxes = np.column_stack([b[0] + (b[2] - b[0]) * lo[:, 0] / units,
                                 b[1] + (b[3] - b[1]) * lo[:, 1] / units,
                                 b[0] + (b[2] - b[0]) * hi[:, 0] / units,
                                 b[1] + (b[3] - b[1]) * hi[:, 1] / units])
        state = _classify(boxes, b, radius, tree, grown)
        leaf = (state != CellState.MIXED) | (level == depth)
        out_boxes.append(boxes[leaf])
        out_state.append(state[leaf])
        out_level.append(np.full(int(leaf.sum()), level, dtype=np.int64))
        out_ij.append(ij[leaf])
        in_boxes.append(boxes[~leaf])
        in_level.append(np.full(int((~leaf).sum()), level, dtype=np.int64))
        in_ij.append(ij[~leaf])
        split = ij[~leaf]
        half = size // 2
        ij = (split[:, None, :] + np.array([[0, 0], [half, 0], [0, half], [half, half]])
              ).reshape(-1, 2)
    levels, inner = np.concatenate(out_level), np.concatenate(in_level)
    # Pre-order (a cell, then its four quarters, each with its own quarters first): cells in
    # the Morton order of their lower-left lattice corners, a cell before the quarter it shares
    # its corner with.
    corners = np.concatenate([np.concatenate(in_ij), np.concatenate(out_ij)])
    ids = np.concatenate([-1 - np.arange(len(inner)), np.arange(len(levels))])
    order = ids[np.lexsort((np.concatenate([inner, levels]), _morton(corners, depth)))]
    return Quadtree(np.concatenate(out_boxes), np.concatenate(out_state), levels, depth,
                    np.concatenate(in_boxes), inner, order)


def _morton(ij: NDArray[np.int64], bits: int) -> NDArray[np.int64]:
    """Interleave the bits of the lattice corners: x in the even bits, y in the odd."""
    code = np.zeros(len(ij), dtype=np.int64)
    for k in range(bits + 1):
        code |= ((ij[:, 0] >> k) & 1) << (2 * k)
        code |= ((ij[:, 1] >> k) & 1) << (2 * k + 1)
    return code
