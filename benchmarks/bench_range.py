"""RRT-Connect's range chosen for the robot against fixed ranges, scene by scene, in one run.

    .venv/bin/python benchmarks/bench_range.py                      # 40 seeds, the car scenes
    .venv/bin/python benchmarks/bench_range.py --ranges 4 6 8 --scenes corridor_dubins

For each scene of benchmarks/bench_ompl.py (the holonomic ones with ``--all``) and each range, the
first run on a fresh scene as a REST request without the tree waits for it: reading the scenario,
set-up and planning (ms). The peer is RRT-Connect with range 8 m, the default of the other tree
planners; ratio = mean (and median) time / the peer's. "auto" is the range pathviz chooses when
none is given (two turning radii for a Dubins or Reeds-Shepp car that turns tighter than 4 m).
The distributions are wide (a seed may take five times another), so means are given beside
medians.
"""

from __future__ import annotations

import argparse
import statistics
import sys

from bench_ompl import MODELS, run_pathviz, scenes

from pathviz.planners.rrt_connect import connect_range
from pathviz.run import warm_up
from pathviz.scenario import Scenario

PEER = 8.0


def times(sc: Scenario, rng: float | None, seeds: int, limit: float) -> list[float]:
    """Each seed's time with set-up (ms) as bench_ompl takes it; a run without a valid path
    counts as the limit."""
    out = []
    for seed in range(seeds):
        valid, _, with_setup, _, _ = run_pathviz(sc, "rrt-connect", seed, limit, {"range": rng})
        out.append((with_setup if valid else limit) * 1e3)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=40)
    ap.add_argument("--time-limit", type=float, default=5.0)
    ap.add_argument("--ranges", type=float, nargs="+", default=[6.0])
    ap.add_argument("--scenes", nargs="+", default=None)
    ap.add_argument("--all", action="store_true", help="the holonomic scenes too")
    args = ap.parse_args()
    warm_up(MODELS)
    w = sys.stdout.write
    w(f"RRT-Connect, {args.seeds} seeds, limit {args.time_limit:g} s; ms with set-up, "
      f"mean / median; ratio against range {PEER:g} m\n")
    for sc in scenes(args.scenes):
        if sc.robot.model == "holonomic" and not (args.all or args.scenes):
            continue
        auto = connect_range(sc.robot.model, sc.robot.turning_radius)
        peer = times(sc, PEER, args.seeds, args.time_limit)
        pm, pd = statistics.mean(peer), statistics.median(peer)
        w(f"{sc.name} ({sc.robot.model}, turning radius {sc.robot.turning_radius}): range "
          f"{PEER:g}: {pm:.1f} / {pd:.1f}\n")
        for rng in [None, *args.ranges]:
            if rng is None and auto == PEER:
                w(f"  auto = {auto:g} m: the peer\n")
                continue
            got = times(sc, rng, args.seeds, args.time_limit)
            m, d = statistics.mean(got), statistics.median(got)
            name = f"auto = {auto:g} m" if rng is None else f"range {rng:g} m"
            w(f"  {name:14} {m:7.1f} / {d:7.1f}   ratio {m / pm:.3f} / {d / pd:.3f}\n")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
