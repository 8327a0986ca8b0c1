"""Clearance grids: which cells of a uniform grid are certainly free or certainly blocked.

A cell is *safe* when no obstacle comes within the cover radius (plus half the cell diagonal) of
its centre: a robot whose covering discs all sit in safe cells touches nothing. A cell is
*doomed* when an obstacle comes within the inscribed radius (minus half the diagonal) of its
centre: a robot whose inscribed disc sits there certainly collides. Both come from one compiled
pass (:func:`pathviz._grid.signed_distances`) that measures, for each obstacle, the exact
distance of the cell centres within reach of its boundary, and tells the cells farther in by
the even-odd rule.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz.geometry.discs import Cover

__all__ = ["clearance_grids"]


def clearance_grids(verts: NDArray[np.float64], ostart: NDArray[np.int64],
                    obox: NDArray[np.float64], bounds: NDArray[np.float64], cover: Cover,
                    cell: float | None = None, finite: bool = True
                    ) -> tuple[float, NDArray[np.bool_], NDArray[np.bool_]]:
    """The cell size (metres) and the (nx, ny) ``safe`` and ``doomed`` grids over ``bounds``.

    Obstacle ``k`` is ``verts[ostart[k]:ostart[k + 1]]`` with bounding box ``obox[k]``. With an
    obstacle that is not ``finite`` no cell is safe or doomed (every pose gets the exact test).
    """
    xmin, ymin, xmax, ymax = (float(v) for v in bounds)
    extent = max(xmax - xmin, ymax - ymin)
    cell = float(cell or max(extent / 256.0, cover.radius / 4.0, 1e-3))
    nx = max(1, math.ceil((xmax - xmin) / cell))
    ny = max(1, math.ceil((ymax - ymin) / cell))
    if not len(obox):
        return cell, np.ones((nx, ny), dtype=bool), np.zeros((nx, ny), dtype=bool)
    if not finite:
        return cell, np.zeros((nx, ny), dtype=bool), np.zeros((nx, ny), dtype=bool)
    from pathviz._grid import signed_distances

    half = cell * math.sqrt(0.5)
    margin = cover.radius + half + 1e-9
    depth = cover.inner_radius - half - 1e-9
    reach = max(margin, depth)
    dist = signed_distances(xmin, ymin, cell, nx, ny, reach,
                            np.ascontiguousarray(verts[:, 0]), np.ascontiguousarray(verts[:, 1]),
                            ostart, obox)
    safe = dist > margin
    doomed = dist <= depth if cover.inner_radius > 0 else np.zeros((nx, ny), dtype=bool)
    return cell, safe, doomed
