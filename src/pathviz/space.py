"""The planning space: the only object planners see (OMPL's SpaceInformation)."""

from __future__ import annotations

import math
from typing import Literal, overload

import numpy as np
from numpy.typing import NDArray

from pathviz._collide import FREE, UNSURE
from pathviz._motion import UNCHECKED
from pathviz.collision import Collision, CollisionChecker
from pathviz.models.base import RobotModel
from pathviz.steering.base import LocalPath
from pathviz.steering.fused import UNDECIDED, step_for

__all__ = ["PlanningSpace", "JACKKNIFE"]

JACKKNIFE = -2
"""Obstacle code of a :class:`Collision` where the trailer's hitch angle passes its limit."""

_BLOCK = 256
_COARSE = 8


class PlanningSpace:
    """Delegates to the robot model (metric, steering, sampling) and the collision checker.

    ``resolution`` is the collision-checking step: between consecutive checked poses of a motion
    no point of the robot moves more than ``resolution`` metres, so a collision is missed only where
    the robot would overlap an obstacle by less than ``resolution / 2``, and no obstacle wider than
    ``resolution`` can be crossed.
    """

    def __init__(self, model: RobotModel, checker: CollisionChecker, resolution: float,
                 rng: np.random.Generator) -> None:
        self.model = model
        self.checker = checker
        self.resolution = resolution
        self.rng = rng
        self.bounds = checker.bounds
        self.symmetric = model.symmetric
        self.exact_steering = model.exact_steering
        # Models with a limit on some state value along a motion (the trailer's jack-knife).
        self._beyond = getattr(model, "first_beyond", None)
        self.last_motion: NDArray[np.float64] | None = None
        self._block = np.empty((0, model.dim))
        self._next = 0
        # Dubins and Reeds-Shepp cars on the compiled checker: steer, cut, sample and check in one
        # call (pathviz._motion).
        self._step = (step_for(model, resolution)
                      if self._beyond is None and checker.compiled else None)
        self._kernel = checker.kernel or ()

    @property
    def checks(self) -> int:
        return self.checker.checks

    def distance(self, a: NDArray, b: NDArray) -> NDArray[np.float64]:
        return self.model.distance(a, b)

    def distance_to(self, a: NDArray, b: NDArray) -> NDArray[np.float64]:
        return self.model.distance_to(a, b)

    def lower_bound(self, a: NDArray, b: NDArray) -> NDArray[np.float64]:
        return self.model.lower_bound(a, b)

    def searcher(self, into: bool):  # type: ignore[no-untyped-def]
        return self.model.searcher(into)

    def steer(self, a: NDArray, b: NDArray) -> LocalPath | None:
        return self.model.steer(a, b)

    @property
    def obstacles(self) -> list[NDArray[np.float64]]:
        """The scene's polygons ((k, 2) vertices each), for planners that build on the geometry
        itself (the combinatorial ones)."""
        return self.checker.obstacles

    def is_valid(self, pose: NDArray) -> bool:
        if self._beyond is not None and self._beyond(pose[None, :]) is not None:
            return False
        return bool(self.checker.is_free(pose[None, :])[0])

    def propagate(self, pose: NDArray, length: float) -> LocalPath:
        """A random control driven ``length`` from ``pose`` (models that cannot steer exactly)."""
        return self.model.propagate(pose, self.rng, length)

    def connect(self, a: NDArray, b: NDArray, tolerance: float) -> LocalPath | None:
        """A local path from ``a`` to ``b`` (exact for most models; for the trailer one that
        arrives within ``tolerance`` of ``b``'s hitch angle, or None)."""
        connect = getattr(self.model, "connect", None)
        return self.model.steer(a, b) if connect is None else connect(a, b, tolerance)

    def carry(self, path: LocalPath) -> LocalPath:
        """``path`` with the model's further state (the trailer's hitch angle, from its start)
        integrated along it; other models' paths as they are."""
        carry = getattr(self.model, "carry", None)
        return path if carry is None else carry(path)  # type: ignore[no-any-return]

    def goal_error(self, pose: NDArray, goal: NDArray) -> tuple[float, ...]:
        """How far ``pose`` is from ``goal``: position (m), heading (rad) and any further values."""
        return self.model.goal_error(pose, goal)  # type: ignore[no-any-return,attr-defined]

    def check_motion(self, path: LocalPath, free_end: bool = False) -> Collision | None:
        """None when the whole motion is free, else the first collision (index into the samples).

        The motion's start is known to be free (a node it grows from) and is not checked again.
        With ``free_end`` it is the end that is known, and the start is checked: a goal tree grows
        by motions that start at the new pose and end at one of its nodes.
        """
        poses = path.sample(self.resolution, self.model.rho)
        self.last_motion = poses
        first = 0 if free_end else 1
        todo = poses[first : len(poses) - 1 + first]
        beyond = None if self._beyond is None else self._beyond(todo)
        if beyond is not None:
            # The hitch passes its limit there: only the poses before it can collide first.
            end = beyond + first
            hit = self._first_hit(poses[:end], todo[:beyond], first) if beyond else None
            return hit or Collision(end, JACKKNIFE)
        return self._first_hit(poses, todo, first)

    def steer_checked(self, a: NDArray, b: NDArray) -> tuple[LocalPath, Collision | None] | None:
        """The local path from ``a`` to ``b`` and its first collision (None when it is free), or
        None when steering gives no path: ``steer`` then ``check_motion``, in one compiled call
        for the cars."""
        step = self.extend_motion(a, b, math.inf, True, whole=True)
        return None if step is None else (step[0], step[2])

    @overload
    def extend_motion(self, a: NDArray, b: NDArray, limit: float, keep_start: bool,
                      whole: bool = ..., hit_path: Literal[True] = ...
                      ) -> tuple[LocalPath, bool, Collision | None] | None: ...

    @overload
    def extend_motion(self, a: NDArray, b: NDArray, limit: float, keep_start: bool,
                      whole: bool = ..., *, hit_path: bool
                      ) -> tuple[LocalPath | None, bool, Collision | None] | None: ...

    def extend_motion(self, a: NDArray, b: NDArray, limit: float, keep_start: bool,
                      whole: bool = False, hit_path: bool = True
                      ) -> tuple[LocalPath | None, bool, Collision | None] | None:
        """A tree's step: the local path from ``a`` to ``b`` cut to its first ``limit`` of cost
        (``keep_start``: a start tree's) or its last (a goal tree's), whether it was not cut,
        and its first collision; None when steering gives no path.

        The pose the cut path ends in (or, for a goal tree, starts from) is checked, the other
        end is the tree's node. Same answer as steer, prefix or suffix, then check_motion.
        With ``whole`` (a tree joining another) only a path within ``limit`` is checked, by
        ``check_motion(path)``; a longer one comes back unchecked (not reached, and its path
        not to be used). Without ``hit_path`` a motion that collides may come back without its
        path (None): a caller that only counts it saves building it (the cars' compiled step).
        """
        if self._step is not None:  # a car on the compiled checker: steer and check in one call
            first = 1 if keep_start or whole else 0
            fused = self._step.checked(a, b, limit, keep_start, first, whole, self._kernel,
                                       hit_path)
            if fused is None:
                return None
            if fused is not UNDECIDED:
                (path, reached, poses), index, code = fused
                if code == UNCHECKED:  # a join that does not reach
                    return path, False, None
                self.last_motion = poses
                if code != UNSURE:
                    self.checker.checks += min(index + 1, len(poses) - 1)
                    return path, reached, (None if code == FREE
                                           else Collision(index + first, code))
                todo = poses[first : len(poses) - 1 + first]
                return path, reached, self._first_hit(poses, todo, first)
        path = self.model.steer(a, b)
        if path is None:
            return None
        reached = path.cost <= limit
        if whole:
            return path, reached, self.check_motion(path) if reached else None
        if not reached:
            path = path.prefix(limit) if keep_start else path.suffix(limit)
        return path, reached, self.check_motion(path, free_end=not keep_start)

    def _first_hit(self, poses: NDArray[np.float64], todo: NDArray[np.float64],
                   first: int) -> Collision | None:
        if self.checker.compiled:
            # The compiled check stops at the first colliding pose: that is the index reported,
            # and a colliding motion costs only the poses up to it.
            hit = self.checker.first_collision(todo)
            return None if hit is None else Collision(hit.index + first, hit.obstacle)
        if len(poses) > 2 * _COARSE:
            # Every _COARSE-th pose first: a colliding motion is usually rejected for a fraction
            # of the work (OMPL checks in bisection order for the same reason).
            coarse = self.checker.first_collision(poses[_COARSE::_COARSE])
            if coarse is not None:
                return Collision((coarse.index + 1) * _COARSE, coarse.obstacle)
        hit = self.checker.first_collision(todo)
        return None if hit is None else Collision(hit.index + first, hit.obstacle)

    def sample(self) -> NDArray[np.float64]:
        """One pose uniform over the workspace (drawn in blocks for speed)."""
        if self._next >= len(self._block):
            self._block = self.model.sample_uniform(self.rng, self.bounds, _BLOCK)
            self._next = 0
        self._next += 1
        return self._block[self._next - 1].copy()

    def sample_informed(self, start: NDArray, goal: NDArray, cost: float,
                        tries: int = 100) -> NDArray[np.float64]:
        """One pose uniform over those a path from ``start`` to ``goal`` cheaper than ``cost``
        could pass through, any heading (informed sampling: Gammell, Srinivasa and Barfoot 2014).

        Every model's cost is at least the straight-line distance of the positions, so such a
        pose lies in the ellipse with foci at the start and goal positions whose distances to
        them sum to less than ``cost``. Drawn uniformly from the ellipse when it is the smaller
        region (then kept if inside the bounds), else from the bounds (kept if inside the
        ellipse); after ``tries`` misses, or without a finite cost, uniform as :meth:`sample`.
        """
        sx, sy, gx, gy = float(start[0]), float(start[1]), float(goal[0]), float(goal[1])
        focal = math.hypot(gx - sx, gy - sy)
        q = self.sample()
        if not math.isfinite(cost) or cost <= focal:
            return q
        a = cost / 2
        b = math.sqrt(a * a - focal * focal / 4)
        cx, cy = (sx + gx) / 2, (sy + gy) / 2
        c, s = ((gx - sx) / focal, (gy - sy) / focal) if focal > 0 else (1.0, 0.0)
        xmin, ymin, xmax, ymax = (float(v) for v in self.bounds)
        from_ellipse = math.pi * a * b < (xmax - xmin) * (ymax - ymin)
        for _ in range(tries):
            if from_ellipse:
                r, t = math.sqrt(self.rng.random()), self.rng.uniform(-math.pi, math.pi)
                ex, ey = a * r * math.cos(t), b * r * math.sin(t)
                x, y = cx + c * ex - s * ey, cy + s * ex + c * ey
                if xmin <= x <= xmax and ymin <= y <= ymax:
                    q[0], q[1] = x, y
                    return q
            else:
                if math.hypot(q[0] - sx, q[1] - sy) + math.hypot(q[0] - gx, q[1] - gy) < cost:
                    return q
                q = self.sample()
        return self.sample()

    def sample_free(self, n: int, max_tries: int = 50,
                    informed: tuple[NDArray, NDArray, float] | None = None
                    ) -> NDArray[np.float64]:
        """Up to ``n`` collision-free poses (fewer only if the free space is tiny); with
        ``informed`` (start, goal, cost), poses as :meth:`sample_informed` draws them."""
        out: list[NDArray[np.float64]] = []
        have = 0
        for _ in range(max_tries):
            m = max(2 * (n - have), 16)
            batch = (self.model.sample_uniform(self.rng, self.bounds, m) if informed is None
                     else np.array([self.sample_informed(*informed) for _ in range(m)]))
            free = batch[self.checker.is_free(batch)]
            out.append(free[: n - have])
            have += len(out[-1])
            if have >= n:
                break
        return np.concatenate(out) if out else np.empty((0, self.model.dim))

    def sample_near(self, center: NDArray, radius: float) -> NDArray[np.float64]:
        """A pose uniform in the disc of ``radius`` around ``center``, with any heading."""
        r = radius * np.sqrt(self.rng.random())
        a = self.rng.uniform(-np.pi, np.pi)
        q = self.model.sample_uniform(self.rng, self.bounds, 1)[0]
        q[0] = np.clip(center[0] + r * np.cos(a), self.bounds[0], self.bounds[2])
        q[1] = np.clip(center[1] + r * np.sin(a), self.bounds[1], self.bounds[3])
        return q

    def sample_path(self, path: LocalPath) -> NDArray[np.float64]:
        return path.sample(self.resolution, self.model.rho)
