"""A car with a trailer in the applet: a streamed run's path drawn with both bodies, the
trailers-at-nodes overlay (T), and the hitch-angle gauge (role=meter) following the robot while
it drives along the path. One page and one run for the module; each test starts from its result."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import shapely
import shapely.affinity

from .conftest import RESULTS, Applet
from .pages import module_applet

pytestmark = [pytest.mark.browser, pytest.mark.timeout(120)]

PLANNER, SEED = "rrt", 2
SHOTS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"

# World points -> the canvas's RGB there (device pixels; the camera is the applet's own).
PIXELS = """(pts) => { const cam = window.pathviz.camera;
  const c = document.getElementById('scene');
  const img = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  return pts.map(([x, y]) => {
    const sx = Math.round((cam.width / 2 + (x - cam.cx) * cam.scale) * cam.dpr);
    const sy = Math.round((cam.height / 2 - (y - cam.cy) * cam.scale) * cam.dpr);
    const k = 4 * (sy * c.width + sx);
    return [img[k], img[k + 1], img[k + 2]]; }); }"""


@pytest.fixture(scope="module")
def page(chromium: Any, live_server: str) -> Iterator[Applet]:
    tour_done = "localStorage.setItem('pathviz.tour.v1', 'done');"
    for a in module_applet(chromium, live_server, tour_done):
        a.open_example("trailer_loading_bay")
        a.choose_planner(PLANNER)
        a.page.fill("#planner-form input[name=seed]", str(SEED))
        a.page.press("#planner-form input[name=seed]", "Tab")
        a.wait(f"p.settings.seed === {SEED}")
        a.set_speed(None)
        a.command("run")
        a.wait("p.mode === 'done' && p.layerComplete", timeout=60_000)
        assert a.get("solved"), a.get("statusText")
        yield a


@pytest.fixture()
def run(page: Applet) -> Applet:
    """The finished run as it was drawn: no overlay, not driving."""
    if page.get("driving") or page.get("drivePose"):
        page.command("stop")
    page.wait("!p.drivePose")
    if page.page.get_attribute("[data-overlay=trailers]", "aria-pressed") == "true":
        page.page.click("[data-overlay=trailers]")
        page.page.wait_for_selector("[data-overlay=trailers][aria-pressed=false]")
    _drawn(page)
    return page


def _drawn(page: Applet) -> None:
    """Wait until the frame loop has drawn twice more (a change shows in the next frame)."""
    page.page.evaluate("""() => new Promise((done) =>
        requestAnimationFrame(() => requestAnimationFrame(() => done(true))))""")


def _solution(page: Applet) -> dict[str, Any]:
    return next(e for e in page.get("events") if e["type"] == "solution")


def _bodies(pose: list[float], robot: dict[str, Any]) -> list[shapely.Polygon]:
    """The car's and the trailer's outlines at ``pose`` (the scenario format's geometry)."""
    x, y, th = pose[:3]
    tr = robot["trailer"]
    th1 = th - pose[3]
    hx, hy = x - tr["hitch_offset"] * math.cos(th), y - tr["hitch_offset"] * math.sin(th)
    ax, ay = hx - tr["hitch_length"] * math.cos(th1), hy - tr["hitch_length"] * math.sin(th1)
    out = []
    for (px, py, a), foot in (((x, y, th), robot["footprint"]), ((ax, ay, th1), tr["footprint"])):
        c, s_ = math.cos(a), math.sin(a)
        out.append(shapely.Polygon([(px + c * u - s_ * v, py + s_ * u + c * v) for u, v in foot]))
    return out


def _covers(run: Applet, poses: list[list[float]]) -> shapely.Geometry:
    """What is drawn over the run: the start and goal robots with their hitch bars, and the
    path's white halo (8 px wide)."""
    robot = run.get("scenario.robot")
    ends = (run.get("scenario.start"), run.get("scenario.goal"))
    parts = [shapely.MultiPoint([pose[:2]]).union(shapely.union_all(_bodies(pose, robot)))
             .convex_hull.buffer(0.3) for pose in ends]
    parts.append(shapely.LineString([q[:2] for q in poses]).buffer(6 / run.get("camera.scale")))
    return shapely.union_all(parts)


def _inside(poly: shapely.Polygon) -> list[float]:
    """A point inside the outline, off its long axis (where the path and arrows are drawn)."""
    c = poly.centroid
    r = shapely.affinity.rotate(shapely.LineString([(c.x - 5, c.y), (c.x + 5, c.y)]), 90, origin=c)
    cut = r.intersection(poly)
    q = cut.interpolate(0.3, normalized=True)
    return [q.x, q.y]


def test_the_path_is_drawn_with_both_bodies(run: Applet) -> None:
    sol = _solution(run)
    poses = sol["poses"]
    assert all(len(p) == 4 for p in poses)
    trailer = run.get("scenario.robot.trailer")
    picks = run.page.evaluate("""async ([poses, max]) => {
        const m = await import('/static/js/trailer_draw.js');
        let L = 0;
        for (let i = 1; i < poses.length; i++) {
          L += Math.hypot(poses[i][0] - poses[i-1][0], poses[i][1] - poses[i-1][1]);
        }
        return m.pathBodies(poses, max, Math.max(2.5, L / 14)); }""",
        [poses, trailer["max_hitch_angle"]])
    assert picks[0] == 0 and picks[-1] == len(poses) - 1 and len(picks) >= 5
    robot = run.get("scenario.robot")
    covers = _covers(run, poses)
    points = [_inside(b) for i in picks for b in _bodies(poses[i], robot)]
    points = [p for p in points if not covers.contains(shapely.Point(p))]
    assert len(points) >= 6
    drawn = run.page.evaluate(PIXELS, points)
    SHOTS.mkdir(parents=True, exist_ok=True)
    run.page.screenshot(path=str(SHOTS / "run-trailer.png"))
    run.command("clearRun")
    run.wait("p.received === 0")
    _drawn(run)
    bare = run.page.evaluate(PIXELS, points)
    run.command("undo")  # the run comes back
    run.wait("p.solved && p.layerComplete")
    err = sol["goal_error"]  # the goal is a region: where the path ends is said beside it
    assert math.dist(sol["end"][:2], run.get("scenario.goal")[:2]) == pytest.approx(err["position"])
    said = run.page.evaluate("""async (err) => (await import('/static/js/trailer_draw.js'))
        .goalErrorText(err)""", err)
    assert said == (f"ends {err['position']:.2f} m, {math.degrees(err['heading']):.1f}° of heading "
                    f"and {math.degrees(err['hitch']):.1f}° of hitch from the goal")
    changed = [a != b for a, b in zip(drawn, bare, strict=True)]
    # Each body is filled: a point inside it is drawn otherwise than the bare scene there.
    assert all(changed), [x for x in zip(points, drawn, bare, strict=True) if x[1] == x[2]]


def test_the_trailers_overlay_draws_a_trailer_at_every_node(run: Applet) -> None:
    nodes = [e["pose"] for e in run.get("events") if e["type"] == "node"]
    nodes = nodes[::max(1, len(nodes) // 120)]  # a sample of them, for a quick pixel read
    trailer = run.get("scenario.robot.trailer")
    # The hitch bar's middle (between hitch and trailer axle), where the overlay strokes a line.
    def bar(p: list[float]) -> list[list[float]]:
        th, th1 = p[2], p[2] - p[3]
        a = trailer["hitch_offset"]
        hx, hy = p[0] - a * math.cos(th), p[1] - a * math.sin(th)
        mx, my = hx - 1.5 * math.cos(th1), hy - 1.5 * math.sin(th1)
        return [[mx + dx, my + dy] for dx in (-0.06, 0, 0.06) for dy in (-0.06, 0, 0.06)]
    covers = _covers(run, _solution(run)["poses"])
    nodes = [p for p in nodes if not any(covers.contains(shapely.Point(q)) for q in bar(p))]
    assert len(nodes) >= 10
    points = [q for p in nodes for q in bar(p)]
    off = run.page.evaluate(PIXELS, points)
    run.page.keyboard.press("Escape")
    run.page.locator("#scene").focus()
    run.page.keyboard.press("t")
    run.page.wait_for_selector("[data-overlay=trailers][aria-pressed=true]")
    _drawn(run)
    on = run.page.evaluate(PIXELS, points)
    RESULTS.mkdir(exist_ok=True)
    run.page.screenshot(path=str(RESULTS / "trailer-applet-nodes.png"))
    hit = [any(off[k] != on[k] for k in range(9 * i, 9 * i + 9)) for i in range(len(nodes))]
    assert sum(hit) >= 0.9 * len(nodes), (sum(hit), len(nodes))


def test_the_gauge_follows_the_hitch_while_driving(run: Applet) -> None:
    gauge = run.page.locator("#hitch-box [role=meter]")
    assert run.page.is_visible("#hitch-box")
    assert gauge.get_attribute("aria-valuemax") == "60.2"  # 1.05 rad
    assert gauge.get_attribute("aria-valuemin") == "-60.2"
    assert float(gauge.get_attribute("aria-valuenow") or "nan") == pytest.approx(0.0)  # the start
    run.command("drive")
    run.wait("p.driving && p.drivePose !== null")
    seen = []
    for _ in range(16):  # about 2.5 s of the drive
        now = run.page.evaluate("""() => {
            const g = document.querySelector('#hitch-box [role=meter]');
            const p = window.pathviz.drivePose;
            return p && [p[3] * 180 / Math.PI, Number(g.getAttribute('aria-valuenow')),
                         g.getAttribute('aria-valuetext'), window.pathviz.driving]; }""")
        if now is None:
            break
        deg, shown, text, driving = now
        assert shown == pytest.approx(deg, abs=0.051)
        assert text.startswith(f"hitch angle {shown:.1f}°")
        seen.append(shown)
        if not driving:
            break
        run.page.wait_for_timeout(150)
    assert len(set(seen)) >= 5, seen  # the needle moved with the drive
    assert max(abs(s) for s in seen) > 5
    run.command("stop")
    run.wait("!p.drivePose")
    # the start's again
    assert float(gauge.get_attribute("aria-valuenow") or "nan") == pytest.approx(0.0)


def test_poses_near_the_jack_knife_limit_are_picked_and_told(run: Applet) -> None:
    """A stretch of poses near the limit gets its worst pose drawn, and the gauge says so."""
    got = run.page.evaluate("""async () => {
        const m = await import('/static/js/trailer_draw.js');
        const g = await import('/static/js/hitch_gauge.js');
        const poses = [0, 0.3, 0.96, 1.0, 1.02, 0.97, 0.5, 0.2].map((b, i) => [i * 0.3, 0, 0, b]);
        const states = [0.5, 0.95, 1.05].map((b) => g.limitState(b, 1.05));
        return [m.pathBodies(poses, 1.05, 100), states]; }""")
    assert got == [[0, 4, 7], ["ok", "near", "limit"]]
