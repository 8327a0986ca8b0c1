"""Obstacle tools in a real browser: rectangle and regular polygon by drag, snap to grid,
duplicate, clear run, and undo/redo over all of them. One page for the module."""

from __future__ import annotations

import math
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from playwright.sync_api import expect

from .conftest import Applet
from .pages import flat, module_applet

pytestmark = pytest.mark.browser

SHOTS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"


@pytest.fixture(scope="module")
def page_applet(chromium: Any, live_server: str) -> Iterator[Applet]:
    yield from module_applet(chromium, live_server)


def obstacles(a: Applet) -> list[list[list[float]]]:
    return a.get("scenario.obstacles")  # type: ignore[no-any-return]


def snap_button(a: Applet) -> Any:
    return a.page.locator("[data-command=toggleSnap]")


def test_rectangle_by_drag_then_snapped(page_applet: Applet) -> None:
    a = page_applet
    a.new_scene()
    a.page.click("[data-tool=rect]")
    assert a.get("tool") == "rect"
    a.drag_world((5.3, 4.2), (9.7, 7.9))
    a.wait("p.obstacleCount === 1")
    (rect,) = obstacles(a)
    assert len(rect) == 4
    corners = [[5.3, 4.2], [5.3, 7.9], [9.7, 4.2], [9.7, 7.9]]
    assert flat(sorted(rect)) == pytest.approx(flat(corners), abs=0.05)
    assert a.get("selection") == 0

    button = snap_button(a)
    button.click()
    expect(button).to_have_attribute("aria-pressed", "true")
    step = float(button.get_attribute("data-step"))
    expect(button).to_contain_text(f"{step:g} m")
    a.drag_world((10.3, 4.2), (14.6, 8.4))
    a.wait("p.obstacleCount === 2")
    snapped = obstacles(a)[1]
    for x, y in snapped:  # every corner on the grid drawn
        assert x / step == pytest.approx(round(x / step), abs=1e-9)
        assert y / step == pytest.approx(round(y / step), abs=1e-9)
    assert step == 1.0  # the default view of a 30 x 20 m scene at 1280 x 720 draws 1 m lines
    assert sorted(map(tuple, snapped)) == [(10, 4), (10, 8), (15, 4), (15, 8)]

    # A drag that ends where it began draws nothing and says how to draw.
    a.drag_world((20, 15), (20, 15), steps=1)
    expect(a.page.locator("#toast")).to_contain_text("drag to draw")
    assert a.get("obstacleCount") == 2


def test_regular_polygon_by_drag_with_sides_control(page_applet: Applet) -> None:
    a = page_applet
    a.page.click("[data-tool=ngon]")
    sides = a.page.locator("#ngon-sides")
    expect(sides).to_have_value("6")
    before = a.get("obstacleCount")
    a.drag_world((20.2, 10.1), (23.4, 9.8))  # snapping is on: centre (20, 10), a vertex at (23, 10)
    a.wait(f"p.obstacleCount === {before + 1}")
    hexagon = obstacles(a)[-1]
    expected = [[20 + 3 * math.cos(k * math.pi / 3), 10 + 3 * math.sin(k * math.pi / 3)]
                for k in range(6)]
    assert flat(hexagon) == pytest.approx(flat(expected), abs=1e-6)
    a.screenshot("obstacle-tools")
    a.page.screenshot(path=str(SHOTS / "obstacle-tools.png"))

    # A bad number of sides is refused, naming the field, and nothing is drawn with the old one.
    sides.fill("2")
    sides.press("Tab")
    expect(sides).to_have_attribute("aria-invalid", "true")
    a.drag_world((6, 14), (8, 14))
    expect(a.page.locator("#toast")).to_contain_text("sides: a whole number from 3 to 24")
    assert a.get("obstacleCount") == before + 1
    sides.fill("5")
    expect(sides).to_have_attribute("aria-invalid", "false")
    a.drag_world((6, 14), (8, 14))
    a.wait(f"p.obstacleCount === {before + 2}")
    assert len(obstacles(a)[-1]) == 5


def test_duplicate_and_undo_redo_walk_the_tool_edits(page_applet: Applet) -> None:
    a = page_applet
    a.page.click("[data-tool=select]")
    history = [obstacles(a)]
    a.click_world(20, 10)  # select the hexagon
    a.wait("p.selection === 2")
    hexagon = obstacles(a)[2]
    a.page.keyboard.press("Control+d")
    a.wait("p.obstacleCount === 5")
    copy = obstacles(a)[-1]
    dx, dy = copy[0][0] - hexagon[0][0], copy[0][1] - hexagon[0][1]
    assert abs(dx) == 1 and abs(dy) == 1  # offset by one grid step (at least 1 m)
    assert flat(copy) == pytest.approx(flat([[x + dx, y + dy] for x, y in hexagon]), abs=1e-9)
    assert a.get("selection") == 4
    history.append(obstacles(a))
    a.page.click("[data-command=duplicate]")  # the button copies the copy
    a.wait("p.obstacleCount === 6")
    history.append(obstacles(a))

    for state in reversed(history[:-1]):
        a.page.keyboard.press("Control+z")
        a.wait(f"p.obstacleCount === {len(state)}")
        assert obstacles(a) == state
    for _ in range(4):  # the pentagon, the hexagon, the second rectangle and the first
        a.page.keyboard.press("Control+z")
    a.wait("p.obstacleCount === 0")
    for n in (1, 2, 3, 4, 5, 6):
        a.page.keyboard.press("Control+Shift+z")
        a.wait(f"p.obstacleCount === {n}")
    assert obstacles(a) == history[-1]


def test_clear_run_keeps_the_scene(page_applet: Applet) -> None:
    a = page_applet
    clear_run = a.page.locator("[data-command=clearRun]")
    expect(clear_run).to_be_disabled()
    a.open_example("open_holonomic")
    a.set_speed(None)
    a.command("run")
    a.wait("p.mode === 'done' && p.solved", timeout=60_000)
    scene = a.get("scenario")
    received = a.get("received")
    assert received > 0
    expect(clear_run).to_be_enabled()
    clear_run.click()
    a.wait("p.mode === 'idle' && p.received === 0")
    assert a.get("scenario") == scene
    assert not a.get("solved")
    expect(clear_run).to_be_disabled()
    expect(a.page.locator("#toast")).to_contain_text("run cleared")
    # Undo brings the run back while nothing else was done, redo clears it again; then undo goes
    # on through the scene's edits (the example replaced the scene drawn above).
    a.page.keyboard.press("Control+z")
    a.wait(f"p.mode === 'done' && p.solved && p.received === {received}")
    assert a.get("scenario") == scene
    expect(clear_run).to_be_enabled()
    a.page.keyboard.press("Control+Shift+z")
    a.wait("p.mode === 'idle' && p.received === 0")
    a.page.keyboard.press("Control+z")
    a.wait("p.mode === 'done' && p.solved")
    a.page.keyboard.press("Control+z")
    a.wait("p.received === 0 && p.obstacleCount === 6 && p.scenario.name !== 'open_holonomic'")
    assert a.get("mode") == "idle"


def test_the_tools_speak_czech(page_applet: Applet) -> None:
    a = page_applet
    a.open("/cs/")
    page = a.page
    expect(page.locator("[data-tool=rect]")).to_have_text("▭ Obdélník")
    expect(page.locator("[data-tool=ngon]")).to_have_attribute("title", re.compile("mnohoúhelník"))
    expect(page.locator("[data-command=duplicate]")).to_have_text("Duplikovat")
    expect(page.locator("[data-command=clearRun]")).to_have_text("Smazat běh")
    expect(snap_button(a)).to_have_text("Mřížka 1 m")
    box = page.locator("#scene").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.wheel(0, -400)  # zoomed in 2.2 times: the grid drawn, and the step, are 0.5 m
    expect(snap_button(a)).to_have_text("Mřížka 0,5 m")
    expect(snap_button(a)).to_have_attribute("data-step", "0.5")
    expect(page.locator("#export-button")).to_have_text("Exportovat ▾")
    expect(page.locator("[data-command=exportCsv]")).to_have_text("Cesta (body trasy v CSV)")
    page.locator("#scene").focus()
    page.keyboard.press("Control+d")  # nothing selected: the reason, in Czech
    reason = "nejdřív vyberte překážku, kterou chcete duplikovat"
    expect(page.locator("#toast")).to_have_text(reason)
