"""Bounding volumes of the robot at poses and of the obstacles (seed 2.2, "obalová tělesa").

Five kinds, each a closed set containing the shape it bounds:

``aabb``
    the axis-aligned bounding box (recomputed at every heading: it grows when a long robot turns);
``obb``
    the oriented box of least area (shapely's ``minimum_rotated_rectangle``), which turns with
    the body;
``circle``
    the smallest enclosing circle (centre from ``shapely.minimum_bounding_circle``, radius the
    farthest vertex from it, so it certainly encloses);
``hull``
    the convex hull;
``discs``
    pathviz's disc cover (:mod:`pathviz.geometry.discs`): a few equal discs along the robot's
    axis. As in the collision checker, the discs are tested against the obstacle polygons
    themselves: an obstacle's volume of this kind is the obstacle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.geometry.discs import Cover
from pathviz.geometry.se2 import transform_points
from pathviz.structures.cells import polygons_of

__all__ = ["VOLUMES", "Volumes", "obstacle_volumes", "robot_volumes", "enclosing_circles"]

VOLUMES = ("aabb", "obb", "circle", "hull", "discs")


@dataclass(frozen=True, slots=True)
class Volumes:
    """``n`` volumes of one ``kind``: ``box`` (n, 4) the axis-aligned box of each volume;
    ``shape`` (n,) shapely polygons (kinds aabb, obb, hull, and the obstacles of kind discs),
    else None; ``circles`` (n, d, 3) centre x, y and radius of each volume's discs (kinds circle
    with d = 1, and the robot's discs), else None."""

    kind: str
    box: NDArray[np.float64]
    shape: NDArray[np.object_] | None
    circles: NDArray[np.float64] | None


def enclosing_circles(geoms: NDArray[np.object_]) -> NDArray[np.float64]:
    """(n, 3) centre x, y and radius of the smallest circle about each geometry."""
    if len(geoms) == 0:
        return np.zeros((0, 3))
    centre = shapely.get_coordinates(shapely.centroid(shapely.minimum_bounding_circle(geoms)))
    out = np.zeros((len(geoms), 3))
    out[:, :2] = centre
    for i, g in enumerate(geoms):
        pts = shapely.get_coordinates(g)
        out[i, 2] = float(np.max(np.hypot(pts[:, 0] - centre[i, 0], pts[:, 1] - centre[i, 1])))
    return out


def _circle_box(c: NDArray[np.float64]) -> NDArray[np.float64]:
    """Bounding boxes (n, 4) of volumes made of discs (n, d, 3)."""
    return np.column_stack([np.min(c[..., 0] - c[..., 2], axis=1),
                            np.min(c[..., 1] - c[..., 2], axis=1),
                            np.max(c[..., 0] + c[..., 2], axis=1),
                            np.max(c[..., 1] + c[..., 2], axis=1)])


def _of(kind: str, geoms: NDArray[np.object_]) -> Volumes:
    if kind == "aabb":
        box = shapely.bounds(geoms).reshape(-1, 4)
        return Volumes(kind, box, shapely.box(box[:, 0], box[:, 1], box[:, 2], box[:, 3]), None)
    if kind == "circle":
        c = enclosing_circles(geoms)[:, None, :]
        return Volumes(kind, _circle_box(c), None, c)
    obb = kind == "obb"
    shape = shapely.minimum_rotated_rectangle(geoms) if obb else shapely.convex_hull(geoms)
    return Volumes(kind, shapely.bounds(shape).reshape(-1, 4), shape, None)


def obstacle_volumes(obstacles: list[NDArray[np.float64]], kind: str) -> Volumes:
    """The volume of ``kind`` about each obstacle ((k, 2) vertex arrays)."""
    polys = polygons_of(obstacles)
    if kind == "discs":
        return Volumes(kind, shapely.bounds(polys).reshape(-1, 4), polys, None)
    return _of(kind, polys)


def robot_volumes(outlines: list[NDArray[np.float64]], poses: NDArray[np.float64],
                  cover: Cover, kind: str) -> Volumes:
    """The volume of ``kind`` about the robot at each pose.

    ``outlines``: the world outlines of its footprints at the poses (a list of (N, M, 2), as
    :meth:`RobotModel.place` gives); ``cover``: its body-frame disc cover (kind discs).
    """
    if kind == "discs":
        centres = transform_points(poses, cover.centres)
        c = np.concatenate([centres, np.full((*centres.shape[:2], 1), cover.radius)], axis=2)
        return Volumes(kind, _circle_box(c), None, c)
    pts = np.concatenate(outlines, axis=1)
    return _of(kind, shapely.multipoints(pts))
