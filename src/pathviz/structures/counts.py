"""How many narrow-phase tests each kind of bounding volume lets through on a set of poses.

For every pose and obstacle, a pair goes on to the exact polygon test when the robot's volume at
the pose meets the obstacle's volume. Replaying a run's checked poses against each kind counts
those pairs beside the pairs that truly collide (footprint meets obstacle): the closer a kind
hugs the shapes, the fewer pairs it lets through in vain. Every kind is conservative: its pairs
include every colliding pair.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.geometry.discs import Cover
from pathviz.structures.cells import polygons_of
from pathviz.structures.volumes import VOLUMES, Volumes, obstacle_volumes, robot_volumes

__all__ = ["VolumeCount", "narrow_phase_counts", "overlapping_pairs", "colliding_pairs"]


@dataclass(frozen=True, slots=True)
class VolumeCount:
    """One kind's figures: ``pairs`` let through, ``poses`` with at least one pair."""

    kind: str
    pairs: int
    poses: int


def _box_pairs(a: NDArray[np.float64], b: NDArray[np.float64]
               ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Index pairs (i, j) whose closed boxes a[i] and b[j] meet."""
    meet = ((a[:, None, 0] <= b[None, :, 2]) & (b[None, :, 0] <= a[:, None, 2])
            & (a[:, None, 1] <= b[None, :, 3]) & (b[None, :, 1] <= a[:, None, 3]))
    qi, oi = np.nonzero(meet)
    return qi.astype(np.int64), oi.astype(np.int64)


def overlapping_pairs(robot: Volumes, obstacles: Volumes
                      ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """(pose, obstacle) index pairs whose volumes meet: boxes first, then the kind's own test."""
    qi, oi = _box_pairs(robot.box, obstacles.box)
    kind = robot.kind
    if kind == "aabb" or qi.size == 0:
        return qi, oi
    if kind == "circle":
        assert robot.circles is not None and obstacles.circles is not None
        a, b = robot.circles[qi, 0], obstacles.circles[oi, 0]
        keep = np.hypot(a[:, 0] - b[:, 0], a[:, 1] - b[:, 1]) <= a[:, 2] + b[:, 2]
    elif kind == "discs":
        assert robot.circles is not None and obstacles.shape is not None
        c = robot.circles[qi]  # (P, d, 3)
        d = shapely.distance(obstacles.shape[oi][:, None], shapely.points(c[..., :2]))
        keep = np.any(d <= c[..., 2], axis=1)
    else:
        assert robot.shape is not None and obstacles.shape is not None
        keep = shapely.intersects(robot.shape[qi], obstacles.shape[oi])
    return qi[keep], oi[keep]


def colliding_pairs(outlines: list[NDArray[np.float64]], obstacles: list[NDArray[np.float64]]
                    ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """(pose, obstacle) pairs where some footprint outline meets the obstacle polygon."""
    polys = polygons_of(obstacles)
    found: set[tuple[int, int]] = set()
    for pts in outlines:
        feet = shapely.polygons(pts)
        qi, oi = _box_pairs(shapely.bounds(feet).reshape(-1, 4),
                            shapely.bounds(polys).reshape(-1, 4))
        hit = shapely.intersects(feet[qi], polys[oi]) if qi.size else np.zeros(0, dtype=bool)
        found.update(zip(qi[hit].tolist(), oi[hit].tolist(), strict=True))
    pairs = np.array(sorted(found), dtype=np.int64).reshape(-1, 2)
    return pairs[:, 0], pairs[:, 1]


def narrow_phase_counts(outlines: list[NDArray[np.float64]], poses: NDArray[np.float64],
                        cover: Cover, obstacles: list[NDArray[np.float64]]
                        ) -> tuple[list[VolumeCount], VolumeCount]:
    """Per kind of :data:`VOLUMES`, the pairs it lets through; and the truly colliding pairs
    (kind ``"exact"``).

    ``outlines`` are the robot's world outlines at ``poses`` ((N, M, 2) each, as
    :meth:`RobotModel.place` gives) and ``cover`` its body-frame disc cover.
    """
    out = []
    for kind in VOLUMES:
        qi, _ = overlapping_pairs(robot_volumes(outlines, poses, cover, kind),
                                  obstacle_volumes(obstacles, kind))
        out.append(VolumeCount(kind, int(qi.size), int(np.unique(qi).size)))
    qi, _ = colliding_pairs(outlines, obstacles)
    return out, VolumeCount("exact", int(qi.size), int(np.unique(qi).size))
