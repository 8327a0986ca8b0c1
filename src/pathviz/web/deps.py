"""Annotated dependency aliases for the handlers."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends
from fastapi.templating import Jinja2Templates
from starlette.requests import HTTPConnection

from pathviz.web.compute import Compute
from pathviz.web.gate import ComputeGate
from pathviz.web.limits import RunLimiter
from pathviz.web.settings import Settings, get_settings
from pathviz.web.store import ScenarioStore

__all__ = ["SettingsDep", "StoreDep", "TemplatesDep", "LimiterDep", "ClientDep", "GateDep",
           "ComputeDep"]


def get_store(conn: HTTPConnection) -> ScenarioStore:
    store: ScenarioStore = conn.app.state.store
    return store


def get_templates(conn: HTTPConnection) -> Jinja2Templates:
    templates: Jinja2Templates = conn.app.state.templates
    return templates


def get_limiter(conn: HTTPConnection) -> RunLimiter:
    limiter: RunLimiter = conn.app.state.limiter
    return limiter


def get_gate(conn: HTTPConnection) -> ComputeGate:
    gate: ComputeGate = conn.app.state.gate
    return gate


def get_compute(conn: HTTPConnection) -> Compute:
    compute: Compute = conn.app.state.compute
    return compute


def get_client(conn: HTTPConnection) -> str:
    """The client's address (runs are limited per address)."""
    return conn.client.host if conn.client else "unknown"


SettingsDep = Annotated[Settings, Depends(get_settings)]
StoreDep = Annotated[ScenarioStore, Depends(get_store)]
TemplatesDep = Annotated[Jinja2Templates, Depends(get_templates)]
LimiterDep = Annotated[RunLimiter, Depends(get_limiter)]
ClientDep = Annotated[str, Depends(get_client)]
GateDep = Annotated[ComputeGate, Depends(get_gate)]
ComputeDep = Annotated[Compute, Depends(get_compute)]
