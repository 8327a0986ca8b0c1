"""The quadtree and Voronoi planners in the applet: on an example, the quadtree's leaves drawn (not
the cells it split) with its graph, search and path, the Voronoi diagram, the retraction and the
path; on a scene drawn through the UI, a gap the quadtree finds at depth 6 but not at depth 5."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from .conftest import Applet
from .pages import TOUR_DONE, finish_run, module_applet

pytestmark = [pytest.mark.browser, pytest.mark.timeout(120)]


@pytest.fixture(scope="module")
def page(chromium: Any, live_server: str) -> Iterator[Applet]:
    yield from module_applet(chromium, live_server, TOUR_DONE)


def set_param(page: Applet, name: str, value: int) -> None:
    page.set_param(name, value)
    page.wait(f"p.settings.params.{name} === {value}")


def leaves(events: list[dict[str, Any]], depth: int) -> dict[str, int]:
    """The cells no quarter follows (pre-order: a split cell is mixed above the depth)."""
    out = {"free": 0, "full": 0, "mixed": 0}
    for e in events:
        if e["type"] == "cell" and not (e["state"] == "mixed" and e["depth"] < depth):
            out[e["state"]] += 1
    return out


def test_quadtree_draws_its_leaves_graph_and_search_on_an_example(page: Applet) -> None:
    page.open_example("maze_holonomic")
    page.choose_planner("quadtree")
    set_param(page, "depth", 5)
    events = finish_run(page)
    assert page.get("solved"), page.get("statusText")
    drawn = page.get("cellItems")
    assert drawn == leaves(events, 5) and drawn["free"] > 0 and drawn["full"] > 0
    assert page.get("search.cells") == sum(e["type"] == "cell" for e in events) > sum(
        drawn.values())  # the split cells came too, and are not drawn
    assert page.get("search.closed") == sum(e["type"] == "expand" for e in events) > 0
    assert len(page.get("edgeItems")) == sum(e["type"] == "edge" for e in events) > 0
    page.screenshot("combinatorial-quadtree")


def test_voronoi_draws_the_diagram_and_the_retraction_on_an_example(page: Applet) -> None:
    page.open_example("maze_holonomic")
    page.choose_planner("voronoi")
    set_param(page, "spacing", 1)  # fewer diagram vertices: a shorter run to watch
    events = finish_run(page)
    assert page.get("solved"), page.get("statusText")
    joins = [e for e in events if e["type"] == "node" and e["tree"] in (0, 1) and e["path"]]
    assert len(joins) == 2
    edges = page.get("edgeItems")
    assert len(edges) == sum(e["type"] == "edge" for e in events) + 2
    assert sorted(e["tree"] for e in edges if e["tree"] != 2) == [0, 1]
    assert page.get("cellItems") == {"free": 0, "full": 0, "mixed": 0}
    page.screenshot("combinatorial-voronoi")


def test_a_drawn_gap_opens_at_depth_6_and_voronoi_goes_through_it(page: Applet) -> None:
    page.new_scene()  # 30 x 20 m, start (3, 3), goal (27, 17), the example's 0.6 m disc robot
    page.page.click("[data-tool=rect]")
    page.drag_world((0.2, 9), (14.3, 11))
    page.drag_world((16.2, 9), (29.8, 11))
    page.wait("p.obstacleCount === 2")
    page.choose_planner("quadtree")
    set_param(page, "depth", 5)
    finished = finish_run(page)[-1]
    assert finished["status"] == "no_path" and "no path at depth 5" in finished["reason"]
    assert "a deeper tree may open a passage" in finished["reason"]
    page.screenshot("combinatorial-drawn-quadtree-depth5")
    set_param(page, "depth", 6)
    finish_run(page)
    assert page.get("solved"), page.get("statusText")
    page.screenshot("combinatorial-drawn-quadtree-depth6")
    page.choose_planner("voronoi")
    set_param(page, "spacing", 0)
    finish_run(page)
    assert page.get("solved"), page.get("statusText")
    page.screenshot("combinatorial-drawn-voronoi")
    page.choose_planner("rrt-connect")  # the page is shared: leave it on a planner for any robot
