"""Frame times of the applet while a 20,000-node run streams into it (not a test).

Serves the app (in a second process, niced so that the planner's CPU use disturbs the browser
less on a small machine), opens it in headless Chromium with RRT on maze_holonomic whose goal is
walled in (so the run only ends at max_nodes: the flood fill, which would prove the goal closed
off at once, is switched off), streams at full speed and records
requestAnimationFrame timestamps in the page, the applet's own work per frame and long tasks.
Then pans and zooms over the finished tree. Prints the median and the longest frame of each
phase.

    .venv/bin/python benchmarks/bench_browser.py [--nodes 20000] [--range 0.5] [--nice 10]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from pathviz.scenario import load_example

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]

RECORDER = """() => {
  const frames = [];
  const gen = (window.__gen = (window.__gen || 0) + 1);
  window.__frames = frames;
  window.__longTasks = [];
  window.__work0 = window.pathviz.frameWork.length;
  try {
    new PerformanceObserver((l) => {
      for (const e of l.getEntries()) window.__longTasks.push(e.duration);
    }).observe({ type: "longtask" });
  } catch (e) { /* not supported */ }
  const loop = (t) => {
    if (window.__gen === gen) { frames.push(t); requestAnimationFrame(loop); }
  };
  requestAnimationFrame(loop);
}"""
STOP = """() => { window.__gen++; return {frames: window.__frames, longTasks: window.__longTasks,
  work: window.pathviz.frameWork.slice(window.__work0)}; }"""


def serve(nice: int) -> tuple[subprocess.Popen[str], str]:
    """The server in its own process (niced by ``nice``), so its planner thread competes less
    with the browser for the CPU; returns the process and the base URL."""
    db = Path(tempfile.mkdtemp()) / "bench.db"
    env = {**os.environ, "PATHVIZ_MAX_RUN_SECONDS": "300", "PATHVIZ_MAX_RUN_NODES": "200000"}
    code = f"from pathviz.web.app import serve; serve('127.0.0.1', 0, {str(db)!r})"
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True,
                            env=env, preexec_fn=(lambda: os.nice(nice)) if nice else None)
    assert proc.stdout is not None
    line = proc.stdout.readline()
    if "http://" not in line:
        proc.kill()
        raise SystemExit(f"the server did not start: {line!r}")
    return proc, line[line.index("http://"):].strip().rstrip("/")


def scenario() -> dict:
    sc = load_example("maze_holonomic").model_dump(mode="json")
    gx, gy = sc["goal"][:2]
    r0, r1, t = 2.0, 2.5, 0.5  # a closed box of walls around the goal: no path exists
    x0, y0, x1, y1 = gx - r1, gy - r1, gx + r1, gy + r1
    sc["obstacles"] += [
        [[x0, y0], [x1, y0], [x1, y0 + t], [x0, y0 + t]],
        [[x0, y1 - t], [x1, y1 - t], [x1, y1], [x0, y1]],
        [[x0, y0], [x0 + t, y0], [x0 + t, y1], [x0, y1]],
        [[x1 - t, y0], [x1, y0], [x1, y1], [x1 - t, y1]],
    ]
    assert r0 < r1 - t + 0.01
    sc["name"] = "maze_holonomic_walled"
    sc["solvable"] = False
    return sc


def summary(rec: dict) -> dict[str, float]:
    """Frame intervals (rAF timestamps), the applet's work per frame, and long tasks."""
    frames, work = rec["frames"], rec["work"] or [0.0]
    dts = [b - a for a, b in zip(frames, frames[1:], strict=False)] or [float("nan")]
    return {"frames": len(dts), "median_ms": statistics.median(dts), "max_ms": max(dts),
            "p99_ms": sorted(dts)[int(0.99 * (len(dts) - 1))],
            "over_50ms": sum(d > 50 for d in dts),
            "fps": 1000 * len(dts) / max(1e-9, frames[-1] - frames[0]) if len(frames) > 1 else 0,
            "work_median_ms": statistics.median(work), "work_max_ms": max(work),
            "long_tasks": len(rec["longTasks"]), "longest_task_ms": max(rec["longTasks"] or [0])}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=int, default=20_000)
    ap.add_argument("--range", type=float, default=0.5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--nice", type=int, default=10,
                    help="niceness of the server process (0: same priority as the browser)")
    args = ap.parse_args()
    from playwright.sync_api import sync_playwright

    server, base = serve(args.nice)
    session = {"scenario": scenario(), "speed": None,
               "settings": {"planner": "rrt", "seed": args.seed,
                            "params": {"range": args.range, "max_nodes": args.nodes,
                                       "max_iterations": 2_000_000, "time_limit": 120.0,
                                       "goal_bias": 0.05, "flood_fill": False}}}
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            page = browser.new_page(viewport={"width": 1280, "height": 720})
            page.on("pageerror", lambda e: sys.stderr.write(f"page error: {e}\n"))
            saved = json.dumps(json.dumps(session))
            page.add_init_script(f"localStorage.setItem('pathviz.session.v1', {saved})")
            page.goto(base + "/")
            page.wait_for_selector("#applet[data-ready=true]")
            page.wait_for_function("() => window.pathviz.validation !== null")
            page.evaluate(RECORDER)
            t0 = time.perf_counter()
            page.click("[data-command=run]")
            page.wait_for_function(
                "() => !['planning', 'paused'].includes(window.pathviz.mode)",
                timeout=600_000, polling=500)
            if page.evaluate("() => window.pathviz.mode") != "done":
                message = page.evaluate("() => window.pathviz.message")
                sys.stderr.write(f"the run did not start: {message}\n")
                return 1
            page.wait_for_function("() => window.pathviz.layerComplete", timeout=60_000)
            wall = time.perf_counter() - t0
            stream = page.evaluate(STOP)
            nodes = page.evaluate("() => window.pathviz.nodeCount")
            edges = page.evaluate("() => window.pathviz.edgeCount")
            events = page.evaluate("() => window.pathviz.received")

            # Pan and zoom over the finished tree: the layer is redrawn in time-boxed chunks.
            page.evaluate(RECORDER)
            box = page.locator("#scene").bounding_box()
            cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
            page.mouse.move(cx, cy)
            page.mouse.down(button="middle")  # the middle button always pans
            for i in range(40):
                page.mouse.move(cx + 4 * i, cy + 2 * i)
            page.mouse.up(button="middle")
            for _ in range(10):
                page.mouse.wheel(0, -120)
                page.wait_for_timeout(30)
            page.wait_for_function("() => window.pathviz.layerComplete", timeout=60_000)
            page.wait_for_timeout(300)
            view = page.evaluate(STOP)

            # Scrub the replay over the whole tree (view fitted again): back to a quarter,
            # forwards to three quarters, then the end.
            page.keyboard.press("f")
            page.wait_for_function("() => window.pathviz.layerComplete", timeout=60_000)
            page.evaluate(RECORDER)
            scrub = page.locator("#scrub")
            for frac in (0.25, 0.75, 1.0):
                scrub.fill(str(int(frac * events)))
                page.wait_for_function("() => window.pathviz.layerComplete", timeout=60_000)
            page.wait_for_timeout(200)
            seek = page.evaluate(STOP)
            browser.close()
    finally:
        server.terminate()
        server.wait(timeout=10)

    s, v, k = summary(stream), summary(view), summary(seek)
    out = sys.stdout
    out.write(f"run: {nodes} nodes, {edges} edges, {events} events in {wall:.1f} s\n")
    for name, r in (("while streaming", s), ("pan and zoom", v), ("scrubbing the replay", k)):
        out.write(f"{name}: {r['frames']} frames at {r['fps']:.0f} fps; frame interval median "
                  f"{r['median_ms']:.1f} ms, p99 {r['p99_ms']:.1f} ms, max {r['max_ms']:.1f} ms "
                  f"({r['over_50ms']} over 50 ms); applet work per frame median "
                  f"{r['work_median_ms']:.2f} ms, max {r['work_max_ms']:.1f} ms; "
                  f"{r['long_tasks']} long tasks (longest {r['longest_task_ms']:.0f} ms)\n")
    # At 60 Hz a frame interval cannot be below 16.7 ms: the median target is on the work.
    ok = s["work_median_ms"] < 16 and s["max_ms"] <= 50 and v["max_ms"] <= 50
    out.write("target (median < 16 ms, none > 50 ms): " + ("met" if ok else "NOT met") + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
