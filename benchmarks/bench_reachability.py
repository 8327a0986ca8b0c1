"""Time of the proof that a start or goal is closed off (not a test).

For each bundled example and for a walled-in goal (the maze with a closed box of walls around
its goal), times :func:`pathviz.reachability.reachability` (the disc's free space as exact
polygons) against a peer measured in the same run: a compiled grid flood fill of the same free
space (cells of r / 6, at most 250,000; 8-connected; a cell blocked when its centre is nearer
than r less its half-diagonal to an obstacle), which proves less (gaps up to 1.5 r, not 2 r).
Prints the medians and their ratio.

    .venv/bin/python benchmarks/bench_reachability.py [--repeat 7]
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from functools import partial
from pathlib import Path

import numpy as np
import shapely

from pathviz.reachability import inscribed_disc, reachability
from pathviz.scenario import load_example, parse_scenario
from pathviz.steering._jit import jit

sys.path.insert(0, str(Path(__file__).parent))
from bench_browser import scenario as walled  # noqa: E402

EXAMPLES = Path(__file__).parents[1] / "src/pathviz/examples"


@jit
def _fill(free, i0, j0):  # type: ignore[no-untyped-def]
    ny, nx = free.shape
    seen = np.zeros((ny, nx), dtype=np.bool_)
    stack = np.empty(ny * nx, dtype=np.int64)
    seen[i0, j0] = True
    stack[0] = i0 * nx + j0
    top = 1
    while top:
        top -= 1
        i, j = divmod(stack[top], nx)
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                a, b = i + di, j + dj
                if 0 <= a < ny and 0 <= b < nx and free[a, b] and not seen[a, b]:
                    seen[a, b] = True
                    stack[top] = a * nx + b
                    top += 1
    return seen


def grid_fill(sc, footprint) -> bool:  # type: ignore[no-untyped-def]
    """The peer: True when the grid proves start and goal apart."""
    disc = inscribed_disc(footprint)
    x0, y0, x1, y1 = sc.bounds
    r = disc.radius
    cell = max(r / 6, math.sqrt((x1 - x0) * (y1 - y0) / 250_000))
    xs = x0 + (np.arange(math.ceil((x1 - x0) / cell)) + 0.5) * cell
    ys = y0 + (np.arange(math.ceil((y1 - y0) / cell)) + 0.5) * cell
    gx, gy = np.meshgrid(xs, ys)
    margin = r - cell * math.sqrt(0.5)
    grown = shapely.union_all([shapely.Polygon(o) for o in sc.obstacles]).buffer(margin, 8)
    shapely.prepare(grown)
    edge = np.minimum.reduce([gx - x0, x1 - gx, gy - y0, y1 - gy]) + cell / 2
    free = ~shapely.intersects_xy(grown, gx, gy) & (edge >= r)
    (ax, ay), (bx, by) = disc.at(sc.start), disc.at(sc.goal)
    a = (min(len(ys) - 1, int((ay - y0) // cell)), min(len(xs) - 1, int((ax - x0) // cell)))
    b = (min(len(ys) - 1, int((by - y0) // cell)), min(len(xs) - 1, int((bx - x0) // cell)))
    return bool(free[a] and free[b] and not _fill(free, *a)[b])


def crowd(n: int):  # type: ignore[no-untyped-def]
    """``n`` random boxes (0.5 to 2.5 m) in 100 m x 100 m, the holonomic disc robot, seed 0."""
    rng = np.random.default_rng(0)
    sc = load_example("open_holonomic").model_dump(mode="json")
    boxes = []
    while len(boxes) < n:
        x, y = rng.uniform(5, 95, 2)
        w, h = rng.uniform(0.5, 2.5, 2)
        boxes.append([[x, y], [x + w, y], [x + w, y + h], [x, y + h]])
    sc.update(bounds=[0, 0, 100, 100], obstacles=boxes, start=[1.5, 1.5, 0],
              goal=[98.5, 98.5, 0], name="crowd")
    return parse_scenario(sc)


def median_ms(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(1000 * (time.perf_counter() - t0))
    return statistics.median(times)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    scenes = [(p.stem, load_example(p.stem)) for p in sorted(EXAMPLES.glob("*.json"))]
    scenes.append(("maze_holonomic walled", parse_scenario(walled())))
    scenes.append(("500 random boxes", crowd(500)))
    out = sys.stdout
    ratios = []
    for name, sc in scenes:
        obstacles = [np.array(o, dtype=np.float64) for o in sc.obstacles]
        fp = np.array(sc.robot.footprint)
        got = reachability(sc.bounds, obstacles, fp, sc.start, sc.goal)
        peer = grid_fill(sc, fp)  # compiled here, not in the timing
        ours = median_ms(partial(reachability, sc.bounds, obstacles, fp, sc.start, sc.goal),
                         args.repeat)
        theirs = median_ms(partial(grid_fill, sc, fp), args.repeat)
        ratios.append(theirs / ours)
        out.write(f"{name}: {len(obstacles)} obstacles, {got.regions} free regions, closed "
                  f"{got.closed} (grid: {peer}); exact polygons {ours:.2f} ms, grid flood fill "
                  f"{theirs:.1f} ms: {theirs / ours:.0f}x\n")
    out.write(f"median speed-up over the grid flood fill: {statistics.median(ratios):.0f}x\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
