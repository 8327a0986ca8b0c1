"""Every lesson, English and Czech, on a 1280x720 screen and a 1920x1080 projector: nothing
wider than the window, text large enough to read from the back, and each demo's canvas within
the window's width and, with its buttons, within its height."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from pathviz.web.lessons import LESSONS

from .conftest import RESULTS
from .plain_page import module_page

pytestmark = pytest.mark.timeout(300)

SIZES = {"720p": ((1280, 720), 15.0), "1080p": ((1920, 1080), 19.0)}  # and the least text px

MEASURE = """() => {
  const de = document.documentElement, header = document.querySelector(".site-header");
  const prose = document.querySelector("main.lesson section > p");
  return {
    scrollWidth: de.scrollWidth, clientWidth: de.clientWidth, innerHeight: window.innerHeight,
    header: header ? header.getBoundingClientRect().height : 0,
    mainWidth: document.querySelector("main.lesson").getBoundingClientRect().width,
    text: parseFloat(getComputedStyle(prose).fontSize),
    demos: [...document.querySelectorAll("figure.demo")].map((f) => {
      const c = f.querySelector("canvas.demo-canvas").getBoundingClientRect();
      const k = f.querySelector(".demo-controls").getBoundingClientRect();
      return { id: f.id, left: c.left, right: c.right, width: c.width, height: c.height,
               withButtons: k.bottom - c.top };
    }),
  };
}"""


@pytest.fixture(scope="module")
def page(chromium: Any, live_server: str) -> Iterator[Any]:
    yield from module_page(chromium, live_server)


@pytest.mark.parametrize("size", list(SIZES))
def test_every_lesson_fits_the_screen(page, size):
    (width, height), least_text_px = SIZES[size]
    page.set_viewport_size({"width": width, "height": height})
    RESULTS.mkdir(exist_ok=True)
    for lesson in LESSONS:
        for lang in ("en", "cs"):
            where = f"{lesson.slug} ({lang}, {size})"
            page.goto(page.base + (f"/tutorials/{lesson.slug}" if lang == "en"
                                   else f"/{lang}/tutorials/{lesson.slug}"))
            page.wait_for_selector("main[data-ready=true]")
            m = page.evaluate(MEASURE)
            assert m["scrollWidth"] <= m["clientWidth"] == width, where  # no sideways scrolling
            assert m["text"] >= least_text_px, where
            assert m["demos"], where
            for d in m["demos"]:
                assert 0 <= d["left"] and d["right"] <= width, (where, d)
                assert d["width"] >= 0.5 * m["mainWidth"], (where, d)  # a demo, not a stamp
                assert d["withButtons"] <= m["innerHeight"] - m["header"], (where, d)
            if lang == "cs" or lesson.slug in ("prm", "dubins"):
                page.screenshot(path=str(RESULTS / f"lesson-{lesson.slug}-{lang}-{size}.png"))


def test_the_projector_enlarges_text_and_demos(page):
    sizes = {}
    for size, ((width, height), _) in SIZES.items():
        page.set_viewport_size({"width": width, "height": height})
        page.goto(page.base + "/tutorials/prm")
        page.wait_for_selector("main[data-ready=true]")
        sizes[size] = page.evaluate(MEASURE)
    small, large = sizes["720p"], sizes["1080p"]
    assert large["text"] >= 1.2 * small["text"]
    assert large["demos"][0]["height"] >= 1.4 * small["demos"][0]["height"]
    assert large["demos"][0]["width"] >= 1.4 * small["demos"][0]["width"]
