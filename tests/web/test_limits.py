"""Run admission and budget caps."""

from __future__ import annotations

import pytest

from pathviz.planners import PLANNERS
from pathviz.scenario import ScenarioError
from pathviz.web.limits import RunLimiter, TooManyRuns, capped_params
from pathviz.web.settings import Settings


def test_limiter_counts_per_server_and_per_client():
    lim = RunLimiter(max_runs=3, max_per_client=2)
    a1, a2 = lim.acquire("a"), lim.acquire("a")
    with pytest.raises(TooManyRuns, match="this client"):
        lim.acquire("a")
    b1 = lim.acquire("b")
    with pytest.raises(TooManyRuns, match="this server"):
        lim.acquire("c")
    a1.release()
    a1.release()  # twice is harmless
    assert lim.active == 2
    lim.acquire("c")
    for s in (a2, b1):
        s.release()
    assert lim.active == 1


def test_caps_lower_defaults_and_refuse_larger_requests():
    rrt = PLANNERS["rrt"]
    s = Settings(max_run_nodes=500, max_run_seconds=2.0)
    got = capped_params(rrt, {"range": 1.0}, s)
    assert got["max_nodes"] == 500 and got["time_limit"] == 2.0 and got["range"] == 1.0
    assert capped_params(rrt, {"max_nodes": 100}, s)["max_nodes"] == 100
    with pytest.raises(ScenarioError) as exc:
        capped_params(rrt, {"max_nodes": 501}, s)
    assert exc.value.errors[0]["loc"] == ["params", "max_nodes"]
    assert capped_params(rrt, {}, s, max_seconds=0.5)["time_limit"] == 0.5
    roomy = Settings()
    assert capped_params(rrt, {}, roomy)["max_nodes"] == 20_000  # the planner's own default
