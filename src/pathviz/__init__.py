"""pathviz: sampling-based path planning for nonholonomic robots, to learn, show and script."""

from pathviz.events import Event, Finished, SolutionFound, Status
from pathviz.problem import Problem, Termination
from pathviz.run import Result, collect, plan
from pathviz.scenario import Scenario, ScenarioError, load_example, load_scenario, parse_scenario

__all__ = [
    "Event",
    "Finished",
    "Problem",
    "Result",
    "Scenario",
    "ScenarioError",
    "SolutionFound",
    "Status",
    "Termination",
    "collect",
    "load_example",
    "load_scenario",
    "parse_scenario",
    "plan",
]
