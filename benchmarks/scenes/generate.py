"""Write the benchmark scenes of this folder (scenario JSON in the bundled format), seeded.

    .venv/bin/python benchmarks/scenes/generate.py          # rewrites the *.json files here

- ``forest_100_reeds_shepp``, ``forest_400_reeds_shepp``: 100 / 400 small convex polygons
  (triangles to hexagons, apart from each other) scattered over a 60 m / 120 m square, with a
  Reeds-Shepp car crossing it corner to corner.
- ``forest_100_holonomic``: the 100-polygon forest for a holonomic box robot.
- ``bug_trap_holonomic``: a U-shaped trap round the start, its mouth facing away from the goal.
- ``corridor_dubins``: a corridor 6.5 m wide with four right-angle bends, for a Dubins car.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import shapely

HERE = Path(__file__).resolve().parent
CAR = [[-0.8, -0.9], [3.2, -0.9], [3.2, 0.9], [-0.8, 0.9]]
BOX = [[-0.5, -0.4], [0.5, -0.4], [0.5, 0.4], [-0.5, 0.4]]


def _r(pts: Any) -> list[list[float]]:
    return [[round(float(x), 3), round(float(y), 3)] for x, y in pts]


def forest(n: int, size: float, seed: int, keep_clear: list[tuple[float, float]]
           ) -> list[list[list[float]]]:
    """``n`` convex polygons of radius 0.6-1.6 m, at least 2.5 m apart and off ``keep_clear``."""
    rng = np.random.default_rng(seed)
    placed: list[shapely.Polygon] = []
    out = []
    while len(out) < n:
        cx, cy = rng.uniform(1.0, size - 1.0, 2)
        if any(math.hypot(cx - x, cy - y) < 7.0 for x, y in keep_clear):
            continue
        k = int(rng.integers(3, 7))
        r = rng.uniform(0.6, 1.6)
        ang = np.sort(rng.uniform(0, 2 * math.pi, k))
        pts = _r(np.column_stack((cx + r * np.cos(ang), cy + r * np.sin(ang))))
        poly = shapely.Polygon(pts)
        if poly.area < 0.2 or not poly.is_valid or any(poly.distance(p) < 2.5 for p in placed):
            continue
        placed.append(poly)
        out.append(pts)
    return out


def scene(name: str, description: str, bounds: list[float], obstacles: list, robot: dict,
          start: list[float], goal: list[float]) -> dict[str, Any]:
    return {"name": name, "description": description, "bounds": bounds, "obstacles": obstacles,
            "robot": robot, "start": start, "goal": goal, "solvable": True}


def corridor() -> list[list[list[float]]]:
    """The walls of a corridor 6.5 m wide that climbs a 60 x 46 m field in a staircase of four
    right-angle bends: the field minus the corridor, as polygons."""
    line = shapely.LineString([(0, 6), (22, 6), (22, 22), (40, 22), (40, 38), (60, 38)])
    way = line.buffer(6.5 / 2, cap_style="flat", join_style="mitre")
    walls = shapely.box(0, 0, 60, 46).difference(way)
    return [_r(list(g.exterior.coords)[:-1]) for g in walls.geoms]


def main() -> None:
    scenes = [
        scene("forest_100_reeds_shepp", "100 small polygons over 60 m; a car crosses corner to "
              "corner.", [0, 0, 60, 60], forest(100, 60.0, 100, [(4, 4), (56, 56)]),
              {"model": "reeds_shepp", "footprint": CAR, "turning_radius": 3.0},
              [4, 4, 0.785398], [56, 56, 0.785398]),
        scene("forest_400_reeds_shepp", "400 small polygons over 120 m; a car crosses corner to "
              "corner.", [0, 0, 120, 120], forest(400, 120.0, 400, [(4, 4), (116, 116)]),
              {"model": "reeds_shepp", "footprint": CAR, "turning_radius": 3.0},
              [4, 4, 0.785398], [116, 116, 0.785398]),
        scene("forest_100_holonomic", "100 small polygons over 60 m; a box robot crosses.",
              [0, 0, 60, 60], forest(100, 60.0, 100, [(4, 4), (56, 56)]),
              {"model": "holonomic", "footprint": BOX}, [4, 4, 0.0], [56, 56, 0.0]),
        scene("bug_trap_holonomic", "A U-shaped trap round the start opens away from the goal.",
              [0, 0, 40, 40],
              [[[12, 12], [28, 12], [28, 14], [14, 14], [14, 26], [28, 26], [28, 28], [12, 28]]],
              {"model": "holonomic", "footprint": BOX}, [22, 20, 0.0], [4, 20, 0.0]),
        scene("corridor_dubins", "A corridor 6.5 m wide climbs the field in four right-angle "
              "bends: a Dubins car must take each one forwards.", [0, 0, 60, 46], corridor(),
              {"model": "dubins", "footprint": CAR, "turning_radius": 3.0},
              [3, 6, 0.0], [56, 38, 0.0]),
    ]
    for s in scenes:
        (HERE / f"{s['name']}.json").write_text(json.dumps(s) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
