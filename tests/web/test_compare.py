"""POST /api/compare: the figures of `pathviz plan`, refusals that name the field, bounds in time
and count, the server's run slots and compute gate; and the page at /compare and /cs/compare."""

from __future__ import annotations

import csv
import io
import json
import time
from collections.abc import Callable
from typing import Any

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from pathviz.cli import main as cli_main
from pathviz.compare import five_numbers
from pathviz.planners import PLANNERS
from pathviz.run import get_planner

from .conftest import example, walled

SAME = ("status", "reason", "path_length", "nodes", "edges", "iterations", "collision_checks")


def cli_figures(capsys: pytest.CaptureFixture[str], scene: str, planner: str, seed: int,
                *sets: str) -> dict[str, Any]:
    capsys.readouterr()
    code = cli_main(["plan", scene, "--planner", planner, "--seed", str(seed), "--json",
                     *(arg for a in sets for arg in ("--set", a))])
    doc = json.loads(capsys.readouterr().out)
    assert code == (0 if doc["status"] == "solved" else 1)
    return {"status": doc["status"], "reason": doc["reason"], **doc["stats"]}


CASES = [("open_holonomic", name) for name in sorted(PLANNERS)
         if getattr(PLANNERS[name], "models", None) is None] + [
    ("open_reeds_shepp", "rrt-connect"), ("open_reeds_shepp", "prm"),
    ("open_reeds_shepp", "hybrid-astar")]


@pytest.mark.parametrize(("scene", "planner"), CASES)
def test_each_run_gives_the_figures_of_pathviz_plan(client: TestClient, capsys: Any,
                                                    scene: str, planner: str) -> None:
    r = client.post("/api/compare", json={"scenario": example(scene),
                                          "planners": [{"planner": planner}], "seeds": [3, 7]})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["complete"] is True
    assert [(run["planner"], run["seed"]) for run in body["runs"]] == [(planner, 3), (planner, 7)]
    for run in body["runs"]:
        want = cli_figures(capsys, scene, planner, run["seed"])
        assert {k: run[k] for k in SAME} == {k: want[k] for k in SAME}, run["seed"]
        assert run["solved"] == (want["status"] == "solved")
        assert run["elapsed_s"] > 0


def test_the_summary_is_the_five_numbers_of_the_runs(client: TestClient) -> None:
    names = ["rrt", "rrt-connect", "prm"]
    r = client.post("/api/compare", json={"scenario": example("maze_holonomic"),
                                          "planners": [{"planner": n} for n in names],
                                          "seeds": [1, 2, 3, 4]})
    assert r.status_code == 200, r.text
    body = r.json()
    assert [s["planner"] for s in body["summary"]] == names
    assert len(body["runs"]) == 12
    for s in body["summary"]:
        mine = [run for run in body["runs"] if run["planner"] == s["planner"]]
        solved = [run for run in mine if run["solved"]]
        assert (s["runs"], s["solved"]) == (4, len(solved))
        assert s["success_rate"] == pytest.approx(len(solved) / 4)
        assert s["collision_checks"] == five_numbers(run["collision_checks"] for run in mine)
        assert s["path_length"] == five_numbers(run["path_length"] for run in solved)
    assert [p["range"] for p in body["params"][:2]] == [8.0, 8.0]


def test_params_are_used_as_given(client: TestClient, capsys: Any) -> None:
    r = client.post("/api/compare", json={
        "scenario": example("maze_holonomic"), "seeds": [2],
        "planners": [{"planner": "prm", "params": {"samples": 40, "neighbors": 4}}]})
    assert r.status_code == 200, r.text
    assert (r.json()["params"][0]["samples"], r.json()["params"][0]["neighbors"]) == (40, 4)
    run = r.json()["runs"][0]
    want = cli_figures(capsys, "maze_holonomic", "prm", 2, "samples=40", "neighbors=4")
    default = cli_figures(capsys, "maze_holonomic", "prm", 2)
    assert {k: run[k] for k in SAME} == {k: want[k] for k in SAME}
    assert {k: run[k] for k in SAME} != {k: default[k] for k in SAME}


OPEN = example("open_holonomic")
BAD: list[tuple[dict[str, Any], int, list[Any], str]] = [
    ({"planners": [], "seeds": [1]}, 422, ["planners"], "1 to 4"),
    ({"planners": [{"planner": n} for n in ["rrt", "est", "prm", "rrt-connect", "rrt"]],
      "seeds": [1]}, 422, ["planners"], "1 to 4"),
    ({"planners": [{"planner": "a-star"}], "seeds": [1]}, 422, ["planners", 0, "planner"],
     "unknown planner"),
    ({"planners": [{"planner": "rrt"}, {"planner": "rrt", "params": {"range": 2}}],
      "seeds": [1]}, 422, ["planners", 1, "planner"], "listed twice"),
    ({"planners": [{"planner": "rrt"}, {"planner": "hybrid-astar"}], "seeds": [1]}, 422,
     ["planners", 1, "planner"], "plans only for the robot models dubins, reeds_shepp"),
    ({"planners": [{"planner": "rrt", "params": {"range": -5}}], "seeds": [1]}, 422,
     ["planners", 0, "params", "range"], "at least"),
    ({"planners": [{"planner": "rrt", "params": {"goal_bais": 0.1}}], "seeds": [1]}, 422,
     ["planners", 0, "params", "goal_bais"], "unknown parameter"),
    ({"planners": [{"planner": "rrt", "params": {"max_nodes": 10**6}}], "seeds": [1]}, 422,
     ["planners", 0, "params", "max_nodes"], "on this server"),
    ({"planners": [{"planner": "rrt"}], "seeds": []}, 422, ["seeds"], "at least one"),
    ({"planners": [{"planner": "rrt"}], "seeds": list(range(51))}, 413, ["seeds"], "at most 50"),
    ({"planners": [{"planner": "rrt"}], "seeds": [4, 5, 4]}, 422, ["seeds", 2], "listed twice"),
    ({"planners": [{"planner": "rrt"}], "seeds": [-1]}, 422, ["seeds", 0], "between 0"),
    ({"planners": [{"planner": "rrt"}], "seeds": ["1"]}, 422, ["seeds", 0], "integer"),
    ({"planners": [{"planner": "rrt"}]}, 422, ["seeds"], "required"),
    ({"planners": [{"planner": "rrt"}], "seeds": [1], "scenario": {**OPEN, "start": [8, 6, 0]}},
     422, ["scenario", "start"], "collides"),
]


@pytest.mark.parametrize(("body", "status", "loc", "words"), BAD)
def test_bad_input_is_refused_naming_the_field(client: TestClient, body: dict[str, Any],
                                               status: int, loc: list[Any], words: str) -> None:
    r = client.post("/api/compare", json={"scenario": OPEN, **body})
    assert r.status_code == status, r.text
    detail = r.json()["detail"]
    assert detail[0]["loc"] == loc, detail
    assert words in detail[0]["msg"], detail


def _no_flood_fill(planner: str) -> dict[str, Any]:
    """Planners that prove a walled-in goal at once are told not to: they must grow."""
    return {"flood_fill": False} if any(p.name == "flood_fill"
                                        for p in get_planner(planner).params) else {}


def test_a_comparison_stops_at_its_time_bound_and_returns_the_runs_done(
        make_app: Callable[..., FastAPI]) -> None:
    # each run of the walled scene uses its whole time cap (0.25 s); 12 of them cannot fit
    # in the comparison's bound of twice that
    with TestClient(make_app(max_run_seconds=0.25)) as c:
        t0 = time.monotonic()
        r = c.post("/api/compare", json={"scenario": walled(), "seeds": list(range(12)),
                                         "planners": [{"planner": "rrt",
                                                       "params": _no_flood_fill("rrt")}]})
        took = time.monotonic() - t0
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["complete"] is False
    assert "longer than" in body["reason"]
    assert len(body["runs"]) < 12  # (how many were done depends on the machine's load)
    assert all(run["status"] == "no_path" and "time limit" in run["reason"]
               for run in body["runs"])
    assert took < 0.5 + 2.0 + 3.0  # the bound, the grace time and a slow machine's slack


def test_a_comparison_holds_one_of_the_clients_run_slots(client: TestClient) -> None:
    limiter = client.app.state.limiter  # type: ignore[attr-defined]
    held = [limiter.acquire("testclient") for _ in range(limiter.max_per_client)]
    try:
        r = client.post("/api/compare", json={"scenario": OPEN, "seeds": [1],
                                              "planners": [{"planner": "rrt"}]})
        assert r.status_code == 429, r.text
        assert "too many runs from this client" in r.json()["detail"][0]["msg"]
    finally:
        for slot in held:
            slot.release()
    r = client.post("/api/compare", json={"scenario": OPEN, "seeds": [1],
                                          "planners": [{"planner": "rrt"}]})
    assert r.status_code == 200
    assert limiter.active == 0


def test_a_comparison_computes_only_with_a_turn_at_the_compute_gate(
        make_app: Callable[..., FastAPI]) -> None:
    # while another run holds the only compute slot, no run of the comparison can finish: at
    # its time bound it stops with nothing done (runs stopped half-way are not reported)
    with TestClient(make_app(max_run_seconds=0.3, compute_slots=1)) as c:
        gate = c.app.state.gate  # type: ignore[attr-defined]
        assert gate.acquire()
        try:
            r = c.post("/api/compare", json={"scenario": OPEN, "seeds": [1, 2],
                                             "planners": [{"planner": "rrt-connect"}]})
        finally:
            gate.release()
        assert r.status_code == 200, r.text
        assert r.json()["runs"] == [] and r.json()["complete"] is False
        r = c.post("/api/compare", json={"scenario": OPEN, "seeds": [1, 2],
                                         "planners": [{"planner": "rrt-connect"}]})
        assert [run["status"] for run in r.json()["runs"]] == ["solved", "solved"]


def test_the_endpoint_is_documented(client: TestClient) -> None:
    doc = client.get("/openapi.json").json()
    post = doc["paths"]["/api/compare"]["post"]
    assert {"200", "413", "422", "429"} <= set(post["responses"])
    assert "4 planners and 50 seeds" in post["description"]


@pytest.mark.parametrize(("path", "lang", "title"), [("/compare", "en", "Compare planners"),
                                                     ("/cs/compare", "cs", "Porovnání plánovačů")])
def test_the_page_in_each_language(client: TestClient, path: str, lang: str,
                                   title: str) -> None:
    r = client.get(path)
    assert r.status_code == 200
    html = r.text
    assert f'<html lang="{lang}">' in html
    assert f"<title>{title} - pathviz</title>" in html
    assert '<link rel="alternate" hreflang="en" href="/compare">' in html
    assert '<link rel="alternate" hreflang="cs" href="/cs/compare">' in html
    assert 'src="/static/js/compare/main.js"' in html
    assert 'data-max-planners="4"' in html and 'data-max-seeds="50"' in html


def test_the_applet_has_a_button_to_the_page(client: TestClient) -> None:
    assert 'data-command="compare"' in client.get("/").text


def test_the_endpoint_and_pathviz_compare_give_the_same_rows(client: TestClient, tmp_path: Any,
                                                             capsys: Any) -> None:
    out = tmp_path / "runs.csv"
    code = cli_main(["compare", "maze_holonomic", "--planner", "rrt", "--planner", "est",
                     "--seeds", "3", "--first-seed", "5", "--set", "range=4", "--csv", str(out)])
    assert code == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split(":")[0] for line in lines] == ["rrt", "est"]
    rows = list(csv.DictReader(io.StringIO(out.read_text(encoding="utf-8"))))
    r = client.post("/api/compare", json={
        "scenario": example("maze_holonomic"), "seeds": [5, 6, 7],
        "planners": [{"planner": "rrt", "params": {"range": 4}}, {"planner": "est",
                                                                  "params": {"range": 4}}]})
    runs = r.json()["runs"]
    assert len(rows) == len(runs) == 6
    for row, run in zip(rows, runs, strict=True):
        assert (row["planner"], int(row["seed"]), row["status"], row["reason"]) == (
            run["planner"], run["seed"], run["status"], run["reason"])
        assert row["solved"] == ("true" if run["solved"] else "false")
        for k in ("nodes", "edges", "iterations", "collision_checks"):
            assert int(row[k]) == run[k], k
        assert (float(row["path_length"]) if row["path_length"] else None) == run["path_length"]
