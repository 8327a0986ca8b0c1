"""Lessons 5 and 6 (cell decomposition, the Voronoi roadmap): their pages in both languages, their
place before the sampling lessons, and their demos' wiring: every pseudocode line a demo shows is
one its event mapping can name, and the two languages have the same lines and demos."""

from __future__ import annotations

import re
from html.parser import HTMLParser

import pytest
import shapely

from pathviz import collect, load_example, plan
from pathviz.planners import PLANNERS
from pathviz.web.assets import asset_dir
from pathviz.web.lessons import LANGS, LESSONS, find, lesson_url

pytestmark = pytest.mark.timeout(30)

SLUGS = ("cell-decomposition", "voronoi-roadmap")
JS = asset_dir("static") / "js" / "tutorial"
EXERCISES = ("settle", "cell-entered", "cell-state", "retract")


class _Page(HTMLParser):
    """The demos (figure attributes) and pseudocode blocks (ol id -> line ids) of a page."""

    def __init__(self) -> None:
        super().__init__()
        self.demos: list[dict[str, str]] = []
        self.code: dict[str, list[str]] = {}
        self._ol: str | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = {k: v or "" for k, v in attrs}
        if tag == "figure" and "data-demo" in a:
            self.demos.append(a)
        elif tag == "ol" and "pseudocode" in a.get("class", ""):
            self._ol = a["id"]
            self.code[self._ol] = []
        elif tag == "li" and self._ol and "data-line" in a:
            self.code[self._ol].append(a["data-line"])

    def handle_endtag(self, tag: str) -> None:
        if tag == "ol":
            self._ol = None


def _parse(html: str) -> _Page:
    page = _Page()
    page.feed(html)
    return page


def _named_lines(module: str) -> set[str]:
    """Every string literal of a line mapping and of the search table it spreads in."""
    text = (JS / "lines" / f"{module}.js").read_text(encoding="utf-8")
    if "SEARCH_LINES" in text:
        text += (JS / "lessons" / "search_lines.js").read_text(encoding="utf-8")
    return set(re.findall(r'"([a-z-]+)"', text))


def test_the_two_lessons_come_before_the_sampling_planners():
    order = [les.slug for les in LESSONS]
    assert order.index("collision-detection") < order.index("cell-decomposition")
    assert order.index("cell-decomposition") + 1 == order.index("voronoi-roadmap")
    assert order.index("voronoi-roadmap") + 1 == order.index("prm")
    for slug in SLUGS:
        sources = " ".join(find(slug).sources)
        assert "LaValle" in sources and "Choset" in sources and "de Berg" in sources
        assert "Ohnheiser" in sources  # the seed
    assert "3.1.3" in find("voronoi-roadmap").seed_chapter


@pytest.mark.parametrize("slug", SLUGS)
@pytest.mark.parametrize("lang", LANGS)
def test_lesson_page_is_written_in_its_language(client, slug, lang):
    # (hreflang, the language switch and the CSP rules: test_lessons.py, over these pages too)
    r = client.get(lesson_url(slug, lang))
    assert r.status_code == 200 and f'<html lang="{lang}">' in r.text
    body = r.text.split("<main", 1)[1].split('class="sources"', 1)[0]  # sources: as published
    words = set(re.findall(r"[a-zA-Z]+", re.sub(r"<[^>]+>|\$[^$]*\$", " ", body)))
    english, czech = {"the", "and", "of", "which", "is"}, {"je", "se", "nebo", "jsou", "pro"}
    mine, other = (english, czech) if lang == "en" else (czech, english)
    assert mine <= words and not words & other, (words & other, mine - words)


@pytest.mark.parametrize("slug", SLUGS)
@pytest.mark.parametrize("lang", LANGS)
def test_every_line_a_demo_highlights_is_named_by_its_mapping(client, slug, lang):
    page = _parse(client.get(lesson_url(slug, lang)).text)
    assert page.demos
    for demo in page.demos:
        assert demo["data-demo"] == "roadmap" and demo["id"] and demo["aria-label"]
        assert demo["data-planner"] in PLANNERS
        assert demo.get("data-exercise") in EXERCISES
        assert (JS / "lines" / f"{demo['data-lines']}.js").is_file()
        named = _named_lines(demo["data-lines"])
        if "data-pseudocode-more" in demo:  # roadmap.js: the search's lines show as these two
            named |= {"search", "return"}
        for key in ("data-pseudocode", "data-pseudocode-more"):
            if key in demo:
                lines = page.code[demo[key]]
                assert lines and set(lines) <= named, (demo["id"], set(lines) - named)


@pytest.mark.parametrize("slug", SLUGS)
def test_both_languages_have_the_same_demos_and_lines(client, slug):
    en, cs = (_parse(client.get(lesson_url(slug, lang)).text) for lang in ("en", "cs"))
    assert en.code == cs.code
    keep = ("id", "data-demo", "data-scene", "data-planner", "data-params", "data-lines",
            "data-exercise", "data-pseudocode", "data-pseudocode-more", "data-search-switch",
            "data-start", "data-goal")
    assert [{k: d.get(k) for k in keep} for d in en.demos] == \
        [{k: d.get(k) for k in keep} for d in cs.demos]


def _run(planner: str, params: dict[str, object], **moved: list[float]) -> tuple[int, float, float]:
    """Settled vertices, path length and least clearance of a run on open_holonomic."""
    sc = load_example("open_holonomic").model_copy(update=moved)
    run = collect(plan(sc, planner, params, seed=1), keep=True)
    sol = next(e for e in run.events if e.type == "solution")
    walls = shapely.union_all([shapely.Polygon(o) for o in sc.obstacles]
                              + [shapely.box(*sc.bounds).exterior])
    least = min(walls.distance(shapely.Point(p[:2])) for p in sol.poses)
    return sum(e.type == "expand" for e in run.events), sol.length, least


def test_the_figures_the_lessons_quote_are_the_planners():
    dijkstra, astar = (_run("quadtree", {"depth": 5, "search": s}) for s in ("dijkstra", "astar"))
    assert 220 <= dijkstra[0] <= 280 and 90 <= astar[0] <= 130  # "about 250" and "about 110"
    assert dijkstra[1] == pytest.approx(astar[1], rel=1e-9)  # the same length
    ends = {"start": [4.0, 7.0, 0.0], "goal": [26.0, 4.0, 0.0]}
    voronoi, visibility = (_run(p, {}, **ends) for p in ("voronoi", "visibility_graph"))
    assert round(voronoi[1]) == 32 and round(visibility[1]) == 24  # "about 32 m", "about 24 m"
    assert round(voronoi[2], 1) == 1.5 and round(visibility[2], 1) == 0.6


def test_the_applet_links_each_combinatorial_planner_to_its_lesson():
    text = (JS / "learn.js").read_text(encoding="utf-8")
    table = re.search(r"const PLANNER = \{(.*?)\};", text, re.S)
    assert table is not None
    links = dict(re.findall(r'"?([a-z_-]+)"?: "([a-z-]+)"', table.group(1)))
    for planner, slug in (("trapezoid", "cell-decomposition"), ("quadtree", "cell-decomposition"),
                          ("voronoi", "voronoi-roadmap"), ("visibility_graph", "voronoi-roadmap")):
        assert planner in PLANNERS and links[planner] == slug
    assert set(links.values()) <= {les.slug for les in LESSONS}
