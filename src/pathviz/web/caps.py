"""``GET /api/limits``: what this server accepts, for forms that take their ranges from it.

The planners declare wide ranges (the CLI has no caps); a server caps the budgets further. The
figures come from :func:`pathviz.web.limits.param_caps`, the table that
:func:`~pathviz.web.limits.capped_params` enforces, so what a form shows is what a run may ask for.
"""

from __future__ import annotations

from pydantic import BaseModel, Field

from pathviz.web.limits import param_caps
from pathviz.web.settings import Settings

__all__ = ["LimitsInfo", "limits_info"]


class LimitsInfo(BaseModel):
    """This server's caps."""

    params: dict[str, float | int] = Field(
        description="Largest value of each capped budget parameter in a WebSocket run (/ws/plan)")
    rest_params: dict[str, float | int] = Field(
        description="The same for POST /api/plan, whose time is bounded by the request timeout")
    max_body_bytes: int = Field(description="Largest request body or WebSocket message, bytes")
    request_timeout_s: float = Field(description="Bound on a REST request, s")
    max_runs_per_client: int = Field(description="Runs at once per client address")


def limits_info(settings: Settings) -> LimitsInfo:
    """The caps of ``settings``."""
    return LimitsInfo(params=param_caps(settings),
                      rest_params=param_caps(settings, settings.request_timeout_s),
                      max_body_bytes=settings.max_body_bytes,
                      request_timeout_s=settings.request_timeout_s,
                      max_runs_per_client=settings.max_runs_per_client)
