"""A uniform grid over the scene's bounds (seed 2.2, "rozdělení do mřížky")."""

from __future__ import annotations

import math

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.structures.cells import (
    MAX_CELLS,
    Cells,
    TooManyCells,
    Visit,
    members_of,
    polygons_of,
)

__all__ = ["uniform_grid", "grid_boxes", "index_range", "cells_in"]


def grid_boxes(bounds: NDArray[np.float64], cell: float) -> tuple[NDArray[np.float64], int, int]:
    """The boxes of a grid of square cells of side ``cell`` from the bounds' lower-left corner,
    row by row (cell ``iy * nx + ix``), and its size ``nx``, ``ny``. The last row and column may
    stick out of the bounds."""
    x0, y0, x1, y1 = (float(v) for v in bounds)
    if (many := max(1.0, (x1 - x0) / cell) * max(1.0, (y1 - y0) / cell)) > 1e12:
        raise TooManyCells(f"{many:.3g} cells, at most {MAX_CELLS}: a larger cell")  # before ceil
    nx = max(1, math.ceil((x1 - x0) / cell - 1e-9))
    ny = max(1, math.ceil((y1 - y0) / cell - 1e-9))
    if nx * ny > MAX_CELLS:
        raise TooManyCells(f"{nx * ny} cells, at most {MAX_CELLS}: a larger cell")
    gx, gy = np.meshgrid(np.arange(nx), np.arange(ny))
    ix, iy = gx.ravel(), gy.ravel()
    boxes = np.column_stack([x0 + ix * cell, y0 + iy * cell,
                             x0 + (ix + 1) * cell, y0 + (iy + 1) * cell]).astype(np.float64)
    return boxes, nx, ny


def index_range(lo: float, hi: float, origin: float, cell: float, n: int) -> range:
    """Cell indices along one axis that the closed interval [lo, hi] may meet (one spare each
    side, so rounding never drops a cell; the caller tests the boxes exactly)."""
    a = max(0, math.floor((lo - origin) / cell) - 1)
    b = min(n - 1, math.floor((hi - origin) / cell) + 1)
    return range(a, b + 1)


def cells_in(box: list[float], bounds: NDArray[np.float64], cell: float, nx: int,
             ny: int) -> list[int]:
    """Indices of the cells the closed ``box`` may meet (a superset, see :func:`index_range`)."""
    xs = index_range(box[0], box[2], float(bounds[0]), cell, nx)
    return [iy * nx + ix for iy in index_range(box[1], box[3], float(bounds[1]), cell, ny)
            for ix in xs]


def uniform_grid(bounds: NDArray[np.float64], obstacles: list[NDArray[np.float64]],
                 cell: float) -> Cells:
    """Square cells of side ``cell`` (metres) over ``bounds``; each holds the obstacles meeting it.

    Examples
    --------
    >>> tri = np.array([[0.5, 0.5], [1.5, 0.5], [1, 1.5]])
    >>> g = uniform_grid(np.array([0, 0, 4, 2.0]), [tri], 1.0)
    >>> len(g), [int(i) for i, m in enumerate(g.members) if len(m)]
    (8, [0, 1, 4, 5])
    >>> v = g.query(np.array([2.2, 0.2, 2.8, 0.8]))
    >>> v.boxes.tolist(), v.candidates.tolist()
    ([[2.0, 0.0, 3.0, 1.0]], [])
    """
    bounds = np.asarray(bounds, dtype=np.float64)
    boxes, nx, ny = grid_boxes(bounds, cell)
    polys = polygons_of(obstacles)
    obox = (shapely.bounds(polys) if len(polys) else np.zeros((0, 4))).tolist()
    members = members_of(polys, boxes, lambda j: cells_in(obox[j], bounds, cell, nx, ny))

    rows, held = boxes.tolist(), [m.tolist() for m in members]

    def query(box: NDArray[np.float64]) -> Visit:
        # plain floats and lists: a query meets a handful of cells, too few for numpy to pay
        qx0, qy0, qx1, qy1 = (float(v) for v in box)
        hit: list[int] = []
        cand: set[int] = set()
        for iy in index_range(qy0, qy1, float(bounds[1]), cell, ny):
            for ix in index_range(qx0, qx1, float(bounds[0]), cell, nx):
                b = rows[iy * nx + ix]
                if b[0] <= qx1 and qx0 <= b[2] and b[1] <= qy1 and qy0 <= b[3]:
                    hit.append(iy * nx + ix)
                    cand.update(held[iy * nx + ix])
        return Visit(boxes[hit].reshape(-1, 4), np.zeros(len(hit), dtype=np.int64),
                     np.array(sorted(cand), dtype=np.int64))

    n = boxes.shape[0]
    return Cells("grid", boxes, np.zeros(n, dtype=np.int64), np.ones(n, dtype=bool), members,
                 query, (float(cell),))
