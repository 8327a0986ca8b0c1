"""The work behind the lesson endpoints: all curve words, C-space slices, collision stages, PRM
queries on one roadmap. Each function takes checked values and returns a JSON-ready dict."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.collision import CollisionChecker
from pathviz.geometry.minkowski import convex_parts, cspace_slice
from pathviz.models import build_model
from pathviz.models.base import RobotModel
from pathviz.planners.prm import PRM
from pathviz.query import query
from pathviz.run import collect, run_setup, setup
from pathviz.scenario import Scenario, ScenarioError
from pathviz.steering.dubins import dubins_path
from pathviz.steering.reeds_shepp import reeds_shepp_path
from pathviz.steering.words import (
    DUBINS_FAMILIES,
    RS_FAMILIES,
    Word,
    dubins_words,
    reeds_shepp_words,
)
from pathviz.triage import STAGES, triage

__all__ = ["curves", "slices", "stages", "prm_queries", "MAX_SLICE_PAIRS", "MAX_MOTION_POSES"]

MAX_SLICE_PAIRS = 40_000
"""Convex piece pairs (obstacle parts x footprint parts x headings) one slice request may sum."""
MAX_MOTION_POSES = 20_000


def _word(w: Word, shortest: str) -> dict[str, Any]:
    return {"name": w.name, "family": w.family, "feasible": w.path is not None,
            "length": None if w.path is None else w.length, "cusps": w.cusps,
            "shortest": w.name == shortest,
            "path": None if w.path is None else w.path.to_dict()}


def curves(kind: str, start: list[float], goal: list[float], radius: float) -> dict[str, Any]:
    """Every word of ``kind`` ("dubins" or "reeds_shepp"), shortest first, infeasible last.

    The shortest is the word the planners' steering function picks (ties go to its choice).
    """
    dubins = kind == "dubins"
    words = (dubins_words if dubins else reeds_shepp_words)(start, goal, radius)
    best = (dubins_path if dubins else reeds_shepp_path)(start, goal, radius)
    if best is None:
        raise ScenarioError.at(["radius"], f"no path reaches the goal at radius {radius:g}: too "
                               "small or too large against the poses' coordinates")
    families: tuple[str, ...] = DUBINS_FAMILIES if dubins else RS_FAMILIES
    names = {w.name for w in words}
    shortest = best.word if best.word in names else min(words, key=lambda w: w.length).name
    order = sorted(words, key=lambda w: (w.length, w.name != shortest))
    return {"kind": kind, "radius": radius, "families": list(families), "shortest": shortest,
            "shortest_length": best.length, "words": [_word(w, shortest) for w in order]}


def _rings(g: shapely.Geometry) -> list[dict[str, Any]]:
    polys = shapely.get_parts(g) if g.geom_type == "MultiPolygon" else [g]
    return [{"exterior": np.asarray(p.exterior.coords)[:-1].tolist(),
             "holes": [np.asarray(h.coords)[:-1].tolist() for h in p.interiors]}
            for p in polys if not p.is_empty]


def slices(sc: Scenario, thetas: list[float]) -> dict[str, Any]:
    """The exact C-obstacles of the scenario's footprint at each heading (one entry per theta)."""
    foot = np.asarray(sc.robot.footprint, dtype=np.float64)
    obstacles = [np.asarray(o, dtype=np.float64) for o in sc.obstacles]
    pieces = sum(len(convex_parts(shapely.Polygon(o))) for o in obstacles)
    pairs = pieces * len(convex_parts(shapely.Polygon(foot).normalize())) * len(thetas)
    if pairs > MAX_SLICE_PAIRS:
        raise ScenarioError.at(["thetas"], f"{pairs} convex piece pairs to sum, at most "
                               f"{MAX_SLICE_PAIRS}: fewer headings or simpler polygons",
                               too_large=True)
    out = []
    for theta in thetas:
        geoms = cspace_slice(obstacles, foot, theta)
        out.append({"theta": theta, "obstacles": [
            {"obstacle": i, "area": float(g.area), "polygons": _rings(g)}
            for i, g in enumerate(geoms)]})
    rho = float(np.max(np.hypot(foot[:, 0], foot[:, 1])))
    return {"robot_radius": rho, "slices": out}


def _checker(sc: Scenario) -> tuple[RobotModel, CollisionChecker]:
    model = build_model(sc.robot)
    return model, CollisionChecker(sc.bounds, sc.obstacles, model.place, model.rho,
                                   cover=model.cover)


def _stage_rows(checker: CollisionChecker, poses: NDArray[np.float64]) -> dict[str, Any]:
    t = triage(checker, poses)
    return {"counts": t.counts(),
            "poses": [{"stage": STAGES[s], "free": bool(f)}
                      for s, f in zip(t.stage, t.free, strict=True)]}


def stages(sc: Scenario, poses: list[list[float]], motion: tuple[list[float], list[float]] | None,
           resolution: float) -> dict[str, Any]:
    """Which stage of the collision checker decides each pose, and each sample of a motion."""
    model, checker = _checker(sc)
    out: dict[str, Any] = {"stages": list(STAGES), "cell": checker.cell,
                           "cover": {"centres": model.cover.centres.tolist(),
                                     "radius": model.cover.radius,
                                     "inner_centre": model.cover.inner_centre.tolist(),
                                     "inner_radius": model.cover.inner_radius}}
    rows = np.array(poses, dtype=np.float64).reshape(-1, 3)
    out.update(_stage_rows(checker, np.array([model.normalize(p) for p in rows]).reshape(-1, 3)))
    out["motion"] = None
    if motion is not None:
        path = model.steer(np.array(motion[0]), np.array(motion[1]))
        if path is None:
            raise ScenarioError.at(["motion"], "the robot cannot steer between these poses")
        need = sum(math.ceil((s.length + model.rho * abs(s.turn)) / resolution)
                   for s in path.segments)
        if need > MAX_MOTION_POSES:
            raise ScenarioError.at(["resolution"], f"the motion needs {need} samples at this "
                                   f"resolution, at most {MAX_MOTION_POSES}", too_large=True)
        samples = path.sample(resolution, model.rho)
        out["motion"] = {"path": path.to_dict(), "samples": samples.tolist(),
                         **_stage_rows(checker, samples)}
    return out


def prm_queries(sc: Scenario, params: dict[str, Any], seed: int,
                queries: list[tuple[list[float], list[float]]]) -> dict[str, Any]:
    """Answer several queries on one PRM roadmap: the first builds it (as POST /api/plan does),
    each further one calls :meth:`PRM.query` on the same planner, growing it only if needed."""
    first = sc.model_copy(update={"start": queries[0][0], "goal": queries[0][1]})
    try:
        s = setup(first, "prm", params, seed)
    except ScenarioError as exc:
        raise _at_query(exc, 0) from None
    prm = s.planner
    assert isinstance(prm, PRM)
    results = [_summary(collect(run_setup(s), keep=True).events)]
    for k, (a, b) in enumerate(queries[1:], start=1):
        before = len(prm.roadmap) if prm.roadmap is not None else 0
        try:
            events = list(query(s, a, b, links=False))
        except ScenarioError as exc:
            raise _at_query(exc, k) from None
        results.append({**_summary(events), "roadmap_before": before})
    return {"roadmap_nodes": len(prm.roadmap) if prm.roadmap else 0, "queries": results}


def _at_query(exc: ScenarioError, k: int) -> ScenarioError:
    """A start or goal error of query ``k`` located at ``queries.k.0`` or ``queries.k.1``."""
    errs = []
    for e in exc.errors:
        loc = list(e["loc"])
        if loc and loc[0] in ("start", "goal"):
            loc = ["queries", k, 0 if loc[0] == "start" else 1]
        errs.append({"loc": loc, "msg": e["msg"]})
    return ScenarioError(errs, exc.too_large)


def _summary(events: list[Any]) -> dict[str, Any]:
    kinds = [e.type for e in events]
    sol = next((e for e in events if e.type == "solution"), None)
    return {"solved": sol is not None, "new_nodes": kinds.count("node"),
            "new_edges": kinds.count("edge"),
            "solution": None if sol is None else {k: v for k, v in sol.to_dict().items()
                                                  if k != "type"}}
