import json
import math
from pathlib import Path

import pytest

from helpers import box, scene
from pathviz.run import setup
from pathviz.scenario import (
    LIMITS,
    ScenarioError,
    example_names,
    load_example,
    load_scenario,
    parse_scenario,
)

SHARED = Path(__file__).resolve().parents[2] / "shared" / "scenarios"
GOOD = json.loads(load_example("open_holonomic").model_dump_json())


def test_every_bundled_example_loads():
    names = example_names()
    assert len(names) >= 11
    for n in names:
        assert load_example(n).name == n


def test_bundled_examples_are_the_shared_files():
    if not SHARED.is_dir():
        pytest.fail(f"the shared scenarios should be beside the project at {SHARED}")
    for f in SHARED.glob("*.json"):
        assert load_scenario(f) == load_example(f.stem)


def bad(**changes):
    data = json.loads(json.dumps(GOOD))
    for k, v in changes.items():
        data[k] = v
    with pytest.raises(ScenarioError) as exc:
        parse_scenario(data)
    return exc.value


def locs(err):
    return [tuple(e["loc"]) for e in err.errors]


def test_non_finite_number_names_the_field():
    e = bad(goal=[28, 14.5, math.inf])
    assert ("goal", 2) in locs(e) and "finite" in str(e)


def test_self_intersecting_polygon():
    e = bad(obstacles=[[[0, 0], [2, 2], [2, 0], [0, 2]]])
    assert ("obstacles", 0) in locs(e) and "self-intersecting" in str(e)


def test_too_few_vertices_and_degenerate():
    assert "at least 3" in str(bad(obstacles=[[[0, 0], [1, 1]]]))
    assert "degenerate" in str(bad(obstacles=[[[0, 0], [1, 1], [2, 2]]]))


def test_empty_bounds():
    e = bad(bounds=[0, 0, 0, 10])
    assert locs(e) == [("bounds",)] and "empty bounds" in str(e)


def test_pose_outside_bounds():
    assert "start: position is outside the bounds" in str(bad(start=[-1, 2, 0]))


def test_missing_turning_radius_and_unknown_model():
    robot = dict(GOOD["robot"], model="dubins")
    assert "turning_radius is required" in str(bad(robot=robot))
    e = bad(robot=dict(GOOD["robot"], model="hovercraft"))
    assert ("robot", "model") in locs(e)


def test_size_limits_are_too_large():
    many = [box(i * 0.01, 0, i * 0.01 + 0.005, 0.005) for i in range(LIMITS.max_obstacles + 1)]
    e = bad(obstacles=many)
    assert e.too_large
    assert bad(bounds=[0, 0, 1e5, 10]).too_large


def test_start_in_collision_is_reported_at_setup():
    s = scene([box(0, 0, 3, 3)], start=(1, 1, 0))
    with pytest.raises(ScenarioError) as exc:
        setup(s)
    assert locs(exc.value) == [("start",)] and "collides with obstacle 0" in str(exc.value)
    s = scene([], goal=(9.8, 9.8, 0))
    with pytest.raises(ScenarioError, match="goal.*leaves the bounds"):
        setup(s)


def test_angles_may_come_in_any_range():
    s = scene([], start=(1, 1, 3.141593), goal=(9, 9, 100.0))
    st = setup(s)
    assert -math.pi <= st.problem.start[2] < math.pi and -math.pi <= st.problem.goal[2] < math.pi


def test_unreadable_file(tmp_path):
    p = tmp_path / "x.json"
    p.write_text("{nope")
    with pytest.raises(ScenarioError, match="not valid JSON"):
        load_scenario(p)
