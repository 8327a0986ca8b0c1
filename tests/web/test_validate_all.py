"""POST /api/validate reports every problem of a scene at once, not one per fix."""

from __future__ import annotations

from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathviz.web.planning import validate

BOW_TIE = [[10, 5], [16, 11], [16, 5], [10, 11]]
BLOCK = [[2, 2], [5, 2], [5, 5], [2, 5]]
DISC = [[0.5, 0], [0, 0.5], [-0.5, 0], [0, -0.5]]


def scene(obstacles: list[Any], start: list[float]) -> dict[str, Any]:
    return {"bounds": [0, 0, 30, 20], "obstacles": obstacles,
            "robot": {"model": "holonomic", "footprint": DISC},
            "start": start, "goal": [27, 17, 0]}


def test_a_bow_tie_and_a_start_outside_the_bounds_are_reported_together(client):
    body = client.post("/api/validate", json=scene([BOW_TIE], [-5, 3, 0])).json()
    assert body["valid"] is False
    assert [e["loc"] for e in body["errors"]] == [["obstacles", 0], ["start"]]
    assert "self-intersecting" in body["errors"][0]["msg"]
    assert "outside the bounds" in body["errors"][1]["msg"]


def test_a_start_in_collision_names_the_obstacle_as_the_file_numbers_it(client):
    body = client.post("/api/validate", json=scene([BOW_TIE, BLOCK], [3, 3, 0])).json()
    assert body["start_free"] is False and body["goal_free"] is True
    assert body["errors"][0]["loc"] == ["obstacles", 0]
    assert body["errors"][1]["loc"] == ["start"]
    assert body["errors"][1]["msg"] == "the robot's footprint at the start collides with obstacle 1"


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.booleans(), min_size=1, max_size=4), st.integers(0, 4))
def test_bad_obstacles_never_hide_what_the_good_ones_do(bad_at, k):
    """Among good obstacles, bow ties are each reported and change nothing else."""
    start = [3.0 + 6 * k, 3.0, 0.0]  # inside the k-th block, if there is one
    good = [[[x + 6 * i, y] for x, y in BLOCK] for i in range(len(bad_at))]
    mixed = [BOW_TIE if bad else g for bad, g in zip(bad_at, good, strict=True)]
    clean = [g for bad, g in zip(bad_at, good, strict=True) if not bad]
    got, want = validate(scene(mixed, start)), validate(scene(clean, start))
    bad_locs = [["obstacles", i] for i, bad in enumerate(bad_at) if bad]
    assert [e["loc"] for e in got["errors"]][:len(bad_locs)] == bad_locs
    assert got["start_free"] == want["start_free"] and got["goal_free"] == want["goal_free"]
    if k < len(bad_at) and not bad_at[k]:
        assert got["start_reason"] == f"collides with obstacle {k}"
    if want["start_reason"] and "obstacle" in want["start_reason"]:
        kept = [i for i, bad in enumerate(bad_at) if not bad]
        hit = int(want["start_reason"].rsplit(" ", 1)[1])
        assert got["start_reason"] == f"collides with obstacle {kept[hit]}"
