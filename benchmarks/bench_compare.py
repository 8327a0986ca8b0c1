"""A comparison beside another user's run: how much it slows that run, against one more run.

Starts the server (as ``load_ws.py`` does: 127.0.0.1, a free port, the default compute gate) and
streams one WebSocket run (RRT in the walled-in scene, ``--seconds`` of compute time) three times:
alone, beside a second streamed run (the peer: what one more user costs), and beside a
``POST /api/compare`` of ``--planners`` planners over ``--seeds`` seeds on the same scene.
Prints the wall-clock time the run took to use its compute time in each case, the slowdowns
against running alone and the ratio of the comparison's slowdown to the peer's, and the latency
of ``GET /api/planners`` meanwhile. A comparison that takes its turns at the compute gate like
any run costs the other user about what one more run costs (ratio near 1; a little above, as a
comparison never waits for a reader the way a streamed run does).

    python benchmarks/bench_compare.py                  # 4 s runs, 2 planners x 20 seeds
    python benchmarks/bench_compare.py --seconds 2 --planners 4
"""

from __future__ import annotations

import argparse
import asyncio
import multiprocessing as mp
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
from load_ws import SCENE, one_run, pct, probe, start_server, wait_ready

PLANNERS = ["rrt", "est", "rrt-connect", "prm"]


async def phase(base: str, params: dict, seconds: float, beside: str, args: argparse.Namespace,
                ) -> tuple[float, list[float]]:
    """Stream the measured run with ``beside`` ("none", "peer" or "compare") going on too; the
    run's wall-clock time and the REST latencies meanwhile."""
    url = base.replace("http://", "ws://") + "/ws/plan"
    lat_q: mp.Queue = mp.Queue()
    prober = mp.Process(target=probe, args=(base, 0.05, time.time() + seconds, lat_q))
    prober.start()
    deadline = time.monotonic() + 20 * seconds + 30
    other: asyncio.Task | None = None
    async with httpx.AsyncClient(base_url=base, timeout=300) as client:
        if beside == "peer":
            other = asyncio.create_task(one_run(url, 99, "rrt", params, deadline))
        elif beside == "compare":
            declared = {p["name"]: {q["name"] for q in p["params"]}
                        for p in (await client.get("/api/planners")).json()}
            body = {"scenario": SCENE, "seeds": list(range(args.seeds)),
                    "planners": [{"planner": p, "params": {k: v for k, v in params.items()
                                                           if k in declared[p]}}
                                 for p in PLANNERS[:args.planners]]}
            other = asyncio.create_task(client.post("/api/compare", json=body))
        await asyncio.sleep(0.2)  # the other work is under way
        n, took, status = await one_run(url, 1, "rrt", params, deadline)
        if other is not None:
            other.cancel()
    lat = lat_q.get(timeout=60)
    prober.join(10)
    if status == "unfinished" or status.startswith("error"):
        raise SystemExit(f"the measured run did not finish ({status}, {n} events)")
    return took, lat


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=4.0, help="compute time of the run")
    ap.add_argument("--planners", type=int, default=2, choices=range(1, 5))
    ap.add_argument("--seeds", type=int, default=20)
    args = ap.parse_args()
    params = {"time_limit": args.seconds, "max_nodes": 50_000, "range": 0.5, "goal_bias": 0.0,
              "flood_fill": False}  # the goal is walled in: the planners grow to their budgets
    with tempfile.TemporaryDirectory() as tmp:
        server, base = start_server(4, Path(tmp) / "bench.db", {}, False)
        try:
            wait_ready(base)
            got = {b: asyncio.run(phase(base, params, args.seconds, b, args))
                   for b in ("none", "peer", "compare")}  # the comparison last: it runs on
        finally:
            server.terminate()  # a comparison still computing keeps it busy: then kill it
            try:
                server.wait(5)
            except subprocess.TimeoutExpired:
                server.kill()
                server.wait(5)
    out = sys.stdout.write
    alone = got["none"][0]
    out(f"one streamed rrt run of {args.seconds:g} s compute time in the walled scene; "
        f"comparison: {args.planners} planners x {args.seeds} seeds\n")
    for b, label in (("none", "alone"), ("peer", "beside one more run"),
                     ("compare", "beside a comparison")):
        took, lat = got[b]
        out(f"{label:>20}: {took:6.2f} s wall clock ({took / alone:.2f}x alone); "
            f"GET /api/planners p50 {statistics.median(lat) * 1000:.1f} ms, "
            f"p99 {pct(lat, 99) * 1000:.1f} ms\n")
    out(f"comparison's slowdown / one more run's: "
        f"{got['compare'][0] / got['peer'][0]:.2f}\n")


if __name__ == "__main__":
    main()
