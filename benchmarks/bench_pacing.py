"""Pacing of /ws/plan in wall-clock time: frame spacing, events per second at a speed, and how
soon a closed socket's planner thread ends.

The tests check pacing on a clock they move by hand (tests/web/test_playback.py); this script
measures what a client sees on this machine, each figure beside its peer from the same run: the
configured interval or speed, and for full speed the library's own rate on the same run.

    python benchmarks/bench_pacing.py
"""

from __future__ import annotations

import json
import logging
import statistics
import tempfile
import threading
import time
from pathlib import Path

from fastapi.testclient import TestClient
from load_ws import SCENE  # the walled-in goal: a run that grows until its budget

from pathviz.run import collect, plan
from pathviz.scenario import parse_scenario
from pathviz.web.app import create_app
from pathviz.web.settings import Settings

log = logging.getLogger("bench_pacing")

LONG = {"max_nodes": 50_000, "time_limit": 30.0, "goal_bias": 0.0, "flood_fill": False}


def frames(ws, seconds: float) -> list[tuple[float, int]]:  # type: ignore[no-untyped-def]
    """(arrival time, events) of each ``events`` frame for ``seconds``."""
    out, end = [], time.perf_counter() + seconds
    while time.perf_counter() < end:
        m = json.loads(ws.receive_text())
        if m["type"] == "events":
            out.append((time.perf_counter(), len(m["events"])))
    return out


def stream(app, seconds: float, **plan_fields) -> list[tuple[float, int]]:  # type: ignore[no-untyped-def]
    with TestClient(app) as c, c.websocket_connect("/ws/plan") as ws:
        ws.send_text(json.dumps({"type": "plan", "scenario": SCENE, "planner": "rrt",
                                 "params": LONG, **plan_fields}))
        got = frames(ws, seconds)
        ws.send_text(json.dumps({"type": "cancel"}))
    return got


def settings(db: Path, **values: float) -> Settings:
    if "allowed_hosts" in Settings.model_fields:  # the test client's Host must be let in
        values["allowed_hosts"] = ("testserver",)  # type: ignore[assignment]
    return Settings(db_path=db, **values)


def main() -> None:
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    db = Path(tempfile.mkdtemp()) / "bench.db"
    sized = {"max_nodes": 3000, "goal_bias": 0.0}
    collect(plan(parse_scenario(SCENE), "rrt", sized, 0))  # compiles the numba kernels
    t0 = time.perf_counter()
    n = len(collect(plan(parse_scenario(SCENE), "rrt", sized, 0), keep=True).events)
    lib_rate = n / (time.perf_counter() - t0)

    app = create_app(settings(db, frame_interval_s=0.05, max_events_per_frame=10))
    got = stream(app, 1.5)
    gaps = [b[0] - a[0] for a, b in zip(got[1:], got[2:], strict=False)]
    log.info("frame interval 50 ms: median gap %.1f ms, shortest %.1f ms (%d frames)",
             1000 * statistics.median(gaps), 1000 * min(gaps), len(got))

    app = create_app(settings(db))
    for speed in (20, 100, 1000, None):
        got = stream(app, 2.0, speed=speed)
        span = got[-1][0] - got[0][0]
        rate = sum(k for _, k in got[1:]) / span if span > 0 else float("nan")
        peer = f"asked {speed}" if speed else f"library alone {lib_rate:.0f}"
        log.info("speed %s: %.0f events/s delivered (%s)", speed, rate, peer)

    with TestClient(app) as c:
        with c.websocket_connect("/ws/plan") as ws:
            ws.send_text(json.dumps({"type": "plan", "scenario": SCENE, "planner": "rrt",
                                     "params": LONG}))
            frames(ws, 0.3)
            t0 = time.perf_counter()  # the socket closes as the block ends
        while any(t.name.startswith("pathviz-run") for t in threading.enumerate()):
            time.sleep(0.005)
        log.info("socket closed: planner thread ended after %.0f ms (protocol: within 1 s)",
                 1000 * (time.perf_counter() - t0))


if __name__ == "__main__":
    main()
