"""The work behind ``/api/structures``: a partition of the scene, bounding volumes at poses and
the narrow-phase counts per volume. Each function takes checked values, returns a JSON-ready dict
and refuses too much work with a ScenarioError (``too_large``) naming the field."""

from __future__ import annotations

from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.models import build_model
from pathviz.models.base import RobotModel
from pathviz.scenario import Scenario, ScenarioError
from pathviz.structures import (
    VOLUMES,
    Cells,
    hierarchical_grid,
    narrow_phase_counts,
    obstacle_volumes,
    quadtree,
    robot_volumes,
    uniform_grid,
)
from pathviz.structures.cells import TooManyCells, default_cell, polygons_of, scene_box
from pathviz.structures.volumes import Volumes

__all__ = ["partition", "volumes", "counts", "MAX_PAIRS"]

MAX_PAIRS = 1_000_000
"""Most pose-obstacle pairs one counts request may replay (poses times obstacles)."""


def _obstacles(sc: Scenario) -> list[NDArray[np.float64]]:
    return [np.asarray(o, dtype=np.float64) for o in sc.obstacles]


def _poses(model: RobotModel, poses: list[list[float]], field: str | None
           ) -> NDArray[np.float64]:
    """The poses normalized; ``field`` None: one pose, refused at ``["pose"]``."""
    for i, p in enumerate(poses):
        if len(p) != model.dim:
            loc: list[str | int] = ["pose"] if field is None else [field, i]
            raise ScenarioError.at(loc, f"a {model.name} pose has {model.dim} values")
    return np.array([model.normalize(np.array(p)) for p in poses]).reshape(-1, model.dim)


def _build(sc: Scenario, kind: str, p: dict[str, Any], b: NDArray[np.float64]) -> Cells:
    obs = _obstacles(sc)
    try:
        if kind == "grid":
            return uniform_grid(b, obs, p["cell"])
        if kind == "hgrid":
            return hierarchical_grid(b, obs, p["cell"], p["levels"])
        return quadtree(b, obs, p["max_objects"], p["max_depth"])
    except TooManyCells as exc:
        field = "max_objects" if kind == "quadtree" else "cell"
        raise ScenarioError.at(["params", field], str(exc), too_large=True) from None


def partition(sc: Scenario, kind: str, params: dict[str, Any],
              pose: list[float] | None) -> dict[str, Any]:
    """The cells of ``kind`` holding obstacles (every leaf for a quadtree), and what the robot at
    ``pose`` (default the start) visits: cells, candidates and the obstacles it truly meets."""
    p = {**params, "cell": params.get("cell") or default_cell(sc.bounds)}
    # over the obstacles beyond the bounds too: a robot there meets them
    extent = scene_box(sc.bounds, _obstacles(sc), None if kind == "quadtree" else p["cell"])
    cells = _build(sc, kind, p, extent)
    keep = [i for i in range(len(cells))
            if cells.leaf[i] and (kind == "quadtree" or len(cells.members[i]))]
    model = build_model(sc.robot)
    at = _poses(model, [pose if pose is not None else list(sc.start)], None)
    outlines = [o[0] for o in model.place(at)]
    allpts = np.vstack(outlines)
    box = np.array([*allpts.min(axis=0), *allpts.max(axis=0)])
    visit = cells.query(box)
    polys = polygons_of(_obstacles(sc))
    feet = shapely.union_all(shapely.polygons(outlines))
    meets = np.flatnonzero(shapely.intersects(polys, feet)).tolist() if len(polys) else []
    return {"kind": kind, "params": p, "sides": list(cells.sides), "box": extent.tolist(),
            "cells_total": int(np.count_nonzero(cells.leaf)),
            "cells": [{"box": cells.boxes[i].tolist(), "level": int(cells.level[i]),
                       "obstacles": cells.members[i].tolist()} for i in keep],
            "query": {"pose": at[0].tolist(), "box": box.tolist(),
                      "cells": [{"box": b.tolist(), "level": int(lv)}
                                for b, lv in zip(visit.boxes, visit.levels, strict=True)],
                      "candidates": visit.candidates.tolist(), "colliding": meets}}


def _shapes(v: Volumes) -> list[dict[str, Any]]:
    if v.circles is not None:
        return [{"circles": c.tolist()} for c in v.circles]
    assert v.shape is not None
    return [{"polygon": np.asarray(g.exterior.coords)[:-1].tolist()} for g in v.shape]


def volumes(sc: Scenario, kind: str, poses: list[list[float]] | None) -> dict[str, Any]:
    """The volumes of ``kind`` about the robot at ``poses`` (default start and goal) and about
    every obstacle (for kind discs: the obstacle itself)."""
    model = build_model(sc.robot)
    at = _poses(model, poses if poses is not None else [list(sc.start), list(sc.goal)], "poses")
    rv = robot_volumes(model.place(at), at, model.cover, kind)
    return {"kind": kind, "poses": at.tolist(), "robot": _shapes(rv),
            "obstacles": _shapes(obstacle_volumes(_obstacles(sc), kind))}


def counts(sc: Scenario, poses: list[list[float]]) -> dict[str, Any]:
    """Replay ``poses`` against every kind of volume: pairs let through, and the true ones."""
    obs = _obstacles(sc)
    if len(poses) * len(obs) > MAX_PAIRS:
        raise ScenarioError.at(["poses"], f"{len(poses)} poses times {len(obs)} obstacles is "
                               f"{len(poses) * len(obs)} pairs, at most {MAX_PAIRS}",
                               too_large=True)
    model = build_model(sc.robot)
    at = _poses(model, poses, "poses")
    per_kind, exact = narrow_phase_counts(model.place(at), at, model.cover, obs)
    return {"poses": len(poses), "obstacles": len(obs), "pairs": len(poses) * len(obs),
            "exact": {"pairs": exact.pairs, "poses": exact.poses},
            "volumes": [{"kind": c.kind, "pairs": c.pairs, "poses": c.poses,
                         "wasted": c.pairs - exact.pairs} for c in per_kind],
            "kinds": list(VOLUMES)}
