"""How fast the Voronoi diagram and the quadtree are built on a 100-obstacle scene, against
shapely's own voronoi_diagram of the same boundary samples, measured in the same run.

    .venv/bin/python benchmarks/bench_voronoi.py [--repeat 7] [--obstacles 100]

The scene: a 100 m square with ``--obstacles`` random convex polygons (hexagons of radius 1.5 to
3 m on a jittered grid) and a disc of radius 0.5 m. Each figure is the best of ``--repeat``
runs (the machine is shared: the best is the least disturbed). pathviz's diagram is the whole
build: free space, samples, Delaunay triangulation, circumcentres, the ridges kept, the cut
to the disc. shapely's is ``voronoi_diagram`` alone on the same points (cells, no filtering):
what pathviz would start from if it used it.
"""

from __future__ import annotations

import argparse
import logging
import math
import time
from collections.abc import Callable
from functools import partial

import numpy as np
import shapely

from pathviz.combinatorial.quadtree_cells import decompose
from pathviz.combinatorial.voronoi import auto_spacing, diagram, free_space, sample_boundary

log = logging.getLogger("bench_voronoi")
RADIUS = 0.5


def scene(count: int, seed: int = 1) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    side = math.ceil(math.sqrt(count))
    out = []
    for k in range(count):
        i, j = divmod(k, side)
        c = (np.array([i, j]) + 0.5) * 100 / side + rng.uniform(-1, 1, 2)
        a = np.sort(rng.uniform(0, 2 * np.pi, 6))
        out.append(c + rng.uniform(1.5, 3.0) * np.c_[np.cos(a), np.sin(a)])
    return out


def best(fn: Callable[[], object], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--obstacles", type=int, default=100)
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    bounds = [0.0, 0.0, 100.0, 100.0]
    obstacles = scene(args.obstacles)
    room = free_space(bounds, obstacles)
    h = auto_spacing(room, RADIUS)
    pts, _ = sample_boundary(room, h)
    d = diagram(bounds, obstacles, RADIUS, h)
    points = shapely.multipoints(pts)
    ours = best(lambda: diagram(bounds, obstacles, RADIUS, h), args.repeat)
    peer = best(lambda: shapely.voronoi_polygons(points), args.repeat)
    quad = {k: best(partial(decompose, bounds, obstacles, RADIUS, k), args.repeat)
            for k in (6, 8)}
    log.info("scene: %d obstacles, spacing %.3f m, %d boundary samples, diagram %d vertices, "
             "%d edges, stated bound at clearance 0.5 m: %.4f m", len(obstacles), h, len(pts),
             len(d.points), len(d.edges), float(d.error_bound(RADIUS)))
    log.info("pathviz diagram (all of it)        %7.1f ms", ours * 1e3)
    log.info("shapely voronoi_diagram (cells)    %7.1f ms   pathviz / shapely = %.2f",
             peer * 1e3, ours / peer)
    for k, t in quad.items():
        log.info("quadtree at depth %d               %7.1f ms", k, t * 1e3)


if __name__ == "__main__":
    main()
