"""What a collision checker builds once per scene and robot, and shares between runs.

:func:`build` turns the bounds, the obstacles and the robot's outline into immutable arrays: the
obstacles' flat vertex lists and bounding boxes, their prepared shapely geometries and STR-tree,
the clearance grids (:mod:`pathviz.geometry.clearance`) and the coarse grid of obstacle lists the
compiled kernel walks. Nothing in it changes after it is built, so one :class:`CollisionSetup`
serves any number of checkers and threads at once (:mod:`pathviz.setup_cache` keeps recent ones).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import chain
from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.geometry.clearance import clearance_grids
from pathviz.geometry.discs import Cover

__all__ = ["CollisionSetup", "build", "flat_obstacles"]


@dataclass(frozen=True, eq=False, slots=True)
class CollisionSetup:
    """The built set-up; ``kargs`` is None when the compiled kernel does not apply."""

    bounds: NDArray[np.float64]
    verts: NDArray[np.float64]  # (V, 2) every obstacle's vertices, one after the other
    ostart: NDArray[np.int64]  # (K + 1,) obstacle k is verts[ostart[k]:ostart[k + 1]]
    geoms: NDArray[np.object_]  # (K,) prepared shapely polygons
    tree: shapely.STRtree
    cover: Cover
    disc_points: NDArray[np.float64]  # the cover's centres, then the inner disc's centre
    cell: float
    safe: NDArray[np.bool_]
    doomed: NDArray[np.bool_]
    kargs: tuple[Any, ...] | None

    @property
    def obstacles(self) -> list[NDArray[np.float64]]:
        """Each obstacle's (k, 2) vertices (views into ``verts``)."""
        return np.split(self.verts, self.ostart[1:-1]) if len(self.geoms) else []

    @property
    def nbytes(self) -> int:
        """Memory held, bytes: the arrays, plus an estimate of 100 bytes a vertex for GEOS."""
        arrays = [self.bounds, self.verts, self.ostart, self.safe, self.doomed, self.disc_points,
                  *(a for a in self.kargs or () if isinstance(a, np.ndarray))]
        unique = {id(a): a.nbytes for a in arrays}
        return sum(unique.values()) + 100 * len(self.verts) + 1000


def flat_obstacles(obstacles: Any) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Obstacles (a list of vertex lists or arrays) as flat (V, 2) vertices and (K + 1,) starts."""
    counts = [len(o) for o in obstacles]
    ostart = np.zeros(len(counts) + 1, dtype=np.int64)
    ostart[1:] = np.cumsum(counts)
    if all(isinstance(o, np.ndarray) for o in obstacles) and obstacles:
        verts = np.concatenate([np.asarray(o, dtype=np.float64).reshape(-1, 2) for o in obstacles])
    else:
        flat = chain.from_iterable(chain.from_iterable(obstacles))
        verts = np.fromiter(flat, dtype=np.float64, count=2 * int(ostart[-1])).reshape(-1, 2)
    return verts, ostart


def build(bounds: NDArray[np.float64], verts: NDArray[np.float64], ostart: NDArray[np.int64],
          foot: NDArray[np.float64] | None, rho: float, cover: Cover, cell: float | None,
          compiled: bool) -> CollisionSetup:
    """Build the set-up; ``foot`` is the rigid footprint the kernel places (None: no kernel)."""
    k = len(ostart) - 1
    if k:
        owner = np.repeat(np.arange(k), np.diff(ostart))
        geoms = shapely.polygons(shapely.linearrings(verts, indices=owner))
        shapely.prepare(geoms)
    else:
        geoms = np.zeros(0, dtype=object)
    obox = (np.ascontiguousarray(shapely.bounds(geoms), dtype=np.float64) if k
            else np.zeros((0, 4)))
    finite = bool(np.isfinite(verts).all())
    size, safe, doomed = clearance_grids(verts, ostart, obox, bounds, cover, cell, finite)
    discs = np.vstack([cover.centres, cover.inner_centre[None, :]])
    kargs = None
    if compiled and foot is not None and finite and np.isfinite(bounds).all() and _simple(
            geoms, verts, ostart):
        kargs = _kernel_args(bounds, verts, ostart, obox, foot, discs, rho, size, safe, doomed)
    return CollisionSetup(bounds, verts, ostart, geoms, shapely.STRtree(geoms), cover, discs,
                          size, safe, doomed, kargs)


def _simple(geoms: NDArray[np.object_], verts: NDArray[np.float64],
            ostart: NDArray[np.int64]) -> bool:
    """Whether every obstacle is a valid polygon with a simple ring (the kernel's premise)."""
    from pathviz.geometry.rings import certainly_simple_rings

    unsure = np.flatnonzero(~certainly_simple_rings(verts, ostart))
    return bool(shapely.is_valid(geoms[unsure]).all()
                and shapely.is_simple(shapely.get_exterior_ring(geoms[unsure])).all())


def _kernel_args(bounds: NDArray[np.float64], verts: NDArray[np.float64],
                 ostart: NDArray[np.int64], obox: NDArray[np.float64], foot: NDArray[np.float64],
                 discs: NDArray[np.float64], rho: float, cell: float, safe: NDArray[np.bool_],
                 doomed: NDArray[np.bool_]) -> tuple[Any, ...]:
    """Flat arrays for :func:`pathviz._collide.first_hit`.

    Obstacles per bucket of a coarse grid: every obstacle whose bounding box comes within rho
    (plus slack for rounding) of the bucket, so it holds all a footprint whose reference point is
    in the bucket can touch. Lists are ascending (lowest index reported first).
    """
    xmin, ymin, xmax, ymax = (float(v) for v in bounds)
    extent = max(xmax - xmin, ymax - ymin, 1e-9)
    bsize = max(extent / 128.0, rho / 2.0, cell)
    nbx = max(1, math.ceil((xmax - xmin) / bsize))
    nby = max(1, math.ceil((ymax - ymin) / bsize))
    pad = rho * (1 + 1e-9) + 1e-9 * (1.0 + extent + abs(xmin) + abs(ymin))
    from pathviz._grid import bucket_lists

    bptr, bobs = bucket_lists(obox, pad, xmin, ymin, bsize, nbx, nby)
    return (
        foot, np.ascontiguousarray(discs, dtype=np.float64), float(rho),
        np.ascontiguousarray(bounds), float(cell), safe, doomed,
        obox, ostart, np.ascontiguousarray(verts[:, 0]), np.ascontiguousarray(verts[:, 1]),
        np.array([xmin, ymin, bsize]), int(nbx), int(nby), bptr, bobs,
        np.arange(len(obox), dtype=np.int64),
    )
