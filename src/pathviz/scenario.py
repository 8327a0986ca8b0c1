"""The scenario file format (see examples/README.md) as strict pydantic models, and its checks.

A scenario is data from outside: every field is declared (an unknown key is an error that
suggests the nearest known one), numbers are JSON numbers (not strings or booleans) and finite,
coordinates stay within :data:`LIMITS` and within reach of the scene, every polygon is simple with
at least three vertices and a positive area, and sizes stay under :data:`LIMITS` so that no file
can make a plan run unbounded. Errors name the field (``loc``) and the reason.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import shapely
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    Strict,
    StrictBool,
    StrictInt,
    StrictStr,
    ValidationError,
    model_validator,
)

from pathviz.scenario_error import At, ScenarioError

__all__ = [
    "LIMITS",
    "Limits",
    "Scenario",
    "RobotSpec",
    "TrailerSpec",
    "AppSettings",
    "ScenarioError",
    "load_scenario",
    "parse_scenario",
    "example_names",
    "load_example",
]


@dataclass(frozen=True, slots=True)
class Limits:
    """Sizes and ranges a scenario must keep (metres); the format README states them."""

    max_obstacles: int = 500
    max_vertices: int = 200
    max_total_vertices: int = 10_000
    max_extent: float = 1000.0
    max_coordinate: float = 10_000.0
    max_footprint_vertices: int = 64
    min_radius_ratio: float = 1e-4  # turning radius at least this times the scene extent
    max_radius_ratio: float = 10.0  # and at most this times the scene extent


LIMITS = Limits()
ModelName = Literal["holonomic", "diff_drive", "dubins", "reeds_shepp", "trailer"]
SEED_MAX = 2**63 - 1


def _coordinate(v: float) -> float:
    if abs(v) > LIMITS.max_coordinate:
        lim = LIMITS.max_coordinate
        raise ValueError(f"must be between {-lim:g} and {lim:g} m (the coordinate limit),"
                         f" got {v:g}")
    return v


Number = Annotated[float, Strict(), Field(allow_inf_nan=False)]
Coordinate = Annotated[float, Strict(), AfterValidator(_coordinate), Field(
    allow_inf_nan=False,
    json_schema_extra={"minimum": -LIMITS.max_coordinate, "maximum": LIMITS.max_coordinate})]
Point = tuple[Coordinate, Coordinate]
Text = Annotated[StrictStr, Field(max_length=5000)]


def _simple_polygon(pts: list[Point], max_vertices: int) -> list[Point]:
    if len(pts) < 3:
        raise ValueError(f"a polygon needs at least 3 vertices, got {len(pts)}")
    if len(pts) > max_vertices:
        raise ValueError(f"too large: at most {max_vertices} vertices, got {len(pts)}")
    from pathviz.geometry.rings import certainly_simple

    if certainly_simple(np.array(pts, dtype=np.float64)):
        return pts  # exact and compiled; shapely decides (and explains) the rest
    ring = shapely.LinearRing(pts)
    if not ring.convex_hull.area > 1e-12:
        raise ValueError("polygon is degenerate (its vertices are collinear)")
    if not ring.is_simple:
        raise ValueError("polygon is self-intersecting (or repeats a vertex)")
    if not shapely.Polygon(ring).area > 1e-12:
        raise ValueError("polygon is degenerate (zero area)")
    return pts


def _obstacle(pts: list[Point]) -> list[Point]:
    return _simple_polygon(pts, LIMITS.max_vertices)


def _footprint(pts: list[Point]) -> list[Point]:
    return _simple_polygon(pts, LIMITS.max_footprint_vertices)


Polygon = Annotated[list[Point], AfterValidator(_obstacle)]
Footprint = Annotated[list[Point], AfterValidator(_footprint)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class TrailerSpec(_Strict):
    hitch_offset: Number = Field(ge=0.0, le=100.0)
    hitch_length: Number = Field(gt=0.0, le=100.0)
    max_hitch_angle: Number = Field(gt=0.0, lt=math.pi / 2)
    footprint: Footprint


class RobotSpec(_Strict):
    model: ModelName
    footprint: Footprint
    turning_radius: Number | None = Field(default=None, gt=0.0, le=1000.0)
    trailer: TrailerSpec | None = None

    @model_validator(mode="after")
    def _needs(self) -> RobotSpec:
        if self.model in ("dubins", "reeds_shepp", "trailer") and self.turning_radius is None:
            raise ValueError(f"turning_radius is required for a {self.model} robot")
        if self.model == "trailer" and self.trailer is None:
            raise ValueError("trailer is required for a trailer robot")
        return self

    @property
    def pose_dim(self) -> int:
        return 4 if self.model == "trailer" else 3


class AppSettings(_Strict):
    """pathviz's own optional field ``pathviz``: the planner settings a downloaded file keeps."""

    planner: StrictStr | None = Field(default=None, max_length=100)
    params: dict[str, Any] | None = None
    seed: StrictInt | None = Field(default=None, ge=0, le=SEED_MAX)


class Scenario(_Strict):
    """One planning problem, exactly the JSON file format; no field beyond those declared."""

    name: Annotated[StrictStr, Field(max_length=200)] = "untitled"
    description: Text = ""
    bounds: tuple[Number, Number, Number, Number]
    obstacles: list[Polygon]
    robot: RobotSpec
    start: list[Number] = Field(min_length=3, max_length=4)
    goal: list[Number] = Field(min_length=3, max_length=4)
    solvable: StrictBool | None = None
    pathviz: AppSettings | None = None

    @model_validator(mode="after")
    def _check(self) -> Scenario:
        _check_bounds(self.bounds)
        _check_obstacles(self.obstacles, self.bounds)
        _check_robot(self.robot, self.bounds)
        xmin, ymin, xmax, ymax = self.bounds
        dim = self.robot.pose_dim
        for field in ("start", "goal"):
            pose = getattr(self, field)
            if len(pose) != dim:
                raise At([field], f"a {self.robot.model} pose has {dim} values")
            if not (xmin <= pose[0] <= xmax and ymin <= pose[1] <= ymax):
                raise At([field], "position is outside the bounds")
        return self


def _extent(bounds: Sequence[float]) -> float:
    return max(bounds[2] - bounds[0], bounds[3] - bounds[1])


def _check_bounds(bounds: Sequence[float]) -> None:
    xmin, ymin, xmax, ymax = bounds
    if not (xmax > xmin and ymax > ymin):
        raise At(["bounds"], "empty bounds, need xmin < xmax and ymin < ymax")
    if _extent(bounds) > LIMITS.max_extent:
        raise At(["bounds"], f"too large: extent is at most {LIMITS.max_extent:g} m")
    if max(abs(v) for v in bounds) > LIMITS.max_coordinate:
        raise At(["bounds"], f"too large: coordinates within {LIMITS.max_coordinate:g} m")


def _check_obstacles(obstacles: list[list[Point]], bounds: Sequence[float]) -> None:
    if len(obstacles) > LIMITS.max_obstacles:
        raise At(["obstacles"], f"too large: at most {LIMITS.max_obstacles} obstacles")
    if sum(len(o) for o in obstacles) > LIMITS.max_total_vertices:
        raise At(["obstacles"], f"too large: at most {LIMITS.max_total_vertices} vertices")
    # An obstacle far outside the bounds can never touch the robot: such a vertex is a mistake
    # (a unit or a sign), not a scene. Vertices stay within one scene extent of the bounds.
    margin = _extent(bounds)
    xmin, ymin, xmax, ymax = bounds
    for i, obstacle in enumerate(obstacles):
        for j, (x, y) in enumerate(obstacle):
            if not (xmin - margin <= x <= xmax + margin and ymin - margin <= y <= ymax + margin):
                raise At(["obstacles", i, j],
                          f"vertex ({x:g}, {y:g}) lies more than the scene extent ({margin:g} m)"
                          " outside the bounds")


def _check_robot(robot: RobotSpec, bounds: Sequence[float]) -> None:
    extent = _extent(bounds)
    lo, hi = LIMITS.min_radius_ratio * extent, LIMITS.max_radius_ratio * extent
    r = robot.turning_radius
    if r is not None and not lo <= r <= hi:
        raise At(["robot", "turning_radius"],
                  f"{r:g} m is outside the range for these bounds: from {lo:g} m (1/"
                  f"{1 / LIMITS.min_radius_ratio:,.0f} of the scene extent {extent:g} m) to "
                  f"{hi:g} m ({LIMITS.max_radius_ratio:g} times the extent)")
    outlines: list[tuple[list[str], list[Point]]] = [(["robot", "footprint"], robot.footprint)]
    if robot.trailer is not None:
        outlines.append((["robot", "trailer", "footprint"], robot.trailer.footprint))
    for loc, outline in outlines:
        for j, (x, y) in enumerate(outline):
            if math.hypot(x, y) > extent:
                raise At([*loc, j], f"vertex ({x:g}, {y:g}) is farther from the reference point"
                          f" than the scene extent ({extent:g} m): the robot cannot fit")


def parse_scenario(data: Any) -> Scenario:
    """Validate a decoded JSON object as a :class:`Scenario`; raises :class:`ScenarioError`."""
    if not isinstance(data, dict):
        raise ScenarioError.at([], "a scenario is a JSON object")
    try:
        return Scenario.model_validate(data)
    except ValidationError as exc:
        raise ScenarioError.from_validation(exc, Scenario) from None


def load_scenario(path: str | Path) -> Scenario:
    """Read a scenario file; raises :class:`ScenarioError` for unreadable or invalid files."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise ScenarioError.at(["file"], f"cannot read {path}: {exc.strerror}") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        msg = f"not valid JSON: {exc.msg} at line {exc.lineno}"
        raise ScenarioError.at(["file"], msg) from None
    return parse_scenario(data)


def example_names() -> list[str]:
    """Names of the bundled example scenarios."""
    files = resources.files("pathviz") / "examples"
    return sorted(p.name[:-5] for p in files.iterdir() if p.name.endswith(".json"))


def load_example(name: str) -> Scenario:
    if name not in example_names():
        raise ScenarioError.at(["name"], f"no bundled example named {name!r}")
    text = (resources.files("pathviz") / "examples" / f"{name}.json").read_text(encoding="utf-8")
    return parse_scenario(json.loads(text))
