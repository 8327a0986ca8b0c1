"""A hierarchical grid: grids of cells doubling in side, each obstacle in the level that fits its
size (seed 2.2: objects are placed "not only by their position but also by their size").

Level ``l`` has square cells of side ``cell * 2**l`` from the bounds' lower-left corner. An
obstacle goes to the lowest level whose side is at least the larger extent of its bounding box
(the top level if none is), so it meets at most four cells there; only occupied cells are kept
(a hash of cells, as Ericson 2005, 7.2, describes). A query box looks up, on every level that
holds an obstacle, each cell it meets.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.structures.cells import MAX_CELLS, Cells, TooManyCells, Visit, polygons_of
from pathviz.structures.uniform import index_range

__all__ = ["hierarchical_grid", "level_of", "MAX_LEVELS"]

MAX_LEVELS = 8


def level_of(extent: float, cell: float, levels: int) -> int:
    """The lowest level whose cell side ``cell * 2**l`` is at least ``extent``, at most the top.

    >>> level_of(0.5, 1.0, 4), level_of(1.0, 1.0, 4), level_of(1.01, 1.0, 4), level_of(99, 1.0, 4)
    (0, 0, 1, 3)
    """
    level = 0
    while level < levels - 1 and cell * 2.0**level < extent:
        level += 1
    return level


def _size(bounds: NDArray[np.float64], side: float) -> tuple[int, int]:
    return (max(1, math.ceil((bounds[2] - bounds[0]) / side - 1e-9)),
            max(1, math.ceil((bounds[3] - bounds[1]) / side - 1e-9)))


def hierarchical_grid(bounds: NDArray[np.float64], obstacles: list[NDArray[np.float64]],
                      cell: float, levels: int) -> Cells:
    """Grids of side ``cell * 2**l`` for ``l < levels``; each obstacle in one level's cells.

    Examples
    --------
    >>> small = np.array([[0.2, 0.2], [0.6, 0.2], [0.4, 0.6]])
    >>> big = np.array([[1.0, 1.0], [3.5, 1.0], [3.5, 3.0]])
    >>> g = hierarchical_grid(np.array([0, 0, 8, 8.0]), [small, big], 1.0, 3)
    >>> sorted((int(lv), m.tolist()) for lv, m in zip(g.level, g.members))
    [(0, [0]), (2, [1])]
    """
    bounds = np.asarray(bounds, dtype=np.float64)
    many = max(1.0, (bounds[2] - bounds[0]) / cell) * max(1.0, (bounds[3] - bounds[1]) / cell)
    if many > 1e12:  # before ceil: a tiny cell would make huge numbers
        raise TooManyCells(f"the finest level has {many:.3g} cells, at most {MAX_CELLS}: "
                           "a larger cell")
    nx0, ny0 = _size(bounds, cell)
    if nx0 * ny0 > MAX_CELLS:
        raise TooManyCells(f"the finest level has {nx0 * ny0} cells, at most {MAX_CELLS}: "
                           "a larger cell")
    sides = tuple(cell * 2.0**lv for lv in range(levels))
    polys = polygons_of(obstacles)
    obox = (shapely.bounds(polys) if len(polys) else np.zeros((0, 4))).tolist()
    pairs: list[tuple[int, int, int, int]] = []  # (obstacle, level, ix, iy) that may meet
    for j, (bx0, by0, bx1, by1) in enumerate(obox):
        lv = level_of(max(bx1 - bx0, by1 - by0), cell, levels)
        nx, ny = _size(bounds, sides[lv])
        pairs.extend((j, lv, ix, iy)
                     for iy in index_range(by0, by1, float(bounds[1]), sides[lv], ny)
                     for ix in index_range(bx0, bx1, float(bounds[0]), sides[lv], nx))
    found: dict[tuple[int, int, int], tuple[list[float], list[int]]] = {}
    if pairs:
        p = np.array(pairs, dtype=np.int64)
        side = np.array(sides)[p[:, 1]]
        b = np.column_stack([bounds[0] + p[:, 2] * side, bounds[1] + p[:, 3] * side,
                             bounds[0] + (p[:, 2] + 1) * side, bounds[1] + (p[:, 3] + 1) * side])
        hit = shapely.intersects(polys[p[:, 0]], shapely.box(b[:, 0], b[:, 1], b[:, 2], b[:, 3]))
        for (j, lv, ix, iy), bx in zip(p[hit].tolist(), b[hit].tolist(), strict=True):
            found.setdefault((lv, ix, iy), (bx, []))[1].append(j)
    keys = sorted(found)
    boxes = np.array([found[k][0] for k in keys], dtype=np.float64).reshape(-1, 4)
    members = tuple(np.array(found[k][1], dtype=np.int64) for k in keys)
    used = sorted({k[0] for k in keys})

    held = {k: v[1] for k, v in found.items()}
    x0, y0 = float(bounds[0]), float(bounds[1])

    def query(box: NDArray[np.float64]) -> Visit:
        # plain floats, the same arithmetic as the cells' boxes: a query meets few cells
        qx0, qy0, qx1, qy1 = (float(v) for v in box)
        vb: list[tuple[float, float, float, float]] = []
        vl: list[int] = []
        cand: set[int] = set()
        for lv in used:
            s = sides[lv]
            nx, ny = _size(bounds, s)
            for iy in index_range(qy0, qy1, y0, s, ny):
                for ix in index_range(qx0, qx1, x0, s, nx):
                    b = (x0 + ix * s, y0 + iy * s, x0 + (ix + 1) * s, y0 + (iy + 1) * s)
                    if b[0] <= qx1 and qx0 <= b[2] and b[1] <= qy1 and qy0 <= b[3]:
                        vb.append(b)
                        vl.append(lv)
                        cand.update(held.get((lv, ix, iy), ()))
        return Visit(np.array(vb, dtype=np.float64).reshape(-1, 4), np.array(vl, dtype=np.int64),
                     np.array(sorted(cand), dtype=np.int64))

    return Cells("hgrid", boxes, np.array([k[0] for k in keys], dtype=np.int64),
                 np.ones(len(keys), dtype=bool), members, query, sides)
