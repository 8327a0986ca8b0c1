"""Planner runs in worker processes: the same events as in-process, cancel frees the worker, a
killed worker fails its run with a message (and is replaced), REST runs go through them too."""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from prometheus_client.parser import text_string_to_metric_families

from pathviz.web.app import create_app
from pathviz.web.settings import Settings

pytestmark = pytest.mark.timeout(120)

FAST = {"max_nodes": 300, "time_limit": 5.0}


@pytest.fixture(scope="module")
def served(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    """One app with one worker process for the module (starting a worker costs seconds)."""
    db: Path = tmp_path_factory.mktemp("workers") / "pathviz.db"
    app = create_app(Settings(db_path=db, allowed_hosts=("testserver",), workers=1))
    with TestClient(app) as c:
        yield c


def pool(c: TestClient) -> Any:
    return c.app.state.compute.pool  # type: ignore[attr-defined]


def streamed(c: TestClient, talk: Any, **plan: Any) -> list[dict[str, Any]]:
    with c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", **plan)
        return t.run_to_end()


@contextmanager
def long_run(c: TestClient, talk: Any, helpers: Any, path: str = "/ws/plan") -> Iterator[Any]:
    """A socket streaming a run that lasts (a walled-in goal), once its first events came."""
    with c.websocket_connect(path) as ws:
        t = talk(ws)
        t.send(type="plan", scenario=helpers.walled(), planner="rrt", params=helpers.LONG,
               seed=1)
        t.until_type("events")
        yield t


@pytest.mark.parametrize(("scene", "planner", "params"), [
    ("maze_holonomic", "rrt", FAST), ("open_dubins", "rrt-connect", {**FAST, "range": 3.0})])
def test_a_run_through_a_worker_gives_the_in_process_events(served, talk, helpers, scene,
                                                            planner, params):
    data = helpers.example(scene)
    got = streamed(served, talk, scenario=data, planner=planner, params=params, seed=5)
    lib = helpers.reference(data, planner, params, 5)
    assert helpers.strip_times(helpers.events_of(got)) == helpers.strip_times(lib)
    result = next(m for m in got if m["type"] == "result")
    assert result["status"] == lib[-1]["status"]


def test_rest_plans_run_on_the_workers_with_the_same_result(served, helpers):
    data = helpers.example("maze_holonomic")
    r = served.post("/api/plan", json={"scenario": data, "planner": "rrt", "params": FAST,
                                       "seed": 2, "include_tree": True})
    assert r.status_code == 200, r.text
    lib = helpers.reference(data, "rrt", FAST, 2)
    assert helpers.strip_times(r.json()["tree"]) == helpers.strip_times(lib)
    bad = served.post("/api/plan", json={"scenario": {**data, "start": [-5, -5, 0]},
                                         "planner": "rrt", "seed": 2})
    assert bad.status_code == 422 and bad.json()["detail"][0]["loc"][:2] == ["scenario", "start"]


def test_pause_step_resume_and_the_time_budget_work_through_a_worker(served, talk, helpers):
    data = helpers.example("maze_holonomic")
    with served.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=data, planner="rrt", params=FAST, seed=4, paused=True)
        assert t.until_type("state")[-1]["state"] == "paused"
        t.send(type="step", count=7)
        stepped = t.until_type("state")
        assert stepped[-1] == {"type": "state", "run": 1, "state": "paused", "delivered": 7}
        assert len(helpers.events_of(stepped)) == 7
        t.send(type="resume")
        got = stepped + t.run_to_end()
        t.send(type="plan", scenario=helpers.walled(), planner="rrt", seed=1,
               params={**helpers.LONG, "time_limit": 0.5})
        timed = t.run_to_end()
    lib = helpers.reference(data, "rrt", FAST, 4)
    assert helpers.strip_times(helpers.events_of(got)) == helpers.strip_times(lib)
    result = next(m for m in timed if m["type"] == "result")
    assert result["status"] == "no_path" and "time limit of 0.5 s reached" in result["reason"]
    assert 0.5 <= result["stats"]["elapsed_s"] < 1.5


def test_cancel_mid_run_frees_the_worker(served, talk, helpers):
    with long_run(served, talk, helpers) as t:
        assert pool(served).load()["busy"] == 1
        busy = {s.name: s.value for f in text_string_to_metric_families(
            served.get("/metrics").text) for s in f.samples}
        assert (busy["pathviz_workers_busy"], busy["pathviz_workers_idle"]) == (1, 0)
        assert busy["pathviz_runs_running"] + busy["pathviz_runs_queued"] == 1
        t.send(type="cancel")
        got = t.run_to_end()
    assert next(m for m in got if m["type"] == "result")["status"] == "stopped"
    assert helpers.wait_for(lambda: pool(served).load() == {
        "busy": 0, "idle": 1, "runs": 0, "waiting": 0}, 10)


def test_a_killed_worker_fails_its_run_with_a_message_and_is_replaced(served, talk, helpers):
    with long_run(served, talk, helpers, "/ws/plan?lang=cs") as t:
        worker = pool(served).workers[0]
        os.kill(worker.pid, signal.SIGKILL)
        error = t.until_type("error")[-1]
        assert error["run"] == 1 and error["code"] == 503
        assert error["errors"][0]["type"] == "run.worker_lost", error
        assert error["message"].startswith("pracovní proces, který tento běh plánoval")
        t.until(lambda m: m["type"] == "state" and m["state"] == "done")
    assert helpers.wait_for(lambda: pool(served).workers[0] is not worker
                            and pool(served).workers[0].ready, 60)
    assert pool(served).workers[0].pid != worker.pid
    again = streamed(served, talk, scenario=helpers.example("maze_holonomic"), planner="rrt",
                     params=FAST, seed=5)
    assert next(m for m in again if m["type"] == "result")["status"] == "solved"


def test_serve_starts_a_worker_per_core_unless_told(monkeypatch, capsys):
    from pathviz.cli import main
    from pathviz.web.app import default_workers

    monkeypatch.delenv("PATHVIZ_WORKERS", raising=False)
    assert default_workers(Settings(), None) == len(os.sched_getaffinity(0))
    assert default_workers(Settings(), 0) == 0
    monkeypatch.setenv("PATHVIZ_WORKERS", "3")
    assert default_workers(Settings(), None) == 3
    assert main(["serve", "--port", "0", "--workers", "-1"]) == 2
    assert capsys.readouterr().err == "pathviz: error: --workers must be 0 to 256, not -1\n"
