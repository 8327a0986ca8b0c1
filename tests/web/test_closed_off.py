"""A walled-in goal over REST and WebSocket: refused at once as "no path exists", not after the
time limit (the flood fill of pathviz.reachability runs before every planner)."""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.timeout(60)

CLOSED = "no path exists: the goal's region is closed off from the start"


@pytest.mark.parametrize("planner", ["rrt", "prm"])
def test_rest_says_no_path_exists_at_once(client, walled_scene, planner):
    body = client.post("/api/plan", json={"scenario": walled_scene, "planner": planner,
                                          "params": {"time_limit": 10}}).json()
    assert body["status"] == "no_path" and body["reason"].startswith(CLOSED)
    assert body["stats"]["nodes"] == 0 and body["stats"]["elapsed_s"] < 5
    assert body["solution"] is None


def test_websocket_says_no_path_exists_at_once(client, walled_scene, talk):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=walled_scene, planner="rrt-connect",
               params={"time_limit": 10})
        got = t.run_to_end()
    events = [e for m in got if m["type"] == "events" for e in m["events"]]
    assert [e["type"] for e in events] == ["finished"]
    assert events[0]["status"] == "no_path" and events[0]["reason"].startswith(CLOSED)
    result = next(m for m in got if m["type"] == "result")
    assert result["status"] == "no_path" and result["reason"] == events[0]["reason"]


def test_with_the_fill_off_the_planner_tries_and_says_what_it_cannot_conclude(client,
                                                                              walled_scene):
    body = client.post("/api/plan", json={"scenario": walled_scene, "planner": "rrt", "params": {
        "flood_fill": False, "max_nodes": 200}}).json()
    assert body["status"] == "no_path" and body["stats"]["nodes"] == 200
    assert body["reason"].startswith("no path found: node budget of 200 reached")
    assert "has not shown that none exists" in body["reason"]
