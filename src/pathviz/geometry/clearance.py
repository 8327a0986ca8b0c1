"""Clearance grids: which cells of a uniform grid are certainly free or certainly blocked.

A cell is *safe* when no obstacle comes within the cover radius (plus half the cell diagonal) of
its centre: a robot whose covering discs all sit in safe cells touches nothing. A cell is
*doomed* when an obstacle comes within the inscribed radius (minus half the diagonal) of its
centre: a robot whose inscribed disc sits there certainly collides. Both are computed once per
scene with shapely buffers and one vectorised point test.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.geometry.discs import Cover

__all__ = ["clearance_grids"]


def clearance_grids(geoms: NDArray[np.object_], bounds: NDArray[np.float64], cover: Cover,
                    cell: float | None = None
                    ) -> tuple[float, NDArray[np.bool_], NDArray[np.bool_]]:
    """The cell size (metres) and the (nx, ny) ``safe`` and ``doomed`` grids over ``bounds``."""
    xmin, ymin, xmax, ymax = bounds
    extent = max(xmax - xmin, ymax - ymin)
    cell = float(cell or max(extent / 256.0, cover.radius / 4.0, 1e-3))
    nx = max(1, math.ceil((xmax - xmin) / cell))
    ny = max(1, math.ceil((ymax - ymin) / cell))
    safe = np.ones((nx, ny), dtype=bool)
    doomed = np.zeros((nx, ny), dtype=bool)
    if not len(geoms):
        return cell, safe, doomed
    cx = xmin + (np.arange(nx) + 0.5) * cell
    cy = ymin + (np.arange(ny) + 0.5) * cell
    gx, gy = np.meshgrid(cx, cy, indexing="ij")
    half = cell * math.sqrt(0.5)
    union = shapely.union_all(geoms)
    margin = cover.radius + half + 1e-9
    grown = shapely.buffer(union, margin, quad_segs=4)
    # Vertices of the buffer's arcs lie on the true offset curve and its chords fall inside it:
    # pad by the chord's sagitta so the polygon contains the whole grown obstacle.
    grown = shapely.buffer(grown, margin * (1 - math.cos(math.pi / 16)), quad_segs=1)
    shapely.prepare(grown)
    safe = ~shapely.intersects_xy(grown, gx.ravel(), gy.ravel()).reshape(nx, ny)
    depth = cover.inner_radius - half - 1e-9
    if cover.inner_radius > 0:
        # Growing (depth > 0): the buffer's chords lie inside the true offset, so a centre
        # inside it is truly within ``depth`` of an obstacle. Shrinking (depth < 0): the
        # arcs about reflex corners bulge into the shrunk region and their chords would cut
        # outside it, so shrink by |depth| / cos(pi / 16): its chords stay |depth| deep.
        if depth < 0:
            depth /= math.cos(math.pi / 16)
        core = shapely.buffer(union, depth, quad_segs=4) if depth else union
        if not core.is_empty:
            shapely.prepare(core)
            doomed = shapely.intersects_xy(core, gx.ravel(), gy.ravel()).reshape(nx, ny)
    return cell, safe, doomed
