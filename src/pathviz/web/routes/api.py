"""REST: what the server offers (models, planners, examples), batch planning and validation."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Body, HTTPException
from fastapi.responses import JSONResponse
from starlette.concurrency import run_in_threadpool

from pathviz.web.caps import LimitsInfo, limits_info
from pathviz.web.catalog import example_infos, example_json, model_infos, planner_infos
from pathviz.web.deps import ClientDep, ComputeDep, LimiterDep, SettingsDep
from pathviz.web.errors import BUSY_RESPONSES, ERROR_RESPONSES, NOT_FOUND
from pathviz.web.i18n import LangDep, localize, texts, translate
from pathviz.web.jsonbody import JSONBodyRoute
from pathviz.web.planning import plan_once, prepare, validate
from pathviz.web.schemas import (
    SCENARIO_DOC,
    SCENARIO_EXAMPLE,
    ExampleInfo,
    ModelInfo,
    PlannerInfo,
    PlanRequest,
    PlanResponse,
    ScenarioJSON,
    ValidateResponse,
)

__all__ = ["router"]

router = APIRouter(prefix="/api", tags=["api"], route_class=JSONBodyRoute)


@router.get("/models", response_model=list[ModelInfo])
async def get_models(lang: LangDep) -> list[ModelInfo]:
    """Robot models, the robot fields each needs and whether this server can plan for it."""
    return texts.models(model_infos(), lang)


@router.get("/planners", response_model=list[PlannerInfo])
async def get_planners(lang: LangDep) -> list[PlannerInfo]:
    """Planners with their declared parameters (type, default, range, unit)."""
    return texts.planners(planner_infos(), lang)


@router.get("/limits", response_model=LimitsInfo)
async def get_limits(settings: SettingsDep) -> LimitsInfo:
    """This server's caps: the largest budget a run may ask for (forms take their ranges here)."""
    return limits_info(settings)


@router.get("/examples", response_model=list[ExampleInfo])
async def get_examples(lang: LangDep) -> list[ExampleInfo]:
    """The bundled example scenarios."""
    return texts.examples(example_infos(), lang)


@router.get("/examples/{name}", responses=NOT_FOUND)
async def get_example(name: str) -> dict[str, Any]:
    """One example scenario, exactly as in its file."""
    data = example_json(name)
    if data is None:
        raise HTTPException(404, f"no example named {name!r}")
    return data


@router.post("/plan", response_model=PlanResponse, responses=BUSY_RESPONSES)
async def post_plan(body: PlanRequest, settings: SettingsDep, limiter: LimiterDep,
                    compute: ComputeDep, client: ClientDep) -> JSONResponse:
    """Plan to the end in a worker; budgets above the server's caps are refused (422)."""
    job = await run_in_threadpool(prepare, body, settings, settings.request_timeout_s)
    slot = limiter.acquire(client)
    out = await compute.call(plan_once, job, include_tree=body.include_tree, slot=slot,
                             timeout_s=settings.request_timeout_s + 1.0,
                             grace_s=settings.cancel_grace_s + 1.0)
    return JSONResponse(out)


ScenarioBody = Annotated[ScenarioJSON, Body(description=SCENARIO_DOC, examples=[SCENARIO_EXAMPLE])]


@router.post("/validate", response_model=ValidateResponse, responses=ERROR_RESPONSES)
def post_validate(scenario: ScenarioBody, lang: LangDep) -> dict[str, Any]:
    """Check a scenario: field errors, whether start and goal are free, C-space obstacles."""
    out = validate(scenario)
    out["errors"] = localize(out["errors"], lang)
    for key in ("start_reason", "goal_reason"):
        if out.get(key):
            out[key] = translate(out[key], lang)
    return out
