"""The optimal planners at equal time: path lengths of pathviz's RRT* and PRM* against OMPL's
RRTstar and PRMstar, seed by seed, in one run.

    .venv/bin/python benchmarks/bench_optimal.py                      # 20 seeds, 2 s each
    .venv/bin/python benchmarks/bench_optimal.py --time-limit 5 --scenes open_reeds_shepp

Every run gets the same time limit and uses all of it: pathviz's planners with an improvement
budget they cannot finish (``improve_iterations`` and ``max_nodes`` at their caps), OMPL's with
the path-length objective and a cost threshold no path meets (benchmarks/ompl_harness.py, its
careful user's validity checker). A path counts only when it passes the independent check
(pathviz: tests/pathcheck.py; OMPL: pathviz's steering between its states, checked every 0.05).
Both sides minimise the same cost: the length for the cars; for the holonomic robot the length
plus the rotation weighted by the robot's circumscribed radius (pathviz's metric; OMPL's SE(2)
rotation weight, 0.5 by default, is set to the same). Lengths are the distance driven (for
OMPL's holonomic paths the distance along its states); costs are each side's objective.
pathviz's length is given as it comes (shortcut, the default) and raw (before shortcutting);
OMPL's is solve()'s path, not simplified. Ratios = pathviz median / OMPL median, over the seeds
both solved.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

import numpy as np
from ompl import util as ou
from ompl_harness import OmplScene

from pathviz.run import collect, run_setup, setup, warm_up
from pathviz.scenario import load_example

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from pathcheck import path_problems  # noqa: E402

PAIRS = (("rrt-star", "RRTstar"), ("prm-star", "PRMstar"))
SCENES = ("open_holonomic", "maze_holonomic", "open_reeds_shepp", "narrow_passage_reeds_shepp")
BUDGET = {"improve_iterations": 2_000_000, "max_nodes": 200_000, "max_iterations": 2_000_000}


def pathviz_length(sc, planner: str, seed: int, limit: float):  # type: ignore[no-untyped-def]
    """(length, raw length, cost) of a valid path, or None."""
    s = setup(sc, planner, {**BUDGET, "time_limit": limit}, seed, detail=False)
    r = collect(run_setup(s))
    if not r.solved or r.solution is None:
        return None
    if path_problems(sc, r.solution.to_dict(), s.space.resolution):
        return None
    return r.solution.length, r.solution.raw_length, r.solution.cost


def med(xs: list[float]) -> float:
    return statistics.median(xs) if xs else float("nan")


def ratio(rows: list[tuple[float, ...]], i: int, j: int) -> float:
    """Median of column ``i`` over median of column ``j`` (0 without rows)."""
    return med([r[i] for r in rows]) / med([r[j] for r in rows]) if rows else 0.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--time-limit", type=float, default=2.0)
    ap.add_argument("--scenes", nargs="+", default=list(SCENES))
    args = ap.parse_args()
    ou.setLogLevel(ou.LOG_NONE)
    warm_up()
    w = sys.stdout.write
    w(f"{args.seeds} seeds, {args.time_limit:g} s per run; median path length (m) over valid "
      f"paths; ok = valid paths / runs\n")
    w(f"{'scene':28} {'pathviz':9} {'ok':>5} {'length':>7} {'raw':>7} | {'OMPL':8} {'ok':>5} "
      f"{'length':>7} | {'ratio':>6} {'raw':>6} {'cost':>6}\n")
    for name in args.scenes:
        sc = load_example(name)
        om = OmplScene(sc, same_cost=True)
        for pv, o in PAIRS:
            ours, raws, theirs, both = [], [], [], []
            for seed in range(args.seeds):
                got = pathviz_length(sc, pv, seed, args.time_limit)
                ok, _, _, _, length = om.solve(o, seed, args.time_limit)
                cost = length
                if got is not None:
                    ours.append(got[0])
                    raws.append(got[1])
                if ok and length is not None and sc.robot.model == "holonomic":
                    # OMPL's SE(2) length adds weighted rotation; pathviz's is the distance
                    # driven: compare the distance, along OMPL's straight interpolation
                    xy = om.last_poses[:, :2]
                    length = float(np.hypot(*np.diff(xy, axis=0).T).sum())
                if ok and length is not None:
                    theirs.append(length)
                if got is not None and ok and length is not None and cost is not None:
                    both.append((got[0], got[1], length, got[2], cost))

            w(f"{name:28} {pv:9} {len(ours):>2}/{args.seeds:<2} {med(ours):7.2f} {med(raws):7.2f}"
              f" | {o:8} {len(theirs):>2}/{args.seeds:<2} {med(theirs):7.2f} | "
              f"{ratio(both, 0, 2):6.3f} {ratio(both, 1, 2):6.3f} {ratio(both, 3, 4):6.3f}\n")


if __name__ == "__main__":
    main()
