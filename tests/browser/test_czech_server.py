"""The server's words on the Czech pages, in Chromium: the Czech applet and every Czech lesson
show none of the server's English texts (descriptions, parameter labels, error reasons), and a
refusal the server writes reaches the page in Czech."""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any

import pytest
from playwright.sync_api import expect

from pathviz.web.catalog import example_infos, model_infos, planner_infos
from pathviz.web.i18n import codes, cs_texts
from pathviz.web.lessons import LESSONS

from .plain_page import module_page

pytestmark = pytest.mark.timeout(240)

TEXT = """() => {
  const out = [document.body.innerText];
  for (const el of document.querySelectorAll("[title], [aria-label], [placeholder], option")) {
    for (const a of ["title", "aria-label", "placeholder"]) out.push(el.getAttribute(a) || "");
    if (el.tagName === "OPTION") out.push(el.textContent);
  }
  return out.join("\\n");
}"""


def english_server_texts() -> list[str]:
    """What the server writes in English: every description, and the fixed words of every
    error reason (the parts between its values, when long enough to mean something)."""
    out = [m.description for m in model_infos()] + [e.description for e in example_infos()]
    for p in planner_infos():
        out += [p.summary, *([p.description] if p.description else []),
                *(q.description for q in p.params)]
    for template in codes.ERRORS.values():
        out += [part.strip() for part in re.split(r"\{\w+\}", template)
                if len(part.strip()) >= 14 and " " in part.strip()]
    return sorted(set(out))


def english_on(page: Any) -> list[str]:
    shown = page.evaluate(TEXT)
    return [text for text in english_server_texts() if text in shown]


@pytest.fixture(scope="module")
def page(chromium: Any, live_server: str) -> Iterator[Any]:
    yield from module_page(chromium, live_server)


def test_the_czech_applet_shows_the_servers_texts_in_czech(page):
    page.goto(page.base + "/cs/")
    page.wait_for_selector("#applet[data-ready=true]")
    assert english_on(page) == []
    titles = page.eval_on_selector_all("#example option[value]:not([value=''])",
                                       "os => os.map(o => o.title)")
    assert titles and all(t in cs_texts.TEXTS.values() for t in titles), titles
    labels = page.eval_on_selector_all("#planner-form .params label",
                                       "ls => ls.map(l => l.textContent)")
    assert labels and all(any(lab.startswith(v) for v in cs_texts.PARAM_LABELS.values())
                          for lab in labels), labels
    # A refusal the server writes: the start placed inside an obstacle.
    page.select_option("#example", "open_holonomic")
    page.click("[data-command=openExample]")
    page.wait_for_function("() => window.pathviz.scenario.name === 'open_holonomic'"
                           " && window.pathviz.validation !== null")
    box = page.evaluate("() => window.pathviz.scenario.obstacles[2]")
    cx, cy = (sum(p[i] for p in box) / len(box) for i in (0, 1))
    page.keyboard.press("s")
    pt = page.evaluate(f"() => window.pathviz.toClient({cx}, {cy})")
    page.mouse.click(pt["x"], pt["y"])
    page.wait_for_function("() => window.pathviz.startFree === false")
    problems = page.locator("#problems")
    expect(problems).to_contain_text("půdorys robota na startu koliduje s překážkou 2")
    assert "collides" not in problems.inner_text()
    assert english_on(page) == []
    socket = page.evaluate("() => import('/static/js/stream.js').then((m) => m.planSocketUrl())")
    assert socket.endswith("/ws/plan?lang=cs")


def test_the_czech_lessons_show_no_english_from_the_server(page):
    for lesson in LESSONS:
        page.goto(f"{page.base}/cs/tutorials/{lesson.slug}")
        page.wait_for_selector("main[data-ready=true]")
        assert english_on(page) == [], lesson.slug
    # The lessons' requests go through the applet's helper: the server answers in Czech.
    refusal = page.evaluate("""() => import('/static/js/tutorial/lessons/teach_api.js')
        .then((m) => m.teachApi.curves('dubins', [0, 0, 0], [1, 0, 0], 0))
        .then(() => null, (e) => e.message)""")
    assert refusal == "radius: musí být větší než 0"
