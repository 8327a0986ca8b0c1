"""REST: saving scenarios with their settings and loading them back, across restarts and threads,
on each backend of the store (an SQLite file, a PostgreSQL database)."""

from __future__ import annotations

import re
import threading

import pytest
from fastapi.testclient import TestClient

pytestmark = pytest.mark.timeout(60)


@pytest.fixture
def app_on(make_app, db_target):
    """Apps on the test's databases (by name, per backend); their stores closed afterwards."""
    apps = []

    def make(name: str = "pathviz"):
        target = db_target(name)
        key = "database_url" if isinstance(target, str) else "db_path"
        apps.append(make_app(**{key: target}))
        return apps[-1]

    yield make
    for app in apps:
        app.state.store.close()


@pytest.fixture
def client(app_on):
    with TestClient(app_on()) as c:
        yield c


def body_for(scene, seed=4):
    return {"scenario": scene, "planner": "rrt", "params": {"range": 2.5}, "seed": seed}


def test_save_then_load_gives_the_same_body(client, open_scene):
    r = client.post("/api/scenarios", json=body_for(open_scene))
    assert r.status_code == 201, r.text
    saved = r.json()
    assert re.fullmatch(r"[A-Za-z0-9_-]{10}", saved["id"])
    assert saved["url"] == f"/s/{saved['id']}"
    got = client.get(f"/api/scenarios/{saved['id']}")
    assert got.status_code == 200 and got.json() == body_for(open_scene)


def test_defaults_are_saved_explicitly(client, open_scene):
    sid = client.post("/api/scenarios", json={"scenario": open_scene}).json()["id"]
    assert client.get(f"/api/scenarios/{sid}").json() == {
        "scenario": open_scene, "planner": "rrt-connect", "params": {}, "seed": 0}


def test_ids_are_random_not_sequential(client, open_scene):
    ids = [client.post("/api/scenarios", json=body_for(open_scene)).json()["id"] for _ in range(20)]
    assert len(set(ids)) == 20
    assert ids != sorted(ids) and ids != sorted(ids, reverse=True)  # 2 in 20! for random ids
    assert len({i[:6] for i in ids}) > 10  # no shared prefix as a counter would give


@pytest.mark.parametrize("sid", ["abcdefghij", "short", "x" * 11, "../../etc"])
def test_unknown_ids_are_404(client, sid):
    assert client.get(f"/api/scenarios/{sid}").status_code == 404


@pytest.mark.parametrize("change, loc", [
    ({"planner": "nope"}, ["planner"]),
    ({"params": {"range": "far"}}, ["params", "range"]),
    ({"seed": 1.5}, ["seed"]),
])
def test_bad_saves_are_422_naming_the_field(client, open_scene, change, loc):
    r = client.post("/api/scenarios", json={**body_for(open_scene), **change})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == loc


def test_bad_scenarios_are_not_saved(client, open_scene):
    open_scene["robot"]["footprint"] = [[0, 0], [1, 0]]
    r = client.post("/api/scenarios", json=body_for(open_scene))
    assert r.status_code == 422
    assert r.json()["detail"][0]["loc"] == ["scenario", "robot", "footprint"]


def test_saved_scenarios_survive_a_restart(app_on, open_scene, maze_scene):
    with TestClient(app_on("kept")) as c:
        a = c.post("/api/scenarios", json=body_for(open_scene, 1)).json()["id"]
        b = c.post("/api/scenarios", json=body_for(maze_scene, 2)).json()["id"]
    with TestClient(app_on("kept")) as c:
        assert c.get(f"/api/scenarios/{a}").json() == body_for(open_scene, 1)
        assert c.get(f"/api/scenarios/{b}").json() == body_for(maze_scene, 2)
        assert c.get(f"/s/{a}").status_code == 200
    with TestClient(app_on("other")) as c:
        assert c.get(f"/api/scenarios/{a}").status_code == 404
        assert c.get(f"/s/{a}").status_code == 404


def test_concurrent_saves_are_all_kept(app_on, open_scene):
    app = app_on("busy")
    saved: list[tuple[str, int]] = []
    errors: list[BaseException] = []
    lock = threading.Lock()

    def writer(k: int) -> None:
        try:
            with TestClient(app) as c:
                for i in range(8):
                    seed = k * 100 + i
                    r = c.post("/api/scenarios", json=body_for(open_scene, seed))
                    assert r.status_code == 201, r.text
                    with lock:
                        saved.append((r.json()["id"], seed))
        except BaseException as exc:  # reported below
            errors.append(exc)

    threads = [threading.Thread(target=writer, args=(k,)) for k in range(12)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(30)
    assert not errors, errors
    assert len(saved) == 96 and len({sid for sid, _ in saved}) == 96
    assert app.state.store.count() == 96
    with TestClient(app_on("busy")) as c:
        for sid, seed in saved:
            assert c.get(f"/api/scenarios/{sid}").json()["seed"] == seed


@pytest.mark.parametrize("lang", ["en", "cs"])
def test_a_database_that_stops_answering_gives_503_with_retry_after(app_on, open_scene, lang):
    """A save or load the database cannot serve (locked, connection lost, timed out) is a 503
    the client may retry, in the asked language, never a 500."""
    app = app_on()
    backend = app.state.store.backend
    with TestClient(app) as c:
        sid = c.post("/api/scenarios", json=body_for(open_scene)).json()["id"]

        def down(*args):
            raise backend.transient[0]("the server closed the connection")

        backend.fetch = backend.insert = down
        for r in (c.get(f"/api/scenarios/{sid}", params={"lang": lang}),
                  c.post("/api/scenarios", params={"lang": lang}, json=body_for(open_scene))):
            assert r.status_code == 503, r.text
            assert r.headers["Retry-After"] == "5"
            (item,) = r.json()["detail"]
            assert item["type"] == "store.unavailable"
            assert ("neodpovídá" if lang == "cs" else "not answering") in item["msg"]
