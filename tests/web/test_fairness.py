"""Fairness under load: the compute gate's line takes turns between clients, and a client over
its cap of runs at once is refused with 429 and a Retry-After (REST) or ``retry_after_s`` (WS)."""

from __future__ import annotations

import threading
import time

import pytest

from pathviz.web.gate import ComputeGate
from pathviz.web.limits import RunLimiter, TooManyRuns

pytestmark = pytest.mark.timeout(60)


def _line_up(gate: ComputeGate, keys: list[str]) -> list[str]:
    """Queue one waiter per key (in this order) behind a held slot; the order they got it in."""
    assert gate.acquire(key="holder")
    order: list[str] = []
    threads = []
    for n, key in enumerate(keys):
        def wait(key: str = key) -> None:
            gate.acquire(key=key)
            order.append(key)
            gate.release()

        threads.append(threading.Thread(target=wait))
        threads[-1].start()
        deadline = time.monotonic() + 10
        while gate.waiting < n + 1:
            assert time.monotonic() < deadline
            time.sleep(0.001)
    gate.release()
    for t in threads:
        t.join(10)
    return order


def test_a_client_with_many_waiting_runs_gets_no_more_turns_than_one_with_one():
    order = _line_up(ComputeGate(1), ["a", "a", "a", "b", "c"])
    assert order == ["a", "b", "c", "a", "a"]


def test_without_keys_the_line_keeps_arrival_order():
    assert _line_up(ComputeGate(1), ["x"] * 4) == ["x"] * 4


def test_retry_after_is_the_median_time_recent_runs_held_their_slot():
    limiter = RunLimiter(max_runs=10, max_per_client=1)
    for held in (2.2, 7.1, 9.0):
        slot = limiter.acquire("a")
        slot.since -= held
        slot.release()
    limiter.acquire("a")
    with pytest.raises(TooManyRuns) as refused:
        limiter.acquire("a")
    assert refused.value.limit == "client" and refused.value.retry_after_s == 8
    limiter.acquire("b")  # another client is not held back by a's cap


def test_the_per_client_cap_gives_429_with_retry_after(make_app, talk, helpers):
    from fastapi.testclient import TestClient

    with TestClient(make_app(max_runs_per_client=1)) as c:
        held = c.app.state.limiter.acquire("testclient")  # type: ignore[attr-defined]
        r = c.post("/api/plan", json={"scenario": helpers.example("open_holonomic"),
                                      "planner": "rrt", "seed": 1})
        assert r.status_code == 429 and int(r.headers["retry-after"]) >= 1
        assert "from this client" in r.json()["detail"][0]["msg"]
        with c.websocket_connect("/ws/plan") as ws:
            t = talk(ws)
            t.send(type="plan", scenario=helpers.example("open_holonomic"), planner="rrt",
                   seed=1)
            error = t.until_type("error")[-1]
            assert error["code"] == 429 and error["retry_after_s"] >= 1
            held.release()
            t.send(type="plan", scenario=helpers.example("open_holonomic"), planner="rrt",
                   params=helpers.FAST, seed=1)
            assert any(m["type"] == "result" for m in t.run_to_end())
