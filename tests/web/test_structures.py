"""POST /api/structures, /api/structures/volumes and /api/structures/counts."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from pathviz.geometry.discs import cover_polygon
from pathviz.geometry.se2 import transform_points
from pathviz.structures import VOLUMES, narrow_phase_counts
from pathviz.web.catalog import example_json

MAZE = example_json("maze_holonomic")


def _post(client, path, body):
    return client.post(f"/api/structures{path}", json=body)


def _polys(sc):
    return [shapely.Polygon(o) for o in sc["obstacles"]]


@pytest.mark.parametrize("kind, params", [("grid", {"cell": 1.5}), ("hgrid", {"levels": 3}),
                                          ("quadtree", {"max_objects": 1, "max_depth": 5})])
def test_cells_hold_the_obstacles_they_meet_and_the_query_reaches_the_true_ones(
        client, kind, params):
    foot = np.array(MAZE["robot"]["footprint"], dtype=float)
    free = _post(client, "", {"scenario": MAZE, "kind": kind, "params": params}).json()
    polys = _polys(MAZE)
    for cell in free["cells"]:
        held = [j for j, p in enumerate(polys) if p.intersects(shapely.box(*cell["box"]))]
        if kind == "hgrid":  # an obstacle sits in one level only
            assert set(cell["obstacles"]) <= set(held) and cell["obstacles"]
        else:
            assert cell["obstacles"] == held
    assert free["query"]["pose"] == MAZE["start"] and free["query"]["colliding"] == []
    inside = shapely.Polygon(MAZE["obstacles"][3]).representative_point()
    pose = [inside.x, inside.y, 0.3]
    hit = _post(client, "", {"scenario": MAZE, "kind": kind, "params": params,
                             "pose": pose}).json()["query"]
    foot_w = shapely.Polygon(transform_points(np.array([pose]), foot)[0])
    truth = [j for j, p in enumerate(polys) if p.intersects(foot_w)]
    assert 3 in truth and hit["colliding"] == truth
    assert set(truth) <= set(hit["candidates"]) and hit["cells"]
    assert np.allclose(hit["box"], foot_w.bounds)


def test_quadtree_leaves_tile_the_bounds(client):
    out = _post(client, "", {"scenario": MAZE, "kind": "quadtree",
                             "params": {"max_objects": 2}}).json()
    x0, y0, x1, y1 = MAZE["bounds"]
    area = sum((c["box"][2] - c["box"][0]) * (c["box"][3] - c["box"][1]) for c in out["cells"])
    assert len(out["cells"]) == out["cells_total"] > 1
    assert area == pytest.approx((x1 - x0) * (y1 - y0))


@pytest.mark.parametrize("kind", VOLUMES)
def test_volumes_contain_what_they_bound(client, kind):
    out = _post(client, "/volumes", {"scenario": MAZE, "kind": kind}).json()
    assert out["poses"] == [MAZE["start"], MAZE["goal"]] and len(out["robot"]) == 2
    assert len(out["obstacles"]) == len(MAZE["obstacles"])
    foot = np.array(MAZE["robot"]["footprint"], dtype=float)
    feet = [shapely.Polygon(transform_points(np.array([p]), foot)[0]) for p in out["poses"]]
    for shape, inner in [*zip(out["robot"], feet, strict=True),
                         *zip(out["obstacles"], _polys(MAZE), strict=True)]:
        if "polygon" in shape:
            vol = shapely.Polygon(shape["polygon"])
        else:
            # a 256-gon about each disc, grown to circumscribe it
            vol = shapely.union_all([shapely.Point(x, y).buffer(r * 1.0001, quad_segs=64)
                                     for x, y, r in shape["circles"]])
        assert vol.buffer(1e-6).covers(inner)


def test_counts_equal_the_engines_and_every_kind_passes_the_colliding_pairs(client):
    rng = np.random.default_rng(4)
    x0, y0, x1, y1 = MAZE["bounds"]
    poses = np.column_stack([rng.uniform(x0, x1, 300), rng.uniform(y0, y1, 300),
                             rng.uniform(-3, 3, 300)])
    out = _post(client, "/counts", {"scenario": MAZE, "poses": poses.tolist()}).json()
    foot = np.array(MAZE["robot"]["footprint"], dtype=float)
    obs = [np.array(o, dtype=float) for o in MAZE["obstacles"]]
    per_kind, exact = narrow_phase_counts([transform_points(poses, foot)], poses,
                                          cover_polygon(foot), obs)
    assert out["exact"] == {"pairs": exact.pairs, "poses": exact.poses} and exact.pairs > 0
    assert [v["kind"] for v in out["volumes"]] == list(VOLUMES)
    for v, c in zip(out["volumes"], per_kind, strict=True):
        assert (v["pairs"], v["poses"], v["wasted"]) == (c.pairs, c.poses, c.pairs - exact.pairs)
        assert v["pairs"] >= exact.pairs
    assert out["pairs"] == 300 * len(obs)


@pytest.mark.parametrize("path, body, loc", [
    ("", {"kind": "octree"}, ["kind"]),
    ("", {"kind": "grid", "params": {"cells": 2}}, ["params", "cells"]),
    ("", {"kind": "hgrid", "params": {"levels": 0}}, ["params", "levels"]),
    ("", {"kind": "quadtree", "params": {"max_depth": 11}}, ["params", "max_depth"]),
    ("", {"kind": "grid", "params": {"cell": -1.0}}, ["params", "cell"]),
    ("", {"kind": "grid", "pose": [1, 2, 0, 0]}, ["pose"]),
    ("/volumes", {"kind": "sphere"}, ["kind"]),
    ("/volumes", {"kind": "obb", "poses": [[1, 2]]}, ["poses", 0]),
    ("/counts", {"poses": []}, ["poses"]),
    ("/counts", {"poses": [[1, 2, "x"]]}, ["poses", 0, 2]),
])
def test_bad_input_names_the_field(client, path, body, loc):
    r = _post(client, path, {"scenario": MAZE, **body})
    assert r.status_code == 422, r.text
    assert r.json()["detail"][0]["loc"] == loc


def test_a_bad_scenario_is_refused_at_its_field(client):
    r = _post(client, "", {"scenario": {**MAZE, "bounds": [0, 0, -1, 5]}, "kind": "grid"})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"][0] == "scenario"


def test_too_much_work_is_413_at_the_field(client, monkeypatch):
    r = _post(client, "", {"scenario": MAZE, "kind": "grid", "params": {"cell": 0.01}})
    assert r.status_code == 413 and r.json()["detail"][0]["loc"] == ["params", "cell"]
    assert "cells" in r.json()["detail"][0]["msg"]
    monkeypatch.setattr("pathviz.web.structures.MAX_PAIRS", 10 * len(MAZE["obstacles"]))
    r = _post(client, "/counts", {"scenario": MAZE, "poses": [MAZE["start"]] * 11})
    assert r.status_code == 413 and r.json()["detail"][0]["loc"] == ["poses"]
    assert r.json()["detail"][0]["type"] == "structures.pairs"
    r = _post(client, "/counts", {"scenario": MAZE, "poses": [MAZE["start"]] * 5001})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["poses"]


def test_refusals_have_codes_and_czech(client):
    r = client.post("/api/structures?lang=cs", json={"scenario": MAZE, "kind": "grid",
                                                     "params": {"cell": 0.01}})
    item = r.json()["detail"][0]
    assert r.status_code == 413 and item["type"] == "structures.grid_cells"
    assert item["msg"].startswith("buněk by bylo 16000000, nejvýše smí být 40000")
    r = client.post("/api/structures?lang=cs", json={"scenario": MAZE, "kind": "hgrid",
                                                     "params": {"cell": 0.01}})
    assert r.json()["detail"][0]["type"] == "structures.level_cells"


@pytest.mark.parametrize("kind", ["grid", "hgrid", "quadtree"])
def test_obstacles_beyond_the_bounds_reach_the_narrow_phase(client, kind):
    """Obstacles may lie outside the bounds (within the scene's extent) and a query pose
    anywhere: every obstacle the robot meets is a candidate and is reported colliding."""
    sq = [[0.3, -0.25], [0.3, 0.25], [-0.3, 0.25], [-0.3, -0.25]]
    sc = {"name": "t", "bounds": [0, 0, 10, 10],
          "obstacles": [[[10.1, 4], [12, 4], [12, 6], [10.1, 6]],  # wholly outside
                        [[9.5, 8], [11, 8], [11, 9], [9.5, 9]],  # across the edge
                        [[-3, -3], [-1, -3], [-1, -1]]],
          "robot": {"model": "holonomic", "footprint": sq}, "start": [2, 2, 0],
          "goal": [5, 5, 0]}
    polys = _polys(sc)
    for pose in ([9.9, 5, 0], [10.5, 8.5, 0.4], [11, 5, 0], [-1.5, -2.5, 0], [3, 3, 0]):
        out = _post(client, "", {"scenario": sc, "kind": kind, "pose": pose}).json()
        q = out["query"]
        foot = shapely.Polygon(transform_points(np.array([pose]), np.array(sq))[0])
        truth = [j for j, p in enumerate(polys) if p.intersects(foot)]
        assert q["colliding"] == truth, pose
        assert set(truth) <= set(q["candidates"]), pose
        for c in q["cells"]:  # the cells visited are the partition's, each meeting the box
            assert shapely.box(*c["box"]).intersects(shapely.box(*q["box"]))
            if kind == "grid":
                assert c["box"][2] - c["box"][0] == pytest.approx(out["sides"][0])
    assert shapely.box(*out["box"]).covers(shapely.union_all(polys))


@pytest.mark.parametrize("kind", ["grid", "hgrid"])
def test_a_vanishing_cell_is_refused_quickly_in_a_short_message(client, kind):
    r = _post(client, "", {"scenario": MAZE, "kind": kind, "params": {"cell": 1e-300}})
    item = r.json()["detail"][0]
    assert r.status_code == 413 and item["loc"] == ["params", "cell"]
    assert len(item["msg"]) < 100 and item["type"] != "unknown", item
