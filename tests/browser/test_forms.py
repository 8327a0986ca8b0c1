"""What you type is what runs: refused fields stop Run and say why, ranges are the server's caps,
bounds are refused visibly, a scene's problems come all at once, Run is off on an invalid scene,
Stop leaves statistics that match the drawing, the Example dropdown names only what the scene is,
and tool keys do nothing during a run. One page for the module, each test starting from a scene.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from typing import Any

import pytest
from playwright.sync_api import expect

from .conftest import VIEWPORT, Applet

pytestmark = pytest.mark.browser

DISC = [[0.5, 0], [0.35, 0.35], [0, 0.5], [-0.35, 0.35], [-0.5, 0], [-0.35, -0.35], [0, -0.5],
        [0.35, -0.35]]
BOW_TIE = [[10, 5], [16, 11], [16, 5], [10, 11]]


@pytest.fixture(scope="module")
def page_applet(chromium: Any, live_server: str) -> Iterator[Applet]:
    ctx = chromium.new_context(viewport=VIEWPORT)
    ctx.set_default_timeout(15_000)
    a = Applet(ctx.new_page(), live_server).open()
    yield a
    ctx.close()
    assert not a.errors, f"errors in the page: {a.errors}"


@pytest.fixture()
def applet(page_applet: Applet) -> Applet:
    """The module's page, back in idle with no refused entries left over."""
    a = page_applet
    if a.get("mode") in ("planning", "paused"):
        a.page.keyboard.press("x")
        a.wait("p.mode === 'done'")
    a.open_example("open_holonomic")
    return a


def field(a: Applet, form: str, name: str) -> Any:
    return a.page.locator(f"#{form}-form .field[data-name={name}]")


def fill(a: Applet, form: str, name: str, value: str) -> None:
    box = a.page.locator(f"#{form}-form input[name={name}]")
    box.fill(value)
    box.press("Tab")


def put_file(a: Applet, scene: dict[str, Any], name: str) -> None:
    """Choose a file for Upload… as a person would in the file dialog."""
    a.page.set_input_files("#upload", files=[{"name": name, "mimeType": "application/json",
                                               "buffer": json.dumps(scene).encode()}])


def upload(a: Applet, scene: dict[str, Any], name: str = "scene.json") -> None:
    put_file(a, scene, name)
    a.wait(f"p.message && p.message.text === '{name} opened' && p.validation !== null")


def run_button(a: Applet) -> Any:
    return a.page.locator("[data-command=run]")


def test_bad_planner_fields_stop_run_and_are_named_all_at_once(applet):
    applet.choose_planner("rrt")
    before = applet.get("settings")
    for name, value in [("range", "-5"), ("goal_bias", "2"), ("time_limit", ""),
                        ("max_nodes", "1e9")]:
        fill(applet, "planner", name, value)
    for name, why in [("range", "must be at least 0.05"), ("goal_bias", "must be at most 1"),
                      ("time_limit", "enter a number"), ("max_nodes", "must be at most 50000")]:
        expect(field(applet, "planner", name)).to_have_class("field invalid")
        expect(field(applet, "planner", name).locator(".hint")).to_have_text(why)
    expect(run_button(applet)).to_be_disabled()
    expect(run_button(applet)).to_have_attribute("aria-describedby", "status")
    expect(applet.page.locator("[data-command=step]")).to_be_disabled()
    status = applet.page.locator("#status")
    for label in ("Range", "Goal bias", "Time limit", "Max nodes"):
        expect(status).to_contain_text(label)
    expect(status).not_to_contain_text("then Run")
    assert status.get_attribute("title") == status.text_content()  # whole, if the line is cut
    # The key is refused too, with every reason; nothing ran and nothing snapped back.
    applet.page.locator("#scene").focus()
    applet.page.keyboard.press("r")
    assert applet.get("mode") == "idle"
    text = applet.get("message.text")
    assert text.startswith("not run:") and all(
        k in text for k in ("Range", "Goal bias", "Time limit", "Max nodes")), text
    assert applet.get("settings") == before
    assert applet.page.locator("#planner-form input[name=range]").input_value() == "-5"
    assert len(applet.get("blockers")) == 4
    applet.screenshot("forms-refused-fields")

    for name, value in [("range", "3"), ("goal_bias", "0.2"), ("time_limit", "5"),
                        ("max_nodes", "3000")]:
        fill(applet, "planner", name, value)
    expect(run_button(applet)).to_be_enabled()
    expect(run_button(applet)).not_to_have_attribute("aria-describedby", "status")
    applet.wait("p.settings.params.range === 3 && p.settings.params.max_nodes === 3000")
    applet.set_speed(None)
    applet.command("run")
    applet.wait("p.mode === 'done'", timeout=30_000)
    assert applet.get("result.status") == "solved"


def test_form_ranges_are_this_servers_caps(applet):
    limits = applet.page.evaluate("() => fetch('/api/limits').then((r) => r.json())")
    planners = applet.page.evaluate("() => fetch('/api/planners').then((r) => r.json())")
    assert limits["params"]["max_nodes"] == 50_000 and limits["params"]["time_limit"] == 30
    for planner in planners:
        applet.choose_planner(planner["name"])
        for p in planner["params"]:
            if p["type"] == "bool":
                continue
            if p.get("choices"):  # one of a few words: a select of exactly those
                select = applet.page.locator(f"#planner-form select[name={p['name']}]")
                values = select.locator("option").evaluate_all("(os) => os.map((o) => o.value)")
                assert values == p["choices"], (planner["name"], p["name"])
                continue
            box = applet.page.locator(f"#planner-form input[name={p['name']}]")
            cap = limits["params"].get(p["name"])
            want_max = p["max"] if cap is None else min(p["max"], cap)
            assert float(box.get_attribute("max")) == want_max, (planner["name"], p["name"])
            assert float(box.get_attribute("min")) == p["min"], (planner["name"], p["name"])
            assert box.get_attribute("step") == ("1" if p["type"] == "int" else "any")
            if cap is not None:
                assert float(box.get_attribute("max")) == cap  # no planner declares less
                hint = field(applet, "planner", p["name"]).locator(".hint")
                shown = cap if isinstance(cap, int) else f"{cap:g}"
                expect(hint).to_have_text(f"{p['min']:g} … {shown}")
    applet.choose_planner("rrt-connect")  # the page is shared: leave it on a planner for any robot


def test_bounds_with_max_below_min_are_refused_visibly(applet):
    applet.new_scene()
    fill(applet, "robot", "xmax", "-10")
    expect(field(applet, "robot", "xmax")).to_have_class("field invalid")
    expect(field(applet, "robot", "xmax").locator(".hint")).to_have_text(
        "must be > xmin (0)")
    assert applet.get("scenario.bounds") == [0, 0, 30, 20]
    assert applet.page.locator("#robot-form input[name=xmax]").input_value() == "-10"
    expect(run_button(applet)).to_be_disabled()
    expect(applet.page.locator("#status")).to_contain_text("Xmax: must be > xmin (0)")
    applet.screenshot("forms-refused-bounds")
    fill(applet, "robot", "ymin", "25")  # a second bad pair, refused in the field just typed in
    expect(field(applet, "robot", "ymin").locator(".hint")).to_have_text(
        "must be < ymax (20)")
    fill(applet, "robot", "ymin", "0")
    fill(applet, "robot", "xmax", "40")
    applet.wait("p.scenario.bounds[2] === 40")
    expect(field(applet, "robot", "xmax")).to_have_class("field")
    expect(run_button(applet)).to_be_enabled()


def test_an_uploaded_scene_reports_all_its_problems_and_cannot_run(applet):
    scene = {"name": "two problems", "bounds": [0, 0, 30, 20], "obstacles": [BOW_TIE],
             "robot": {"model": "holonomic", "footprint": DISC},
             "start": [-5, 3, 0], "goal": [27, 17, 0]}
    upload(applet, scene)
    problems = applet.page.locator("#problems li")
    expect(problems).to_have_count(2)
    expect(problems.nth(0)).to_contain_text("self-intersecting")
    expect(problems.nth(1)).to_contain_text("outside the bounds")
    expect(run_button(applet)).to_be_disabled()
    expect(applet.page.locator("[data-command=step]")).to_be_disabled()
    status = applet.page.locator("#status")
    expect(status).to_contain_text("self-intersecting")
    expect(status).to_contain_text("outside the bounds")
    expect(status).not_to_contain_text("then Run")
    title = run_button(applet).get_attribute("title")
    assert "outside the bounds" in title
    expect(applet.page.locator("#example")).to_have_value("")  # an upload is no example
    applet.page.locator("#scene").focus()
    applet.page.keyboard.press(".")  # Step would start a run: refused as well
    assert applet.get("mode") == "idle"
    applet.screenshot("forms-upload-two-problems")


def test_a_file_the_applet_cannot_open_is_refused_with_all_its_problems(applet):
    scene = {"bounds": [0, 0, 30, 20], "obstacles": [BOW_TIE],
             "robot": {"model": "holonomic", "footprint": DISC}, "start": [3, 3, 0], "goal": [27]}
    before = applet.get("scenario")
    put_file(applet, scene, "bad.json")
    applet.wait("p.message && p.message.text.startsWith('could not open bad.json')")
    text = applet.get("message.text")
    assert "goal: expected a pose" in text and "obstacles.0: polygon is self-intersecting" in text
    assert text.count("goal") == 1  # the applet's word on the goal, not the server's as well
    assert applet.get("scenario") == before


@pytest.mark.parametrize("case", ["start in collision", "trailer jack-knifed"])
def test_run_is_off_on_an_invalid_scene(applet, case):
    block = [[2, 2], [6, 2], [6, 6], [2, 6]]
    scene = {"name": case, "bounds": [0, 0, 30, 20], "obstacles": [block],
             "robot": {"model": "holonomic", "footprint": DISC},
             "start": [4, 4, 0], "goal": [27, 17, 0]}
    if case == "trailer jack-knifed":
        scene["start"], scene["goal"] = [10, 10, 0, 1.5], [25, 15, 0, 0]  # the limit: 1 rad
        car = [[-1, -0.9], [3, -0.9], [3, 0.9], [-1, 0.9]]
        scene["robot"] = {"model": "trailer", "footprint": car, "turning_radius": 4,
                          "trailer": {"hitch_offset": 1, "hitch_length": 3, "max_hitch_angle": 1,
                                      "footprint": [[-1, -0.9], [2, -0.9], [2, 0.9], [-1, 0.9]]}}
    upload(applet, scene)
    expect(run_button(applet)).to_be_disabled()
    why = "collides with obstacle 0" if case == "start in collision" else "max_hitch_angle"
    expect(applet.page.locator("#status")).to_contain_text(why)
    applet.page.locator("#scene").focus()
    applet.page.keyboard.press("r")
    assert applet.get("mode") == "idle"
    assert why in applet.get("message.text")


def start_slow_run(a: Applet, speed: int) -> None:
    """RRT with short steps and no goal bias in the maze: far from done for a while."""
    a.open_example("maze_holonomic")
    a.choose_planner("rrt")
    fill(a, "planner", "range", "0.5")
    fill(a, "planner", "goal_bias", "0")
    a.wait("p.settings.params.range === 0.5 && p.settings.params.goal_bias === 0")
    a.set_speed(speed)
    a.command("run")


def test_after_the_server_refuses_a_run_the_status_says_so(applet):
    # Validation unreachable: the applet cannot know the start collides; the server refuses it.
    applet.page.route("**/api/validate", lambda route: route.abort())
    try:
        box = applet.get("scenario.obstacles[2]")
        fill(applet, "robot", "start_x", str(sum(p[0] for p in box) / len(box)))
        fill(applet, "robot", "start_y", str(sum(p[1] for p in box) / len(box)))
        applet.wait("p.validationError !== null")
        applet.page.locator("#scene").focus()
        applet.page.keyboard.press("r")
        applet.wait("p.mode === 'idle' && p.message && p.message.level === 'error'")
        status = applet.page.locator("#status")
        expect(status).to_contain_text("the server refused the run")
        expect(status).to_contain_text("obstacle 2")
        expect(status).not_to_contain_text("then Run")
        fill(applet, "robot", "start_x", "2")  # an edit: the refusal is old news
        expect(status).not_to_contain_text("refused")
    finally:
        applet.page.unroute("**/api/validate")


def test_after_stop_the_statistics_are_what_was_drawn(applet):
    start_slow_run(applet, 50)
    applet.wait("p.applied > 20")
    applet.command("stop")
    applet.wait("p.mode === 'done' && p.result && p.result.status === 'stopped'")
    counts, stats = applet.get("counts"), applet.get("stats")
    assert stats["nodes"] == counts["nodes"] and stats["iterations"] == counts["iterations"]
    assert stats["edges"] == counts["edges"]
    shown = applet.page.locator("[data-stat=nodes]").text_content()
    assert int(shown.replace(",", "")) == counts["nodes"]
    server = stats["server"]
    if server["nodes"] != counts["nodes"] or server["iterations"] != counts["iterations"]:
        text = applet.get("message.text")
        assert f"the {counts['nodes']} nodes" in text and f"{server['nodes']} nodes" in text, text
    applet.screenshot("forms-after-stop")


def test_the_example_dropdown_names_only_what_the_scene_is(applet):
    select, summary = applet.page.locator("#example"), applet.page.locator("#example-summary")
    applet.open_example("dead_end_uturn_dubins")
    expect(select).to_have_value("dead_end_uturn_dubins")
    expect(summary).to_contain_text("Robot: dubins")
    applet.page.select_option("#robot-form select[name=model]", "reeds_shepp")
    applet.wait("p.scenario.robot.model === 'reeds_shepp'")
    expect(select).to_have_value("")
    expect(summary).to_have_text(
        "A scene of your own, not one of the examples. Robot: reeds_shepp.")
    applet.screenshot("forms-custom-scene")
    applet.page.locator("#scene").focus()
    applet.page.keyboard.press("Control+z")  # back to the example as it is
    expect(select).to_have_value("dead_end_uturn_dubins")
    applet.page.reload()
    applet.page.wait_for_selector("#applet[data-ready=true]")
    expect(select).to_have_value("dead_end_uturn_dubins")  # a reload keeps what it is
    applet.page.select_option("#example", "maze_holonomic")  # picked, not opened: said so
    expect(summary).to_contain_text("Open loads maze_holonomic")
    applet.new_scene()
    expect(select).to_have_value("")
    applet.page.reload()
    applet.page.wait_for_selector("#applet[data-ready=true]")
    expect(select).to_have_value("")
    expect(summary).to_contain_text("A scene of your own")

    applet.open_example("open_reeds_shepp")
    applet.command("share")
    applet.page.wait_for_selector("#share-dialog[open]")
    url = applet.page.locator("#share-url").input_value()
    applet.page.keyboard.press("Escape")
    applet.page.goto(url)
    applet.page.wait_for_selector("#applet[data-ready=true]")
    applet.wait("p.scenarioId !== null")
    expect(select).to_have_value("")
    expect(summary).to_contain_text("Robot: reeds_shepp")
    applet.open("/")


def test_tool_keys_do_nothing_during_a_run(applet):
    start_slow_run(applet, 20)
    applet.wait("p.mode === 'planning' && p.received > 0")
    expect(applet.page.locator("[data-tool=polygon]")).to_be_disabled()
    applet.page.locator("#scene").focus()
    for key in ("p", "s", "g"):
        applet.page.keyboard.press(key)
        assert applet.get("tool") == "select", key
    assert applet.get("mode") == "planning"
    applet.page.keyboard.press("x")
    applet.wait("p.mode === 'done'")
    applet.page.keyboard.press("p")  # after the run, the key picks the tool again
    assert applet.get("tool") == "polygon"
    applet.page.keyboard.press("v")


def test_refusals_in_czech(applet):
    applet.open("/cs/")
    try:
        fill(applet, "planner", "range", "-5")
        expect(field(applet, "planner", "range").locator(".hint")).to_have_text(
            "musí být alespoň 0,05")
        expect(run_button(applet)).to_be_disabled()
        expect(applet.page.locator("#status")).to_contain_text("Spustit nelze, nejdřív opravte")
        applet.page.locator("#scene").focus()
        applet.page.keyboard.press("r")
        assert applet.get("message.text").startswith("nespuštěno:")
        applet.page.select_option("#robot-form select[name=model]", "diff_drive")
        expect(applet.page.locator("#example")).to_have_value("")
        expect(applet.page.locator("#example-summary")).to_contain_text("Vlastní scéna")
    finally:
        applet.open("/")


def test_a_range_left_empty_is_chosen_for_the_car_and_shown_after_the_run(browser_context,
                                                                         live_server):
    """RRT-Connect's range is "auto": the field may stay empty, the run sends null, and the
    server's choice for this car (two turning radii: 6 m) is shown in the field afterwards.
    A page of its own: the module's page carries values chosen by the tests before."""
    applet = Applet(browser_context.new_page(), live_server).open()
    applet.open_example("maze_reeds_shepp")
    applet.choose_planner("rrt-connect")
    box = applet.page.locator("#planner-form input[name=range]")
    expect(box).to_have_value("")
    expect(box).to_have_attribute("placeholder", "auto")
    assert applet.get("settings.params.range") is None
    fill(applet, "planner", "range", "5")
    applet.wait("p.settings.params.range === 5")
    fill(applet, "planner", "range", "")
    applet.wait("p.settings.params.range === null")
    expect(field(applet, "planner", "range")).not_to_have_class("field invalid")
    expect(run_button(applet)).not_to_have_attribute("aria-describedby", "status")
    applet.set_speed(None)
    applet.command("run")
    applet.wait("p.mode === 'done'", timeout=30_000)
    expect(box).to_have_attribute("placeholder", "auto (ran 6)")
    expect(box).to_have_value("")
    applet.screenshot("auto-range")
    applet.choose_planner("rrt")  # another planner: its own range, a number
    expect(box).to_have_value("8")
    assert not applet.errors, applet.errors
