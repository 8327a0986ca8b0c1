"""pathviz against OMPL 2.0.1 (Python bindings) on the same scenes, seed by seed, in one run.

    .venv/bin/python benchmarks/bench_ompl.py                   # 20 seeds, 5 s limit, every scene
    .venv/bin/python benchmarks/bench_ompl.py --quick           # 3 seeds, 2 s limit
    .venv/bin/python benchmarks/bench_ompl.py --scenes corridor_dubins --seeds 5

Scenes: every solvable holonomic, Dubins and Reeds-Shepp example bundled with pathviz, and the
harder ones of benchmarks/scenes (forests of 100 and 400 polygons, a bug trap, a twisting Dubins
corridor). OMPL runs as benchmarks/ompl_harness.py describes (a careful Python user's validity
checker, whose cost per call is printed; default settings), timed over ``solve()``; its set-up
(the prepared union of the obstacles, once per scene, plus ``SimpleSetup.setup()``) is shown apart.

pathviz runs with its default parameters, as a REST request without the tree or ``pathviz plan``
without a picture runs (no detail events: ``setup(..., detail=False)``), and is timed twice per
run: *with set-up* is what a user waits for on a scene seen for the first time (the set-up cache
emptied first): reading the scenario, building the run (``pathviz.run.setup``) and planning,
shortcutting included; *plan* is the run alone. Each
pathviz path must pass the independent check of tests/pathcheck.py; a path that fails counts as a
failure ('inv'), as does an OMPL path that pathviz's checker rejects (OMPL checks motions at its
default resolution, 1 % of the space's extent, coarser than pathviz's guarantee); since that can
flatter pathviz, the ratios are also given against OMPL with those paths counted as solved at
their time ('lenient'). Unsolved runs count as the time limit. Medians over the seeds; ratio =
pathviz median / OMPL median, geometric means over the scenes. "best" takes each side's planner
with the lowest median time on that scene.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ompl import util as ou
from ompl_harness import OmplScene

from pathviz.planners import PLANNERS
from pathviz.run import collect, run_setup, setup, warm_up
from pathviz.scenario import Scenario, example_names, load_example, load_scenario, parse_scenario
from pathviz.setup_cache import forget_setups

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))
from pathcheck import path_problems  # noqa: E402

MODELS = ("holonomic", "dubins", "reeds_shepp")
PAIRS = [("rrt", "RRT"), ("rrt-connect", "RRTConnect"), ("prm", "PRM"), ("kpiece", "KPIECE1"),
         ("est", None)]


@dataclass
class Runs:
    """One method's runs on one scene: times (the limit when unsolved), lengths when solved."""

    times: list[float] = field(default_factory=list)
    plan: list[float] = field(default_factory=list)  # pathviz: the run alone
    lenient: list[float] = field(default_factory=list)  # OMPL: its rejected paths as solved
    lengths: list[float] = field(default_factory=list)
    solved: int = 0
    invalid: int = 0

    def median(self, plan: bool = False) -> float:
        return statistics.median(self.plan if plan else self.times)

    def lenient_median(self) -> float:
        return statistics.median(self.lenient)

    def rate(self) -> str:
        bad = f"/{self.invalid}inv" if self.invalid else ""
        return f"{self.solved}/{len(self.times)}{bad}"


def scenes(names: list[str] | None) -> list[Scenario]:
    out = [load_example(n) for n in example_names()]
    out = [s for s in out if s.robot.model in MODELS and s.solvable]
    out += [load_scenario(p) for p in sorted((HERE / "scenes").glob("*.json"))]
    out = [s for s in out if s.robot.model != "trailer"]  # exact steering only: bench_trailer.py
    return [s for s in out if names is None or s.name in names]


def run_pathviz(sc: Scenario, planner: str, seed: int, limit: float,
                params: dict[str, Any] | None = None) -> tuple[bool, bool, float, float, float]:
    """A first run on a fresh scene: (valid, invalid, with set-up s, plan s, length); ``params``
    beside the time limit (default: none)."""
    data = sc.model_dump(mode="json", exclude_none=True)
    forget_setups()
    t0 = time.perf_counter()
    scenario = parse_scenario(data)
    s = setup(scenario, planner, {**(params or {}), "time_limit": limit}, seed, detail=False)
    t1 = time.perf_counter()
    r = collect(run_setup(s))
    t2 = time.perf_counter()
    if not r.solved or r.solution is None:
        return False, False, t2 - t0, t2 - t1, math.nan
    if path_problems(sc, r.solution.to_dict(), s.space.resolution):
        return False, True, t2 - t0, t2 - t1, math.nan
    return True, False, t2 - t0, t2 - t1, r.solution.length


def geomean(xs: list[float]) -> float:
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else math.nan


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--time-limit", type=float, default=5.0)
    ap.add_argument("--scenes", nargs="+", default=None)
    ap.add_argument("--quick", action="store_true", help="3 seeds, 2 s limit")
    args = ap.parse_args()
    if args.quick:
        args.seeds, args.time_limit = 3, 2.0
    ou.setLogLevel(ou.LOG_NONE)
    warm_up(MODELS)
    limit = args.time_limit
    pairs = [(p, o) for p, o in PAIRS if p in PLANNERS or o is not None]
    w = sys.stdout.write
    w(f"{args.seeds} seeds, limit {limit:g} s (unsolved runs count as the limit); medians in ms; "
      f"ok = solved with a valid path / runs\npv+setup = pathviz first run on a fresh scene "
      f"(parse + set-up + plan), pv plan = the run alone; OMPL = solve() only\n\n")
    head = (f"{'scene':28} {'pathviz':12} {'ok':>6} {'pv+setup':>9} {'pv plan':>8} | "
            f"{'OMPL':11} {'ok':>6} {'solve':>8} {'lenient':>8} | {'r setup':>7} {'r plan':>7} "
            f"{'r len':>7}\n")
    ratios: dict[str, list[tuple[float, float, float]]] = {"rrt-connect": [], "best": []}
    for sc in scenes(args.scenes):
        om = OmplScene(sc)
        w(f"{sc.name}: {len(sc.obstacles)} obstacles, {sc.robot.model}; OMPL checker "
          f"{om.checker_cost() * 1e6:.1f} us/call, OMPL scene set-up {om.setup_s * 1e3:.1f} ms\n")
        w(head)
        pv: dict[str, Runs] = {}
        ompl: dict[str, Runs] = {}
        omsetup: list[float] = []
        for seed in range(args.seeds):
            for p, o in pairs:
                if p in PLANNERS:
                    ok, bad, total, alone, length = run_pathviz(sc, p, seed, limit)
                    r = pv.setdefault(p, Runs())
                    r.solved += ok
                    r.invalid += bad
                    r.times.append(total if ok else limit)
                    r.plan.append(alone if ok else limit)
                    if ok:
                        r.lengths.append(length)
                if o is not None:
                    ok, bad, prep, solve, olength = om.solve(o, seed, limit)
                    r = ompl.setdefault(o, Runs())
                    r.solved += ok
                    r.invalid += bad
                    r.times.append(solve if ok else limit)
                    r.lenient.append(solve if ok or bad else limit)
                    omsetup.append(prep)
                    if ok and olength is not None:
                        r.lengths.append(olength)
        for p, o in pairs:
            a = pv.get(p) if p in PLANNERS else None
            b = ompl.get(o) if o is not None else None
            left = (f"{p:12} {a.rate():>6} {a.median() * 1e3:9.1f} {a.median(True) * 1e3:8.1f}"
                    if a else f"{'-':12} {'':>6} {'':>9} {'':>8}")
            right = (f"{o:11} {b.rate():>6} {b.median() * 1e3:8.1f} {b.lenient_median() * 1e3:8.1f}"
                     if b else f"{'-':11} {'':>6} {'':>8} {'':>8}")
            rr = (f"{a.median() / b.median():7.3f} {a.median(True) / b.median():7.3f} "
                  f"{a.median() / b.lenient_median():7.3f}" if a and b else "")
            w(f"{'':28} {left} | {right} | {rr}\n")
            if p == "rrt-connect" and a and b:
                ratios["rrt-connect"].append((a.median() / b.median(), a.median(True) / b.median(),
                                              a.median() / (b.median() + om.setup_s),
                                              a.median() / b.lenient_median()))
        bp = min(pv, key=lambda k: pv[k].median())
        bo = min(ompl, key=lambda k: ompl[k].median())
        a, b = pv[bp], ompl[bo]
        lo = min(ompl.values(), key=lambda r: r.lenient_median())
        ratios["best"].append((a.median() / b.median(), min(r.median(True) for r in pv.values())
                               / b.median(), a.median() / (b.median() + om.setup_s),
                               a.median() / lo.lenient_median()))
        w(f"{'':28} best: pathviz {bp} {a.median() * 1e3:.1f} ms vs OMPL {bo} "
          f"{b.median() * 1e3:.1f} ms: ratio {ratios['best'][-1][0]:.3f} with set-up, "
          f"{ratios['best'][-1][1]:.3f} plan alone, {ratios['best'][-1][3]:.3f} against "
          f"lenient OMPL; OMPL SimpleSetup.setup() median "
          f"{statistics.median(omsetup) * 1e3:.2f} ms\n\n")
        sys.stdout.flush()
    w("geometric means over the scenes of pathviz median / OMPL median (max over scenes):\n")
    for name, rs in ratios.items():
        if not rs:
            continue
        cols = list(zip(*rs, strict=True))
        w(f"  {name:12} with set-up {geomean(list(cols[0])):6.3f} (max {max(cols[0]):.3f})   "
          f"plan alone {geomean(list(cols[1])):6.3f} (max {max(cols[1]):.3f})   "
          f"both with set-up {geomean(list(cols[2])):6.3f}   lenient OMPL "
          f"{geomean(list(cols[3])):6.3f} (max {max(cols[3]):.3f})   ({len(rs)} scenes)\n")


if __name__ == "__main__":
    main()
