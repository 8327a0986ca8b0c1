"""A repeated run of an unchanged scene takes its collision set-up from the core's cache, whether
it comes by REST or by the applet's WebSocket, and plans exactly as the first run."""

from __future__ import annotations

from pathviz.run import warm_up
from pathviz.setup_cache import SETUP_CACHE

PARAMS = {"max_nodes": 300, "time_limit": 5.0}


def test_rest_then_websocket_reuse_one_setup(client, talk, maze_scene):
    warm_up(["holonomic"])
    SETUP_CACHE.clear()
    body = {"scenario": maze_scene, "planner": "rrt-connect", "params": PARAMS, "seed": 4}
    first = client.post("/api/plan", json=body)
    assert first.status_code == 200, first.text
    built = SETUP_CACHE.stats()
    assert built.entries >= 1

    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=maze_scene, planner="rrt-connect", params=PARAMS, seed=4)
        got = t.run_to_end()
    after_ws = SETUP_CACHE.stats()
    assert after_ws.misses == built.misses and after_ws.hits > built.hits
    result = next(m for m in got if m["type"] == "result")
    assert result["solution"] == first.json()["solution"]

    again = client.post("/api/plan", json=body)
    assert SETUP_CACHE.stats().misses == built.misses
    assert again.json()["solution"] == first.json()["solution"]
