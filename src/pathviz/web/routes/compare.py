"""Comparing planners: POST /api/compare (many seeds, bounded) and the page at /compare."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import HTMLResponse, JSONResponse, Response
from starlette.concurrency import run_in_threadpool

from pathviz.web.comparing import (
    MAX_PLANNERS,
    MAX_SEEDS,
    CompareRequest,
    CompareResponse,
    compare_seconds,
    prepare_compare,
    run_compare,
)
from pathviz.web.deps import ClientDep, ComputeDep, LimiterDep, SettingsDep, TemplatesDep
from pathviz.web.errors import BUSY_RESPONSES
from pathviz.web.jsonbody import JSONBodyRoute
from pathviz.web.lessons import LANG_NAMES, LANGS, UI, index_url

__all__ = ["router", "page_url"]

api = APIRouter(prefix="/api", tags=["api"], route_class=JSONBodyRoute)
pages = APIRouter(include_in_schema=False)


@api.post("/compare", response_model=CompareResponse, responses=BUSY_RESPONSES)
async def post_compare(body: CompareRequest, settings: SettingsDep, limiter: LimiterDep,
                       compute: ComputeDep, client: ClientDep) -> JSONResponse:
    """Run every planner with every seed on the scenario, one run after another, and return
    each run's figures with a five-number summary per planner.

    At most 4 planners and 50 seeds (413 above); each run's budgets are capped as in
    POST /api/plan. The comparison holds one run slot and takes turns at the compute gate with
    every other run; past twice the server's run time cap it stops, returning the runs done
    (`complete: false`).
    """
    job = await run_in_threadpool(prepare_compare, body, settings)
    slot = limiter.acquire(client)
    out = await compute.call(run_compare, job, slice_s=settings.compute_slice_s, slot=slot,
                             timeout_s=compare_seconds(settings),
                             grace_s=settings.cancel_grace_s + 1.0)
    return JSONResponse(out)


def page_url(lang: str) -> str:
    """The comparison page in ``lang``.

    >>> page_url("en"), page_url("cs")
    ('/compare', '/cs/compare')
    """
    return "/compare" if lang == "en" else f"/{lang}/compare"


def _page(request: Request, templates: TemplatesDep, lang: str) -> Response:
    applet = "/" if lang == "en" else f"/{lang}/"
    return templates.TemplateResponse(request, "compare.html", {
        "lang": lang, "ui": UI[lang], "lang_names": LANG_NAMES, "index_url": index_url(lang),
        "applet_url": applet, "alternates": {code: page_url(code) for code in LANGS},
        "max_planners": MAX_PLANNERS, "max_seeds": MAX_SEEDS})


@pages.get("/compare", response_class=HTMLResponse)
def compare_page(request: Request, templates: TemplatesDep) -> Response:
    """Planners side by side and over many seeds, on the scene the applet passes."""
    return _page(request, templates, "en")


@pages.get("/cs/compare", response_class=HTMLResponse)
def compare_page_cs(request: Request, templates: TemplatesDep) -> Response:
    """The comparison page in Czech."""
    return _page(request, templates, "cs")


router = APIRouter()
router.include_router(api)
router.include_router(pages)
