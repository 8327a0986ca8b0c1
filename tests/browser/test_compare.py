"""The comparison page in a real browser, reached from the applet's button with the scene at hand:
planners picked by mouse and keyboard, run side by side (each panel streamed and drawn), a
5-seed comparison whose box plots are drawn and whose CSV download is parsed and checked against
the page's figures and the server's statistics. One page for the module, in test order."""

from __future__ import annotations

import csv
import io
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from pathviz.compare import five_numbers

from .conftest import Applet
from .pages import module_applet

pytestmark = pytest.mark.browser

SHOTS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"
SCENE = "maze_holonomic"
SEED = 3
PICKED = ["rrt", "rrt-connect", "est"]
WATCH = """window.__violations = [];
document.addEventListener("securitypolicyviolation", (e) => window.__violations.push(
  `${e.effectiveDirective} blocked ${e.blockedURI || "inline"}`
  + ` at ${e.sourceFile}:${e.lineNumber}`));
"""


def cmp(a: Applet, expr: str) -> Any:
    return a.page.evaluate(f"() => window.pathvizCompare.{expr}")


def wait(a: Applet, condition: str, timeout: float = 60_000) -> None:
    try:
        a.page.wait_for_function(
            f"() => {{ const c = window.pathvizCompare; return {condition}; }}", timeout=timeout)
    except Exception as exc:
        state = a.page.evaluate("() => window.pathvizCompare && {panels: pathvizCompare.panels, "
                                "status: document.getElementById('many-status').textContent}")
        raise AssertionError(f"timed out waiting for {condition}; page: {state}") from exc


@pytest.fixture(scope="module")
def page(chromium: Any, live_server: str) -> Iterator[Applet]:
    """The applet with the maze example and seed 3, then the comparison page from its button."""
    for a in module_applet(chromium, live_server):
        a.open_example(SCENE)
        a.set_param("seed", SEED)
        a.wait(f"p.settings.seed === {SEED}")
        a.page.context.add_init_script(WATCH)  # Content-Security-Policy refusals, from here on
        a.command("compare")
        a.page.wait_for_selector("#compare[data-ready=true]")
        yield a


def test_the_page_opens_with_the_applets_scene_and_seed(page: Applet) -> None:
    assert page.page.url.startswith(page.base + "/compare#")
    assert cmp(page, "source") == "link"
    assert cmp(page, "scenario.name") == SCENE
    assert page.page.input_value("#seed") == str(SEED)
    assert SCENE in page.page.text_content("#scene-summary")
    assert page.page.get_attribute("html", "lang") == "en"
    # the applet's planner and one other are checked to begin with
    assert "rrt-connect" in cmp(page, "picked") and len(cmp(page, "picked")) == 2


def test_one_planner_is_refused_with_the_reason(page: Applet) -> None:
    p = page.page
    for name in cmp(page, "picked"):
        if name != "rrt-connect":
            p.uncheck(f"#planner-picks input[value='{name}']")
    p.click("#run-side")
    assert p.is_visible("#choice-problem")
    assert "Pick 2 to 4 planners" in p.text_content("#choice-problem")
    assert p.get_attribute("#planner-picks input[value='rrt']", "aria-invalid") == "true"
    assert cmp(page, "panels") == []


def test_planners_run_side_by_side_each_streamed_and_drawn(page: Applet) -> None:
    p = page.page
    p.check("#planner-picks input[value='rrt']")  # by mouse
    p.focus("#planner-picks input[value='est']")  # by keyboard
    p.keyboard.press("Space")
    assert sorted(cmp(page, "picked")) == sorted(PICKED)
    p.select_option("#speed", "max")
    p.focus("#seed")
    p.keyboard.press("Enter")  # Enter in the form runs side by side
    wait(page, "c.panels.length === 3 && !c.sideRunning")
    panels = cmp(page, "panels")
    assert [x["planner"] for x in panels] == ["rrt", "rrt-connect", "est"]
    for x in panels:
        assert x["seed"] == SEED
        assert x["state"] == "solved", x
        assert x["received"] > 10 and not x["stats"]["checks_estimated"], x
    assert p.locator("#split figure.panel[data-state=solved]").count() == 3
    assert p.locator("#legend > span").count() == 6
    assert "solved" in p.get_attribute("#split figure[data-planner=est] canvas", "aria-label")
    # each canvas shows its own tree (the start tree's blue) and path (black)
    painted = p.evaluate("""() => [...document.querySelectorAll('#split canvas')].map((c) => {
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let blue = 0, black = 0;
        for (let i = 0; i < d.length; i += 4) {
          if (Math.abs(d[i] - 0) + Math.abs(d[i + 1] - 114) + Math.abs(d[i + 2] - 178) < 40) blue++;
          if (d[i] + d[i + 1] + d[i + 2] < 15) black++;
        }
        return [blue, black];
      })""")
    assert all(blue > 50 and black > 50 for blue, black in painted), painted


def test_five_seeds_give_box_plots_and_a_csv_of_the_runs(page: Applet) -> None:
    p = page.page
    p.fill("#seed-count", "5")
    p.click("#run-many")
    wait(page, "!c.manyRunning && c.rows.length > 0", timeout=120_000)
    assert "15 runs: seeds 3 to 7" in p.text_content("#many-status")
    assert p.get_attribute("#many-progress", "value") == "15"
    # four plots: success bars and three box plots, one box per planner
    assert p.locator("#plots svg.plot").count() == 4
    assert p.locator("#plots svg g.box").count() == 9
    assert p.locator("#plots svg g.bar").count() == 3
    assert p.locator("#summary tbody tr").count() == 3

    with p.expect_download() as info:
        p.click("#csv")
    d = info.value
    assert d.suggested_filename == f"{SCENE}-compare.csv"
    rows = list(csv.DictReader(io.StringIO(Path(d.path()).read_text(encoding="utf-8"))))
    assert [(r["planner"], int(r["seed"])) for r in rows] == [
        (name, s) for name in PICKED for s in range(SEED, SEED + 5)]
    shown = cmp(page, "rows")
    assert len(rows) == len(shown) == 15
    for got, want in zip(rows, shown, strict=True):
        assert set(got) == set(want)
        for k, v in want.items():
            assert _same(got[k], v), (k, got[k], v)

    # the side-by-side run with seed 3 is the first many-seed run of each planner
    panels = {x["planner"]: x["stats"] for x in cmp(page, "panels")}
    for r in rows:
        if int(r["seed"]) == SEED:
            s = panels[r["planner"]]
            assert (int(r["nodes"]), int(r["collision_checks"])) == (s["nodes"],
                                                                     s["collision_checks"])
            assert float(r["path_length"]) == pytest.approx(s["path_length"], rel=1e-12)

    # each box's median is the median of the CSV's figures
    for name in PICKED:
        mine = [r for r in rows if r["planner"] == name]
        checks = five_numbers(float(r["collision_checks"]) for r in mine)
        medians = [float(v) for v in p.eval_on_selector_all(
            f"#plots g.box[data-planner='{name}']", "els => els.map(e => e.dataset.median)")]
        assert checks is not None and medians[2] == pytest.approx(checks["median"])
    # the runs, plots and download broke no rule of the Content-Security-Policy
    assert p.evaluate("() => window.__violations") == []
    SHOTS.mkdir(parents=True, exist_ok=True)
    p.screenshot(path=str(SHOTS / "compare.png"), full_page=True)


def test_stop_ends_both_kinds_of_run(page: Applet) -> None:
    p = page.page
    p.select_option("#speed", "50")
    p.click("#run-side")
    wait(page, "c.sideRunning && c.panels.every(x => x.received > 0)")
    p.click("#stop-side")
    wait(page, "!c.sideRunning")
    assert {x["state"] for x in cmp(page, "panels")} == {"stopped"}
    assert p.is_disabled("#stop-side") and p.is_enabled("#run-side")

    p.fill("#seed-count", "50")
    p.click("#run-many")
    wait(page, "c.manyRunning")
    p.click("#stop-many")  # takes effect after the request in flight (5 seeds)
    wait(page, "!c.manyRunning")
    done = len(cmp(page, "rows"))
    assert 0 < done < 150 and done % 5 == 0
    assert f"Stopped after {done} runs (on request)" in p.text_content("#many-status")
    assert p.locator("#plots g.bar").count() == 3


def _same(cell: str, value: Any) -> bool:
    """A CSV cell holds the page's value: empty for none, true/false, the number, the text."""
    if value is None:
        return cell == ""
    if isinstance(value, bool):
        return cell == ("true" if value else "false")
    if isinstance(value, int | float):
        return float(cell) == value
    return cell == value


def test_the_czech_page(page: Applet) -> None:
    p = page.page
    p.click("a.lang-switch[hreflang=cs]")
    p.wait_for_selector("#compare[data-ready=true]")
    assert p.url.endswith("/cs/compare")
    assert p.get_attribute("html", "lang") == "cs"
    assert p.text_content("h1") == "Porovnání plánovačů"
    assert p.text_content("#run-side") == "▶ Spustit vedle sebe"
    assert p.text_content("#back") == "Zpět do appletu"
    assert "startovní strom" in p.text_content("#legend")
    assert cmp(page, "source") == "session"  # the applet's saved scene, without the link
    assert cmp(page, "scenario.name") == SCENE
