"""WebSocket ``/ws/plan``: stream a planner's events as it runs (see docs/protocol.md)."""

from __future__ import annotations

from fastapi import APIRouter, WebSocket

from pathviz.web.deps import ClientDep, GateDep, LimiterDep, SettingsDep
from pathviz.web.session import StreamSession

__all__ = ["router"]

router = APIRouter()


@router.websocket("/ws/plan")
async def ws_plan(websocket: WebSocket, settings: SettingsDep, limiter: LimiterDep,
                  gate: GateDep, client: ClientDep) -> None:
    """Plan, pause, resume, step, change speed and cancel over one socket."""
    await StreamSession(websocket, settings, limiter, client, gate).serve()
