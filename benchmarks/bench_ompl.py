"""pathviz against OMPL (Python bindings) on the same scenarios, in one run: a table.

    .venv/bin/python benchmarks/bench_ompl.py                       # 20 seeds, 10 s limit
    .venv/bin/python benchmarks/bench_ompl.py --quick               # 5 seeds, 2 s limit
    .venv/bin/python benchmarks/bench_ompl.py --scenarios open_dubins --planners rrt-connect

OMPL is driven the way a Python user would: an SE2 / Dubins / Reeds-Shepp state space, a Python
validity checker (shapely: the footprint placed at the state must lie inside the bounds box and
miss the union of the obstacles) and the default planner settings. It runs twice per seed: at
OMPL's default state validity checking resolution, and with the state spacing set to pathviz's
(0.1 / maximum extent of the space, i.e. a check every 0.1 of the space's distance).

Time is the solve() call only (pathviz: the run's ``elapsed_s``). An OMPL run counts as solved
only with an exact solution whose path, densified with pathviz's steering between consecutive
states and re-checked with pathviz's collision checker every 0.05, is collision free; invalid
paths count as failures and are reported. Unsolved runs count as the time limit in the medians.
Lengths are medians over the solved runs: pathviz's final path, OMPL's unsimplified first path.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from dataclasses import dataclass, field

import numpy as np
import shapely
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou
from shapely.geometry import Polygon, box
from shapely.ops import unary_union

from pathviz.run import collect, plan, setup
from pathviz.scenario import example_names, load_example

MODELS = ("holonomic", "dubins", "reeds_shepp")
CAR_MODELS = ("dubins", "reeds_shepp")
PLANNERS = {"rrt-connect": og.RRTConnect, "rrt": og.RRT, "prm": og.PRM}
PATHVIZ_SPACING = 0.1  # pathviz checks every 0.1 m of swept footprint motion
RECHECK_RESOLUTION = 0.05


@dataclass
class Runs:
    """Outcomes of one method on one scenario and planner, over the seeds."""

    seeds: int = 0
    times: list[float] = field(default_factory=list)  # unsolved runs: the time limit
    lengths: list[float] = field(default_factory=list)  # solved runs only
    solved: int = 0
    invalid: int = 0

    def add(self, solved: bool, elapsed: float, length: float | None, limit: float) -> None:
        self.seeds += 1
        if solved:
            self.solved += 1
            self.times.append(elapsed)
            self.lengths.append(length)
        else:
            self.times.append(limit)

    def median_time(self) -> float:
        return statistics.median(self.times)

    def cell(self) -> str:
        rate = f"{self.solved}/{self.seeds}"
        if self.invalid:
            rate += f" ({self.invalid} inv)"
        length = f"{statistics.median(self.lengths):7.1f}" if self.lengths else f"{'-':>7}"
        return f"{rate:>13} {self.median_time() * 1000:9.1f} {length}"


class OmplProblem:
    """One scenario as an OMPL problem, plus pathviz's checker and steering for re-checking."""

    def __init__(self, name: str) -> None:
        sc = load_example(name)
        self.scenario = sc
        robot = sc.robot
        if robot.model == "holonomic":
            self.space = ob.SE2StateSpace()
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

        self.footprint = np.asarray(robot.footprint, dtype=float)
        obstacles = unary_union([Polygon(p) for p in sc.obstacles]) if sc.obstacles else None
        self.obstacles = obstacles
        if obstacles is not None:
            shapely.prepare(obstacles)
        self.box = box(xmin, ymin, xmax, ymax)
        shapely.prepare(self.box)

        # pathviz's own view of the scenario, for the re-check
        self.pv = setup(sc, "rrt")

    def is_valid(self, state) -> bool:
        x, y, yaw = state.getX(), state.getY(), state.getYaw()
        c, s = math.cos(yaw), math.sin(yaw)
        fp = self.footprint
        pts = np.column_stack((x + c * fp[:, 0] - s * fp[:, 1], y + s * fp[:, 0] + c * fp[:, 1]))
        poly = Polygon(pts)
        if not self.box.contains(poly):
            return False
        return self.obstacles is None or not self.obstacles.intersects(poly)

    def solve(self, planner: str, seed: int, time_limit: float, pathviz_spacing: bool
              ) -> tuple[bool, bool, float, float | None]:
        """One OMPL run: (solved and valid, exact but invalid, solve time, path length)."""
        ou.RNG.setSeed(seed + 1)  # OMPL ignores a seed of 0
        ss = og.SimpleSetup(self.space)
        ss.setStateValidityChecker(self.is_valid)
        si = ss.getSpaceInformation()
        if pathviz_spacing:
            si.setStateValidityCheckingResolution(PATHVIZ_SPACING / self.space.getMaximumExtent())
        start, goal = self.space.allocState(), self.space.allocState()
        for st, pose in ((start, self.scenario.start), (goal, self.scenario.goal)):
            st.setX(pose[0])
            st.setY(pose[1])
            st.setYaw(math.remainder(pose[2], 2 * math.pi))  # OMPL's SO2 bounds: [-pi, pi]
        ss.setStartAndGoalStates(start, goal)
        ss.setPlanner(PLANNERS[planner](si))
        ss.setup()
        t0 = time.perf_counter()
        status = ss.solve(time_limit)
        elapsed = time.perf_counter() - t0
        exact = status == ob.PlannerStatus.EXACT_SOLUTION and ss.haveExactSolutionPath()
        if not exact:
            return False, False, elapsed, None
        path = ss.getSolutionPath()
        poses = np.array([[s.getX(), s.getY(), s.getYaw()]
                          for s in (path.getState(i) for i in range(path.getStateCount()))])
        if not self.recheck(poses):
            return False, True, elapsed, None
        return True, False, elapsed, path.length()

    def recheck(self, poses: np.ndarray) -> bool:
        """Is the path free for pathviz: steer each consecutive pair (in order), sample, check."""
        space = self.pv.space
        if not space.checker.is_free(poses).all():
            return False
        for a, b in zip(poses[:-1], poses[1:], strict=True):
            local = space.steer(a, b)
            if not space.checker.is_free(local.sample(RECHECK_RESOLUTION, space.model.rho)).all():
                return False
        return True


def default_scenarios() -> list[str]:
    out = []
    for name in example_names():
        sc = load_example(name)
        if sc.robot.model in MODELS and sc.solvable:
            out.append(name)
    return out


def geomean(xs: list[float]) -> float:
    return math.exp(sum(math.log(x) for x in xs) / len(xs))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--scenarios", nargs="+", default=None,
                    help="default: every solvable holonomic, dubins and reeds_shepp example")
    ap.add_argument("--planners", nargs="+", default=list(PLANNERS), choices=list(PLANNERS))
    ap.add_argument("--quick", action="store_true", help="5 seeds, 2 s limit")
    args = ap.parse_args()
    if args.quick:
        args.seeds, args.time_limit = 5, 2.0
    ou.setLogLevel(ou.LOG_NONE)
    names = args.scenarios or default_scenarios()
    limit = args.time_limit

    w = sys.stdout.write
    w(f"{args.seeds} seeds, time limit {limit:g} s; time = median ms to first solution "
      f"(solve() only; unsolved runs count as {limit:g} s); "
      f"len = median path length of solved runs\n"
      f"OMPL default = default validity checking resolution; OMPL 0.1 = state spacing 0.1 "
      f"(pathviz's); 'inv' = exact OMPL paths that pathviz's checker rejects "
      f"(counted as failures)\n"
      f"ratio = pathviz median time / OMPL median time (< 1: pathviz faster)\n\n")
    head = f"{'solved':>13} {'time ms':>9} {'len':>7}"
    w(f"{'':28} {'':12} {'pathviz':^31}|{'OMPL default':^31}|{'OMPL 0.1':^31}|{'ratio':^15}\n")
    w(f"{'scenario':28} {'planner':12} {head}|{head}|{head}|{'default':>7} {'0.1':>7}\n")
    sys.stdout.flush()

    ratios: dict[str, dict[str, list[float]]] = {
        p: {"default": [], "0.1": []} for p in args.planners}
    for name in names:
        problem = OmplProblem(name)
        sc = problem.scenario
        for planner in args.planners:
            pv, od, o1 = Runs(), Runs(), Runs()
            for seed in range(args.seeds):
                r = collect(plan(sc, planner, {"time_limit": limit}, seed=seed))
                pv.add(r.solved, r.finished.stats.elapsed_s,
                       r.solution.length if r.solved else None, limit)
                for runs, spacing in ((od, False), (o1, True)):
                    ok, invalid, elapsed, length = problem.solve(planner, seed, limit, spacing)
                    runs.add(ok, elapsed, length, limit)
                    runs.invalid += invalid
            rd = pv.median_time() / od.median_time()
            r1 = pv.median_time() / o1.median_time()
            if sc.robot.model in CAR_MODELS:
                ratios[planner]["default"].append(rd)
                ratios[planner]["0.1"].append(r1)
            w(f"{name:28} {planner:12} {pv.cell()}|{od.cell()}|{o1.cell()}|{rd:7.3f} {r1:7.3f}\n")
            sys.stdout.flush()

    w("\ngeometric mean of pathviz/OMPL median time over the car scenarios "
      "(dubins, reeds_shepp):\n")
    for planner, rs in ratios.items():
        if rs["default"]:
            w(f"  {planner:12} vs OMPL default {geomean(rs['default']):7.3f}   "
              f"vs OMPL 0.1 {geomean(rs['0.1']):7.3f}   ({len(rs['default'])} scenarios)\n")
        else:
            w(f"  {planner:12} (no car scenarios)\n")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
