"""Motion collision checks: the compiled kernel against the numpy and shapely path.

    python benchmarks/bench_collision.py                  # everything
    python benchmarks/bench_collision.py --seeds 5 --skip-plan
    python benchmarks/bench_collision.py --compile-time   # cold compile in a fresh numba cache

Part 1 times ``PlanningSpace.check_motion`` on the same random motions (at most the planners'
default range of 4 m, from uniform pose pairs) for each checker, per call and per sampled pose.
Part 2 runs ``rrt-connect`` end to end with the kernel on and off (same process, alternating per
seed) and prints median wall and CPU time. The machine may be shared: both clocks are shown.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import pathviz.collision as collision
from pathviz.collision import CollisionChecker
from pathviz.run import collect, plan, setup
from pathviz.scenario import load_example

MOTION_SCENES = ["open_holonomic", "maze_holonomic", "maze_diff_drive", "open_reeds_shepp",
                 "maze_reeds_shepp"]
PLAN_SCENES = ["maze_holonomic", "open_reeds_shepp", "maze_reeds_shepp",
               "parallel_parking_reeds_shepp"]


def motions(name: str, n: int, seed: int = 0):
    s = setup(load_example(name), "rrt", seed=seed)
    space, sc, model = s.space, s.scenario, s.space.model
    paths = []
    while len(paths) < n:
        p = space.steer(space.sample(), space.sample())
        if p is not None:
            paths.append(p.prefix(4.0))
    checkers = {
        flag: CollisionChecker(sc.bounds, sc.obstacles, model.place, model.rho, cover=model.cover,
                               compiled=flag)
        for flag in (True, False)
    }
    return space, paths, checkers


def time_motions(space, paths, checker, repeat: int) -> tuple[float, float, int, int]:
    space.checker = checker
    for p in paths[:20]:  # warm up (and compile)
        space.check_motion(p)
    best_wall, best_cpu = float("inf"), float("inf")
    hits = 0
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        hits = sum(space.check_motion(p) is not None for p in paths)
        best_wall = min(best_wall, time.perf_counter() - w0)
        best_cpu = min(best_cpu, time.process_time() - c0)
    poses = sum(len(space.sample_path(p)) - 1 for p in paths)
    return best_wall, best_cpu, poses, hits


def sample_cost(space, paths, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for p in paths:
            space.sample_path(p)
        best = min(best, time.perf_counter() - t0)
    return best


def part_motions(n: int, repeat: int) -> None:
    w = sys.stdout.write
    w(f"check_motion on the same motions (best of {repeat} runs; us per call / ns per sampled "
      "pose)\n")
    w(f"{'scenario':26} {'motions':>7} {'poses/m':>7} {'hit %':>6} {'sample us':>9} "
      f"{'shapely us':>10} {'kernel us':>9} {'speed-up':>8} {'shapely ns/pose':>15} "
      f"{'kernel ns/pose':>14}\n")
    for name in MOTION_SCENES:
        space, paths, checkers = motions(name, n)
        res = {flag: time_motions(space, paths, c, repeat) for flag, c in checkers.items()}
        samp = sample_cost(space, paths, repeat)
        (wk, ck, poses, hk), (ws, cs, _, hs) = res[True], res[False]
        assert hk == hs, "the two checkers disagree"
        w(f"{name:26} {n:7d} {poses / n:7.0f} {100 * hk / n:6.1f} {samp / n * 1e6:9.1f} "
          f"{ws / n * 1e6:10.1f} {wk / n * 1e6:9.1f} {ws / wk:7.1f}x "
          f"{ws / poses * 1e9:15.0f} {wk / poses * 1e9:14.0f}\n")
        w(f"{'':26} {'cpu:':>7} {'':7} {'':6} {'':9} {cs / n * 1e6:10.1f} {ck / n * 1e6:9.1f} "
          f"{cs / ck:7.1f}x\n")
        sys.stdout.flush()
    w("(times include sampling the motion, 'sample us'; the checkers differ only after it)\n\n")


def part_plan(seeds: int) -> None:
    w = sys.stdout.write
    w(f"rrt-connect end to end, median over {seeds} seeds (kernel on / off, same process)\n")
    w(f"{'scenario':30} {'wall on ms':>10} {'wall off ms':>11} {'x':>5} {'cpu on ms':>9} "
      f"{'cpu off ms':>10} {'x':>5} {'checks on':>9} {'checks off':>10}\n")
    for name in PLAN_SCENES:
        sc = load_example(name)
        rows: dict[bool, list[tuple[float, float, int]]] = {True: [], False: []}
        collision.COMPILED = True
        collect(plan(sc, "rrt-connect", seed=0))  # warm up
        for seed in range(seeds):
            for flag in (True, False) if seed % 2 == 0 else (False, True):
                collision.COMPILED = flag
                w0, c0 = time.perf_counter(), time.process_time()
                r = collect(plan(sc, "rrt-connect", seed=seed))
                rows[flag].append((time.perf_counter() - w0, time.process_time() - c0,
                                   r.finished.stats.collision_checks))
        collision.COMPILED = True
        med = {f: [statistics.median(v[k] for v in rows[f]) for k in range(3)] for f in rows}
        on, off = med[True], med[False]
        w(f"{name:30} {on[0] * 1e3:10.1f} {off[0] * 1e3:11.1f} {off[0] / on[0]:5.1f} "
          f"{on[1] * 1e3:9.1f} {off[1] * 1e3:10.1f} {off[1] / on[1]:5.1f} {on[2]:9.0f} "
          f"{off[2]:10.0f}\n")
        sys.stdout.flush()


_COLD = """
import time, numpy as np
t0 = time.perf_counter()
from pathviz.collision import CollisionChecker
from pathviz.models.holonomic import Holonomic
t1 = time.perf_counter()
m = Holonomic(np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]))
c = CollisionChecker((0, 0, 10, 10), [[[4, 4], [6, 4], [5, 6]]], m.place, m.rho, compiled=True)
t2 = time.perf_counter()
c.first_collision(np.array([[5.0, 3.4, 0.1], [5.0, 5.0, 0.0]]))
t3 = time.perf_counter()
c.is_free(np.array([[5.0, 3.4, 0.1]]))
t4 = time.perf_counter()
print(f"import {t1 - t0:.2f} s, first first_collision {t3 - t2:.2f} s, "
      f"then is_free {t4 - t3:.3f} s")
"""


def part_compile() -> None:
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        for label in ("cold cache", "warm cache"):
            out = subprocess.run([sys.executable, "-c", _COLD], env=env, capture_output=True,
                                 text=True, check=True).stdout.strip()
            sys.stdout.write(f"{label}: {out}\n")


def part_batch(repeat: int) -> None:
    """A batch of 100 poses against 100 single-pose calls, same poses, same checker."""
    w = sys.stdout.write
    w("is_free: one batch of 100 random poses vs 100 calls of one pose\n")
    for name in ("maze_holonomic", "maze_diff_drive", "maze_reeds_shepp"):
        s = setup(load_example(name), "rrt")
        checker = s.space.checker
        poses = s.space.model.sample_uniform(np.random.default_rng(0), checker.bounds, 100)
        checker.is_free(poses)
        batch = single = math.inf
        for _ in range(repeat):
            t0 = time.perf_counter()
            for _ in range(50):
                checker.is_free(poses)
            batch = min(batch, (time.perf_counter() - t0) / 50)
            t0 = time.perf_counter()
            for p in poses:
                checker.is_free(p[None, :])
            single = min(single, time.perf_counter() - t0)
        w(f"{name:26} batch {batch * 1e6:7.1f} us, singles {single * 1e6:7.1f} us "
          f"({single / batch:.0f}x)\n")
    w("\n")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--motions", type=int, default=400)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--skip-plan", action="store_true")
    ap.add_argument("--compile-time", action="store_true", help="only the cold compile time")
    args = ap.parse_args()
    if args.compile_time:
        part_compile()
        return
    np.seterr(all="ignore")
    part_batch(args.repeat)
    part_motions(args.motions, args.repeat)
    if not args.skip_plan:
        part_plan(args.seeds)


if __name__ == "__main__":
    main()
