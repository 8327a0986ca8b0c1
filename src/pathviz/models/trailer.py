"""A car towing a one-axle trailer: state (x, y, theta, hitch angle), jack-knife limit.

The car is a Reeds-Shepp car (curvature at most 1 / turning radius, forwards and in reverse);
the trailer hangs from a hitch point ``hitch_offset`` behind the rear axle and its axle is
``hitch_length`` behind the hitch (kinematics in the scenario format's README). The hitch angle
is not steered: it follows from the car's motion, integrated in closed form along each
constant-curvature segment (:mod:`pathviz.models._hitch`, exact up to rounding). So a local
path is a car path plus the hitch angle it starts with (:class:`TrailerPath`): :meth:`steer`
drives the Reeds-Shepp path to the other pose's position and heading, and the hitch angle it
arrives with is whatever the trailer does on the way (``exact_steering = False``); planners
accept it where it lands within their goal tolerance, and grow trees by :meth:`propagate`.

Both bodies are placed at every checked pose (:meth:`place`), and a pose whose hitch angle
exceeds ``max_hitch_angle`` is invalid (:meth:`first_beyond`); the hitch angle is monotone on
each segment, so the limit at the sampled poses is the limit all along the motion.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pathviz.geometry.angles import wrap_to_pi
from pathviz.geometry.discs import Cover
from pathviz.geometry.se2 import circumscribed_radius, transform_points
from pathviz.models._trailer_checker import TrailerChecker
from pathviz.models._trailer_path import Hitch, TrailerPath, with_trailer
from pathviz.models.base import Pose, Poses
from pathviz.models.car import ReedsSheppCar
from pathviz.steering.base import Kind, LocalPath, Segment, arc, straight
from pathviz.steering.reeds_shepp import reeds_shepp_path

__all__ = ["Trailer", "TrailerPath", "Hitch", "SHOOT"]

SHOOT = (1.0, 1.15, 1.3, 1.5, 1.75, 2.0, 2.5, 3.0, 4.0)
"""Turning radii (in turning radii) :meth:`Trailer.connect` tries, shortest paths first."""
_BISECT = 12


def _drive(p: NDArray[np.float64], seg: Segment) -> tuple[float, float, float]:
    """The pose (x, y, heading in [-pi, pi)) ``seg`` driven from ``p`` ends at."""
    d, phi = seg.direction * seg.length, seg.turn
    half = phi / 2
    chord = d * (math.sin(half) / half if abs(half) > 1e-12 else 1.0)
    th = float(wrap_to_pi(p[2] + phi))
    return p[0] + chord * math.cos(p[2] + half), p[1] + chord * math.sin(p[2] + half), th


class Trailer(ReedsSheppCar):
    """Car and trailer. ``distance`` is the car's Reeds-Shepp length (the hitch angle costs
    nothing to change: a lower bound on any motion's length, and a metric on the car's poses)."""

    name = "trailer"
    dim = 4
    exact_steering = False

    def __init__(self, footprint: NDArray[np.float64], turning_radius: float, hitch_offset: float,
                 hitch_length: float, max_hitch_angle: float,
                 trailer_footprint: NDArray[np.float64]) -> None:
        super().__init__(footprint, turning_radius)
        self.trailer_footprint = np.asarray(trailer_footprint, dtype=np.float64)
        a, d = float(hitch_offset), float(hitch_length)
        self.hitch = Hitch(a, d, float(max_hitch_angle), circumscribed_radius(self.footprint),
                           circumscribed_radius(self.trailer_footprint))
        # Every trailer point is within ``behind`` of the hitch point (-a, 0), at any hitch angle.
        tf = self.trailer_footprint
        behind = float(np.max(np.hypot(tf[:, 0] - d, tf[:, 1])))
        car = self.cover
        self.rho = max(self.rho, a + behind)
        self.cover = Cover(np.vstack([car.centres, [[-a, 0.0]]]), max(car.radius, behind),
                           car.inner_centre, car.inner_radius)

    @property
    def footprints(self) -> list[NDArray[np.float64]]:
        return [self.footprint, self.trailer_footprint]

    def trailer_poses(self, poses: Poses) -> Poses:
        """The trailer's axle pose (x, y, heading) for each car pose (N, 4); headings unwrapped."""
        poses = np.atleast_2d(poses)
        a, d = self.hitch.offset, self.hitch.length
        th = poses[:, 2]
        th1 = th - poses[:, 3]
        out = np.empty((poses.shape[0], 3))
        out[:, 0] = poses[:, 0] - a * np.cos(th) - d * np.cos(th1)
        out[:, 1] = poses[:, 1] - a * np.sin(th) - d * np.sin(th1)
        out[:, 2] = th1
        return out

    def place(self, poses: Poses) -> list[NDArray[np.float64]]:
        return [transform_points(poses, self.footprint),
                transform_points(self.trailer_poses(poses), self.trailer_footprint)]

    def make_checker(self, bounds: Any, obstacles: Any) -> TrailerChecker:
        """The collision checker of both bodies (compiled, one rigid outline each)."""
        return TrailerChecker(bounds, obstacles, self.place, self.rho, self.cover, self.footprint,
                              self.trailer_footprint, self.trailer_poses)

    def normalize(self, pose: Pose) -> Pose:
        out = super().normalize(pose)
        out[3] = wrap_to_pi(out[3])
        return out

    def sample_uniform(self, rng: np.random.Generator, bounds: NDArray, n: int) -> Poses:
        out = super().sample_uniform(rng, bounds, n)
        out[:, 3] = rng.uniform(-self.hitch.limit, self.hitch.limit, n)
        return out

    def first_beyond(self, poses: Poses) -> int | None:
        """Index of the first pose whose hitch angle exceeds the jack-knife limit, or None."""
        bad = np.flatnonzero(np.abs(poses[:, 3]) > self.hitch.limit)
        return int(bad[0]) if bad.size else None

    def steer(self, a: Pose, b: Pose) -> TrailerPath | None:
        """The Reeds-Shepp path to ``b``'s position and heading, the trailer starting at
        ``a[3]``; its end carries the hitch angle it arrives with (not ``b[3]``)."""
        car = reeds_shepp_path(a[:3], b[:3], self.r)
        return None if car is None else with_trailer(car, float(a[3]), self.hitch)

    def connect(self, a: Pose, b: Pose, tolerance: float) -> TrailerPath | None:
        """A path from ``a`` to ``b``'s position and heading that arrives within ``tolerance``
        of ``b``'s hitch angle with the hitch within its limit all along, or None.

        Shooting over the turning radius: the Reeds-Shepp paths at the radii ``r * SHOOT`` are
        tried in turn (shortest first), and between two radii of the same word whose arrival
        angles lie either side of ``b[3]`` the radius is bisected (the arrival angle varies
        continuously with it). The hitch angle is monotone on each segment, so the limit is
        checked at the segment ends.
        """
        prev: tuple[float, float, str] | None = None
        for lam in SHOOT:
            path, miss = self._shot(a, b, lam)
            if path is not None and abs(miss) <= tolerance:
                return path
            word = path.word if path is not None else ""
            if prev is not None and prev[2] == word and prev[1] * miss < 0:
                lo, hi, at_lo = prev[0], lam, prev[1]
                for _ in range(_BISECT):
                    mid = 0.5 * (lo + hi)
                    found, m = self._shot(a, b, mid)
                    if found is not None and abs(m) <= tolerance:
                        return found
                    lo, hi, at_lo = (lo, mid, at_lo) if m * at_lo < 0 else (mid, hi, m)
            prev = (lam, miss, word)
        return None

    def _shot(self, a: Pose, b: Pose, lam: float) -> tuple[TrailerPath | None, float]:
        """The Reeds-Shepp path at radius ``lam * r`` with the trailer, if the hitch stays within
        its limit (else None), and how far its arrival angle misses ``b[3]`` (signed)."""
        car = reeds_shepp_path(a[:3], b[:3], self.r * lam)
        if car is None:
            return None, math.inf
        path = with_trailer(car, float(a[3]), self.hitch)
        phis = path.hitch_starts()
        miss = float(wrap_to_pi(phis[-1] - b[3]))
        return (path if float(np.max(np.abs(phis))) <= self.hitch.limit else None), miss

    def carry(self, path: LocalPath) -> TrailerPath:
        """The car's ``path`` with the trailer starting at the hitch angle ``path.start[3]``."""
        return with_trailer(path, float(path.start[3]), self.hitch)

    def control(self, a: Pose, curvature: float, length: float, direction: int) -> TrailerPath:
        """Drive ``length`` metres at ``curvature`` (1/m, |k| <= 1/r) forwards (+1) or back."""
        if abs(curvature) < 1e-12:
            seg = straight(length, direction)
        else:
            kind = Kind.LEFT if curvature > 0 else Kind.RIGHT
            seg = arc(kind, length, direction, 1.0 / abs(curvature))
        start = np.array(a[:3], dtype=np.float64)
        end = np.array(_drive(start, seg))
        car = LocalPath(start, end, (seg,), radius=self.r, word=seg.kind.value)
        return with_trailer(car, float(a[3]), self.hitch)

    def propagate(self, a: Pose, rng: np.random.Generator, duration: float) -> TrailerPath:
        """A random control from ``a``: curvature uniform in [-1/r, 1/r], either direction,
        driven ``duration`` metres."""
        k = float(rng.uniform(-1.0, 1.0)) / self.r
        return self.control(a, k, duration, 1 if rng.random() < 0.5 else -1)

    def goal_error(self, pose: Pose, goal: Pose) -> tuple[float, float, float]:
        """Distance of ``pose`` from ``goal``: position (m), heading and hitch angle (rad)."""
        return (math.hypot(pose[0] - goal[0], pose[1] - goal[1]),
                abs(float(wrap_to_pi(pose[2] - goal[2]))),
                abs(float(wrap_to_pi(pose[3] - goal[3]))))
