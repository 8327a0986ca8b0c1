"""Throughput of Dubins and Reeds-Shepp steering, pathviz against OMPL, measured in one run.

Run with ``.venv/bin/python benchmarks/bench_steering.py [--quick]``. It prints

* the first-call time of the compiled kernels: in a fresh process with an empty numba cache
  (compilation) and with the cache filled (loading), and in this process;
* single calls: ``*_distance`` for one goal and ``*_path`` (a full LocalPath) against OMPL's
  ``space.distance(a, b)`` called from Python on preallocated states;
* batches of N = 10,000 goals (``*_distance``), on one thread and on the default thread count,
  for goals spread over a scene of 40 x 40 turning radii, near ones (within 4 r) and far ones
  (400 r), with the ratio to OMPL's per-call rate.

Times are the best of several repeats (time.perf_counter). The machine may be shared: the load
average is printed with the results.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable

import numpy as np

__all__ = ["main"]

N = 10_000
RADIUS = 1.0

COLD = """
import time
t = time.perf_counter()
import numpy as np
from pathviz.steering.dubins import dubins_distance, dubins_path
from pathviz.steering.reeds_shepp import reeds_shepp_distance, reeds_shepp_path
t1 = time.perf_counter()
q = np.zeros((3, 3)); q[:, 0] = [1, 2, 3]
reeds_shepp_distance(q[0], q, 1.0); reeds_shepp_path(q[0], q[1], 1.0)
t2 = time.perf_counter()
dubins_distance(q[0], q, 1.0); dubins_path(q[0], q[1], 1.0)
t3 = time.perf_counter()
print(t1 - t, t2 - t1, t3 - t2)
"""


def say(text: str) -> None:
    sys.stdout.write(text + "\n")
    sys.stdout.flush()


def best_rate(fn: Callable[[], object], pairs: int, budget: float) -> float:
    """Pairs per second of ``fn`` (which handles ``pairs`` pairs), best of repeats in ``budget``."""
    fn()
    best = float("inf")
    start = time.perf_counter()
    reps = 0
    while reps < 3 or time.perf_counter() - start < budget:
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
        reps += 1
    return pairs / best


def first_call_times() -> None:
    env = dict(os.environ)
    with tempfile.TemporaryDirectory() as cache:
        env["NUMBA_CACHE_DIR"] = cache
        for label in ("empty cache (compile)", "filled cache (load)"):
            out = subprocess.run([sys.executable, "-c", COLD], env=env, capture_output=True,
                                 text=True, check=True).stdout.split()
            imp, rs, du = (float(v) for v in out)
            say(f"  fresh process, {label:22s}: import {imp:6.2f} s, first Reeds-Shepp call "
                  f"{rs:6.2f} s, first Dubins call {du:6.2f} s")


def poses(rng: np.random.Generator, n: int, spread: float) -> np.ndarray:
    return np.column_stack([rng.uniform(-spread, spread, (n, 2)), rng.uniform(-np.pi, np.pi, n)])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="shorter timing budgets")
    args = parser.parse_args()
    budget = 0.3 if args.quick else 1.0

    say("First calls of the compiled kernels")
    first_call_times()
    t = time.perf_counter()
    from pathviz.steering import _jit
    from pathviz.steering._dubins_words import dubins_batch
    from pathviz.steering._rs_words import rs_batch
    from pathviz.steering.dubins import dubins_distance, dubins_path
    from pathviz.steering.reeds_shepp import reeds_shepp_distance, reeds_shepp_path

    q = np.zeros((2, 3))
    reeds_shepp_distance(q[0], q, RADIUS), reeds_shepp_path(q[0], q[1], RADIUS)
    dubins_distance(q[0], q, RADIUS), dubins_path(q[0], q[1], RADIUS)
    say(f"  this process (import and first calls): {time.perf_counter() - t:.2f} s")

    from ompl import base as ob

    rng = np.random.default_rng(0)
    q0 = np.array([0.3, -0.2, 0.7])
    scene = poses(rng, N, 20 * RADIUS)
    models = {
        "Reeds-Shepp": (ob.ReedsSheppStateSpace(RADIUS), reeds_shepp_distance, reeds_shepp_path,
                        rs_batch),
        "Dubins": (ob.DubinsStateSpace(RADIUS, False), dubins_distance, dubins_path,
                   dubins_batch),
    }
    say(f"\nThreads for batches of >= {_jit.PARALLEL_MIN} goals: {_jit.THREADS} "
          f"(PATHVIZ_STEERING_THREADS); CPUs: {os.cpu_count()}")
    for name, (space, distance, path, kernel) in models.items():
        a = space.allocState()
        a.setX(q0[0]), a.setY(q0[1]), a.setYaw(q0[2])
        states = []
        for g in scene:
            s = space.allocState()
            s.setX(g[0]), s.setY(g[1]), s.setYaw(g[2])
            states.append(s)
        d = space.distance
        ompl = best_rate(lambda a=a, states=states, d=d: [d(a, s) for s in states], N, budget)
        few = scene[:1000]
        single = best_rate(lambda f=distance, few=few: [f(q0, g[None], RADIUS) for g in few],
                           len(few), budget)
        paths = best_rate(lambda f=path, few=few: [f(q0, g, RADIUS) for g in few[:300]], 300,
                          budget)
        say(f"\n{name}")
        say(f"  OMPL space.distance, one call per pair  : {ompl / 1e6:7.3f} M pairs/s "
              f"({1e6 / ompl:5.2f} us/call)")
        say(f"  pathviz distance, one goal per call     : {single / 1e6:7.3f} M pairs/s "
              f"({1e6 / single:5.2f} us/call, x{single / ompl:5.2f} OMPL)")
        say(f"  pathviz path (LocalPath), one per call  : {paths / 1e6:7.3f} M pairs/s "
              f"({1e6 / paths:5.2f} us/call)")
        for label, spread in (("scene 40 r", 20.0), ("near 4 r", 2.0), ("far 400 r", 200.0)):
            goals = scene if spread == 20.0 else poses(rng, N, spread * RADIUS)
            one = best_rate(lambda g=goals, k=kernel: _jit.run_batch(k, q0, g, RADIUS, 1), N,
                            budget)
            dflt = best_rate(lambda g=goals, distance=distance: distance(q0, g, RADIUS), N,
                             budget)
            say(f"  batch N={N}, {label:10s}: 1 thread {one / 1e6:6.2f} M pairs/s "
                  f"(x{one / ompl:5.1f} OMPL), default {dflt / 1e6:6.2f} M pairs/s "
                  f"(x{dflt / ompl:5.1f} OMPL)")
    load = ", ".join(f"{v:.2f}" for v in os.getloadavg())
    say(f"\nLoad average (1, 5, 15 min) at the end: {load}")


if __name__ == "__main__":
    main()
