"""The collision structures panel over the applet's scene, and the collision lesson's additions."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest
import shapely
from playwright.sync_api import expect

from .conftest import RESULTS, Applet
from .pages import module_applet
from .test_lessons_core import Lesson

LAYER_INK = """() => { const c = document.getElementById('structures-layer');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0; for (let i = 3; i < d.length; i += 4) if (d[i]) n++; return n; }"""


@pytest.fixture(scope="module")
def page(chromium: Any, live_server: str) -> Iterator[Applet]:
    yield from module_applet(chromium, live_server)


def _structures(a: Applet) -> dict[str, Any]:
    return a.get("structures")


def test_partitions_volumes_and_the_pointer_query_are_drawn(page: Applet) -> None:
    a = page
    a.open_example("maze_holonomic")
    assert a.get("structures.kind") == ""
    assert a.page.evaluate(LAYER_INK) == 0
    a.page.locator("#scene").focus()
    a.page.keyboard.press("u")  # the key cycles: uniform grid first, and opens the panel
    a.wait("p.structures.partition && p.structures.partition.kind === 'grid'")
    assert a.page.locator("#structures-panel").evaluate("d => d.open")
    grid = _structures(a)["partition"]
    sc = a.get("scenario")
    polys = [shapely.Polygon(o) for o in sc["obstacles"]]
    for cell in grid["cells"]:
        assert cell["obstacles"] == [j for j, p in enumerate(polys)
                                     if p.intersects(shapely.box(*cell["box"]))]
    assert a.page.evaluate(LAYER_INK) > 1000
    assert "cells visited" in a.page.locator("#structure-summary").inner_text()

    a.page.select_option("#structure-kind", "quadtree")
    expect(a.page.locator("#structure-threshold")).to_be_visible()
    expect(a.page.locator("#structure-cell")).to_be_hidden()
    a.wait("p.structures.partition && p.structures.partition.kind === 'quadtree'")
    coarse = len(_structures(a)["partition"]["cells"])
    a.page.locator("#structure-threshold").fill("1")
    a.wait(f"p.structures.partition.params.max_objects === 1 "
           f"&& p.structures.partition.cells.length > {coarse}")

    a.page.select_option("#volume-kind", "obb")
    a.wait("p.structures.volumes && p.structures.volumes.kind === 'obb'")
    vols = _structures(a)["volumes"]
    assert len(vols["robot"]) == 2 and len(vols["obstacles"]) == len(sc["obstacles"])

    a.page.check("#structure-pointer")
    inside = polys[2].representative_point()
    a.page.mouse.move(*a.xy(inside.x, inside.y))
    a.wait("p.structures.partition.query.colliding.includes(2) "
           "&& p.structures.volumes.poses.length === 1")
    q = _structures(a)["partition"]["query"]
    assert abs(q["pose"][0] - inside.x) < 0.2 and abs(q["pose"][1] - inside.y) < 0.2
    assert set(q["colliding"]) <= set(q["candidates"])
    a.screenshot("structures-quadtree-obb")


def test_counts_after_a_run_fill_the_table(page: Applet) -> None:
    a = page
    a.page.uncheck("#structure-pointer")
    a.set_speed(None)
    a.command("run")
    a.wait("p.mode === 'done'", timeout=30_000)
    a.page.click("#structure-count")
    a.page.wait_for_selector("#structure-counts[data-state=done]")
    counts = _structures(a)["counts"]
    rows = a.page.locator("#structure-counts tbody tr")
    assert rows.count() == 6
    assert rows.evaluate_all("rs => rs.map(r => r.dataset.kind)") == [
        "aabb", "obb", "circle", "hull", "discs", "exact"]
    exact = counts["exact"]["pairs"]
    nodes = sum(1 for e in a.get("events") if e["type"] in ("node", "rejected"))
    assert counts["poses"] >= nodes > 0
    for v in counts["volumes"]:
        assert v["pairs"] >= exact and v["wasted"] == v["pairs"] - exact
    hull = next(v for v in counts["volumes"] if v["kind"] == "hull")
    assert all(hull["pairs"] <= v["pairs"] for v in counts["volumes"] if v["kind"] != "discs")
    a.page.locator("#structure-counts").scroll_into_view_if_needed()
    a.screenshot("structures-counts")


def test_czech_panel(chromium: Any, live_server: str) -> None:
    for a in module_applet(chromium, live_server):
        a.open("/cs/")
        assert a.page.locator("#structures-panel summary").inner_text() == \
            "Struktury pro detekci kolizí"
        a.page.locator("#structures-panel summary").click()
        a.page.select_option("#structure-kind", "hgrid")
        a.wait("p.structures.partition && p.structures.partition.kind === 'hgrid'")
        assert "navštíveno buněk" in a.page.locator("#structure-summary").inner_text()
        a.screenshot("structures-hgrid-cs")


def test_lesson_demos_walk_the_broad_phase_and_count_the_volumes(chromium: Any,
                                                                 live_server: str) -> None:
    ctx = chromium.new_context(viewport={"width": 1280, "height": 900})
    try:
        lesson = Lesson(ctx.new_page(), live_server).open("/tutorials/collision-detection")
        page = lesson.page
        lesson.wait_state("demo-partition", "idle")
        lesson.wait_state("demo-volumes", "idle")
        page.click("#demo-partition [data-choice=quadtree]")
        assert lesson.demo("demo-partition", "d.kind") == "quadtree"
        seen = []
        for _ in range(4):
            lesson.click("demo-partition", "demo-step")
            page.wait_for_function("n => document.querySelector('#demo-partition')"
                                   ".dataset.steps == n", arg=str(len(seen) + 1))
            seen += lesson.current_line("alg-broad")
        assert seen == ["box", "cells", "collect", "narrow"]
        q = lesson.demo("demo-partition", "d.answer.query")
        assert set(q["colliding"]) <= set(q["candidates"])
        lesson.click("demo-partition", "demo-predict")
        page.wait_for_selector("#demo-partition .predict[data-state=asking]")
        assert lesson.current_line("alg-broad") == ["cells"]
        truth = len(lesson.demo("demo-partition", "d.answer.query.candidates"))
        right = "4+" if truth >= 4 else str(truth)
        page.click(f"#demo-partition .predict button:text-is('{right}')")
        assert lesson.result("demo-partition") == "right"
        assert lesson.current_line("alg-broad") == ["narrow"]
        lesson.click("demo-partition", "demo-run")
        lesson.wait_state("demo-partition", "done")
        totals = lesson.demo("demo-partition", "d.totals")
        k = len(lesson.demo("demo-partition", "d.scene.obstacles"))
        assert totals["hits"] <= totals["candidates"] < 30 * k
        assert "narrow-phase tests instead of" in page.text_content("#demo-partition .narration")

        rows = page.locator("#demo-volumes tr[data-kind]")
        assert rows.evaluate_all("rs => rs.map(r => r.dataset.kind)") == [
            "aabb", "obb", "circle", "hull", "discs", "exact"]
        counts = lesson.demo("demo-volumes", "d.counts")
        pairs = {v["kind"]: v["pairs"] for v in counts["volumes"]}
        assert min(pairs.values()) >= counts["exact"]["pairs"]
        assert pairs["hull"] <= min(pairs["aabb"], pairs["obb"], pairs["circle"])
        page.click("#demo-volumes [data-choice=circle]")
        assert page.get_attribute("#demo-volumes tr[data-kind=circle]", "aria-current") == "true"
        lesson.click("demo-volumes", "demo-run")
        lesson.wait_state("demo-volumes", "done")
        assert lesson.demo("demo-volumes", "d.totals.candidates") == pairs["circle"]
        RESULTS.mkdir(exist_ok=True)
        for demo in ("demo-partition", "demo-volumes"):
            page.locator(f"#{demo}").screenshot(path=str(RESULTS / f"lesson-{demo}.png"))
        lesson.open("/cs/tutorials/collision-detection")
        lesson.wait_state("demo-partition", "idle")
        assert page.text_content("#structures") == "Které překážky testovat: mřížky a stromy"
        lesson.clean()
    finally:
        ctx.close()


def test_a_scene_drawn_through_the_ui_is_partitioned_as_it_changes(page: Applet) -> None:
    """A rectangle drawn with the mouse lands in the cells it meets; a second one is added to
    the partition as soon as it is drawn."""
    a = page
    a.new_scene()
    a.page.locator("#scene").focus()
    a.page.select_option("#structure-kind", "grid")
    a.page.select_option("#volume-kind", "aabb")

    def draw(x0: float, y0: float, x1: float, y1: float) -> None:
        a.page.keyboard.press("p")
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)):
            a.click_world(x, y)

    draw(8, 4, 12, 9)
    a.wait("p.obstacleCount === 1 && p.mode === 'idle' && p.structures.partition "
           "&& p.structures.partition.cells.some((c) => c.obstacles.length)")
    draw(20, 12, 24, 16)
    a.wait("p.obstacleCount === 2 && p.structures.partition.cells.some((c) => "
           "c.obstacles.includes(1)) && p.structures.volumes.obstacles.length === 2")
    sc = a.get("scenario")
    polys = [shapely.Polygon(o) for o in sc["obstacles"]]
    for cell in _structures(a)["partition"]["cells"]:
        assert cell["obstacles"] == [j for j, p in enumerate(polys)
                                     if p.intersects(shapely.box(*cell["box"]))]
    boxes = _structures(a)["volumes"]["obstacles"]
    for b, p in zip(boxes, polys, strict=True):  # each obstacle's axis-aligned box
        assert shapely.Polygon(b["polygon"]).normalize().equals_exact(p.envelope.normalize(), 1e-9)
    a.screenshot("structures-drawn-scene")
