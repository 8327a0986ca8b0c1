"""REST: save a scene with its planner settings, and load it back by id."""

from __future__ import annotations

import re
from typing import Any

from fastapi import APIRouter, HTTPException

from pathviz.params import resolve
from pathviz.run import get_planner
from pathviz.scenario import ScenarioError, parse_scenario
from pathviz.web.deps import StoreDep
from pathviz.web.errors import ERROR_RESPONSES
from pathviz.web.planning import InputError
from pathviz.web.schemas import Saved, SaveRequest
from pathviz.web.store import ID_PATTERN

__all__ = ["router", "valid_id"]

router = APIRouter(prefix="/api/scenarios", tags=["scenarios"])
_ID = re.compile(ID_PATTERN)


def valid_id(sid: str) -> bool:
    return bool(_ID.match(sid))


@router.post("", response_model=Saved, status_code=201, responses=ERROR_RESPONSES)
def save_scenario(body: SaveRequest, store: StoreDep) -> Saved:
    """Save a scenario with its planner, params and seed; returns its id and page."""
    try:
        parse_scenario(body.scenario)
        resolve(get_planner(body.planner).params, body.params)
    except ScenarioError as exc:
        raise InputError.from_scenario(exc) from None
    sid = store.save(body.model_dump(mode="json"))
    return Saved(id=sid, url=f"/s/{sid}")


@router.get("/{sid}", response_model=SaveRequest, responses={404: {"description": "Unknown id"}})
def load_scenario(sid: str, store: StoreDep) -> dict[str, Any]:
    """A saved scenario and its settings, as they were saved."""
    body = store.load(sid) if valid_id(sid) else None
    if body is None:
        raise HTTPException(404, f"no saved scenario {sid!r}")
    return body
