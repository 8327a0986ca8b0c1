"""Small builders used across the test suite."""

from __future__ import annotations

import json
import math
from importlib import resources
from typing import Any

import numpy as np

from pathviz.scenario import Scenario, parse_scenario

SQUARE = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]


def scene(obstacles: list[Any] | None = None, model: str = "holonomic", start=(1, 1, 0),
          goal=(9, 9, 0), bounds=(0, 0, 10, 10), footprint=None, **robot: Any) -> Scenario:
    return parse_scenario({
        "name": "test", "bounds": list(bounds), "obstacles": obstacles or [],
        "robot": {"model": model, "footprint": footprint or SQUARE, **robot},
        "start": list(start), "goal": list(goal),
    })


def example_as(name: str, model: str) -> Scenario:
    """A bundled example with its robot turned into ``model`` (its outline kept; cars get a
    turning radius of 4 m unless they have one). ``solvable`` is dropped: it was the original's."""
    data = json.loads((resources.files("pathviz") / "examples" / f"{name}.json").read_text())
    robot = data["robot"]
    if robot["model"] != model:
        data.pop("solvable", None)
    robot["model"] = model
    if model in ("holonomic", "diff_drive"):
        robot.pop("turning_radius", None)
    else:
        robot.setdefault("turning_radius", 4.0)
    return parse_scenario(data)


def box(x0: float, y0: float, x1: float, y1: float) -> list[list[float]]:
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def integrate(path):  # type: ignore[no-untyped-def]
    """Drive a local path's segments from its start with textbook formulas (circle centres, not
    the library's chord form) and return the pose reached: an independent check of the data."""
    x, y, th = (float(v) for v in path.start[:3])
    for seg in path.segments:
        d = seg.direction * seg.length
        if seg.kind.value == "H":
            x, y = x + d * math.cos(seg.course), y + d * math.sin(seg.course)
        elif abs(seg.turn) < 1e-12:
            x, y = x + d * math.cos(th), y + d * math.sin(th)
        else:
            radius = d / seg.turn  # signed: positive turns about a centre on the left
            cx, cy = x - radius * math.sin(th), y + radius * math.cos(th)
            th2 = th + seg.turn
            x, y = cx + radius * math.sin(th2), cy - radius * math.cos(th2)
        th += seg.turn
    return np.array([x, y, th])


def samples_after_a_path(sc: Scenario, events: list[Any]) -> tuple[list[Any], list[bool]]:
    """The samples an anytime run drew once it had a path, and for each whether it lay outside
    the informed ellipse of the best cost known then (straight-line distances to start and goal
    summing to that cost or more)."""
    from pathviz.events import CostImproved, SampleDrawn

    (sx, sy), (gx, gy) = sc.start[:2], sc.goal[:2]
    best, poses, outside = math.inf, [], []
    for e in events:
        if isinstance(e, CostImproved):
            best = min(best, e.cost)
        elif isinstance(e, SampleDrawn) and math.isfinite(best):
            x, y = e.pose[:2]
            poses.append(e.pose)
            outside.append(math.hypot(x - sx, y - sy) + math.hypot(x - gx, y - gy) >= best)
    return poses, outside
