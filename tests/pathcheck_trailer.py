"""The independent path check for the car with a trailer (see pathcheck.py), apart from pathviz.

The car's motion is driven from the wire format as for every car (:func:`pathcheck.drive`). The
hitch angle is integrated here from that motion with classical Runge-Kutta (4th order) in steps
of at most ``STEP`` metres of the rear axle, from the scenario's start angle, using the trailer
kinematics of the scenario format's README (the trailer heading theta1 obeys
dtheta1/ds = (sin(theta - theta1) - a k cos(theta - theta1)) / d). The error of that integration
is far below ``HITCH_TOL``. A path is valid when:

- the car's motion is drivable and joined (as for the Reeds-Shepp car), and ends in the goal region;
- every checked pose lies on the motion, and its hitch angle (and each local path's start and
  end angle) matches the integrated one within ``HITCH_TOL``;
- the integrated hitch angle stays within ``max_hitch_angle`` at every fine step;
- at every checked pose both bodies are free (shapely, touching is a collision), and in between,
  sampled finely, neither overlaps an obstacle by ``resolution / 2`` or more;
- between consecutive checked poses no vertex of either body travels more than ``resolution``
  (measured along the fine steps).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from pathcheck import (
    Robot,
    Seg,
    _chain,
    _locate,
    _World,
    collides,
    drive,
    motion_problems,
    wrap,
)

__all__ = ["trailer_problems", "trailer_poses", "integrate_hitch", "motion_problems_of",
           "bodies_collide", "trailer_event_problems", "HITCH_TOL", "STEP"]

HITCH_TOL = 0.01  # radians
STEP = 0.01  # metres of rear-axle travel per Runge-Kutta step


def trailer_poses(poses: np.ndarray, a: float, d: float) -> np.ndarray:
    """Trailer axle poses (x, y, theta1) of car poses (N, 4): hitch a behind the rear axle."""
    th, th1 = poses[:, 2], poses[:, 2] - poses[:, 3]
    return np.stack([poses[:, 0] - a * np.cos(th) - d * np.cos(th1),
                     poses[:, 1] - a * np.sin(th) - d * np.sin(th1), th1], axis=1)


def integrate_hitch(phi0: float, seg: Seg, fractions: np.ndarray, a: float, d: float,
                    step: float = STEP) -> np.ndarray:
    """Hitch angles at increasing ``fractions`` of ``seg`` (RK4 on the hitch ODE in s)."""
    ds_total = seg.direction * seg.length
    k = seg.turn / ds_total if seg.length > 0 else 0.0

    def rate(phi: float) -> float:  # dphi/ds = dtheta/ds - dtheta1/ds
        return k - (math.sin(phi) - a * k * math.cos(phi)) / d

    out, phi, at = [], phi0, 0.0
    for f in fractions:
        span = (f - at) * ds_total
        n = max(1, math.ceil(abs(span) / step))
        h = span / n
        for _ in range(n):
            k1 = rate(phi)
            k2 = rate(phi + h / 2 * k1)
            k3 = rate(phi + h / 2 * k2)
            k4 = rate(phi + h * k3)
            phi += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(phi)
        at = f
    return np.array(out)


def _fine(chain: list, spec: Any, step: float, where: list[float]
          ) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Fine poses (x, y, theta, hitch) along the chain, their chain parameter, and the hitch
    angle integrated at each parameter in ``where`` (in order)."""
    rows, params, at_where = [], [], []
    phi = float(spec.start[3])
    want = iter(sorted(where))
    nxt = next(want, None)
    for j, (p0, s) in enumerate(chain):
        k = abs(s.turn) / s.length if s.length > 0 else 0.0
        swing = k + math.hypot(1.0, spec.a * k) / spec.d  # bounds the trailer's turning rate
        n = max(1, math.ceil(s.length * (1 + spec.reach * swing) / step))
        grid = set(np.linspace(0.0, 1.0, n + 1).tolist())
        mine = []
        while nxt is not None and nxt <= j + 1 and (nxt < j + 1 or j == len(chain) - 1):
            mine.append(nxt - j)
            nxt = next(want, None)
        f = np.array(sorted(grid | set(mine)))
        hitch = integrate_hitch(phi, s, f, spec.a, spec.d)
        car = drive(p0, s, f)
        rows.append(np.column_stack([car, hitch]))
        params += (j + f).tolist()
        lookup = dict(zip(f.tolist(), hitch.tolist(), strict=True))
        at_where += [lookup[m] for m in mine]
        phi = float(hitch[-1])
    fine = np.concatenate(rows) if rows else np.empty((0, 4))
    return fine, np.array(params), at_where


def trailer_problems(scenario: Any, solution: dict[str, Any], resolution: float,
                     goal_tol: tuple[float, float, float] = (0.5, 0.1, 0.1)) -> list[str]:
    """Everything wrong with a trailer ``solution`` (module docstring); [] for a valid path."""
    spec = _Spec(scenario)
    car = Robot("reeds_shepp", spec.car, spec.r)
    paths = solution["segments"]
    out = [m for k, p in enumerate(paths) for m in motion_problems(car, p, f"local path {k}")]
    chain, end, joins = _chain(scenario.start, paths)
    out += joins
    checked = np.asarray(solution["poses"], dtype=float).reshape(-1, 4)
    at, lost = _locate(chain, checked[:, :3], scenario.start)
    if lost:
        return out + [lost]
    fine, params, hitch_at = _fine(chain, spec, resolution / 4, at)
    miss = np.abs(wrap(np.array(hitch_at) - checked[:, 3]))  # ``at`` is in order
    if miss.size and miss.max() > HITCH_TOL:
        i = int(np.argmax(miss))
        out.append(f"checked pose {i}: hitch angle off the integrated one by {miss[i]:.4g} rad")
    beyond = np.flatnonzero(np.abs(fine[:, 3]) > spec.limit + 1e-9)
    if beyond.size:
        out.append(f"the hitch angle reaches {fine[beyond[0], 3]:.4f} rad, beyond the limit "
                   f"{spec.limit:g}, at chain parameter {params[beyond[0]]:.4f}")
    final = fine[-1] if len(fine) else np.array(scenario.start, dtype=float)
    goal = np.asarray(scenario.goal, dtype=float)
    err = (math.hypot(final[0] - goal[0], final[1] - goal[1]),
           abs(float(wrap(final[2] - goal[2]))), abs(float(wrap(final[3] - goal[3]))))
    if any(e > t + 1e-9 for e, t in zip(err, goal_tol, strict=True)):
        out.append(f"the path ends at {np.round(final, 4).tolist()}, outside the goal region "
                   f"(off by {np.round(err, 4).tolist()})")
    first = checked[0] - np.asarray(scenario.start, dtype=float) if len(checked) else None
    if first is None or len(checked) < 2 or np.abs(wrap(first)).max() > 1e-6:
        out.append("the checked poses do not run from the start")
    out += _bodies(scenario, spec, checked, fine, resolution)
    out += _travel(spec, fine, params, at, resolution)
    return out


class _Spec:
    def __init__(self, scenario: Any) -> None:
        r = scenario.robot
        t = r.trailer
        self.car = np.array(r.footprint, dtype=float)
        self.trailer = np.array(t.footprint, dtype=float)
        self.r = float(r.turning_radius)
        self.a, self.d = float(t.hitch_offset), float(t.hitch_length)
        self.limit = float(t.max_hitch_angle)
        self.start = np.asarray(scenario.start, dtype=float)
        # every point of either body lies within ``reach`` of the rear axle
        behind = np.hypot(self.trailer[:, 0] - self.d, self.trailer[:, 1]).max()
        self.reach = float(np.hypot(*self.car.T).max() + self.a + behind)


def _bodies(scenario: Any, spec: _Spec, checked: np.ndarray, fine: np.ndarray,
            resolution: float) -> list[str]:
    out = []
    deep = _World(scenario, resolution / 2)
    for name, fp, place in (("car", spec.car, lambda p: p[:, :3]),
                            ("trailer", spec.trailer, lambda p: trailer_poses(p, spec.a, spec.d))):
        hit = np.flatnonzero(collides(scenario, fp, place(checked)))
        if hit.size:
            out.append(f"the {name} collides at checked pose {hit[0]}")
        bad = np.flatnonzero(collides(deep, fp, place(fine)))
        if bad.size:
            out.append(f"the {name} overlaps an obstacle or the bounds' edge by {resolution / 2:g} "
                       f"m or more at {np.round(fine[bad[0]], 4).tolist()}")
    return out


def _travel(spec: _Spec, fine: np.ndarray, params: np.ndarray, at: list[float],
            resolution: float) -> list[str]:
    """Vertex travel of both bodies between consecutive checked poses, along the fine steps."""
    if len(fine) < 2:
        return []
    moved = []
    for fp, poses in ((spec.car, fine[:, :3]), (spec.trailer, trailer_poses(fine, spec.a, spec.d))):
        c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
        pts = np.stack([poses[:, :1] + c * fp[:, 0] - s * fp[:, 1],
                        poses[:, 1:2] + s * fp[:, 0] + c * fp[:, 1]], axis=-1)
        moved.append(np.hypot(*np.moveaxis(np.diff(pts, axis=0), -1, 0)))
    cum = np.vstack([np.zeros((1, sum(m.shape[1] for m in moved))),
                     np.cumsum(np.hstack(moved), axis=0)])
    idx = np.searchsorted(params, np.asarray(at) - 1e-12)
    idx = np.clip(idx, 0, len(params) - 1)
    steps = np.diff(cum[idx], axis=0).max(axis=1) if len(idx) > 1 else np.zeros(0)
    bad = np.flatnonzero(steps > resolution * (1 + 1e-6) + 1e-6)
    if bad.size:
        return [f"between checked poses {bad[0]} and {bad[0] + 1} a body point moves "
                f"{steps[bad[0]]:.4g} m > resolution {resolution:g}"]
    return []


def motion_problems_of(scenario: Any, path: dict[str, Any], frm: np.ndarray, to: np.ndarray,
                       where: str) -> list[str]:
    """A reported trailer motion from pose ``frm`` to pose ``to`` (4 values each): drivable,
    joined in position and heading, and its hitch angle integrated from ``frm`` arrives at
    ``to``'s within ``HITCH_TOL``."""
    spec = _Spec(scenario)
    car = Robot("reeds_shepp", spec.car, spec.r)
    _, end, out = _chain(frm, [path])
    out = [f"{where}: {m}" for m in out] + motion_problems(car, path, where)
    if math.hypot(end[0] - to[0], end[1] - to[1]) > 1e-6 or abs(float(wrap(end[2] - to[2]))) > 1e-6:
        out.append(f"{where} ends at {np.round(end, 6).tolist()}, not at {list(to)}")
    phi = float(frm[3])
    for s in (Seg.of(d) for d in path["segments"]):
        phi = float(integrate_hitch(phi, s, np.array([1.0]), spec.a, spec.d)[0])
    if abs(float(wrap(phi - to[3]))) > HITCH_TOL:
        out.append(f"{where}: the hitch angle arrives at {phi:.4f}, the pose says {to[3]:.4f}")
    return out


def bodies_collide(scenario: Any, poses: np.ndarray) -> np.ndarray:
    """Per pose (N, 4): whether the car or the trailer leaves the bounds or meets an obstacle."""
    spec = _Spec(scenario)
    poses = np.atleast_2d(np.asarray(poses, dtype=float))
    return (collides(scenario, spec.car, poses[:, :3])
            | collides(scenario, spec.trailer, trailer_poses(poses, spec.a, spec.d)))


def trailer_event_problems(scenario: Any, events: list[Any]) -> list[str]:
    """Every node's motion drivable from its parent (hitch included); nodes free; every
    jack-knife rejection really past the limit."""
    poses: dict[tuple[int, int], np.ndarray] = {}
    out: list[str] = []
    limit = scenario.robot.trailer.max_hitch_angle
    for e in events:
        if e.type == "node":
            assert len(e.pose) == 4
            poses[int(e.tree), e.id] = e.pose
            if e.parent is not None and e.path is not None:
                ends = (poses[int(e.tree), e.parent], e.pose)
                frm, to = ends[::-1] if int(e.tree) == 1 else ends  # goal tree: into the node
                out += motion_problems_of(scenario, e.path.to_dict(), frm, to,
                                          f"node {e.tree}:{e.id}")
        elif e.type == "rejected" and e.obstacle == -2:  # the hitch passed its limit
            if abs(e.where[3]) <= limit:
                out.append(f"a jack-knife rejection at hitch {e.where[3]:.4f} within the limit")
    if bodies_collide(scenario, np.array(list(poses.values()))).any():
        out.append("a node collides")
    return out
