"""Playback of a streamed run, checked against the protocol (docs/protocol.md) by counts and order.

Planners are put into the registry for these tests: one that waits until the test lets it go
(so that control messages are known to arrive before any event exists), one that fails, one that
ignores its time budget. Pacing runs on a clock the test moves by hand, so no test here depends
on how fast the machine is.
"""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Iterator
from typing import Any

import pytest
from fastapi.testclient import TestClient

from pathviz.events import SampleDrawn
from pathviz.planners import PLANNERS
from pathviz.planners import base as planner_base
from pathviz.planners.rrt import RRT
from pathviz.run import plan
from pathviz.scenario import parse_scenario
from pathviz.web import playback
from pathviz.web.playback import StreamRun

pytestmark = pytest.mark.timeout(60)

FAST = {"max_nodes": 300, "time_limit": 30.0}
LONG = {"max_nodes": 50_000, "time_limit": 30.0, "goal_bias": 0.0, "flood_fill": False}


@pytest.fixture
def held(monkeypatch) -> Iterator[threading.Event]:
    """Planner ``held-rrt``: RRT that computes nothing until the returned event is set."""
    go = threading.Event()

    class Held(RRT):
        name = "held-rrt"

        def solve(self, space, problem, term):  # type: ignore[no-untyped-def]
            go.wait(30)
            return (yield from super().solve(space, problem, term))

    monkeypatch.setitem(PLANNERS, Held.name, Held)
    yield go
    go.set()


def paused_run(t: Any, scene: dict[str, Any], **extra: Any) -> None:
    t.send(type="plan", scenario=scene, planner="held-rrt", params=FAST, seed=2, paused=True,
           **extra)
    assert t.recv()["type"] == "started"
    assert t.recv() == {"type": "state", "run": 1, "state": "paused", "delivered": 0}


def states(messages: list[dict[str, Any]]) -> list[tuple[str, int]]:
    return [(m["state"], m["delivered"]) for m in messages if m["type"] == "state"]


# -- steps ---------------------------------------------------------------------------------------
def test_steps_add_up(client, maze_scene, talk, helpers, held):
    want = helpers.reference(maze_scene, "rrt", FAST, 2)
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        paused_run(t, maze_scene)
        t.send(type="step", count=5)
        t.send(type="step", count=5)
        t.quiet()  # both steps are in before the planner has made a single event
        held.set()
        got = t.until_type("state")
        assert helpers.events_of(got) == want[:10]
        assert states(got) == [("paused", 10)]
        t.quiet()


def test_pause_drops_the_rest_of_a_step(client, maze_scene, talk, helpers, held):
    want = helpers.reference(maze_scene, "rrt", FAST, 2)
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        paused_run(t, maze_scene)
        t.send(type="step", count=50)
        t.send(type="pause")
        assert t.recv() == {"type": "state", "run": 1, "state": "paused", "delivered": 0}
        held.set()
        t.send(type="step", count=3)  # the 50 are forgotten: only these 3 come
        got = t.recv()
        assert (got["type"], got["events"]) == ("events", want[:3])
        assert t.recv() == {"type": "state", "run": 1, "state": "paused", "delivered": 3}
        t.quiet()


def test_resume_drops_the_rest_of_a_step(client, maze_scene, talk, helpers, held):
    want = helpers.strip_times(helpers.reference(maze_scene, "rrt", FAST, 2))
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        paused_run(t, maze_scene)
        t.send(type="step", count=5)
        t.send(type="resume")
        assert t.recv() == {"type": "state", "run": 1, "state": "running", "delivered": 0}
        held.set()
        got = t.until_type("state")  # the next state is the end, not a pause after 5 events
        assert states(got) == [("done", len(want))]
        assert helpers.strip_times(helpers.events_of(got)) == want


def test_a_step_larger_than_a_frame_is_split_into_full_frames(make_app, maze_scene, talk,
                                                               helpers, held):
    want = helpers.reference(maze_scene, "rrt", FAST, 2)
    with TestClient(make_app(max_events_per_frame=40)) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        paused_run(t, maze_scene)
        t.send(type="step", count=100)
        held.set()
        got = t.until_type("state")
        assert [len(m["events"]) for m in got if m["type"] == "events"] == [40, 40, 20]
        assert [m["seq"] for m in got if m["type"] == "events"] == [0, 1, 2]
        assert helpers.events_of(got) == want[:100] and states(got) == [("paused", 100)]
        t.quiet()


# -- failure -------------------------------------------------------------------------------------
@pytest.mark.parametrize("after", [0, 25])
def test_a_failing_planner_gives_a_500_error_with_its_run(make_app, open_scene, talk, helpers,
                                                          monkeypatch, after):
    class Broken(RRT):
        name = "broken"

        def solve(self, space, problem, term):  # type: ignore[no-untyped-def]
            for i in range(after):
                yield SampleDrawn(i, space.sample())
            raise ZeroDivisionError("the planner divided by zero")

    monkeypatch.setitem(PLANNERS, Broken.name, Broken)
    app = make_app()
    with TestClient(app) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=open_scene, planner="rrt", params=FAST, seed=1)
        t.run_to_end()
        t.send(type="plan", scenario=open_scene, planner="broken", params=FAST)
        got = t.until_type("state", run=2, state="done")
        errors = [m for m in got if m["type"] == "error"]
        assert len(errors) == 1 and (errors[0]["code"], errors[0]["run"]) == (500, 2)
        assert len(helpers.events_of(got, run=2)) <= after
        assert not [m for m in got if m["type"] == "result"]
        assert helpers.wait_for(lambda: app.state.limiter.active == 0, 10.0)
        t.send(type="plan", scenario=open_scene, params=FAST)  # the socket still serves
        assert t.until_type("result")[-1]["status"] == "solved"

    with TestClient(app, raise_server_exceptions=False) as c:
        r = c.post("/api/plan", json={"scenario": open_scene, "planner": "broken"})
        assert r.status_code == 500
        assert helpers.wait_for(lambda: app.state.limiter.active == 0, 10.0)


def test_429_says_when_to_retry(make_app, open_scene):
    app = make_app(max_runs=1)
    with TestClient(app) as c:
        slot = app.state.limiter.acquire("someone else")
        r = c.post("/api/plan", json={"scenario": open_scene, "params": {"max_nodes": 300}})
        assert r.status_code == 429
        assert int(r.headers["Retry-After"]) >= 1
        slot.release()


# -- the run's stop ------------------------------------------------------------------------------
@pytest.fixture
def slow_shortcut(monkeypatch) -> dict[str, Any]:
    """Shortcutting that reports reaching it, then waits for its stop to turn true."""
    seen: dict[str, Any] = {"before": None, "after": None, "inside": threading.Event()}

    def shortcut(space, paths, max_tries=300, stop=lambda: False):  # type: ignore[no-untyped-def]
        seen["before"] = stop()
        seen["inside"].set()
        for _ in range(1000):
            if stop():
                break
            threading.Event().wait(0.01)
        seen["after"] = stop()
        return paths

    monkeypatch.setattr(planner_base, "shortcut", shortcut)
    return seen


def test_a_cancel_reaches_shortcutting(client, open_scene, talk, slow_shortcut):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=open_scene, planner="rrt-connect", params=FAST, seed=1)
        assert slow_shortcut["inside"].wait(30)
        t.send(type="cancel")
        got = t.run_to_end()
    assert (slow_shortcut["before"], slow_shortcut["after"]) == (False, True)
    assert got[-2]["type"] == "result" and got[-2]["solution"] is not None  # the raw path


def test_the_time_limit_reaches_shortcutting(open_scene, slow_shortcut):
    from pathviz.problem import Termination

    term = Termination()

    def late() -> None:  # the budget runs out while shortcutting
        assert slow_shortcut["inside"].wait(30)
        term.time_limit_s = 0.0

    threading.Thread(target=late, daemon=True).start()
    events = list(plan(parse_scenario(open_scene), "rrt-connect", {"time_limit": 60.0}, 1, term))
    assert (slow_shortcut["before"], slow_shortcut["after"]) == (False, True)
    assert events[-1].status.value == "solved"


def test_an_overdue_rest_run_is_cancelled_and_its_thread_freed(make_app, open_scene, helpers,
                                                                monkeypatch):
    """A planner that never looks at the clock: the server's deadline must cancel it."""
    terms: list[Any] = []

    class Deaf(RRT):
        name = "deaf"

        def solve(self, space, problem, term):  # type: ignore[no-untyped-def]
            terms.append(term)
            for i in range(1_000_000):
                if term.cancel.wait(0.001):
                    return None
                yield SampleDrawn(i, problem.start)
            return None

    monkeypatch.setitem(PLANNERS, Deaf.name, Deaf)
    app = make_app(request_timeout_s=0.2, max_run_seconds=0.2, cancel_grace_s=5.0)
    try:
        with TestClient(app) as c:
            r = c.post("/api/plan", json={"scenario": open_scene, "planner": "deaf"})
            assert r.status_code == 200, r.text
            body = r.json()
            assert body["status"] == "stopped" and body["solution"] is None
            assert terms and terms[0].cancel.is_set()
            assert helpers.wait_for(lambda: app.state.limiter.active == 0, 10.0)
            assert helpers.wait_for(lambda: not [
                th for th in threading.enumerate() if th.name == "pathviz-plan"], 10.0)
    finally:
        for term in terms:
            term.cancel.set()  # never leave a thread behind, even when the test fails


# -- pacing on a hand-moved clock ----------------------------------------------------------------
class Clock:
    """Stands in for ``time`` in the playback module; only the test moves it."""

    def __init__(self) -> None:
        self.now = 1000.0

    def perf_counter(self) -> float:
        return self.now


@pytest.fixture
def clock(monkeypatch) -> Iterator[tuple[Clock, list[StreamRun]]]:
    """Playback on a stopped clock: frames and the token bucket wait until it is moved."""
    clk, runs = Clock(), []
    start = StreamRun.start

    async def nap(self: StreamRun, delay: float) -> bool:
        until = clk.now + delay
        while clk.now < until and not self.changed.is_set():
            await asyncio.sleep(0.002)
        return self.changed.is_set()

    def record(self: StreamRun) -> None:
        runs.append(self)
        start(self)

    monkeypatch.setattr(playback, "time", clk)
    monkeypatch.setattr(StreamRun, "_nap", nap)
    monkeypatch.setattr(StreamRun, "start", record)
    yield clk, runs


def ready_to_run(t: Any, runs: list[StreamRun], helpers: Any) -> None:
    """Wait until the paused run's worker has filled its queue, then resume."""
    assert helpers.wait_for(lambda: runs and runs[-1].pump.queue.full(), 30.0)
    t.send(type="resume")
    assert t.recv()["state"] == "running"


def frame(t: Any) -> int:
    """The size of the next ``events`` frame (and nothing else came first)."""
    m = t.recv()
    assert m["type"] == "events", m
    return len(m["events"])


def test_frames_are_spaced_by_the_frame_interval(make_app, walled_scene, talk, helpers, clock):
    clk, runs = clock
    app = make_app(frame_interval_s=0.25, max_events_per_frame=10, compute_slice_s=5.0)
    with TestClient(app) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG, paused=True)
        t.until_type("state")
        ready_to_run(t, runs, helpers)
        assert frame(t) == 10
        for _ in range(3):
            t.quiet()  # the clock stands still: no frame
            clk.now += 0.125
            t.quiet()  # half an interval: still none
            clk.now += 0.125
            assert frame(t) == 10  # one full frame per interval
        t.send(type="cancel")
        t.run_to_end()


def test_speed_spreads_events_and_null_is_full_speed(make_app, walled_scene, talk, helpers,
                                                     clock):
    clk, runs = clock
    app = make_app(max_events_per_frame=50, compute_slice_s=5.0)
    with TestClient(app) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=walled_scene, planner="rrt", params=LONG, paused=True,
               speed=100)
        t.until_type("state")
        ready_to_run(t, runs, helpers)
        sizes = [frame(t)]  # the bucket starts with one token
        for _ in range(4):
            t.quiet()
            clk.now += 0.0625  # 6.25 events' worth at 100 per second
            sizes.append(frame(t))
        assert sizes == [1, 6, 6, 6, 7]  # 1 + 25 events in a quarter of a second
        t.send(type="speed", events_per_second=None)
        assert t.recv()["type"] == "state"
        clk.now += 0.0625
        assert frame(t) == 50  # no bucket: a full frame each frame interval
        t.send(type="cancel")
        t.run_to_end()
