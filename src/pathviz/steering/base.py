"""Local paths as data: a start pose and constant-curvature segments that can be redrawn exactly.

Every segment moves the reference point a signed distance ``direction * length`` along the heading
while the heading changes by ``turn`` at a constant rate. That one rule covers straight lines
(``turn == 0``), arcs of radius ``length / |turn|`` (Dubins and Reeds-Shepp words) and turns on
the spot (``length == 0``). Holonomic robots use one ``H`` segment: a straight translation along
the fixed world-frame ``course`` while the heading turns linearly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from pathviz.geometry.angles import wrap_to_pi
from pathviz.steering._sample import sample_segments

__all__ = ["Kind", "Segment", "LocalPath", "arc", "straight", "spin", "reaching", "REACH_TOL"]


REACH_TOL = 1e-8
"""Relative slack of :meth:`LocalPath.reaches_end`; rounding leaves about 1e-14 (tests)."""


class Kind(StrEnum):
    LEFT = "L"
    RIGHT = "R"
    STRAIGHT = "S"
    SPIN = "T"
    FREE = "H"


class Segment(NamedTuple):
    """One constant-curvature piece of a local path.

    ``length`` is the distance travelled by the reference point (metres, >= 0), ``direction`` is
    +1 forwards or -1 in reverse, ``turn`` the signed heading change (radians), and ``course`` the
    world-frame direction of travel for ``H`` segments only. A named tuple, not a frozen
    dataclass: a tree step builds up to five of them, and a tuple is made in a third of the time.
    """

    kind: Kind
    length: float
    direction: int = 1
    turn: float = 0.0
    course: float | None = None

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "kind": self.kind.value,
            "length": self.length,
            "direction": self.direction,
            "turn": self.turn,
        }
        if self.course is not None:
            d["course"] = self.course
        return d


def arc(kind: Kind, length: float, direction: int, radius: float) -> Segment:
    """An ``L`` or ``R`` arc of ``radius`` driven ``length`` metres forwards (+1) or back (-1)."""
    sign = 1.0 if kind is Kind.LEFT else -1.0
    return Segment(kind, length, direction, sign * direction * length / radius)


def straight(length: float, direction: int = 1) -> Segment:
    return Segment(Kind.STRAIGHT, length, direction, 0.0)


def spin(angle: float) -> Segment:
    """Turn on the spot by the signed ``angle`` (radians)."""
    return Segment(Kind.SPIN, 0.0, 1, angle)


@dataclass(frozen=True, slots=True)
class LocalPath:
    """A motion from ``start`` to ``end`` made of ``segments``.

    ``cost`` is the model's distance along the path: the segment lengths plus ``rotation_weight``
    times the turning of ``T`` and ``H`` segments (cars have no such segments, so their cost is the
    length). ``end`` is stored exactly: sampling returns it bit for bit as the last pose.
    """

    start: NDArray[np.float64]
    end: NDArray[np.float64]
    segments: tuple[Segment, ...]
    rotation_weight: float = 0.0
    radius: float = 0.0
    word: str = ""
    _cache: NDArray[np.float64] | None = field(default=None, init=False, repr=False,
                                                compare=False)

    @property
    def _starts(self) -> NDArray[np.float64]:
        """Pose at the start of each segment (and the integrated end), computed once."""
        if self._cache is None:
            pose = (float(self.start[0]), float(self.start[1]), float(self.start[2]))
            rows = [pose]
            for seg in self.segments:
                pose = _advance1(pose, seg, 1.0)
                rows.append(pose)
            object.__setattr__(self, "_cache", np.array(rows))
        return self._cache  # type: ignore[return-value]

    # -- measures ---------------------------------------------------------------------------
    @property
    def length(self) -> float:
        """Distance travelled by the reference point, metres."""
        return float(sum(s.length for s in self.segments))

    def _cost_list(self) -> list[float]:
        w = self.rotation_weight
        return [s.length + (w * abs(s.turn) if s.kind in (Kind.SPIN, Kind.FREE) else 0.0)
                for s in self.segments]

    @property
    def cost(self) -> float:
        return float(sum(self._cost_list()))

    @property
    def cusps(self) -> int:
        """Number of changes between forward and reverse driving."""
        dirs = [s.direction for s in self.segments if s.length > 0]
        return sum(1 for a, b in zip(dirs, dirs[1:], strict=False) if a != b)

    def reaches_end(self) -> bool:
        """Whether the segments, driven from ``start``, arrive at ``end``.

        The position must agree within :data:`REACH_TOL` times the largest of 1 m, the turning
        radius and the coordinates of both ends; the heading (modulo 2 pi) within
        :data:`REACH_TOL` times the largest of 1 rad, the start heading and the total turning.
        Non-finite segments never reach. Steering functions return no path instead of one that
        fails this test (a radius too small or too large for the coordinates, say).

        Examples
        --------
        >>> p = LocalPath(np.zeros(3), np.array([2.0, 0.0, 0.0]), (straight(2.0),))
        >>> p.reaches_end(), replace(p, segments=()).reaches_end()
        (True, False)
        """
        x, y, th = self._starts[-1].tolist()
        x0, y0, th0 = self.start[:3].tolist()
        x1, y1, th1 = self.end[:3].tolist()
        scale = max(1.0, self.radius, abs(x0), abs(y0), abs(x1), abs(y1))
        heading_scale = max(1.0, abs(th0), sum(abs(s.turn) for s in self.segments))
        miss = math.hypot(x - x1, y - y1)
        dth = th - th1
        turn_miss = abs(math.remainder(dth, 2 * math.pi)) if math.isfinite(dth) else math.inf
        # NaN compares false and an infinite scale is refused: neither ever reaches.
        return (miss <= REACH_TOL * scale < math.inf
                and turn_miss <= REACH_TOL * heading_scale < math.inf)

    # -- sampling ---------------------------------------------------------------------------
    def sample(self, resolution: float, rho: float = 0.0) -> NDArray[np.float64]:
        """Poses along the path, first ``start`` and last exactly ``end``.

        Consecutive poses are close enough that no point of a body within ``rho`` metres of the
        reference point moves more than ``resolution`` metres between them.

        Returns an array (K, dim) with headings wrapped to [-pi, pi).
        """
        rows = np.array([
            (1.0 if sg.kind is Kind.FREE else 0.0, sg.direction * sg.length, sg.turn,
             sg.course or 0.0, math.ceil((sg.length + rho * abs(sg.turn)) / resolution))
            for sg in self.segments]).reshape(-1, 5)
        total = int(rows[:, 4].sum())
        out = np.empty((1 + max(1, total), self.start.shape[0]))
        out[:] = self.start
        out[0, 2] = wrap_to_pi(self.start[2])
        sample_segments(self._starts, rows, out)
        out[-1] = self.end
        out[-1, 2] = wrap_to_pi(self.end[2])
        return out

    def pose_at_cost(self, c: float) -> NDArray[np.float64]:
        """The pose reached after spending cost ``c`` (clipped to the path)."""
        if c >= self.cost:
            return self.end.copy()
        i, f = self._split(max(c, 0.0))
        out = self.start.copy()
        out[:3] = _advance1(tuple(self._starts[i]), self.segments[i], f)
        return out

    # -- cutting ----------------------------------------------------------------------------
    def _split(self, c: float) -> tuple[int, float]:
        """Segment index and fraction within it where cost ``c`` is reached."""
        acc = 0.0
        costs = self._cost_list()
        for i, ci in enumerate(costs):
            if c < acc + ci or i == len(costs) - 1:
                f = (c - acc) / ci if ci > 0 else 1.0
                return i, min(max(f, 0.0), 1.0)
            acc += ci
        return 0, 1.0

    def prefix(self, c: float) -> LocalPath:
        """The first ``c`` of cost of this path, ending at the pose reached there."""
        if c >= self.cost or not self.segments:
            return self
        i, f = self._split(c)
        segs = list(self.segments[:i])
        if f > 0:
            segs.append(_scale(self.segments[i], f))
        end = self.pose_at_cost(c)
        end[2] = _wrap1(end[2])
        return replace(self, end=end, segments=tuple(segs))

    def suffix(self, c: float) -> LocalPath:
        """The last ``c`` of cost of this path, ending exactly at ``end``."""
        total = self.cost
        if c >= total or not self.segments:
            return self
        i, f = self._split(total - c)
        start = self.pose_at_cost(total - c)
        start[2] = _wrap1(start[2])
        segs = ([_scale(self.segments[i], 1.0 - f)] if f < 1 else []) + list(self.segments[i + 1 :])
        return replace(self, start=start, segments=tuple(segs))

    def reversed(self) -> LocalPath:
        """The same motion driven backwards in time, from ``end`` to ``start``.

        Each segment is traversed the other way (direction and turn negated, in reverse order),
        so the robot sweeps exactly the same poses: valid for robots that may reverse.
        """
        segs = []
        for sg in reversed(self.segments):
            if sg.kind is Kind.FREE:
                course = (sg.course or 0.0) + math.pi
                segs.append(sg._replace(turn=-sg.turn, course=_wrap1(course)))
            elif sg.kind is Kind.SPIN:
                segs.append(sg._replace(turn=-sg.turn))
            else:
                segs.append(sg._replace(direction=-sg.direction, turn=-sg.turn))
        return replace(self, start=self.end.copy(), end=self.start.copy(), segments=tuple(segs))

    def pieces(self, step: float) -> list[tuple[int, NDArray[np.float64]]]:
        """Per segment: its direction and its (K, 2) positions every ``step`` metres or finer."""
        out = []
        for i, seg in enumerate(self.segments):
            n = max(1, math.ceil((seg.length + abs(seg.turn)) / step))
            frac = np.linspace(0, 1, n + 1)
            pts = _advance(np.repeat(self._starts[i : i + 1], n + 1, 0), seg, frac)
            out.append((seg.direction, pts[:, :2]))
        return out

    def to_dict(self) -> dict[str, Any]:
        return {
            "start": self.start.tolist(),
            "end": self.end.tolist(),
            "word": self.word,
            "radius": self.radius,
            "length": self.length,
            "cost": self.cost,
            "segments": [s.to_dict() for s in self.segments],
        }


def reaching(path: LocalPath) -> LocalPath | None:
    """``path`` when its segments arrive at its end (:meth:`LocalPath.reaches_end`), else None."""
    return path if path.reaches_end() else None


def _wrap1(a: float) -> float:
    return a if -math.pi <= a < math.pi else (a + math.pi) % (2 * math.pi) - math.pi


def _advance1(p: tuple[float, ...], seg: Segment, f: float) -> tuple[float, float, float]:
    """One pose (x, y, theta) after the fraction ``f`` of ``seg``: the scalar :func:`_advance`."""
    d = seg.direction * seg.length * f
    phi = seg.turn * f
    if seg.kind is Kind.FREE:
        course = seg.course or 0.0
        return p[0] + d * math.cos(course), p[1] + d * math.sin(course), p[2] + phi
    half = phi / 2
    chord = d * (math.sin(half) / half if abs(half) > 1e-12 else 1.0)
    return p[0] + chord * math.cos(p[2] + half), p[1] + chord * math.sin(p[2] + half), p[2] + phi


def _scale(seg: Segment, f: float) -> Segment:
    return seg._replace(length=seg.length * f, turn=seg.turn * f)


def _advance(p0: NDArray[np.float64], seg: Segment, frac: NDArray[np.float64]) -> NDArray:
    """Poses (N, 3) reached from ``p0`` (N, 3) after the fraction ``frac`` (N,) of ``seg``."""
    d = seg.direction * seg.length * frac
    phi = seg.turn * frac
    out = np.empty((p0.shape[0], 3))
    if seg.kind is Kind.FREE:
        course = seg.course or 0.0
        out[:, 0] = p0[:, 0] + d * math.cos(course)
        out[:, 1] = p0[:, 1] + d * math.sin(course)
    else:
        # Chord of a constant-curvature arc: |chord| = d * sinc(phi / 2), along theta + phi / 2.
        chord = d * np.sinc(phi / (2 * np.pi))
        mid = p0[:, 2] + phi / 2
        out[:, 0] = p0[:, 0] + chord * np.cos(mid)
        out[:, 1] = p0[:, 1] + chord * np.sin(mid)
    out[:, 2] = p0[:, 2] + phi
    return out
