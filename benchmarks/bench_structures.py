"""Collision structures (not a test): building each partition and querying it, against shapely's
STR-tree measured in the same run, and the narrow-phase counts per bounding volume.

On the 100- and 400-obstacle forests of benchmarks/scenes: the median time to build a uniform
grid (16 cells along the longer side), a hierarchical grid (4 levels from 1/64 of the side), a
quadtree (at most 2 obstacles per leaf, depth 8) and an STR-tree of the obstacles (the peer);
the median time of one query with the robot's box at 2,000 random poses, for each partition one
box at a time and for the STR-tree one box at a time and all at once; and the mean number of
candidates each hands the narrow phase beside the obstacles that truly meet the box. Then the
time to count the narrow-phase pairs of every kind of volume on 1,000 poses, against the exact
test of every pose-obstacle pair (shapely, vectorised).

    .venv/bin/python benchmarks/bench_structures.py [--repeat 5] [--poses 2000]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import shapely

from pathviz.geometry.discs import cover_polygon
from pathviz.geometry.se2 import transform_points
from pathviz.scenario import load_scenario
from pathviz.structures import hierarchical_grid, narrow_phase_counts, quadtree, uniform_grid

SCENES = Path(__file__).parent / "scenes"


def _median_s(fn: Callable[[], Any], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _line(text: str) -> None:
    sys.stdout.write(text + "\n")


def bench(name: str, repeat: int, n: int) -> None:
    sc = load_scenario(SCENES / f"{name}.json")
    b = np.asarray(sc.bounds, dtype=np.float64)
    obs = [np.asarray(o, dtype=np.float64) for o in sc.obstacles]
    polys = np.array([shapely.Polygon(o) for o in obs], dtype=object)
    side = float(max(b[2] - b[0], b[3] - b[1]))
    builders = {
        "uniform grid": lambda: uniform_grid(b, obs, side / 16),
        "hierarchical grid": lambda: hierarchical_grid(b, obs, side / 64, 4),
        "quadtree": lambda: quadtree(b, obs, 2, 8),
    }
    # shapely builds the tree at its first query: the peer's build includes one
    peer = _median_s(lambda: shapely.STRtree(polys).query(polys[0]), repeat)
    _line(f"\n{name}: {len(obs)} obstacles, bounds {sc.bounds}")
    _line(f"  build   STR-tree (peer)        {peer * 1e3:8.2f} ms")
    built = {}
    for label, make in builders.items():
        t = _median_s(make, repeat)
        built[label] = make()
        _line(f"  build   {label:22s} {t * 1e3:8.2f} ms  {t / peer:6.1f} x the STR-tree"
              f"  ({len(built[label])} cells)")
    rng = np.random.default_rng(1)
    poses = np.column_stack([rng.uniform(b[0], b[2], n), rng.uniform(b[1], b[3], n),
                             rng.uniform(-np.pi, np.pi, n)])
    foot = np.asarray(sc.robot.footprint, dtype=np.float64)
    pts = transform_points(poses, foot)
    boxes = np.column_stack([pts[..., 0].min(1), pts[..., 1].min(1),
                             pts[..., 0].max(1), pts[..., 1].max(1)])
    tree = shapely.STRtree(polys)
    qboxes = shapely.box(boxes[:, 0], boxes[:, 1], boxes[:, 2], boxes[:, 3])
    one = _median_s(lambda: [tree.query(g) for g in qboxes], repeat) / n
    bulk = _median_s(lambda: tree.query(qboxes), repeat) / n
    true = sum(int(shapely.intersects(polys[tree.query(g)], g).sum()) for g in qboxes) / n
    env = tree.query(qboxes)[0].size / n
    _line(f"  query   STR-tree, box by box   {one * 1e6:8.1f} us  {env:5.2f} candidates"
          f" (obstacles truly meeting the box: {true:.2f})")
    _line(f"  query   STR-tree, all at once  {bulk * 1e6:8.1f} us")
    for label, part in built.items():
        t = _median_s(lambda p=part: [p.query(x) for x in boxes], repeat) / n
        cand = sum(part.query(x).candidates.size for x in boxes) / n
        _line(f"  query   {label:22s} {t * 1e6:8.1f} us  {cand:5.2f} candidates"
              f"  {t / one:6.1f} x the STR-tree box by box")
    m = min(n, 1000)
    outlines = [pts[:m]]
    cover = cover_polygon(foot)
    counts = _median_s(lambda: narrow_phase_counts(outlines, poses[:m], cover, obs), repeat)
    feet = shapely.polygons(pts[:m])
    brute = _median_s(lambda: shapely.intersects(feet[:, None], polys[None, :]), repeat)
    per_kind, exact = narrow_phase_counts(outlines, poses[:m], cover, obs)
    _line(f"  counts  every volume, {m} poses {counts * 1e3:8.1f} ms; exact test of all "
          f"{m * len(obs)} pairs {brute * 1e3:.1f} ms (ratio {counts / brute:.2f})")
    _line("          pairs let through: " + ", ".join(f"{c.kind} {c.pairs}" for c in per_kind)
          + f"; colliding {exact.pairs}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--poses", type=int, default=2000)
    args = ap.parse_args()
    for name in ("forest_100_holonomic", "forest_400_reeds_shepp"):
        bench(name, args.repeat, args.poses)


if __name__ == "__main__":
    main()
