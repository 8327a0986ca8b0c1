"""Set-up time of a run on forests of 25, 100 and 400 polygons and on scenes of a few large
polygons: first run and repeated run.

    .venv/bin/python benchmarks/bench_setup.py               # 30 repeats
    .venv/bin/python benchmarks/bench_setup.py --repeats 100

Set-up is what a run pays before its planner starts: reading the scenario (``parse_scenario``,
every check of the file format) and ``pathviz.run.setup`` (robot model, collision set-up, start
and goal checks, planner). *First run* empties the set-up cache before each repeat, as a scene
seen for the first time; *cached* repeats the run on the unchanged scene (parsed again, as the
applet, REST and CLI do, and its collision set-up taken from ``pathviz.setup_cache``). The peer,
measured in the same run, is what an OMPL user's validity checker builds for the same obstacles:
shapely's union of the polygons, prepared (``shapely.prepare(shapely.union_all(...))``).
The compiled kernels are loaded before any clock runs. Figures are the median and the minimum over
the repeats, in milliseconds; ratio = pathviz median / peer median.

Run with ``PYTHONPATH`` pointing at an older source tree to measure it with the same script (the
cache lines then read "-" where it has none).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import shapely

from pathviz.run import setup, warm_up
from pathviz.scenario import parse_scenario

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "scenes"))
from generate import CAR, forest, scene  # noqa: E402

try:
    from pathviz.setup_cache import SETUP_CACHE, forget_setups
except ImportError:  # an older tree without the cache
    SETUP_CACHE = forget_setups = None  # type: ignore[assignment]


def scenes() -> list[tuple[str, dict[str, Any]]]:
    """Forests of 25 polygons in 30 m (made here), 100 in 60 m and 400 in 120 m, and a few large
    polygons over a large field: the twisting corridor and the bug trap (benchmarks/scenes)."""
    small = scene("forest_25", "", [0, 0, 30, 30], forest(25, 30.0, 25, [(4, 4), (26, 26)]),
                  {"model": "reeds_shepp", "footprint": CAR, "turning_radius": 3.0},
                  [4, 4, 0.785398], [26, 26, 0.785398])
    out = [("forest 25", small)]
    for n in (100, 400):
        out.append((f"forest {n}",
                    json.loads((HERE / "scenes" / f"forest_{n}_reeds_shepp.json").read_text())))
    for name in ("corridor_dubins", "bug_trap_holonomic"):
        data = json.loads((HERE / "scenes" / f"{name}.json").read_text())
        out.append((f"{name.split('_')[0]} ({len(data['obstacles'])})", data))
    return out


def times(fn: Callable[[], object], repeats: int, before: Callable[[], None] | None = None
          ) -> list[float]:
    out = []
    for _ in range(repeats):
        if before is not None:
            before()
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out


def cell(ts: list[float] | None) -> str:
    if ts is None:
        return f"{'-':>15}"
    return f"{statistics.median(ts) * 1e3:7.2f} {min(ts) * 1e3:7.2f}"


def row(label: str, data: dict[str, Any], repeats: int) -> str:
    """One line of the table: parse, first run, cached run and the peer on one scene."""
    def run() -> object:
        return setup(parse_scenario(data), "rrt-connect", seed=0)

    def peer() -> object:
        union = shapely.union_all([shapely.Polygon(p) for p in data["obstacles"]])
        shapely.prepare(union)
        return union

    clear = forget_setups if SETUP_CACHE is not None else None
    parse = times(lambda: parse_scenario(data), repeats)
    first = times(run, repeats, clear)
    cached = times(run, repeats) if SETUP_CACHE is not None else None
    union = times(peer, repeats)
    ratio = statistics.median(first) / statistics.median(union)
    again = (f"{statistics.median(cached) / statistics.median(union):11.3f}" if cached
             else f"{'-':>11}")
    return (f"{label:>13} | {cell(parse)} | {cell(first)} | {cell(cached)} | {cell(union)} | "
            f"{ratio:10.3f} {again}\n")


FRESH = """
import time
t0 = time.perf_counter()
from pathviz.run import setup, warm_up
from pathviz.scenario import load_scenario
t1 = time.perf_counter()
warm_up(["reeds_shepp"])
t2 = time.perf_counter()
setup(load_scenario(%r), "rrt-connect")
t3 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2)
"""


def fresh_process() -> str:
    """A new process (numba's disk cache warm, as after a server restart): import, kernel load and
    warm-up, then the first set-up of the 100-polygon forest."""
    path = str(HERE / "scenes" / "forest_100_reeds_shepp.json")
    out = subprocess.run([sys.executable, "-c", FRESH % path], capture_output=True, text=True,
                         check=True).stdout.split()
    imp, warm, first = (float(v) * 1e3 for v in out)
    return (f"\nfirst run in a new process (forest_100): import {imp:.0f} ms, warm-up (kernels "
            f"loaded from numba's cache, tiny plans) {warm:.0f} ms, then set-up {first:.1f} ms\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=30)
    args = ap.parse_args()
    warm_up(["reeds_shepp", "dubins", "holonomic"])
    w = sys.stdout.write
    w(f"set-up, ms (median and minimum of {args.repeats}); ratio = pathviz median / peer median\n")
    w(f"{'scene':>13} | {'parse':^15} | {'first run':^15} | {'cached':^15} | "
      f"{'peer: union':^15} | {'first/peer':>10} {'cached/peer':>11}\n")
    for label, data in scenes():
        w(row(label, data, args.repeats))
        sys.stdout.flush()
    w(fresh_process())
    if SETUP_CACHE is not None:
        s = SETUP_CACHE.stats()
        w(f"\ncache: {s.entries} entries, {s.nbytes / 2**20:.2f} MiB of {s.limit / 2**20:.0f} MiB, "
          f"{s.hits} hits, {s.misses} misses\n")


if __name__ == "__main__":
    main()
