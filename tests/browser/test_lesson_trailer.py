"""The trailer lesson in Chromium: the student drives the truck through the UI (buttons and
keys), the hitch gauge and its ARIA value follow the demo, reversing grows the hitch angle and
forwards shrinks it, the motion matches an independent RK4 integration, the predict exercise is
scored, and the rig jack-knifes at the limit. One page for the module, reset before each test."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from .conftest import VIEWPORT
from .test_lessons_core import Lesson, reference_drive, url_of

pytestmark = pytest.mark.timeout(90)

DEMO = "demo-trailer-drive"
SHOTS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"
START = [10.0, 14.0, 0.0, 0.15]
DT = 0.05
STEP = 10  # time steps of one press of Step (0.5 s)


@pytest.fixture(scope="module")
def lesson(chromium: Any, live_server: str) -> Iterator[Lesson]:
    ctx = chromium.new_context(viewport=VIEWPORT)
    ctx.set_default_timeout(15_000)
    les = Lesson(ctx.new_page(), live_server).open(url_of("trailer", "en"))
    les.wait_state(DEMO, "idle")
    yield les
    les.clean()
    ctx.close()


@pytest.fixture()
def demo(lesson: Lesson) -> Lesson:
    """The demo reset: at the start pose, in reverse, wheels straight, nothing asked."""
    lesson.click(DEMO, "demo-reset")
    lesson.wait_state(DEMO, "idle")
    lesson.page.click(f"#{DEMO} .trailer-straight")
    return lesson


def hitch(les: Lesson) -> float:
    return float(les.page.get_attribute(f"#{DEMO}", "data-hitch") or "nan")


def gauge(les: Lesson) -> dict[str, str | None]:
    g = les.page.locator(f"#{DEMO} [role=meter]")
    return {k: g.get_attribute(k) for k in
            ("aria-valuenow", "aria-valuemin", "aria-valuemax", "aria-valuetext", "data-state")}


def step(les: Lesson, times: int = 1) -> None:
    before = int(les.page.get_attribute(f"#{DEMO}", "data-steps") or 0)
    for _ in range(times):
        les.click(DEMO, "demo-step")
    les.page.wait_for_selector(f"#{DEMO}[data-steps='{before + STEP * times}'], "
                               f"#{DEMO}[data-state=done]")


def wait_gauge(les: Lesson) -> None:
    """The gauge is redrawn with the picture: wait until it shows the demo's hitch angle."""
    les.page.wait_for_function(
        """(id) => { const el = document.getElementById(id);
             const g = el.querySelector('[role=meter]');
             return Math.abs(Number(g.getAttribute('aria-valuenow'))
                             - Number(el.dataset.hitch) * 180 / Math.PI) < 0.051; }""", arg=DEMO)


def test_the_page_loads_with_formulas_in_both_languages(lesson):
    page = lesson.page
    assert page.locator("main .katex").count() > 0
    assert page.locator("main .katex-error").count() == 0
    cs = lesson.page.context.new_page()
    try:
        cs.goto(lesson.base + url_of("trailer", "cs"))
        cs.wait_for_selector("main[data-ready=true]")
        assert cs.get_attribute("html", "lang") == "cs"
        assert cs.evaluate("() => window.pathvizLessons.errors") == []
        assert "Couvat" in cs.text_content(f"#{DEMO} .trailer-reverse")
        assert cs.get_attribute(f"#{DEMO} [role=meter]", "aria-valuetext").startswith("úhel závěsu")
    finally:
        cs.close()


def test_reversing_grows_the_hitch_and_the_gauge_follows(demo):
    assert demo.page.get_attribute(f"#{DEMO} .trailer-reverse", "aria-pressed") == "true"
    g0 = gauge(demo)
    assert g0["aria-valuemin"] == "-60.2" and g0["aria-valuemax"] == "60.2"  # 1.05 rad
    assert float(g0["aria-valuenow"]) == pytest.approx(math.degrees(START[3]), abs=0.05)
    seen = [abs(hitch(demo))]
    for _ in range(3):
        step(demo)
        wait_gauge(demo)
        seen.append(abs(hitch(demo)))
    assert seen == sorted(seen) and seen[-1] > 1.5 * seen[0]  # reverse: it diverges
    assert "grows" in demo.page.text_content(f"#{DEMO} .narration")
    now = gauge(demo)
    deg = float(now["aria-valuenow"] or "nan")
    assert now["aria-valuetext"] == f"hitch angle {deg:.1f}°, jack-knife limit ±60°"


def test_forwards_the_hitch_settles(demo):
    demo.page.locator(f"#{DEMO} canvas.demo-canvas").focus()
    demo.page.keyboard.press("ArrowUp")  # forwards
    assert demo.page.get_attribute(f"#{DEMO} .trailer-forward", "aria-pressed") == "true"
    seen = [abs(hitch(demo))]
    for _ in range(3):
        step(demo)
        seen.append(abs(hitch(demo)))
    assert seen == sorted(seen, reverse=True) and seen[-1] < 0.7 * seen[0]
    wait_gauge(demo)


def test_the_drive_matches_an_independent_integration(demo):
    """Gear and steering changed through keys and buttons; every pose against RK4 in Python."""
    keys = demo.page.keyboard
    demo.page.locator(f"#{DEMO} canvas.demo-canvas").focus()
    plan: list[tuple[str, ...]] = [(), ("a", "a", "a"), ("ArrowUp", "d", "d", "d", "d", "d"),
                                   ("ArrowDown", "s")]
    for presses in plan:
        for k in presses:
            keys.press(k)
        step(demo)
    log = demo.demo(DEMO, "d.log")
    poses = demo.demo(DEMO, "d.poses")
    params = {"wheelbase": 2.6, "hitch_offset": 1.0, "hitch_length": 3.0}
    assert len(log) == STEP * len(plan) and len(poses) == len(log) + 1
    # The controls the keys set: reverse straight; 15 degrees left; forwards 10 right; reverse.
    phis = [0, 15, -10, 0]
    speeds = [-1, -1, 1, -1]
    q = START
    for k, (v, phi) in enumerate(zip(speeds, phis, strict=True)):
        u = {"v": float(v), "phi": math.radians(phi)}
        for c in log[k * STEP:(k + 1) * STEP]:
            assert c["v"] == pytest.approx(u["v"]) and c["phi"] == pytest.approx(u["phi"])
        want = reference_drive("trailer", q, u, params, DT, STEP)
        got = poses[k * STEP:(k + 1) * STEP + 1]
        for w, g in zip(want, got, strict=True):
            assert g == pytest.approx(w, abs=1e-6)
        q = got[-1]


def test_predict_whether_reversing_grows_the_hitch(demo):
    for attempt in ("right", "wrong"):
        pose = demo.demo(DEMO, "d.poses[d.poses.length - 1]")
        phi = math.radians(float(demo.page.get_attribute(f"#{DEMO}", "data-phi") or 0))
        params = {"wheelbase": 2.6, "hitch_offset": 1.0, "hitch_length": 3.0}
        ahead = reference_drive("trailer", pose, {"v": -1.0, "phi": phi}, params, DT, 20)[-1]
        truth = "grow" if abs(ahead[3]) > abs(pose[3]) else "shrink"
        pick = truth if attempt == "right" else {"grow": "shrink", "shrink": "grow"}[truth]
        demo.click(DEMO, "demo-predict")
        demo.page.wait_for_selector(f"#{DEMO} .predict[data-state=asking]")
        demo.page.click(f"#{DEMO} .predict-choice[data-choice={pick}]")
        assert demo.result(DEMO) == attempt
        assert hitch(demo) == pytest.approx(ahead[3], abs=1e-6)  # it did reverse for 1 s
        demo.page.click(f"#{DEMO} .trailer-left")  # another steering for the second question


def test_reversing_on_jack_knifes_at_the_limit(demo):
    demo.page.locator(f"#{DEMO} canvas.demo-canvas").focus()
    for _ in range(14):
        demo.page.keyboard.press("n")
        if demo.state(DEMO) == "done":
            break
    demo.wait_state(DEMO, "done")
    assert "Jack-knifed" in demo.page.text_content(f"#{DEMO} .narration")
    assert abs(hitch(demo)) >= 1.05
    wait_gauge(demo)
    assert gauge(demo)["data-state"] == "limit"
    assert "at the jack-knife limit" in (gauge(demo)["aria-valuetext"] or "")
    assert demo.page.is_disabled(f"#{DEMO} .demo-step")
    SHOTS.mkdir(parents=True, exist_ok=True)
    demo.page.locator(f"#{DEMO}").screenshot(path=str(SHOTS / "lesson-trailer-en.png"))


def test_the_planner_demo_streams_the_search_with_the_hitch_of_each_node(lesson):
    plan = "demo-trailer-plan"
    page = lesson.page
    lesson.click(plan, "demo-reset")
    lesson.wait_state(plan, "idle")
    assert lesson.current_line("alg-trailer-rrt") == []
    lines = []
    for _ in range(6):
        before = int(page.get_attribute(f"#{plan}", "data-steps") or 0)
        lesson.click(plan, "demo-step")
        page.wait_for_selector(f"#{plan}:not([data-steps='{before}'])", timeout=30_000)
        lines.append(lesson.current_line("alg-trailer-rrt"))
        last = lesson.demo(plan, "d.sr.run.events.slice(0, d.sr.run.cursor)"
                                 ".filter((e) => e.type === 'node').pop().pose")
        shown = float(page.get_attribute(f"#{plan}", "data-hitch") or "nan")
        assert shown == pytest.approx(last[3])
        now = float(page.get_attribute(f"#{plan} [role=meter]", "aria-valuenow") or "nan")
        assert now == pytest.approx(math.degrees(last[3]), abs=0.051)
    # the root, a sample, then the random arc towards it: kept (a node) or rejected
    assert lines[0] == ["init"] and lines[1] == ["sample"]
    assert all(line in (["sample"], ["check"], ["add"]) for line in lines[2:])
    assert ["add"] in lines[2:] or ["check"] in lines[2:]
    toggle = page.locator(f"#{plan} .trailer-nodes")
    assert toggle.get_attribute("aria-pressed") == "false"
    toggle.click()
    assert toggle.get_attribute("aria-pressed") == "true"
    assert lesson.demo(plan, "d.sr.state.overlays.trailers") is True
    toggle.click()
    assert lesson.demo(plan, "d.sr.state.overlays.trailers") is False
