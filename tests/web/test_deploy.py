"""The two-machine rehearsal of docs/deployment.md: two ``pathviz serve`` processes on two ports
sharing one PostgreSQL database, nginx on a third port in front of them (WebSockets upgraded).

A scene saved through either process (or the proxy) loads through the other; both processes
answer through the proxy; a run streams through the proxy with the events a direct connection
gets for the same seed; the proxy keeps the Host, so a page from another site still cannot
open a socket; a client cannot pass for others through X-Forwarded-For; the load
(``/metrics``) is scraped at each process, not through the proxy.
"""

from __future__ import annotations

import json
from contextlib import ExitStack
from typing import Any

import httpx
import pytest
from websockets.exceptions import ConnectionClosed, InvalidStatus
from websockets.sync.client import connect

from deploy import deployed
from pathviz.web.catalog import example_json

pytestmark = pytest.mark.timeout(300)  # a loaded machine takes a minute or more to start them
PARAMS = {"max_nodes": 300, "time_limit": 5.0}
SOCKETS = 2  # WebSockets per client address and process


@pytest.fixture(scope="module")
def deployment(postgres, tmp_path_factory):
    env = {"PATHVIZ_MAX_SOCKETS_PER_CLIENT": str(SOCKETS)}
    with deployed(postgres.url("deploy"), tmp_path_factory.mktemp("deployment"), env) as addresses:
        yield addresses


def _save(host: str, seed: int) -> str:
    body = {"scenario": example_json("open_holonomic"), "planner": "rrt", "params": PARAMS,
            "seed": seed}
    r = httpx.post(f"http://{host}/api/scenarios", json=body, timeout=10)
    assert r.status_code == 201, r.text
    return str(r.json()["id"])


def _seed(host: str, sid: str) -> int:
    r = httpx.get(f"http://{host}/api/scenarios/{sid}", timeout=10)
    assert r.status_code == 200, r.text
    return int(r.json()["seed"])


def test_a_scene_saved_through_one_process_loads_through_the_other(deployment):
    a, b, proxy = deployment["a"], deployment["b"], deployment["proxy"]
    assert _seed(b, _save(a, 11)) == 11 and _seed(a, _save(b, 12)) == 12
    sid = _save(proxy, 13)
    assert _seed(a, sid) == _seed(b, sid) == 13
    assert httpx.get(f"http://{proxy}/s/{sid}", timeout=10).status_code == 200
    for _ in range(4):  # the proxy spreads requests over both processes
        assert _seed(proxy, sid) == 13
    served = [proc.log.read_text().count(f"/api/scenarios/{sid}") for proc in deployment["procs"]]
    assert min(served) >= 2, served  # 1 direct load each, at least 1 through the proxy


def _run(host: str, origin: str | None = None) -> list[dict[str, Any]]:
    """A seeded RRT run over ``/ws/plan`` at ``host``: every message up to ``done``."""
    got: list[dict[str, Any]] = []
    with connect(f"ws://{host}/ws/plan", origin=origin, open_timeout=10) as ws:  # type: ignore[arg-type]
        ws.send(json.dumps({"type": "plan", "scenario": example_json("open_holonomic"),
                            "planner": "rrt", "params": PARAMS, "seed": 3}))
        while not got or (got[-1]["type"], got[-1].get("state")) != ("state", "done"):
            got.append(json.loads(ws.recv(timeout=20)))
    return got


def _events(messages: list[dict[str, Any]]) -> list[dict[str, Any]]:
    out = []
    for m in messages:
        for e in m.get("events", []) if m["type"] == "events" else []:
            out.append({k: v for k, v in e.items() if k not in ("stats", "elapsed_s")})
    return out


def test_a_websocket_run_streams_through_the_proxy(deployment):
    proxy = deployment["proxy"]
    through = _run(proxy, origin=f"http://{proxy}")
    result = next(m for m in through if m["type"] == "result")
    assert result["status"] == "solved" and result["solution"]["poses"]
    assert _events(through) == _events(_run(deployment["b"]))  # frames arrive whole, in order


def test_the_proxy_keeps_the_origin_check(deployment):
    with pytest.raises(InvalidStatus) as refused:
        _run(deployment["proxy"], origin="http://elsewhere.example")
    assert refused.value.response.status_code == 403


def test_metrics_are_scraped_at_each_process_not_through_the_proxy(deployment):
    assert httpx.get(f"http://{deployment['proxy']}/metrics", timeout=10).status_code == 404
    for host in (deployment["a"], deployment["b"]):
        r = httpx.get(f"http://{host}/metrics", timeout=10)
        assert r.status_code == 200 and "# TYPE" in r.text


def test_a_client_cannot_lift_its_socket_cap_by_naming_another_address(deployment):
    """nginx sets X-Forwarded-For to the client's address: a header of the client's own naming
    addresses does not make it many clients. Five sockets from here spread over the two
    processes; the one that gets a third closes it (1013) as it would without the header."""
    proxy, refused = deployment["proxy"], 0
    with ExitStack() as held:
        sockets = [held.enter_context(connect(
            f"ws://{proxy}/ws/plan", open_timeout=10,
            additional_headers={"X-Forwarded-For": f"203.0.113.{k}"}))
            for k in range(2 * SOCKETS + 1)]
        for ws in sockets:
            try:
                ws.send(json.dumps({"type": "ping"}))
                assert json.loads(ws.recv(timeout=10)) == {"type": "pong"}
            except ConnectionClosed as closed:
                assert closed.rcvd is not None and closed.rcvd.code == 1013
                refused += 1
    assert refused == 1
