"""Lessons 5 and 6 in Chromium: the combinatorial planners' demos stream and run to their end,
every line of their pseudocode is highlighted on the way, the exercises score a right and a wrong
answer against the server's next step, the quadtree's depth decides whether the maze has a path,
and the Voronoi roadmap keeps more clearance than the visibility graph on the same scene."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
import shapely

from pathviz import collect, load_example, plan
from pathviz.combinatorial.quadtree_cells import CellState, decompose
from pathviz.models import build_model

from .conftest import RESULTS
from .test_lessons_core import Lesson

pytestmark = pytest.mark.timeout(180)

# Every value data-current takes (several events may be applied in one frame: the old values).
WATCH = """(ids) => { window.seenLines = {}; for (const id of ids) {
  const ol = document.getElementById(id), seen = window.seenLines[id] = [];
  new MutationObserver((records) => { for (const r of records) seen.push(r.oldValue);
    seen.push(ol.dataset.current); }).observe(ol, { attributes: true,
    attributeFilter: ["data-current"], attributeOldValue: true }); } }"""
LINES = """(id) => [...document.querySelectorAll(`#${id} li[data-line]`)]
  .map((li) => li.dataset.line)"""


@pytest.fixture()
def lesson(browser_context: Any, live_server: str) -> Iterator[Lesson]:
    les = Lesson(browser_context.new_page(), live_server)
    yield les
    les.clean()


def fast(lesson: Lesson, demo: str) -> None:
    """Play the demo's stream as fast as the server sends it (the lesson's pace is for people)."""
    lesson.demo(demo, "d.sr.app.store.set({speed: null})")


def run_to_end(lesson: Lesson, demo: str, *codes: str, watch: bool = True) -> dict[str, list[str]]:
    if watch:
        lesson.page.evaluate(WATCH, list(codes))
    fast(lesson, demo)
    lesson.click(demo, "demo-run")
    lesson.wait_state(demo, "done", timeout=60_000)
    return lesson.page.evaluate("() => window.seenLines")


def every_line_highlighted(lesson: Lesson, seen: dict[str, list[str]], skip: set[str]) -> None:
    for code, lines in seen.items():
        assert set(lesson.page.evaluate(LINES, code)) - skip <= set(lines), code


def shot(lesson: Lesson, demo: str, name: str) -> None:
    RESULTS.mkdir(exist_ok=True)
    lesson.page.locator(f"#{demo}").screenshot(path=str(RESULTS / f"{name}.png"))


STATE = """(id) => { const d = window.pathvizLessons.demos.get(id), tr = d.track;
  return { frontier: [...tr.frontier].map(([v, e]) => [v, e.g]), settled: tr.settled,
    closed: [...tr.closed], near: tr.adj.get(tr.settled.id) ?? [],
    xy: Object.fromEntries(tr.vertices), goal: d.sr.scenario.goal.slice(0, 2),
    astar: d.sr.app.state.settings.params.search === "astar" }; }"""


def next_settled(lesson: Lesson, demo: str, best: bool) -> list[float]:
    """Where to click: the vertex the search settles next by its own rule (least f once the
    vertex just settled has relaxed its edges), or for a wrong answer one of clearly larger f."""
    s = lesson.page.evaluate(STATE, demo)
    xy = {int(k): np.asarray(v) for k, v in s["xy"].items()}
    g = {v: gv for v, gv in s["frontier"]}
    here = s["settled"]
    for w in s["near"]:
        if w not in s["closed"]:
            g[w] = min(g.get(w, np.inf), here["g"] + float(np.linalg.norm(xy[w] - xy[here["id"]])))
    h = {v: float(np.linalg.norm(xy[v] - s["goal"])) if s["astar"] else 0.0 for v in g}
    ranked = sorted((gv + h[v], v) for v, gv in g.items())
    if best:
        return list(xy[ranked[0][1]])
    worse = [v for f, v in ranked if f > ranked[0][0] + 1.0]
    assert worse, ranked
    return list(xy[worse[-1]])


def next_cell(settled: list[int], right: bool) -> list[float]:
    """A point inside the cell the library's search enters next after the vertices ``settled``
    (A* on maze_holonomic's vertical decomposition), or inside one it entered before."""
    run = collect(plan(load_example("maze_holonomic"), "trapezoid", {"search": "astar"}, seed=1),
                  keep=True)
    cells = [shapely.Polygon(e.polygon) for e in run.events if e.type == "cell"]
    at = {e.id: shapely.Point(e.pose[:2]) for e in run.events if e.type == "node" and e.tree == 2}
    order = [e.id for e in run.events if e.type == "expand"]
    assert order[:len(settled)] == settled  # the page shows the library's run

    def inside(v: int) -> int | None:
        return next((k for k, c in enumerate(cells) if c.buffer(-1e-6).contains(at[v])), None)

    entered = {inside(v) for v in settled} - {None}
    nxt = next(c for c in map(inside, order[len(settled):]) if c is not None and c not in entered)
    # wrong: an entered cell at least a metre from the next one
    k = nxt if right else next(c for c in entered if cells[c].distance(cells[nxt]) > 1.0)
    p = cells[k].representative_point()
    return [p.x, p.y]


def test_cell_decomposition_runs_and_scores(lesson):
    lesson.open("/tutorials/cell-decomposition")
    for demo in ("demo-trapezoid", "demo-quadtree", "demo-search"):
        lesson.wait_state(demo, "idle")
    assert lesson.page.locator("main .katex").count() > 20
    assert lesson.page.locator("main .katex-error").count() == 0
    # which cell does the search enter next: the library's run says; a cell entered already is wrong
    demo = "demo-trapezoid"
    lesson.page.evaluate(WATCH, ["alg-trapezoid", "alg-search"])
    fast(lesson, demo)
    for right in (True, False):
        lesson.click(demo, "demo-predict")
        lesson.page.wait_for_selector(f"#{demo} .predict[data-state=asking]")
        order = lesson.demo(demo, "d.track.order")
        target = next_cell(order, right)
        lesson.click_world(demo, *target)
        assert lesson.result(demo) == ("right" if right else "wrong"), (
            target, order, lesson.page.text_content(f"#{demo} .predict-result"),
            lesson.demo(demo, "[d.predict.guess, d.track.order, [...d.track.entered]]"))
    # the vertical decomposition to its end: every line of both blocks lit on the way
    seen = run_to_end(lesson, demo, watch=False)
    every_line_highlighted(lesson, seen, {"fail"})  # the maze has a path
    readout = lesson.page.text_content("#demo-trapezoid .roadmap-readout")
    assert "Settled" in readout and " m, least clearance " in readout
    cells = lesson.demo("demo-trapezoid", "d.track.cells.size")
    assert cells > 10 and lesson.demo("demo-trapezoid", "d.track.solution !== null")
    shot(lesson, "demo-trapezoid", "lesson-cell-decomposition-trapezoid")

    # which vertex does Dijkstra settle next: the least f right, a larger one wrong
    demo = "demo-search"
    assert lesson.page.get_attribute(f"#{demo} [data-search=dijkstra]", "aria-pressed") == "true"
    fast(lesson, demo)
    for right in (True, False):
        lesson.click(demo, "demo-predict")
        lesson.page.wait_for_selector(f"#{demo} .predict[data-state=asking]")
        target = next_settled(lesson, demo, right)
        lesson.click_world(demo, *target)
        assert lesson.result(demo) == ("right" if right else "wrong"), (
            target, lesson.page.text_content(f"#{demo} .predict-result"),
            lesson.demo(demo, "[d.predict.guess, d.track.settled, d.ask]"))
    assert lesson.page.get_attribute(f"#{demo} .predict", "data-right") == "1"
    shot(lesson, demo, "lesson-cell-decomposition-settle")


def quarter_state(polygon: list[list[float]], depth: int) -> str:
    """The library's verdict on the quadtree cell with this box (maze_holonomic, its robot)."""
    sc = load_example("maze_holonomic")
    qt = decompose(np.asarray(sc.bounds, float), [np.asarray(o, float) for o in sc.obstacles],
                   build_model(sc.robot).rho, depth)
    p = np.asarray(polygon)
    box = np.array([p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max()])
    if np.any(np.all(np.abs(np.asarray(qt.split).reshape(-1, 4) - box) < 1e-9, axis=1)):
        return "mixed"  # split further: a cell of the tree above the leaves
    k = int(np.flatnonzero(np.all(np.abs(qt.boxes - box) < 1e-9, axis=1))[0])
    return CellState(int(qt.state[k])).name.lower()


def test_quadtree_depth_and_cell_states(lesson):
    lesson.open("/tutorials/cell-decomposition")
    demo = "demo-quadtree"
    lesson.wait_state(demo, "idle")
    fast(lesson, demo)
    # by keyboard alone: Enter on Predict, Tab to the answer (the first choice has the focus), Enter
    lesson.page.focus(f"#{demo} .demo-predict")
    lesson.page.keyboard.press("Enter")
    lesson.page.wait_for_selector(f"#{demo} .predict[data-state=asking]")
    truth = quarter_state(lesson.demo(demo, "d.ask.polygon"), 4)
    for _ in range(["free", "full", "mixed"].index(truth)):
        lesson.page.keyboard.press("Tab")
    lesson.page.keyboard.press("Enter")
    assert lesson.result(demo) == "right"
    shot(lesson, demo, "lesson-cell-decomposition-quadtree-predict")
    lesson.click(demo, "demo-run")
    lesson.wait_state(demo, "done", timeout=60_000)
    assert "no path at depth 4" in lesson.page.text_content(f"#{demo} .roadmap-readout")
    lesson.click(demo, "demo-reset")
    lesson.click(demo, "demo-predict")
    lesson.page.wait_for_selector(f"#{demo} .predict[data-state=asking]")
    slider = lesson.page.locator(f"#{demo} input[data-param=depth]")
    slider.fill("5")
    slider.dispatch_event("change")  # resets the demo: the question ends unanswered
    lesson.wait_state(demo, "idle")
    assert lesson.page.get_attribute(f"#{demo} .predict", "data-state") == "idle"
    assert lesson.page.locator(f"#{demo} .demo-predict").is_enabled()
    fast(lesson, demo)
    lesson.click(demo, "demo-run")
    lesson.wait_state(demo, "done", timeout=60_000)
    assert " m, least clearance " in lesson.page.text_content(f"#{demo} .roadmap-readout")
    run = collect(plan(load_example("maze_holonomic"), "quadtree", {"depth": 5}, seed=1))
    result = lesson.demo(demo, "d.result")  # counted afresh after the change of depth
    assert result["settled"] == run.finished.stats.iterations
    assert result["length"] == pytest.approx(run.finished.stats.path_length, rel=1e-9)
    shot(lesson, demo, "lesson-cell-decomposition-quadtree-depth5")


def retraction(start: list[float], goal: list[float]) -> list[float]:
    """Where the library's Voronoi planner joins the start to its diagram (open_holonomic)."""
    sc = load_example("open_holonomic").model_copy(update={"start": start, "goal": goal})
    run = collect(plan(sc, "voronoi", {}, seed=1), keep=True)
    join = next(e for e in run.events if e.type == "node" and e.tree == 0 and e.parent is not None)
    return [float(join.pose[0]), float(join.pose[1])]


def test_voronoi_keeps_clear_where_the_visibility_graph_hugs_in_czech(lesson):
    lesson.open("/cs/tutorials/voronoi-roadmap")
    for demo in ("demo-voronoi", "demo-visibility"):
        lesson.wait_state(demo, "idle")
    assert lesson.page.text_content("#demo-voronoi .demo-run").strip().endswith("Spustit")
    assert lesson.page.locator("main .katex").count() > 20
    assert lesson.page.locator("main .katex-error").count() == 0
    # where does the start retract to: the library's join point is right
    demo = "demo-voronoi"
    lesson.page.evaluate(WATCH, ["alg-voronoi", "alg-search-v"])
    fast(lesson, demo)
    lesson.click(demo, "demo-predict")
    lesson.page.wait_for_selector(f"#{demo} .predict[data-state=asking]")
    start, goal = (lesson.demo(demo, f"d.sr.scenario.{k}") for k in ("start", "goal"))
    assert (start, goal) == ([4, 7, 0], [26, 4, 0])
    assert lesson.demo(demo, "d.sr.run.lastEvent.tree") == 0  # the start shown, not its join
    lesson.click_world(demo, *retraction(start, goal))
    assert lesson.result(demo) == "right"
    shot(lesson, demo, "lesson-voronoi-roadmap-retract-cs")
    seen = run_to_end(lesson, demo, watch=False)
    every_line_highlighted(lesson, seen, {"fail"})
    assert "nejmenší odstup" in lesson.page.text_content(f"#{demo} .roadmap-readout")
    shot(lesson, demo, "lesson-voronoi-roadmap-cs")
    # the visibility graph on the same scene: shorter, at the robot's radius from the obstacles
    seen = run_to_end(lesson, "demo-visibility", "alg-visibility", "alg-search-v")
    every_line_highlighted(lesson, seen, {"fail"})
    rho = lesson.demo(demo, "d.sr.state.validation.robot_radius")
    voronoi, visibility = (lesson.demo(k, "d.result") for k in ("demo-voronoi", "demo-visibility"))
    assert visibility["clearance"] == pytest.approx(rho, rel=0.06)  # polygons up to 4.5 % out
    assert voronoi["clearance"] > 1.5 * visibility["clearance"]
    assert voronoi["length"] > visibility["length"]
    shot(lesson, "demo-visibility", "lesson-voronoi-roadmap-visibility-cs")


def test_a_planner_the_server_lacks_is_said_so(lesson):
    """A server without the Voronoi planner: its demo says so and offers no buttons; the other
    demo of the page runs as usual."""

    def without_voronoi(route: Any) -> None:
        planners = route.fetch().json()
        route.fulfill(json=[p for p in planners if p["name"] != "voronoi"])

    lesson.page.route("**/api/planners*", without_voronoi)
    lesson.open("/tutorials/voronoi-roadmap")
    lesson.wait_state("demo-voronoi", "unavailable")
    assert "no planner “voronoi”" in lesson.page.text_content("#demo-voronoi .narration")
    assert lesson.page.locator("#demo-voronoi button:enabled").count() == 0
    lesson.wait_state("demo-visibility", "idle")
