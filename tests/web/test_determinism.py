"""The same scenario, planner, params and seed give the same events and path: through the
library's ``plan()``, through POST /api/plan (with the tree) and through /ws/plan, for every
planner (both EST variants) and every robot model that can plan."""

from __future__ import annotations

from typing import Any

import pytest

from pathviz.planners import PLANNERS

pytestmark = pytest.mark.timeout(120)

SQUARE = [[0.3, -0.25], [0.3, 0.25], [-0.3, 0.25], [-0.3, -0.25]]
ROBOTS = {"holonomic": {}, "diff_drive": {}, "dubins": {"turning_radius": 1.0},
          "reeds_shepp": {"turning_radius": 1.0}}
PLANNER_RUNS = [("prm", {}), ("rrt", {"range": 3.0}), ("rrt-connect", {"range": 3.0}),
                ("est", {"bidirectional": True}), ("est", {"bidirectional": False}),
                ("rrt-star", {"range": 3.0, "improve_iterations": 40}), ("kpiece", {"range": 3.0}),
                ("prm-star", {"improve_iterations": 40})]
# Planners for the cars only, and deterministic by design: they draw no random numbers.
CAR_RUNS = [("hybrid-astar", {})]
# Combinatorial planners for the holonomic robot and the differential drive, deterministic too.
GRAPH_RUNS = [("trapezoid", {}), ("visibility_graph", {}),
              ("quadtree", {"depth": 4, "max_nodes": 2000}), ("voronoi", {"max_nodes": 2000})]
BUDGET = {"max_nodes": 120, "time_limit": 10.0}  # REST allows at most the 10 s request timeout


def small_scene(model: str) -> dict[str, Any]:
    """A 10 m square with a block in the middle: a short run for any robot."""
    return {"name": f"small_{model}", "bounds": [0, 0, 10, 10],
            "obstacles": [[[4, 3.5], [6, 3.5], [6, 6.5], [4, 6.5]]],
            "robot": {"model": model, "footprint": SQUARE, **ROBOTS[model]},
            "start": [1.5, 1.5, 0.0], "goal": [8.5, 8.5, 1.5707963]}


# The car with a trailer, for the planners that plan for it (small bodies to fit the scene).
TRAILER = {"turning_radius": 1.0, "trailer": {
    "hitch_offset": 0.2, "hitch_length": 0.6, "max_hitch_angle": 1.0,
    "footprint": [[-0.2, -0.2], [0.3, -0.2], [0.3, 0.2], [-0.2, 0.2]]}}
TRAILER_RUNS = [("rrt", {"range": 3.0}), ("rrt-connect", {}), ("est", {"bidirectional": True}),
                ("est", {"bidirectional": False}), ("hybrid-astar", {})]


def trailer_scene() -> dict[str, Any]:
    scene = small_scene("holonomic")
    scene["robot"] = {"model": "trailer", "footprint": SQUARE, **TRAILER}
    scene.update(start=[1.5, 1.5, 0.0, 0.0], goal=[8.5, 8.5, 1.5707963, 0.0])
    return scene


def test_every_planner_is_covered():
    assert {name for name, _ in PLANNER_RUNS + CAR_RUNS + GRAPH_RUNS} == set(PLANNERS)


@pytest.mark.parametrize("model", list(ROBOTS))
@pytest.mark.parametrize(("planner", "extra"), PLANNER_RUNS,
                         ids=["prm", "rrt", "rrt-connect", "est-two-trees", "est-one-tree",
                              "rrt-star", "kpiece", "prm-star"])
def test_library_rest_and_websocket_agree(client, talk, helpers, model, planner, extra):
    scene, params, seed = small_scene(model), {**BUDGET, **extra}, 7
    lib = helpers.strip_times(helpers.reference(scene, planner, params, seed))
    assert lib[-1]["type"] == "finished" and lib[-1]["status"] == "solved", lib[-1]
    solution = next({k: v for k, v in e.items() if k != "type"} for e in lib
                    if e["type"] == "solution")

    r = client.post("/api/plan", json={"scenario": scene, "planner": planner, "params": params,
                                       "seed": seed, "include_tree": True})
    assert r.status_code == 200, r.text
    rest = r.json()
    assert helpers.strip_times(rest["tree"]) == lib and rest["tree_truncated"] is False
    assert rest["solution"] == solution

    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=scene, planner=planner, params=params, seed=seed)
        got = t.run_to_end()
    assert helpers.strip_times(helpers.events_of(got)) == lib
    result = next(m for m in got if m["type"] == "result")
    assert result["solution"] == solution and result["status"] == "solved"

    other = helpers.strip_times(helpers.reference(scene, planner, params, seed + 1))
    assert other != lib  # the seed matters: the agreement above is not between constant outputs


def agree_for_any_seed(client, talk, helpers, scene, planner, params):  # type: ignore[no-untyped-def]
    """A planner that draws no random numbers: the library's solved run at seed 7, equal over REST
    and the WebSocket and at seed 8 too; returns its events (times stripped)."""
    lib = helpers.strip_times(helpers.reference(scene, planner, params, 7))
    assert lib[-1]["type"] == "finished" and lib[-1]["status"] == "solved", lib[-1]
    r = client.post("/api/plan", json={"scenario": scene, "planner": planner, "params": params,
                                       "seed": 7, "include_tree": True})
    assert r.status_code == 200, r.text
    assert helpers.strip_times(r.json()["tree"]) == lib
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=scene, planner=planner, params=params, seed=7)
        assert helpers.strip_times(helpers.events_of(t.run_to_end())) == lib
    assert helpers.strip_times(helpers.reference(scene, planner, params, 8)) == lib
    return lib


@pytest.mark.parametrize("model", ["dubins", "reeds_shepp"])
@pytest.mark.parametrize(("planner", "extra"), CAR_RUNS, ids=[n for n, _ in CAR_RUNS])
def test_car_planners_agree_and_ignore_the_seed(client, talk, helpers, model, planner, extra):
    scene, params = small_scene(model), {**BUDGET, **extra}
    lib = agree_for_any_seed(client, talk, helpers, scene, planner, params)
    assert helpers.strip_times(helpers.reference(small_scene("reeds_shepp" if model == "dubins"
                                                             else "dubins"),
                                                 planner, params, 7)) != lib


@pytest.mark.parametrize("model", ["holonomic", "diff_drive"])
@pytest.mark.parametrize(("planner", "extra"), GRAPH_RUNS, ids=[n for n, _ in GRAPH_RUNS])
def test_graph_planners_agree_and_ignore_the_seed(client, talk, helpers, model, planner, extra):
    scene, params = small_scene(model), {**BUDGET, **extra}
    lib = agree_for_any_seed(client, talk, helpers, scene, planner, params)
    other = helpers.reference(scene, planner, {**params, "search": "dijkstra"}, 7)
    assert helpers.strip_times(other) != lib  # the search shows in the events


@pytest.mark.parametrize(("planner", "extra"), TRAILER_RUNS,
                         ids=["rrt", "rrt-connect", "est-two-trees", "est-one-tree",
                              "hybrid-astar"])
def test_trailer_runs_agree(client, talk, helpers, planner, extra):
    scene, params = trailer_scene(), {**BUDGET, **extra}
    lib = helpers.strip_times(helpers.reference(scene, planner, params, 7))
    assert lib[-1]["type"] == "finished" and lib[-1]["status"] == "solved", lib[-1]
    solution = next(e for e in lib if e["type"] == "solution")
    assert len(solution["end"]) == 4 and solution["goal_error"]["hitch"] <= 0.1
    r = client.post("/api/plan", json={"scenario": scene, "planner": planner, "params": params,
                                       "seed": 7, "include_tree": True})
    assert r.status_code == 200, r.text
    assert helpers.strip_times(r.json()["tree"]) == lib
    assert r.json()["solution"]["goal_error"] == solution["goal_error"]
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=scene, planner=planner, params=params, seed=7)
        assert helpers.strip_times(helpers.events_of(t.run_to_end())) == lib
    other = helpers.strip_times(helpers.reference(scene, planner, params, 8))
    assert (other == lib) == (planner == "hybrid-astar")  # only the lattice search ignores it
