"""Parsing of client messages on /ws/plan."""

from __future__ import annotations

import pytest

from pathviz.web.messages import BadMessage, PlanMessage, parse_message


def test_plan_defaults():
    m = parse_message('{"type": "plan", "scenario": {}}')
    assert isinstance(m, PlanMessage)
    assert (m.planner, m.params, m.seed, m.speed, m.paused) == ("rrt-connect", {}, 0, None, False)


@pytest.mark.parametrize("text, code, loc", [
    ("", 400, []),
    ('"plan"', 400, []),
    ('{"type": 3}', 400, ["type"]),
    ('{"type": "warp"}', 400, ["type"]),
    ('{"type": "step", "count": 1.5}', 422, ["count"]),
    ('{"type": "step", "count": true}', 422, ["count"]),
    ('{"type": "speed", "events_per_second": 0}', 422, ["events_per_second"]),
    ('{"type": "plan", "scenario": {}, "seed": 2.0}', 422, ["seed"]),
])
def test_bad_messages(text, code, loc):
    with pytest.raises(BadMessage) as exc:
        parse_message(text)
    assert (exc.value.code, exc.value.loc) == (code, loc)
