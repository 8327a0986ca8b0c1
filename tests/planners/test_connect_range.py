"""RRT-Connect's range is chosen for the robot unless given: 8 m, or two turning radii for a
Dubins or Reeds-Shepp car that turns tighter than 4 m. Everywhere a run is made (the core, the
command line, REST and the WebSocket) it is resolved the same way, and echoed as run."""

from __future__ import annotations

import pytest

from pathviz.cli import main
from pathviz.params import parse_assignment, resolve
from pathviz.planners.rrt import RRT
from pathviz.planners.rrt_connect import RRTConnect
from pathviz.run import setup
from pathviz.scenario import RobotSpec, ScenarioError, load_example

CAR = [(-0.8, -0.9), (3.2, -0.9), (3.2, 0.9), (-0.8, 0.9)]


def robot(model: str, r: float | None = None) -> RobotSpec:
    if model == "holonomic":
        return RobotSpec(model=model, footprint=[(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5)])
    return RobotSpec(model=model, footprint=CAR, turning_radius=r)


@pytest.mark.parametrize("spec,want", [
    (robot("dubins", 3.0), 6.0), (robot("reeds_shepp", 2.5), 5.0),
    (robot("reeds_shepp", 4.0), 8.0), (robot("dubins", 10.0), 8.0),
    (robot("holonomic"), 8.0), (robot("diff_drive"), 8.0),
])
def test_the_range_not_given_is_chosen_for_the_robot(spec, want):
    assert resolve(RRTConnect.params, {}, spec)["range"] == want
    assert resolve(RRTConnect.params, {"range": None}, spec)["range"] == want


def test_a_range_given_is_kept_and_checked():
    assert resolve(RRTConnect.params, {"range": 11.5}, robot("dubins", 3.0))["range"] == 11.5
    with pytest.raises(ScenarioError, match="at least"):
        resolve(RRTConnect.params, {"range": 0.0}, robot("dubins", 3.0))
    with pytest.raises(ScenarioError, match="must be a number"):
        resolve(RRT.params, {"range": None})  # RRT's range has no automatic value


def test_without_a_robot_it_stays_open_and_a_planner_refuses_it():
    assert resolve(RRTConnect.params, {})["range"] is None
    with pytest.raises(ValueError, match="range"):
        RRTConnect({})
    assert RRTConnect({"range": 3.0}).p["range"] == 3.0


def test_a_run_resolves_it_for_its_scenario():
    tight, wide = load_example("maze_reeds_shepp"), load_example("open_dubins")
    assert (tight.robot.turning_radius, wide.robot.turning_radius) == (3.0, 4.0)
    assert setup(tight, "rrt-connect", {}, 0).planner.p["range"] == 6.0
    assert setup(wide, "rrt-connect", {}, 0).planner.p["range"] == 8.0
    assert setup(tight, "rrt", {}, 0).planner.p["range"] == 8.0


def test_the_command_line_takes_auto_and_reports_the_range_run(capsys):
    assert parse_assignment("range=auto", RRTConnect.params) == ("range", None)
    with pytest.raises(ScenarioError, match="must be a number"):
        parse_assignment("range=auto", RRT.params)
    assert main(["plan", "maze_reeds_shepp", "--set", "range=auto", "--set", "max_nodes=50",
                 "--json"]) in (0, 1)
    out = capsys.readouterr().out
    assert '"range": 6.0' in out
    assert main(["planners"]) == 0
    assert "range (float, default auto [0.05..1000])" in capsys.readouterr().out
