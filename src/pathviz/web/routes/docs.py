"""The interactive API docs at ``/docs``, with Swagger UI served from the package (no CDN)."""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, FastAPI
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles

__all__ = ["router", "mount_assets", "SWAGGER_DIR"]

SWAGGER_DIR = Path(__file__).resolve().parents[1] / "_vendor" / "swagger-ui"
_PREFIX = "/_docs"

router = APIRouter(include_in_schema=False)


@router.get("/docs", response_class=HTMLResponse)
async def swagger_ui() -> HTMLResponse:
    """Swagger UI for /openapi.json."""
    return get_swagger_ui_html(
        openapi_url="/openapi.json", title="pathviz API",
        swagger_js_url=f"{_PREFIX}/swagger-ui-bundle.js",
        swagger_css_url=f"{_PREFIX}/swagger-ui.css",
        swagger_favicon_url=f"{_PREFIX}/favicon-32x32.png")


def mount_assets(app: FastAPI) -> None:
    app.mount(_PREFIX, StaticFiles(directory=SWAGGER_DIR, check_dir=False), name="docs-assets")
