"""Small builders used across the test suite."""

from __future__ import annotations

from typing import Any

from pathviz.scenario import Scenario, parse_scenario

SQUARE = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]


def scene(obstacles: list[Any] | None = None, model: str = "holonomic", start=(1, 1, 0),
          goal=(9, 9, 0), bounds=(0, 0, 10, 10), footprint=None, **robot: Any) -> Scenario:
    return parse_scenario({
        "name": "test", "bounds": list(bounds), "obstacles": obstacles or [],
        "robot": {"model": model, "footprint": footprint or SQUARE, **robot},
        "start": list(start), "goal": list(goal),
    })


def box(x0: float, y0: float, x1: float, y1: float) -> list[list[float]]:
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
