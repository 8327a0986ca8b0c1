"""What a PRM re-query saves: building a roadmap and answering one query, against querying the
kept roadmap again for new start and goal poses (not a test).

For each scene: PRM with the seed builds its roadmap and answers the scene's own query (what a
run costs), then ``pathviz.query.query`` answers further queries on the same roadmap, and, as
the peer measured in the same run, a fresh PRM run with the same seed answers each of those
queries from scratch. Prints collision checks and compute time of each, and their ratios.

    .venv/bin/python benchmarks/bench_requery.py [--seed 1] [--samples 25]
"""

from __future__ import annotations

import argparse
import logging
import statistics

from pathviz.query import query
from pathviz.run import collect, run_setup, setup, warm_up
from pathviz.scenario import load_example

log = logging.getLogger("bench_requery")

QUERIES = {
    "maze_holonomic": [([3, 36, 0], [36, 20, 0]), ([3, 20, 0], [36, 6, 0]),
                       ([14, 3, 0], [24, 36, 0])],
    "open_dubins": [([3, 10, -1.57], [18, 10, 0]), ([27, 3, 1.57], [3, 10, -1.57]),
                    ([16, 2, 0], [28, 14.5, 1.57])],
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--samples", type=int, default=25)
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    params = {"samples": args.samples, "time_limit": 60}
    for name, queries in QUERIES.items():
        sc = load_example(name)
        warm_up([sc.robot.model])
        s = setup(sc, "prm", params, args.seed)
        built = collect(run_setup(s)).finished.stats
        log.info("%s: roadmap built with %d nodes, %d collision checks, %.3f s", name,
                 built.nodes, built.collision_checks, built.elapsed_s)
        ratios = []
        for start, goal in queries:
            q = list(query(s, start, goal))[-1].stats
            fresh = collect(run_setup(setup(sc.model_copy(update={"start": start, "goal": goal}),
                                            "prm", params, args.seed))).finished.stats
            ratios.append(fresh.collision_checks / max(1, q.collision_checks))
            log.info("  query %s -> %s: re-query %d checks %.4f s | fresh run %d checks %.3f s"
                     " | %.1fx fewer checks, %.1fx less time", start, goal, q.collision_checks,
                     q.elapsed_s, fresh.collision_checks, fresh.elapsed_s, ratios[-1],
                     fresh.elapsed_s / max(q.elapsed_s, 1e-9))
        log.info("  median: %.1fx fewer collision checks than a fresh run",
                 statistics.median(ratios))


if __name__ == "__main__":
    main()
