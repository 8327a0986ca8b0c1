"""WebSocket /ws/plan: a PRM run's roadmap is kept, and ``query`` messages search it again."""

from __future__ import annotations

import time

import pytest
from fastapi.testclient import TestClient

from pathviz.query import query
from pathviz.run import collect, run_setup, setup
from pathviz.scenario import parse_scenario
from pathviz.web.catalog import example_json

pytestmark = pytest.mark.timeout(120)

PARAMS = {"samples": 150, "time_limit": 20.0}
NEW = {"start": [3.0, 36.0, 0.0], "goal": [36.0, 36.0, 0.0]}


@pytest.fixture
def maze():  # type: ignore[no-untyped-def]
    return example_json("maze_holonomic")


def events_of(messages, run):  # type: ignore[no-untyped-def]
    return [e for m in messages if m["type"] == "events" and m["run"] == run for e in m["events"]]


def built(t, scene, seed=4, params=PARAMS, planner="prm"):  # type: ignore[no-untyped-def]
    """Plan with PRM; the messages up to the ``roadmap`` message after the run."""
    t.send(type="plan", scenario=scene, planner=planner, params=params, seed=seed)
    return t.until_type("roadmap")


def strip(events):  # type: ignore[no-untyped-def]
    for e in events:
        if e["type"] == "finished":
            e["stats"].pop("elapsed_s")
    return events


@pytest.mark.parametrize("planner", ["prm", "prm-star"])
def test_a_query_searches_the_kept_roadmap_like_the_library_does(client, talk, maze, planner):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        got = built(t, maze, planner=planner)
        kept = got[-1]
        result = next(m for m in got if m["type"] == "result")
        assert kept["kept"] and kept["run"] == 1 and kept["nodes"] > 100 and kept["bytes"] > 0
        assert kept["built"]["collision_checks"] == result["stats"]["collision_checks"]
        assert (got[-2]["type"], got[-2]["state"]) == ("state", "done")  # after the run's end
        t.send(type="query", **NEW)
        started = t.recv()
        assert started["type"] == "started" and started["run"] == 2
        assert started["planner"] == planner and started["seed"] == 4
        assert started["query"]["built_by"] == 1 and started["query"]["goal"] == NEW["goal"]
        msgs = t.until_type("roadmap")
        assert msgs[-1]["kept"] and msgs[-1]["run"] == 2 and msgs[-1]["built_by"] == 1
        t.quiet()
    events = events_of(msgs, 2)
    res = next(m for m in msgs if m["type"] == "result")
    assert res["status"] == "solved"
    assert res["stats"]["collision_checks"] < result["stats"]["collision_checks"] / 5
    links = [e for e in events if e["type"] in ("edge", "rejected") and e["tree"] in (0, 1)]
    assert links and all((e["a"] == -1) if e["tree"] == 0 else (e["b"] == -1) for e in links)
    # the same as running PRM with this seed in the library and then querying
    s = setup(parse_scenario(maze), planner, PARAMS, 4)
    collect(run_setup(s))
    assert strip(events) == strip([e.to_dict() for e in query(s, NEW["start"], NEW["goal"])])


def test_queries_follow_one_another_on_the_same_roadmap(client, talk, maze):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        nodes = built(t, maze)[-1]["nodes"]
        for k, goal in enumerate([[36.0, 36.0, 0.0], [20.0, 3.0, 0.0], [36.0, 6.0, 1.0]]):
            t.send(type="query", start=NEW["start"], goal=goal)
            msgs = t.until_type("roadmap")
            assert msgs[0]["run"] == k + 2 and msgs[-1]["kept"]
            assert msgs[-1]["nodes"] >= nodes
            nodes = msgs[-1]["nodes"]


@pytest.mark.parametrize("msg, code, loc, words", [
    ({"start": [3, 36]}, 422, ["start"], "at least 3"),
    ({"goal": [3, 36, "0"]}, 422, ["goal", 2], "number"),
    ({"goal": [3, 36, 0, 0]}, 422, ["goal"], "3 numbers, not 4"),
    ({"speed": 0}, 422, ["speed"], "greater than 0"),
    ({"hurry": True}, 422, ["hurry"], "not permitted"),
    ({"goal": [-4, 36, 0]}, 422, ["goal"], "leaves the bounds"),
])
def test_bad_queries_name_the_field_and_the_roadmap_stays(client, talk, maze, msg, code, loc,
                                                          words):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        built(t, maze)
        t.send(**{"type": "query", **NEW, **msg})
        err = t.recv()
        assert (err["type"], err["code"], err["loc"]) == ("error", code, loc), err
        assert words in err["message"]
        t.send(type="query", **NEW)
        assert t.until_type("result")[-1]["status"] == "solved"


def test_a_query_without_a_roadmap_says_what_to_do(client, talk, open_scene):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="query", **NEW)
        err = t.recv()
        assert (err["type"], err["code"], err["loc"]) == ("error", 409, ["type"])
        assert "no roadmap" in err["message"] and "run PRM first" in err["message"]
        t.send(type="plan", scenario=open_scene, planner="rrt", params={"max_nodes": 300})
        t.run_to_end()
        t.send(type="query", **NEW)
        err = t.recv()
        assert err["code"] == 409 and "replaced it" in err["message"]
        t.quiet()  # an RRT run keeps no roadmap: nothing was sent after its "done"


def test_the_node_cap_refuses_to_keep_a_large_roadmap(make_app, talk, maze):
    with TestClient(make_app(roadmap_max_nodes=50)) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        kept = built(t, maze)[-1]
        assert not kept["kept"] and "more than the 50" in kept["reason"]
        t.send(type="query", **NEW)
        err = t.recv()
        assert err["code"] == 409 and "more than the 50" in err["message"]


def test_the_byte_cap_refuses_to_keep_a_large_roadmap(make_app, talk, maze):
    with TestClient(make_app(roadmap_max_bytes=10_000)) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        kept = built(t, maze)[-1]
        assert not kept["kept"] and "10000 the server keeps per connection" in kept["reason"]


def test_an_idle_roadmap_expires_and_the_client_is_told(make_app, talk, maze):
    with TestClient(make_app(roadmap_idle_s=0.5)) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        assert built(t, maze)[-1]["kept"]
        t0 = time.perf_counter()
        gone = t.recv()
        assert gone["type"] == "roadmap" and not gone["kept"]
        assert "not queried for 0.5 s" in gone["reason"] and time.perf_counter() - t0 < 5
        t.send(type="query", **NEW)
        assert t.recv()["code"] == 409


def test_the_server_budget_drops_the_least_recently_used_roadmap(make_app, talk, maze):
    app = make_app(roadmap_total_bytes=3_000_000)
    with TestClient(app) as c, c.websocket_connect("/ws/plan") as a, \
            c.websocket_connect("/ws/plan") as b:
        ta, tb = talk(a), talk(b)
        first = built(ta, maze, params={**PARAMS, "samples": 800, "max_nodes": 900})[-1]
        assert first["kept"] and 1_500_000 < first["bytes"] < 3_000_000, first["bytes"]
        assert built(tb, maze, params={**PARAMS, "samples": 800, "max_nodes": 900})[-1]["kept"]
        gone = ta.recv()
        assert gone["type"] == "roadmap" and not gone["kept"] and "newer one" in gone["reason"]
        assert app.state.roadmaps.used <= 3_000_000
    assert app.state.roadmaps.used == 0  # closed connections hold no roadmap


def test_a_roadmap_a_query_grows_past_the_cap_is_dropped(make_app, talk, walled_scene):
    """Built within the cap, grown past it by a query whose goal is walled in: dropped."""
    scene = {**walled_scene, "goal": [18, 18, 0]}  # the run's goal is outside the walls
    params = {"samples": 40, "time_limit": 20.0, "max_nodes": 2000, "flood_fill": False}
    s = setup(parse_scenario(scene), "prm", params, 1)
    assert collect(run_setup(s)).solved
    cap = len(s.planner.roadmap) + 5
    with TestClient(make_app(roadmap_max_nodes=cap)) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        assert built(t, scene, seed=1, params=params)[-1]["kept"]
        t.send(type="query", start=[2, 2, 0], goal=[15, 15, 0])
        msgs = t.until_type("roadmap")
        assert next(m for m in msgs if m["type"] == "result")["stats"]["nodes"] > 5
        assert not msgs[-1]["kept"] and f"more than the {cap}" in msgs[-1]["reason"]
        t.send(type="query", **NEW)
        assert t.recv()["code"] == 409


def test_refusals_and_reasons_come_in_the_sockets_language(make_app, talk, maze):
    with TestClient(make_app(roadmap_max_nodes=50)) as c, \
            c.websocket_connect("/ws/plan?lang=cs") as ws:
        t = talk(ws)
        t.send(type="query", **NEW)
        err = t.recv()
        assert err["code"] == 409 and err["message"] == (
            "žádná cestovní mapa k dotazu (na tomto spojení zatím PRM neběželo): "
            "nejdřív spusťte PRM")
        kept = built(t, maze)[-1]
        assert not kept["kept"] and kept["reason"].startswith("počet uzlů cestovní mapy (")
        t.send(type="query", start=[3, 36], goal=NEW["goal"])
        assert t.recv()["loc"] == ["start"]
