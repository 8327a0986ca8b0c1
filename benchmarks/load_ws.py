"""Load test: many WebSocket plans streaming at once while REST latency is measured.

Starts the server (``serve()`` in a subprocess: 127.0.0.1 only, a free port), opens ``--runs``
WebSocket connections that each stream a large run (RRT in a walled-in scene: the goal cannot
be reached, so the tree grows until its budget), and meanwhile a separate process times
``GET /api/planners`` every ``--probe-ms``. Prints events per second delivered in total and the
p50/p99 latency. Every loop is bounded: runs end by their time limit, the whole test by
``--seconds`` plus a margin.

    python benchmarks/load_ws.py                 # 20 runs of 10 s
    python benchmarks/load_ws.py --runs 5 --seconds 5
    python benchmarks/load_ws.py --synthetic     # a stand-in planner that costs (almost) nothing
    python benchmarks/load_ws.py --table 20,100  # in-process against worker processes, a table

``--table`` measures each number of concurrent streams twice in the same run, on a server that
plans in threads of its own process (``PATHVIZ_WORKERS=0``, the design before worker processes)
and on one with a worker process per core (``--workers``, default: the cores), one after the
other, and prints events/s delivered and the REST p50/p99 of each with the ratios.

``--synthetic`` measures the web layer alone: the server then also offers a planner that yields
ready-made node events as fast as it is asked for them (each still turned into JSON, queued,
batched and sent like any other event).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import multiprocessing as mp
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
from websockets.asyncio.client import connect

SQUARE = [[0.3, -0.3], [0.3, 0.3], [-0.3, 0.3], [-0.3, -0.3]]
WALLS = [[[13, 13], [17, 13], [17, 13.5], [13, 13.5]], [[13, 16.5], [17, 16.5], [17, 17], [13, 17]],
         [[13, 13], [13.5, 13], [13.5, 17], [13, 17]], [[16.5, 13], [17, 13], [17, 17], [16.5, 17]]]
SCENE = {"name": "walled", "bounds": [0, 0, 20, 20], "obstacles": WALLS,
         "robot": {"model": "holonomic", "footprint": SQUARE},
         "start": [2, 2, 0], "goal": [15, 15, 0]}


def start_server(runs: int, db: Path, extra_env: dict[str, str],
                 synthetic: bool) -> tuple[subprocess.Popen, str]:
    """``pathviz serve`` in a subprocess on 127.0.0.1 and a free port; returns it and its URL."""
    env = {**os.environ, "PATHVIZ_MAX_RUNS": str(runs + 4),
           "PATHVIZ_MAX_RUNS_PER_CLIENT": str(runs + 4),
           "PATHVIZ_MAX_SOCKETS_PER_CLIENT": str(runs + 4),
           # the stand-in planner exists in the server process only, not in worker processes
           **({"PATHVIZ_WORKERS": "0"} if synthetic else {}), **extra_env}
    if synthetic:
        cmd = [sys.executable, __file__, "--serve-synthetic", str(db)]
    else:
        cmd = [sys.executable, "-c", "import sys; from pathviz.web.app import serve; "
               "serve(host='127.0.0.1', port=0, db=sys.argv[1])", str(db)]
    log = db.with_suffix(".log").open("w+")
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=log, text=True)
    line = proc.stdout.readline() if proc.stdout else ""
    if " at http://" not in line:
        proc.kill()
        proc.wait(10)
        log.seek(0)
        raise SystemExit(f"server did not start: {line!r}\n{log.read()[-2000:]}")
    return proc, line.rsplit(" at ", 1)[1].strip().rstrip("/")


def serve_synthetic(db: str) -> None:
    """The server process of ``--synthetic``: ``serve()`` with the stand-in planner added."""
    from pathviz.events import NodeAdded, TreeId
    from pathviz.planners import PLANNERS
    from pathviz.planners.base import COMMON_PARAMS, RANGE, Planner
    from pathviz.web.app import serve

    class Synthetic(Planner):
        name = "synthetic"
        label = "Synthetic"
        summary = "Yields one ready-made node event per iteration (benchmark only)."
        params = (RANGE, *COMMON_PARAMS)

        def solve(self, space, problem, term):
            path = space.steer(problem.start, problem.goal)
            yield NodeAdded(TreeId.START, 0, problem.start)
            self.nodes = 1
            while self.stop_reason(term) is None:
                self.iterations += 1
                yield NodeAdded(TreeId.START, self.nodes, problem.goal, 0, path)
                self.nodes += 1
            return None

    PLANNERS[Synthetic.name] = Synthetic
    serve(host="127.0.0.1", port=0, db=db)


def wait_ready(base: str, timeout_s: float = 120.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            if httpx.get(base + "/api/planners", timeout=1).status_code == 200:
                return
        except httpx.HTTPError:
            pass
        time.sleep(0.1)
    raise SystemExit("server did not start")


def probe(base: str, every_s: float, stop_at: float, out: mp.Queue) -> None:
    """In its own process: time GET /api/planners every ``every_s`` until ``stop_at``."""
    lat: list[float] = []
    with httpx.Client(base_url=base, timeout=5) as c:
        c.get("/api/planners")
        while time.time() < stop_at or len(lat) < 5:  # a few even on a slow start
            t0 = time.perf_counter()
            r = c.get("/api/planners")
            lat.append(time.perf_counter() - t0)
            assert r.status_code == 200
            time.sleep(max(0.0, every_s - (time.perf_counter() - t0)))
    out.put(lat)


async def one_run(url: str, k: int, planner: str, params: dict,
                  deadline: float) -> tuple[int, float, str]:
    """Stream one plan; return (events received, seconds from started to result, status)."""
    n, t0, status = 0, 0.0, "unfinished"
    async with connect(url, max_size=None) as ws:
        await ws.send(json.dumps({"type": "plan", "scenario": SCENE, "planner": planner,
                                  "params": params, "seed": k}))
        while time.monotonic() < deadline:
            try:
                text = await asyncio.wait_for(ws.recv(), max(0.01, deadline - time.monotonic()))
            except TimeoutError:
                break
            if text.startswith('{"type":"events"'):
                n += text.count('{"type":"') - 1  # one per event: cheaper than parsing it all
                continue
            msg = json.loads(text)
            if msg["type"] == "started":
                t0 = time.perf_counter()
            elif msg["type"] == "result":
                status = msg["status"]
                return n, time.perf_counter() - t0, status
            elif msg["type"] == "error":
                return n, 0.0, f"error: {msg['message']}"
    return n, time.perf_counter() - t0, status


async def stream_all(url: str, runs: int, planner: str, params: dict, deadline: float) -> list:
    return await asyncio.gather(*(one_run(url, k, planner, params, deadline)
                                  for k in range(runs)))


def pct(xs: list[float], p: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1))))]


def cpu_seconds(pid: int) -> float:
    """CPU time (user + system) of process ``pid`` and its children alive now, s (Linux /proc)."""
    tick = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for entry in Path("/proc").iterdir():
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            continue
        if entry.name == str(pid) or fields[1] == str(pid):  # fields[1]: the parent's pid
            total += (int(fields[11]) + int(fields[12])) / tick
    return total


def measure(args: argparse.Namespace, runs: int, extra: dict[str, str]) -> dict:
    """One server, ``runs`` streams at once: events delivered, wall time, REST latencies."""
    planner = "synthetic" if args.synthetic else "rrt"
    with tempfile.TemporaryDirectory() as tmp:
        server, base = start_server(runs, Path(tmp) / "bench.db", extra, args.synthetic)
        try:
            wait_ready(base)
            idle = mp.Queue()
            warm = (base, args.probe_ms / 1000, time.time() + 1.0, idle)
            mp.Process(target=probe, args=warm).start()
            idle_lat = idle.get(timeout=30)
            params = {"max_nodes": args.max_nodes, "time_limit": args.seconds, "range": 0.5,
                      "flood_fill": False}  # the goal is walled in: let the planner grow
            lat_q: mp.Queue = mp.Queue()
            stop_at = time.time() + args.seconds
            prober = mp.Process(target=probe, args=(base, args.probe_ms / 1000, stop_at, lat_q))
            prober.start()
            t0, cpu0 = time.perf_counter(), cpu_seconds(server.pid)
            url = base.replace("http://", "ws://") + "/ws/plan"
            results = asyncio.run(stream_all(url, runs, planner, params,
                                             time.monotonic() + args.seconds + 15))
            wall, cpu = time.perf_counter() - t0, cpu_seconds(server.pid) - cpu0
            lat = lat_q.get(timeout=30)
            prober.join(10)
        finally:
            server.terminate()
            server.wait(10)
    return {"runs": runs, "planner": planner, "results": results, "wall": wall, "cpu": cpu,
            "idle": idle_lat, "lat": lat, "total": sum(n for n, _, _ in results)}


def report(args: argparse.Namespace, m: dict) -> None:
    results, lat, idle_lat, wall, total = m["results"], m["lat"], m["idle"], m["wall"], m["total"]
    statuses = sorted({s for _, _, s in results})
    out = sys.stdout.write
    out(f"runs: {m['runs']} x {m['planner']} (max_nodes {args.max_nodes}, "
        f"time_limit {args.seconds:g} s), statuses: {', '.join(statuses)}\n")
    out(f"events delivered: {total} in {wall:.2f} s = {total / wall:,.0f} events/s in total "
        f"(per run: min {min(n for n, _, _ in results)}, max {max(n for n, _, _ in results)})\n")
    out(f"server CPU (with its worker processes): {m['cpu']:.1f} s = "
        f"{total / max(m['cpu'], 1e-9):,.0f} events per CPU second\n")
    out(f"GET /api/planners idle:    p50 {statistics.median(idle_lat) * 1000:.1f} ms, "
        f"p99 {pct(idle_lat, 99) * 1000:.1f} ms ({len(idle_lat)} requests)\n")
    out(f"GET /api/planners loaded:  p50 {statistics.median(lat) * 1000:.1f} ms, "
        f"p99 {pct(lat, 99) * 1000:.1f} ms, max {max(lat) * 1000:.1f} ms "
        f"({len(lat)} requests)\n")


def table(args: argparse.Namespace, extra: dict[str, str]) -> None:
    """Each number of streams on both designs, one after the other; then the table."""
    workers = args.workers or len(os.sched_getaffinity(0))
    designs = [("in-process threads", {"PATHVIZ_WORKERS": "0"}),
               (f"{workers} worker processes", {"PATHVIZ_WORKERS": str(workers)})]
    rows = []
    for runs in (int(n) for n in args.table.split(",")):
        base = None
        for name, env in designs:
            m = measure(args, runs, {**extra, **env})
            report(args, m)
            rate = m["total"] / m["wall"]
            p50, p99 = statistics.median(m["lat"]) * 1000, pct(m["lat"], 99) * 1000
            base = base or (rate, p99)
            rows.append((runs, name, rate, m["total"] / max(m["cpu"], 1e-9), p50, p99,
                         rate / base[0], p99 / base[1]))
    out = sys.stdout.write
    out(f"\n{m['planner']}, time_limit {args.seconds:g} s per stream, "
        f"{len(os.sched_getaffinity(0))} cores; REST = GET /api/planners every "
        f"{args.probe_ms:g} ms during the streams\n")
    out("| streams | design | events/s delivered | events per CPU s | REST p50 ms "
        "| REST p99 ms | events/s vs in-process | p99 vs in-process |\n"
        "|---|---|---|---|---|---|---|---|\n")
    for runs, name, rate, per_cpu, p50, p99, r_rate, r_p99 in rows:
        out(f"| {runs} | {name} | {rate:,.0f} | {per_cpu:,.0f} | {p50:.1f} | {p99:.1f} "
            f"| {r_rate:.2f}x | {r_p99:.2f}x |\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--seconds", type=float, default=10.0, help="time limit of each run")
    ap.add_argument("--max-nodes", type=int, default=50_000)
    ap.add_argument("--probe-ms", type=float, default=20.0)
    ap.add_argument("--env", action="append", default=[], metavar="NAME=VALUE",
                    help="extra PATHVIZ_* settings for the server")
    ap.add_argument("--synthetic", action="store_true", help="measure the web layer alone")
    ap.add_argument("--table", metavar="N,N", help="streams at once to measure on both designs")
    ap.add_argument("--workers", type=int, default=0, help="worker processes of --table "
                    "(default: the cores)")
    ap.add_argument("--serve-synthetic", metavar="DB", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.serve_synthetic:
        serve_synthetic(args.serve_synthetic)
        return
    extra = dict(e.split("=", 1) for e in args.env)
    if args.table:
        table(args, extra)
    else:
        report(args, measure(args, args.runs, extra))


if __name__ == "__main__":
    main()
