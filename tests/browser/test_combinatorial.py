"""The combinatorial planners in the applet: the vertical cell decomposition and the visibility
graph draw their cells, graph, frontier and closed set and the path, on an example and on a
scene drawn through the UI, with the search chosen in the planner form; a car is refused."""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any

import pytest
from playwright.sync_api import expect

from .conftest import Applet
from .pages import module_applet

pytestmark = [pytest.mark.browser, pytest.mark.timeout(120)]


@pytest.fixture(scope="module")
def page(chromium: Any, live_server: str) -> Iterator[Applet]:
    yield from module_applet(chromium, live_server,
                             "localStorage.setItem('pathviz.tour.v1', 'done');")


def run_to_end(page: Applet) -> list[dict[str, Any]]:
    page.set_speed(None)
    page.command("run")
    page.wait("p.mode === 'done' && p.layerComplete", timeout=60_000)
    assert page.get("solved"), page.get("statusText")
    return page.get("events")


@pytest.mark.parametrize("planner", ["trapezoid", "visibility_graph"])
def test_each_planner_draws_its_search_on_an_example(page: Applet, planner: str) -> None:
    page.open_example("maze_holonomic")
    page.choose_planner(planner)
    search = page.page.locator("#planner-form select[name=search]")
    assert search.input_value() == "astar" and search.locator("option").all_inner_texts() == [
        "A*", "Dijkstra"]
    events = run_to_end(page)
    drawn = page.get("search")
    cells = sum(e["type"] == "cell" for e in events)
    settled = [e for e in events if e["type"] == "expand" and e["tree"] == 2]
    assert drawn["cells"] == cells and (cells > 0) == (planner == "trapezoid")
    assert drawn["closed"] == len(settled) > 0
    frontier = {e["id"] for e in events if e["type"] == "frontier"} - {e["id"] for e in settled}
    assert drawn["frontier"] == len(frontier)
    edges = sum(e["type"] == "edge" for e in events)
    assert len(page.get("edgeItems")) == edges > 0  # the graph is drawn as the roadmap
    page.screenshot(f"combinatorial-{planner}")
    # Stepping back to the first settled vertex: the status line says what it was.
    first = next(i for i, e in enumerate(events) if e["type"] == "expand")
    page.page.locator("#scrub").fill(str(first + 1))
    page.wait(f"p.applied === {first + 1} && p.statusText === "
              f"'vertex {settled[0]['id']} settled: shortest cost 0.00' && p.search.closed === 1")


def test_a_drawn_scene_is_decomposed_and_searched_by_dijkstra(page: Applet) -> None:
    page.new_scene()
    page.page.keyboard.press("p")
    square = [(8, 4), (12, 4), (12, 16), (8, 16)]
    for x, y in square:
        page.click_world(x, y)
    page.click_world(*square[0])
    page.wait("p.obstacleCount === 1 && p.mode === 'idle'")
    page.choose_planner("trapezoid")
    page.page.select_option("#planner-form select[name=search]", "dijkstra")
    page.wait("p.settings.params.search === 'dijkstra'")
    events = run_to_end(page)
    cells = [e for e in events if e["type"] == "cell"]
    assert len(cells) >= 4 and page.get("search.cells") == len(cells)
    g = [e["weight"] for e in events if e["type"] == "expand"]
    assert g == sorted(g)  # Dijkstra settles by cost
    page.screenshot("combinatorial-drawn-trapezoid")
    page.choose_planner("visibility_graph")
    page.wait("p.settings.params.search === 'dijkstra'")  # the same choice carries over
    run_to_end(page)
    assert page.get("search.cells") == 0 and page.get("search.closed") > 0
    page.screenshot("combinatorial-drawn-visibility")
    page.choose_planner("rrt-connect")  # the page is shared: leave it on a planner for any robot


def test_a_car_is_refused_before_any_request(page: Applet) -> None:
    page.open_example("open_dubins")
    page.choose_planner("visibility_graph")
    run = page.page.locator("[data-command=run]").first
    expect(run).to_be_disabled()
    expect(run).to_have_attribute("title", re.compile("plans only for holonomic, diff_drive"))
    page.choose_planner("rrt-connect")  # the page is shared: leave it on a planner for any robot


def test_switching_planners_keeps_what_the_user_chose_not_the_old_defaults(page: Applet) -> None:
    """RRT shortcuts its path by default, the Voronoi roadmap does not (its path keeps its
    clearance): the old default does not carry over, a value the user set does."""
    page.open_example("maze_holonomic")
    page.choose_planner("rrt")
    page.wait("p.settings.params.shortcut === true")
    field = page.page.locator("#planner-form input[name=time_limit]")
    field.fill("5")
    field.press("Tab")
    page.wait("p.settings.params.time_limit === 5")
    page.choose_planner("voronoi")
    page.wait("p.settings.params.shortcut === false && p.settings.params.time_limit === 5")
    assert page.page.locator("#planner-form input[name=shortcut]").is_checked() is False
