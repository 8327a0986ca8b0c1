"""How tree planners grow robots that cannot steer exactly (the car with a trailer).

Such a robot's local planner reaches another pose's position and heading but not its hitch angle,
which follows from the car's motion. So, as in OMPL's control-based planners, a tree grows by
*propagation*: from the chosen node, ``CONTROLS`` random controls (a curvature and a direction,
driven up to ``range``) are simulated and the one ending nearest the target is kept
(LaValle and Kuffner, "Randomized kinodynamic planning", 2001). The goal is a region
(``goal_*_tolerance`` parameters): a node inside it ends the search, and so does a path to the
goal (``space.connect``: Reeds-Shepp paths, shot over the turning radius, with the trailer
simulated along) that arrives within the hitch tolerance and is valid.
Two trees meet by such a path (:func:`link`) arriving within the hitch tolerance of the other
tree's node; the goal tree's motions are then driven again from the angle the bridge arrives
with (the hitch angle is integrated anew), checked again, and the path counts only if it still
ends in the goal region. The start tree's new nodes try the goal region too.
"""

from __future__ import annotations

from collections.abc import Generator
from dataclasses import replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pathviz.events import Event, NodeAdded
from pathviz.params import Param
from pathviz.planners.tree import Tree
from pathviz.space import PlanningSpace
from pathviz.steering.base import LocalPath

__all__ = ["CONTROLS", "GOAL_TOLERANCE", "propagate", "to_goal", "link", "bridge"]

GOAL_TOLERANCE: tuple[Param, ...] = (
    Param("goal_position_tolerance", float, 0.5, 0.0, 100.0,
          "Car with a trailer: how far from the goal position the path may end", "m"),
    Param("goal_heading_tolerance", float, 0.1, 0.0, 3.1416,
          "Car with a trailer: how far from the goal heading the path may end", "rad"),
    Param("goal_hitch_tolerance", float, 0.1, 0.0, 3.1416,
          "Car with a trailer: how far from the goal hitch angle the path may end", "rad"),
)
"""The goal region of robots that cannot steer exactly to a pose (the trailer's hitch angle
follows from the car's motion); other robots end exactly at the goal."""

CONTROLS = 6  # random controls simulated per extension, the one ending nearest the target kept

REACH = 3.0  # ranges: nodes this close to the goal (Reeds-Shepp length) try to connect to it

Grow = Generator[Event, None, int]


def propagate(planner: Any, space: PlanningSpace, tree: Tree, near: int,
              q: NDArray[np.float64]) -> Grow:
    """Grow ``tree`` from node ``near`` by the random control ending nearest ``q``: the new
    node, or -1 when that motion is invalid. A goal tree's motions end at its nodes (driven
    backwards in time from them)."""
    pose, span = tree.pose(near), planner.p["range"]
    best: LocalPath | None = None
    best_d = np.inf
    for _ in range(CONTROLS):
        path = space.propagate(pose, span * (0.25 + 0.75 * space.rng.random()))
        if not tree.forward:
            path = path.reversed()
        d = (space.distance(path.end, q[None, :]) if tree.forward
             else space.distance(q, path.start[None, :]))[0]
        if d < best_d:
            best, best_d = path, d
    assert best is not None
    hit = space.check_motion(best, free_end=not tree.forward)
    if hit is not None:
        yield from planner.reject(space, tree.id, near, best, hit)
        return -1
    new_pose = best.end if tree.forward else best.start
    new = tree.add(new_pose, near, best)
    planner.nodes += 1
    planner.edges += 1
    yield NodeAdded(tree.id, new, new_pose, near, best)
    return new


def to_goal(planner: Any, space: PlanningSpace, tree: Tree, node: int,
            goal: NDArray[np.float64]) -> Generator[Event, None, list[LocalPath] | None]:
    """The path from the root through ``node`` into the goal region, if ``node`` is in it or
    the path from it (within ``REACH`` ranges, :func:`link`) arrives in it and is valid."""
    if planner.in_goal(space, tree.pose(node), goal):
        return tree.paths_from_root(node)
    if space.distance(tree.pose(node), goal[None, :])[0] > REACH * planner.p["range"]:
        return None
    path = space.connect(tree.pose(node), goal, planner.p["goal_hitch_tolerance"])
    if path is None or not planner.in_goal(space, path.end, goal):
        return None
    hit = space.check_motion(path)
    if hit is not None:
        yield from planner.reject(space, tree.id, node, path, hit)
        return None
    new = tree.add(path.end, node, path)
    planner.nodes += 1
    planner.edges += 1
    yield NodeAdded(tree.id, new, path.end, node, path)
    return tree.paths_from_root(new)


def link(planner: Any, space: PlanningSpace, a: NDArray[np.float64], b: NDArray[np.float64]
         ) -> LocalPath | None:
    """A path from ``a`` (start side) to ``b`` (goal side) that arrives within the hitch
    tolerance of ``b``, if ``b`` is within ``REACH`` ranges of ``a`` (else None)."""
    if space.distance(a, b[None, :])[0] > REACH * planner.p["range"]:
        return None
    return space.connect(a, b, planner.p["goal_hitch_tolerance"])


def bridge(planner: Any, space: PlanningSpace, start: Tree, si: int, goal: Tree, gi: int,
           path: LocalPath, goal_pose: NDArray[np.float64]) -> list[LocalPath] | None:
    """The whole path when ``path`` (start node ``si`` to goal node ``gi``) joins the trees.

    ``path`` (checked by the caller, from :func:`link`) arrives within the hitch tolerance of
    node ``gi``; the goal tree's motions are integrated again from the hitch angle it arrives
    with, and must stay valid and end in the goal region."""
    rest: list[LocalPath] = []
    hitch = float(path.end[3])
    for p in goal.paths_to_root(gi):
        again = space.carry(replace(p, start=np.array([*p.start[:3], hitch])))
        if space.check_motion(again) is not None:
            return None
        rest.append(again)
        hitch = float(again.end[3])
    end = rest[-1].end if rest else path.end
    if not planner.in_goal(space, end, goal_pose):
        return None
    return start.paths_from_root(si) + [path] + rest
