"""The ``pathviz`` command line: plan a scenario, list planners and examples, serve the web app."""

from __future__ import annotations

import argparse
import json
import logging
import sys
import textwrap
from pathlib import Path
from typing import Any

from pathviz.params import parse_assignment
from pathviz.planners import PLANNERS
from pathviz.run import collect, get_planner, run_setup, setup
from pathviz.scenario import ScenarioError, example_names, load_example, load_scenario

__all__ = ["main"]

log = logging.getLogger("pathviz")


def _out(text: str) -> None:
    sys.stdout.write(text + "\n")


def _load(arg: str):  # type: ignore[no-untyped-def]
    if not Path(arg).exists() and arg in example_names():
        return load_example(arg)
    return load_scenario(arg)


def _plan(args: argparse.Namespace) -> int:
    scenario = _load(args.scenario)
    cls = get_planner(args.planner)
    params: dict[str, Any] = dict(parse_assignment(a, cls.params) for a in args.set or [])
    s = setup(scenario, cls.name, params, args.seed, detail=bool(args.svg))
    result = collect(run_setup(s), keep=bool(args.svg))
    f, sol = result.finished, result.solution
    if args.svg:
        from pathviz.svg import render_svg

        svg = render_svg(scenario, result.events, s.space.model.footprints,
                         s.space.checker.cspace_obstacles(), place=s.space.model.place)
        Path(args.svg).write_text(svg, encoding="utf-8")
    if args.json:
        doc = {"scenario": scenario.name, "planner": cls.name, "seed": args.seed,
               "params": s.planner.p, "status": f.status.value, "reason": f.reason,
               "stats": f.stats.to_dict(),
               "solution": {k: v for k, v in sol.to_dict().items() if k != "type"} if sol else None}
        _out(json.dumps(doc))
    else:
        st = f.stats
        length = f"length {st.path_length:.2f} m, " if st.path_length is not None else ""
        if sol is not None and any(seg.direction < 0 for p in sol.paths for seg in p.segments):
            length += f"{_cusps(sol.paths)} cusps, "
        _out(f"{scenario.name}: {f.status.value} ({f.reason}): {length}{st.nodes} nodes, "
             f"{st.edges} edges, {st.iterations} iterations, {st.collision_checks} collision "
             f"checks, {st.elapsed_s * 1000:.1f} ms [{cls.name}, seed {args.seed}]")
        if args.svg:
            _out(f"picture written to {args.svg}")
    return 0 if result.solved else 1


def _cusps(paths) -> int:  # type: ignore[no-untyped-def]
    dirs = [seg.direction for p in paths for seg in p.segments if seg.length > 0]
    return sum(1 for a, b in zip(dirs, dirs[1:], strict=False) if a != b)


def _entries(names: list[str], assignments: list[str] | None):  # type: ignore[no-untyped-def]
    """The planners with the ``--set`` values each of them has (a value no planner has: error)."""
    from pathviz.compare import Entry

    classes = [get_planner(n) for n in names]
    if len({c.name for c in classes}) < len(classes):
        raise ScenarioError.at(["planner"], "each planner may be listed once")
    sets = [(a.partition("=")[0], a) for a in assignments or []]
    for name, _ in sets:
        if not any(name in {p.name for p in c.params} for c in classes):
            raise ScenarioError.at(["params", name], "no chosen planner has this parameter")
    return [Entry(c.name, dict(parse_assignment(a, c.params) for name, a in sets
                               if name in {p.name for p in c.params})) for c in classes]


def _compare(args: argparse.Namespace) -> int:
    from pathviz.compare import compare, describe, summarize, to_csv

    scenario = _load(args.scenario)
    entries = _entries(args.planner or ["rrt-connect", "rrt"], args.set)
    if not 1 <= args.seeds <= 10_000 or args.first_seed < 0:
        raise ScenarioError.at(["seeds"], "--seeds from 1 to 10000, --first-seed 0 or more")
    runs = list(compare(scenario, entries, range(args.first_seed, args.first_seed + args.seeds)))
    if args.csv:
        Path(args.csv).write_text(to_csv(runs), encoding="utf-8", newline="")
    for row in summarize(runs):
        _out(describe(row))
    return 0


def _structures(args: argparse.Namespace) -> int:
    from pathviz.structures.command import run_structures

    return run_structures(args, _load(args.scenario))


def _bench(args: argparse.Namespace) -> int:
    from pathviz.bench.cli import run_bench

    scenarios = [(sc.name, sc.model_dump(mode="json", exclude_none=True))
                 for sc in (_load(a) for a in args.scenarios)]
    if len({name for name, _ in scenarios}) < len(scenarios):
        raise ScenarioError.at(["scenarios"], "two scenarios have the same name")
    entries = _entries([n for n in args.planners.split(",") if n.strip()], args.set)
    return run_bench(args, scenarios, entries, _out)


def _planners(args: argparse.Namespace) -> int:
    if args.json:
        _out(json.dumps([cls.describe() for cls in PLANNERS.values()]))
        return 0
    for cls in PLANNERS.values():
        _out(f"{cls.name}: {cls.summary}")
        if cls.description:
            _out(textwrap.fill(cls.description, 96, initial_indent="  ", subsequent_indent="  "))
        models = getattr(cls, "models", None)
        if models is not None:
            why = getattr(cls, "why_not", "")
            _out(f"  robot models: {', '.join(models)} only" + (f" ({why})" if why else ""))
        for p in cls.params:
            rng = f" [{p.low:g}..{p.high:g}]" if p.low is not None and p.high is not None else ""
            unit = f" {p.unit}" if p.unit else ""
            default = "auto" if p.default is None else f"{p.default}{unit}"
            _out(f"    {p.name} ({p.kind.__name__}, default {default}{rng}): "
                 f"{p.description}")
    return 0


def _examples(args: argparse.Namespace) -> int:
    for name in example_names():
        s = load_example(name)
        _out(f"{name}: {s.robot.model}, {'solvable' if s.solvable else 'unsolvable'}: "
             f"{s.description}")
    return 0


def _serve(args: argparse.Namespace) -> int:
    from pathviz.web.app import serve
    from pathviz.web.errors import ServeError
    from pathviz.web.store import StoreError

    try:
        serve(args.host, args.port, args.db, workers=args.workers)
    except (ServeError, StoreError) as exc:  # checked before serving: one line, no traceback
        sys.stderr.write(f"pathviz: error: {exc}\n")
        return 2
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="pathviz", description=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("plan", help="plan a scenario file or a bundled example by name")
    p.add_argument("scenario", help="scenario JSON file, or the name of a bundled example")
    p.add_argument("--planner", default="rrt-connect", help=f"one of {', '.join(PLANNERS)}")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--set", action="append", metavar="NAME=VALUE", help="set a planner parameter")
    p.add_argument("--json", action="store_true", help="print the full result as JSON")
    p.add_argument("--svg", metavar="FILE", help="write a picture of the scene, tree and path")
    p.set_defaults(func=_plan)
    p = sub.add_parser("compare", help="run planners over many seeds: medians and a CSV of runs")
    p.add_argument("scenario", help="scenario JSON file, or the name of a bundled example")
    p.add_argument("--planner", action="append", help="a planner to compare (repeat; "
                   "default rrt-connect and rrt)")
    p.add_argument("--seeds", type=int, default=20, help="seeds per planner (default 20)")
    p.add_argument("--first-seed", type=int, default=1)
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="set a parameter of every chosen planner that has it")
    p.add_argument("--csv", metavar="FILE", help="write one row per run")
    p.set_defaults(func=_compare)
    from pathviz.bench.cli import add_parser as add_bench

    add_bench(sub)
    sub.choices["bench"].set_defaults(func=_bench)
    from pathviz.structures.command import add_parser as add_structures

    add_structures(sub)
    sub.choices["structures"].set_defaults(func=_structures)

    p = sub.add_parser("planners", help="list the planners and their parameters")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_planners)
    p = sub.add_parser("examples", help="list the bundled example scenarios")
    p.set_defaults(func=_examples)
    p = sub.add_parser("serve", help="start the web app")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on; with 0.0.0.0 other machines connect only under "
                   "the names set in PATHVIZ_ALLOWED_HOSTS (e.g. this machine's name or address)")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--db", default=None, metavar="FILE_OR_URL",
                   help="SQLite file for saved scenarios, or a postgresql:// URL of a "
                   "database that several servers share (docs/deployment.md)")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="planner worker processes (default: PATHVIZ_WORKERS, else one per "
                   "core; 0 plans in threads of the server process)")
    p.set_defaults(func=_serve)
    return ap


def main(argv: list[str] | None = None) -> int:
    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except ScenarioError as exc:
        sys.stderr.write(f"pathviz: error: {exc}\n")
        return 2
    except KeyboardInterrupt:
        return 130
