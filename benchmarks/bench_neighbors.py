"""Nearest-neighbour search in trees of 10,000 car poses: pruned by the lower bound vs brute force.

    python benchmarks/bench_neighbors.py

Prints the time per nearest query for Dubins and Reeds-Shepp models with the compiled pruned
search (what the planners use) and with exact distances to every node (one batch call), and the
time of a whole RRT iteration on an open 200 m x 200 m field for scale.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from pathviz.models import MODELS
from pathviz.neighbors import LinearNeighbors
from pathviz.run import collect, plan
from pathviz.scenario import RobotSpec, parse_scenario

CAR = [[-0.8, -0.9], [3.2, -0.9], [3.2, 0.9], [-0.8, 0.9]]


def per_query(nn: LinearNeighbors, queries: np.ndarray) -> float:
    t0 = time.perf_counter()
    for q in queries:
        nn.nearest(q)
    return (time.perf_counter() - t0) / len(queries)


def main() -> None:
    w = sys.stdout.write
    rng = np.random.default_rng(0)
    bounds = np.array([0.0, 0.0, 200.0, 200.0])
    for name in ("dubins", "reeds_shepp"):
        model = MODELS[name](RobotSpec(model=name, footprint=CAR, turning_radius=4.0))
        pts = model.sample_uniform(rng, bounds, 10_000)
        queries = model.sample_uniform(rng, bounds, 300)
        def metric(q, p, m=model):  # type: ignore[no-untyped-def]
            return m.distance_to(p, q)

        pruned = LinearNeighbors(3, metric, model.lower_bound, False, search=model.searcher(True))
        brute = LinearNeighbors(3, metric, model.lower_bound, True)
        for p in pts:
            pruned.add(p)
            brute.add(p)
        model.distance(pts[0], pts[:10])  # compile outside the timing
        for q in queries[:20]:
            assert np.isclose(pruned.nearest(q)[1], brute.nearest(q)[1], rtol=1e-9)
        tp, tb = per_query(pruned, queries), per_query(brute, queries)
        w(f"{name:12} 10,000 nodes: nearest {tp * 1e6:8.1f} us pruned, "
          f"{tb * 1e6:8.1f} us with all exact distances ({tb / tp:.1f}x)\n")
    sc = parse_scenario({"bounds": [0, 0, 200, 200], "robot": {"model": "reeds_shepp",
                         "footprint": CAR, "turning_radius": 4.0},
                         "start": [5, 5, 0], "goal": [195, 195, 0]})
    r = collect(plan(sc, "rrt", {"max_nodes": 10_000, "goal_bias": 0.0, "range": 4.0}, seed=0))
    st = r.finished.stats
    w(f"RRT, reeds_shepp, open 200 m field: {st.nodes} nodes in {st.elapsed_s:.2f} s, "
      f"{st.elapsed_s / max(st.iterations, 1) * 1e6:.0f} us per iteration\n")


if __name__ == "__main__":
    main()
