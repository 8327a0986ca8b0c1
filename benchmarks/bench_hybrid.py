"""Hybrid A* against pathviz's RRT-Connect and OMPL's RRTConnect on the car scenes, in one run.

    .venv/bin/python benchmarks/bench_hybrid.py                 # 20 seeds, 5 repeats, 5 s limit
    .venv/bin/python benchmarks/bench_hybrid.py --quick         # 5 seeds, 3 repeats, 2 s limit
    .venv/bin/python benchmarks/bench_hybrid.py --scenes maze_reeds_shepp --seeds 10

Scenes: every solvable Dubins and Reeds-Shepp example bundled with pathviz and the car scenes of
benchmarks/scenes. Hybrid A* draws no random numbers: every seed gives the same run, so it is
run ``--repeats`` times (a fresh scene each time) and its one outcome is reported with the median
time of the repeats. RRT-Connect (pathviz) and RRTConnect (OMPL, driven as
benchmarks/ompl_harness.py describes: a careful Python user's checker, OMPL's defaults) run once
per seed. pathviz is timed as in bench_ompl.py: *with set-up* on a fresh scene (parse, set-up
and plan; Hybrid A*'s heuristic grid is part of its plan) and *plan* alone; OMPL over
``solve()``. Every pathviz path passes tests/pathcheck.py and every OMPL path pathviz's checker,
or the run counts as a failure; unsolved runs count as the limit. Medians in ms; ratios are
Hybrid A*'s median over the peer's (below 1: Hybrid A* is faster).
"""

from __future__ import annotations

import argparse
import statistics
import sys

from bench_ompl import Runs, geomean, run_pathviz, scenes
from ompl import util as ou
from ompl_harness import OmplScene

from pathviz.run import warm_up

CARS = ("dubins", "reeds_shepp")


def hybrid(sc, repeats: int, limit: float) -> tuple[Runs, set[float]]:  # type: ignore[no-untyped-def]
    """Hybrid A* ``repeats`` times (the seed changes nothing) and the path lengths it found."""
    r = Runs()
    for seed in range(repeats):
        record(r, run_pathviz(sc, "hybrid-astar", seed, limit), limit)
    return r, {round(x, 9) for x in r.lengths}


def record(r: Runs, run: tuple[bool, bool, float, float, float], limit: float) -> None:
    """Add one pathviz run (as :func:`bench_ompl.run_pathviz` gives it) to ``r``."""
    ok, bad, total, alone, length = run
    r.solved += ok
    r.invalid += bad
    r.times.append(total if ok else limit)
    r.plan.append(alone if ok else limit)
    if ok:
        r.lengths.append(length)


def seeded(sc, om: OmplScene, seeds: int, limit: float) -> tuple[Runs, Runs]:  # type: ignore[no-untyped-def]
    """pathviz's RRT-Connect and OMPL's RRTConnect, one run per seed each."""
    pv, ompl = Runs(), Runs()
    for seed in range(seeds):
        record(pv, run_pathviz(sc, "rrt-connect", seed, limit), limit)
        ok, bad, _, solve, olength = om.solve("RRTConnect", seed, limit)
        ompl.solved += ok
        ompl.invalid += bad
        ompl.times.append(solve if ok else limit)
        if ok and olength is not None:
            ompl.lengths.append(olength)
    return pv, ompl


def length(r: Runs) -> str:
    return f"{statistics.median(r.lengths):6.1f}" if r.lengths else f"{'-':>6}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--time-limit", type=float, default=5.0)
    ap.add_argument("--scenes", nargs="+", default=None)
    ap.add_argument("--quick", action="store_true", help="5 seeds, 3 repeats, 2 s limit")
    args = ap.parse_args()
    if args.quick:
        args.seeds, args.repeats, args.time_limit = 5, 3, 2.0
    ou.setLogLevel(ou.LOG_NONE)
    warm_up(CARS)
    limit = args.time_limit
    w = sys.stdout.write
    w(f"Hybrid A*: {args.repeats} repeats (deterministic); RRT-Connect and OMPL RRTConnect: "
      f"{args.seeds} seeds; limit {limit:g} s; medians in ms (+setup: parse, set-up and plan on "
      f"a fresh scene; plan: the run alone; OMPL: solve()); len = median path length, m\n\n")
    w(f"{'scene':30} {'Hybrid A*':>9} {'+setup':>8} {'plan':>8} {'len':>6} | "
      f"{'RRT-C':>6} {'+setup':>8} {'plan':>8} {'len':>6} | {'OMPL':>6} {'solve':>8} "
      f"{'len':>6} | {'/RRT-C':>6} {'/OMPL':>6}\n")
    vs_pv: list[float] = []
    vs_ompl: list[float] = []
    for sc in scenes(args.scenes):
        if sc.robot.model not in CARS:
            continue
        h, found = hybrid(sc, args.repeats, limit)
        pv, ompl = seeded(sc, OmplScene(sc), args.seeds, limit)
        same = "" if len(found) <= 1 else " (lengths differ between repeats!)"
        r_pv, r_om = h.median() / pv.median(), h.median() / ompl.median()
        vs_pv.append(r_pv)
        vs_ompl.append(r_om)
        w(f"{sc.name:30} {h.rate():>9} {h.median() * 1e3:8.1f} {h.median(True) * 1e3:8.1f} "
          f"{length(h)} | {pv.rate():>6} {pv.median() * 1e3:8.1f} {pv.median(True) * 1e3:8.1f} "
          f"{length(pv)} | {ompl.rate():>6} {ompl.median() * 1e3:8.1f} {length(ompl)} | "
          f"{r_pv:6.3f} {r_om:6.3f}{same}\n")
        sys.stdout.flush()
    w(f"\ngeometric means of Hybrid A*'s median time over the peer's ({len(vs_pv)} scenes): "
      f"against RRT-Connect {geomean(vs_pv):.3f}, against OMPL RRTConnect {geomean(vs_ompl):.3f}"
      f"\n")


if __name__ == "__main__":
    main()
