"""Frame times of the applet while a 20,000-node run streams into it (not a test).

Serves the app (in a second process, niced so that the planner's CPU use disturbs the browser
less on a small machine), opens it in headless Chromium with RRT on maze_holonomic whose goal is
walled in (so the run only ends at max_nodes: the flood fill, which would prove the goal closed
off at once, is switched off), streams at full speed and records
requestAnimationFrame timestamps in the page, the applet's own work per frame and long tasks.
Then pans and zooms over the finished tree. Prints the median and the longest frame of each
phase, for the applet as it opens and in presenter mode (a larger canvas, lines drawn twice as
thick), each on a page of its own, and the ratio of the applet's work between them.

    .venv/bin/python benchmarks/bench_browser.py [--nodes 20000] [--range 0.5] [--nice 10]
        [--modes normal,presenter,presenter-1080p]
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


def measure(browser, base: str, session: dict, presenter: bool, size: tuple[int, int]) -> dict:
    """Stream the run, pan and zoom, scrub: one page, normal or in presenter mode."""
    page = browser.new_page(viewport={"width": size[0], "height": size[1]})
    page.on("pageerror", lambda e: sys.stderr.write(f"page error: {e}\n"))
    saved = json.dumps(json.dumps(session))
    page.add_init_script(f"localStorage.setItem('pathviz.session.v1', {saved});"
                         "localStorage.setItem('pathviz.tour.v1', 'done');")
    page.goto(base + "/")
    page.wait_for_selector("#applet[data-ready=true]")
    page.wait_for_function("() => window.pathviz.validation !== null")
    if presenter:
        page.keyboard.press("m")  # a key press: the browser grants full screen
        page.wait_for_function("() => window.pathviz.presenter !== 'off'")
        page.wait_for_timeout(300)
    canvas = page.locator("#scene").bounding_box()
    page.evaluate(RECORDER)
    t0 = time.perf_counter()
    page.keyboard.press("r")
    page.wait_for_function(
        "() => !['planning', 'paused'].includes(window.pathviz.mode)",
        timeout=600_000, polling=500)
    if page.evaluate("() => window.pathviz.mode") != "done":
        message = page.evaluate("() => window.pathviz.message")
        raise SystemExit(f"the run did not start: {message}")
    page.wait_for_function("() => window.pathviz.layerComplete", timeout=60_000)
    wall = time.perf_counter() - t0
    stream = page.evaluate(STOP)
    counts = page.evaluate("() => [window.pathviz.nodeCount, window.pathviz.edgeCount,"
                           " window.pathviz.received, window.pathviz.presenter]")

    # Pan and zoom over the finished tree: the layer is redrawn in time-boxed chunks.
    page.evaluate(RECORDER)
    cx, cy = canvas["x"] + canvas["width"] / 2, canvas["y"] + canvas["height"] / 2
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
        scrub.fill(str(int(frac * counts[2])))
        page.wait_for_function("() => window.pathviz.layerComplete", timeout=60_000)
    page.wait_for_timeout(200)
    seek = page.evaluate(STOP)
    page.close()
    return {"wall": wall, "counts": counts, "canvas": canvas, "stream": summary(stream),
            "view": summary(view), "seek": summary(seek)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=int, default=20_000)
    ap.add_argument("--range", type=float, default=0.5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--nice", type=int, default=10,
                    help="niceness of the server process (0: same priority as the browser)")
    ap.add_argument("--modes", default="normal,presenter",
                    help="comma-separated: normal, presenter (1280x720), presenter-1080p")
    args = ap.parse_args()
    from playwright.sync_api import sync_playwright

    modes = {"normal": (False, (1280, 720)), "presenter": (True, (1280, 720)),
             "presenter-1080p": (True, (1920, 1080))}
    server, base = serve(args.nice)
    session = {"scenario": scenario(), "speed": None,
               "settings": {"planner": "rrt", "seed": args.seed,
                            "params": {"range": args.range, "max_nodes": args.nodes,
                                       "max_iterations": 2_000_000, "time_limit": 120.0,
                                       "goal_bias": 0.05, "flood_fill": False}}}
    results = {}
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            for mode in args.modes.split(","):
                results[mode] = measure(browser, base, session, *modes[mode])
            browser.close()
    finally:
        server.terminate()
        server.wait(timeout=10)

    out = sys.stdout
    ok = True
    for mode, r in results.items():
        nodes, edges, events, shown = r["counts"]
        c = r["canvas"]
        out.write(f"== {mode} (presenter: {shown}; canvas {c['width']:.0f}x{c['height']:.0f} px)\n")
        out.write(f"run: {nodes} nodes, {edges} edges, {events} events in {r['wall']:.1f} s\n")
        for name, key in (("while streaming", "stream"), ("pan and zoom", "view"),
                          ("scrubbing the replay", "seek")):
            x = r[key]
            out.write(f"{name}: {x['frames']} frames at {x['fps']:.0f} fps; frame interval "
                      f"median {x['median_ms']:.1f} ms, p99 {x['p99_ms']:.1f} ms, max "
                      f"{x['max_ms']:.1f} ms ({x['over_50ms']} over 50 ms); applet work per "
                      f"frame median {x['work_median_ms']:.2f} ms, max {x['work_max_ms']:.1f} ms; "
                      f"{x['long_tasks']} long tasks (longest {x['longest_task_ms']:.0f} ms)\n")
        # At 60 Hz a frame interval cannot be below 16.7 ms: the median target is on the work.
        ok &= r["stream"]["work_median_ms"] < 16 and r["stream"]["max_ms"] <= 50 \
            and r["view"]["max_ms"] <= 50
    if "normal" in results:
        n = results["normal"]
        for mode, r in results.items():
            if mode == "normal":
                continue
            ratio = {k: r[k]["work_median_ms"] / max(n[k]["work_median_ms"], 1e-9)
                     for k in ("stream", "view", "seek")}
            out.write(f"{mode} against normal, applet work per frame (median): streaming "
                      f"{ratio['stream']:.2f}x, pan and zoom {ratio['view']:.2f}x, scrubbing "
                      f"{ratio['seek']:.2f}x\n")
    out.write("target (median < 16 ms, none > 50 ms): " + ("met" if ok else "NOT met") + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
