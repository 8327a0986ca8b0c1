"""WebSocket /ws/plan: a run streamed, determinism, batching and every control message."""

from __future__ import annotations

import threading
import time

import pytest
from fastapi.testclient import TestClient

from pathviz.planners.base import RANGE

pytestmark = pytest.mark.timeout(60)

FAST = {"max_nodes": 300, "time_limit": 5.0}
LONG = {"max_nodes": 50_000, "time_limit": 30.0, "goal_bias": 0.0, "flood_fill": False}


def run_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if t.name.startswith("pathviz-run")]


def test_a_run_streams_started_events_result_done(client, open_scene, talk, helpers):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=open_scene, planner="rrt", params=FAST, seed=5)
        started = t.recv()
        assert started["type"] == "started" and started["run"] == 1
        assert started["planner"] == "rrt" and started["seed"] == 5
        assert started["params"]["max_nodes"] == 300 and started["params"]["range"] == RANGE.default
        assert t.recv() == {"type": "state", "run": 1, "state": "running", "delivered": 0}
        got = t.run_to_end()
    frames = [m for m in got if m["type"] == "events"]
    assert [f["seq"] for f in frames] == list(range(len(frames)))
    events = helpers.events_of(got)
    core = helpers.reference(open_scene, "rrt", FAST, 5)
    assert helpers.strip_times(events) == helpers.strip_times(core)
    assert [e["type"] for f in frames for e in f["events"]].count("finished") == 1
    assert frames[-1]["events"][-1]["type"] == "finished"  # the last frame ends the run
    assert [m["type"] for m in got[-2:]] == ["result", "state"]
    result = got[-2]
    assert result["status"] == "solved" == events[-1]["status"]
    assert result["stats"] == events[-1]["stats"]
    solution = next(e for e in events if e["type"] == "solution")
    assert result["solution"] == {k: v for k, v in solution.items() if k != "type"}
    assert got[-1] == {"type": "state", "run": 1, "state": "done", "delivered": len(events)}


def test_a_run_echoes_the_range_chosen_for_its_robot(client, talk):
    """RRT-Connect's range left open (null, as the applet sends it) is the one its car gets."""
    listed = {p["name"]: p for p in client.get("/api/planners").json()}
    rng = next(q for q in listed["rrt-connect"]["params"] if q["name"] == "range")
    assert rng["default"] is None and "two turning radii" in rng["description"]
    scene = client.get("/api/examples/maze_reeds_shepp").json()  # turning radius 3 m
    for asked, want in ((None, 6.0), (4.5, 4.5)):
        with client.websocket_connect("/ws/plan") as ws:
            t = talk(ws)
            t.send(type="plan", scenario=scene, planner="rrt-connect",
                   params={**FAST, "max_nodes": 50, "range": asked}, seed=1)
            started = t.recv()
            assert started["type"] == "started" and started["params"]["range"] == want
            t.run_to_end()


def test_same_seed_same_events_as_the_core(client, maze_scene, talk, helpers):
    runs = []
    for _ in range(2):
        with client.websocket_connect("/ws/plan") as ws:
            t = talk(ws)
            t.send(type="plan", scenario=maze_scene, planner="rrt-connect", params=FAST, seed=9)
            runs.append(helpers.strip_times(helpers.events_of(t.run_to_end())))
    assert runs[0] == runs[1] and len(runs[0]) > 50
    core = helpers.reference(maze_scene, "rrt-connect", FAST, 9)
    assert runs[0] == helpers.strip_times(core)


def test_frames_hold_at_most_the_configured_events(make_app, walled_scene, talk, helpers):
    with TestClient(make_app(max_events_per_frame=40)) as c:
        with c.websocket_connect("/ws/plan") as ws:
            t = talk(ws)
            t.send(type="plan", scenario=walled_scene, planner="rrt",
                   params={"max_nodes": 400, "goal_bias": 0.0, "flood_fill": False})
            got = t.run_to_end()
    frames = [m["events"] for m in got if m["type"] == "events"]
    assert max(map(len, frames)) <= 40 and min(map(len, frames)) >= 1
    core = helpers.reference(walled_scene, "rrt",
                             {"max_nodes": 400, "goal_bias": 0.0, "flood_fill": False}, 0)
    assert len(core) > 400  # many frames: nothing lost, added or reordered between them
    assert helpers.strip_times([e for f in frames for e in f]) == helpers.strip_times(core)


def test_start_paused_then_step_delivers_exactly_n(client, maze_scene, talk, helpers):
    core = helpers.reference(maze_scene, "rrt", FAST, 2)
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=maze_scene, planner="rrt", params=FAST, seed=2, paused=True)
        t.recv()
        assert t.recv()["state"] == "paused"
        time.sleep(0.2)
        t.quiet()  # nothing is sent while paused
        t.send(type="step", count=5)
        got = t.until_type("state")
        assert helpers.events_of(got) == core[:5]
        assert len([m for m in got if m["type"] == "events"]) == 1
        assert got[-1] == {"type": "state", "run": 1, "state": "paused", "delivered": 5}
        t.quiet()
        t.send(type="step")  # count defaults to 1
        got = t.until_type("state")
        assert helpers.events_of(got) == core[5:6]
        t.send(type="step", count=300)
        got = t.until_type("state")
        assert helpers.events_of(got) == core[6:306] and got[-1]["delivered"] == 306
        t.quiet()
        t.send(type="resume")
        rest = t.run_to_end()
        assert rest[0] == {"type": "state", "run": 1, "state": "running", "delivered": 306}
        assert helpers.strip_times(helpers.events_of(rest)) == helpers.strip_times(core[306:])


def test_step_past_the_end_finishes_the_run(client, open_scene, talk, helpers):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=open_scene, planner="rrt", params=FAST, seed=5, paused=True)
        t.until_type("state")
        t.send(type="step", count=1_000_000)
        got = t.run_to_end()
        assert got[-2]["type"] == "result" and helpers.events_of(got)[-1]["type"] == "finished"
        t.send(type="pause")  # controls on a finished run just report it
        done = {"type": "state", "run": 1, "state": "done", "delivered": got[-1]["delivered"]}
        assert t.recv() == done


def test_pause_stops_events_and_resume_continues(client, walled_scene, talk, helpers):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG, speed=400)
        t.until_type("state")
        t.until_type("events")
        t.send(type="pause")
        before = t.until_type("state")
        assert before[-1]["state"] == "paused"
        n = len(helpers.events_of(t.seen))
        assert before[-1]["delivered"] == n
        time.sleep(0.3)
        t.quiet()
        t.send(type="resume")
        assert t.recv()["state"] == "running"
        t.until(lambda m: m["type"] == "events")
        assert len(helpers.events_of(t.seen)) > n
        t.send(type="cancel")
        t.run_to_end()


def test_cancel_ends_the_run_as_stopped(client, walled_scene, talk, helpers):
    """Events not yet sent are dropped: the last frame holds only ``finished``, then the result."""
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG)
        t.until_type("events")
        t.send(type="cancel")
        got = t.run_to_end()
        frames = [i for i, m in enumerate(got) if m["type"] == "events"]
        last = got[frames[-1]]["events"]
        assert [e["type"] for e in last] == ["finished"] and last[0]["status"] == "stopped"
        assert [m["type"] for m in got[frames[-1] + 1:]] == ["result", "state"]
        assert got[-2]["status"] == "stopped" and got[-2]["stats"] == last[0]["stats"]
        assert got[-2]["solution"] is None
        t.quiet()
    assert helpers.wait_for(lambda: not run_threads(), 10.0)  # the worker ends


def test_a_new_plan_cancels_the_old_run(client, walled_scene, open_scene, talk, helpers):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG)
        t.until_type("events")
        t.send(type="plan", scenario=open_scene, planner="rrt-connect", params=FAST, seed=1)
        old = t.until_type("started")
        result = next(m for m in old if m["type"] == "result")
        assert result["run"] == 1 and result["status"] == "stopped"
        assert old[-1]["run"] == 2
        new = t.run_to_end()
        assert all(m.get("run") == 2 for m in new)
        assert new[-2]["status"] == "solved"
