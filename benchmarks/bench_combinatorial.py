"""Time to build the combinatorial planners' structures on a 100-obstacle scene (not a test).

On benchmarks/scenes/forest_100_holonomic.json (100 obstacles, the robot's circumscribed disc):
the free space (obstacles grown, bounds shrunk: shapely), the vertical decomposition of it
(:mod:`pathviz.combinatorial.trapezoid`) and its graph, and the reduced visibility graph
(:mod:`pathviz.combinatorial.visibility`), each the median CPU time of ``--repeat`` runs after
one warm-up (numba's compile or cache load). Peers measured in the same run on the same free
space: shapely's constrained Delaunay triangulation (another decomposition of it into convex
cells), and the same visibility test with every candidate segment checked against every
boundary edge (no grid walk), which gives the same edges. Prints the figures and the ratios;
the target is under 100 ms for each structure.

    .venv/bin/python benchmarks/bench_combinatorial.py [--repeat 7]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import shapely

from pathviz.combinatorial import _sight
from pathviz.combinatorial.free_space import free_space
from pathviz.combinatorial.trapezoid import decompose
from pathviz.combinatorial.visibility import reflex, ring_points, visibility_graph
from pathviz.geometry.se2 import circumscribed_radius
from pathviz.steering._jit import jit

SCENE = Path(__file__).parent / "scenes" / "forest_100_holonomic.json"


def median_ms(fn: Callable[[], Any], repeat: int) -> tuple[float, Any]:
    """The median CPU time of ``fn`` (ms; this process's, so a loaded machine's other work does
    not count: every structure here is built in one thread) and its result."""
    out = fn()
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        out = fn()
        times.append(time.process_time() - t0)
    return 1000 * statistics.median(times), out


@jit
def _all_edges(px, py, prv, nxt, nring, cand):  # type: ignore[no-untyped-def]
    """The reduced visibility graph's pairs, each candidate tested against every ring edge."""
    out = [0]
    out.pop()
    m = len(cand)
    for i in range(m):
        a = cand[i]
        for j in range(i + 1, m):
            b = cand[j]
            dx, dy = px[b] - px[a], py[b] - py[a]
            if dx == 0.0 and dy == 0.0:
                continue
            if prv[a] >= 0 and not (_sight._tangent(px, py, prv, nxt, a, dx, dy)
                                    and _sight._in_wedge(px, py, prv, nxt, a, dx, dy)):
                continue
            if prv[b] >= 0 and not (_sight._tangent(px, py, prv, nxt, b, -dx, -dy)
                                    and _sight._in_wedge(px, py, prv, nxt, b, -dx, -dy)):
                continue
            free = True
            for w in range(nring):
                if _sight._edge_blocks(px, py, prv, nxt, w, a, b):
                    free = False
                    break
            if free:
                out.append(a * 1_000_000 + b)
    return np.array(out, dtype=np.int64)


def brute_visibility(free: shapely.Geometry, s: tuple[float, float], g: tuple[float, float]
                     ) -> int:
    pts, prv, nxt = ring_points(free)
    v = len(pts)
    allp = np.vstack([pts, [s, g]])
    cand = np.concatenate([[v, v + 1], reflex(pts, prv, nxt)]).astype(np.int64)
    return len(_all_edges(np.ascontiguousarray(allp[:, 0]), np.ascontiguousarray(allp[:, 1]),
                          np.concatenate([prv, [-1, -1]]), np.concatenate([nxt, [-1, -1]]), v,
                          cand))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    out = sys.stdout
    sc = json.loads(SCENE.read_text())
    obstacles = [np.asarray(o, dtype=np.float64) for o in sc["obstacles"]]
    r = circumscribed_radius(np.asarray(sc["robot"]["footprint"], dtype=np.float64))
    s, g = tuple(sc["start"][:2]), tuple(sc["goal"][:2])
    grow_ms, free = median_ms(lambda: free_space(sc["bounds"], obstacles, r), args.repeat)
    nverts = len(shapely.get_coordinates(free))
    out.write(f"{SCENE.name}: {len(obstacles)} obstacles, robot radius {r:.3f} m, free space "
              f"of {nverts} vertices\n")
    out.write(f"  free space (grow, shrink, subtract): {grow_ms:7.1f} ms\n")
    dec_ms, d = median_ms(lambda: decompose(free), args.repeat)
    graph_ms, graph = median_ms(lambda: d.graph(), args.repeat)
    tri_ms, tris = median_ms(lambda: shapely.constrained_delaunay_triangles(free), args.repeat)
    ntri = shapely.get_num_geometries(tris)
    out.write(f"  vertical decomposition:              {dec_ms:7.1f} ms  ({len(d)} cells, "
              f"{len(d.sides)} shared sides); its graph {graph_ms:.1f} ms ({len(graph)} "
              f"vertices)\n")
    out.write(f"  peer: shapely constrained Delaunay:  {tri_ms:7.1f} ms  ({ntri} triangles); "
              f"ratio {tri_ms / dec_ms:.1f}x\n")
    vis_ms, vis = median_ms(lambda: visibility_graph(free, s, g), args.repeat)
    edges = sum(1 for _ in vis.graph.edges())
    brute_ms, brute_edges = median_ms(lambda: brute_visibility(free, s, g),
                                      max(1, args.repeat // 2))
    out.write(f"  visibility graph (grid walk):        {vis_ms:7.1f} ms  ({len(vis.graph)} "
              f"vertices, {edges} edges)\n")
    out.write(f"  peer: every segment against every edge: {brute_ms:7.1f} ms  ({brute_edges} "
              f"edges); ratio {brute_ms / vis_ms:.1f}x\n")
    for name, ms in (("decomposition", grow_ms + dec_ms + graph_ms),
                     ("visibility graph", grow_ms + vis_ms)):
        out.write(f"  {name} from the obstacles: {ms:.1f} ms "
                  f"({'under' if ms < 100 else 'over'} the 100 ms target)\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
