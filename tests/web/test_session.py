"""WebSocket /ws/plan, the session: bad messages, bad plans, size and run limits, disconnects."""

from __future__ import annotations

import threading
import time

import pytest
from fastapi.testclient import TestClient

pytestmark = pytest.mark.timeout(60)

FAST = {"max_nodes": 300, "time_limit": 5.0}
LONG = {"max_nodes": 50_000, "time_limit": 30.0, "goal_bias": 0.0, "flood_fill": False}


def run_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if t.name.startswith("pathviz-run")]


@pytest.mark.parametrize("raw, code, loc", [
    ("{not json", 400, []),
    ("[1, 2]", 400, []),
    ('{"kind": "plan"}', 400, ["type"]),
    ('{"type": "teleport"}', 400, ["type"]),
    ('{"type": "step", "count": 0}', 422, ["count"]),
    ('{"type": "step", "count": "2"}', 422, ["count"]),
    ('{"type": "speed", "events_per_second": -5}', 422, ["events_per_second"]),
    ('{"type": "pause", "now": true}', 422, ["now"]),
    ('{"type": "plan"}', 422, ["scenario"]),
    ('{"type": "pause"}', 400, ["type"]),
])
def test_bad_messages_get_errors_and_the_socket_stays_usable(client, talk, raw, code, loc):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        ws.send_text(raw)
        err = t.recv()
        assert err["type"] == "error" and err["code"] == code and err["loc"] == loc
        assert err["message"]
        t.quiet()


@pytest.mark.parametrize("change, code, loc", [
    ({"planner": "teleport"}, 422, ["planner"]),
    ({"params": {"bogus": 1}}, 422, ["params", "bogus"]),
    ({"params": {"max_nodes": 10**6}}, 422, ["params", "max_nodes"]),
    ({"seed": -3}, 422, ["seed"]),
    ({"speed": 0}, 422, ["speed"]),
    ({"paused": "yes"}, 422, ["paused"]),
])
def test_bad_plans_name_the_field(client, open_scene, talk, change, code, loc):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(**{"type": "plan", "scenario": open_scene, **change})
        err = t.recv()
        assert (err["type"], err["code"], err["loc"]) == ("error", code, loc), err
        t.send(type="plan", scenario=open_scene, params=FAST)
        assert t.recv()["type"] == "started"
        t.run_to_end()


@pytest.mark.parametrize("edit, code, loc", [
    (lambda s: s.update(bounds=[5, 5, 1, 1]), 422, ["scenario", "bounds"]),
    (lambda s: s["robot"].pop("footprint"), 422, ["scenario", "robot", "footprint"]),
    (lambda s: s.update(start=[22, 5, 0]), 422, ["scenario", "start"]),
    (lambda s: s.update(obstacles=[[[1, 1], [1.5, 1], [1, 1.5]]] * 501), 413,
     ["scenario", "obstacles"]),
])
def test_bad_scenarios_name_the_field(client, open_scene, talk, edit, code, loc):
    edit(open_scene)
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=open_scene, params=FAST)
        err = t.recv()
        assert err["type"] == "error" and err["code"] == code and err["loc"][: len(loc)] == loc
        assert err["errors"] and err["errors"][0]["loc"] == err["loc"]
        t.quiet()


def test_oversized_messages_are_413(make_app, open_scene, talk):
    with TestClient(make_app(max_body_bytes=2000)) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario={**open_scene, "description": "x" * 3000})
        err = t.recv()
        assert err["type"] == "error" and err["code"] == 413
        t.quiet()


def test_too_many_runs_get_429(make_app, walled_scene, talk, helpers):
    app = make_app(max_runs_per_client=1)
    with TestClient(app) as c:
        with c.websocket_connect("/ws/plan") as a, c.websocket_connect("/ws/plan") as b:
            ta, tb = talk(a), talk(b)
            ta.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG)
            ta.until_type("events")
            tb.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG)
            err = tb.recv()
            assert err["type"] == "error" and err["code"] == 429 and "at most 1" in err["message"]
            ta.send(type="cancel")
            ta.run_to_end()
            assert helpers.wait_for(lambda: app.state.limiter.active == 0, 10.0)
            tb.send(type="plan", scenario=walled_scene, planner="rrt", params=FAST)
            assert tb.recv()["type"] == "started"
            tb.run_to_end()


def test_server_wide_run_limit(make_app, walled_scene, talk):
    app = make_app(max_runs=2, max_runs_per_client=10)
    with TestClient(app) as c:
        socks = [c.websocket_connect("/ws/plan") for _ in range(3)]
        talks = [talk(s.__enter__()) for s in socks]
        for t in talks[:2]:
            t.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG)
            t.until_type("events")
        talks[2].send(type="plan", scenario=walled_scene, planner="rrt", params=LONG)
        err = talks[2].recv()
        assert err["code"] == 429 and "server" in err["message"]
        for t in talks[:2]:
            t.send(type="cancel")
            t.run_to_end()
        for s in socks:
            s.__exit__(None, None, None)


def test_disconnect_stops_the_planner_thread(make_app, walled_scene, talk, helpers):
    app = make_app()
    with TestClient(app) as c:
        with c.websocket_connect("/ws/plan") as ws:
            t = talk(ws)
            t.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG, speed=50)
            t.until_type("events")
            assert len(run_threads()) == 1 and app.state.limiter.active == 1
        # the worker ends and frees its slot (how soon: benchmarks/bench_pacing.py)
        assert helpers.wait_for(lambda: not run_threads(), 10.0), run_threads()
        assert helpers.wait_for(lambda: app.state.limiter.active == 0, 10.0)


def test_disconnect_while_paused_with_a_full_queue(make_app, walled_scene, talk, helpers):
    app = make_app()
    with TestClient(app) as c:
        with c.websocket_connect("/ws/plan") as ws:
            t = talk(ws)
            t.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG, paused=True)
            t.until_type("state")
            time.sleep(0.3)  # the worker fills the bounded queue and blocks
        assert helpers.wait_for(lambda: not run_threads(), 10.0), run_threads()
        assert app.state.limiter.active == 0


def test_a_slow_reader_holds_the_planner_back(make_app, walled_scene, talk):
    """Backpressure: while the client reads nothing, the planner stops at the bounded queue."""
    app = make_app(chunk_events=16, queue_chunks=2, max_events_per_frame=16)
    with TestClient(app) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG, paused=True)
        t.until_type("state")
        time.sleep(0.5)
        t.send(type="cancel")
        got = t.run_to_end()
        stats = got[-2]["stats"]
        # queued chunks, one in the worker's hands, plus at most a chunk of events in flight
        assert stats["nodes"] < 100, stats


def test_ping_pong_and_control_without_a_run(client, talk):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="ping")
        assert t.recv() == {"type": "pong"}
        for kind in ("pause", "resume", "cancel", "step"):
            t.send(type=kind)
            err = t.recv()
            assert err["type"] == "error" and err["code"] == 400 and "no run" in err["message"]
