"""PRM re-query in the applet: after a PRM run, moving the goal or start searches its roadmap."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from .conftest import Applet

pytestmark = pytest.mark.timeout(180)

SHOTS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"


def link_edges(applet) -> int:  # type: ignore[no-untyped-def]
    return applet.page.evaluate(
        "() => window.pathviz.events.filter((e) => e.type === 'edge' && e.tree !== 2).length")


def test_moving_the_goal_after_prm_requeries_the_kept_roadmap(applet):
    applet.open_example("maze_holonomic")
    applet.choose_planner("prm")
    applet.set_speed(None)
    applet.command("run")
    applet.wait("p.mode === 'done' && p.requery.kept", timeout=60_000)
    roadmap = applet.get("requery.roadmap")
    built = applet.get("result.stats")
    assert roadmap["nodes"] > 20
    assert roadmap["built"]["collision_checks"] == built["collision_checks"]
    applet.wait("p.layerComplete")
    drawn = applet.get("layerEdges")

    goal = applet.get("scenario.goal")
    applet.drag_world((goal[0], goal[1]), (36.0, 20.0))
    applet.wait("p.requery.saved !== null && !p.requery.busy && p.scenario.goal[1] > 19.9",
                timeout=30_000)
    assert applet.get("mode") == "done"  # the run was not discarded
    assert applet.get("solved")
    end = applet.page.evaluate("() => window.pathviz.events.find((e) => e.type === 'solution')"
                               ".poses.at(-1)")
    assert abs(end[0] - 36.0) < 0.05 and abs(end[1] - 20.0) < 0.05
    assert link_edges(applet) > 0  # the new goal's (and start's) connections, drawn on top
    applet.wait("p.layerComplete")
    assert applet.get("layerEdges") >= drawn  # the whole roadmap is still drawn
    saved = applet.get("requery.saved")
    assert saved["status"] == "solved"
    assert 0 < saved["checks"] < saved["buildChecks"] == built["collision_checks"]
    for text in (applet.get("message.text"), applet.get("statusText")):
        assert text.startswith("Re-query on the kept roadmap") and "% of the checks saved" in text
        assert f"{saved['buildChecks']:,} checks" in text
    SHOTS.mkdir(parents=True, exist_ok=True)
    applet.page.screenshot(path=str(SHOTS / "prm-requery.png"))

    field = applet.page.locator("#robot-form input[name=goal_y]")  # by keyboard too
    field.fill("22")
    field.press("Tab")
    applet.wait("!p.requery.busy && p.requery.goal[1] === 22 && p.requery.saved.status === 'solved'"
                " && p.mode === 'done'")

    start = applet.get("scenario.start")
    applet.drag_world((start[0], start[1]), (3.0, 20.0))
    applet.wait("p.requery.saved !== null && !p.requery.busy && p.scenario.start[1] > 19 && "
                "p.events.some((e) => e.type === 'finished')", timeout=30_000)
    assert applet.get("mode") == "done" and applet.get("requery.kept")

    # an obstacle edit still discards the run, and with it the roadmap
    applet.page.keyboard.press("Control+z")  # undo the start move: a re-query again
    applet.wait("p.requery.saved !== null && !p.requery.busy && p.scenario.start[1] < 19")
    applet.drag_world((9.0, 14.0), (9.4, 14.0))  # the maze's first wall, moved a little
    applet.wait("p.mode === 'idle' && !p.requery.kept && p.received === 0")


def test_the_saved_work_is_said_in_czech(applet):
    applet.open("/cs/")
    applet.page.select_option("#example", "maze_holonomic")
    applet.command("openExample")
    applet.wait("p.scenario.name === 'maze_holonomic' && p.validation !== null")
    applet.choose_planner("prm")
    applet.set_speed(None)
    applet.command("run")
    applet.wait("p.mode === 'done' && p.requery.kept", timeout=60_000)
    goal = applet.get("scenario.goal")
    applet.drag_world((goal[0], goal[1]), (36.0, 20.0))
    applet.wait("p.requery.saved !== null && !p.requery.busy && p.scenario.goal[1] > 19.9",
                timeout=30_000)
    text = applet.get("statusText")
    assert text.startswith("Nový dotaz na zachované cestovní mapě") and "% kontrol" in text
    assert "ušetřeno" in text and applet.get("message.text") == text


WALLED = {  # the goal is walled in: every query grows the roadmap until its time limit
    "name": "walled", "bounds": [0, 0, 20, 20],
    "obstacles": [[[13, 13], [17, 13], [17, 13.5], [13, 13.5]],
                  [[13, 16.5], [17, 16.5], [17, 17], [13, 17]],
                  [[13, 13], [13.5, 13], [13.5, 17], [13, 17]],
                  [[16.5, 13], [17, 13], [17, 17], [16.5, 17]]],
    "robot": {"model": "holonomic", "footprint": [[0.3, -0.3], [0.3, 0.3], [-0.3, 0.3],
                                                  [-0.3, -0.3]]},
    "start": [2, 2, 0], "goal": [15, 15, 0]}


def test_a_long_query_gives_way_to_newer_poses(browser_context, roomy_server, tmp_path):
    # How big the roadmap grows in the 2 s depends on the machine: the server keeps any size.
    applet = Applet(browser_context.new_page(), roomy_server).open()
    scene = tmp_path / "walled.json"
    scene.write_text(json.dumps(WALLED), encoding="utf-8")
    applet.page.set_input_files("#upload", str(scene))
    applet.wait("p.scenario.name === 'walled' && p.validation !== null")
    applet.choose_planner("prm")
    applet.set_param("time_limit", 2)
    applet.page.locator("#planner-form input[name=flood_fill]").uncheck()
    applet.set_speed(None)
    applet.command("run")
    applet.wait("p.mode === 'done' && p.requery.kept", timeout=60_000)
    same = ("Math.hypot(p.requery.goal[0] - p.scenario.goal[0], "
            "p.requery.goal[1] - p.scenario.goal[1]) < 1e-9")
    applet.drag_world((15.0, 15.0), (14.5, 15.5))
    applet.wait(f"p.requery.busy && p.requery.busyMs > 400 && {same}")
    g = applet.get("scenario.goal")  # where the first drag left it (a pose may be refused)
    applet.drag_world((g[0], g[1]), (15.5, 14.5))  # while that query grows the roadmap
    applet.wait(f"!p.requery.busy && {same} && Math.abs(p.scenario.goal[0] - 15.5) < 0.05",
                timeout=30_000)
    got = applet.get("requery")
    assert got["stopped"] >= 1 and got["cancels"] >= got["stopped"] and got["kept"]
    # the goal is walled in: the query ends on a budget (time or nodes, as fast as the machine is)
    assert got["saved"]["status"] == "no_path" and "reached" in applet.get("statusText")
    assert not applet.errors


def _server(tmp_path_factory, **settings):  # type: ignore[no-untyped-def]
    """A second live server with these settings, in a thread; yields its base URL."""
    import threading
    import time

    import uvicorn

    from pathviz.web.app import create_app
    from pathviz.web.settings import Settings

    db = tmp_path_factory.mktemp("db") / "pathviz.db"
    server = uvicorn.Server(uvicorn.Config(create_app(Settings(db_path=db, **settings)),
                                           host="127.0.0.1", port=0, log_level="warning",
                                           lifespan="off"))
    thread = threading.Thread(target=server.run, name="second-server", daemon=True)
    thread.start()
    deadline = time.monotonic() + 15
    while not server.started and time.monotonic() < deadline:
        time.sleep(0.02)
    yield f"http://127.0.0.1:{server.servers[0].sockets[0].getsockname()[1]}"
    server.should_exit = True
    thread.join(timeout=10)


@pytest.fixture(scope="module")
def forgetful_server(tmp_path_factory):  # type: ignore[no-untyped-def]
    """Keeps roadmaps for 2 s without a query."""
    yield from _server(tmp_path_factory, roadmap_idle_s=2.0)


@pytest.fixture(scope="module")
def roomy_server(tmp_path_factory):  # type: ignore[no-untyped-def]
    """Keeps roadmaps of any size a 2 s run builds, however fast the machine."""
    yield from _server(tmp_path_factory, roadmap_max_bytes=1 << 30,
                       roadmap_total_bytes=1 << 30, roadmap_max_nodes=200_000)


def test_a_roadmap_the_server_forgets_is_said_and_edits_discard_again(browser_context,
                                                                      forgetful_server):
    applet = Applet(browser_context.new_page(), forgetful_server).open()
    applet.open_example("maze_holonomic")
    applet.choose_planner("prm")
    applet.set_speed(None)
    applet.command("run")
    applet.wait("p.mode === 'done' && p.requery.kept", timeout=60_000)
    applet.wait("!p.requery.kept", timeout=10_000)
    assert applet.get("message.text") == ("the roadmap is no longer kept (not queried for 2 s): "
                                          "edits discard the run")
    goal = applet.get("scenario.goal")
    applet.drag_world((goal[0], goal[1]), (36.0, 20.0))
    applet.wait("p.mode === 'idle' && p.received === 0")
    assert not applet.errors
