"""Frame times of the applet while an RRT* run streams into it, against an RRT run of as many
nodes in the same scene and the same run (not a test).

RRT*'s rewires replace edges in the edge layer, which is then rebuilt behind the shown bitmap
in time-boxed chunks (static/js/layer.js); RRT adds edges only. Both runs use the walled-in maze
of bench_browser.py (no path, so each ends at max_nodes) and its measurement: streaming at full
speed, then pan and zoom, then scrubbing the replay. Prints each phase's frame figures and the
ratio of the applet's work per frame, RRT* over RRT.

    .venv/bin/python benchmarks/bench_rewire.py [--nodes 4000] [--range 1.0] [--nice 10]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_browser import ARGS, CHROMIUM, measure, scenario, serve  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=int, default=4000)
    ap.add_argument("--range", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--nice", type=int, default=10)
    args = ap.parse_args()
    from playwright.sync_api import sync_playwright

    params = {"range": args.range, "max_nodes": args.nodes, "max_iterations": 2_000_000,
              "time_limit": 120.0, "goal_bias": 0.05, "flood_fill": False}
    server, base = serve(args.nice)
    results = {}
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            for planner in ("rrt", "rrt-star"):
                session = {"scenario": scenario(), "speed": None,
                           "settings": {"planner": planner, "seed": args.seed, "params": params}}
                results[planner] = measure(browser, base, session, False, (1280, 720))
            browser.close()
    finally:
        server.terminate()
        server.wait(timeout=10)

    out = sys.stdout
    for planner, r in results.items():
        nodes, edges, events, _ = r["counts"]
        out.write(f"== {planner}: {nodes} nodes, {edges} edges, {events} events "
                  f"in {r['wall']:.1f} s\n")
        for name, key in (("while streaming", "stream"), ("pan and zoom", "view"),
                          ("scrubbing the replay", "seek")):
            x = r[key]
            out.write(f"{name}: {x['frames']} frames at {x['fps']:.0f} fps; frame interval "
                      f"median {x['median_ms']:.1f} ms, p99 {x['p99_ms']:.1f} ms, max "
                      f"{x['max_ms']:.1f} ms ({x['over_50ms']} over 50 ms); applet work per "
                      f"frame median {x['work_median_ms']:.2f} ms, max {x['work_max_ms']:.1f} ms\n")
    a, b = results["rrt"], results["rrt-star"]
    ratio = {k: b[k]["work_median_ms"] / max(a[k]["work_median_ms"], 1e-9)
             for k in ("stream", "view", "seek")}
    out.write(f"rrt-star against rrt, applet work per frame (median): streaming "
              f"{ratio['stream']:.2f}x, pan and zoom {ratio['view']:.2f}x, scrubbing "
              f"{ratio['seek']:.2f}x; longest frame while streaming {b['stream']['max_ms']:.0f} "
              f"ms against {a['stream']['max_ms']:.0f} ms\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
