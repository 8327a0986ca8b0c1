"""``GET /metrics``: the server's load in the Prometheus text format (web/metrics.py)."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import Response
from prometheus_client import CONTENT_TYPE_LATEST

from pathviz.web.metrics import Metrics

__all__ = ["router"]

router = APIRouter(tags=["admin"])


@router.get("/metrics", response_class=Response,
            responses={200: {"content": {CONTENT_TYPE_LATEST: {}},
                             "description": "Prometheus text exposition format"}})
async def get_metrics(request: Request) -> Response:
    """Runs running and queued, workers busy and idle, events delivered, run durations and
    refused requests, for Prometheus to scrape."""
    metrics: Metrics = request.app.state.metrics
    return Response(metrics.text(), media_type=CONTENT_TYPE_LATEST)
