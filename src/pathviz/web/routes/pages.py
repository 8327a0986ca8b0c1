"""HTML pages: the applet (empty or with a saved scenario) and the tutorials."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from fastapi import APIRouter, Request
from fastapi.responses import HTMLResponse, Response
from fastapi.templating import Jinja2Templates

from pathviz.web.deps import StoreDep, TemplatesDep
from pathviz.web.routes.scenarios import valid_id

__all__ = ["router", "tutorials", "not_found"]

router = APIRouter(include_in_schema=False)

_SLUG = re.compile(r"^[a-z0-9][a-z0-9_-]{0,63}$")
_META = re.compile(r"\{#\s*(title|summary):\s*(.*?)\s*#\}")
_NOT_FOUND = """{% extends "base.html" %}
{% block content %}<main class="not-found"><h1>Not found</h1><p>{{ message }}</p>
<p><a href="/">Open the applet</a></p></main>{% endblock %}"""


def tutorials(folder: Path) -> list[dict[str, str]]:
    """Tutorial pages in ``folder`` (``tutorials/*.html`` but index.html), in file-name order.

    A page names itself with ``{# title: ... #}`` and ``{# summary: ... #}`` comments.
    """
    out = []
    for path in sorted(folder.glob("*.html")):
        slug = path.stem
        if slug == "index" or not _SLUG.match(slug):
            continue
        meta = dict(_META.findall(path.read_text(encoding="utf-8")[:2000]))
        title = meta.get("title") or slug.split("-", 1)[-1].replace("-", " ").capitalize()
        out.append({"slug": slug, "title": title, "summary": meta.get("summary", ""),
                    "url": f"/tutorials/{slug}"})
    return out


def not_found(request: Request, templates: Jinja2Templates, message: str) -> Response:
    html = templates.env.from_string(_NOT_FOUND).render(
        request=request, title="Not found - pathviz", message=message)
    return HTMLResponse(html, status_code=404)


def _page(request: Request, templates: Jinja2Templates, name: str, **context: Any) -> Response:
    return templates.TemplateResponse(request, name, context)


@router.get("/", response_class=HTMLResponse)
def applet(request: Request, templates: TemplatesDep) -> Response:
    """The applet with an empty scene."""
    return _page(request, templates, "applet.html", title="pathviz", scenario_id=None)


@router.get("/s/{sid}", response_class=HTMLResponse)
def saved_applet(sid: str, request: Request, templates: TemplatesDep, store: StoreDep) -> Response:
    """The applet opening a saved scenario."""
    if not valid_id(sid) or store.load(sid) is None:
        return not_found(request, templates, f"There is no saved scenario {sid!r}.")
    return _page(request, templates, "applet.html", title=f"pathviz - {sid}", scenario_id=sid)


def _tutorial_dir(request: Request) -> Path:
    return Path(request.app.state.templates_dir) / "tutorials"


@router.get("/tutorials/", response_class=HTMLResponse)
def tutorial_index(request: Request, templates: TemplatesDep) -> Response:
    """The list of tutorials."""
    pages = tutorials(_tutorial_dir(request))
    return _page(request, templates, "tutorials/index.html", title="Tutorials - pathviz",
                 tutorials=pages)


@router.get("/tutorials/{slug}", response_class=HTMLResponse)
def tutorial(slug: str, request: Request, templates: TemplatesDep) -> Response:
    """One tutorial page."""
    found = {t["slug"]: t for t in tutorials(_tutorial_dir(request))} if _SLUG.match(slug) else {}
    if slug not in found:
        return not_found(request, templates, f"There is no tutorial {slug!r}.")
    page = found[slug]
    return _page(request, templates, f"tutorials/{slug}.html", title=f"{page['title']} - pathviz",
                 tutorial=page, tutorials=list(found.values()))
