"""The applet in front of a class: pickers in view, the guided start, presenter mode, walled-in
goals said at once, kept rejected motions and the drawing fixes (labels, toast, colours)."""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest
from playwright.sync_api import expect

from .conftest import VIEWPORT, Applet

SHOTS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"
SEEN = "localStorage.setItem('pathviz.tour.v1', 'done');"


def session(scenario: dict[str, Any], planner: str = "rrt-connect", **params: Any) -> str:
    data = {"scenario": scenario, "speed": None,
            "settings": {"planner": planner, "seed": 1, "params": params}}
    return f"localStorage.setItem('pathviz.session.v1', {json.dumps(json.dumps(data))});"


def walled() -> dict[str, Any]:
    """The open field with a closed box of walls around its goal."""
    from pathviz import load_example

    sc = load_example("open_holonomic").model_dump(mode="json")
    gx, gy = sc["goal"][:2]
    boxes = [(gx - 2.5, gy - 2.5, gx + 2.5, gy - 2), (gx - 2.5, gy + 2, gx + 2.5, gy + 2.5),
             (gx - 2.5, gy - 2, gx - 2, gy + 2), (gx + 2, gy - 2, gx + 2.5, gy + 2)]
    sc["obstacles"] = [[[a, b], [c, b], [c, d], [a, d]] for a, b, c, d in boxes]
    return sc


@contextmanager
def opened(chromium: Any, live_server: str, path: str = "/", init: str = SEEN,
           viewport: dict[str, int] = VIEWPORT) -> Iterator[Applet]:
    """A page of its own (first visits need a fresh localStorage), closed with a check that it
    raised no errors."""
    ctx = chromium.new_context(viewport=viewport)
    ctx.set_default_timeout(15_000)
    if init:
        ctx.add_init_script(init)
    a = Applet(ctx.new_page(), live_server).open(path)
    try:
        yield a
    finally:
        ctx.close()
    assert not a.errors, a.errors


def box(a: Applet, sel: str) -> dict[str, float]:
    return a.page.locator(sel).bounding_box()


def test_robot_and_planner_are_chosen_at_the_top_at_1280x720(chromium, live_server):
    with opened(chromium, live_server, init="") as a:  # a first visit: the tour is open too
        a.wait("p.tourStep === 0")
        # On load, before any choice: the pickers show what the forms hold.
        shown = a.page.evaluate("""() => ['#pick-robot', '#pick-planner'].map((s) => {
            const e = document.querySelector(s); return [e.value, e.options.length]; })""")
        assert shown[0][0] == a.get("scenario.robot.model") and shown[0][1] >= 4
        assert shown[1][0] == a.get("settings.planner") and shown[1][1] >= 4
        SHOTS.mkdir(parents=True, exist_ok=True)
        a.page.screenshot(path=str(SHOTS / "guided-start.png"))
        for sel in ("#pick-robot", "#pick-planner"):
            b = box(a, sel)
            assert b["y"] >= 0 and b["y"] + b["height"] <= VIEWPORT["height"], sel
            assert b["x"] + b["width"] <= VIEWPORT["width"], sel
        a.page.select_option("#pick-planner", "prm")
        a.wait("p.settings.planner === 'prm'")
        assert a.page.locator("#planner-form select[name=planner]").input_value() == "prm"
        a.page.select_option("#pick-robot", "dubins")
        a.wait("p.scenario.robot.model === 'dubins'")
        # ... and the form's own choice shows in the picker.
        a.page.select_option("#planner-form select[name=planner]", "est")
        a.page.wait_for_function("() => document.querySelector('#pick-planner').value === 'est'")


def test_the_guided_start_opens_once_and_reopens_from_its_button(chromium, live_server):
    with opened(chromium, live_server, init="") as a:
        a.wait("p.tourStep === 0")
        tour = a.page.locator("#tour")
        assert a.page.locator(".tour-target").get_attribute("data-tool") == "polygon"
        lesson = tour.locator("[data-tour-lesson]")
        assert lesson.get_attribute("href") == "/tutorials/what-is-planning"
        targets = []
        for i in range(1, 5):
            a.page.click("#tour [data-tour=next]")
            a.wait(f"p.tourStep === {i}")
            targets.append(a.page.evaluate(
                "() => document.querySelector('.tour-target').matches("
                "'[data-tool=start], #picks, [data-command=run], .legend')"))
        assert targets == [True] * 4
        assert "purple" in tour.inner_text() and "vermillion" in tour.inner_text()
        a.page.click("#tour [data-tour=next]")  # Done
        a.wait("p.tourStep === null")
        assert a.page.locator(".tour-target").count() == 0
        a.page.reload()
        a.page.wait_for_selector("#applet[data-ready=true]")
        assert a.get("tourStep") is None and tour.is_hidden()  # remembered
        a.command("tour")
        a.wait("p.tourStep === 0")
        expect(a.page.locator("[data-command=tour]")).to_have_attribute("aria-expanded", "true")
        a.page.click("#tour [data-tour=close]")
        a.wait("p.tourStep === null")


def test_the_guided_start_in_czech_links_czech_lessons(chromium, live_server):
    with opened(chromium, live_server, "/cs/", init="") as a:
        a.wait("p.tourStep === 0")
        link = a.page.locator("#tour [data-tour-lesson]")
        assert link.get_attribute("href") == "/cs/tutorials/what-is-planning"
        text = a.page.locator("#tour [data-tour-text]").inner_text()
        assert text.startswith("Nakreslete překážky")
        assert "Průvodce" in a.page.inner_text("#tour h2")
        # Each panel of the side bar links its lesson, in Czech.
        hrefs = a.page.eval_on_selector_all(".sidebar details .learn a",
                                            "ls => ls.map(l => l.href)")
        lessons = [h.split("/cs/tutorials/", 1)[1] for h in hrefs if "/cs/tutorials/" in h]
        assert lessons == ["what-is-planning", "configuration-space", "rrt-connect",
                           "collision-detection#structures"], hrefs


def test_presenter_mode_at_1080p(chromium, live_server):
    with opened(chromium, live_server, viewport={"width": 1920, "height": 1080}) as a:
        a.open_example("maze_holonomic")
        normal = box(a, "#stage")
        a.page.keyboard.press("m")
        a.wait("p.presenter !== 'off' && p.drawScale === 2")
        expect(a.page.locator(".toolbar [data-command=presenter]")).to_have_attribute(
            "aria-pressed", "true")
        assert a.page.locator(".sidebar").is_hidden() and a.page.locator(".toolbar").is_hidden()
        stage = box(a, "#stage")
        assert stage["width"] > 1900 and stage["height"] > 900 > normal["height"]
        status_px = a.page.evaluate(
            "() => parseFloat(getComputedStyle(document.getElementById('status')).fontSize)")
        assert status_px >= 28  # was 14.7 px
        a.page.keyboard.press("r")  # keyboard driven
        a.wait("p.mode === 'done' && p.solved && p.layerComplete", timeout=60_000)
        a.page.wait_for_timeout(800)  # the last flashes fade
        SHOTS.mkdir(parents=True, exist_ok=True)
        a.page.screenshot(path=str(SHOTS / "presenter-1080p.png"))
        a.page.keyboard.press("Escape")
        a.wait("p.presenter === 'off' && p.drawScale === 1")
        expect(a.page.locator(".toolbar [data-command=presenter]")).to_have_attribute(
            "aria-pressed", "false")
        assert a.page.locator(".sidebar").is_visible()


def test_the_url_opens_presenter_mode(chromium, live_server):
    """Full screen needs a user gesture: refused, the window is used and ▣ asks again."""
    with opened(chromium, live_server, "/?present=1") as a:
        a.wait("p.presenter !== 'off' && p.drawScale === 2")
        mode = a.get("presenter")
        again = a.page.locator("[data-command=presenterFullscreen]")
        assert again.is_visible() == (mode == "window")
        assert box(a, "#stage")["height"] > 600
        a.page.click(".runbar [data-command=presenter]")  # Exit
        a.wait("p.presenter === 'off'")
        assert a.page.locator("[data-command=presenterFullscreen]").is_hidden()


def test_a_walled_in_goal_is_said_at_once(chromium, live_server):
    with opened(chromium, live_server, init=SEEN + session(walled(), "rrt")) as a:
        a.wait("p.validation !== null && p.goalFree === true")
        before = box(a, "#stage")
        a.command("run")
        a.wait("p.mode === 'done'", timeout=5_000)  # not the 10 s time limit
        assert a.get("nodeCount") == 0
        assert a.get("statusText").startswith("no path exists: the goal's region is closed off")
        assert a.get("message")["text"].startswith("no path exists (the goal's region")
        # The long status line is cut, not wrapped: the canvas keeps its size.
        assert box(a, "#stage")["height"] == before["height"]
        assert box(a, "#status")["height"] < 40


@pytest.fixture(scope="module")
def maze(chromium: Any, live_server: str) -> Iterator[Applet]:
    with opened(chromium, live_server) as a:
        a.open_example("maze_holonomic")
        a.choose_planner("rrt")
        yield a


def test_rejected_motions_can_all_stay(maze):
    a = maze
    before = box(a, "#stage")
    a.command("run")
    a.wait("p.mode === 'done'", timeout=60_000)
    rejected = a.get("counts.rejected")
    assert rejected > 6 and a.get("keptRejected") == 0
    a.page.keyboard.press("j")
    a.wait(f"p.keptRejected === {rejected}")
    expect(a.page.locator("[data-overlay=rejected]")).to_have_attribute("aria-pressed", "true")
    a.page.locator("#scrub").fill(str(a.get("received") // 2))  # replaying back keeps fewer
    a.wait(f"p.keptRejected < {rejected} && p.keptRejected === p.counts.rejected")
    a.page.keyboard.press("End")
    a.wait(f"p.keptRejected === {rejected}")
    a.screenshot("classroom-rejected-kept")
    a.page.click("[data-overlay=rejected]")
    a.wait("p.keptRejected === 0")
    # The scrub label's growing counts never wrap the run bar into a second line.
    assert box(a, ".runbar")["height"] < 50 and box(a, "#stage")["height"] == before["height"]


def test_the_outcome_toast_goes_when_an_edit_discards_the_run(maze):
    a = maze
    a.set_speed(None)
    a.command("run")
    a.wait("p.mode === 'done' && p.message && p.message.level === 'success'", timeout=60_000)
    toast = a.page.locator("#toast")
    assert toast.is_visible() and toast.inner_text().startswith("path found")
    a.page.keyboard.press("v")
    a.click_world(*a.page.evaluate("() => { const o = window.pathviz.scenario.obstacles[0];"
                                   " return [o[0][0] + 0.3, o[0][1] + 0.3]; }"))
    a.wait("p.selection === 0")
    a.page.keyboard.press("Delete")
    a.wait("p.obstacleCount === 4 && p.received === 0")
    toast.wait_for(state="hidden", timeout=2_000)
    a.page.keyboard.press("Control+z")
    a.wait("p.obstacleCount === 5")


def test_labels_stay_inside_and_apart(maze):
    a = maze
    a.open_example("dead_end_uturn_dubins")
    a.page.wait_for_timeout(200)
    boxes = a.page.evaluate("async () => (await import('/static/js/paint_scene.js')).lastLabels")
    assert len(boxes) == 2
    s, g = boxes
    apart = s["x"] + s["w"] <= g["x"] or g["x"] + g["w"] <= s["x"] \
        or s["y"] + s["h"] <= g["y"] or g["y"] + g["h"] <= s["y"]
    assert apart, boxes
    # A C-shaped obstacle's number goes inside it, where its centroid is not.
    inside = a.page.evaluate("""async () => {
        const { interiorPoint } = await import('/static/js/labels.js');
        const c = [[0, 0], [6, 0], [6, 1], [1, 1], [1, 5], [6, 5], [6, 6], [0, 6]];
        const [x, y] = interiorPoint(c);
        let hit = false;
        for (let i = 0, j = c.length - 1; i < c.length; j = i++) {
          const [ax, ay] = c[j], [bx, by] = c[i];
          if ((ay > y) !== (by > y) && x < ax + ((y - ay) * (bx - ax)) / (by - ay)) hit = !hit;
        }
        return { hit, x, y };
    }""")
    assert inside["hit"], inside  # the centroid (2.6, 3) lies in the C's mouth


def test_goal_tree_and_rejected_differ_for_colour_blind_eyes(maze):
    """The legend's swatches are the painter's colours, and goal tree and rejected stay far apart
    (CIE76 colour difference) under a deuteranopia and a protanopia simulation (Machado et al.
    2009, severity 1)."""
    a = maze
    got = a.page.evaluate("""async () => {
        const { COLORS } = await import('/static/js/palette.js');
        const sw = (c) => getComputedStyle(document.querySelector('.sw.' + c)).borderTopColor;
        return { tree1: COLORS.tree[1], rej: COLORS.collision, sw1: sw('tree1'), swr: sw('rej') };
    }""")
    rgb = {k: tuple(int(got[k][i:i + 2], 16) for i in (1, 3, 5)) for k in ("tree1", "rej")}
    assert got["sw1"] == "rgb({}, {}, {})".format(*rgb["tree1"])
    assert got["swr"] == "rgb({}, {}, {})".format(*rgb["rej"])
    deut = [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413],
            [-0.011820, 0.042940, 0.968881]]
    prot = [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216],
            [-0.003882, -0.048116, 1.051998]]

    def seen(m, c):
        """CIE L*a*b* of colour ``c`` (sRGB 0-255) as seen through the simulation ``m``."""
        lin = [((v / 255 + 0.055) / 1.055) ** 2.4 for v in c]
        r, g, b = (max(0.0, min(1.0, sum(m[i][j] * lin[j] for j in range(3)))) for i in range(3))
        xyz = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, \
            0.2126 * r + 0.7152 * g + 0.0722 * b, (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883
        fx, fy, fz = (t ** (1 / 3) if t > 0.008856 else 7.787 * t + 16 / 116 for t in xyz)
        return 116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)

    for m in (deut, prot):  # the old orange against vermillion: a colour difference of 18 and 25
        a_, b_ = seen(m, rgb["tree1"]), seen(m, rgb["rej"])
        assert sum((x - y) ** 2 for x, y in zip(a_, b_, strict=True)) ** 0.5 > 40
