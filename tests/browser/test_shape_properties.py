"""Properties of the obstacle tools' shapes and the CSV waypoints, with inputs from hypothesis and
the applet's own modules evaluated in Chromium (static/js/shapes.js, export_csv.js)."""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from .pages import module_applet

pytestmark = pytest.mark.browser

PROPS = settings(max_examples=40, deadline=None,
                 suppress_health_check=[HealthCheck.function_scoped_fixture])
coord = st.floats(-50, 50, allow_nan=False)
point = st.tuples(coord, coord)


@pytest.fixture(scope="module")
def js(chromium: Any, live_server: str) -> Iterator[Any]:
    """`js("shapes.js", "rectangleFrom", a, b)` calls that export of static/js in the page."""
    for a in module_applet(chromium, live_server):
        yield lambda module, fn, *args, page=a.page: page.evaluate(
            "async ([m, f, args]) => (await import(`/static/js/${m}`))[f](...args)",
            [module, fn, list(args)])


def area(pts: list[list[float]]) -> float:
    pairs = zip(pts, pts[1:] + pts[:1], strict=True)
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in pairs) / 2


@PROPS
@given(a=point, b=point)
def test_rectangle_spans_its_corners_counter_clockwise(js: Any, a: tuple, b: tuple) -> None:
    rect = js("shapes.js", "rectangleFrom", a, b)
    w, h = abs(a[0] - b[0]), abs(a[1] - b[1])
    if w <= 1e-9 or h <= 1e-9:
        assert rect is None
        return
    assert len(rect) == 4
    assert area(rect) == pytest.approx(w * h, rel=1e-9)  # positive: counter-clockwise
    corners = {tuple(p) for p in rect}
    assert tuple(a) in corners and tuple(b) in corners


@PROPS
@given(c=point, v=point, sides=st.integers(3, 24))
def test_regular_polygon_is_simple_with_equal_sides(js: Any, c: tuple, v: tuple,
                                                    sides: int) -> None:
    r = math.dist(c, v)
    pts = js("shapes.js", "regularPolygon", c, v, sides)
    if r < 1e-3:
        assert pts is None or len(pts) == sides
        return
    assert len(pts) == sides and pts[0] == list(v)
    assert all(math.dist(p, c) == pytest.approx(r, abs=1e-5) for p in pts)
    edges = [math.dist(p, q) for p, q in zip(pts, pts[1:] + pts[:1], strict=True)]
    assert max(edges) - min(edges) < 1e-5
    assert area(pts) > 0
    assert js("geometry.js", "polygonProblem", pts, True) is None


@PROPS
@given(p=point, step=st.sampled_from([0.1, 0.2, 0.5, 1, 2, 5, 10]))
def test_snapping_lands_on_the_nearest_grid_point(js: Any, p: tuple, step: float) -> None:
    q = js("shapes.js", "snapPoint", p, step)
    assert js("shapes.js", "snapPoint", q, step) == q
    for v, s in zip(p, q, strict=True):
        assert abs(s - v) <= step / 2 + 1e-6
        assert s / step == pytest.approx(round(s / step), abs=1e-6)


segment = st.one_of(
    st.builds(lambda length, d: {"kind": "S", "length": length, "direction": d, "turn": 0.0},
              st.floats(0.01, 8), st.sampled_from([1, -1])),
    st.builds(lambda length, d, k: {"kind": "L" if k > 0 else "R", "length": length,
                                    "direction": d, "turn": d * k * length},
              st.floats(0.01, 8), st.sampled_from([1, -1]),
              st.sampled_from([0.25, -0.25, 1.0, -1.0])),
    st.builds(lambda turn: {"kind": "T", "length": 0.0, "direction": 1, "turn": turn},
              st.floats(-3, 3).filter(lambda t: abs(t) > 1e-3)),
)


@PROPS
@given(start=st.tuples(coord, coord, st.floats(-3.14, 3.14)),
       segs=st.lists(segment, min_size=1, max_size=5), step=st.sampled_from([0.05, 0.1, 0.5]))
def test_waypoints_are_at_most_a_step_apart_from_start_to_end(js: Any, start: tuple, segs: list,
                                                              step: float) -> None:
    end = start
    for seg in segs:
        end = js("localpath.js", "advance", end, seg)
    path = {"start": list(start), "end": end, "segments": segs}
    rows = js("export_csv.js", "waypoints", [path], step)
    assert len(rows) == 1 + sum(max(1, math.ceil(s["length"] / step)) for s in segs)
    assert [rows[0]["x"], rows[0]["y"]] == list(start[:2])
    assert [rows[-1]["x"], rows[-1]["y"]] == end[:2]
    assert rows[-1]["s"] == pytest.approx(sum(s["length"] for s in segs), rel=1e-9, abs=1e-9)
    for p, q in zip(rows, rows[1:], strict=False):
        assert 0 <= q["s"] - p["s"] <= step + 1e-9
        chord = math.dist((p["x"], p["y"]), (q["x"], q["y"]))
        assert chord <= q["s"] - p["s"] + 1e-6  # a chord is no longer than its arc
        assert -math.pi <= q["theta"] < math.pi
    assert [r["segment"] for r in rows[1:]] == sorted(r["segment"] for r in rows[1:])
