"""An independent check of planned paths, written apart from pathviz's own code.

A path is read in the wire format of docs/protocol.md (local paths made of constant-curvature
segments, and the poses the planner checked), driven from the scenario's start with circle-centre
formulas, and its footprint tested with shapely. Nothing here calls pathviz's sampling, steering
or collision checking. :func:`path_problems` lists what is wrong with a solution: an empty list is
a valid path.

What "free" means follows the library's stated guarantee (``PlanningSpace``): no footprint point
moves more than ``resolution`` between consecutive checked poses, and every checked pose is free
(touching an obstacle is a collision). Then a collision can be missed only where the robot would
overlap an obstacle by less than ``resolution / 2``. So the checked poses are tested exactly, and
the poses in between, sampled four times finer, must not overlap an obstacle (or leave the bounds)
by ``resolution / 2`` or more: the footprint against the obstacles shrunk by that much, and the
footprint shrunk by that much against the obstacles.

Trailer paths are checked by ``pathcheck_trailer`` (:func:`path_problems` hands them over): the
hitch angle is integrated there from the car's motion, and both bodies are tested.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

__all__ = ["Robot", "Seg", "drive", "vertex_motion", "motion_problems", "edge_problems",
           "path_problems", "density_problems", "collides", "wrap"]

POS_TOL = 1e-6  # metres, after integrating a few hundred segments
ANG_TOL = 1e-6  # radians
KINDS = {"holonomic": "SLRTH", "diff_drive": "ST", "dubins": "SLR", "reeds_shepp": "SLR"}


def wrap(a: Any) -> Any:
    """Angles to [-pi, pi)."""
    return np.mod(np.asarray(a, dtype=float) + math.pi, 2 * math.pi) - math.pi


@dataclass(frozen=True)
class Robot:
    model: str
    footprint: np.ndarray
    turning_radius: float | None = None

    @classmethod
    def of(cls, scenario: Any) -> Robot:
        spec = scenario.robot
        if spec.model not in KINDS:
            raise ValueError(f"no {spec.model!r} robot here: trailer paths (hitch angles) are "
                         "checked by pathcheck_trailer")
        radius = spec.turning_radius if spec.model in ("dubins", "reeds_shepp") else None
        return cls(spec.model, np.array(spec.footprint, dtype=float), radius)


@dataclass(frozen=True)
class Seg:
    kind: str
    length: float
    direction: int
    turn: float
    course: float | None = None

    @classmethod
    def of(cls, d: Mapping[str, Any]) -> Seg:
        return cls(d["kind"], float(d["length"]), int(d["direction"]), float(d["turn"]),
                   None if d.get("course") is None else float(d["course"]))


def _segs(path: Mapping[str, Any]) -> list[Seg]:
    return [Seg.of(s) for s in path["segments"]]


def drive(pose: Sequence[float], seg: Seg, f: Any) -> np.ndarray:
    """Poses (N, 3) after the fractions ``f`` (N,) of ``seg`` from ``pose``, headings unwrapped.

    Arcs turn about the centre at signed distance R = d / turn to the left of the heading:
    x = cx + R sin(th), y = cy - R cos(th), the differences taken as products of sines.
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    x0, y0, t0 = (float(v) for v in pose[:3])
    d = seg.direction * seg.length
    phi = seg.turn * f
    out = np.empty((f.size, 3))
    if seg.kind == "H":
        out[:, 0] = x0 + d * f * math.cos(seg.course or 0.0)
        out[:, 1] = y0 + d * f * math.sin(seg.course or 0.0)
    elif seg.turn == 0.0:
        out[:, 0] = x0 + d * f * math.cos(t0)
        out[:, 1] = y0 + d * f * math.sin(t0)
    else:
        k = 2.0 * (d / seg.turn) * np.sin(phi / 2)  # R (sin(t0 + phi) - sin t0) = k cos(t0 + phi/2)
        out[:, 0] = x0 + k * np.cos(t0 + phi / 2)
        out[:, 1] = y0 + k * np.sin(t0 + phi / 2)
    out[:, 2] = t0 + phi
    return out


def vertex_motion(seg: Seg, footprint: np.ndarray) -> np.ndarray:
    """How far each footprint vertex travels over the whole segment (M,), metres.

    Exact for S, L, R and T (every point turns about one centre); for H the bound
    ``length + |p| |turn|``. A footprint's farthest-moving point is a vertex (the distance to the
    centre is convex), and motion grows linearly along a segment.
    """
    px, py = footprint[:, 0], footprint[:, 1]
    if seg.kind == "H":
        return seg.length + np.hypot(px, py) * abs(seg.turn)
    if seg.turn == 0.0:
        return np.full(len(footprint), seg.length)
    r = seg.direction * seg.length / seg.turn  # centre at (0, r) in the body frame
    return np.hypot(px, py - r) * abs(seg.turn)


def motion_problems(robot: Robot, path: Mapping[str, Any], where: str = "path") -> list[str]:
    """What the robot cannot drive in ``path``: kinds, directions, sideways motion, curvature."""
    out = []
    allowed = KINDS[robot.model]
    for j, s in enumerate(_segs(path)):
        at = f"{where} segment {j} ({s.kind})"
        if not all(map(math.isfinite, (s.length, s.turn))) or s.length < 0:
            out.append(f"{at}: bad numbers length={s.length} turn={s.turn}")
        if s.direction not in (1, -1):
            out.append(f"{at}: direction {s.direction}")
        if s.kind not in allowed:
            out.append(f"{at}: a {robot.model} robot cannot drive {s.kind} segments")
        if s.kind == "S" and abs(s.turn) > 1e-12:
            out.append(f"{at}: a straight segment turns by {s.turn}")
        if s.kind == "T" and s.length > 1e-12:
            out.append(f"{at}: a turn on the spot moves {s.length} m")
        left = (s.kind == "L") == (s.direction > 0)  # turns left in the world
        if s.kind in "LR" and s.turn != 0.0 and (s.turn > 0) != left:
            out.append(f"{at}: turn {s.turn} does not match the kind and direction")
        if s.kind == "H" and s.length > 0 and s.course is None:
            out.append(f"{at}: H segment without a course")
        if robot.model == "dubins" and s.direction < 0 and s.length > 0:
            out.append(f"{at}: a Dubins car reverses {s.length} m")
        r = robot.turning_radius
        if r and abs(s.turn) > s.length / r * (1 + 1e-9) + 1e-12:
            out.append(f"{at}: curvature {abs(s.turn) / max(s.length, 1e-300):.6g} above "
                       f"1/r = {1 / r:.6g}")
    return out


def _close(p: Sequence[float], q: Sequence[float], tol: float = POS_TOL) -> bool:
    return (math.hypot(p[0] - q[0], p[1] - q[1]) <= tol
            and abs(float(wrap(p[2] - q[2]))) <= ANG_TOL)


def _chain(start: Sequence[float], paths: Sequence[Mapping[str, Any]]
           ) -> tuple[list[tuple[np.ndarray, Seg]], np.ndarray, list[str]]:
    """Drive every segment from ``start``: (pose before, segment) pairs, the end, and the joins
    where a local path's declared start or end disagrees with the integration."""
    pose = np.array(start[:3], dtype=float)
    chain, out = [], []
    for k, p in enumerate(paths):
        if not _close(p["start"], pose):
            out.append(f"local path {k} starts at {list(p['start'])}, the motion so far ends at "
                       f"{pose.round(6).tolist()}")
        for s in _segs(p):
            chain.append((pose, s))
            pose = drive(pose, s, 1.0)[0]
        if not _close(p["end"], pose):
            out.append(f"local path {k} says it ends at {list(p['end'])}, its segments reach "
                       f"{pose.round(6).tolist()}")
    return chain, pose, out


def edge_problems(robot: Robot, path: Mapping[str, Any], frm: Sequence[float],
                  to: Sequence[float], where: str = "edge") -> list[str]:
    """What is wrong with ``path`` as a motion the robot drives from pose ``frm`` to pose ``to``."""
    _, end, out = _chain(frm, [path])
    if not _close(end, to):
        out.append(f"{where} ends at {end.round(6).tolist()}, not at {list(to)}")
    return [f"{where}: {m}" for m in out] + motion_problems(robot, path, where)


def _fractions(p0: np.ndarray, s: Seg, q: Sequence[float]) -> list[float]:
    """Candidate fractions of segment ``s`` (from ``p0``) at which the robot may be at ``q``."""
    if s.length > 0 and (s.kind in "SH" or s.turn == 0.0):
        ang = (s.course or 0.0) if s.kind == "H" else p0[2]
        return [((q[0] - p0[0]) * math.cos(ang) + (q[1] - p0[1]) * math.sin(ang))
                / (s.direction * s.length)]
    if s.turn != 0.0:
        base = float(wrap(q[2] - p0[2]))
        return sorted((base + 2 * math.pi * k) / s.turn for k in range(-4, 5))
    return [1.0, 0.0]  # a segment that does not move: the robot is there all along


def _locate(chain: list[tuple[np.ndarray, Seg]], poses: np.ndarray, start: Sequence[float]
            ) -> tuple[list[float], str]:
    """Each pose's place along the chain (segment index + fraction), in order, or a problem.

    A chain without segments stays at ``start``."""
    at: list[float] = []
    i, f = 0, 0.0
    for n, q in enumerate(poses):
        found = None if chain or not _close(start, q) else (0, 0.0)
        for j in range(i, len(chain)):
            p0, s = chain[j]
            # candidates clipped into the segment (and not behind the last pose): rounding may
            # put one a hair outside; of those that match, the closest
            g = np.clip(_fractions(p0, s, q), f if j == i else 0.0, 1.0)
            at_g = drive(p0, s, g)
            err = np.hypot(at_g[:, 0] - q[0], at_g[:, 1] - q[1]) / (1 + s.length)
            ang = np.abs(wrap(at_g[:, 2] - q[2]))
            ok = np.flatnonzero((err <= 1e-7) & (ang <= ANG_TOL))
            if ok.size:
                best = ok[np.argmin(err[ok] + ang[ok])]
                found = (j, float(g[best]))
                break
        if found is None:
            return at, f"checked pose {n} {np.round(q, 6).tolist()} is not on the path (in order)"
        i, f = found
        at.append(i + f)
    return at, ""


def _gaps(chain: list[tuple[np.ndarray, Seg]], robot: Robot, at: list[float],
          resolution: float) -> list[str]:
    """Footprint motion between consecutive located poses must stay within ``resolution``."""
    moves = np.array([vertex_motion(s, robot.footprint) for _, s in chain]
                     ).reshape(len(chain), len(robot.footprint))
    cum = np.vstack([np.zeros(moves.shape[1]), np.cumsum(moves, axis=0)])

    def travelled(t: float) -> np.ndarray:
        j = min(int(t), len(chain) - 1)
        return cum[j] + (t - j) * moves[j] if chain else cum[0]

    out = []
    for n in range(1, len(at)):
        step = float(np.max(travelled(at[n]) - travelled(at[n - 1])))
        if step > resolution * (1 + 1e-9) + POS_TOL:
            out.append(f"between checked poses {n - 1} and {n} a footprint point moves "
                       f"{step:.4g} m > resolution {resolution:g}")
    return out


class _World:
    def __init__(self, scenario: Any, slack: float) -> None:
        self.bounds = np.array(scenario.bounds, dtype=float)
        self.slack = slack
        polys = [shapely.Polygon(o) for o in scenario.obstacles]
        self.union = shapely.union_all(polys) if polys else shapely.Polygon()
        self.eroded = self.union.buffer(-slack)
        shapely.prepare(self.union)
        shapely.prepare(self.eroded)


def _placed(poses: np.ndarray, pts: np.ndarray) -> np.ndarray:
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    return np.stack([poses[:, :1] + c * pts[:, 0] - s * pts[:, 1],
                     poses[:, 1:2] + s * pts[:, 0] + c * pts[:, 1]], axis=-1)


def collides(scenario: Any, footprint: np.ndarray, poses: np.ndarray, slack: float = 0.0
             ) -> np.ndarray:
    """Per pose: whether the footprint leaves the bounds or meets an obstacle (touching counts).

    With ``slack`` > 0, only by ``slack`` or more: out of the bounds grown by ``slack``, into
    the obstacles shrunk by it, or obstacles into the footprint shrunk by it.
    """
    w = scenario if isinstance(scenario, _World) else _World(scenario, slack)
    poses = np.atleast_2d(np.asarray(poses, dtype=float))
    world = _placed(poses, footprint)
    lo, hi = w.bounds[:2] - w.slack, w.bounds[2:] + w.slack
    out = ((world < lo) | (world > hi)).any(axis=(1, 2))
    polys = shapely.polygons(world)
    if w.slack == 0:
        return out | shapely.intersects(w.union, polys)
    out |= shapely.intersects(w.eroded, polys)
    inner = shapely.Polygon(footprint).buffer(-w.slack, join_style="mitre")
    if not inner.is_empty and inner.geom_type == "Polygon":
        ring = np.asarray(inner.exterior.coords)[:-1]
        out |= shapely.intersects(w.union, shapely.polygons(_placed(poses, ring)))
    return out


def _fine(chain: list[tuple[np.ndarray, Seg]], robot: Robot, step: float
          ) -> tuple[np.ndarray, list[tuple[int, float]]]:
    rows, where = [], []
    for j, (p0, s) in enumerate(chain):
        n = max(1, math.ceil(float(np.max(vertex_motion(s, robot.footprint))) / step))
        f = np.linspace(0.0, 1.0, n + 1)
        rows.append(drive(p0, s, f))
        where += [(j, float(g)) for g in f]
    return (np.concatenate(rows) if rows else np.empty((0, 3))), where


def path_problems(scenario: Any, solution: Mapping[str, Any], resolution: float) -> list[str]:
    """Everything wrong with ``solution`` (``segments``: local paths, ``poses``: checked poses)."""
    if scenario.robot.model == "trailer":
        from pathcheck_trailer import trailer_problems

        return trailer_problems(scenario, dict(solution), resolution)
    robot = Robot.of(scenario)
    paths = solution["segments"]
    out = [m for k, p in enumerate(paths) for m in motion_problems(robot, p, f"local path {k}")]
    chain, end, joins = _chain(scenario.start, paths)
    out += joins
    if not _close(end, scenario.goal):
        out.append(f"the path ends at {end.round(6).tolist()}, the goal is {list(scenario.goal)}")
    checked = np.asarray(solution["poses"], dtype=float).reshape(-1, 3)
    if len(checked) < 2 or not (_close(checked[0], scenario.start)
                                and _close(checked[-1], scenario.goal)):
        out.append("the checked poses do not run from the start to the goal")
    at, lost = _locate(chain, checked, scenario.start)
    out += [lost] if lost else _gaps(chain, robot, at, resolution)
    hit = np.flatnonzero(collides(scenario, robot.footprint, checked))
    if hit.size:
        out.append(f"checked pose {hit[0]} {checked[hit[0]].round(6).tolist()} collides")
    fine, where = _fine(chain, robot, resolution / 4)
    deep = np.flatnonzero(collides(_World(scenario, resolution / 2), robot.footprint, fine))
    if deep.size:
        j, g = where[deep[0]]
        out.append(f"segment {j} at fraction {g:.4f} {fine[deep[0]].round(4).tolist()} overlaps "
                   f"an obstacle or the bounds' edge by {resolution / 2:g} m or more")
    return out


def density_problems(robot: Robot, path: Mapping[str, Any], poses: np.ndarray,
                     resolution: float) -> list[str]:
    """Whether ``poses`` (in order, the start of ``path`` implied) cover ``path`` densely."""
    chain, end, out = _chain(path["start"], [path])
    at, lost = _locate(chain, np.asarray(poses, dtype=float).reshape(-1, 3)[:, :3], path["start"])
    if lost:
        return out + [lost]
    at = [0.0] + at
    if _gaps(chain, robot, [at[-1], float(len(chain))], POS_TOL):
        out.append(f"the poses stop short of the end, at {at[-1]:.4f} of {len(chain)} segments")
    return out + _gaps(chain, robot, at, resolution)
