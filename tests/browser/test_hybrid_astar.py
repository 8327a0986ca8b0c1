"""Hybrid A* in the applet: a Reeds-Shepp car parks along a streamed search (open set as the tree,
closed set as expansions, the analytic path to the goal last), and a disc robot is refused."""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from playwright.sync_api import expect

from .conftest import Applet
from .pages import module_applet

pytestmark = [pytest.mark.browser, pytest.mark.timeout(240)]

SHOTS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"


@pytest.fixture(scope="module")
def page(chromium: Any, live_server: str) -> Iterator[Applet]:
    yield from module_applet(chromium, live_server,
                             "localStorage.setItem('pathviz.tour.v1', 'done');")


def test_hybrid_astar_parks_the_car_and_streams_its_search(page: Applet) -> None:
    page.open_example("parallel_parking_reeds_shepp")
    page.choose_planner("hybrid-astar")
    assert page.page.locator("#planner-form input[name=heading_bins]").input_value() == "36"
    page.set_speed(None)
    page.command("run")
    page.wait("p.mode === 'done' && p.layerComplete", timeout=90_000)
    assert page.get("solved"), page.get("statusText")
    events = page.get("events")
    nodes = [e for e in events if e["type"] == "node"]
    expands = [e for e in events if e["type"] == "expand"]
    assert len(nodes) == page.get("counts.nodes") and len(expands) > 5
    assert len(page.get("edgeItems")) == len(nodes) - 1  # every node but the root has its edge
    goal = page.get("scenario.goal")
    assert nodes[-1]["pose"] == pytest.approx(goal)  # the analytic expansion, last
    assert page.get("pathLength") > 0
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.page.screenshot(path=str(SHOTS / "hybrid-astar.png"))
    first = next(i for i, e in enumerate(events) if e["type"] == "expand")
    page.page.locator("#scrub").fill(str(first + 1))
    page.wait(f"p.applied === {first + 1} && p.statusText === "
              "'expanding node 0 of the start tree (weight 0.000)'")


def test_a_disc_robot_is_refused_with_the_reason(page: Applet) -> None:
    page.open_example("open_holonomic")
    page.choose_planner("hybrid-astar")
    # the form knows the planner's robot models: Run is off and says why, before any request
    run = page.page.locator("[data-command=run]").first
    expect(run).to_be_disabled()
    expect(run).to_have_attribute("title", re.compile(
        "Hybrid A\\* plans only for dubins, reeds_shepp, trailer, not for Holonomic: its "
        "motion primitives are the arcs of a car"))
    page.wait("p.statusText.includes('Hybrid A* plans only for dubins, reeds_shepp, trailer')")
    page.screenshot("hybrid-astar-refused")
    page.choose_planner("rrt-connect")  # the page is shared: leave it on a planner for any robot
