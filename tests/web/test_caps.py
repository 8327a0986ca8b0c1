"""GET /api/limits: the caps a form shows are the ones a run is held to."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from pathviz.planners import PLANNERS
from pathviz.scenario import ScenarioError
from pathviz.web.limits import capped_params
from pathviz.web.settings import Settings


def test_limits_are_the_settings(client):
    got = client.get("/api/limits").json()
    s = Settings()
    assert got["params"] == {"max_nodes": s.max_run_nodes, "max_iterations": s.max_run_iterations,
                             "time_limit": s.max_run_seconds}
    assert got["rest_params"]["time_limit"] == min(s.max_run_seconds, s.request_timeout_s)
    assert got["max_body_bytes"] == s.max_body_bytes
    assert "/api/limits" in client.get("/openapi.json").json()["paths"]


def test_limits_follow_a_server_configured_otherwise(make_app):
    with TestClient(make_app(max_run_nodes=777, max_run_seconds=3.5, request_timeout_s=2.0)) as c:
        got = c.get("/api/limits").json()
    assert got["params"]["max_nodes"] == 777 and got["params"]["time_limit"] == 3.5
    assert got["rest_params"]["time_limit"] == 2.0


@pytest.mark.parametrize("name", sorted(PLANNERS))
def test_each_published_cap_is_the_largest_value_a_run_may_ask_for(client, name):
    settings = Settings()
    caps = client.get("/api/limits").json()["params"]
    planner = PLANNERS[name]
    declared = {p.name for p in planner.params}
    assert set(caps) <= declared
    for param, cap in caps.items():
        assert capped_params(planner, {param: cap}, settings)[param] == cap
        above = cap + 1 if isinstance(cap, int) else cap * 1.001
        with pytest.raises(ScenarioError) as exc:
            capped_params(planner, {param: above}, settings)
        assert exc.value.errors[0]["loc"] == ["params", param]
