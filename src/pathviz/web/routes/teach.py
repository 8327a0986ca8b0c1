"""REST for the lessons' demos (scripts may use them too): every Dubins and Reeds-Shepp word,
exact C-space slices, the collision checker's stages per pose, PRM queries on one roadmap."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from fastapi import APIRouter
from pydantic import Field
from starlette.concurrency import run_in_threadpool

from pathviz.scenario import ScenarioError
from pathviz.web import demos
from pathviz.web.deps import SettingsDep
from pathviz.web.errors import ERROR_RESPONSES
from pathviz.web.jsonbody import JSONBodyRoute
from pathviz.web.limits import capped_params
from pathviz.web.planning import InputError, checked, read_scenario
from pathviz.web.schemas import SCENARIO_FIELD, SEED_MAX, Strict

__all__ = ["router", "CurvesRequest", "SliceRequest", "StagesRequest", "QueriesRequest"]

router = APIRouter(prefix="/api", tags=["lessons"], route_class=JSONBodyRoute)

Coord = Annotated[float, Field(allow_inf_nan=False, ge=-10_000, le=10_000)]
Pose = Annotated[list[Coord], Field(min_length=3, max_length=3,
                                    description="x, y (metres), theta (radians)")]
PosePair = Annotated[list[Pose], Field(min_length=2, max_length=2, description="From, to")]


class CurvesRequest(Strict):
    kind: Literal["dubins", "reeds_shepp"] = Field(description="Which car's words")
    start: Pose
    goal: Pose
    radius: float = Field(gt=0, le=1000, allow_inf_nan=False,
                          description="Minimum turning radius (metres)")


class Curve(Strict):
    name: str = Field(description='Letters, with "+"/"-" per segment for Reeds-Shepp')
    family: str
    feasible: bool
    length: float | None = Field(description="Metres; null when no path of this word exists")
    cusps: int
    shortest: bool
    path: dict[str, Any] | None = Field(description="A local path (docs/protocol.md)")


class CurvesResponse(Strict):
    kind: str
    radius: float
    families: list[str]
    shortest: str
    shortest_length: float
    words: list[Curve] = Field(description="Shortest first; infeasible words last")


class SliceRequest(Strict):
    scenario: dict[str, Any] = SCENARIO_FIELD
    thetas: list[Coord] = Field(min_length=1, max_length=72,
                                description="Headings of the slices (radians)")


class StagesRequest(Strict):
    scenario: dict[str, Any] = SCENARIO_FIELD
    poses: list[Pose] = Field(default_factory=list, max_length=5000)
    motion: PosePair | None = Field(
        default=None, description="Steer from the first pose to the second and triage each sample")
    resolution: float = Field(default=0.1, ge=0.005, le=5.0, allow_inf_nan=False,
                              description="Sampling step of the motion (metres)")


class QueriesRequest(Strict):
    scenario: dict[str, Any] = SCENARIO_FIELD
    params: dict[str, Any] = Field(default_factory=dict, description="PRM parameters")
    seed: int = Field(default=0, ge=0, le=SEED_MAX)
    queries: list[PosePair] = Field(min_length=1, max_length=8,
                                             description="(start, goal) pairs, in order")


@router.post("/curves", response_model=CurvesResponse, responses=ERROR_RESPONSES)
async def post_curves(body: CurvesRequest) -> dict[str, Any]:
    """All 6 Dubins or 48 Reeds-Shepp words between two poses, sorted by length.

    Each word has its name, family (Reeds and Shepp's nine groups), length, cusps and the path
    as a local path; the shortest is the one the planners' steering function returns.
    """
    return demos.curves(body.kind, body.start, body.goal, body.radius)


@router.post("/cspace/slice", responses=ERROR_RESPONSES)
async def post_slice(body: SliceRequest) -> dict[str, Any]:
    """The exact C-obstacles of the robot's footprint at fixed headings (Minkowski sums).

    Per heading and obstacle: polygons (exterior and holes) of the reference points where the
    footprint at that heading touches the obstacle, and their area.
    """
    sc = read_scenario(body.scenario)
    return await run_in_threadpool(checked, demos.slices, sc, list(body.thetas))


@router.post("/collision/stages", responses=ERROR_RESPONSES)
async def post_stages(body: StagesRequest) -> dict[str, Any]:
    """Which stage of the collision checker decides each pose, with counts per stage.

    Stages in the checker's order: ``clearance`` (every covering disc in a safe cell of the
    clearance grid: free), ``bounds`` (the footprint leaves the bounds), ``inner_disc`` (the
    disc inside the footprint in a doomed cell: collides), ``exact`` (polygon test). With
    ``motion`` the motion is steered, sampled at ``resolution`` and every sample triaged.
    """
    sc = read_scenario(body.scenario)
    motion = (list(body.motion[0]), list(body.motion[1])) if body.motion else None
    return await run_in_threadpool(checked, demos.stages, sc, [list(p) for p in body.poses], motion,
                                   body.resolution)


@router.post("/prm/queries", responses=ERROR_RESPONSES)
async def post_queries(body: QueriesRequest, settings: SettingsDep) -> dict[str, Any]:
    """Several queries on one PRM roadmap: the first builds it, the others reuse it.

    The first query runs exactly as POST /api/plan with the same scenario, params and seed; each
    later one calls PRM.query on the same roadmap (new nodes only if it must grow).
    """
    from pathviz.planners.prm import PRM

    sc = read_scenario(body.scenario)
    try:
        params = capped_params(PRM, body.params, settings, settings.request_timeout_s)
    except ScenarioError as exc:
        raise InputError.from_scenario(exc, ()) from None
    queries = [(list(a), list(b)) for a, b in body.queries]
    return await run_in_threadpool(checked, demos.prm_queries, sc, params, body.seed, queries)
