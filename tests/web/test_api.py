"""REST: catalogue endpoints, POST /api/plan and POST /api/validate."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import pathviz
from pathviz.planners import PLANNERS
from pathviz.scenario import example_names

pytestmark = pytest.mark.timeout(60)

FAST = {"max_nodes": 300, "time_limit": 5.0}


def test_models_list_every_model_with_its_fields(client):
    models = {m["name"]: m for m in client.get("/api/models").json()}
    assert {"holonomic", "diff_drive", "dubins", "reeds_shepp", "trailer"} <= set(models)
    assert models["holonomic"]["fields"] == [] and models["holonomic"]["available"] is True
    radius = next(f for f in models["dubins"]["fields"] if f["name"] == "turning_radius")
    assert (radius["min"], radius["max"], radius["exclusive_min"]) == (0.0, 1000.0, True)
    trailer = {f["name"]: f for f in models["trailer"]["fields"]}
    assert {"turning_radius", "trailer.hitch_offset", "trailer.hitch_length",
            "trailer.max_hitch_angle", "trailer.footprint"} <= set(trailer)
    assert trailer["trailer.max_hitch_angle"]["exclusive_max"] is True
    assert models["trailer"]["pose_dim"] == 4 and models["dubins"]["pose_dim"] == 3


def test_planners_are_the_registry_described(client):
    got = client.get("/api/planners").json()
    assert [p["name"] for p in got] == list(PLANNERS)
    for p in got:
        assert p == {**PLANNERS[p["name"]].describe()}
        names = {q["name"] for q in p["params"]}
        assert {"time_limit", "max_nodes", "max_iterations"} <= names


def test_examples_list_and_each_is_the_file(client):
    got = client.get("/api/examples").json()
    assert [e["name"] for e in got] == example_names()
    holo = next(e for e in got if e["name"] == "open_holonomic")
    assert holo["model"] == "holonomic" and holo["solvable"] is True and holo["description"]
    one = client.get("/api/examples/open_holonomic")
    assert one.status_code == 200
    with open(Path(pathviz.__file__).parent / "examples" / "open_holonomic.json") as f:
        assert one.json() == json.load(f)
    assert client.get("/api/examples/no_such_example").status_code == 404


def test_plan_solves_and_reports(client, open_scene):
    r = client.post("/api/plan", json={"scenario": open_scene, "planner": "rrt-connect",
                                       "params": FAST, "seed": 3})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["solved"] is True and body["status"] == "solved" and body["tree"] is None
    sol = body["solution"]
    assert set(sol) == {"segments", "poses", "length", "cost", "raw_length"}
    assert sol["poses"][0][:2] == pytest.approx(open_scene["start"][:2])
    assert sol["poses"][-1][:2] == pytest.approx(open_scene["goal"][:2], abs=1e-6)
    assert body["stats"]["nodes"] >= 2 and body["stats"]["path_length"] == sol["length"]


def test_plan_is_deterministic_by_seed_and_matches_the_core(client, open_scene, helpers):
    req = {"scenario": open_scene, "planner": "rrt", "params": FAST, "seed": 11,
           "include_tree": True}
    a, b = (client.post("/api/plan", json=req).json() for _ in range(2))
    assert helpers.strip_times(a["tree"]) == helpers.strip_times(b["tree"])
    assert a["solution"] == b["solution"]
    core = helpers.reference(open_scene, "rrt", FAST, 11)
    assert helpers.strip_times(a["tree"]) == helpers.strip_times(core)
    other = client.post("/api/plan", json={**req, "seed": 12}).json()
    assert helpers.strip_times(other["tree"]) != helpers.strip_times(a["tree"])


def test_plan_budget_defaults_are_lowered_to_the_server_cap(make_app, walled_scene):
    from fastapi.testclient import TestClient

    with TestClient(make_app(max_run_nodes=200)) as c:
        body = c.post("/api/plan", json={"scenario": walled_scene, "planner": "rrt",
                                          "params": {"flood_fill": False}}).json()
        assert body["status"] == "no_path" and "node budget of 200" in body["reason"]
        assert body["stats"]["nodes"] == 200
        r = c.post("/api/plan", json={"scenario": walled_scene, "params": {"max_nodes": 201}})
        assert r.status_code == 422
        assert r.json()["detail"][0]["loc"] == ["params", "max_nodes"]


@pytest.mark.parametrize("change, loc", [
    ({"planner": "teleport"}, ["planner"]),
    ({"params": {"bogus": 1}}, ["params", "bogus"]),
    ({"params": {"range": -1}}, ["params", "range"]),
    ({"params": {"max_nodes": 10**9}}, ["params", "max_nodes"]),
    ({"params": {"time_limit": 1000}}, ["params", "time_limit"]),
    ({"seed": True}, ["seed"]),
    ({"seed": "1"}, ["seed"]),
    ({"seed": -1}, ["seed"]),
    ({"include_tree": 1}, ["include_tree"]),
    ({"colour": "red"}, ["colour"]),
    ({"scenario": [1, 2]}, ["scenario"]),
])
def test_plan_rejects_bad_fields_naming_them(client, open_scene, change, loc):
    r = client.post("/api/plan", json={"scenario": open_scene, **change})
    assert r.status_code == 422, r.text
    detail = r.json()["detail"]
    assert detail[0]["loc"] == loc and detail[0]["msg"]


@pytest.mark.parametrize("edit, loc", [
    (lambda s: s.update(bounds=[0, 0, -1, 5]), ["scenario", "bounds"]),
    (lambda s: s["robot"].update(model="hovercraft"), ["scenario", "robot", "model"]),
    (lambda s: s["obstacles"].append([[0, 0], [1, 1]]), ["scenario", "obstacles", 6]),
    (lambda s: s.update(start=[8.5, 6, 0]), ["scenario", "start"]),
    (lambda s: s.pop("goal"), ["scenario", "goal"]),
])
def test_plan_rejects_bad_scenarios_naming_the_field(client, open_scene, edit, loc):
    edit(open_scene)
    r = client.post("/api/plan", json={"scenario": open_scene, "params": FAST})
    assert r.status_code == 422, r.text
    assert r.json()["detail"][0]["loc"] == loc


def test_unparseable_json_is_400_with_a_reason(client):
    r = client.post("/api/plan", content=b'{"scenario": ',
                    headers={"content-type": "application/json"})
    assert r.status_code == 400
    assert "not valid JSON" in r.json()["detail"][0]["msg"]


def test_bodies_over_the_limit_are_413(make_app, open_scene):
    from fastapi.testclient import TestClient

    with TestClient(make_app(max_body_bytes=4096)) as c:
        big = {"scenario": {**open_scene, "description": "x" * 5000}}
        r = c.post("/api/plan", json=big)
        assert r.status_code == 413 and r.json()["detail"][0]["loc"] == ["body"]

        def chunks():  # no Content-Length: the size is counted as the body arrives
            yield b'{"scenario": {"description": "'
            for _ in range(10):
                yield b"y" * 1000
            yield b'"}}'

        r = c.post("/api/plan", content=chunks(), headers={"content-type": "application/json"})
        assert r.status_code == 413
        small = c.post("/api/plan", json={"scenario": open_scene, "params": FAST})
        assert small.status_code == 200


def test_scenarios_over_the_size_limits_are_413(client, open_scene):
    tri = [[1, 1], [1.5, 1], [1, 1.5]]
    big = {**open_scene, "obstacles": [tri] * 501}
    r = client.post("/api/plan", json={"scenario": big})
    assert r.status_code == 413, r.text
    assert r.json()["detail"][0]["loc"][:2] == ["scenario", "obstacles"]
    assert client.post("/api/validate", json=big).status_code == 413


def test_plan_over_the_run_limit_is_429(make_app, open_scene):
    from fastapi.testclient import TestClient

    app = make_app(max_runs=1)
    with TestClient(app) as c:
        slot = app.state.limiter.acquire("someone else")
        r = c.post("/api/plan", json={"scenario": open_scene, "params": FAST})
        assert r.status_code == 429 and "too many runs" in r.json()["detail"][0]["msg"]
        slot.release()
        assert c.post("/api/plan", json={"scenario": open_scene, "params": FAST}).status_code == 200
        assert app.state.limiter.active == 0


def test_plan_time_limit_bounds_the_request(make_app, walled_scene):
    from fastapi.testclient import TestClient

    with TestClient(make_app(request_timeout_s=0.3)) as c:
        r = c.post("/api/plan", json={"scenario": walled_scene, "planner": "rrt",
                                      "params": {"max_nodes": 50_000, "flood_fill": False}})
        body = r.json()
        assert body["status"] == "no_path" and "time limit of 0.3 s" in body["reason"]
        assert body["stats"]["elapsed_s"] >= 0.3  # stopped by the lowered limit, not before


def test_validate_a_good_scenario(client, open_scene):
    body = client.post("/api/validate", json=open_scene).json()
    assert body["valid"] is True and body["errors"] == []
    assert body["start_free"] is True and body["goal_free"] is True
    assert body["start_reason"] is None
    assert len(body["cspace_obstacles"]) == len(open_scene["obstacles"])
    assert len(body["bounding_boxes"]) == len(open_scene["obstacles"])
    assert body["bounding_boxes"][2] == [20, 3, 24, 8]
    assert body["robot_radius"] == pytest.approx(0.6)
    x0, y0, x1, y1 = body["bounding_boxes"][2]
    grown = body["cspace_obstacles"][2]
    assert min(p[0] for p in grown) == pytest.approx(x0 - 0.6, abs=1e-6)
    assert max(p[1] for p in grown) == pytest.approx(y1 + 0.6, abs=1e-6)


def test_validate_reports_a_colliding_start_and_goal_outside(client, open_scene):
    open_scene["start"] = [22, 5, 0]
    open_scene["goal"] = [29.8, 10, 0]
    body = client.post("/api/validate", json=open_scene).json()
    assert body["valid"] is False
    assert body["start_free"] is False and body["start_reason"] == "collides with obstacle 2"
    assert body["goal_free"] is False and body["goal_reason"] == "leaves the bounds"
    assert [e["loc"] for e in body["errors"]] == [["start"], ["goal"]]


def test_validate_a_bad_scenario_is_200_with_field_errors(client, open_scene):
    open_scene["bounds"] = [0, 0, 0, 0]
    open_scene["robot"]["footprint"] = [[0, 0], [1, 1]]
    r = client.post("/api/validate", json=open_scene)
    assert r.status_code == 200
    body = r.json()
    assert body["valid"] is False
    locs = [e["loc"] for e in body["errors"]]
    assert ["robot", "footprint"] in locs
    assert client.post("/api/validate", content=b"[1]",
                       headers={"content-type": "application/json"}).status_code == 422


def test_openapi_documents_the_api(client):
    spec = client.get("/openapi.json").json()
    paths = spec["paths"]
    for p in ("/api/models", "/api/planners", "/api/examples", "/api/examples/{name}",
              "/api/plan", "/api/validate", "/api/scenarios", "/api/scenarios/{sid}"):
        assert p in paths, p
    plan_op = paths["/api/plan"]["post"]
    assert {"200", "400", "413", "422", "429"} <= set(plan_op["responses"])
    assert "PlanRequest" in json.dumps(plan_op["requestBody"])
    page = client.get("/docs")
    assert page.status_code == 200 and "/openapi.json" in page.text
    assert "cdn" not in page.text.lower() and "https://" not in page.text
    assert client.get("/_docs/swagger-ui-bundle.js").status_code == 200
    assert client.get("/_docs/swagger-ui.css").status_code == 200


def test_include_tree_is_bounded(monkeypatch, client, open_scene):
    from pathviz.web import planning

    monkeypatch.setattr(planning, "MAX_TREE_EVENTS", 50)
    body = {"scenario": open_scene, "planner": "rrt", "params": {"max_nodes": 200}, "seed": 1,
            "include_tree": True}
    r = client.post("/api/plan", json=body)
    assert r.status_code == 200
    doc = r.json()
    assert len(doc["tree"]) == 50 and doc["tree_truncated"] is True
