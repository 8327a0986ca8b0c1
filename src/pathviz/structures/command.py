"""``pathviz structures``: plan a scenario, then count the narrow-phase tests each bounding volume
would have let through on the run's checked poses, and query a partition at the start."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

import numpy as np

from pathviz.structures.cells import Cells, default_cell, scene_box
from pathviz.structures.counts import narrow_phase_counts
from pathviz.structures.hgrid import hierarchical_grid
from pathviz.structures.quadtrees import quadtree
from pathviz.structures.replay import checked_poses, thinned
from pathviz.structures.uniform import uniform_grid

__all__ = ["add_parser", "run_structures"]

MAX_POSES = 5000


def add_parser(sub: Any) -> None:
    p = sub.add_parser("structures", help="narrow-phase tests per bounding volume on a run's "
                                          "checked poses, and a partition of the scene")
    p.add_argument("scenario", help="scenario JSON file, or the name of a bundled example")
    p.add_argument("--planner", default="rrt-connect")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--set", action="append", metavar="NAME=VALUE", help="set a planner parameter")
    p.add_argument("--partition", choices=("grid", "hgrid", "quadtree"), default="quadtree")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")


def _out(text: str) -> None:
    sys.stdout.write(text + "\n")


def _partition(kind: str, bounds: Any, obstacles: list[Any]) -> Cells:
    cell = default_cell(np.asarray(bounds, dtype=np.float64))
    b = scene_box(bounds, obstacles, None if kind == "quadtree" else cell)  # obstacles beyond too
    if kind == "grid":
        return uniform_grid(b, obstacles, cell)
    if kind == "hgrid":
        return hierarchical_grid(b, obstacles, cell, 4)
    return quadtree(b, obstacles, 2, 6)


def run_structures(args: argparse.Namespace, scenario: Any) -> int:
    """Plan ``scenario`` as ``pathviz plan`` does, then print the figures (exit status 0)."""
    from pathviz.params import parse_assignment
    from pathviz.run import collect, get_planner, run_setup, setup

    cls = get_planner(args.planner)
    params = dict(parse_assignment(a, cls.params) for a in args.set or [])
    s = setup(scenario, cls.name, params, args.seed)
    result = collect(run_setup(s), keep=True)
    model = s.space.model
    every = checked_poses(result.events, model.dim)
    poses = thinned(every, MAX_POSES)
    obstacles = [np.asarray(o, dtype=np.float64) for o in scenario.obstacles]
    per_kind, exact = narrow_phase_counts(model.place(poses), poses, model.cover, obstacles)
    cells = _partition(args.partition, scenario.bounds, obstacles)
    start = model.normalize(np.asarray(scenario.start, dtype=np.float64))[None, :]
    pts = np.vstack([o[0] for o in model.place(start)])
    visit = cells.query(np.array([*pts.min(axis=0), *pts.max(axis=0)]))
    leaves = int(np.count_nonzero(cells.leaf))
    if args.json:
        _out(json.dumps({"poses": len(poses), "checked": len(every), "obstacles": len(obstacles),
                         "exact": {"pairs": exact.pairs, "poses": exact.poses},
                         "volumes": [{"kind": c.kind, "pairs": c.pairs, "poses": c.poses}
                                     for c in per_kind],
                         "partition": {"kind": cells.kind, "cells": leaves,
                                       "visited": len(visit.boxes),
                                       "candidates": visit.candidates.tolist()}}))
        return 0
    _out(f"{scenario.name}: {len(poses)} of {len(every)} checked poses [{cls.name}, seed "
         f"{args.seed}] against {len(obstacles)} obstacles ({len(poses) * len(obstacles)} pairs)")
    _out(f"  {'volume':8s} {'let through':>12s} {'in vain':>9s} {'poses':>7s}")
    for c in per_kind:
        _out(f"  {c.kind:8s} {c.pairs:12d} {c.pairs - exact.pairs:9d} {c.poses:7d}")
    _out(f"  {'exact':8s} {exact.pairs:12d} {0:9d} {exact.poses:7d}")
    _out(f"  {cells.kind} of {leaves} cells: the robot at the start visits {len(visit.boxes)}, "
         f"{visit.candidates.size} obstacles reach the narrow phase")
    return 0
