"""Every planner on every example of the chosen robot models, over many seeds: a table.

    python benchmarks/bench_planners.py                      # holonomic and diff-drive examples
    python benchmarks/bench_planners.py --models dubins reeds_shepp --seeds 20

Prints, per scenario and planner: success rate, median time to solution (in-process, including
the path shortcutting), median nodes, collision checks and path length.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

from pathviz.planners import PLANNERS
from pathviz.run import collect, plan
from pathviz.scenario import example_names, load_example


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--models", nargs="+", default=["holonomic", "diff_drive"])
    ap.add_argument("--planners", nargs="+", default=sorted(PLANNERS))
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--scenarios", nargs="+", help="only these examples")
    args = ap.parse_args()
    w = sys.stdout.write
    w(f"{'scenario':30} {'planner':12} {'solved':>7} {'median ms':>10} {'nodes':>7} "
      f"{'checks':>8} {'length m':>9}\n")
    for name in example_names():
        sc = load_example(name)
        if sc.robot.model not in args.models or (args.scenarios and name not in args.scenarios):
            continue
        for planner in args.planners:
            times, nodes, checks, lengths, ok = [], [], [], [], 0
            for seed in range(args.seeds):
                t0 = time.perf_counter()
                r = collect(plan(sc, planner, {"time_limit": args.time_limit}, seed=seed))
                times.append(time.perf_counter() - t0)
                st = r.finished.stats
                nodes.append(st.nodes)
                checks.append(st.collision_checks)
                if r.solved:
                    ok += 1
                    lengths.append(st.path_length)
            length = f"{statistics.median(lengths):9.2f}" if lengths else f"{'-':>9}"
            w(f"{name:30} {planner:12} {ok:>3}/{args.seeds:<3} "
              f"{statistics.median(times) * 1000:10.1f} {statistics.median(nodes):7.0f} "
              f"{statistics.median(checks):8.0f} {length}\n")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
