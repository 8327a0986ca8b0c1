"""Collision checking of robot footprints against polygon obstacles and the workspace bounds.

Broad phase, cheapest first:

1. *Bounds*: a footprint is inside the (convex) bounds rectangle iff all its vertices are; one
   numpy comparison for the whole batch.
2. *Clearance grid* (the seed's spatial partitioning, 2.2): at set-up every cell of a uniform grid
   is classified once by its centre. A pose whose reference point lies in a cell farther than the
   robot's circumscribed radius (its bounding circle) plus half the cell diagonal from every
   obstacle cannot touch one: it is accepted without any polygon test. A pose in a cell closer
   than the robot's inscribed radius (the largest disc about the reference point inside the
   footprint) minus half the diagonal certainly collides. Only poses in the band between go on.
   In open space and deep inside obstacles that is one array lookup per pose; a uniform grid beats
   a quadtree here because the lookup is a single vectorised index.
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

from pathviz.geometry.discs import Cover
from pathviz.geometry.se2 import transform_points

__all__ = ["CollisionChecker", "Collision", "BOUNDS"]

BOUNDS = -1  # obstacle index reported when a footprint leaves the bounds
_SOME = -3  # certainly collides (decided by the grid); the obstacle is found on demand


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
    cover : body-frame discs covering the outline and one inside it (default: the circle of
        radius ``rho`` and the disc of radius ``inner`` about the reference point).
    """

    def __init__(self, bounds, obstacles, place, rho: float, cell: float | None = None,
                 inner: float = 0.0, cover: Cover | None = None) -> None:
        self.bounds = np.asarray(bounds, dtype=np.float64)
        self.obstacles = [np.asarray(o, dtype=np.float64) for o in obstacles]
        self.place = place
        self.rho = float(rho)
        self.cover = cover or Cover(np.zeros((1, 2)), self.rho, np.zeros(2), float(inner))
        self._disc_points = np.vstack([self.cover.centres, self.cover.inner_centre[None, :]])
        self.checks = 0
        self.geoms = np.array([shapely.Polygon(o) for o in self.obstacles], dtype=object)
        if len(self.geoms):
            shapely.prepare(self.geoms)
        self.tree = shapely.STRtree(self.geoms)
        self._build_grid(cell)

    def _build_grid(self, cell: float | None) -> None:
        xmin, ymin, xmax, ymax = self.bounds
        extent = max(xmax - xmin, ymax - ymin)
        self.cell = float(cell or max(extent / 256.0, self.cover.radius / 4.0, 1e-3))
        nx = max(1, math.ceil((xmax - xmin) / self.cell))
        ny = max(1, math.ceil((ymax - ymin) / self.cell))
        self.safe = np.ones((nx, ny), dtype=bool)
        self.doomed = np.zeros((nx, ny), dtype=bool)
        if not len(self.geoms):
            return
        cx = xmin + (np.arange(nx) + 0.5) * self.cell
        cy = ymin + (np.arange(ny) + 0.5) * self.cell
        gx, gy = np.meshgrid(cx, cy, indexing="ij")
        half = self.cell * math.sqrt(0.5)
        union = shapely.union_all(self.geoms)
        margin = self.cover.radius + half + 1e-9
        grown = shapely.buffer(union, margin, quad_segs=4)
        # Vertices of the buffer's arcs lie on the true offset curve and its chords fall inside it:
        # pad by the chord's sagitta so the polygon contains the whole grown obstacle.
        grown = shapely.buffer(grown, margin * (1 - math.cos(math.pi / 16)), quad_segs=1)
        shapely.prepare(grown)
        self.safe = ~shapely.intersects_xy(grown, gx.ravel(), gy.ravel()).reshape(nx, ny)
        depth = self.cover.inner_radius - half - 1e-9
        if self.cover.inner_radius > 0:
            # Buffer polygons lie inside the true offset (chords cut arcs), so a centre inside
            # them is truly within ``depth`` of an obstacle (or inside one, for depth < 0).
            core = shapely.buffer(union, depth, quad_segs=4) if depth else union
            if not core.is_empty:
                shapely.prepare(core)
                self.doomed = shapely.intersects_xy(core, gx.ravel(), gy.ravel()).reshape(nx, ny)

    def _hits(self, poses: NDArray[np.float64]) -> NDArray[np.int64]:
        """Per pose: -2 free, -1 outside the bounds, -3 colliding, else the obstacle touched.

        Footprint outlines are computed only for the poses that the reference point alone cannot
        decide: near the bounds' edge, or in the grid's band around obstacles.
        """
        n = poses.shape[0]
        self.checks += n
        hit = np.full(n, -2, dtype=np.int64)
        xmin, ymin, xmax, ymax = self.bounds
        x, y, r = poses[:, 0], poses[:, 1], self.rho
        near_edge = (x - xmin < r) | (xmax - x < r) | (y - ymin < r) | (ymax - y < r)
        discs = transform_points(poses, self._disc_points)
        band = ~self._all_in(self.safe, discs[:, :-1])
        look = np.flatnonzero(near_edge | band)
        if look.size == 0:
            return hit
        sub = poses[look]
        outlines = self.place(sub)
        for pts in outlines:
            out = ((pts[..., 0] < xmin) | (pts[..., 0] > xmax)
                   | (pts[..., 1] < ymin) | (pts[..., 1] > ymax)).any(axis=1)
            hit[look[out]] = BOUNDS
        if not len(self.geoms):
            return hit
        doomed = self._any_in(self.doomed, discs[look, -1:]) & (hit[look] == -2)
        hit[look[doomed]] = _SOME
        todo_local = np.flatnonzero(band[look] & (hit[look] == -2))
        if todo_local.size == 0:
            return hit
        todo = look[todo_local]
        for pts in outlines:
            polys = shapely.polygons(pts[todo_local])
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

    def _lookup(self, grid: NDArray[np.bool_], pts: NDArray[np.float64]) -> NDArray[np.bool_]:
        """``grid`` at the cells of ``pts`` (N, n, 2); False for points off the grid."""
        fx = (pts[..., 0] - self.bounds[0]) / self.cell
        fy = (pts[..., 1] - self.bounds[1]) / self.cell
        nx, ny = grid.shape
        on = (fx >= 0) & (fy >= 0) & (fx < nx) & (fy < ny)
        ix = np.where(on, fx, 0).astype(np.int64)
        iy = np.where(on, fy, 0).astype(np.int64)
        return on & grid[ix, iy]

    def _all_in(self, grid: NDArray[np.bool_], pts: NDArray[np.float64]) -> NDArray[np.bool_]:
        return self._lookup(grid, pts).all(axis=1)

    def _any_in(self, grid: NDArray[np.bool_], pts: NDArray[np.float64]) -> NDArray[np.bool_]:
        return self._lookup(grid, pts).any(axis=1)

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
        obstacle = int(hits[i])
        if obstacle == _SOME:  # decided by the grid: name the obstacle exactly
            polys = [shapely.Polygon(o[0]) for o in self.place(poses[i : i + 1])]
            found = [int(j) for g in polys for j in self.tree.query(g, predicate="intersects")]
            obstacle = min(found) if found else BOUNDS
        return Collision(i, obstacle)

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
