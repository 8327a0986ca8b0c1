"""Car-like robots with a minimum turning radius: Dubins (forward only) and Reeds-Shepp."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from pathviz.models.base import Pose, Poses, RobotModel
from pathviz.steering._nearest import DUBINS, REEDS_SHEPP, CompiledSearch
from pathviz.steering.base import LocalPath
from pathviz.steering.dubins import dubins_distance, dubins_lower_bound, dubins_path
from pathviz.steering.reeds_shepp import (
    reeds_shepp_distance,
    reeds_shepp_lower_bound,
    reeds_shepp_path,
)

__all__ = ["DubinsCar", "ReedsSheppCar"]


class _Car(RobotModel):
    cheap_distance = False  # exact distances are pruned by the lower bound in neighbour search

    word: int

    def __init__(self, footprint: NDArray[np.float64], turning_radius: float) -> None:
        super().__init__(footprint, turning_radius)
        self.r = float(turning_radius)

    def searcher(self, into: bool) -> CompiledSearch:
        return CompiledSearch(self.word, self.r, into)


class DubinsCar(_Car):
    """Forward-only car (Dubins 1957): the distance is the shortest path length, not symmetric."""

    name = "dubins"
    symmetric = False
    word = DUBINS

    def distance(self, a: Pose, b: Poses) -> NDArray[np.float64]:
        return dubins_distance(a[:3], b[:, :3], self.r)

    def distance_to(self, a: Poses, b: Pose) -> NDArray[np.float64]:
        # A forward path from p to q, driven backwards in time with the headings turned by pi, is
        # a forward path from q' to p' of the same length: d(p -> q) = d(q' -> p').
        flip = np.array([0.0, 0.0, np.pi])
        return dubins_distance(b[:3] + flip, a[:, :3] + flip, self.r)

    def lower_bound(self, a: Pose, b: Poses) -> NDArray[np.float64]:
        return dubins_lower_bound(a[:3], b[:, :3], self.r)

    def steer(self, a: Pose, b: Pose) -> LocalPath | None:
        return dubins_path(a, b, self.r)


class ReedsSheppCar(_Car):
    """Car that drives forwards and in reverse (Reeds and Shepp 1990); the distance is a metric."""

    name = "reeds_shepp"
    symmetric = True
    word = REEDS_SHEPP

    def distance(self, a: Pose, b: Poses) -> NDArray[np.float64]:
        return reeds_shepp_distance(a[:3], b[:, :3], self.r)

    def lower_bound(self, a: Pose, b: Poses) -> NDArray[np.float64]:
        return reeds_shepp_lower_bound(a[:3], b[:, :3], self.r)

    def steer(self, a: Pose, b: Pose) -> LocalPath | None:
        return reeds_shepp_path(a, b, self.r)
