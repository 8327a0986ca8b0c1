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

For the usual robot, one rigid polygon footprint, the same pipeline also runs compiled
(:mod:`pathviz._collide`): one call per batch walks the poses in order, takes the same broad-phase
decisions, and replaces GEOS by exact segment and point-in-polygon tests over obstacles listed per
bucket of a coarse grid. Near-degenerate poses whose orientation tests are too close to call go to
the shapely path, so both give the same answers. ``compiled=False`` (or ``COMPILED = False``, or
the environment variable ``PATHVIZ_COMPILED=0``) keeps the numpy and shapely path only.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.collision_setup import build, flat_obstacles
from pathviz.geometry.discs import Cover
from pathviz.geometry.se2 import transform_points
from pathviz.setup_cache import SETUP_CACHE, SetupCache, setup_key

__all__ = ["CollisionChecker", "Collision", "BOUNDS"]

BOUNDS = -1  # obstacle index reported when a footprint leaves the bounds
_SOME = -3  # certainly collides (decided by the grid); the obstacle is found on demand
_FREE = -2
_UNSURE = -4  # from the compiled kernel: decide this pose with shapely
_NO_TRIG = np.zeros(0)

_OFF = ("0", "false", "no", "off")
COMPILED = os.environ.get("PATHVIZ_COMPILED", "1").strip().lower() not in _OFF
"""Default for ``CollisionChecker(compiled=None)``: use the compiled kernel where it applies."""


def _rigid_footprint(place: Any) -> NDArray[np.float64] | None:
    """The one body-frame footprint ``place`` transforms rigidly, or None if that is not known.

    Only the stock :meth:`RobotModel.place` of a model with a single footprint qualifies.
    """
    from pathviz.models.base import RobotModel

    model = getattr(place, "__self__", None)
    stock = getattr(place, "__func__", None) is RobotModel.place
    if not isinstance(model, RobotModel) or not stock:
        return None
    fps = model.footprints
    if len(fps) != 1:
        return None
    fp = np.array(fps[0], dtype=np.float64)
    if fp.ndim != 2 or fp.shape[0] < 3 or fp.shape[1] != 2 or not np.isfinite(fp).all():
        return None
    if not shapely.Polygon(fp).is_valid:
        return None
    return np.ascontiguousarray(fp)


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
        radius ``rho`` about the reference point, and no inner disc).
    cache : where the built set-up (:mod:`pathviz.collision_setup`) is looked up and kept
        (default :data:`pathviz.setup_cache.SETUP_CACHE`, shared by every run of the process).

    Only ``checks`` (the poses examined) belongs to one checker; the rest is the shared set-up.
    """

    def __init__(self, bounds, obstacles, place, rho: float, cell: float | None = None,
                 cover: Cover | None = None,
                 compiled: bool | None = None, cache: SetupCache | None = None) -> None:
        bounds = np.array(bounds, dtype=np.float64)
        self.place = place
        self.rho = float(rho)
        cover = cover or Cover(np.zeros((1, 2)), self.rho, np.zeros(2), 0.0)
        want = COMPILED if compiled is None else bool(compiled)
        foot = _rigid_footprint(place) if want else None
        verts, ostart = flat_obstacles(obstacles)
        key = setup_key(bounds, verts, ostart, foot, self.rho, cover, cell, want)
        self.setup = (SETUP_CACHE if cache is None else cache).get(
            key, lambda: build(bounds, verts, ostart, foot, self.rho, cover, cell, want))
        s = self.setup
        self.bounds, self.cover, self.geoms, self.tree = s.bounds, s.cover, s.geoms, s.tree
        self.cell, self.safe, self.doomed = s.cell, s.safe, s.doomed
        self._disc_points = s.disc_points
        self._kargs = s.kargs
        self._no_out = np.zeros(0, dtype=np.int64)
        self.checks = 0

    @property
    def obstacles(self) -> list[NDArray[np.float64]]:
        """Each obstacle's (k, 2) vertices."""
        return self.setup.obstacles

    @property
    def kernel(self) -> tuple[Any, ...] | None:
        """The compiled kernel's arguments after the poses (``first_hit``'s ``out`` onwards),
        or None when batches do not go through it."""
        return None if self._kargs is None else (self._no_out, *self._kargs)

    @property
    def compiled(self) -> bool:
        """Whether batches go through the compiled kernel."""
        return self._kargs is not None

    def _hits(self, poses: NDArray[np.float64]) -> NDArray[np.int64]:
        """Per pose: -2 free, -1 outside the bounds, -3 colliding, else the obstacle touched."""
        n = poses.shape[0]
        if self._kargs is None or poses.ndim != 2 or poses.shape[1] < 3:
            return self._shapely_hits(poses)
        from pathviz._collide import first_hit

        self.checks += n
        poses = np.ascontiguousarray(poses, dtype=np.float64)
        out = np.empty(n, dtype=np.int64)
        first_hit(poses, np.cos(poses[:, 2]), np.sin(poses[:, 2]), 0, False, out, *self._kargs)
        for i in np.flatnonzero(out == _UNSURE):
            out[i] = self._shapely_hits(poses[i : i + 1], count=False)[0]
        return out

    def _shapely_hits(self, poses: NDArray[np.float64], count: bool = True) -> NDArray[np.int64]:
        """:meth:`_hits` with numpy and shapely.

        Footprint outlines are computed only for the poses that the reference point alone cannot
        decide: near the bounds' edge, or in the grid's band around obstacles.
        """
        n = poses.shape[0]
        if count:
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
        return np.asarray(self._lookup(grid, pts).all(axis=1))

    def _any_in(self, grid: NDArray[np.bool_], pts: NDArray[np.float64]) -> NDArray[np.bool_]:
        return np.asarray(self._lookup(grid, pts).any(axis=1))

    def is_free(self, poses: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Whether each pose (N, dim) is collision free: a boolean array (N,)."""
        return self._hits(np.atleast_2d(poses)) == -2

    def first_collision(self, poses: NDArray[np.float64]) -> Collision | None:
        """The first pose along a sampled motion that collides, or None when all are free.

        The compiled kernel stops at that pose, and ``checks`` counts the poses it examined.
        """
        if poses.ndim != 2:
            poses = np.atleast_2d(poses)
        if self._kargs is not None and poses.shape[1] >= 3:
            return self._first_compiled(np.ascontiguousarray(poses, dtype=np.float64))
        hits = self._hits(poses)
        bad = np.flatnonzero(hits != -2)
        if bad.size == 0:
            return None
        i = int(bad[0])
        obstacle = int(hits[i])
        if obstacle == _SOME:  # decided by the grid: name the obstacle exactly
            obstacle = self._name_obstacle(poses, i)
        return Collision(i, obstacle)

    def _first_compiled(self, poses: NDArray[np.float64]) -> Collision | None:
        from pathviz._collide import first_hit

        assert self._kargs is not None
        n = poses.shape[0]
        begin = 0
        while True:
            # no cosines given: the kernel takes each checked pose's own, and a motion that
            # collides early costs only the poses before the hit
            i, code = first_hit(poses, _NO_TRIG, _NO_TRIG, begin, True, self._no_out,
                                *self._kargs)
            if code != _UNSURE:
                break
            code = int(self._shapely_hits(poses[i : i + 1], count=False)[0])
            if code == _SOME:
                code = self._name_obstacle(poses, i)
            if code != _FREE:
                break
            begin = i + 1
        self.checks += min(i + 1, n)
        return None if code == _FREE else Collision(int(i), int(code))

    def _name_obstacle(self, poses: NDArray[np.float64], i: int) -> int:
        """The lowest-index obstacle that pose ``i`` touches (BOUNDS if none is found)."""
        polys = [shapely.Polygon(o[0]) for o in self.place(poses[i : i + 1])]
        found = [int(j) for g in polys for j in self.tree.query(g, predicate="intersects")]
        return min(found) if found else BOUNDS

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
