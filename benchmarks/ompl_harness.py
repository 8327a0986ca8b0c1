"""OMPL (Python bindings, 2.0.1) set up for a pathviz scenario the way a careful Python user would.

The validity checker places the footprint's vertices in plain Python (one cosine and sine per
state), tests the bounds on those vertices (the bounds are convex, so that is exact), and makes
one ``intersects`` call (the placed footprint made by ``shapely.polygons``, the fastest of
shapely's constructors here) against the union of the obstacles, prepared once per scene.
Everything else is OMPL's default: the state space's own distance and interpolation, the default
validity checking resolution, the planners' default parameters (range and so on, chosen by
``setup()``). An OMPL path counts only when it is an exact solution and pathviz's checker, driving
pathviz's steering between consecutive states, finds it free every 0.05 (``recheck``).
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
import shapely
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou
from shapely.geometry import Polygon

from pathviz.geometry.se2 import circumscribed_radius
from pathviz.run import setup
from pathviz.scenario import Scenario

__all__ = ["OmplScene", "PLANNERS", "OPTIMAL", "RECHECK_RESOLUTION"]

PLANNERS: dict[str, Any] = {"RRT": og.RRT, "RRTConnect": og.RRTConnect, "PRM": og.PRM,
                            "KPIECE1": og.KPIECE1, "RRTstar": og.RRTstar, "PRMstar": og.PRMstar}
OPTIMAL = ("RRTstar", "PRMstar")
"""Asymptotically optimal planners: solved with the path-length objective and a cost threshold of
zero, which no path meets, so they use the whole time limit improving the path."""
RECHECK_RESOLUTION = 0.05


class OmplScene:
    """One scenario as an OMPL problem: state space, validity checker, start and goal."""

    def __init__(self, sc: Scenario, same_cost: bool = False) -> None:
        """``same_cost``: for the holonomic robot, weigh rotation in OMPL's SE(2) distance as
        pathviz's cost does (by the robot's circumscribed radius, metres per radian; OMPL's
        default is 0.5), so that optimising planners on both sides minimise the same cost."""
        self.scenario = sc
        t0 = time.perf_counter()
        robot = sc.robot
        if robot.model == "holonomic":
            self.space = ob.SE2StateSpace()
            if same_cost:
                self.space.setSubspaceWeight(1, float(circumscribed_radius(
                    np.asarray(robot.footprint, dtype=float))))
        elif robot.model == "dubins":
            self.space = ob.DubinsStateSpace(robot.turning_radius)
        elif robot.model == "reeds_shepp":
            self.space = ob.ReedsSheppStateSpace(robot.turning_radius)
        else:
            raise ValueError(f"no OMPL state space for {robot.model!r}")
        xmin, ymin, xmax, ymax = sc.bounds
        b = ob.RealVectorBounds(2)
        b.setLow(0, xmin)
        b.setHigh(0, xmax)
        b.setLow(1, ymin)
        b.setHigh(1, ymax)
        self.space.setBounds(b)
        self.box = (xmin, ymin, xmax, ymax)
        self.footprint = [(float(x), float(y)) for x, y in robot.footprint]
        polys = [Polygon(p) for p in sc.obstacles]
        self.union = shapely.union_all(polys) if polys else None
        if self.union is not None:
            shapely.prepare(self.union)
        self.setup_s = time.perf_counter() - t0  # what the user builds once per scene
        self._pv = None
        self.last_poses: np.ndarray | None = None

    def is_valid(self, state: Any) -> bool:
        x, y, yaw = state.getX(), state.getY(), state.getYaw()
        c, s = math.cos(yaw), math.sin(yaw)
        pts = [(x + c * px - s * py, y + s * px + c * py) for px, py in self.footprint]
        xmin, ymin, xmax, ymax = self.box
        for wx, wy in pts:
            if wx < xmin or wx > xmax or wy < ymin or wy > ymax:
                return False
        return self.union is None or not self.union.intersects(shapely.polygons(pts))

    def checker_cost(self, n: int = 20000) -> float:
        """Seconds per call of :meth:`is_valid` on uniformly sampled states."""
        sampler = self.space.allocDefaultStateSampler()
        states = []
        for _ in range(n):
            s = self.space.allocState()
            sampler.sampleUniform(s)
            states.append(s)
        t0 = time.perf_counter()
        for s in states:
            self.is_valid(s)
        return (time.perf_counter() - t0) / n

    def solve(self, planner: str, seed: int, time_limit: float
              ) -> tuple[bool, bool, float, float, float | None]:
        """One run: (solved and valid, exact but invalid, set-up s, solve() s, path length)."""
        ou.RNG.setSeed(seed + 1)  # OMPL ignores a seed of 0
        t0 = time.perf_counter()
        ss = og.SimpleSetup(self.space)
        ss.setStateValidityChecker(self.is_valid)
        si = ss.getSpaceInformation()
        start, goal = self.space.allocState(), self.space.allocState()
        for st, pose in ((start, self.scenario.start), (goal, self.scenario.goal)):
            st.setX(pose[0])
            st.setY(pose[1])
            st.setYaw(math.remainder(pose[2], 2 * math.pi))  # OMPL's SO2 bounds: [-pi, pi]
        ss.setStartAndGoalStates(start, goal)
        if planner in OPTIMAL:
            objective = ob.PathLengthOptimizationObjective(si)
            objective.setCostThreshold(ob.Cost(0.0))
            ss.setOptimizationObjective(objective)
        ss.setPlanner(PLANNERS[planner](si))
        ss.setup()
        t1 = time.perf_counter()
        status = ss.solve(time_limit)
        elapsed = time.perf_counter() - t1
        exact = status == ob.PlannerStatus.EXACT_SOLUTION and ss.haveExactSolutionPath()
        if not exact:
            return False, False, t1 - t0, elapsed, None
        path = ss.getSolutionPath()
        poses = np.array([[s.getX(), s.getY(), s.getYaw()]
                          for s in (path.getState(i) for i in range(path.getStateCount()))])
        self.last_poses = poses  # the path's states, for measures of its own (bench_optimal)
        if not self.recheck(poses):
            return False, True, t1 - t0, elapsed, None
        return True, False, t1 - t0, elapsed, path.length()

    def recheck(self, poses: np.ndarray) -> bool:
        """Is the path free for pathviz: steer each consecutive pair (in order), sample, check."""
        if self._pv is None:
            self._pv = setup(self.scenario, "rrt")
        space = self._pv.space
        if not space.checker.is_free(poses).all():
            return False
        for a, b in zip(poses[:-1], poses[1:], strict=True):
            local = space.steer(a, b)
            if local is None:
                return False
            if not space.checker.is_free(local.sample(RECHECK_RESOLUTION, space.model.rho)).all():
                return False
        return True
