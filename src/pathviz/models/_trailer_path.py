"""A car-with-trailer motion: the car's local path, and the hitch angle integrated along it."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from pathviz.models._hitch import body_speed, hitch_along, hitch_at
from pathviz.steering._sample import sample_segments
from pathviz.steering.base import Kind, LocalPath, Segment

__all__ = ["Hitch", "TrailerPath", "with_trailer", "curvature"]


@dataclass(frozen=True, slots=True)
class Hitch:
    """The trailer's geometry: hitch ``offset`` behind the rear axle and hitch ``length`` (m),
    the jack-knife ``limit`` (rad), and the reach of each body about its own axle (m)."""

    offset: float
    length: float
    limit: float
    car_reach: float
    trailer_reach: float


def curvature(seg: Segment) -> float:
    """The segment's curvature per signed metre driven (``dtheta/ds``), 1/m."""
    return seg.turn / (seg.direction * seg.length) if seg.length > 0 else 0.0


@dataclass(frozen=True, slots=True)
class TrailerPath(LocalPath):
    """A :class:`LocalPath` of the car whose poses carry the hitch angle (4 values).

    ``start[3]`` is the hitch angle the motion starts with; every other hitch angle, ``end[3]``
    among them, is integrated from it in closed form (:func:`hitch_along`) segment by segment.
    :meth:`sample` steps so that no point of the car or the trailer moves more than
    ``resolution`` between poses (:func:`body_speed`): the step is set per segment by its
    curvature, not by the ``rho`` the caller passes.
    """

    hitch: Hitch | None = None
    _hitches: NDArray[np.float64] | None = field(default=None, init=False, repr=False,
                                                  compare=False)

    @property
    def _h(self) -> Hitch:
        assert self.hitch is not None
        return self.hitch

    def hitch_starts(self) -> NDArray[np.float64]:
        """The hitch angle at the start of each segment and at the end (S + 1,)."""
        if self._hitches is None:
            h = self._h
            out = [float(self.start[3])]
            for seg in self.segments:
                out.append(hitch_at(out[-1], curvature(seg), seg.direction * seg.length,
                                    h.offset, h.length))
            object.__setattr__(self, "_hitches", np.array(out))
        return self._hitches  # type: ignore[return-value]

    def counts(self, resolution: float) -> list[int]:
        """Sampling steps per segment for the resolution guarantee of both bodies."""
        h = self._h
        return [math.ceil(sg.length * body_speed(curvature(sg), h.offset, h.length, h.car_reach,
                                                 h.trailer_reach) / resolution)
                for sg in self.segments]

    def sample(self, resolution: float, rho: float = 0.0) -> NDArray[np.float64]:
        """Poses (K, 4) from ``start`` to exactly ``end``, hitch angles integrated along."""
        h, counts = self._h, self.counts(resolution)
        rows = np.array([(0.0, sg.direction * sg.length, sg.turn, 0.0, n)
                         for sg, n in zip(self.segments, counts, strict=True)]).reshape(-1, 5)
        out = np.empty((1 + max(1, sum(counts)), 4))
        out[:] = self.start
        out[0, 2] = _wrap(float(self.start[2]))
        sample_segments(self._starts, rows, out)
        at, phis = 1, self.hitch_starts()
        for sg, n, phi in zip(self.segments, counts, phis, strict=False):
            s = sg.direction * sg.length * np.arange(1, n + 1) / n
            out[at : at + n, 3] = hitch_along(phi, curvature(sg), s, h.offset, h.length)
            at += n
        out[-1] = self.end
        out[-1, 2] = _wrap(float(self.end[2]))
        return out

    def pose_at_cost(self, c: float) -> NDArray[np.float64]:
        out = LocalPath.pose_at_cost(self, c)
        if c < self.cost:
            i, f = self._split(max(c, 0.0))
            seg = self.segments[i]
            out[3] = hitch_at(float(self.hitch_starts()[i]), curvature(seg),
                              f * seg.direction * seg.length, self._h.offset, self._h.length)
        return out


def with_trailer(car: LocalPath, hitch0: float, hitch: Hitch) -> TrailerPath:
    """The car's path with the trailer starting at hitch angle ``hitch0`` (radians)."""
    segs = tuple(s for s in car.segments if s.kind is not Kind.SPIN)
    phis = [_wrap(float(hitch0))]
    for seg in segs:
        phis.append(hitch_at(phis[-1], curvature(seg), seg.direction * seg.length, hitch.offset,
                             hitch.length))
    start = np.array([car.start[0], car.start[1], car.start[2], phis[0]])
    end = np.array([car.end[0], car.end[1], car.end[2], phis[-1]])
    path = TrailerPath(start, end, segs, radius=car.radius, word=car.word, hitch=hitch)
    object.__setattr__(path, "_hitches", np.array(phis))
    return path


def _wrap(a: float) -> float:
    return a if -math.pi <= a < math.pi else (a + math.pi) % (2 * math.pi) - math.pi
