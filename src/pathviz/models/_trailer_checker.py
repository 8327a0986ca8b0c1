"""Collision checking of the car and its trailer: each body a rigid outline, compiled."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from pathviz.collision import Collision, CollisionChecker
from pathviz.models.holonomic import Holonomic

__all__ = ["TrailerChecker"]


class TrailerChecker(CollisionChecker):
    """A :class:`CollisionChecker` of both bodies (``place`` gives the two outlines).

    Batches go through two compiled checkers, one per body: the car's outline at the poses and
    the trailer's at the trailer poses that ``trailer_poses`` derives from them; a pose is free
    when both are. Everything else (the shapely path, naming obstacles) is the parent's, on both
    outlines at once, so the two ways agree.
    """

    def __init__(self, bounds: Any, obstacles: Any, place: Any, rho: float, cover: Any,
                 car: NDArray[np.float64], trailer: NDArray[np.float64],
                 trailer_poses: Any) -> None:
        super().__init__(bounds, obstacles, place, rho, cover=cover)
        bodies = [Holonomic(car), Holonomic(trailer)]
        self._car, self._trailer = (CollisionChecker(bounds, obstacles, m.place, m.rho,
                                                     cover=m.cover) for m in bodies)
        self._trailer_poses = trailer_poses

    @property
    def compiled(self) -> bool:
        return self._car.compiled and self._trailer.compiled

    def _hits(self, poses: NDArray[np.float64]) -> NDArray[np.int64]:
        poses = np.atleast_2d(poses)
        if not self.compiled or poses.ndim != 2 or poses.shape[1] < 4:
            return super()._hits(poses)
        self.checks += poses.shape[0]
        car = self._car._hits(poses[:, :3])
        trailer = self._trailer._hits(self._trailer_poses(poses))
        return np.where(car == -2, trailer, car)

    def first_collision(self, poses: NDArray[np.float64]) -> Collision | None:
        poses = np.atleast_2d(poses)
        if not self.compiled or poses.ndim != 2 or poses.shape[1] < 4:
            return super().first_collision(poses)
        car = self._car.first_collision(poses[:, :3])
        upto = poses.shape[0] if car is None else car.index
        trailer = self._trailer.first_collision(self._trailer_poses(poses[:upto])) if upto else None
        hit = trailer or car
        self.checks += poses.shape[0] if hit is None else hit.index + 1
        return hit
