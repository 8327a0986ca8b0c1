"""Planners for the car with a trailer: solved paths pass the independent check (hitch angle
integrated apart from pathviz, limit, both bodies free), every reported motion is one the robot
drives, and the planners that need exact steering refuse it with the reason."""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np
import pytest

from pathcheck import path_problems
from pathcheck_trailer import trailer_event_problems
from pathviz.events import Event, SolutionFound, Status
from pathviz.run import run_setup, setup
from pathviz.scenario import ScenarioError, load_example, parse_scenario
from pathviz.web.i18n.reasons import localize

BAY = load_example("trailer_loading_bay")
ROBOT = json.loads(BAY.model_dump_json())["robot"]


def yard(obstacles: list[Any], start: list[float], goal: list[float]) -> Any:
    return parse_scenario({"name": "yard", "bounds": [0, 0, 30, 18], "obstacles": obstacles,
                           "robot": ROBOT, "start": start, "goal": goal})


OPEN = yard([], [5, 9, 0, 0], [22, 12, 0.3, 0])
BLOCK = yard([[[12, 0], [17, 0], [17, 9], [12, 9]]], [4, 9, 1.5708, 0], [25, 9, -1.5708, 0])
CASES = [("rrt", BAY, 1), ("est", BLOCK, 0), ("rrt-connect", OPEN, 0), ("hybrid-astar", OPEN, 0)]


_RUNS: dict[tuple[str, str, int], list[Event]] = {}


def run(scenario: Any, planner: str, seed: int) -> list[Event]:
    """The run's events (each case planned once per session: budgets are node counts)."""
    key = (planner, scenario.model_dump_json(), seed)
    if key not in _RUNS:
        s = setup(scenario, planner, {"max_nodes": 4000, "time_limit": 60}, seed)
        _RUNS[key] = list(run_setup(s))
    return _RUNS[key]


@pytest.mark.parametrize(("planner", "scenario", "seed"), CASES,
                         ids=["rrt-bay", "est-block", "rrt-connect-open", "hybrid-astar-open"])
def test_trailer_paths_pass_the_independent_check(planner: str, scenario: Any, seed: int) -> None:
    events = run(scenario, planner, seed)
    finished, sol = events[-1], events[-2]
    assert finished.status is Status.SOLVED, finished.reason
    assert isinstance(sol, SolutionFound)
    d = sol.to_dict()
    assert path_problems(scenario, d, 0.1) == []
    assert trailer_event_problems(scenario, events) == []
    err = d["goal_error"]
    assert d["end"] == d["poses"][-1] and err["position"] <= 0.5 and err["hitch"] <= 0.1
    assert err["heading"] <= 0.1 and len(d["segments"][0]["start"]) == 4


def test_the_check_finds_a_wrong_hitch_angle_a_trailer_collision_and_a_missed_goal() -> None:
    events = run(BAY, "rrt", 1)
    d = events[-2].to_dict()
    bent = json.loads(json.dumps(d))
    bent["poses"][len(bent["poses"]) // 2][3] += 0.05
    assert any("hitch angle off" in m for m in path_problems(BAY, bent, 0.1))
    # an obstacle under the trailer (not the car) at a checked pose in the open road
    poses = np.array(d["poses"])
    spec = BAY.robot.trailer
    pick = next(p for p in poses if p[1] > 12)
    th1 = pick[2] - pick[3]
    cx = pick[0] - spec.hitch_offset * math.cos(pick[2]) - spec.hitch_length * math.cos(th1)
    cy = pick[1] - spec.hitch_offset * math.sin(pick[2]) - spec.hitch_length * math.sin(th1)
    box = [[cx - 0.2, cy - 0.2], [cx + 0.2, cy - 0.2], [cx + 0.2, cy + 0.2], [cx - 0.2, cy + 0.2]]
    blocked = BAY.model_copy(update={"obstacles": [*BAY.obstacles, box]})
    assert any("trailer collides" in m for m in path_problems(blocked, d, 0.1))
    moved = BAY.model_copy(update={"goal": (14.0, 7.0, math.pi / 2, 0.4)})
    assert any("outside the goal region" in m for m in path_problems(moved, d, 0.1))


@pytest.mark.parametrize("planner", ["prm", "prm-star", "rrt-star", "kpiece"])
def test_planners_that_need_exact_steering_refuse_the_trailer_saying_why(planner: str) -> None:
    with pytest.raises(ScenarioError) as exc:
        setup(BAY, planner)
    (err,) = exc.value.errors
    assert err["loc"] == ["planner"] and err["msg"].endswith(
        "not for trailer: it joins poses exactly with the local planner, and a trailer's hitch "
        "angle cannot be steered to a chosen value")
    (cs,) = localize(exc.value.errors, "cs")
    assert cs["type"] == "planner.models_why" and "úhel závěsu přívěsu" in cs["msg"]


def test_a_start_beyond_the_jack_knife_limit_is_refused() -> None:
    bent = BAY.model_copy(update={"start": (28.0, 14.0, math.pi, 1.2)})
    with pytest.raises(ScenarioError) as exc:
        setup(bent, "rrt")
    assert exc.value.errors[0]["loc"] == ["start"] and "max_hitch_angle" in exc.value.errors[0][
        "msg"]


def test_the_planner_list_says_why_in_english_and_czech() -> None:
    from pathviz.web.catalog import planner_infos
    from pathviz.web.i18n.texts import planners

    en = {p.name: p.model_dump() for p in planner_infos()}
    cs = {p.name: p.model_dump() for p in planners(planner_infos(), "cs")}
    assert "trailer" not in en["prm"]["models"] and en["prm"]["why_not"].startswith("it joins")
    assert "trailer" in en["hybrid-astar"]["models"] and "models" not in en["rrt"]
    assert cs["kpiece"]["why_not"].startswith("konfigurace spojuje")
    names = {q["name"] for q in en["rrt"]["params"]}
    assert {"goal_position_tolerance", "goal_heading_tolerance", "goal_hitch_tolerance"} <= names
