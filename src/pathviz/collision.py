"""Collision checking of robot footprints against polygon obstacles and the workspace bounds.

Broad phase, cheapest first:

1. *Bounds*: a footprint is inside the (convex) bounds rectangle iff all its vertices are; one
   numpy comparison for the whole batch.
2. *Clearance grid* (the seed's spatial partitioning, 2.2): at set-up, the distance from the centre
   of every cell of a uniform grid to the nearest obstacle is computed once. A pose whose reference
   point lies in a cell with clearance greater than the robot's circumscribed radius (its bounding
   circle) plus half the cell diagonal cannot touch any obstacle: it is accepted without any
   polygon test. In open parts of a scene that is almost every pose, at the cost of one array
   lookup. A uniform grid beats a quadtree here because the lookup is a single vectorised index.
3. *STR-tree* of obstacle bounding boxes (shapely's STRtree, an R-tree) selects the few obstacles
   near each remaining footprint, and the exact polygon intersection test runs only on those pairs.

A footprint that touches an obstacle (shares a boundary point) is in collision.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

__all__ = ["CollisionChecker", "Collision", "BOUNDS"]

BOUNDS = -1  # obstacle index reported when a footprint leaves the bounds


@dataclass(frozen=True, slots=True)
class Collision:
    """The first colliding pose of a batch: its index and the obstacle hit (``BOUNDS`` = -1)."""

    index: int
    obstacle: int


class CollisionChecker:
    """Checks batches of poses for a robot whose outlines are given in the body frame.

    Parameters
    ----------
    bounds : (4,) xmin, ymin, xmax, ymax in metres.
    obstacles : list of (K, 2) vertex arrays.
    place : function mapping poses (N, dim) to a list of world outlines, each (N, M, 2).
    rho : radius of a circle about the pose's reference point containing every outline, metres.
    """

    def __init__(self, bounds, obstacles, place, rho: float, cell: float | None = None) -> None:
        self.bounds = np.asarray(bounds, dtype=np.float64)
        self.obstacles = [np.asarray(o, dtype=np.float64) for o in obstacles]
        self.place = place
        self.rho = float(rho)
        self.checks = 0
        self.geoms = np.array([shapely.Polygon(o) for o in self.obstacles], dtype=object)
        if len(self.geoms):
            shapely.prepare(self.geoms)
        self.tree = shapely.STRtree(self.geoms)
        self._build_grid(cell)

    def _build_grid(self, cell: float | None) -> None:
        xmin, ymin, xmax, ymax = self.bounds
        extent = max(xmax - xmin, ymax - ymin)
        self.cell = float(cell or max(extent / 256.0, self.rho / 4.0, 1e-3))
        nx = max(1, math.ceil((xmax - xmin) / self.cell))
        ny = max(1, math.ceil((ymax - ymin) / self.cell))
        if not len(self.geoms):
            self.safe = np.ones((nx, ny), dtype=bool)
            return
        cx = xmin + (np.arange(nx) + 0.5) * self.cell
        cy = ymin + (np.arange(ny) + 0.5) * self.cell
        gx, gy = np.meshgrid(cx, cy, indexing="ij")
        margin = self.rho + self.cell * math.sqrt(0.5) + 1e-9
        grown = shapely.buffer(shapely.union_all(self.geoms), margin, quad_segs=4)
        # Vertices of the buffer's arcs lie on the true offset curve and its chords fall inside it:
        # pad by the chord's sagitta so the polygon contains the whole grown obstacle.
        grown = shapely.buffer(grown, margin * (1 - math.cos(math.pi / 16)), quad_segs=1)
        shapely.prepare(grown)
        near = shapely.intersects_xy(grown, gx.ravel(), gy.ravel()).reshape(nx, ny)
        self.safe = ~near

    def _hits(self, poses: NDArray[np.float64]) -> NDArray[np.int64]:
        """Per pose: -2 free, -1 outside the bounds, else the index of an obstacle it touches."""
        n = poses.shape[0]
        self.checks += n
        hit = np.full(n, -2, dtype=np.int64)
        outlines = self.place(poses)
        xmin, ymin, xmax, ymax = self.bounds
        for pts in outlines:
            out = ((pts[..., 0] < xmin) | (pts[..., 0] > xmax)
                   | (pts[..., 1] < ymin) | (pts[..., 1] > ymax)).any(axis=1)
            hit[out] = -1
        if not len(self.geoms):
            return hit
        ix = ((poses[:, 0] - xmin) / self.cell).astype(np.int64)
        iy = ((poses[:, 1] - ymin) / self.cell).astype(np.int64)
        ix = np.clip(ix, 0, self.safe.shape[0] - 1)
        iy = np.clip(iy, 0, self.safe.shape[1] - 1)
        todo = np.flatnonzero((hit == -2) & ~self.safe[ix, iy])
        if todo.size == 0:
            return hit
        for pts in outlines:
            polys = shapely.polygons(pts[todo])
            # Bounding-box candidates from the tree, then the exact test against the prepared
            # obstacle (much cheaper than a predicate query, which prepares every footprint).
            qi, oi = self.tree.query(polys)
            touching = shapely.intersects(self.geoms[oi], polys[qi])
            qi, oi = qi[touching], oi[touching]
            if qi.size:
                # keep the lowest obstacle index for each pose (deterministic reports)
                order = np.lexsort((oi, qi))
                qi, oi = qi[order], oi[order]
                first = np.concatenate(([True], qi[1:] != qi[:-1]))
                rows = todo[qi[first]]
                free_rows = hit[rows] == -2
                hit[rows[free_rows]] = oi[first][free_rows]
        return hit

    def is_free(self, poses: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Whether each pose (N, dim) is collision free: a boolean array (N,)."""
        return self._hits(np.atleast_2d(poses)) == -2

    def first_collision(self, poses: NDArray[np.float64]) -> Collision | None:
        """The first pose along a sampled motion that collides, or None when all are free."""
        hits = self._hits(np.atleast_2d(poses))
        bad = np.flatnonzero(hits != -2)
        if bad.size == 0:
            return None
        i = int(bad[0])
        return Collision(i, int(hits[i]))

    def cspace_obstacles(self, radius: float | None = None) -> list[NDArray[np.float64]]:
        """Obstacles grown by a disc of ``radius`` (default the circumscribed radius), as outlines.

        The Minkowski sum with a disc (seed 2.2): a robot that fits in that disc is collision free
        wherever its reference point is outside every grown obstacle.
        """
        r = self.rho if radius is None else radius
        grown = shapely.buffer(self.geoms, r, quad_segs=8)
        return [np.asarray(shapely.get_coordinates(g.exterior))[:-1] for g in grown]

    def bounding_boxes(self) -> NDArray[np.float64]:
        """Axis-aligned bounding boxes of the obstacles: (K, 4) xmin, ymin, xmax, ymax."""
        return shapely.bounds(self.geoms) if len(self.geoms) else np.zeros((0, 4))
