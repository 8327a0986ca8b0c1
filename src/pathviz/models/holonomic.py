"""A robot that translates and rotates freely: straight lines in SE(2)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from pathviz.geometry.angles import angle_diff
from pathviz.models.base import Pose, Poses, RobotModel
from pathviz.steering._nearest import HOLONOMIC, CompiledSearch
from pathviz.steering.base import Kind, LocalPath, Segment, reaching

__all__ = ["Holonomic"]


class Holonomic(RobotModel):
    """Translation along a straight line while the heading turns the short way round.

    The distance ``|dxy| + rho |dtheta|`` bounds how far any point of the footprint moves, where
    ``rho`` is the footprint's circumscribed radius. It is a metric.
    """

    name = "holonomic"

    def searcher(self, into: bool) -> CompiledSearch:
        return CompiledSearch(HOLONOMIC, self.rho, into)  # a metric: the direction is moot

    def distance(self, a: Pose, b: Poses) -> NDArray[np.float64]:
        dxy = np.hypot(b[:, 0] - a[0], b[:, 1] - a[1])
        return dxy + self.rho * np.abs(angle_diff(b[:, 2], a[2]))

    def steer(self, a: Pose, b: Pose) -> LocalPath | None:
        dx, dy = float(b[0] - a[0]), float(b[1] - a[1])
        seg = Segment(Kind.FREE, math.hypot(dx, dy), 1, float(angle_diff(b[2], a[2])),
                      course=math.atan2(dy, dx))
        return reaching(LocalPath(a.copy(), self.normalize(b), (seg,), rotation_weight=self.rho,
                                  word="H"))
