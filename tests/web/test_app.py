"""The application factory, settings, asset folders and ``serve()`` in a real process."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import httpx
import pytest

from pathviz.web import create_app
from pathviz.web.assets import asset_dir
from pathviz.web.settings import Settings, default_db_path

pytestmark = pytest.mark.timeout(60)


def test_each_app_has_its_own_state(tmp_path):
    a = create_app(Settings(db_path=tmp_path / "a.db", max_runs=3))
    b = create_app(Settings(db_path=tmp_path / "b.db", max_runs=5))
    assert a.state.limiter.max_runs == 3 and b.state.limiter.max_runs == 5
    assert a.state.store.path != b.state.store.path


def test_settings_come_from_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("PATHVIZ_MAX_RUN_NODES", "1234")
    monkeypatch.setenv("PATHVIZ_DB_PATH", str(tmp_path / "env.db"))
    s = Settings()
    assert s.max_run_nodes == 1234 and s.resolved_db_path() == tmp_path / "env.db"


def test_default_database_is_in_the_user_data_dir(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path))
    assert default_db_path() == tmp_path / "pathviz" / "pathviz.db"
    monkeypatch.delenv("XDG_DATA_HOME")
    assert default_db_path().parts[-4:] == (".local", "share", "pathviz", "pathviz.db")


def test_assets_are_found_without_settings():
    assert (asset_dir("templates") / "base.html").is_file()
    assert asset_dir("static").is_dir()
    assert asset_dir("static", tmp := asset_dir("templates")) == tmp


def test_settings_override_through_dependency_overrides(client):
    from pathviz.web.settings import get_settings

    client.app.dependency_overrides[get_settings] = lambda: Settings(max_run_nodes=10)
    try:
        scene = client.get("/api/examples/open_holonomic").json()
        r = client.post("/api/plan", json={"scenario": scene, "params": {"max_nodes": 11}})
        assert r.status_code == 422 and "at most 10" in r.json()["detail"][0]["msg"]
    finally:
        client.app.dependency_overrides.clear()


def answer(url: str) -> httpx.Response:
    """GET ``url`` once the server listens (it has printed its address just before)."""
    deadline = time.monotonic() + 30
    while True:
        try:
            return httpx.get(url, timeout=10)
        except httpx.ConnectError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.05)


def test_serve_writes_the_url_and_answers(tmp_path):
    code = ("from pathviz.web.app import serve; "
            f"serve(host='127.0.0.1', port=0, db={str(tmp_path / 's.db')!r})")
    env = {**os.environ, "XDG_DATA_HOME": str(tmp_path)}
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True, env=env)
    try:
        line = proc.stdout.readline()
        assert line.startswith("pathviz is running at http://127.0.0.1:"), line
        url = line.split(" at ", 1)[1].strip()
        r = answer(url + "api/planners")
        assert r.status_code == 200 and any(p["name"] == "rrt" for p in r.json())
        assert (tmp_path / "s.db").exists()
    finally:
        proc.terminate()
        proc.wait(10)


def test_a_real_server_frees_a_disconnected_clients_run_at_once(tmp_path):
    """Under uvicorn: closing the socket ends the run, so the client's only slot is free again."""
    from websockets.sync.client import connect

    code = f"from pathviz.web.app import serve; serve(port=0, db={str(tmp_path / 's.db')!r})"
    env = {**os.environ, "PATHVIZ_MAX_RUNS_PER_CLIENT": "1"}
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True, env=env)
    try:
        url = proc.stdout.readline().split(" at ", 1)[1].strip().replace("http", "ws") + "ws/plan"
        scene = {"bounds": [0, 0, 20, 20], "robot": {"model": "holonomic", "footprint": [
            [0.3, 0], [0, 0.3], [-0.3, 0], [0, -0.3]]}, "start": [2, 2, 0], "goal": [18, 18, 0],
            "obstacles": [[[15, 15], [20, 15], [20, 16], [15, 16]],
                          [[15, 15], [16, 15], [16, 20], [15, 20]]]}
        plan = json.dumps({"type": "plan", "scenario": scene, "planner": "rrt",
                           "params": {"max_nodes": 50_000, "time_limit": 30,
                                      "flood_fill": False}})  # walled in: a run that lasts
        base = url.replace("ws", "http", 1).removesuffix("ws/plan")
        answer(base + "api/planners")
        with connect(url) as first, connect(url) as second:
            first.send(plan)
            assert json.loads(first.recv(30))["type"] == "started"
            second.send(plan)
            assert json.loads(second.recv(30))["code"] == 429  # the one slot is taken
            first.close()
            deadline = time.monotonic() + 30
            while True:  # the slot comes free once the server has seen the close
                second.send(plan)
                reply = json.loads(second.recv(30))
                if reply.get("code") != 429 or time.monotonic() > deadline:
                    break
                time.sleep(0.05)
            assert reply["type"] == "started", reply
    finally:
        proc.terminate()
        proc.wait(10)
