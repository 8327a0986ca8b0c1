"""The applet on a server whose planner runs compute in a worker process: a run streams, pauses
and steps as in-process, with the library's events."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

pytestmark = pytest.mark.browser


@pytest.fixture(scope="module")
def live_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """This module's server: one worker process, started with the app's lifespan."""
    from pathviz.web.app import create_app
    from pathviz.web.settings import Settings

    from .conftest import run_server

    db = tmp_path_factory.mktemp("db") / "pathviz.db"
    yield from run_server(create_app(Settings(db_path=db, workers=1)), "on", start_s=90.0)


def library_events(scene: dict, planner: str, params: dict, seed: int) -> list[dict]:
    """The library's events for a run, the times left out (they differ from run to run)."""
    from pathviz.run import plan
    from pathviz.scenario import parse_scenario

    out = []
    for ev in plan(parse_scenario(scene), planner, {**params, "time_limit": 120.0}, seed):
        out.append(without_times(ev.to_dict()))
    return out


def without_times(e: dict) -> dict:
    if e["type"] == "finished":
        return {**e, "stats": {k: v for k, v in e["stats"].items() if k != "elapsed_s"}}
    return {k: v for k, v in e.items() if k != "elapsed_s"} if e["type"] == "improved" else e


def test_a_run_on_a_worker_pauses_steps_and_ends_with_the_librarys_events(applet):
    applet.open_example("maze_holonomic")
    applet.choose_planner("rrt")
    applet.set_param("max_nodes", 400)
    applet.wait("p.settings.params.max_nodes === 400")
    applet.set_speed(20)
    applet.command("run")
    applet.wait("p.received > 5")
    applet.command("pauseResume")
    applet.wait("p.mode === 'paused' && p.runState === 'paused'")
    applet.page.wait_for_timeout(300)
    before = applet.get("received")
    applet.page.wait_for_timeout(300)
    assert applet.get("received") == before  # paused on the worker too: nothing more comes
    applet.command("step")
    applet.wait(f"p.received === {before + 1} && p.applied === {before + 1}")
    applet.set_speed(None)
    applet.command("pauseResume")
    applet.wait("p.mode === 'done'", timeout=30_000)
    assert applet.get("result.status") == "solved", applet.get("statusText")
    assert "solved" in applet.get("statusText")
    applet.wait("p.layerComplete")
    shot = applet.screenshot("run-on-a-worker")
    assert shot.stat().st_size > 10_000
    settings = applet.get("settings")
    lib = library_events(applet.get("scenario"), "rrt", settings["params"], settings["seed"])
    assert [without_times(e) for e in applet.get("events")] == lib
    metrics = applet.page.request.get(applet.base + "/metrics").text()
    assert "pathviz_workers_idle 1.0" in metrics and "pathviz_workers_busy 0.0" in metrics
