"""Editing the scene in a real browser: polygons by clicks, start and goal by drag, persistence."""

from __future__ import annotations

import json
import math

import pytest
from playwright.sync_api import expect

pytestmark = pytest.mark.browser


def test_draw_obstacle_by_clicks_and_refuse_self_intersection(applet):
    applet.new_scene()
    applet.page.keyboard.press("p")
    square = [(10, 5), (16, 5), (16, 11), (10, 11)]
    for x, y in square:
        applet.click_world(x, y)
    assert applet.get("mode") == "drawing"
    assert applet.get("draftPoints") == 4
    applet.click_world(*square[0])  # clicking the first vertex closes the polygon
    applet.wait("p.obstacleCount === 1 && p.mode === 'idle'")
    drawn = applet.get("scenario.obstacles[0]")
    flat = [v for p in sorted(map(tuple, drawn)) for v in p]
    assert flat == pytest.approx([v for p in sorted(square) for v in p], abs=0.05)

    # A bow tie: the fourth vertex would cross the first edge, so it is refused with a reason.
    for x, y in [(20, 5), (26, 11), (26, 5)]:
        applet.click_world(x, y)
    applet.click_world(20, 11)
    assert applet.get("draftPoints") == 3
    assert "self-intersecting" in applet.get("draftProblem")
    expect(applet.page.locator("#toast")).to_contain_text("refused")
    expect(applet.page.locator("#status")).to_contain_text("self-intersecting")
    applet.screenshot("editing-refused-polygon")
    applet.page.keyboard.press("Escape")
    assert applet.get("mode") == "idle" and applet.get("obstacleCount") == 1

    # Enter closes a polygon too; undo and redo walk through the edits.
    for x, y in [(20, 14), (24, 14), (22, 17)]:
        applet.click_world(x, y)
    applet.page.keyboard.press("Enter")
    applet.wait("p.obstacleCount === 2")
    applet.page.keyboard.press("Control+z")
    applet.wait("p.obstacleCount === 1")
    applet.page.keyboard.press("Control+Shift+z")
    applet.wait("p.obstacleCount === 2")


def test_select_move_and_delete_obstacle(applet):
    applet.new_scene()
    applet.page.keyboard.press("p")
    for x, y in [(10, 5), (14, 5), (14, 9), (10, 9)]:
        applet.click_world(x, y)
    applet.page.keyboard.press("Enter")
    applet.wait("p.obstacleCount === 1")
    applet.page.keyboard.press("v")
    applet.drag_world((12, 7), (15, 8))  # press inside selects it, dragging moves it
    assert applet.get("selection") == 0
    xs = [p[0] for p in applet.get("scenario.obstacles[0]")]
    assert min(xs) == pytest.approx(13, abs=0.1)
    applet.drag_world((17, 10), (17.5, 10.5))  # drag a vertex
    pts = applet.get("scenario.obstacles[0]")
    assert any(abs(x - 17.5) < 0.1 and abs(y - 10.5) < 0.1 for x, y in pts)
    applet.page.keyboard.press("Delete")
    applet.wait("p.obstacleCount === 0")


def test_place_start_and_goal_by_drag(applet):
    applet.new_scene()
    applet.page.keyboard.press("s")
    applet.drag_world((5, 5), (8, 8))  # press: position, drag: heading
    start = applet.get("scenario.start")
    assert start[:2] == pytest.approx([5, 5], abs=0.05)
    assert start[2] == pytest.approx(math.pi / 4, abs=0.02)
    applet.page.keyboard.press("g")
    applet.drag_world((24, 15), (24, 11))
    goal = applet.get("scenario.goal")
    assert goal[:2] == pytest.approx([24, 15], abs=0.05)
    assert goal[2] == pytest.approx(-math.pi / 2, abs=0.02)
    applet.wait("p.startFree === true && p.goalFree === true")
    applet.screenshot("editing-start-goal")

    # The scene survives a reload (localStorage).
    applet.page.reload()
    applet.page.wait_for_selector("#applet[data-ready=true]")
    assert applet.get("scenario.start")[:2] == pytest.approx([5, 5], abs=0.05)
    assert applet.get("scenario.goal")[2] == pytest.approx(-math.pi / 2, abs=0.02)


def test_colliding_start_is_shown_and_refused(applet):
    applet.open_example("open_holonomic")
    box = applet.get("scenario.obstacles[2]")
    cx = sum(p[0] for p in box) / len(box)
    cy = sum(p[1] for p in box) / len(box)
    applet.page.keyboard.press("s")
    applet.click_world(cx, cy)
    applet.wait("p.startFree === false")
    expect(applet.page.locator("#problems")).to_contain_text("start")
    expect(applet.page.locator("#problems")).to_contain_text("collides with obstacle 2")
    expect(applet.page.locator("[data-command=run]")).to_be_disabled()  # with the reason shown
    applet.page.keyboard.press("r")
    applet.wait("p.message && p.message.level === 'error' && p.mode === 'idle'")
    expect(applet.page.locator("#toast")).to_contain_text("not run")
    expect(applet.page.locator("#toast")).to_contain_text("collides with obstacle 2")
    applet.screenshot("editing-colliding-start")


def test_help_overlay_lists_shortcuts(applet):
    applet.page.keyboard.press("?")
    dialog = applet.page.locator("#help-dialog")
    assert dialog.is_visible()
    assert dialog.locator("tr").count() >= 20
    applet.screenshot("help")
    applet.page.keyboard.press("Escape")
    expect(dialog).to_be_hidden()


def test_download_and_upload_scenario_file(applet, tmp_path):
    applet.open_example("parallel_parking_reeds_shepp")
    with applet.page.expect_download() as info:
        applet.command("download")
    path = tmp_path / info.value.suggested_filename
    info.value.save_as(path)
    data = json.loads(path.read_text())
    assert data["robot"]["model"] == "reeds_shepp" and len(data["obstacles"]) == 3
    assert data["pathviz"]["planner"] == applet.get("settings.planner")  # optional extra field

    applet.new_scene()
    assert applet.get("obstacleCount") == 0
    applet.page.set_input_files("#upload", str(path))
    applet.wait("p.obstacleCount === 3 && p.scenario.robot.model === 'reeds_shepp'")

    bad = tmp_path / "bad.json"
    bad.write_text('{"bounds": [0, 0, 10]}')
    applet.page.set_input_files("#upload", str(bad))
    applet.wait("p.message && p.message.level === 'error'")
    expect(applet.page.locator("#toast")).to_contain_text("bounds")
    assert applet.get("obstacleCount") == 3

    # A file without "obstacles" is refused, not read as an empty scene.
    data.pop("obstacles")
    bare = tmp_path / "bare.json"
    bare.write_text(json.dumps(data))
    applet.page.set_input_files("#upload", str(bare))
    expect(applet.page.locator("#toast")).to_contain_text("obstacles: required")
    assert applet.get("obstacleCount") == 3


def test_trailer_hitch_angle_is_set_by_dragging_its_handle(applet):
    applet.open_example("trailer_loading_bay")
    start = applet.get("scenario.start")
    assert len(start) == 4 and start[3] == 0
    handle = applet.page.evaluate("""async () => {
        const { hitchHandle } = await import("/static/js/handles.js");
        const p = window.pathviz;
        return hitchHandle(p.scenario.robot, p.scenario.start, p.camera.scale);
    }""")
    # Swing the trailer's far end sideways: the hitch angle follows, within the jack-knife limit.
    applet.drag_world((handle[0], handle[1]), (handle[0], handle[1] + 2.5))
    hitch = applet.get("scenario.start")[3]
    limit = applet.get("scenario.robot.trailer.max_hitch_angle")
    assert 0.3 < abs(hitch) <= limit + 1e-9
    applet.screenshot("editing-trailer-hitch")
