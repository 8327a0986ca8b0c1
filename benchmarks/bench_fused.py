"""The cars' compiled tree step against the Python route, same runs, same events.

    .venv/bin/python benchmarks/bench_fused.py [--seeds 10]

For each scene and tree planner, every seed is planned twice: with the compiled step
(steering/_fused.py: steer, cut to the range and sample in one call) and with it turned off
(steer, prefix/suffix, sample in Python). Both runs stream the same events (checked here); the
figures are CPU time of this process (``time.process_time``, steadier than wall time on a loaded
machine), medians over the seeds, set-up excluded, and their ratio.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

from pathviz.run import collect, run_setup, setup, warm_up
from pathviz.scenario import Scenario, load_example, load_scenario

HERE = Path(__file__).parent
SCENES = ("dead_end_uturn_reeds_shepp", "parallel_parking_reeds_shepp", "forest_100_reeds_shepp",
          "corridor_dubins")
PLANNERS = ("rrt", "rrt-connect", "est")


def scene(name: str) -> Scenario:
    path = HERE / "scenes" / f"{name}.json"
    return load_scenario(path) if path.exists() else load_example(name)


def run(sc: Scenario, planner: str, seed: int, fused: bool) -> tuple[float, list[str]]:
    s = setup(sc, planner, {"time_limit": 30}, seed)
    if not fused:
        s.space._step = None
    t = time.process_time()
    events = collect(run_setup(s), keep=True).events
    dt = time.process_time() - t
    return dt, [repr(e.to_dict()) for e in events if e.type != "finished"]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=10)
    args = ap.parse_args()
    warm_up(["dubins", "reeds_shepp"])
    w = sys.stdout.write
    w(f"{'scene':30} {'planner':12} {'python ms':>10} {'compiled ms':>12} {'ratio':>6}\n")
    for name in SCENES:
        sc = scene(name)
        for planner in PLANNERS:
            slow, fast = [], []
            for seed in range(args.seeds):
                t0, e0 = run(sc, planner, seed, False)
                t1, e1 = run(sc, planner, seed, True)
                if e0 != e1:
                    raise SystemExit(f"{name} {planner} seed {seed}: the events differ")
                slow.append(t0 * 1e3)
                fast.append(t1 * 1e3)
            a, b = statistics.median(slow), statistics.median(fast)
            w(f"{name:30} {planner:12} {a:10.1f} {b:12.1f} {b / a:6.2f}\n")


if __name__ == "__main__":
    main()
