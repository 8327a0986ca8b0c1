"""Wire models of the REST API: strict request bodies and documented responses.

Scenarios travel as plain JSON objects and are checked by :func:`pathviz.scenario.parse_scenario`,
so that REST, WebSocket, CLI and files share one set of rules and error messages; the OpenAPI
schema still describes them with the :class:`~pathviz.scenario.Scenario` model's own schema.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, SerializerFunctionWrapHandler, model_serializer
from pydantic.json_schema import GetJsonSchemaHandler, JsonSchemaValue
from pydantic_core import CoreSchema

from pathviz.scenario import Scenario

__all__ = [
    "Strict",
    "ScenarioJSON",
    "SCENARIO_FIELD",
    "SCENARIO_DOC",
    "SCENARIO_EXAMPLE",
    "PlanSettings",
    "PlanRequest",
    "SaveRequest",
    "Saved",
    "Solution",
    "PlanResponse",
    "ValidateResponse",
    "ErrorItem",
    "ErrorResponse",
    "NotFound",
    "FieldInfo",
    "ModelInfo",
    "ParamInfo",
    "PlannerInfo",
    "ExampleInfo",
]

SEED_MAX = 2**63 - 1


class Strict(BaseModel):
    """No coercion (``false`` is not 0, ``"1"`` is not 1) and no unknown fields."""

    model_config = ConfigDict(strict=True, extra="forbid")


class _ScenarioSchema:
    """Publishes the Scenario model's JSON schema for a field that holds the scenario as JSON."""

    def __get_pydantic_json_schema__(self, _: CoreSchema,
                                     handler: GetJsonSchemaHandler) -> JsonSchemaValue:
        return handler(Scenario.__pydantic_core_schema__)


ScenarioJSON = Annotated[dict[str, Any], _ScenarioSchema()]
"""A scenario as decoded JSON, checked later by parse_scenario; documented as a Scenario."""

SCENARIO_DOC = "A scenario in the file format of the bundled examples (GET /api/examples/{name})"
SCENARIO_EXAMPLE: dict[str, Any] = {
    "bounds": [0, 0, 10, 10], "obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],
    "robot": {"model": "holonomic", "footprint": [[0.3, 0], [0, 0.3], [-0.3, 0], [0, -0.3]]},
    "start": [1, 1, 0], "goal": [9, 9, 0],
}
SCENARIO_FIELD = Field(description=SCENARIO_DOC, examples=[SCENARIO_EXAMPLE])


class PlanSettings(Strict):
    """A scenario and how to plan it."""

    scenario: ScenarioJSON = SCENARIO_FIELD
    planner: str = Field(default="rrt-connect", description="A name from GET /api/planners")
    params: dict[str, Any] = Field(default_factory=dict,
                                   description="Planner parameters; defaults for those left out")
    seed: int = Field(default=0, ge=0, le=SEED_MAX,
                      description="Random seed: same seed, same run")


class PlanRequest(PlanSettings):
    include_tree: bool = Field(default=False, description="Also return every event of the run")


class SaveRequest(PlanSettings):
    """A scene plus its planner settings, as saved and loaded."""


class Saved(BaseModel):
    id: str = Field(description="Short random id")
    url: str = Field(description="Page that opens the applet with this scenario")


class Solution(BaseModel):
    segments: list[dict[str, Any]] = Field(description="Local paths from start to goal")
    poses: list[list[float]] = Field(description="Poses along the path")
    length: float
    cost: float
    raw_length: float = Field(description="Length before shortcutting")
    end: list[float] | None = Field(default=None, description="Car with a trailer: the pose the "
                                    "path ends at (in the goal region)")
    goal_error: dict[str, float] | None = Field(
        default=None, description="Car with a trailer: how far the end is from the goal "
        "(position m, heading rad, hitch rad)")


class PlanResponse(BaseModel):
    solved: bool
    status: str = Field(description="solved, no_path or stopped")
    reason: str
    stats: dict[str, Any]
    solution: Solution | None
    tree: list[dict[str, Any]] | None = Field(
        default=None, description="All events, if include_tree (at most the first 100,000)")
    tree_truncated: bool = Field(default=False,
                                 description="The run had more events than `tree` holds")


class ErrorItem(BaseModel):
    loc: list[str | int] = Field(description="Path to the offending field of the body")
    msg: str = Field(description="What is wrong with it, and the rule")
    type: str = Field(default="unknown", description="Stable code of the reason, the same in "
                      "every language (docs/protocol.md, Languages)")
    ctx: dict[str, str] = Field(default_factory=dict, description="The values in the reason")


class ErrorResponse(BaseModel):
    """The body of every 400, 408, 413, 422, 429 and 500 answer."""

    detail: list[ErrorItem] = Field(min_length=1)


class NotFound(BaseModel):
    detail: str = Field(description="What was not found")


class ValidateResponse(BaseModel):
    valid: bool
    errors: list[ErrorItem]
    start_free: bool | None = None
    goal_free: bool | None = None
    start_reason: str | None = None
    goal_reason: str | None = None
    cspace_obstacles: list[list[list[float]]] = Field(
        default_factory=list, description="Obstacles grown by the robot's radius")
    bounding_boxes: list[list[float]] = Field(
        default_factory=list, description="xmin, ymin, xmax, ymax of each obstacle")
    robot_radius: float | None = Field(
        default=None, description="Circumscribed radius of the footprint")


class FieldInfo(BaseModel):
    name: str = Field(description="Field of the scenario's robot block (dotted for trailer.*)")
    type: str
    required: bool
    min: float | None = None
    max: float | None = None
    exclusive_min: bool = False
    exclusive_max: bool = False
    unit: str = ""


class ModelInfo(BaseModel):
    name: str
    description: str
    pose_dim: int = Field(description="Values in a pose: x, y, theta (and the hitch angle)")
    fields: list[FieldInfo] = Field(description="Robot fields this model needs besides footprint")
    available: bool = Field(description="Whether this server can plan for this model")


class ParamInfo(BaseModel):
    name: str
    type: str
    default: Any
    min: int | float | None
    max: int | float | None
    description: str
    unit: str
    label: str | None = Field(default=None, description="A label in the asked language "
                              "(?lang=cs); absent: the name, as words")
    choices: list[str] | None = Field(default=None, description="The values a parameter of "
                                      "type str takes; absent for numbers and booleans")

    @model_serializer(mode="wrap")
    def _drop_no_label(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        out: dict[str, Any] = handler(self)
        if out.get("label") is None:
            out.pop("label", None)  # English: the applet words the name itself
        if out.get("choices") is None:
            out.pop("choices", None)
        return out


class PlannerInfo(BaseModel):
    name: str
    label: str
    summary: str
    description: str = ""
    multi_query: bool = False
    models: list[str] | None = Field(default=None, description="The robot models it plans "
                                     "for; absent: every model")
    why_not: str | None = Field(default=None, description="With models: why it does not plan "
                                "for the others")
    params: list[ParamInfo]

    @model_serializer(mode="wrap")
    def _drop_all_models(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        out: dict[str, Any] = handler(self)
        if out.get("models") is None:
            out.pop("models", None)  # plans for every robot model
            out.pop("why_not", None)
        return out


class ExampleInfo(BaseModel):
    name: str
    description: str
    model: str
    solvable: bool | None
