"""The scenario file format (see examples/README.md) as strict pydantic models, and its checks.

A scenario is data from outside: every number must be finite, every polygon simple with at least
three vertices and a positive area, and sizes stay under :data:`LIMITS` so that no file can make a
plan run unbounded. Errors name the field (``loc``) and the reason.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import shapely
from pydantic import AfterValidator, BaseModel, ConfigDict, Field, ValidationError, model_validator

__all__ = [
    "LIMITS",
    "Limits",
    "Scenario",
    "RobotSpec",
    "TrailerSpec",
    "ScenarioError",
    "load_scenario",
    "parse_scenario",
    "example_names",
    "load_example",
]


@dataclass(frozen=True, slots=True)
class Limits:
    max_obstacles: int = 500
    max_vertices: int = 200
    max_total_vertices: int = 10_000
    max_extent: float = 1000.0
    max_footprint_vertices: int = 64


LIMITS = Limits()
ModelName = Literal["holonomic", "diff_drive", "dubins", "reeds_shepp", "trailer"]


class ScenarioError(ValueError):
    """Bad input: ``errors`` lists ``{"loc": [...], "msg": str}``; ``too_large``: over a limit."""

    def __init__(self, errors: list[dict[str, Any]], too_large: bool = False) -> None:
        self.errors = errors
        self.too_large = too_large
        super().__init__("; ".join(f"{_loc(e['loc'])}: {e['msg']}" for e in errors))

    @classmethod
    def at(cls, loc: Sequence[str | int], msg: str, too_large: bool = False) -> ScenarioError:
        return cls([{"loc": list(loc), "msg": msg}], too_large)

    @classmethod
    def from_validation(cls, exc: ValidationError) -> ScenarioError:
        errs = []
        for e in exc.errors(include_url=False):
            loc, msg = list(e["loc"]), e["msg"].removeprefix("Value error, ")
            head, sep, rest = msg.partition(": ")
            if not loc and sep and head in Scenario.model_fields:
                loc, msg = [head], rest  # whole-scenario checks name their field first
            errs.append({"loc": loc, "msg": msg})
        return cls(errs, any("too large" in e["msg"] for e in errs))


def _loc(loc: list[Any]) -> str:
    return ".".join(str(p) for p in loc) or "scenario"


def _finite(v: float) -> float:
    if not math.isfinite(v):
        raise ValueError("must be a finite number")
    return v


Finite = Annotated[float, AfterValidator(_finite)]
Point = tuple[Finite, Finite]


def _simple_polygon(pts: list[Point], max_vertices: int) -> list[Point]:
    if len(pts) < 3:
        raise ValueError(f"a polygon needs at least 3 vertices, got {len(pts)}")
    if len(pts) > max_vertices:
        raise ValueError(f"too large: at most {max_vertices} vertices, got {len(pts)}")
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
    model_config = ConfigDict(extra="allow", frozen=True)


class TrailerSpec(_Strict):
    hitch_offset: Finite = Field(ge=0.0, le=100.0)
    hitch_length: Finite = Field(gt=0.0, le=100.0)
    max_hitch_angle: Finite = Field(gt=0.0, lt=math.pi / 2)
    footprint: Footprint


class RobotSpec(_Strict):
    model: ModelName
    footprint: Footprint
    turning_radius: Finite | None = Field(default=None, gt=0.0, le=1000.0)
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


class Scenario(_Strict):
    """One planning problem, exactly the JSON file format; extra fields are kept."""

    name: str = Field(default="untitled", max_length=200)
    description: str = Field(default="", max_length=5000)
    bounds: tuple[Finite, Finite, Finite, Finite]
    obstacles: list[Polygon] = Field(default_factory=list)
    robot: RobotSpec
    start: list[Finite] = Field(min_length=3, max_length=4)
    goal: list[Finite] = Field(min_length=3, max_length=4)
    solvable: bool | None = None

    @model_validator(mode="after")
    def _check(self) -> Scenario:
        xmin, ymin, xmax, ymax = self.bounds
        if not (xmax > xmin and ymax > ymin):
            raise ValueError("bounds: empty bounds, need xmin < xmax and ymin < ymax")
        if max(xmax - xmin, ymax - ymin) > LIMITS.max_extent:
            raise ValueError(f"bounds: too large: extent is at most {LIMITS.max_extent} m")
        if max(abs(v) for v in self.bounds) > 10 * LIMITS.max_extent:
            raise ValueError(f"bounds: too large: coordinates within {10 * LIMITS.max_extent} m")
        if len(self.obstacles) > LIMITS.max_obstacles:
            raise ValueError(f"obstacles: too large: at most {LIMITS.max_obstacles} obstacles")
        if sum(len(o) for o in self.obstacles) > LIMITS.max_total_vertices:
            raise ValueError(f"obstacles: too large: at most {LIMITS.max_total_vertices} vertices")
        dim = self.robot.pose_dim
        for field in ("start", "goal"):
            pose = getattr(self, field)
            if len(pose) != dim:
                raise ValueError(f"{field}: a {self.robot.model} pose has {dim} values")
            if not (xmin <= pose[0] <= xmax and ymin <= pose[1] <= ymax):
                raise ValueError(f"{field}: position is outside the bounds")
        return self


def parse_scenario(data: Any) -> Scenario:
    """Validate a decoded JSON object as a :class:`Scenario`; raises :class:`ScenarioError`."""
    if not isinstance(data, dict):
        raise ScenarioError.at([], "a scenario is a JSON object")
    try:
        return Scenario.model_validate(data)
    except ValidationError as exc:
        raise ScenarioError.from_validation(exc) from None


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
