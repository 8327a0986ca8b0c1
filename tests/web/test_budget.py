"""Budgets that mean what they say: a run's time limit is its compute time, its slot is free
when its result is out, and compiling kernels is done at start-up, never inside a run."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
from typing import Any

import pytest
from fastapi.testclient import TestClient

import pathviz.web.runner as runner

pytestmark = pytest.mark.timeout(120)

# A scene that takes well under 0.1 s of compute and about a thousand events (seed 1).
QUICK = {"time_limit": 0.5}
TINY_QUEUE = {"queue_chunks": 1, "chunk_events": 4}  # the worker blocks after a few events


def paused_until_blocked(t: Any, scene: dict[str, Any]) -> None:
    t.send(type="plan", scenario=scene, planner="rrt-connect", seed=1, params=QUICK,
           paused=True)
    t.until_type("state", state="paused")
    t.send(type="step", count=3)  # the planner has begun: its clock runs
    t.until_type("state", state="paused")


def test_a_paused_run_longer_than_its_time_limit_still_solves(make_app, maze_scene, talk):
    with TestClient(make_app(**TINY_QUEUE)) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        paused_until_blocked(t, maze_scene)
        threading.Event().wait(1.5)  # three time limits, paused
        t.send(type="resume")
        result = t.until_type("result")[-1]
    assert result["status"] == "solved", result["reason"]


def test_waiting_at_the_compute_gate_does_not_count(make_app, maze_scene, talk):
    app = make_app(**TINY_QUEUE)
    with TestClient(app) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        paused_until_blocked(t, maze_scene)
        gate = app.state.gate
        assert gate.acquire()  # another run computes for a long time
        try:
            t.send(type="resume")
            t.until_type("state", state="running")
            threading.Event().wait(1.5)
        finally:
            gate.release()
        result = t.until_type("result")[-1]
    assert result["status"] == "solved", result["reason"]


def test_a_rest_run_stuck_at_the_gate_is_stopped_by_the_wall_clock(make_app, maze_scene):
    app = make_app(request_timeout_s=0.3, cancel_grace_s=5.0)
    with TestClient(app) as c:
        gate = app.state.gate
        assert gate.acquire()  # the run never gets its turn
        try:
            r = c.post("/api/plan", json={"scenario": maze_scene, "params": {"time_limit": 0.3}})
        finally:
            gate.release()
        assert r.status_code == 200, r.text
        body = r.json()
        assert body["status"] == "stopped" and "longer than" in body["reason"]
        assert app.state.limiter.active == 0


class Lingering:
    """A run whose worker thread lingers after its last event until ``go`` is set."""

    def __init__(self, events: Any, go: threading.Event) -> None:
        self.events, self.go = events, go

    def __iter__(self) -> Lingering:
        return self

    def __next__(self) -> Any:
        return next(self.events)

    def close(self) -> None:
        self.go.wait(10)
        self.events.close()


def test_the_run_slot_is_free_when_the_result_arrives(make_app, open_scene, talk, monkeypatch):
    go = threading.Event()
    real = runner.run_setup
    monkeypatch.setattr(runner, "run_setup", lambda *a, **k: Lingering(real(*a, **k), go))
    app = make_app(max_runs_per_client=1)
    try:
        with TestClient(app) as c, c.websocket_connect("/ws/plan") as ws:
            t = talk(ws)
            for run in (1, 2):
                t.send(type="plan", scenario=open_scene, seed=run, params={"max_nodes": 300})
                t.until_type("result", run=run)
                assert app.state.limiter.active == 0  # though the worker has not ended yet
                t.until_type("state", run=run, state="done")
            assert not [m for m in t.seen if m["type"] == "error"]
    finally:
        go.set()


# -- compiled kernels: at start-up, never inside a run ----------------------------------------

COMPILED = """
import json, sys
from numba.core.registry import CPUDispatcher

def compiled():
    out = {}
    for name, mod in list(sys.modules.items()):
        if name.startswith("pathviz"):
            for key, value in vars(mod).items():
                if isinstance(value, CPUDispatcher):
                    out[f"{value.py_func.__module__}.{key}"] = len(value.signatures)
    return out
"""

AT_START_UP = COMPILED + """
from fastapi.testclient import TestClient
from pathviz.run import collect, plan
from pathviz.scenario import load_example
from pathviz.planners import PLANNERS
from pathviz.web.app import create_app
from pathviz.web.settings import Settings

app = create_app(Settings(db_path=sys.argv[1], allowed_hosts=("testserver",)))
before = compiled()
with TestClient(app):
    started = compiled()
    for name in ("maze_holonomic", "maze_diff_drive", "open_dubins", "open_reeds_shepp"):
        for planner, cls in PLANNERS.items():
            scene = load_example(name)
            if scene.robot.model in (getattr(cls, "models", None) or (scene.robot.model,)):
                collect(plan(scene, planner, {"max_nodes": 300}, seed=1))
    ran = compiled()
print(json.dumps({"before": before, "started": started, "ran": ran}))
"""

IN_SETUP = COMPILED + """
from pathviz.run import collect, run_setup, setup
from pathviz.scenario import load_example

s = setup(load_example("open_reeds_shepp"), "rrt-connect", {"max_nodes": 300}, seed=1)
at_begin = compiled()
result = collect(run_setup(s))
print(json.dumps({"at_begin": at_begin, "ran": compiled(), "status": result.finished.status.value}))
"""


def fresh_process(script: str, *args: str) -> dict[str, Any]:
    out = subprocess.run([sys.executable, "-c", script, *args], capture_output=True, text=True,
                         timeout=300, check=True)
    data: dict[str, Any] = json.loads(out.stdout.strip().splitlines()[-1])
    return data


def kernel_modules(counts: dict[str, int]) -> set[str]:
    return {name.rsplit(".", 1)[0] for name, n in counts.items() if n}


def test_start_up_compiles_the_kernels_before_any_run(tmp_path):
    got = fresh_process(AT_START_UP, str(tmp_path / "p.db"))
    assert not kernel_modules(got["before"])  # a fresh process: nothing compiled yet
    assert kernel_modules(got["started"]) >= {
        "pathviz._collide", "pathviz.steering._dubins_words", "pathviz.steering._rs_words",
        "pathviz.steering._sample", "pathviz.steering._nearest"}
    assert got["ran"] == got["started"]  # runs of every planner and model compile nothing


def test_a_run_clock_starts_after_its_kernels_are_ready():
    got = fresh_process(IN_SETUP)
    assert got["status"] == "solved"
    assert kernel_modules(got["at_begin"])
    assert got["ran"] == got["at_begin"]  # nothing compiled (or loaded) while the clock ran
