"""The optimizing planners in the applet: RRT*'s rewiring drawn (no stale edges, the same picture
after seeking), the cost-against-time plot of its improvements, and PRM* and KPIECE run and draw."""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from .conftest import Applet
from .pages import module_applet

pytestmark = [pytest.mark.browser, pytest.mark.timeout(240)]

SHOTS = Path(__file__).resolve().parents[2] / "docs" / "screenshots"

# The edges the event log up to `k` leaves, in the order they were added (a node's edge from its
# parent, replaced by each rewire of that node unless `rewire` is false), against those drawn:
# how many there are and at how many places they differ. Compared in the page: PRM* logs are big.
EDGES = """([k, rewire = true]) => {
    const evs = window.pathviz.events.slice(0, k), at = new Map(), out = [];
    for (const e of evs) {
        if (e.type === "node" && e.path) { at.set(`${e.tree}:${e.id}`, out.length); out.push(e); }
        if (e.type === "edge") out.push(e);
        if (e.type === "rewire" && rewire) out[at.get(`${e.tree}:${e.id}`)] = e;
    }
    const want = out.map((e) => JSON.stringify([e.tree, e.path.start, e.path.end]));
    const got = window.pathviz.edgeItems.map((e) => JSON.stringify([e.tree, e.start, e.end]));
    const differ = want.filter((w, i) => w !== got[i]).length;
    return { drawn: got.length, expected: want.length, differ };
}"""

# Pixels covered in one picture of the edge layer and empty in the other (antialiasing aside).
LAYER_DIFF = """() => {
    const a = window.__layerBefore, b = window.pathviz.layerAlpha();
    let differ = 0, covered = 0;
    for (let i = 0; i < a.length; i++) {
        if (a[i] > 128) covered++;
        if ((a[i] > 128 && b[i] < 16) || (b[i] > 128 && a[i] < 16)) differ++;
    }
    return [differ, covered, a.length === b.length];
}"""


@pytest.fixture(scope="module")
def page(chromium: Any, live_server: str) -> Iterator[Applet]:
    # The guided start stays closed, as after a first visit: the screenshot shows the run.
    yield from module_applet(chromium, live_server,
                             "localStorage.setItem('pathviz.tour.v1', 'done');")


def run(applet: Applet, planner: str, example: str) -> None:
    applet.open_example(example)
    applet.choose_planner(planner)
    applet.set_speed(None)
    applet.command("run")
    applet.wait("p.mode === 'done' && p.layerComplete", timeout=90_000)
    assert applet.get("solved"), applet.get("statusText")


def seek(applet: Applet, k: int) -> None:
    applet.page.locator("#scrub").fill(str(k))
    applet.wait(f"p.applied === {k} && p.layerComplete")


def edges(applet: Applet, k: int, rewire: bool = True) -> dict[str, int]:
    result: dict[str, int] = applet.page.evaluate(EDGES, [k, rewire])
    return result


def plot(applet: Applet) -> dict[str, Any]:
    return applet.page.evaluate("""() => {
        const box = document.getElementById("costplot"), svg = box.querySelector("svg");
        return { hidden: box.hidden, shown: box.checkVisibility(),
                 label: svg.getAttribute("aria-label"), role: svg.getAttribute("role"),
                 text: box.querySelector("[data-stat=best_cost]").textContent,
                 dots: [...svg.querySelectorAll("circle")].map((c) => [+c.getAttribute("cx"),
                                                                      +c.getAttribute("cy")]) };
    }""")


def test_rrt_star_rewires_its_edges_and_plots_the_cost(page):
    run(page, "rrt-star", "open_holonomic")
    types = page.get("events.map((e) => e.type)")
    rewires = [i for i, kind in enumerate(types) if kind == "rewire"]
    improved = page.get("events.filter((e) => e.type === 'improved')")
    assert len(rewires) > 20 and len(improved) >= 2
    nodes = page.get("counts.nodes")
    drawn = page.get("edgeItems")
    assert len(drawn) == nodes - 1  # one edge per node but the root: none left stale
    assert edges(page, len(types)) == {"drawn": nodes - 1, "expected": nodes - 1, "differ": 0}
    assert edges(page, len(types), rewire=False)["differ"] > 20  # rewires replaced edges

    shown = plot(page)
    assert not shown["hidden"] and shown["shown"] and shown["role"] == "img"
    assert len(shown["dots"]) == len(improved)
    xs, ys = zip(*shown["dots"], strict=True)
    assert list(xs) == sorted(xs) and list(ys) == sorted(ys)  # later and cheaper (y points down)
    last = improved[-1]
    assert shown["text"].startswith(f"{last['cost']:.2f} at {last['elapsed_s']:.2f} s")
    assert f"{len(improved)} improvements" in shown["label"]
    assert f"to {last['cost']:.2f} at {last['elapsed_s']:.2f} s" in shown["label"]
    shortcut = page.get("events.find((e) => e.type === 'solution').cost")
    assert shortcut <= last["cost"] + 1e-9  # the returned path is the best one, shortened
    if shortcut < last["cost"] - 1e-9:
        assert shown["text"].endswith(f"; {shortcut:.2f} after shortcutting")

    # The live picture of the layer equals the one rebuilt by seeking back and forth.
    page.page.evaluate("() => { window.__layerBefore = window.pathviz.layerAlpha(); }")
    middle = rewires[len(rewires) // 2] + 1
    seek(page, middle)
    assert edges(page, middle)["differ"] == 0
    assert len(plot(page)["dots"]) == types[:middle].count("improved")
    assert page.get("statusText").startswith("node ") and " rewired: " in page.get("statusText")
    page.screenshot("rrt-star-rewire")  # the latest rewire flashing, its old edge dashed
    seek(page, len(types))
    assert page.get("edgeItems") == drawn
    differ, covered, same_size = page.page.evaluate(LAYER_DIFF)
    assert same_size and covered > 5000
    assert differ <= covered * 0.002, (differ, covered)
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.page.screenshot(path=str(SHOTS / "rrt-star.png"))


def test_prm_star_and_kpiece_run_and_draw(page):
    run(page, "prm-star", "open_holonomic")
    check = edges(page, page.get("received"))
    assert check["differ"] == 0 and check["drawn"] == page.get("counts.edges") > 100
    improved = page.get("events.filter((e) => e.type === 'improved').length")
    assert improved and len(plot(page)["dots"]) == improved

    run(page, "kpiece", "maze_holonomic")
    assert len(page.get("edgeItems")) == page.get("counts.nodes") - 1 > 10
    assert page.get("layerEdges") == 2 * page.get("counts.nodes") - 1  # nodes and edges drawn
    assert plot(page)["hidden"] and not plot(page)["shown"]  # KPIECE sends no improvements


def test_the_plot_and_the_narration_in_czech(page):
    page.open("/cs/")
    page.page.select_option("#example", "open_holonomic")
    page.command("openExample")
    page.wait("p.scenario.name === 'open_holonomic' && p.validation !== null")
    page.choose_planner("rrt-star")
    page.set_speed(None)
    page.command("run")
    page.wait("p.mode === 'done' && p.layerComplete", timeout=90_000)
    assert page.page.locator("#costplot dt").inner_text() == "nejlepší cena cesty"
    shown = plot(page)
    assert shown["shown"] and re.fullmatch(
        r"\d+,\d\d v čase \d+,\d\d s \(zlepšení: \d+\)(; po zkrácení \d+,\d\d)?", shown["text"])
    assert shown["label"].startswith("Cena nejlepší cesty v závislosti na výpočetním čase: ")
    types = page.get("events.map((e) => e.type)")
    seek(page, types.index("rewire") + 1)
    assert re.match(r"uzel \d+ přepojen: přes nového rodiče \d+ ", page.get("statusText"))
    seek(page, types.index("improved") + 1)
    assert page.get("statusText").startswith("cesta zlepšena v iteraci ")
    assert "první cesta" in plot(page)["label"]


# Strictly falling costs at rising computing times, as an anytime planner reports them.
runs = st.lists(st.tuples(st.floats(0.0, 30.0), st.floats(0.01, 1e4)), min_size=1, max_size=30)


@settings(max_examples=40, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(steps=runs, tail=st.floats(0.0, 5.0))
def test_the_step_curve_visits_every_improvement_in_the_plot(page, steps, tail):
    times = sorted(t for t, _ in steps)
    costs = sorted({c for _, c in steps}, reverse=True)[: len(times)]
    times = times[: len(costs)]
    imp = [{"elapsed_s": t, "cost": c} for t, c in zip(times, costs, strict=True)]
    t_end = times[-1] + tail
    out = page.page.evaluate("""async ([imp, tEnd]) => {
        const m = await import("/static/js/costplot.js");
        return { ...m.stepCurve(imp, tEnd), size: m.SIZE };
    }""", [imp, t_end])
    size, dots = out["size"], out["dots"]
    pad, w, h = size["pad"], size["width"], size["height"]
    assert all(pad - 1e-9 <= x <= w - pad + 1e-9 and pad - 1e-9 <= y <= h - pad + 1e-9
               for x, y in dots)
    xs, ys = [x for x, _ in dots], [y for _, y in dots]
    assert xs == sorted(xs)
    assert all(a < b for a, b in zip(ys, ys[1:], strict=False))  # cheaper is lower
    span = max(t_end, times[-1], 1e-9)
    assert all(x == pytest.approx(pad + t / span * (w - 2 * pad), abs=1e-6)
               for x, t in zip(xs, times, strict=True))
    if len(dots) > 1:
        assert ys[0] == pytest.approx(pad) and ys[-1] == pytest.approx(h - pad)
    # The path: from the first improvement, along to each next one's time, down to its cost, and
    # along to the end of the time axis (numbers written to 0.1 px).
    d = out["d"]
    cmds = [(m[0], float(m[1:].split(",")[0])) for m in re.findall(r"[MHV][-\d.,]+", d)]
    want = [("M", xs[0])] + [c for x, y in dots[1:] for c in (("H", x), ("V", y))]
    want.append(("H", w - pad))
    assert [c for c, _ in cmds] == [c for c, _ in want]
    assert all(v == pytest.approx(u, abs=0.051) for (_, v), (_, u) in zip(cmds, want, strict=True))
    assert float(d.split(",")[1].split("H")[0]) == pytest.approx(ys[0], abs=0.051)
