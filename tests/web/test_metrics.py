"""GET /metrics: the Prometheus text format, parsed by prometheus_client's own parser, and
counts that follow what the server did."""

from __future__ import annotations

from typing import Any

import pytest
from fastapi.testclient import TestClient
from prometheus_client.parser import text_string_to_metric_families

pytestmark = pytest.mark.timeout(60)


def scrape(c: TestClient) -> dict[tuple[str, tuple[tuple[str, str], ...]], float]:
    r = c.get("/metrics")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/plain")
    return {(s.name, tuple(sorted(s.labels.items()))): s.value
            for family in text_string_to_metric_families(r.text) for s in family.samples}


def test_metrics_parse_and_count_runs_events_and_refusals(make_app, talk, helpers):
    with TestClient(make_app(max_runs_per_client=1)) as c:
        before = scrape(c)
        assert before[("pathviz_events_delivered_total", ())] == 0
        assert before[("pathviz_workers_idle", ())] == 0  # in-process: no worker processes
        with c.websocket_connect("/ws/plan") as ws:
            t = talk(ws)
            t.send(type="plan", scenario=helpers.example("maze_holonomic"), planner="rrt",
                   params=helpers.FAST, seed=3)
            events = helpers.events_of(t.run_to_end())
        held = c.app.state.limiter.acquire("testclient")  # type: ignore[attr-defined]
        assert c.post("/api/plan", json={"scenario": helpers.example("open_holonomic"),
                                         "planner": "rrt", "seed": 1}).status_code == 429
        got: dict[Any, float] = scrape(c)
        assert got[("pathviz_events_delivered_total", ())] == len(events) > 0
        assert got[("pathviz_run_duration_seconds_count", ())] == 1
        assert got[("pathviz_run_duration_seconds_bucket", (("le", "+Inf"),))] == 1
        assert got[("pathviz_rejected_requests_total", (("limit", "client"),))] == 1
        assert got[("pathviz_rejected_requests_total", (("limit", "server"),))] == 0
        assert got[("pathviz_runs_running", ())] == 1  # the held slot
        assert got[("pathviz_runs_queued", ())] == 0
        assert got[("pathviz_clients_running", ())] == 1
        held.release()
        assert scrape(c)[("pathviz_runs_running", ())] == 0
