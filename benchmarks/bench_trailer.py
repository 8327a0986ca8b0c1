"""The car with a trailer: success, time and path length of every planner that plans for it.

    .venv/bin/python benchmarks/bench_trailer.py                  # 20 seeds, 30 s limit
    .venv/bin/python benchmarks/bench_trailer.py --quick          # 5 seeds, 10 s limit
    .venv/bin/python benchmarks/bench_trailer.py --scenes trailer_loading_bay --planners rrt

Scenes: the bundled trailer_loading_bay and the trailer scenes of benchmarks/scenes (a tight dock,
a gate to back through, a slalom). Planners: RRT, EST, RRT-Connect (random controls, and
Reeds-Shepp paths shot over the turning radius into the goal region) and Hybrid A* (a lattice
with hitch cells; it draws no random numbers, so its 20 seeds repeat one run). Each run has the
planner's default parameters and the time limit; a run counts as solved only if its path passes
the independent check (tests/pathcheck_trailer.py: the hitch angle integrated from the car's own
motion within 0.01 rad of the reported one, the jack-knife limit, both bodies free, the end in
the goal region). Times are the planner's compute time (``Stats.elapsed_s``; set-up excluded),
unsolved runs counted at the limit; medians. The peer is pathviz's own RRT on the same seeds:
``/RRT`` is a planner's median time over RRT's (OMPL's control-based RRT is left out: driven
from Python with these kinematics it did not solve the loading bay in 60 s, issue 12).
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent / "tests"))

from pathcheck import path_problems  # noqa: E402
from pathviz.run import collect, plan, warm_up  # noqa: E402
from pathviz.scenario import Scenario, load_example, load_scenario  # noqa: E402

PLANNERS = ("rrt", "est", "rrt-connect", "hybrid-astar")


def scenes(names: list[str] | None) -> list[Scenario]:
    found = [load_example("trailer_loading_bay")]
    found += [load_scenario(p) for p in sorted((HERE / "scenes").glob("trailer_*.json"))]
    return [s for s in found if names is None or s.name in names]


def runs(sc: Scenario, planner: str, seeds: int, limit: float
         ) -> tuple[int, int, list[float], list[float]]:
    """Valid solutions, invalid ones, times (s, the limit when unsolved) and path lengths."""
    ok = bad = 0
    times: list[float] = []
    lengths: list[float] = []
    for seed in range(seeds):
        r = collect(plan(sc, planner, {"time_limit": limit}, seed))
        valid = r.solution is not None and not path_problems(sc, r.solution.to_dict(), 0.1)
        ok += valid
        bad += r.solution is not None and not valid
        times.append(r.finished.stats.elapsed_s if valid else limit)
        if valid and r.solution is not None:
            lengths.append(r.solution.length)
    return ok, bad, times, lengths


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--scenes", nargs="+", default=None)
    ap.add_argument("--planners", nargs="+", default=list(PLANNERS))
    ap.add_argument("--quick", action="store_true", help="5 seeds, 10 s limit")
    args = ap.parse_args()
    if args.quick:
        args.seeds, args.time_limit = 5, 10.0
    warm_up(["trailer"])
    w = sys.stdout.write
    w(f"{args.seeds} seeds, limit {args.time_limit:g} s; solved = valid paths (independent "
      "check); times: median planner compute time, s (unsolved at the limit), and the 90th "
      "percentile; len: median path length, m; /RRT: median time over RRT's\n\n")
    w(f"{'scene':22} {'planner':13} {'solved':>7} {'invalid':>7} {'median':>8} {'p90':>8} "
      f"{'len':>6} {'/RRT':>7}\n")
    for sc in scenes(args.scenes):
        base: float | None = None
        for planner in args.planners:
            ok, bad, times, lengths = runs(sc, planner, args.seeds, args.time_limit)
            med = statistics.median(times)
            p90 = sorted(times)[min(len(times) - 1, int(0.9 * len(times)))]
            if planner == "rrt":
                base = med
            ratio = f"{med / base:7.2f}" if base else f"{'-':>7}"
            size = f"{statistics.median(lengths):6.1f}" if lengths else f"{'-':>6}"
            w(f"{sc.name:22} {planner:13} {ok:>4}/{args.seeds:<2} {bad:>7} {med:8.2f} {p90:8.2f} "
              f"{size} {ratio}\n")
            sys.stdout.flush()
        w("\n")


if __name__ == "__main__":
    main()
