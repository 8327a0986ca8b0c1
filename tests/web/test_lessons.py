"""The lesson registry and the tutorial pages in English and Czech."""

from __future__ import annotations

import json
import re

import pytest
from fastapi.testclient import TestClient

from pathviz.web.assets import asset_dir
from pathviz.web.lessons import LANGS, LESSONS, find, lesson_url, template_name, written
from pathviz.web.routes.pages import lesson_list

pytestmark = pytest.mark.timeout(30)

SLUGS = ["what-is-planning", "robot-models", "configuration-space", "collision-detection",
         "cell-decomposition", "voronoi-roadmap", "prm", "rrt", "rrt-connect", "est", "dubins",
         "reeds-shepp", "trailer"]
CORE = SLUGS[:4]
CHECKED = [*CORE, "cell-decomposition", "voronoi-roadmap"]  # pages checked for links and CSP


def test_registry_lists_the_lessons_in_order_with_both_languages():
    assert [les.slug for les in LESSONS] == SLUGS
    assert [les.order for les in LESSONS] == list(range(1, len(SLUGS) + 1))
    for les in LESSONS:
        assert set(les.title) == set(les.summary) == set(LANGS)
        assert all(les.title.values()) and all(les.summary.values())
        assert les.seed_chapter and les.sources
    assert find("prm") is LESSONS[6] and find("nope") is None


def test_core_lessons_are_written_in_both_languages(templates_dir):
    for slug in CORE:
        for lang in LANGS:
            assert written(templates_dir, slug, lang), template_name(slug, lang)


def _listed(html: str) -> list[str]:
    return re.findall(r'<li data-slug="([a-z-]+)"', html)


@pytest.mark.parametrize("lang, index", [("en", "/tutorials/"), ("cs", "/cs/tutorials/")])
def test_index_lists_every_lesson_in_order(client, lang, index):
    r = client.get(index)
    assert r.status_code == 200
    assert f'<html lang="{lang}">' in r.text
    assert _listed(r.text) == SLUGS
    for les in LESSONS:
        assert les.title[lang] in r.text
    for slug in CORE:
        assert f'href="{lesson_url(slug, lang)}"' in r.text


def test_unwritten_lessons_are_coming_without_a_link(make_app, templates_dir):
    (templates_dir / template_name("what-is-planning", "cs")).unlink()
    with TestClient(make_app()) as c:
        cs = c.get("/cs/tutorials/").text
        assert 'href="/cs/tutorials/what-is-planning"' not in cs
        assert re.search(r'<li data-slug="what-is-planning" class="coming">', cs)
        assert c.get("/cs/tutorials/what-is-planning").status_code == 404
        en = c.get("/tutorials/what-is-planning")
        assert en.status_code == 200
        assert 'hreflang="cs"' not in en.text  # no translation to link


def test_a_new_template_publishes_its_lesson(make_app, templates_dir):
    for lang in LANGS:  # start from an unwritten lesson, whatever the checkout holds
        (templates_dir / template_name("prm", lang)).unlink(missing_ok=True)
    path = templates_dir / template_name("prm", "en")
    path.write_text('{% extends "tutorials/lesson.html" %}{% block lesson %}<p id="body">roadmaps'
                    "</p>{% endblock %}", encoding="utf-8")
    with TestClient(make_app()) as c:
        assert 'href="/tutorials/prm"' in c.get("/tutorials/").text
        page = c.get("/tutorials/prm")
        assert page.status_code == 200 and '<p id="body">roadmaps</p>' in page.text
        assert "Probabilistic roadmaps (PRM)" in page.text
        assert c.get("/cs/tutorials/prm").status_code == 404


@pytest.mark.parametrize("slug", CHECKED)
@pytest.mark.parametrize("lang", LANGS)
def test_lesson_page_links_its_translation(client, slug, lang):
    r = client.get(lesson_url(slug, lang))
    assert r.status_code == 200
    html = r.text
    assert f'<html lang="{lang}">' in html
    for code in LANGS:
        assert f'<link rel="alternate" hreflang="{code}" href="{lesson_url(slug, code)}">' in html
    assert f'<link rel="alternate" hreflang="x-default" href="{lesson_url(slug, "en")}">' in html
    other = "cs" if lang == "en" else "en"
    assert f'class="lang-switch" href="{lesson_url(slug, other)}"' in html
    assert find(slug).title[lang] in html


@pytest.mark.parametrize("slug", CHECKED)
@pytest.mark.parametrize("lang", LANGS)
def test_lessons_have_no_inline_scripts_or_handlers(client, slug, lang):
    html = client.get(lesson_url(slug, lang)).text
    for tag in re.findall(r"<script\b[^>]*>", html):
        assert "src=" in tag or 'type="application/json"' in tag, tag
    assert not re.search(r"\son[a-z]+\s*=", html)
    assert not re.search(r"\sstyle\s*=", html)
    assert "http://" not in html and "https://" not in html


@pytest.mark.parametrize("path", ["/tutorials/nope", "/cs/tutorials/nope", "/tutorials/index",
                                  "/cs/tutorials/..%2Fapplet", "/de/tutorials/prm"])
def test_unknown_lessons_are_404(client, path):
    assert client.get(path).status_code == 404


def test_lesson_list_marks_what_is_written(templates_dir):
    rows = lesson_list(templates_dir, "cs")
    assert [r["order"] for r in rows] == list(range(1, len(SLUGS) + 1))
    assert rows[0]["url"] == "/cs/tutorials/what-is-planning"
    assert rows[0]["title"] == "Co je plánování cesty"


def test_katex_is_vendored(make_app):
    with TestClient(make_app(static_dir=asset_dir("static"))) as client:
        _katex_files(client)


def _katex_files(client: TestClient) -> None:
    for path in ("katex.min.js", "katex.min.css", "contrib/auto-render.min.js", "LICENSE",
                 "fonts/KaTeX_Main-Regular.woff2"):
        assert client.get(f"/static/vendor/katex/{path}").status_code == 200, path


def test_applet_links_the_written_lessons(client, templates_dir):
    html = client.get("/").text
    assert 'data-learn="robot"' in html and 'data-learn="planner"' in html
    raw = re.search(r'<script type="application/json" id="lesson-titles">(.*?)</script>', html)
    assert raw is not None
    titles = json.loads(raw.group(1))
    assert titles["what-is-planning"] == "What path planning is"
    assert set(titles) == {les.slug for les in LESSONS if written(templates_dir, les.slug, "en")}


def test_applet_in_czech(client, open_scene):
    html = client.get("/cs/").text
    assert '<html lang="cs">' in html
    assert '<link rel="alternate" hreflang="en" href="/">' in html
    assert '<link rel="alternate" hreflang="cs" href="/cs/">' in html
    assert 'class="lang-switch" href="/"' in html
    assert 'href="/cs/tutorials/robot-models"' in html  # the learn links stay in Czech
    sid = client.post("/api/scenarios", json={"scenario": open_scene}).json()["id"]
    saved = client.get(f"/cs/s/{sid}").text
    assert f'data-scenario-id="{sid}"' in saved and f'hreflang="en" href="/s/{sid}"' in saved
    assert client.get("/cs/s/zzzzzzzzzz").status_code == 404
    en = client.get("/").text
    assert '<html lang="en">' in en and 'class="lang-switch" href="/cs/"' in en


def test_czech_pages_link_the_czech_applet(client):
    for path in ("/cs/tutorials/", "/cs/tutorials/what-is-planning", "/cs/"):
        html = client.get(path).text
        assert '<a class="site-name" href="/cs/">' in html, path
    assert '<a class="site-name" href="/">' in client.get("/tutorials/").text
