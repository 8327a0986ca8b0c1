"""The robot model interface: what a planner needs to know about a robot (OMPL's StateSpace)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np
from numpy.typing import NDArray

from pathviz.geometry.angles import wrap_to_pi
from pathviz.geometry.discs import cover_polygon
from pathviz.geometry.se2 import circumscribed_radius
from pathviz.steering.base import LocalPath

__all__ = ["RobotModel", "Pose", "Poses"]

Pose = NDArray[np.float64]
Poses = NDArray[np.float64]


class RobotModel(ABC):
    """A robot's configuration space, its metric and its local planner.

    Subclasses set ``name``, ``dim`` and ``symmetric`` (``distance(a, b) == distance(b, a)`` and a
    path from b to a exists whenever one from a to b does). Models that cannot steer exactly
    (the trailer) set ``exact_steering = False`` and implement :meth:`propagate` instead; tree
    planners then grow them by simulating sampled controls.
    """

    name: ClassVar[str]
    dim: ClassVar[int] = 3
    symmetric: ClassVar[bool] = True
    exact_steering: ClassVar[bool] = True

    def __init__(self, footprint: NDArray[np.float64], turning_radius: float | None = None) -> None:
        self.footprint = np.asarray(footprint, dtype=np.float64)
        self.rho = circumscribed_radius(self.footprint)
        self.cover = cover_polygon(self.footprint)
        self.turning_radius = turning_radius

    @property
    def footprints(self) -> list[NDArray[np.float64]]:
        """Body-frame outlines that must be collision free (one for most robots)."""
        return [self.footprint]

    def place(self, poses: Poses) -> list[NDArray[np.float64]]:
        """World outlines of every footprint at every pose: a list of (N, M, 2) arrays."""
        from pathviz.geometry.se2 import transform_points

        return [transform_points(poses, fp) for fp in self.footprints]

    def normalize(self, pose: Pose) -> Pose:
        """The pose with angles wrapped to [-pi, pi)."""
        out = np.array(pose, dtype=np.float64)
        out[2] = wrap_to_pi(out[2])
        return out

    def sample_uniform(self, rng: np.random.Generator, bounds: NDArray, n: int) -> Poses:
        """``n`` poses uniform over the bounds' rectangle and all headings."""
        out = np.empty((n, self.dim))
        out[:, 0] = rng.uniform(bounds[0], bounds[2], n)
        out[:, 1] = rng.uniform(bounds[1], bounds[3], n)
        out[:, 2] = rng.uniform(-np.pi, np.pi, n)
        return out

    def lower_bound(self, a: Pose, b: Poses) -> NDArray[np.float64]:
        """A cheap bound ``lower_bound <= distance`` (here: Euclidean distance of positions)."""
        return np.hypot(b[:, 0] - a[0], b[:, 1] - a[1])

    @abstractmethod
    def distance(self, a: Pose, b: Poses) -> NDArray[np.float64]:
        """Cost of the local path from ``a`` to each row of ``b``: shape (N,)."""

    def searcher(self, into: bool):  # type: ignore[no-untyped-def]
        """A compiled k-nearest search (see :mod:`pathviz.neighbors`), or None to use numpy.

        ``into`` measures paths from the stored poses to the query, else from the query.
        """
        return None

    def distance_to(self, a: Poses, b: Pose) -> NDArray[np.float64]:
        """Cost of the local path from each row of ``a`` to ``b``: shape (N,)."""
        return self.distance(b, a)

    @abstractmethod
    def steer(self, a: Pose, b: Pose) -> LocalPath | None:
        """The local path from ``a`` to ``b``, or None when the model cannot connect them."""

    def propagate(self, a: Pose, rng: np.random.Generator, duration: float) -> LocalPath:
        """Simulate a random control from ``a`` for ``duration`` seconds (inexact models only)."""
        raise NotImplementedError(f"{self.name} steers exactly; use steer()")
