"""The SVG of ``pathviz plan --svg`` read back as XML: every drawn motion checked against the run.

The expected drawing is computed here from the run's events: each segment's ends by the
textbook integration of ``helpers.integrate``, cusps from the segments' driving directions. The
legend (the elements outside the scene's flipped group) shows a dashed line and a ring of its
own, so only the scene group is searched.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest

from helpers import integrate
from pathviz.cli import main
from pathviz.events import EdgeAdded, NodeAdded
from pathviz.run import collect, plan
from pathviz.scenario import load_example

NS = {"svg": "http://www.w3.org/2000/svg"}
TREE = {0: "#0072B2", 1: "#E69F00", 2: "#009E73"}  # start tree, goal tree, roadmap
PATH, START, GOAL = "#D55E00", "#0072B2", "#E69F00"
TOL = 2e-3  # coordinates are written with 3 decimals
LIMIT = 120.0


def draw(tmp_path, example: str, planner: str, seed: int) -> tuple[ET.Element, ET.Element, Any]:
    """The SVG the CLI writes (root and scene group) and the same run from the library."""
    out = tmp_path / f"{example}-{planner}-{seed}.svg"
    # The longest time limit: a first run also compiles the numba kernels.
    assert main(["plan", example, "--planner", planner, "--seed", str(seed), "--set",
                 f"time_limit={LIMIT}", "--svg", str(out)]) == 0
    root = ET.fromstring(out.read_text(encoding="utf-8"))
    scene = root.find("svg:g[@transform='scale(1,-1)']", NS)
    assert scene is not None
    run = collect(plan(load_example(example), planner, {"time_limit": LIMIT}, seed), keep=True)
    return root, scene, run


def points(el: ET.Element) -> np.ndarray:
    return np.array([[float(v) for v in p.split(",")] for p in el.get("points", "").split()])


def dashed(el: ET.Element) -> bool:
    return el.get("stroke-dasharray") is not None


def segment_ends(path) -> list[tuple[np.ndarray, np.ndarray, int, float]]:  # type: ignore[no-untyped-def]
    """Per segment: start and end position, driving direction and length."""
    pose, out = np.array(path.start[:3], dtype=float), []
    for seg in path.segments:
        end = integrate(SimpleNamespace(start=pose, segments=(seg,)))
        out.append((pose[:2], end[:2], seg.direction, seg.length))
        pose = end
    assert np.allclose(pose[:2], path.end[:2], atol=1e-6)  # the pieces join up to the end
    return out


def expected_cusps(paths) -> list[np.ndarray]:  # type: ignore[no-untyped-def]
    """Where the driving direction changes (within a local path or where two meet); turns on
    the spot have no driving direction."""
    moving = [(d, b) for p in paths for _, b, d, length in segment_ends(p) if length > 0]
    return [b for (d0, b), (d1, _) in zip(moving, moving[1:], strict=False) if d0 != d1]


def check_motions(scene: ET.Element, run: Any) -> list[tuple[str, bool]]:
    """Every stroked polyline of the scene is one segment (tree first, the solution on top), in
    the colour of its tree, dashed exactly when the segment is driven in reverse."""
    drawn = [el for el in scene.findall("svg:polyline", NS) if el.get("fill") == "none"]
    want: list[tuple[str, Any]] = []
    for ev in run.events:
        if isinstance(ev, NodeAdded | EdgeAdded) and ev.path is not None:
            want += [(TREE[int(ev.tree)], s) for s in segment_ends(ev.path)]
    want += [(START, "heading"), (GOAL, "heading")]
    want += [(PATH, s) for p in run.solution.paths for s in segment_ends(p)]
    assert len(drawn) == len(want)
    seen = []
    for el, (colour, seg) in zip(drawn, want, strict=True):
        assert el.get("stroke") == colour
        if seg == "heading":
            assert not dashed(el)
            continue
        a, b, direction, _ = seg
        pts = points(el)
        assert np.allclose(pts[0], a, atol=TOL) and np.allclose(pts[-1], b, atol=TOL)
        assert dashed(el) == (direction < 0), (colour, a, b, direction)
        seen.append((colour, dashed(el)))
    return seen


def check_cusps(scene: ET.Element, run: Any) -> int:
    rings = [(float(c.get("cx", "nan")), float(c.get("cy", "nan")))
             for c in scene.findall("svg:circle", NS)
             if c.get("fill") == "none" and c.get("stroke") == "#000"]
    want = expected_cusps(run.solution.paths)
    assert len(rings) == len(want)
    assert np.allclose(sorted(rings), sorted(map(tuple, want)), atol=TOL)
    return len(want)


def check_headings(scene: ET.Element, scenario: Any) -> None:
    """A line from the start (goal) position along its heading, out of the footprint, with a dot
    at its tip."""
    lines = [el for el in scene.findall("svg:polyline", NS) if el.get("fill") == "none"]
    dots = [(float(c.get("cx", "nan")), float(c.get("cy", "nan")), c.get("fill"))
            for c in scene.findall("svg:circle", NS)]
    reach = max(math.hypot(x, y) for x, y in scenario.robot.footprint)
    for pose, colour in ((scenario.start, START), (scenario.goal, GOAL)):
        marks = [points(el) for el in lines if el.get("stroke") == colour
                 and len(points(el)) == 2 and np.allclose(points(el)[0], pose[:2], atol=TOL)
                 and math.dist(*points(el)) > reach]
        assert len(marks) == 1, (colour, len(marks))
        (x0, y0), (x1, y1) = marks[0]
        off = math.atan2(y1 - y0, x1 - x0) - pose[2]
        assert abs(math.atan2(math.sin(off), math.cos(off))) < 0.01
        assert any(math.dist((x, y), (x1, y1)) < TOL and f == colour for x, y, f in dots)


def legend(root: ET.Element) -> list[ET.Element]:
    return [el for child in root if child.tag != f"{{{NS['svg']}}}g"
            for el in child.iter()]


def test_the_legend_has_its_own_dash_and_ring_outside_the_scene(tmp_path):
    root, scene, _ = draw(tmp_path, "open_dubins", "rrt-connect", 1)
    keys = legend(root)
    assert sum(dashed(el) for el in keys) == 1  # the "reverse" key
    assert sum(el.tag.endswith("circle") and el.get("fill") == "none" for el in keys) == 1
    assert not [el for el in scene.iter() if dashed(el)]  # a Dubins car never reverses


@pytest.mark.parametrize(("example", "planner", "seed"), [
    ("parallel_parking_reeds_shepp", "rrt-connect", 2),
    ("maze_reeds_shepp", "prm", 1),
    ("maze_reeds_shepp", "est", 2),
])
def test_reeds_shepp_reverse_segments_are_dashed_and_cusps_ringed(tmp_path, example, planner,
                                                                   seed):
    _, scene, run = draw(tmp_path, example, planner, seed)
    seen = check_motions(scene, run)
    path = [d for c, d in seen if c == PATH]
    assert any(path) and not all(path)  # the solution drives both ways
    assert any(d for c, d in seen if c != PATH)  # so do the tree's motions
    assert check_cusps(scene, run) >= 2
    check_headings(scene, load_example(example))


@pytest.mark.parametrize(("planner", "seed"), [("rrt", 1), ("prm", 0), ("est", 2)])
def test_diff_drive_turns_on_the_spot_are_not_cusps(tmp_path, planner, seed):
    """The straight part may be reversed; the spins around it have no driving direction."""
    _, scene, run = draw(tmp_path, "maze_diff_drive", planner, seed)
    seen = check_motions(scene, run)
    assert any(d for _, d in seen)
    assert check_cusps(scene, run) >= 1
    check_headings(scene, load_example("maze_diff_drive"))


@pytest.mark.parametrize(("example", "planner"), [("open_dubins", "rrt"),
                                                  ("open_holonomic", "rrt-connect")])
def test_forward_only_runs_have_no_dashes_and_no_rings(tmp_path, example, planner):
    _, scene, run = draw(tmp_path, example, planner, 3)
    seen = check_motions(scene, run)
    assert seen and not any(d for _, d in seen)
    assert check_cusps(scene, run) == 0
    check_headings(scene, load_example(example))


def test_a_trailer_is_drawn_behind_its_hitch_at_start_and_goal(tmp_path):
    """The trailer's outline sits where its own kinematics put it (behind the hitch, turned by
    the hitch angle), computed here from the scenario format's definition, not at the car's
    pose."""
    sc = load_example("trailer_loading_bay")
    sc = sc.model_copy(update={"start": [28.0, 14.0, math.pi, 0.6]})
    out = tmp_path / "t.svg"
    path = tmp_path / "t.json"
    path.write_text(sc.model_dump_json(exclude_none=True))
    main(["plan", str(path), "--planner", "rrt", "--set", "max_iterations=1", "--svg", str(out)])
    drawn = [np.array([[float(v) for v in xy.split(",")] for xy in el.get("points").split()])
             for el in ET.parse(out).getroot().iter("{http://www.w3.org/2000/svg}polyline")]
    t, x, y, th, hitch = sc.robot.trailer, *sc.start
    th1 = th - hitch  # trailer heading; its axle is hitch_length behind the hitch point
    hx, hy = x - t.hitch_offset * math.cos(th), y - t.hitch_offset * math.sin(th)
    ax, ay = hx - t.hitch_length * math.cos(th1), hy - t.hitch_length * math.sin(th1)
    c, s = math.cos(th1), math.sin(th1)
    want = np.array([[ax + c * px - s * py, ay + s * px + c * py] for px, py in t.footprint])
    assert any(d.shape == (len(want) + 1, 2) and np.allclose(d[:-1], want, atol=2e-3)
               for d in drawn)
