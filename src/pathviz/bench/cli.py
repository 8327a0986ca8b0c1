"""``pathviz bench``: a sweep from the command line, with a progress bar and a summary table."""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from pathviz.bench.jobs import RunRecord
from pathviz.bench.ompl_db import ResultsDb
from pathviz.bench.sweep import OnRun, Sweep, sweep
from pathviz.compare import Entry
from pathviz.scenario_error import ScenarioError

__all__ = ["add_parser", "run_bench"]


def add_parser(sub: Any) -> None:
    p = sub.add_parser("bench", help="sweep scenarios x planners x seeds into an OMPL "
                                     "benchmark database, with box plots")
    p.add_argument("scenarios", nargs="+", metavar="SCENARIO",
                   help="scenario JSON files or names of bundled examples")
    p.add_argument("--planners", default="rrt-connect,rrt", help="comma-separated planner names")
    p.add_argument("--seeds", type=int, default=10, help="seeds per planner and scenario")
    p.add_argument("--first-seed", type=int, default=0)
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="set a parameter of the planners that have it (repeat)")
    p.add_argument("--time-limit", type=float, default=10.0, help="seconds per run")
    p.add_argument("--db", required=True, metavar="FILE",
                   help="results database (OMPL's schema); an existing one is resumed")
    p.add_argument("--dask", metavar="ADDRESS", help="run on this Dask scheduler")
    p.add_argument("--max-runs", type=int, metavar="N", help="stop after N new runs")
    p.add_argument("--no-plots", action="store_true", help="do not write the box plots")


def _progress(total_hint: int) -> tuple[OnRun, Callable[[], None]]:
    """A progress bar (rich, when installed) or one line per run on stderr."""
    if importlib.util.find_spec("rich") is not None and sys.stderr.isatty():
        from rich.progress import Progress

        bar = Progress(transient=True)
        task = bar.add_task("runs", total=total_hint)
        bar.start()

        def tick(done: int, total: int, rec: RunRecord) -> None:
            bar.update(task, completed=done, total=total,
                       description=f"{rec.job.experiment} {rec.job.planner}")
        return tick, bar.stop

    def line(done: int, total: int, rec: RunRecord) -> None:
        sys.stderr.write(f"[{done}/{total}] {rec.job.experiment} {rec.job.planner} seed "
                         f"{rec.job.seed}: {'solved' if rec.solved else 'unsolved'}\n")
    return line, lambda: None


def _summary(db: Path) -> list[str]:
    from pathviz.bench.plots import read_runs

    out = [f"{'scenario':<32} {'planner':<20} {'solved':>9} {'time ms':>9} {'length':>8} "
           f"{'checks':>9}"]
    for experiment, planners in read_runs(db).items():
        for planner, runs in planners.items():
            ok = [r for r in runs if r["solved"]]
            length = (f"{statistics.median(r['simplified_solution_length'] for r in ok):8.2f}"
                      if ok else f"{'-':>8}")
            out.append(f"{experiment:<32} {planner.removeprefix('pathviz_'):<20} "
                       f"{len(ok):>4}/{len(runs):<4} "
                       f"{statistics.median(r['time'] for r in runs) * 1000:9.1f} {length} "
                       f"{statistics.median(r['collision_checks'] for r in runs):9.0f}")
    return out


def run_bench(args: argparse.Namespace, scenarios: Sequence[tuple[str, Any]],
              entries: Sequence[Entry], out: Callable[[str], None]) -> int:
    """The checked arguments (``scenarios`` as (name, document), ``entries``) swept into --db."""
    if not 1 <= args.seeds <= 100_000 or args.first_seed < 0:
        raise ScenarioError.at(["seeds"], "--seeds from 1 to 100000, --first-seed 0 or more")
    if not 0 < args.time_limit <= 3600:
        raise ScenarioError.at(["time_limit"], "--time-limit above 0 and at most 3600 s")
    if args.dask and importlib.util.find_spec("distributed") is None:
        raise ScenarioError.at(["dask"], "needs the distributed package: pip install "
                                         "'pathviz[bench]'")
    plan = Sweep(scenarios, entries, range(args.first_seed, args.first_seed + args.seeds),
                 args.time_limit)
    db_path = Path(args.db)
    db = ResultsDb(db_path)
    total = len(scenarios) * len(entries) * args.seeds
    tick, stop = _progress(total)
    try:
        made = sweep(plan, db, args.dask, args.max_runs, tick)
    except KeyboardInterrupt:
        stop()
        out(f"stopped: the runs so far are in {db_path}; run the same command to go on")
        return 130
    finally:
        db.close()
    stop()
    out(f"{len(made)} new runs written to {db_path}")
    for line in _summary(db_path):
        out(line)
    if not args.no_plots:
        if importlib.util.find_spec("matplotlib") is None:
            out("plots skipped: they need matplotlib (pip install 'pathviz[bench]')")
        else:
            from pathviz.bench.plots import write_plots

            for f in write_plots(db_path):
                out(f"plot written to {f}")
    return 0
